// `planemesh mesh` on open linework: an error that points at --convex-hull, and a mesh of the
// hull with it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "planemesh/io/triangle_format.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

std::string cli() {
  return testing::cli_path().string();
}

TEST(CliConvexHull, OpenLineworkNeedsTheOptionAndThenMeshesTheHull) {
  const auto dir = testing::scratch_dir("cli-hull");
  // Two open polylines among scattered vertices: no segment loop bounds a region.
  std::ofstream(dir / "lines.poly") << "7 2 0 0\n"
                                       "1 0 0\n2 4 0\n3 4 3\n4 0 3\n5 1 1\n6 3 2\n7 2 1.5\n"
                                       "3 0\n1 5 7\n2 7 6\n3 1 2\n"
                                       "0\n";
  const std::string input = (dir / "lines.poly").string();
  const std::string output = (dir / "out.ele").string();

  auto run = testing::run_command(cli() + " mesh " + input + " -o " + output);
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("error: nothing to mesh"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--convex-hull"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));

  run = testing::run_command(cli() + " mesh " + input + " --convex-hull -o " + output);
  ASSERT_EQ(run.status, 0) << run.err;
  const Mesh mesh = io::read_triangle_mesh(output);
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Point& p = mesh.points[t[0]];
    const Point& q = mesh.points[t[1]];
    const Point& r = mesh.points[t[2]];
    area += 0.5 * ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
  }
  EXPECT_NEAR(area, 12.0, 1e-12) << "the hull is the 4 x 3 rectangle";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
