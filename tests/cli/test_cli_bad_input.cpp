// Bad input through the command line, a handful of cases per reader: the run exits with 1 (the
// input cannot be meshed), prints nothing on stdout and an `error:` line naming the file and
// the place, and leaves the folder as it found it: no output file, partial or temporary. An
// output that cannot be written exits with 3; an input file that cannot be read is the input's
// problem and exits with 1 under every command.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "planemesh/io/gmsh_format.hpp"
#include "planemesh/mesh.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::set<std::string> folder_entries(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

struct CliCase {
  const char* name;
  std::string file;      // the input's name in the scratch folder
  std::string contents;  // its bytes
  std::string command;   // the arguments, with IN for the input and OUT for the output
  std::string position;  // what the error line says after "error: <folder>/<file>"
};

void expect_refused(const std::filesystem::path& dir, const CliCase& c) {
  SCOPED_TRACE(c.name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto input = dir / c.file;
  write_text(input, c.contents);
  std::string arguments = c.command;
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"IN", input.string()},
                                   {"OUT", (dir / "out").string()}}) {
    for (std::size_t at = arguments.find(key); at != std::string::npos;
         at = arguments.find(key, at + value.size())) {
      arguments.replace(at, key.size(), value);
    }
  }
  const auto run = testing::run_command(testing::cli_path().string() + " " + arguments);
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  const std::string error_line = "error: " + input.string() + c.position;
  EXPECT_THAT(run.err, HasSubstr(error_line)) << run.err;
  EXPECT_EQ(folder_entries(dir), std::set<std::string>{c.file});
}

std::string binary_msh_truncated_in_its_nodes() {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  const std::string file = io::format_gmsh(mesh, {io::GmshVersion::k41, true});
  return file.substr(0, file.find("$EndNodes") - 5);
}

TEST(CliBadInput, EveryReaderFailsWithThePlaceAndWritesNothing) {
  const std::string square_poly = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
  const std::vector<CliCase> cases = {
      {"json syntax", "d.json", "{\"vertices\": [[0, 0],\n [1, x]]}", "mesh --quiet IN -o OUT.ele",
       ":2:6: "},
      {"json reference", "d.json",
       "{\"vertices\": [[0, 0], [1, 0], [0, 1]],\n \"edges\": [{\"vertices\": [0, 3]}]}",
       "mesh --quiet IN -o OUT.ele -o OUT.svg", ":2:29: edges[0].vertices[1]: vertex 3"},
      {"json empty", "d.json", "", "mesh --quiet IN -o OUT.msh", ":1:1: "},
      {"poly segment out of range", "d.poly", square_poly + "1 0\n1 1 5\n0\n",
       "mesh --quiet IN -o OUT.ele", ":7:5: second endpoint of segment 1 is 5"},
      {"poly truncated", "d.poly", square_poly + "4 0\n1 1 2\n", "mesh --quiet IN -o OUT.poly",
       ":6:1: the header announces 4 segments"},
      {"poly huge count", "d.poly", "4000000000 2 0 0\n1 0 0\n", "mesh --quiet IN -o OUT.vtu",
       ":1:1: the header announces 4000000000 vertices"},
      {"geo unknown point", "d.geo", "Point(1) = {0, 0, 0};\nLine(1) = {1, 2};\n",
       "mesh --quiet IN -o OUT.ele", ":2:"},
      {"geo empty", "d.geo", "// nothing\n", "mesh --quiet IN -o OUT.ele", ":2:1: "},
      {"node nan", "p.node", "2 2 0 0\n1 0 0\n2 nan 1\n", "triangulate --quiet IN -o OUT.ele",
       ":3:3: expected the x coordinate of vertex 2"},
      {"node duplicate", "p.node", "2 2 0 0\n0 0 0\n0 1 1\n", "triangulate --quiet IN -o OUT.ele",
       ":3:1: "},
      {"point list word", "p.txt", "0 0\n1 zero\n", "triangulate --quiet IN -o OUT.svg",
       ":2:3: expected the y coordinate of point 2"},
      {"msh missing node", "m.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
       "$Elements\n1\n1 2 2 0 1 1 2 4\n$EndElements\n",
       "convert --quiet IN OUT.ele", ":12:15: element 1 refers to node 4"},
      {"msh binary truncated", "m.msh", binary_msh_truncated_in_its_nodes(),
       "renumber --quiet IN OUT.msh", ": byte offset "},
      {"msh for stats", "m.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4000000000 1 2\n",
       "stats IN", ":5:3: the header announces 4000000000 nodes"},
  };
  const auto dir = testing::scratch_dir("cli-bad-input");
  for (const CliCase& c : cases) expect_refused(dir, c);
  std::filesystem::remove_all(dir);
}

