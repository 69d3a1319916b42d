// planemesh mesh --dump-stages, --time-limit, --max-nodes, --quiet and --verbose: the pictures of
// the stages, the limits' exit code 5 with nothing written, and the same output bytes whatever
// is reported.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "planemesh/io/triangle_format.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using testing::read_file;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string mesh_command(const std::filesystem::path& domain, const std::filesystem::path& out,
                         const std::string& options) {
  return testing::cli_path().string() + " mesh " + domain.string() + " -o " + out.string() + " " +
         options;
}

std::filesystem::path example(const std::string& name) {
  return testing::source_dir() / "examples" / name;
}

std::filesystem::path big_domain() {
  return testing::source_dir() / "bench" / "domains" / "square_four_holes.json";
}

// The vertex count on the stage line of `stage` ("  boundary nodes   138 vertices ...").
std::size_t stage_vertices(const std::string& err, const std::string& stage) {
  const std::regex line("\n  " + stage + " +([0-9]+) vertices +([0-9]+) triangles");
  std::smatch m;
  if (!std::regex_search(err, m, line)) return 0;
  return std::stoul(m[1]);
}

// Well formed as far as format_svg writes it: one root element, every other element closed on
// its own line.
void expect_svg(const std::string& svg, const std::string& name) {
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u) << name;
  EXPECT_TRUE(svg.ends_with("</svg>\n")) << name;
  EXPECT_EQ(count(svg, "<svg"), 1u) << name;
  EXPECT_EQ(count(svg, "<"), count(svg, "/>") + 2 * count(svg, "<g") + 2) << name;
}

TEST(CliStages, DumpStagesWritesOnePicturePerStage) {
  const auto dir = testing::scratch_dir("cli-stages-dump");
  const auto pictures = dir / "new" / "stages";
  const auto run = testing::run_command(mesh_command(
      example("fig1_complex_domain.json"), dir / "m.ele", "--dump-stages " + pictures.string()));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> names{
      "1-domain",  "2-boundary-nodes",   "3-delaunay", "4-boundary-recovered",
      "5-refined", "6-obsolete-removed", "7-improved"};
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(pictures)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, names.size());
  std::map<std::string, std::string> svg;
  for (const auto& name : names) {
    ASSERT_TRUE(std::filesystem::exists(pictures / (name + ".svg"))) << name;
    svg[name] = read_file(pictures / (name + ".svg"));
    expect_svg(svg[name], name);
  }
  // The domain: its 22 vertices as dots; the boundary nodes: one dot per node.
  EXPECT_EQ(count(svg["1-domain"], "<circle"), 22u);
  const std::size_t nodes = stage_vertices(run.err, "boundary nodes");
  ASSERT_GT(nodes, 22u) << run.err;
  EXPECT_EQ(count(svg["2-boundary-nodes"], "<circle"), nodes);
  // The Delaunay triangulation: the nodes and the rectangle's 4 corners, no segments yet.
  EXPECT_EQ(count(svg["3-delaunay"], "<circle"), nodes + 4);
  // Constrained edges are the one unfilled black path of a picture.
  const std::string constraints = "fill=\"none\" stroke=\"#000\"";
  EXPECT_EQ(count(svg["3-delaunay"], constraints), 0u);
  EXPECT_EQ(count(svg["4-boundary-recovered"], constraints), 1u);
  // One 'z' closes each triangle: the last picture has the output's triangles.
  const Mesh mesh = io::read_triangle_mesh(dir / "m.ele");
  EXPECT_EQ(count(svg["7-improved"], "z"), mesh.triangles.size());
  // Refinement runs before the removal, which then drops the outside triangles.
  EXPECT_GT(count(svg["5-refined"], "z"), count(svg["6-obsolete-removed"], "z"));
  std::filesystem::remove_all(dir);
}

TEST(CliStages, DumpStagesNumbersOnlyTheStagesThatRun) {
  const auto dir = testing::scratch_dir("cli-stages-none");
  const auto run =
      testing::run_command(mesh_command(example("curved_domain.json"), dir / "m.ele",
                                        "--refine none --dump-stages " + (dir / "st").string()));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "st" / "5-obsolete-removed.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir / "st" / "5-refined.svg"));
  EXPECT_FALSE(std::filesystem::exists(dir / "st" / "6-improved.svg"));
  std::filesystem::remove_all(dir);
}

TEST(CliStages, OutputIsByteIdenticalWhateverIsReported) {
  const auto dir = testing::scratch_dir("cli-stages-bytes");
  const std::vector<std::string> runs{"--quiet", "--verbose --dump-stages " + (dir / "st").string(),
                                      "--time-limit 600 --max-nodes 100000"};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto run = testing::run_command(mesh_command(
        example("fig1_complex_domain.json"), dir / (std::to_string(i) + ".ele"), runs[i]));
    ASSERT_EQ(run.status, 0) << run.err;
    if (i == 0) {
      EXPECT_TRUE(run.err.empty()) << run.err;
    }
  }
  for (std::size_t i = 1; i < runs.size(); ++i) {
    EXPECT_EQ(read_file(dir / "0.ele"), read_file(dir / (std::to_string(i) + ".ele"))) << runs[i];
    EXPECT_EQ(read_file(dir / "0.node"), read_file(dir / (std::to_string(i) + ".node"))) << runs[i];
  }
  std::filesystem::remove_all(dir);
}

