// End-to-end runs of the output formats: `mesh` and `triangulate` writing .msh, .vtu and .json,
// `stats` on our meshes and on Gmsh files, `convert`, and the refusals. When Gmsh or Python's
// meshio is installed, the files are also loaded by them; otherwise those tests skip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "planemesh/io/gmsh_format.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/predicates.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using testing::read_file;

using ::testing::HasSubstr;
using ::testing::StartsWith;
using Json = nlohmann::json;

std::string cli() {
  return testing::cli_path().string();
}

std::string example(const std::string& name) {
  return (testing::source_dir() / "examples" / name).string();
}

testing::CommandResult run(const std::string& arguments) {
  return testing::run_command(cli() + " " + arguments);
}

void expect_same_mesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t v = 0; v < a.points.size(); ++v) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.points[v].x),
              std::bit_cast<std::uint64_t>(b.points[v].x));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(a.points[v].y),
              std::bit_cast<std::uint64_t>(b.points[v].y));
  }
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_regions, b.triangle_regions);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    EXPECT_EQ(a.segments[s].a, b.segments[s].a);
    EXPECT_EQ(a.segments[s].b, b.segments[s].b);
    EXPECT_EQ(a.segments[s].marker, b.segments[s].marker);
  }
}

// The Fig. 1 mesh in every output format, written once for the tests of this file.
class CliFormats : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(testing::scratch_dir("cli-formats"));
    const auto result = run("mesh " + example("fig1_complex_domain.json") + " --quiet -o " +
                            path("m.ele") + " -o " + path("m.poly") + " -o " + path("m.msh") +
                            " -o " + path("m.vtu") + " -o " + path("m.json"));
    ASSERT_EQ(result.status, 0) << result.err;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::string path(const std::string& name) { return (*dir_ / name).string(); }

 private:
  static std::filesystem::path* dir_;
};
std::filesystem::path* CliFormats::dir_ = nullptr;

TEST_F(CliFormats, MeshWritesMshVtuAndJsonOfTheSameMesh) {
  const Mesh triangle = io::read_triangle_mesh(path("m.ele"));
  const Mesh gmsh = io::read_gmsh(path("m.msh"));
  ASSERT_EQ(gmsh.points.size(), triangle.points.size());
  for (std::size_t v = 0; v < gmsh.points.size(); ++v) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(gmsh.points[v].x),
              std::bit_cast<std::uint64_t>(triangle.points[v].x));
  }
  EXPECT_EQ(gmsh.triangles, triangle.triangles);
  EXPECT_EQ(gmsh.segments.size(), triangle.segments.size()) << "the segments of m.poly";
  EXPECT_GT(gmsh.segments.size(), 100u);

  EXPECT_THAT(read_file(path("m.vtu")),
              HasSubstr("NumberOfCells=\"" + std::to_string(triangle.triangles.size()) + "\""));
  const Json json = Json::parse(read_file(path("m.json")));
  EXPECT_EQ(json["triangles"], triangle.triangles.size());
  EXPECT_EQ(json["segments"], gmsh.segments.size());
  EXPECT_GE(json["angle_degrees"]["min"].get<double>(), 30.0 - 1e-9);
}

TEST_F(CliFormats, MshVersionAndEncodingFollowTheFlags) {
  const auto dir = testing::scratch_dir("cli-formats-flags");
  const Mesh reference = io::read_gmsh(path("m.msh"));
  for (const char* flags : {"--msh-version 2.2", "--msh-binary", "--msh-version 2.2 --msh-binary",
                            "--msh-version 4.1"}) {
    SCOPED_TRACE(flags);
    const auto out = (dir / "f.msh").string();
    const auto result = run("convert " + path("m.msh") + " " + out + " --quiet " + flags);
    ASSERT_EQ(result.status, 0) << result.err;
    const std::string version = std::string(flags).find("2.2") != std::string::npos ? "2.2" : "4.1";
    const std::string type = std::string(flags).find("binary") != std::string::npos ? "1" : "0";
    EXPECT_THAT(read_file(out), StartsWith("$MeshFormat\n" + version + " " + type + " 8\n"));
    expect_same_mesh(io::read_gmsh(out), reference);
  }
  const auto result = run("mesh " + example("fig1_complex_domain.json") + " --quiet -o " +
                          (dir / "b.msh").string() + " --msh-version 2.2 --msh-binary");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_THAT(read_file(dir / "b.msh"), StartsWith("$MeshFormat\n2.2 1 8\n"));
  expect_same_mesh(io::read_gmsh(dir / "b.msh"), reference);
  std::filesystem::remove_all(dir);
}

