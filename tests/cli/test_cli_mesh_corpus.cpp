// `planemesh mesh` on every real domain of the shared corpus, checked by the independent mesh
// checker: the constrained triangulation by both recovery methods (all segments present, no
// overlap, nothing in holes, exact area) and the guaranteed-quality mesh at 30 degrees (the same,
// and no angle below 30 degrees but those a smaller input angle forces). The one corpus file with
// crossing segments must be refused with the validation error. gmsh_machine is meshed from its
// .geo script as well; planemesh discretises its arcs, so that mesh is checked against the
// boundary planemesh writes next to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "support/test_support.hpp"

namespace planemesh {
namespace {

struct CorpusCase {
  std::string file;
  std::string name;     // of the variant
  std::string options;  // of planemesh mesh
  std::string checks;   // of meshcheck
  bool geo = false;     // the .geo script rather than the .poly
};

std::vector<CorpusCase> corpus_cases() {
  std::vector<CorpusCase> cases;
  const auto shared = testing::shared_dir();
  if (!shared) return cases;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(*shared / "corpus")) {
    if (entry.path().extension() == ".poly") files.push_back(entry.path().stem().string());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    // Open linework, which its source says to mesh inside its convex hull (Triangle's -c). A
    // hull edge runs within 1e-4 of a chain of it for 633 units; the node cap would stop a
    // refinement that resolved that sliver.
    const std::string hull = f == "cgal_img5" ? " --convex-hull" : "";
    cases.push_back({f, "split", "--refine none --recovery split" + hull, hull});
    cases.push_back({f, "swap", "--refine none --recovery swap" + hull, hull});
    cases.push_back({f, "angle30",
                     "--min-angle 30" + hull + (hull.empty() ? "" : " --max-nodes 200000"),
                     "--min-angle 30" + hull});
  }
  // One lc of the script per boundary edge, as Gmsh would place them.
  for (const std::string f : {"gmsh_machine"}) {
    if (std::find(files.begin(), files.end(), f) == files.end()) continue;
    cases.push_back({f, "geo_split", "--size 1 --refine none", "", true});
  }
  // The paper's loop with every criterion and placement, on two domains with holes, free edges
  // and dangling segments.
  for (const std::string f : {"face", "double_hex"}) {
    if (std::find(files.begin(), files.end(), f) == files.end()) continue;
    for (const char* criterion :
         {"weighted", "alpha", "radius-ratio", "inradius-semiperimeter", "incircle-area",
          "semiperimeter-product", "inradius-longest-edge", "size"}) {
      for (const char* placement : {"midpoint", "centroid", "circumcentre", "offcentre"}) {
        std::string name = std::string("criterion_") + criterion + "_" + placement;
        std::replace(name.begin(), name.end(), '-', '_');
        cases.push_back(
            {f, name, std::string("--criterion ") + criterion + " --placement " + placement, ""});
      }
    }
  }
  return cases;
}

void PrintTo(const CorpusCase& c, std::ostream* os) {
  *os << c.file << " (" << c.name << ")";
}

class Corpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(Corpus, MeshPassesTheIndependentChecker) {
  const auto shared = testing::shared_dir();
  ASSERT_TRUE(shared);
  const CorpusCase& c = GetParam();
  const auto dir = testing::scratch_dir("corpus-" + c.file + "-" + c.name);
  const auto out = dir / "mesh.ele";
  const auto input = *shared / "corpus" / (c.file + (c.geo ? ".geo" : ".poly"));
  const auto poly = c.geo ? dir / "mesh.poly" : input;
  // The sliver of cgal_img5's hull is checked against the count that the warnings give.
  const bool sliver = c.file == "cgal_img5" && c.name == "angle30";
  const auto run = testing::run_command(
      testing::cli_path().string() + " mesh " + (sliver ? "" : "--quiet ") + input.string() + " " +
      c.options + " -o " + out.string() + (c.geo ? " -o " + poly.string() : std::string()));
  if (c.file == "issm_greenland") {
    // The outline crosses itself between its 1-based segments 705 and 707.
    EXPECT_EQ(run.status, 1) << run.err;
    EXPECT_NE(run.err.find("edge-crossing"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("edge 704"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  } else if (sliver) {
    // The checker exempts triangles at a small angle's apex or across its two edges; the sliver
    // between the hull edge and the chain beyond those edges is exempt for the refinement only.
    // Every other rule holds, and every triangle below 30 degrees is one the warning counts.
    ASSERT_EQ(run.status, 0) << run.err;
    const auto check = testing::run_command(
        "python3 " + (*shared / "tools" / "meshcheck.py").string() + " --check-regions " +
        c.checks + " --poly " + poly.string() + " " + out.string());
    const std::string& report = check.out;
    const auto fail = report.find("[FAIL]");
    ASSERT_NE(fail, std::string::npos) << report;
    EXPECT_EQ(report.compare(fail, 20, "[FAIL] e1_min_angle:"), 0) << report;
    EXPECT_EQ(report.find("[FAIL]", fail + 1), std::string::npos) << report;
    const auto below = report.find("below_bound=");
    ASSERT_NE(below, std::string::npos) << report;
    const std::string count = report.substr(below + 12, report.find(',', below) - below - 12);
    EXPECT_NE(run.err.find("warning: " + count + " triangles keep an angle below the bound"),
              std::string::npos)
        << count << "\n"
        << run.err;
  } else {
    ASSERT_EQ(run.status, 0) << run.err;
    const auto check = testing::run_command(
        "python3 " + (*shared / "tools" / "meshcheck.py").string() + " --check-regions " +
        c.checks + " --poly " + poly.string() + " " + out.string());
    EXPECT_EQ(check.status, 0) << check.out << check.err;
  }
  std::filesystem::remove_all(dir);
}

std::string case_name(const ::testing::TestParamInfo<CorpusCase>& info) {
  return info.param.file + "_" + info.param.name;
}

INSTANTIATE_TEST_SUITE_P(SharedCorpus, Corpus, ::testing::ValuesIn(corpus_cases()), case_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Corpus);

TEST(CorpusPresence, SkipsWithAMessageWhenAbsent) {
  if (!testing::shared_dir())
    GTEST_SKIP() << "../shared/corpus is not beside the checkout: corpus tests skipped";
  EXPECT_FALSE(corpus_cases().empty());
}

}  // namespace
}  // namespace planemesh
