// `planemesh renumber IN OUT`: a mesh read from any mesh format comes back renumbered, the same
// mesh up to the node order, with bandwidth and profile before and after on stderr; mistakes in
// the command line are usage errors that write nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "planemesh/io/gmsh_format.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/renumber.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using testing::read_file;

// A mesh of the Fig. 1 example in the input numbering, whose band is far from the best.
std::filesystem::path unnumbered_mesh(const std::filesystem::path& dir) {
  const auto out = dir / "in.ele";
  const auto run = testing::run_command(
      testing::cli_path().string() + " mesh --quiet " +
      (testing::source_dir() / "examples" / "fig1_complex_domain.json").string() +
      " --renumber none -o " + out.string());
  EXPECT_EQ(run.status, 0) << run.err;
  return out;
}

testing::CommandResult renumber_command(const std::string& arguments) {
  return testing::run_command(testing::cli_path().string() + " renumber " + arguments);
}

using PointTriangle = std::array<std::pair<double, double>, 3>;

// The triangles as point triples, each rotated to start at its smallest point.
std::multiset<PointTriangle> point_triangles(const Mesh& mesh) {
  std::multiset<PointTriangle> result;
  for (const auto& t : mesh.triangles) {
    PointTriangle corners;
    for (std::size_t k = 0; k < 3; ++k) corners[k] = {mesh.points[t[k]].x, mesh.points[t[k]].y};
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    result.insert(corners);
  }
  return result;
}

TEST(CliRenumber, RenumbersAndReportsBandAndProfile) {
  const auto dir = testing::scratch_dir("cli-renumber");
  const Mesh before = io::read_triangle_mesh(unnumbered_mesh(dir));
  const MatrixProfile old_profile = matrix_profile(before);
  for (const char* method : {"bfs", "bfs-distance", "rcm"}) {
    SCOPED_TRACE(method);
    const auto out = dir / (std::string(method) + ".ele");
    const auto run =
        renumber_command((dir / "in.ele").string() + " " + out.string() + " --renumber " + method);
    ASSERT_EQ(run.status, 0) << run.err;
    const Mesh after = io::read_triangle_mesh(out);
    const MatrixProfile new_profile = matrix_profile(after);
    EXPECT_LT(new_profile.bandwidth * 4, old_profile.bandwidth);
    EXPECT_LT(new_profile.profile * 2, old_profile.profile);
    char expected[200];
    std::snprintf(expected, sizeof expected, "matrix bandwidth %llu -> %llu, profile %llu -> %llu",
                  static_cast<unsigned long long>(old_profile.bandwidth),
                  static_cast<unsigned long long>(new_profile.bandwidth),
                  static_cast<unsigned long long>(old_profile.profile),
                  static_cast<unsigned long long>(new_profile.profile));
    EXPECT_NE(run.err.find(expected), std::string::npos) << expected << " in " << run.err;
    EXPECT_EQ(after.points.size(), before.points.size());
    EXPECT_EQ(point_triangles(after), point_triangles(before));
    EXPECT_EQ(after.segments.size(), before.segments.size());
  }
  // The library's renumbering of the same mesh, and bfs when no method is named.
  Mesh library = before;
  renumber(library, RenumberMethod::kBfs);
  const auto run = renumber_command((dir / "in.ele").string() + " " + (dir / "plain.ele").string());
  ASSERT_EQ(run.status, 0) << run.err;
  const Mesh plain = io::read_triangle_mesh(dir / "plain.ele");
  EXPECT_EQ(plain.points, library.points);
  EXPECT_EQ(plain.triangles, library.triangles);
  std::filesystem::remove_all(dir);
}

TEST(CliRenumber, ReadsAndWritesGmshMeshes) {
  const auto dir = testing::scratch_dir("cli-renumber-msh");
  const Mesh original = io::read_triangle_mesh(unnumbered_mesh(dir));
  const auto convert =
      testing::run_command(testing::cli_path().string() + " convert --quiet " +
                           (dir / "in.ele").string() + " " + (dir / "in.msh").string());
  ASSERT_EQ(convert.status, 0) << convert.err;
  const auto run = renumber_command("--quiet " + (dir / "in.msh").string() + " " +
                                    (dir / "out.msh").string() + " --renumber rcm");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  const Mesh after = io::read_gmsh(dir / "out.msh");
  EXPECT_EQ(point_triangles(after), point_triangles(original));
  EXPECT_LT(matrix_profile(after).profile, matrix_profile(original).profile);
  std::filesystem::remove_all(dir);
}

TEST(CliRenumber, NoneWritesTheMeshAsItWas) {
  const auto dir = testing::scratch_dir("cli-renumber-none");
  unnumbered_mesh(dir);
  const auto run = renumber_command((dir / "in.ele").string() + " " + (dir / "out.ele").string() +
                                    " --renumber none");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(read_file(dir / "out.ele"), read_file(dir / "in.ele"));
  EXPECT_EQ(read_file(dir / "out.node"), read_file(dir / "in.node"));
  std::filesystem::remove_all(dir);
}

TEST(CliRenumber, MistakesAreUsageErrorsWithoutOutput) {
  const auto dir = testing::scratch_dir("cli-renumber-bad");
  unnumbered_mesh(dir);
  const std::string in = (dir / "in.ele").string();
  const std::string out = (dir / "out.ele").string();
  for (const std::string& arguments :
       {in, in + " " + out + " --renumber fast", in + " " + out + " extra.ele",
        in + " " + (dir / "out.txt").string()}) {
    const auto run = renumber_command(arguments);
    EXPECT_EQ(run.status, 2) << arguments << ": " << run.err;
    EXPECT_EQ(run.err.rfind("error: ", 0), 0u) << arguments << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.ele")) << arguments;
  }
  const auto missing = renumber_command((dir / "missing.ele").string() + " " + out);
  // A file that cannot be read is no command-line mistake.
  EXPECT_NE(missing.status, 0) << missing.err;
  EXPECT_NE(missing.status, 2) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.ele"));
  std::filesystem::remove_all(dir);
}

TEST(CliRenumber, HelpNamesTheMethods) {
  const auto run = renumber_command("--help");
  EXPECT_EQ(run.status, 0);
  for (const char* name : {"bfs", "bfs-distance", "rcm", "none"}) {
    EXPECT_NE(run.out.find(name), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace planemesh