TEST(CliFormatsTriangulate, WritesTheNewFormats) {
  const auto dir = testing::scratch_dir("cli-formats-tri");
  const auto result = run("triangulate " + example("points/sunflower.node") + " --quiet -o " +
                          (dir / "t.msh").string() + " -o " + (dir / "t.vtu").string() + " -o " +
                          (dir / "t.json").string() + " --msh-binary");
  ASSERT_EQ(result.status, 0) << result.err;
  const Mesh mesh = io::read_gmsh(dir / "t.msh");
  EXPECT_GT(mesh.triangles.size(), 100u);
  EXPECT_EQ(mesh.triangle_regions, std::vector<int>(mesh.triangles.size(), 0));
  EXPECT_EQ(Json::parse(read_file(dir / "t.json"))["triangles"], mesh.triangles.size());
  EXPECT_THAT(read_file(dir / "t.vtu"), HasSubstr("Name=\"alpha_quality\""));
  std::filesystem::remove_all(dir);
}

TEST_F(CliFormats, StatsGivesTheSameNumbersForEveryFileOfAMesh) {
  const auto ele = run("stats " + path("m.ele") + " --json");
  const auto msh = run("stats " + path("m.msh") + " --json");
  ASSERT_EQ(ele.status, 0) << ele.err;
  ASSERT_EQ(msh.status, 0) << msh.err;
  Json from_ele = Json::parse(ele.out);
  Json from_msh = Json::parse(msh.out);
  // The .ele/.node pair carries the segments through m.poly, regions as attributes.
  for (Json* json : {&from_ele, &from_msh}) json->erase("regions");
  EXPECT_EQ(from_ele, from_msh);
  Json written = Json::parse(read_file(path("m.json")));
  // planemesh mesh adds what only the run knows: its stages, refinement, improvement and
  // renumbering.
  for (const char* key : {"stages", "refinement", "improvement", "renumbering"}) {
    EXPECT_TRUE(written.contains(key)) << key;
    written.erase(key);
  }
  written.erase("regions");
  EXPECT_EQ(from_msh, written) << "-o FILE.json and planemesh stats --json agree";

  const auto text = run("stats " + path("m.ele"));
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("triangles         " + from_ele["triangles"].dump() + "\n"));
  EXPECT_THAT(text.out, HasSubstr("angles            min "));
  EXPECT_THAT(text.out, HasSubstr("  [50, 60]"));
  EXPECT_THAT(text.out, HasSubstr("  11+"));
}

TEST_F(CliFormats, ConvertWritesAnyReadableMeshInAnyFormat) {
  const auto dir = testing::scratch_dir("cli-formats-convert");
  const Mesh reference = io::read_gmsh(path("m.msh"));
  auto result = run("convert " + path("m.msh") + " " + (dir / "c.ele").string());
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_THAT(result.err, HasSubstr("wrote "));
  const Mesh back = io::read_triangle_mesh(dir / "c.ele");
  EXPECT_EQ(back.triangles, reference.triangles);
  EXPECT_EQ(back.triangle_regions, reference.triangle_regions);

  result = run("convert " + path("m.ele") + " " + (dir / "c.msh").string() + " --quiet");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  EXPECT_EQ(io::read_gmsh(dir / "c.msh").triangles, reference.triangles);
  for (const char* out : {"c.vtu", "c.svg", "c.json", "c.poly"}) {
    result = run("convert " + (dir / "c.msh").string() + " " + (dir / out).string() + " --quiet");
    EXPECT_EQ(result.status, 0) << out << ": " << result.err;
    EXPECT_TRUE(std::filesystem::exists(dir / out)) << out;
  }
  std::filesystem::remove_all(dir);
}

