// End-to-end runs of `planemesh mesh` on the bundled examples: refinement and renumbering
// options, what they print, their exit codes, byte-identical output.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "planemesh/io/triangle_format.hpp"
#include "planemesh/quality.hpp"
#include "planemesh/renumber.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using testing::read_file;

std::string mesh_command(const std::string& example, const std::filesystem::path& out,
                         const std::string& options) {
  return testing::cli_path().string() + " mesh " +
         (testing::source_dir() / "examples" / example).string() + " -o " + out.string() + " " +
         options;
}

TEST(CliMesh, DefaultIsAGuaranteedQualityMesh) {
  const auto dir = testing::scratch_dir("cli-mesh-default");
  const auto run = testing::run_command(mesh_command("curved_domain.json", dir / "m.ele", ""));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("refinement"), std::string::npos) << run.err;
  EXPECT_TRUE(run.out.empty());
  const Mesh mesh = io::read_triangle_mesh(dir / "m.ele");
  const QualityStats stats = quality_stats(mesh);
  EXPECT_GT(stats.triangles, 500u);
  EXPECT_GE(stats.min_angle, 30.0 - 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(CliMesh, OutputIsByteIdenticalAcrossRuns) {
  const auto dir = testing::scratch_dir("cli-mesh-det");
  for (const char* name : {"a", "b"}) {
    const auto run = testing::run_command(mesh_command(
        "fig1_complex_domain.json", dir / (std::string(name) + ".ele"), "--quiet --renumber bfs"));
    ASSERT_EQ(run.status, 0) << run.err;
  }
  EXPECT_EQ(read_file(dir / "a.ele"), read_file(dir / "b.ele"));
  EXPECT_EQ(read_file(dir / "a.node"), read_file(dir / "b.node"));
  std::filesystem::remove_all(dir);
}

TEST(CliMesh, RenumberingReportsAndReducesTheProfile) {
  const auto dir = testing::scratch_dir("cli-mesh-renumber");
  const auto plain = testing::run_command(
      mesh_command("fig1_complex_domain.json", dir / "n.ele", "--renumber none"));
  ASSERT_EQ(plain.status, 0) << plain.err;
  const auto run = testing::run_command(
      mesh_command("fig1_complex_domain.json", dir / "r.ele", "--renumber rcm"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("matrix bandwidth"), std::string::npos) << run.err;
  const Mesh before = io::read_triangle_mesh(dir / "n.ele");
  const Mesh after = io::read_triangle_mesh(dir / "r.ele");
  EXPECT_EQ(before.triangles.size(), after.triangles.size());
  EXPECT_LT(matrix_profile(after).profile, matrix_profile(before).profile);
  std::filesystem::remove_all(dir);
}

TEST(CliMesh, CriterionModeRuns) {
  const auto dir = testing::scratch_dir("cli-mesh-criterion");
  const auto run = testing::run_command(mesh_command(
      "fig1_complex_domain.json", dir / "m.ele",
      "--criterion weighted --placement centroid --centroid-factor 1.1 --threshold 2.5"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_GT(io::read_triangle_mesh(dir / "m.ele").triangles.size(), 200u);
  std::filesystem::remove_all(dir);
}

TEST(CliMesh, BadRefinementOptionsAreUsageErrorsWithoutOutput) {
  const auto dir = testing::scratch_dir("cli-mesh-bad");
  for (const char* options :
       {"--criterion shiny", "--placement middle", "--min-angle 50", "--min-angle x",
        "--max-area 0", "--renumber fast", "--refine always", "--threshold -1"}) {
    const auto run =
        testing::run_command(mesh_command("fig1_complex_domain.json", dir / "m.ele", options));
    EXPECT_EQ(run.status, 2) << options << ": " << run.err;
    EXPECT_EQ(run.err.rfind("error: ", 0), 0u) << options << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.ele")) << options;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliMesh, StatisticsReportHasStagesAndRefinement) {
  const auto dir = testing::scratch_dir("cli-mesh-json");
  const auto run =
      testing::run_command(mesh_command("fig1_complex_domain.json", dir / "s.json", "--quiet"));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string report = read_file(dir / "s.json");
  for (const char* key : {"\"stages\"", "\"refinement\"", "\"renumbering\"", "\"alpha\""})
    EXPECT_NE(report.find(key), std::string::npos) << key << " in " << report;
  std::filesystem::remove_all(dir);
}

TEST(CliMesh, NodeLimitWarns) {
  const auto dir = testing::scratch_dir("cli-mesh-limit");
  const auto run = testing::run_command(
      mesh_command("fig1_complex_domain.json", dir / "m.ele", "--max-inner-nodes 5"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("warning: refinement stopped at the limit of 5"), std::string::npos)
      << run.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
