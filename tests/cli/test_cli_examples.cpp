// The bundled examples cannot rot: every domain in examples/ validates and meshes (and passes the
// independent mesh checker where the shared tools are present), and examples/make_pictures.sh
// makes every picture of docs/images, each small enough for a README.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "planemesh/io/triangle_format.hpp"
#include "planemesh/quality.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

std::vector<std::filesystem::path> example_domains() {
  std::vector<std::filesystem::path> domains;
  for (const auto& entry :
       std::filesystem::directory_iterator(testing::source_dir() / "examples")) {
    const auto ext = entry.path().extension();
    if (ext == ".json" || ext == ".poly" || ext == ".geo") domains.push_back(entry.path());
  }
  std::sort(domains.begin(), domains.end());
  return domains;
}

std::set<std::string> svg_names(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().extension() == ".svg") {
      names.insert(std::filesystem::relative(entry.path(), dir).generic_string());
    }
  }
  return names;
}

// The mesh's boundary as a .poly for the checker: its vertices and segments, and a hole point
// just off the middle of every boundary edge on its side without triangles (inside a hole, or
// outside the domain where a hole point does nothing). A mesh records no hole points itself.
void write_boundary_poly(const Mesh& mesh, const std::filesystem::path& path) {
  std::ofstream out(path);
  out.precision(17);
  out << mesh.points.size() << " 2 0 0\n";
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    out << v << ' ' << mesh.points[v].x << ' ' << mesh.points[v].y << '\n';
  out << mesh.segments.size() << " 0\n";
  for (std::size_t i = 0; i < mesh.segments.size(); ++i)
    out << i << ' ' << mesh.segments[i].a << ' ' << mesh.segments[i].b << '\n';
  std::vector<Point> holes;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.neighbors[t][k] != kInvalid) continue;
      const Point& a = mesh.points[mesh.triangles[t][(k + 1) % 3]];
      const Point& b = mesh.points[mesh.triangles[t][(k + 2) % 3]];
      // Counter-clockwise triangles: the empty side is on the edge's right.
      holes.push_back(
          {0.5 * (a.x + b.x) + 1e-3 * (b.y - a.y), 0.5 * (a.y + b.y) - 1e-3 * (b.x - a.x)});
    }
  }
  out << holes.size() << '\n';
  for (std::size_t i = 0; i < holes.size(); ++i)
    out << i << ' ' << holes[i].x << ' ' << holes[i].y << '\n';
}

TEST(CliExamples, EveryDomainMeshesValidly) {
  const auto domains = example_domains();
  ASSERT_GE(domains.size(), 7u);
  const auto shared = testing::shared_dir();
  if (!shared) std::cout << "../shared is not beside the checkout: meshcheck not run\n";
  for (const auto& domain : domains) {
    SCOPED_TRACE(domain.filename().string());
    const auto dir = testing::scratch_dir("cli-example-" + domain.stem().string());
    const auto run = testing::run_command(testing::cli_path().string() + " mesh --quiet " +
                                          domain.string() + " -o " + (dir / "m.ele").string() +
                                          " -o " + (dir / "m.poly").string());
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_TRUE(run.err.empty()) << run.err;  // no warning either
    // The segments come from m.poly, the mesh's own boundary.
    const Mesh mesh = io::read_triangle_mesh(dir / "m.ele");
    EXPECT_GT(mesh.triangle_count(), 100u);
    EXPECT_FALSE(mesh.segments.empty());
    if (shared) {
      write_boundary_poly(mesh, dir / "check.poly");
      const auto check =
          testing::run_command("python3 " + (*shared / "tools" / "meshcheck.py").string() +
                               " --check-regions --min-angle 30 --poly " +
                               (dir / "check.poly").string() + " " + (dir / "m.ele").string());
      EXPECT_EQ(check.status, 0) << check.out << check.err;
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(CliExamples, MakePicturesMakesEveryPictureOfTheReadme) {
  const auto dir = testing::scratch_dir("cli-example-pictures");
  const auto script = testing::source_dir() / "examples" / "make_pictures.sh";
  const auto run = testing::run_command("PLANEMESH=" + testing::cli_path().string() + " sh " +
                                        script.string() + " " + dir.string());
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  const auto made = svg_names(dir);
  const auto committed = svg_names(testing::source_dir() / "docs" / "images");
  EXPECT_EQ(made, committed);
  std::ifstream readme(testing::source_dir() / "README.md");
  std::stringstream text;
  text << readme.rdbuf();
  for (const auto& name : made) {
    SCOPED_TRACE(name);
    EXPECT_LT(std::filesystem::file_size(dir / name), 300'000u);
    EXPECT_NE(text.str().find("docs/images/" + name), std::string::npos) << "not in README.md";
    // The script echoes each command; the README shows the same command for the picture (for
    // the stage pictures, the command names their folder).
    EXPECT_NE(run.out.find(name.substr(0, name.find('/'))), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(CliExamples, ASvgWindowNeedsFourNumbersInOrder) {
  const auto dir = testing::scratch_dir("cli-example-window");
  const auto domain = testing::source_dir() / "examples" / "multi_region.json";
  for (const char* window : {"0,0,1", "0,0,1,x", "1,0,0,1"}) {
    const auto run =
        testing::run_command(testing::cli_path().string() + " mesh " + domain.string() +
                             " --svg-window " + window + " -o " + (dir / "m.svg").string());
    EXPECT_EQ(run.status, 2) << window;
    EXPECT_NE(run.err.find("--svg-window"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.svg"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