TEST_F(CliFormats, BadNamesAndFlagsAreUsageErrorsWithoutOutput) {
  const auto dir = testing::scratch_dir("cli-formats-bad");
  const auto out = [&](const char* name) { return (dir / name).string(); };
  for (const std::string& arguments :
       {"mesh " + example("fig1_complex_domain.json") + " -o " + out("m.ele") + " -o " +
            out("m.stl"),
        "mesh " + example("fig1_complex_domain.json") + " -o " + out("m.msh") + " --msh-version 3",
        "triangulate " + example("points/sunflower.node") + " -o " + out("m.vtk"),
        "convert " + path("m.msh") + " " + out("m.stl"), "convert " + path("m.msh"),
        "stats " + path("m.vtu"), "stats " + path("m.msh") + " " + path("m.ele"),
        "stats " + path("m.msh") + " --msh-binary"}) {
    SCOPED_TRACE(arguments);
    const auto result = run(arguments);
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_THAT(result.err, StartsWith("error: "));
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << "no output is written";
  }
  std::filesystem::remove_all(dir);
}

TEST(CliFormatsInput, UnreadableMshNamesFileAndLine) {
  const auto dir = testing::scratch_dir("cli-formats-input");
  std::ofstream(dir / "bad.msh") << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n"
                                    "2 1 0 1\n1\n0 zero 0\n$EndNodes\n";
  const auto result = run("stats " + (dir / "bad.msh").string());
  EXPECT_EQ(result.status, 1);
  EXPECT_THAT(result.err, StartsWith("error: " + (dir / "bad.msh").string() +
                                     ":8:3: expected the y coordinate of node 1"));
  std::filesystem::remove_all(dir);
}

// -------------------------------------------------------------------------------------------
// External validation

bool have_gmsh() {
  return testing::run_command("command -v gmsh").status == 0;
}

const std::optional<std::string>& meshio_python() {
  static const std::optional<std::string> python = testing::python_with_module("meshio");
  return python;
}

constexpr io::GmshOptions kVariants[] = {{io::GmshVersion::k41, false},
                                         {io::GmshVersion::k41, true},
                                         {io::GmshVersion::k22, false},
                                         {io::GmshVersion::k22, true}};

std::string variant_file(const io::GmshOptions& options) {
  return std::string(options.version == io::GmshVersion::k41 ? "v41" : "v22") +
         (options.binary ? "b" : "a") + ".msh";
}

TEST_F(CliFormats, GmshChecksAndResavesOurFiles) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed: the Gmsh checks are skipped";
  const auto dir = testing::scratch_dir("cli-formats-gmsh");
  const Mesh mesh = io::read_gmsh(path("m.msh"));
  for (const io::GmshOptions& options : kVariants) {
    const auto file = dir / variant_file(options);
    SCOPED_TRACE(file.filename().string());
    io::write_gmsh(file, mesh, options);
    const auto check = testing::run_command("gmsh -check " + file.string());
    EXPECT_EQ(check.status, 0) << check.out << check.err;
    EXPECT_THAT(check.out + check.err, ::testing::Not(HasSubstr("Error")));
    EXPECT_THAT(check.out + check.err, ::testing::Not(HasSubstr("Warning")));
    EXPECT_THAT(check.out, HasSubstr(std::to_string(mesh.points.size()) + " nodes"));
    EXPECT_THAT(check.out, HasSubstr(std::to_string(mesh.triangles.size() + mesh.segments.size()) +
                                     " elements"));
    // Gmsh's own binary 4.1 keeps node and element tags and every bit of the coordinates.
    const auto resaved = dir / "resaved.msh";
    const auto save = testing::run_command("gmsh " + file.string() +
                                           " -save -format msh41 -bin -o " + resaved.string());
    ASSERT_EQ(save.status, 0) << save.out << save.err;
    expect_same_mesh(io::read_gmsh(resaved), mesh);
  }
  std::filesystem::remove_all(dir);
}