TEST(CliStages, VerboseAddsTimesAndPasses) {
  const auto dir = testing::scratch_dir("cli-stages-verbose");
  const auto plain =
      testing::run_command(mesh_command(example("fig1_complex_domain.json"), dir / "a.ele", ""));
  const auto verbose = testing::run_command(
      mesh_command(example("fig1_complex_domain.json"), dir / "b.ele", "--verbose"));
  ASSERT_EQ(plain.status, 0) << plain.err;
  ASSERT_EQ(verbose.status, 0) << verbose.err;
  EXPECT_EQ(plain.err.find("(cpu "), std::string::npos) << plain.err;
  EXPECT_EQ(plain.err.find("pass 1:"), std::string::npos) << plain.err;
  EXPECT_NE(verbose.err.find("(cpu "), std::string::npos) << verbose.err;
  EXPECT_NE(verbose.err.find("pass 1:"), std::string::npos) << verbose.err;
  EXPECT_GT(stage_vertices(plain.err, "refinement"), 0u) << plain.err;
  const auto both = testing::run_command(
      mesh_command(example("fig1_complex_domain.json"), dir / "c.ele", "--verbose --quiet"));
  EXPECT_EQ(both.status, 2);
  std::filesystem::remove_all(dir);
}

TEST(CliStages, TimeLimitFailsWithCodeFiveAndWritesNothing) {
  const auto dir = testing::scratch_dir("cli-stages-time");
  const auto run = testing::run_command(mesh_command(
      big_domain(), dir / "m.ele",
      "--size 0.0162 --max-area 1.14e-5 --time-limit 0.2 --dump-stages " + (dir / "st").string()));
  EXPECT_EQ(run.status, 5) << run.err;
  EXPECT_NE(run.err.find("error: time limit of 0.2 s reached "), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.ele"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m.node"));
  EXPECT_FALSE(std::filesystem::exists(dir / "st"));
  std::filesystem::remove_all(dir);
}

TEST(CliStages, MaxNodesRefusesTheEstimateAndCapsRefinement) {
  const auto dir = testing::scratch_dir("cli-stages-nodes");
  const auto refused = testing::run_command(mesh_command(
      big_domain(), dir / "m.ele", "--size 0.0162 --max-area 1.14e-4 --max-nodes 100000"));
  EXPECT_EQ(refused.status, 5) << refused.err;
  EXPECT_NE(refused.err.find("error: refinement would make about "), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("more than the limit of 100000 nodes"), std::string::npos)
      << refused.err;
  // Refused before refining: no refinement line.
  EXPECT_EQ(stage_vertices(refused.err, "refinement"), 0u) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.ele"));

  // Angles alone refine (no area bound): the estimate counts only the narrowest gaps, about 160
  // nodes of the 276 made, and the cap stops the refinement.
  const auto capped = testing::run_command(mesh_command(
      example("fig1_complex_domain.json"), dir / "m.ele", "--no-size-field --max-nodes 200"));
  EXPECT_EQ(capped.status, 5) << capped.err;
  EXPECT_NE(capped.err.find("error: refinement reached the limit of 200 nodes"), std::string::npos)
      << capped.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.ele"));

  const auto enough = testing::run_command(mesh_command(
      example("fig1_complex_domain.json"), dir / "m.ele", "--no-size-field --max-nodes 5000"));
  EXPECT_EQ(enough.status, 0) << enough.err;
  EXPECT_LE(io::read_triangle_mesh(dir / "m.ele").points.size(), 5000u);
  std::filesystem::remove_all(dir);
}

TEST(CliStages, MaxMemoryRefusesTheEstimateAndStopsARunaway) {
  // The limits below are a few times the tool's own resident set; AddressSanitizer's shadow
  // memory alone is larger, and the check of the resident set would stop every run first.
  if (testing::kAddressSanitizer)
    GTEST_SKIP() << "AddressSanitizer's shadow memory counts in the resident set";
  const auto dir = testing::scratch_dir("cli-stages-memory");
  const auto refused = testing::run_command(mesh_command(
      big_domain(), dir / "m.ele", "--size 0.0162 --max-area 1.14e-5 --max-memory 16"));
  EXPECT_EQ(refused.status, 5) << refused.err;
  EXPECT_NE(refused.err.find("error: refinement would make about "), std::string::npos)
      << refused.err;
  EXPECT_NE(refused.err.find("more than the 16 MiB memory limit"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.ele"));

  // A strip 1 long and 1e-5 wide: the estimate counts about 25,000 nodes, the strip meshes in
  // about 200,000, and the check while refinement runs stops it.
  const auto strip = dir / "strip.poly";
  {
    std::ofstream out(strip);
    out << "4 2 0 0\n1 0 0\n2 1 0\n3 1 1e-5\n4 0 1e-5\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n";
  }
  const auto stopped = testing::run_command(mesh_command(strip, dir / "m.ele", "--max-memory 24"));
  EXPECT_EQ(stopped.status, 5) << stopped.err;
  EXPECT_NE(stopped.err.find("error: refinement stopped: "), std::string::npos) << stopped.err;
  EXPECT_NE(stopped.err.find("more than the 24 MiB memory limit"), std::string::npos)
      << stopped.err;
  EXPECT_NE(stopped.err.find("edge 0 (" + strip.string() + ":7)"), std::string::npos)
      << stopped.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.ele"));

  const auto usage =
      testing::run_command(mesh_command(big_domain(), dir / "m.ele", "--max-memory 0"));
  EXPECT_EQ(usage.status, 2) << usage.err;
  EXPECT_NE(usage.err.find("--max-memory"), std::string::npos) << usage.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
