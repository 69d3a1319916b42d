// End-to-end runs of `planemesh triangulate`: the files it writes, what it says, its exit codes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "planemesh/io/triangle_format.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using testing::read_file;

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string node_text(const std::vector<Point>& points, int first_index) {
  std::ostringstream text;
  text.precision(17);
  text << points.size() << " 2 0 0\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    text << i + first_index << ' ' << points[i].x << ' ' << points[i].y << '\n';
  }
  return text.str();
}

std::string cli() {
  return testing::cli_path().string();
}

TEST(CliTriangulate, WritesNodeAndEleThatReadBackAsTheDelaunayMesh) {
  const auto dir = testing::scratch_dir("cli-tri");
  const auto points = testing::random_points(2000, 3);
  write_file(dir / "in.node", node_text(points, 0));
  const auto run = testing::run_command(cli() + " triangulate " + (dir / "in.node").string() +
                                        " -o " + (dir / "out.ele").string() + " --check");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("check passed"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("insertion"), std::string::npos) << "per-stage timing on stderr";
  EXPECT_TRUE(run.out.empty()) << "stdout is kept for data";

  const Mesh mesh = io::read_triangle_mesh(dir / "out.ele");
  ASSERT_EQ(mesh.points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    ASSERT_EQ(mesh.points[i], points[i]) << "order and bits kept";
  EXPECT_EQ(read_file(dir / "out.node").substr(0, 10), read_file(dir / "in.node").substr(0, 10));
  EXPECT_GT(mesh.triangles.size(), 3900u);
  std::filesystem::remove_all(dir);
}

TEST(CliTriangulate, OutputIsByteIdenticalAcrossRunsAndAlgorithms) {
  const auto dir = testing::scratch_dir("cli-det");
  write_file(dir / "in.node", node_text(testing::random_points(3000, 9), 1));
  for (const std::string variant :
       {"--order random --seed 5", "--insertion-order brio --seed 5 --algorithm flip"}) {
    const std::string base =
        cli() + " triangulate --quiet " + (dir / "in.node").string() + " " + variant;
    ASSERT_EQ(testing::run_command(base + " -o " + (dir / "a.ele").string()).status, 0);
    ASSERT_EQ(testing::run_command(base + " -o " + (dir / "b.ele").string()).status, 0);
    EXPECT_EQ(read_file(dir / "a.ele"), read_file(dir / "b.ele")) << variant;
    EXPECT_EQ(read_file(dir / "a.node"), read_file(dir / "b.node")) << variant;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliTriangulate, PlainPointListsAndSvgPictures) {
  const auto dir = testing::scratch_dir("cli-xy");
  write_file(dir / "in.txt", "# three points and a fourth\n0 0\n1 0\n0 1\n\n1 1\n");
  const auto run =
      testing::run_command(cli() + " triangulate " + (dir / "in.txt").string() + " -o " +
                           (dir / "out.node").string() + " -o " + (dir / "out.svg").string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(io::read_triangle_mesh(dir / "out.node").triangles.size(), 2u);
  EXPECT_NE(read_file(dir / "out.svg").find("<svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(CliTriangulate, ErrorsNameTheProblemAndLeaveNoOutput) {
  const auto dir = testing::scratch_dir("cli-err");
  write_file(dir / "line.node", "3 2 0 0\n1 0 0\n2 1 1\n3 2 2\n");
  write_file(dir / "bad.node", "3 2 0 0\n1 0 0\n2 1 x\n3 2 2\n");
  const std::string out = " -o " + (dir / "out.ele").string();

  auto run = testing::run_command(cli() + " triangulate " + (dir / "line.node").string() + out);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("error: no triangle: all 3 distinct points are collinear"),
            std::string::npos)
      << run.err;

  run = testing::run_command(cli() + " triangulate " + (dir / "bad.node").string() + out);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("bad.node:3:"), std::string::npos) << "file and line named: " << run.err;

  run = testing::run_command(cli() + " triangulate " + (dir / "missing.node").string() + out);
  EXPECT_NE(run.status, 0);
  EXPECT_NE(run.err.find("error:"), std::string::npos);

  run = testing::run_command(cli() + " triangulate " + (dir / "line.node").string() +
                             " --order sideways" + out);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("--order"), std::string::npos) << run.err;

  run = testing::run_command(cli() + " triangulate " + (dir / "line.node").string() + " -o " +
                             (dir / "x.vtk").string());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("x.vtk"), std::string::npos) << run.err;

  EXPECT_FALSE(std::filesystem::exists(dir / "out.ele"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.node"));
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const auto name = entry.path().filename().string();
    EXPECT_TRUE(name == "line.node" || name == "bad.node") << "left behind: " << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliTriangulate, IndependentCheckerAcceptsTheConvexHullMesh) {
  const auto shared = testing::shared_dir();
  if (!shared) GTEST_SKIP() << "../shared (mesh checker) is not beside the checkout";
  const auto dir = testing::scratch_dir("cli-meshcheck");
  auto points = testing::random_points(1500, 17);
  for (const Point& p : testing::grid_points(20, 20, 0.05)) points.push_back(p);
  std::string poly = node_text(points, 1) + "0 0\n0\n";
  write_file(dir / "in.poly", poly);
  auto run = testing::run_command(cli() + " triangulate --quiet " + (dir / "in.poly").string() +
                                  " -o " + (dir / "out.ele").string());
  ASSERT_EQ(run.status, 0) << run.err;
  run = testing::run_command("python3 " + (*shared / "tools" / "meshcheck.py").string() +
                             " --poly " + (dir / "in.poly").string() + " --convex-hull " +
                             (dir / "out.ele").string());
  EXPECT_EQ(run.status, 0) << run.out << run.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