TEST(CliFormatsGmsh, ReadsWhatGmshWritesInEveryVariant) {
  if (!have_gmsh()) GTEST_SKIP() << "gmsh is not installed: the Gmsh checks are skipped";
  const auto dir = testing::scratch_dir("cli-formats-gmsh-read");
  const auto geo = testing::source_dir() / "tests" / "data" / "geo_two_materials.geo";
  std::vector<Mesh> meshes;
  for (const char* format : {"msh41", "msh41 -bin", "msh22", "msh22 -bin"}) {
    SCOPED_TRACE(format);
    const auto file = dir / "g.msh";
    const auto made = testing::run_command("gmsh -2 " + geo.string() + " -format " + format +
                                           " -o " + file.string());
    ASSERT_EQ(made.status, 0) << made.out << made.err;
    meshes.push_back(io::read_gmsh(file));
    const Mesh& mesh = meshes.back();
    EXPECT_GT(mesh.triangles.size(), 0u);
    // The right square is drawn clockwise: its triangles come back counter-clockwise.
    for (const auto& t : mesh.triangles) {
      ASSERT_EQ(orient2d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]), Sign::kPositive);
    }
    EXPECT_THAT(mesh.triangle_regions, ::testing::Each(::testing::AnyOf(1, 2)));
    const auto stats = run("stats " + file.string() + " --json");
    ASSERT_EQ(stats.status, 0) << stats.err;
    EXPECT_EQ(Json::parse(stats.out)["regions"], 2);
    EXPECT_GT(Json::parse(stats.out)["alpha"]["min"].get<double>(), 0.0);
  }
  for (std::size_t i = 1; i < meshes.size(); ++i) {
    EXPECT_EQ(meshes[i].triangles, meshes[0].triangles) << "variant " << i;
    EXPECT_EQ(meshes[i].triangle_regions, meshes[0].triangle_regions) << "variant " << i;
  }
  std::filesystem::remove_all(dir);
}

TEST_F(CliFormats, MeshioReadsOurFiles) {
  if (!meshio_python()) {
    GTEST_SKIP() << "python3 with meshio is not installed (Debian: python3-meshio): the meshio "
                    "checks are skipped";
  }
  const auto dir = testing::scratch_dir("cli-formats-meshio");
  std::ofstream(dir / "counts.py")
      << "import sys, meshio\n"
         "m = meshio.read(sys.argv[1])\n"
         "count = lambda kind: sum(len(c.data) for c in m.cells if c.type == kind)\n"
         "print('counts:', len(m.points), count('triangle'), count('line'),\n"
         "      ','.join(sorted(m.cell_data)), ','.join(sorted(m.point_data)))\n";
  const Mesh mesh = io::read_gmsh(path("m.msh"));
  const std::string counts =
      std::to_string(mesh.points.size()) + " " + std::to_string(mesh.triangles.size()) + " ";
  // The line the script prints: meshio may print other lines of its own.
  const auto read = [&](const std::filesystem::path& file) {
    const auto result = testing::run_command(*meshio_python() + " " + (dir / "counts.py").string() +
                                             " " + file.string());
    EXPECT_EQ(result.status, 0) << result.err;
    const std::size_t start = result.out.find("counts: ");
    if (start == std::string::npos) return result.out;
    return result.out.substr(start + 8, result.out.find('\n', start) - start - 8);
  };
  for (const io::GmshOptions& options : kVariants) {
    const auto file = dir / variant_file(options);
    io::write_gmsh(file, mesh, options);
    EXPECT_THAT(read(file), StartsWith(counts + std::to_string(mesh.segments.size()) +
                                       " gmsh:geometrical,gmsh:physical"))
        << file.filename();
  }
  EXPECT_EQ(read(path("m.vtu")),
            counts + "0 alpha_quality,min_angle_degrees,region boundary_marker");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
