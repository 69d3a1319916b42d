// End-to-end runs of `planemesh mesh --order 2`: the 6-node files it writes, read back by our
// readers, by `planemesh stats`, and by Gmsh and meshio when they are installed (those checks
// skip otherwise), and the refusals of the option.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "planemesh/io/gmsh_format.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/predicates.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using ::testing::HasSubstr;

testing::CommandResult run(const std::string& arguments) {
  return testing::run_command(testing::cli_path().string() + " " + arguments);
}

std::string curved_domain() {
  return (testing::source_dir() / "examples" / "curved_domain.json").string();
}

bool have_gmsh() {
  return testing::run_command("command -v gmsh").status == 0;
}

const std::optional<std::string>& meshio_python() {
  static const std::optional<std::string> python = testing::python_with_module("meshio");
  return python;
}

void expect_second_order(const Mesh& mesh) {
  ASSERT_EQ(mesh.order(), 2);
  ASSERT_EQ(mesh.midside_nodes.size(), mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& c = mesh.triangles[t];
    const auto& m = mesh.midside_nodes[t];
    ASSERT_EQ(quadratic_jacobian_sign({mesh.points[c[0]], mesh.points[c[1]], mesh.points[c[2]],
                                       mesh.points[m[0]], mesh.points[m[1]], mesh.points[m[2]]}),
              Sign::kPositive)
        << "triangle " << t;
  }
  for (const MeshSegment& s : mesh.segments) ASSERT_NE(s.midside, kInvalid);
}

class CliOrder2 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(testing::scratch_dir("cli-order2"));
    result_ = new testing::CommandResult(run("mesh " + curved_domain() + " --order 2 -o " +
                                             path("m.msh") + " -o " + path("m.vtu") + " -o " +
                                             path("m.ele") + " -o " + path("m.poly")));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete result_;
    delete dir_;
  }
  static std::string path(const std::string& name) { return (*dir_ / name).string(); }
  static const testing::CommandResult& result() { return *result_; }

 private:
  static inline std::filesystem::path* dir_ = nullptr;
  static inline testing::CommandResult* result_ = nullptr;
};

TEST_F(CliOrder2, WritesSixNodeTrianglesThatReadBack) {
  ASSERT_EQ(result().status, 0) << result().err;
  EXPECT_THAT(result().err, HasSubstr("curvilinear elements"));
  EXPECT_THAT(result().err, HasSubstr("on curves, 0 moved"));
  const Mesh msh = io::read_gmsh(path("m.msh"));
  expect_second_order(msh);
  const Mesh triangle = io::read_triangle_mesh(path("m"));
  expect_second_order(triangle);
  EXPECT_EQ(triangle.points, msh.points);
  EXPECT_EQ(triangle.triangles, msh.triangles);
  EXPECT_EQ(triangle.midside_nodes, msh.midside_nodes);
  std::ifstream ele(path("m.ele"));
  std::size_t count = 0;
  int nodes = 0;
  ele >> count >> nodes;
  EXPECT_EQ(count, msh.triangles.size());
  EXPECT_EQ(nodes, 6);
}

TEST_F(CliOrder2, StatsReadsTheSecondOrderMsh) {
  ASSERT_EQ(result().status, 0) << result().err;
  const auto stats = run("stats " + path("m.msh"));
  ASSERT_EQ(stats.status, 0) << stats.err;
  const Mesh mesh = io::read_gmsh(path("m.msh"));
  EXPECT_THAT(stats.out, HasSubstr(std::to_string(mesh.triangles.size())));
}

TEST_F(CliOrder2, GmshChecksEveryVariant) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed: the Gmsh checks are skipped";
  for (const std::string variant : {"--msh-version 4.1", "--msh-version 4.1 --msh-binary",
                                    "--msh-version 2.2", "--msh-version 2.2 --msh-binary"}) {
    SCOPED_TRACE(variant);
    const std::string file = path("v.msh");
    const auto made =
        run("mesh " + curved_domain() + " --order 2 --quiet " + variant + " -o " + file);
    ASSERT_EQ(made.status, 0) << made.err;
    const Mesh mesh = io::read_gmsh(file);
    expect_second_order(mesh);
    const auto check = testing::run_command("gmsh -check " + file);
    EXPECT_EQ(check.status, 0) << check.out << check.err;
    EXPECT_THAT(check.out + check.err, ::testing::Not(HasSubstr("Error")));
    EXPECT_THAT(check.out + check.err, ::testing::Not(HasSubstr("Warning")));
    EXPECT_THAT(check.out, HasSubstr(std::to_string(mesh.points.size()) + " nodes"));
    EXPECT_THAT(check.out, HasSubstr(std::to_string(mesh.triangles.size() + mesh.segments.size()) +
                                     " elements"));
  }
}

TEST_F(CliOrder2, MeshioReadsTheVtuAndTheMsh) {
  ASSERT_EQ(result().status, 0) << result().err;
  if (!meshio_python()) {
    GTEST_SKIP() << "python3 with meshio is not installed (Debian: python3-meshio): the meshio "
                    "checks are skipped";
  }
  std::ofstream(path("counts.py"))
      << "import sys, meshio\n"
         "m = meshio.read(sys.argv[1])\n"
         "count = lambda kind: sum(len(c.data) for c in m.cells if c.type == kind)\n"
         "print('counts:', len(m.points), count('triangle6'), count('line3'))\n";
  const Mesh mesh = io::read_gmsh(path("m.msh"));
  const std::string points = std::to_string(mesh.points.size());
  const std::string triangles = std::to_string(mesh.triangles.size());
  const auto counts = [&](const std::string& file) {
    const auto read = testing::run_command(*meshio_python() + " " + path("counts.py") + " " + file);
    EXPECT_EQ(read.status, 0) << read.err;
    return read.out;
  };
  EXPECT_THAT(counts(path("m.msh")), HasSubstr("counts: " + points + " " + triangles + " " +
                                               std::to_string(mesh.segments.size())));
  EXPECT_THAT(counts(path("m.vtu")), HasSubstr("counts: " + points + " " + triangles + " 0"));
}

TEST(CliOrder2Options, RefusesOtherOrdersAndKeepsTheInsertionOrderNames) {
  const auto dir = testing::scratch_dir("cli-order2-options");
  const std::string out = (dir / "m.msh").string();
  const auto three = run("mesh " + curved_domain() + " --order 3 -o " + out);
  EXPECT_EQ(three.status, 2);
  EXPECT_THAT(three.err, HasSubstr("--order"));
  const auto hilbert = run("mesh " + curved_domain() + " --order hilbert --quiet -o " + out);
  EXPECT_EQ(hilbert.status, 0) << hilbert.err;
  EXPECT_EQ(io::read_gmsh(out).order(), 1);
  const auto both =
      run("mesh " + curved_domain() + " --order 2 --insertion-order random --quiet -o " + out);
  EXPECT_EQ(both.status, 0) << both.err;
  EXPECT_EQ(io::read_gmsh(out).order(), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