TEST(CliBadInput, BadElePairNamesTheEleFile) {
  const auto dir = testing::scratch_dir("cli-bad-ele");
  write_text(dir / "m.node", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");
  write_text(dir / "m.ele", "1 3 0\n1 1 2 4\n");
  const auto run =
      testing::run_command(testing::cli_path().string() + " convert --quiet " +
                           (dir / "m.ele").string() + " " + (dir / "out.msh").string());
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_TRUE(run.out.empty());
  EXPECT_THAT(run.err, HasSubstr("error: " + (dir / "m.ele").string() +
                                 ":2:7: third corner of triangle 1 is 4, out of range"));
  EXPECT_EQ(folder_entries(dir), (std::set<std::string>{"m.ele", "m.node"}));
  std::filesystem::remove_all(dir);
}

TEST(CliBadInput, InvalidDomainsNameTheirEdgesAndWriteNothing) {
  const auto dir = testing::scratch_dir("cli-bad-domain");
  write_text(dir / "bow.poly",
             "4 2 0 0\n0 0 0\n1 1 1\n2 1 0\n3 0 1\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n");
  const auto run =
      testing::run_command(testing::cli_path().string() + " mesh --quiet " +
                           (dir / "bow.poly").string() + " -o " + (dir / "out.ele").string());
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_TRUE(run.out.empty());
  EXPECT_THAT(run.err, StartsWith("error: invalid domain: 1 problem found\n"));
  // The segments of edges 0 and 2 are on lines 7 and 9 of the file.
  EXPECT_THAT(run.err, HasSubstr("error: " + (dir / "bow.poly").string() +
                                 ":7: [edge-crossing] edge 0 (vertices 0 -> 1) and edge 2 "
                                 "(vertices 2 -> 3) cross at (0.5, 0.5) (lines 7, 9)"));
  EXPECT_EQ(folder_entries(dir), std::set<std::string>{"bow.poly"});
  std::filesystem::remove_all(dir);
}

// Each domain reader gives validation the lines of its items: a repeated segment, a crossing
// after a vertex on an edge split it, in .poly, JSON and .geo files.
TEST(CliBadInput, DomainRuleViolationsNameTheLinesOfEveryReader) {
  const auto dir = testing::scratch_dir("cli-bad-domain-lines");
  struct Case {
    std::string file;
    std::string contents;
    std::vector<std::string> expected;  // the first follows "error: <file>"
  };
  const std::vector<Case> cases = {
      {"dup.poly",
       "# a square with its last side twice\n4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0\n"
       "1 1 2\n2 2 3\n3 3 4\n4 4 1\n\n5 1 4\n0\n",
       {":11: [duplicate-edge] edge 4 (vertices 0 -> 3) and edge 3 (vertices 3 -> 0)",
        "(lines 11, 13)\n"}},
      // Vertex 5 splits the first segment; the piece from it to vertex 2 crosses segment 5.
      {"split.poly",
       "6 2 0 0\n1 0 0\n2 2 0\n3 2 2\n4 0 2\n5 1 0\n6 1.5 -1\n5 0\n1 1 2\n2 2 3\n3 3 4\n"
       "4 4 1\n5 3 6\n0\n",
       {":9: [edge-crossing] edge 1 (vertices 4 -> 1) and edge 5 (vertices 2 -> 5)",
        "(lines 9, 13)\n"}},
      {"cross.json",
       "{\n  \"vertices\": [\n    {\"x\": 0, \"y\": 0},\n    {\"x\": 1, \"y\": 0},\n"
       "    {\"x\": 1, \"y\": 1},\n    {\"x\": 0, \"y\": 1}\n  ],\n  \"edges\": [\n"
       "    {\"vertices\": [0, 2]},\n    {\"vertices\": [1, 3]},\n    {\"vertices\": [1, 2]},\n"
       "    {\"vertices\": [3, 0]}\n  ]\n}\n",
       {":9: [edge-crossing] edge 0 (vertices 0 -> 2) and edge 1 (vertices 1 -> 3) cross at "
        "(0.5, 0.5) (lines 9, 10)\n"}},
      {"cross.geo",
       "Point(1) = {0, 0, 0};\nPoint(2) = {1, 0, 0};\nPoint(3) = {1, 1, 0};\n"
       "Point(4) = {0, 1, 0};\n// the diagonals\nLine(1) = {1, 3};\nLine(2) = {2, 4};\n",
       {":6: [edge-crossing] edge 0 (vertices 0 -> 2) and edge 1 (vertices 1 -> 3) cross at "
        "(0.5, 0.5) (lines 6, 7)\n"}},
  };
  for (const Case& c : cases) {
    write_text(dir / c.file, c.contents);
    const auto run =
        testing::run_command(testing::cli_path().string() + " mesh --quiet " +
                             (dir / c.file).string() + " -o " + (dir / "out.ele").string());
    EXPECT_EQ(run.status, 1) << c.file << "\n" << run.err;
    EXPECT_THAT(run.err, HasSubstr("error: " + (dir / c.file).string() + c.expected.front()))
        << c.file;
    for (std::size_t i = 1; i < c.expected.size(); ++i)
      EXPECT_THAT(run.err, HasSubstr(c.expected[i])) << c.file;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.ele")) << c.file;
  }
  std::filesystem::remove_all(dir);
}

// Triangle ignores a hole point outside every region, and so does the tool, with a warning.
TEST(CliBadInput, HoleOutsideEverythingIsAWarning) {
  const auto dir = testing::scratch_dir("cli-bad-hole");
  write_text(dir / "h.poly",
             "4 2 0 0\n0 0 0\n1 4 0\n2 4 4\n3 0 4\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n1\n0 9 9\n");
  const auto run =
      testing::run_command(testing::cli_path().string() + " mesh " + (dir / "h.poly").string() +
                           " -o " + (dir / "out.ele").string());
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("warning: " + (dir / "h.poly").string() +
                                 ":12: hole point 0 at (9, 9) lies outside every region"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out.ele"));
  std::filesystem::remove_all(dir);
}

TEST(CliBadInput, UnreadableInputExitsOneUnderEveryCommand) {
  const auto dir = testing::scratch_dir("cli-unreadable");
  const std::string missing = (dir / "missing").string();
  const std::string out = (dir / "out").string();
  for (const std::string& arguments :
       {"mesh " + missing + ".json -o " + out + ".ele",
        "triangulate " + missing + ".node -o " + out + ".ele", "stats " + missing + ".msh",
        "convert " + missing + ".msh " + out + ".ele",
        "renumber " + missing + ".msh " + out + ".msh",
        "renumber " + missing + ".ele " + out + ".ele"}) {
    SCOPED_TRACE(arguments);
    const auto run = testing::run_command(testing::cli_path().string() + " " + arguments);
    EXPECT_EQ(run.status, 1) << run.err;
    EXPECT_THAT(run.err, StartsWith("error: cannot "));
    EXPECT_TRUE(folder_entries(dir).empty());
  }
  std::filesystem::remove_all(dir);
}

TEST(CliBadInput, UnwritableOutputExitsThree) {
  const auto dir = testing::scratch_dir("cli-unwritable");
  write_text(dir / "p.node", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");
  const auto run = testing::run_command(testing::cli_path().string() + " triangulate --quiet " +
                                        (dir / "p.node").string() + " -o " +
                                        (dir / "no-such-folder" / "out.ele").string());
  EXPECT_EQ(run.status, 3) << run.err;
  EXPECT_THAT(run.err, StartsWith("error: cannot "));
  EXPECT_EQ(folder_entries(dir), std::set<std::string>{"p.node"});
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
