// `planemesh mesh/triangulate --triangle-switches` end to end: the files Triangle would write,
// its numbering, the per-region area bounds of a bare a, and refused command lines.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "planemesh/io/triangle_format.hpp"
#include "planemesh/quality.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using testing::read_file;

// Two unit squares side by side, numbered from 1, the left one with an area bound of 0.005.
std::filesystem::path write_two_squares(const std::filesystem::path& dir) {
  const auto path = dir / "two_squares.poly";
  std::ofstream(path) << "6 2 0 0\n1 0 0\n2 1 0\n3 2 0\n4 2 1\n5 1 1\n6 0 1\n"
                         "7 1\n1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 5 1\n5 5 6 1\n6 6 1 1\n7 2 5 0\n"
                         "0\n2\n1 0.5 0.5 1 0.005\n2 1.5 0.5 2 -1\n";
  return path;
}

std::string mesh_run(const std::filesystem::path& poly, const std::filesystem::path& out,
                     const std::string& options) {
  return testing::cli_path().string() + " mesh --quiet " + poly.string() + " -o " + out.string() +
         " " + options;
}

// The largest triangle area per region attribute.
std::map<int, double> largest_area_by_region(const Mesh& mesh) {
  std::map<int, double> largest;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const double area = signed_area(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
    double& entry = largest[mesh.triangle_regions[t]];
    entry = std::max(entry, area);
  }
  return largest;
}

TEST(CliTriangleSwitches, WritesTriangleFilesNumberedFromZero) {
  const auto dir = testing::scratch_dir("cli-switches-zen");
  const auto poly = write_two_squares(dir);
  const auto run =
      testing::run_command(mesh_run(poly, dir / "m.ele", "--triangle-switches pq30a0.02zen"));
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* ext : {".node", ".ele", ".edge", ".neigh"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("m") + ext))) << ext;
  }
  // Vertex 0 of the input is vertex 0 of the output (z, and no renumbering, as Triangle).
  const std::string node = read_file(dir / "m.node");
  EXPECT_NE(node.find("\n0 0 0"), std::string::npos) << node.substr(0, 80);
  const Mesh mesh = io::read_triangle_mesh(dir / "m.ele");
  const QualityStats stats = quality_stats(mesh);
  EXPECT_GE(stats.min_angle, 30.0 - 1e-9);
  EXPECT_LE(stats.max_area, 0.02 * (1 + 1e-12));
  if (const auto shared = testing::shared_dir()) {
    const auto check = testing::run_command(
        "python3 " + (*shared / "tools" / "meshcheck.py").string() +
        " --min-angle 30 --max-area 0.02 --poly " + poly.string() + " " + (dir / "m.ele").string());
    EXPECT_EQ(check.status, 0) << check.out << check.err;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliTriangleSwitches, BareAAppliesTheRegionalBoundsOfTheFile) {
  const auto dir = testing::scratch_dir("cli-switches-a");
  const auto poly = write_two_squares(dir);
  for (const char* name : {"with", "without"}) {
    const std::string switches = std::string(name) == "with" ? "pqa" : "pq";
    const auto run = testing::run_command(
        mesh_run(poly, dir / (std::string(name) + ".ele"), "--triangle-switches " + switches));
    ASSERT_EQ(run.status, 0) << run.err;
  }
  const auto with = largest_area_by_region(io::read_triangle_mesh(dir / "with.ele"));
  const auto without = largest_area_by_region(io::read_triangle_mesh(dir / "without.ele"));
  ASSERT_EQ(with.size(), 2u);
  EXPECT_LE(with.at(1), 0.005 * (1 + 1e-12));
  EXPECT_GT(without.at(1), 0.005);
  EXPECT_GT(with.at(2), 0.005);  // the right square has no bound
  std::filesystem::remove_all(dir);
}

TEST(CliTriangleSwitches, CurvedDomainsKeepTheNodesTheirCurvesNeed) {
  const auto dir = testing::scratch_dir("cli-switches-curved");
  const auto domain = testing::source_dir() / "examples" / "curved_domain.json";
  const auto run =
      testing::run_command(testing::cli_path().string() + " mesh --quiet " + domain.string() +
                           " --triangle-switches p -o " + (dir / "m.ele").string());
  ASSERT_EQ(run.status, 0) << run.err;
  const Mesh mesh = io::read_triangle_mesh(dir / "m.ele");
  // Six domain vertices; the arcs, the B-spline and the elliptic arc get nodes, the straight
  // bottom edge none, and without q nothing is added inside.
  EXPECT_GT(mesh.vertex_count(), 6u);
  for (const Point& p : mesh.points) EXPECT_FALSE(p.y == 0 && p.x > 0 && p.x < 10) << p.x;
  std::filesystem::remove_all(dir);
}

TEST(CliTriangleSwitches, ConflictsAreUsageErrorsAndWriteNothing) {
  const auto dir = testing::scratch_dir("cli-switches-conflict");
  const auto poly = write_two_squares(dir);
  const auto run = testing::run_command(
      mesh_run(poly, dir / "m.ele", "--triangle-switches pq30 --min-angle 25"));
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("error: --triangle-switches 'pq30' and --min-angle"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.ele"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m.node"));
  const auto refused =
      testing::run_command(mesh_run(poly, dir / "m.ele", "--triangle-switches pqD"));
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("switch D (conforming Delaunay)"), std::string::npos) << refused.err;
  std::filesystem::remove_all(dir);
}

TEST(CliTriangleSwitches, TriangulateTakesThePointSwitches) {
  const auto dir = testing::scratch_dir("cli-switches-triangulate");
  const auto input = testing::source_dir() / "tests" / "data" / "unit_square.node";
  const auto run =
      testing::run_command(testing::cli_path().string() + " triangulate " + input.string() +
                           " --triangle-switches zenC -o " + (dir / "t.ele").string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("check passed"), std::string::npos) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "t.edge"));
  EXPECT_TRUE(std::filesystem::exists(dir / "t.neigh"));
  EXPECT_EQ(read_file(dir / "t.ele").find("\n0 "), read_file(dir / "t.ele").find('\n'));
  const auto refused =
      testing::run_command(testing::cli_path().string() + " triangulate " + input.string() +
                           " --triangle-switches pq -o " + (dir / "u.ele").string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("switch p"), std::string::npos) << refused.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
