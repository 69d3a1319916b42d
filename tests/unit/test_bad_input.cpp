// Bad input for every reader, table by table: empty and truncated files, wrong counts, references
// out of range (as the file numbers them, from 0 or 1), NaN and infinite numbers, non-numeric
// fields, duplicate ids, counts no file of that size could hold, and, for domains, the rules of
// validate(). Each case names the error code and the parts of the message that locate the
// problem: the item and its position (line and column for text, byte offset for binary).
// Headers that claim more items than the file can hold must fail before any large allocation:
// a replacement operator new records the largest request made while such a case is read.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_json.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "planemesh/io/gmsh_format.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/predicates.hpp"
#include "planemesh/repair.hpp"
#include "support/test_support.hpp"

namespace {

std::atomic<std::size_t> largest_request{0};

void* allocate(std::size_t bytes) {
  std::size_t seen = largest_request.load(std::memory_order_relaxed);
  while (bytes > seen && !largest_request.compare_exchange_weak(seen, bytes)) {
  }
  if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t bytes) {
  return allocate(bytes);
}
void* operator new[](std::size_t bytes) {
  return allocate(bytes);
}
// The nothrow forms too (std::stable_sort's buffer uses them): every form that reaches the
// deletes below must come from malloc.
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace planemesh {
namespace {

using ::testing::HasSubstr;

struct BadCase {
  const char* name;
  std::string text;
  std::vector<std::string> expected;  // substrings of the message, position first
  ErrorCode code = ErrorCode::kParse;
};

// Parses every case, which must throw an Error of its code whose message holds every expected
// piece; returns the number of cases run.
std::size_t expect_rejected(const std::vector<BadCase>& cases,
                            const std::function<void(const std::string&)>& parse) {
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      parse(c.text);
      ADD_FAILURE() << "accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), c.code) << error.what();
      for (const std::string& piece : c.expected) {
        EXPECT_THAT(error.what(), HasSubstr(piece));
      }
    }
  }
  return cases.size();
}

// Parses `text`, which must be refused, and returns the largest single allocation request made
// meanwhile and the processor time taken.
struct Footprint {
  std::size_t largest_allocation;
  double cpu_seconds;
};
Footprint footprint_of_refusal(const std::function<void()>& parse) {
  largest_request = 0;
  const std::clock_t start = std::clock();
  EXPECT_THROW(parse(), Error);
  return {largest_request.load(), static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC};
}

constexpr std::size_t kSmallAllocation = std::size_t{1} << 20;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// ---------------------------------------------------------------------------------------------
// Triangle .node

TEST(BadInput, NodeFiles) {
  const std::vector<BadCase> cases = {
      {"empty", "", {"in.node:1:1: unexpected end of file", "header"}},
      {"comments only", "# no header\n\n", {"in.node:3:1: unexpected end of file"}},
      {"header only", "2 2 0 0\n", {"in.node:1:1:", "announces 2 vertices", "at most 0"}},
      {"truncated in a line", "2 2 0 0\n1 0 0\n2 1\n", {"in.node:3:", "vertex 2"}},
      {"truncated after a line",
       "3 2 0 0\n1 0 0\n2 1 0\n# the third vertex was cut off, and so were many bytes after it\n",
       {"in.node:5:1: unexpected end of file", "vertex 3 of the 3 vertices"}},
      {"too many vertices",
       "1 2 0 0\n1 0 0\n2 1 1\n",
       {"in.node:3:1:", "end of the file after the last vertex", "'2'"}},
      {"extra field", "1 2 0 0\n1 0 0 7\n", {"in.node:2:7:", "vertex 1", "extra field '7'"}},
      {"missing attribute", "1 2 1 0\n1 0 0\n", {"in.node:2:", "attribute of vertex 1"}},
      {"duplicate number",
       "3 2 0 0\n1 0 0\n2 1 0\n2 1 1\n",
       {"in.node:4:1:", "vertex 2 is listed twice"}},
      {"gap in numbers", "2 2 0 0\n1 0 0\n3 1 1\n", {"in.node:3:1:", "vertex number 2, found 3"}},
      {"first number 5", "1 2 0 0\n5 0 0\n", {"in.node:2:1:", "numbered 0 or 1, found 5"}},
      {"nan", "1 2 0 0\n1 nan 0\n", {"in.node:2:3:", "x coordinate of vertex 1", "'nan'"}},
      {"inf", "1 2 0 0\n0 0 -inf\n", {"in.node:2:5:", "y coordinate of vertex 0", "finite"}},
      {"beyond a double", "1 2 0 0\n1 1e400 0\n", {"in.node:2:3:", "range of a double"}},
      {"non-numeric",
       "1 2 0 0\n1 0 zero\n",
       {"in.node:2:5:", "y coordinate of vertex 1", "'zero'"}},
      {"hex", "1 2 0 0\n1 0x10 0\n", {"in.node:2:3:", "'0x10'"}},
      {"binary garbage", std::string("\x7f\x00\x01", 3), {"in.node:1:1:", "number of vertices"}},
      {"fractional count", "2.5 2 0 0\n", {"in.node:1:1:", "number of vertices (an integer)"}},
      {"negative count", "-1 2 0 0\n", {"in.node:1:1:", "number of vertices from 0"}},
      {"dimension 3", "1 3 0 0\n1 0 0 0\n", {"in.node:1:3:", "dimension 2", "found 3"}},
      {"two markers", "1 2 0 2\n1 0 0 1 1\n", {"in.node:1:7:", "boundary markers from 0 to 1"}},
      {"marker beyond int",
       "1 2 0 1\n1 0 0 99999999999\n",
       {"in.node:2:7:", "boundary marker of vertex 1"}},
      {"count beyond 64 bits", "99999999999999999999 2 0 0\n", {"in.node:1:1:", "64-bit range"}},
      {"count beyond ids", "99999999999 2 0 0\n", {"in.node:1:1:", "from 0 to 4294967294"}},
      {"huge count",
       "4000000000 2 0 0\n1 0 0\n",
       {"in.node:1:1:", "announces 4000000000 vertices", "can hold at most 1"}},
      {"huge attribute count",
       "2 2 2000000000 0\n1 0 0\n",
       {"in.node:1:1:", "announces 2 vertices", "can hold at most 0"}},
  };
  const std::size_t run =
      expect_rejected(cases, [](const std::string& text) { io::parse_node(text, "in.node"); });
  RecordProperty("cases", static_cast<int>(run));
}

TEST(BadInput, PointLists) {
  const std::vector<BadCase> cases = {
      {"one coordinate", "0 0\n1\n", {"in.txt:2:2:", "y coordinate of point 2"}},
      {"three fields", "0 0\n1 1 1\n", {"in.txt:2:5:", "point 2", "extra field"}},
      {"nan", "0 0\nnan 1\n", {"in.txt:2:1:", "x coordinate of point 2", "'nan'"}},
      {"word", "0 0\n# fine\nx y\n", {"in.txt:3:1:", "x coordinate of point 2", "'x'"}},
  };
  expect_rejected(cases, [](const std::string& text) { io::parse_point_list(text, "in.txt"); });
}

// ---------------------------------------------------------------------------------------------
// Triangle .poly

const std::string kSquareVertices = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
const std::string kSquareSegments = "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n";
const std::string kZeroBasedVertices = "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n";

TEST(BadInput, PolyFiles) {
  const std::vector<BadCase> cases = {
      {"empty", "", {"in.poly:1:1: unexpected end of file"}},
      {"no segment header", kSquareVertices, {"in.poly:6:1:", "the segment header"}},
      {"no hole header",
       kSquareVertices + kSquareSegments,
       {"in.poly:11:1:", "the number of holes"}},
      {"truncated segments",
       kSquareVertices + "4 0\n1 1 2\n2 2 3\n# and nothing after this\n",
       {"in.poly:10:1:", "segment 3 of the 4 segments"}},
      {"segment line cut short",
       kSquareVertices + "1 0\n1 1\n0\n",
       {"in.poly:7:4:", "second endpoint of segment 1", "end of the line"}},
      {"endpoint beyond the last vertex",
       kSquareVertices + "1 0\n1 1 5\n0\n",
       {"in.poly:7:5:", "second endpoint of segment 1 is 5", "numbered 1 to 4"}},
      {"endpoint 0 in a 1-based file",
       kSquareVertices + "1 0\n1 0 2\n0\n",
       {"in.poly:7:3:", "first endpoint of segment 1 is 0", "numbered 1 to 4"}},
      {"endpoint 3 in a 0-based file",
       kZeroBasedVertices + "1 0\n0 0 3\n0\n",
       {"in.poly:6:5:", "second endpoint of segment 0 is 3", "numbered 0 to 2"}},
      {"negative endpoint",
       kZeroBasedVertices + "1 0\n0 -1 2\n0\n",
       {"in.poly:6:3:", "first endpoint of segment 0 is -1"}},
      {"endpoint beyond 64 bits",
       kSquareVertices + "1 0\n1 1 123456789012345678901\n0\n",
       {"in.poly:7:5:", "second endpoint of segment 1", "64-bit range"}},
      {"duplicate segment number",
       kSquareVertices + "2 0\n1 1 2\n1 2 3\n0\n",
       {"in.poly:8:1:", "segment 1 is listed twice"}},
      {"segment marker missing",
       kSquareVertices + "1 1\n1 1 2\n0\n",
       {"in.poly:7:6:", "boundary marker of segment 1"}},
      {"segment marker not announced",
       kSquareVertices + "1 0\n1 1 2 5\n0\n",
       {"in.poly:7:7:", "extra field '5'", "announces no markers"}},
      {"hole nan",
       kSquareVertices + kSquareSegments + "1\n1 nan 0.5\n",
       {"in.poly:12:3:", "x coordinate of hole 1", "'nan'"}},
      {"hole duplicate",
       kSquareVertices + kSquareSegments + "2\n1 0.5 0.5\n1 0.2 0.2\n",
       {"in.poly:13:1:", "hole 1 is listed twice"}},
      {"region word",
       kSquareVertices + kSquareSegments + "0\n1\n1 0.5 0.5 one\n",
       {"in.poly:13:11:", "attribute of region 1", "'one'"}},
      {"region inf area",
       kSquareVertices + kSquareSegments + "0\n1\n1 0.5 0.5 1 inf\n",
       {"in.poly:13:13:", "maximum area of region 1"}},
      {"truncated regions",
       kSquareVertices + kSquareSegments + "0\n2\n1 0.5 0.5 1\n#\n#\n#\n",
       {"in.poly:17:1:", "region 2 of the 2 regions"}},
      {"text after the regions",
       kSquareVertices + kSquareSegments + "0\n0\n7\n",
       {"in.poly:13:1:", "after the regions section", "'7'"}},
      {"no vertices and no .node",
       "0 2 0 0\n1 0\n1 1 2\n0\n",
       {"in.poly:3:3:", "first endpoint of segment 1 is 1", "no .node file was given"}},
      {"huge segment count",
       kSquareVertices + "1000000000000 1\n1 1 2 0\n0\n",
       {"in.poly:6:1:", "number of segments from 0 to 4294967294"}},
      {"huge hole count",
       kSquareVertices + kSquareSegments + "4000000000\n",
       {"in.poly:11:1:", "announces 4000000000 holes"}},
      {"huge region count",
       kSquareVertices + kSquareSegments + "0\n4000000000\n",
       {"in.poly:12:1:", "announces 4000000000 regions"}},
  };
  const std::size_t run =
      expect_rejected(cases, [](const std::string& text) { io::parse_poly(text, "in.poly"); });
  RecordProperty("cases", static_cast<int>(run));
}

// ---------------------------------------------------------------------------------------------
// Triangle .ele and .edge, against a vertex list of 4 vertices numbered from 1 (or 0)

TEST(BadInput, EleFiles) {
  const std::vector<BadCase> cases = {
      {"empty", "", {"in.ele:1:1: unexpected end of file", "#triangles"}},
      {"header only", "2 3 0\n", {"in.ele:1:1:", "announces 2 triangles"}},
      {"truncated",
       "2 3 0\n1 1 2 3\n# the second triangle is missing, and more text than it\n",
       {"in.ele:4:1:", "triangle 2 of the 2 triangles"}},
      {"line cut short", "1 3 0\n1 1 2\n", {"in.ele:2:6:", "third corner of triangle 1"}},
      {"too many triangles",
       "1 3 0\n1 1 2 3\n2 1 3 4\n",
       {"in.ele:3:1:", "end of the file after the last triangle"}},
      {"corner beyond the vertices",
       "1 3 0\n1 1 2 5\n",
       {"in.ele:2:7:", "third corner of triangle 1 is 5", "numbered 1 to 4"}},
      {"corner 0 in a 1-based set",
       "1 3 0\n1 0 2 3\n",
       {"in.ele:2:3:", "first corner of triangle 1 is 0", "numbered 1 to 4"}},
      {"repeated corner",
       "1 3 0\n1 1 2 1\n",
       {"in.ele:2:1:", "triangle 1 repeats a vertex", "1, 2 and 1"}},
      {"duplicate number", "2 3 0\n1 1 2 3\n1 1 3 4\n", {"in.ele:3:1:", "triangle 1 is listed"}},
      {"4 nodes per triangle", "1 4 0\n1 1 2 3 4\n", {"in.ele:1:3:", "3 or 6 nodes", "found 4"}},
      {"6-node midpoint out of range",
       "1 6 0\n1 1 2 3 4 1 9\n",
       {"in.ele:2:13:", "sixth node of triangle 1 is 9"}},
      {"6-node midpoint on a corner",
       "1 6 0\n1 1 2 3 4 1 2\n",
       {"in.ele:2:1:", "triangle 1 repeats vertex 1 among its six nodes"}},
      {"6-node midpoints repeated",
       "1 6 0\n1 1 2 3 4 4 4\n",
       {"in.ele:2:1:", "triangle 1 repeats vertex 4 among its six nodes"}},
      {"attribute nan", "1 3 1\n1 1 2 3 nan\n", {"in.ele:2:9:", "attribute of triangle 1"}},
      {"attribute missing", "1 3 1\n1 1 2 3\n", {"in.ele:2:", "attribute of triangle 1"}},
      {"word", "1 3 0\n1 1 two 3\n", {"in.ele:2:5:", "second corner of triangle 1", "'two'"}},
      {"huge count",
       "1000000000000 3 0\n1 1 2 3\n",
       {"in.ele:1:1:", "number of triangles from 0 to 4294967294"}},
      {"huge attribute count",
       "1 3 2000000000\n1 1 2 3\n",
       {"in.ele:1:1:", "announces 1 triangles"}},
  };
  const std::size_t run =
      expect_rejected(cases, [](const std::string& text) { io::parse_ele(text, "in.ele", 4, 1); });
  const std::vector<BadCase> zero_based = {
      {"corner 4 in a 0-based set",
       "1 3 0\n0 0 1 4\n",
       {"in.ele:2:7:", "third corner of triangle 0 is 4", "numbered 0 to 3"}},
  };
  expect_rejected(zero_based, [](const std::string& text) { io::parse_ele(text, "in.ele", 4, 0); });
  RecordProperty("cases", static_cast<int>(run + zero_based.size()));
}

TEST(BadInput, EdgeFiles) {
  const std::vector<BadCase> cases = {
      {"empty", "", {"in.edge:1:1: unexpected end of file", "#edges"}},
      {"truncated", "2 1\n1 1 2 1\n#\n#\n#\n#\n#\n", {"in.edge:8:1:", "edge 2 of the 2 edges"}},
      {"too many edges", "1 0\n1 1 2\n2 2 3\n", {"in.edge:3:1:", "after the last edge"}},
      {"Voronoi ray", "1 0\n1 1 -1\n", {"in.edge:2:5:", "edge 1 is a Voronoi ray"}},
      {"endpoint beyond the vertices",
       "1 0\n1 1 7\n",
       {"in.edge:2:5:", "second endpoint of edge 1 is 7", "numbered 1 to 4"}},
      {"duplicate number", "2 0\n1 1 2\n1 2 3\n", {"in.edge:3:1:", "edge 1 is listed twice"}},
      {"marker word", "1 1\n1 1 2 b\n", {"in.edge:2:7:", "boundary marker of edge 1", "'b'"}},
      {"markers 3", "1 3\n1 1 2\n", {"in.edge:1:3:", "edge boundary markers from 0 to 1"}},
      {"huge count",
       "1000000000000 0\n1 1 2\n",
       {"in.edge:1:1:", "number of edges from 0 to 4294967294"}},
  };
  const std::size_t run = expect_rejected(
      cases, [](const std::string& text) { io::parse_edge(text, "in.edge", 4, 1); });
  RecordProperty("cases", static_cast<int>(run));
}

// Triangle's files list triangles counter-clockwise; a clockwise one from another program is
// turned, as the .msh reader does, rather than measured with a negative area.
TEST(BadInput, ClockwiseEleTrianglesAreTurned) {
  const auto dir = testing::scratch_dir("bad-input-clockwise");
  write_text(dir / "m.ele", "2 6 0\n1 1 3 2 5 6 7\n2 1 4 3 8 9 10\n");
  write_text(dir / "m.node",
             "10 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 1 0.5\n6 0.5 0\n"
             "7 0.5 0.5\n8 0.5 1\n9 0.5 0.5\n10 0 0.5\n");
  const Mesh mesh = io::read_triangle_mesh(dir / "m.ele");
  ASSERT_EQ(mesh.triangles.size(), 2u);
  for (const auto& t : mesh.triangles) {
    EXPECT_EQ(orient2d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]), Sign::kPositive);
  }
  EXPECT_EQ(mesh.triangles[0], (std::array<VertexId, 3>{0, 1, 2}));
  // Each mid-side node stays on the edge opposite its corner.
  ASSERT_EQ(mesh.midside_nodes.size(), 2u);
  EXPECT_EQ(mesh.midside_nodes[0], (std::array<VertexId, 3>{4, 6, 5}));
  std::filesystem::remove_all(dir);
}

TEST(BadInput, TriangleHugeCountsFailFastWithoutAllocating) {
  const std::vector<std::function<void()>> parses = {
      [] { io::parse_node("1000000000000 2 0 0\n1 0 0\n", "in.node"); },
      [] { io::parse_node("4000000000 2 0 0\n1 0 0\n", "in.node"); },
      [] { io::parse_poly(kSquareVertices + "4000000000 0\n1 1 2\n0\n", "in.poly"); },
      [] { io::parse_ele("4000000000 6 1000\n1 1 2 3\n", "in.ele", 4, 1); },
      [] { io::parse_edge("4000000000 1\n1 1 2 3\n", "in.edge", 4, 1); },
  };
  for (std::size_t i = 0; i < parses.size(); ++i) {
    SCOPED_TRACE(i);
    const Footprint f = footprint_of_refusal(parses[i]);
    EXPECT_LT(f.largest_allocation, kSmallAllocation);
    EXPECT_LT(f.cpu_seconds, 0.5);
  }
}

// ---------------------------------------------------------------------------------------------
// planemesh JSON domains

TEST(BadInput, JsonDomains) {
  const std::string square_vertices = "{\"vertices\": [[0, 0], [1, 0], [1, 1], [0, 1]],\n";
  const std::vector<BadCase> cases = {
      {"empty", "", {"in.json:1:1:", "unexpected end of input"}},
      {"truncated in a number", "{\"vertices\": [[0, 0], [1", {"in.json:1:25:"}},
      {"truncated after a key", "{\"vertices\":\n", {"in.json:2:"}},
      {"truncated in a string",
       "{\"vertices\": [{\"x\": 0, \"y\": 0, \"name\": \"a",
       {"in.json:1:", "string"}},
      {"not an object", "[1, 2]", {"in.json:1:1:", "expected an object, got an array"}},
      {"no vertices", "{\"edges\": []}", {"in.json:1:1:", "missing key \"vertices\""}},
      {"NaN literal", "{\"vertices\": [[NaN, 0]]}", {"in.json:1:16:"}},
      {"number beyond a double",
       "{\"vertices\": [[0, 0],\n [1e400, 0]]}",
       {"in.json:2:3:", "1e400"}},
      {"string coordinate",
       "{\"vertices\": [[0, 0],\n [\"1\", 0]]}",
       {"in.json:2:3:", "vertices[1][0]", "expected a number, got a string"}},
      {"vertex of one number",
       "{\"vertices\": [[0, 0],\n  [1]]}",
       {"in.json:2:3:", "vertices[1]", "got an array of 1"}},
      {"vertex of four numbers",
       "{\"vertices\": [[0, 0, 1, 2]]}",
       {"in.json:1:15:", "vertices[0]", "an array of 4"}},
      {"duplicate vertex name",
       "{\"vertices\": [{\"x\": 0, \"y\": 0, \"name\": \"a\"},\n {\"x\": 1, \"y\": 0, \"name\": "
       "\"a\"}]}",
       {"in.json:2:27:", "vertices[1].name", "already used by vertex 0"}},
      {"edge to a missing vertex",
       square_vertices + " \"edges\": [{\"vertices\": [0, 1]},\n" + "  {\"vertices\": [1, 4]}]}",
       {"in.json:3:20:", "edges[1].vertices[1]", "vertex 4 does not exist", "numbered from 0"}},
      {"negative vertex reference",
       square_vertices + " \"edges\": [{\"vertices\": [-1, 1]}]}",
       {"in.json:2:26:", "edges[0].vertices[0]", "vertex -1 does not exist"}},
      {"huge vertex reference",
       square_vertices + " \"edges\": [{\"vertices\": [0, 1e12]}]}",
       {"in.json:2:29:", "edges[0].vertices[1]", "expected a vertex index"}},
      {"unknown vertex name",
       square_vertices + " \"edges\": [{\"vertices\": [0, \"b\"]}]}",
       {"in.json:2:29:", "edges[0].vertices[1]", "no vertex is named \"b\""}},
      {"edge of three vertices",
       square_vertices + " \"edges\": [{\"vertices\": [0, 1, 2]}]}",
       {"in.json:2:25:", "edges[0].vertices", "an array of 3"}},
      {"unknown edge type",
       square_vertices + " \"edges\": [{\"vertices\": [0, 1], \"type\": 7}]}",
       {"in.json:2:41:", "edges[0].type", "expected a string"}},
      {"unknown key",
       square_vertices + " \"edges\": [{\"vertices\": [0, 1], \"side\": 1}]}",
       {"in.json:2:12:", "edges[0]", "unknown key \"side\""}},
      {"knots too few",
       square_vertices +
           " \"edges\": [{\"vertices\": [0, 1], \"type\": \"bspline\", \"degree\": 1,\n"
           "   \"control_points\": [[0, 0], [1, 0]], \"knots\": [0, 0, 1]}]}",
       {"in.json:3:49:", "edges[0].knots", "expected 4 knots"}},
      {"marker beyond int",
       square_vertices + " \"edges\": [{\"vertices\": [0, 1], \"marker\": "
                         "99999999999}]}",
       {"in.json:2:43:", "edges[0].marker"}},
      {"region without seed",
       square_vertices + " \"regions\": [{\"hole\": true}]}",
       {"in.json:2:14:", "regions[0]", "missing key \"seed\""}},
      {"version 2", "{\"version\": 2, \"vertices\": []}", {"in.json:1:13:", "version 1 only"}},
      {"deep nesting",
       "{\"vertices\": " + std::string(100000, '[') + std::string(100000, ']') + "}",
       {"in.json:1:15:", "vertices[0]"}},
  };
  const std::size_t run = expect_rejected(
      cases, [](const std::string& text) { io::parse_domain_json(text, "in.json"); });
  RecordProperty("cases", static_cast<int>(run));
}

// ---------------------------------------------------------------------------------------------
// Gmsh .geo scripts

TEST(BadInput, GeoScripts) {
  const std::string square =
      "Point(1) = {0, 0, 0};\nPoint(2) = {1, 0, 0};\nPoint(3) = {1, 1, 0};\n"
      "Point(4) = {0, 1, 0};\nLine(1) = {1, 2};\nLine(2) = {2, 3};\nLine(3) = {3, 4};\n";
  const std::vector<BadCase> cases = {
      {"empty", "", {"in.geo:1:1:", "unexpected end of file", "no curves"}},
      {"only comments", "// nothing here\n/* nor here */\n", {"in.geo:3:1:", "no curves"}},
      {"truncated list", "Point(1) = {0, 0, 0", {"in.geo:1:20:", "'}'"}},
      {"truncated statement", "Point(1) = {0, 0, 0}", {"in.geo:1:"}},
      {"truncated comment", "Point(1) = {0, 0, 0};\n/* open", {"in.geo:2:1:", "comment"}},
      {"nan", "Point(1) = {0/0, 0, 0};", {"in.geo:1:13:", "no finite value"}},
      {"beyond a double", "Point(1) = {1e999, 0, 0};", {"in.geo:1:13:", "'1e999'"}},
      {"word", "Point(1) = {zero, 0, 0};", {"in.geo:1:13:", "zero"}},
      {"too few coordinates", "Point(1) = {0, 0};", {"in.geo:1:1:", "got 2 values"}},
      {"too many coordinates", "Point(1) = {0, 0, 0, 1, 2};", {"in.geo:1:1:", "got 5 values"}},
      {"off the plane",
       "Point(1) = {0, 0, 1};\nPoint(2) = {1, 0, 0};\nLine(1) = {1, 2};\n",
       {"in.geo:1:", "z"}},
      {"duplicate point",
       "Point(1) = {0, 0, 0};\nPoint(1) = {1, 0, 0};\n",
       {"in.geo:2:1:", "point 1 is already defined (at 1:1)"}},
      {"duplicate curve",
       square + "Line(3) = {4, 1};\n",
       {"in.geo:8:1:", "curve 3 is already defined"}},
      {"unknown point", square + "Line(4) = {4, 9};\n", {"in.geo:8:", "unknown point 9"}},
      {"loop of an unknown curve", square + "Curve Loop(1) = {1, 2, 3, 5};\n", {"in.geo:8:", "5"}},
      {"circle of two points",
       square + "Circle(4) = {4, 1};\n",
       {"in.geo:8:", "Circle(4) needs {start, centre, end}"}},
      {"huge range", "x[] = {1:1e12};", {"in.geo:1:8:", "more than 1e+07 values"}},
      {"huge loop", "For i In {1:1e12}\nEndFor\n", {"in.geo:1:", "1e+07"}},
      {"endless loop", "i = 0;\nWhile (1)\ni = i + 1;\nEndWhile\n", {"in.geo:2:"}},
      {"index out of range", "x[] = {1, 2};\ny = x[5];\n", {"in.geo:2:", "5"}},
  };
  const std::size_t run =
      expect_rejected(cases, [](const std::string& text) { io::parse_geo(text, "in.geo"); });
  RecordProperty("cases", static_cast<int>(run));
}

// Domain rules broken in a file that parses: validation names the line of each item, from every
// reader, and the lines survive the repairs that renumber vertices and split edges.
std::vector<std::string> error_messages(const Domain& domain) {
  std::vector<std::string> messages;
  for (const Violation& v : validate(domain).violations) {
    if (v.severity == Severity::kError) messages.push_back(v.message);
  }
  return messages;
}

// The number of messages that start with `start` and end with `end`.
std::size_t count_of(const std::vector<std::string>& messages, const std::string& start,
                     const std::string& end = {}) {
  return static_cast<std::size_t>(std::count_if(
      messages.begin(), messages.end(),
      [&](const std::string& m) { return m.starts_with(start) && m.ends_with(end); }));
}

TEST(BadInput, DomainRuleViolationsNameTheirLines) {
  // Vertex 2 repeats vertex 1 (merged: later ids shift down), vertex 6 lies on the first side
  // (which it splits), the segment on line 14 repeats the one on line 11, and the one on line 15
  // crosses the piece of the first side (line 10) from vertex 6 to vertex 3.
  const std::string poly =
      "7 2 0 0\n1 0 0\n2 0 0\n3 2 0\n4 2 2\n5 0 2\n6 1 0\n7 1.5 -1\n6 0\n1 2 3\n2 3 4\n3 4 5\n"
      "4 5 1\n5 4 3\n6 4 7\n0\n";
  const auto from_poly = error_messages(
      repair_domain(io::domain_from_poly(io::parse_poly(poly, "in.poly")).domain).domain);
  EXPECT_EQ(from_poly.size(), 2u) << ::testing::PrintToString(from_poly);
  EXPECT_EQ(count_of(from_poly, "line 11: [duplicate-edge]", "(lines 11, 14)"), 1u)
      << ::testing::PrintToString(from_poly);
  EXPECT_EQ(count_of(from_poly, "line 10: [edge-crossing]", "(lines 10, 15)"), 1u)
      << ::testing::PrintToString(from_poly);

  // Validated as read: vertices 1 and 2 coincide, so the edge between them has zero length.
  const std::string json =
      "{\"vertices\": [{\"x\": 0, \"y\": 0}, {\"x\": 1, \"y\": 0},\n"
      "  {\"x\": 1, \"y\": 0},\n  {\"x\": 0, \"y\": 1}],\n"
      " \"edges\": [\n  {\"vertices\": [0, 1]},\n  {\"vertices\": [1, 2]},\n"
      "  {\"vertices\": [2, 3]}, {\"vertices\": [3, 0]}],\n"
      " \"regions\": [\n  {\"seed\": [5, 5], \"max_area\": -1}]}\n";
  const auto from_json = error_messages(io::parse_domain_json(json, "in.json"));
  EXPECT_EQ(count_of(from_json, "in.json:1: [coincident-vertices]", "(lines 1, 2)"), 1u)
      << ::testing::PrintToString(from_json);
  EXPECT_EQ(count_of(from_json, "in.json:6: [zero-length-edge]"), 1u)
      << ::testing::PrintToString(from_json);
  EXPECT_EQ(count_of(from_json, "in.json:9: [invalid-region]"), 1u)
      << ::testing::PrintToString(from_json);

  const std::string geo =
      "Point(1) = {0, 0, 0};\nPoint(2) = {1, 0, 0};\nPoint(3) = {1, 1, 0};\nPoint(4) = {0, 1, 0};\n"
      "Line(1) = {1, 2};\nLine(2) = {2, 3};\nLine(3) = {3, 4};\nLine(4) = {4, 1};\n"
      "Line(5) = {1, 3};\n// the other diagonal\nLine(6) = {2, 4};\n";
  const auto from_geo = error_messages(io::parse_geo(geo, "in.geo").domain);
  EXPECT_EQ(from_geo.size(), 1u) << ::testing::PrintToString(from_geo);
  EXPECT_EQ(count_of(from_geo, "in.geo:9: [edge-crossing] edge 4", "(lines 9, 11)"), 1u)
      << ::testing::PrintToString(from_geo);
}

// ---------------------------------------------------------------------------------------------
// Gmsh .msh, ASCII and binary, 4.1 and 2.2

// Two triangles of the unit square with its four sides as lines, written by our own writer.
Mesh square_mesh() {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.triangle_regions = {1, 1};
  mesh.segments = {{0, 1, 1}, {1, 2, 1}, {2, 3, 2}, {3, 0, 2}};
  return mesh;
}

const std::string kFormat41 = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
const std::string kFormat22 = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
const std::string kNodes22 = "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n";
const std::string kNodes41 = "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n";

TEST(BadInput, MshAsciiFiles) {
  const std::string elements41 = kFormat41 + kNodes41 + "$Elements\n";
  const std::string elements22 = kFormat22 + kNodes22 + "$Elements\n";
  const std::vector<BadCase> cases = {
      {"empty", "", {"in.msh:1:1:", "unexpected end of file", "$MeshFormat"}},
      {"not a mesh", "solid cube\n", {"in.msh:1:1:", "expected '$MeshFormat'"}},
      {"version 3", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", {"in.msh:2:1:", "'3.0'"}},
      {"data size 4", "$MeshFormat\n4.1 0 4\n$EndMeshFormat\n", {"in.msh:2:7:", "data size 8"}},
      {"no nodes", kFormat41, {"in.msh:4:1:", "expected the $Nodes section"}},
      {"no elements", kFormat41 + kNodes41, {"in.msh:14:1:", "expected the $Elements section"}},
      {"unclosed section", kFormat41 + "$Comments\nhello\n", {"in.msh:4:1:", "$EndComments"}},
      {"4.1 nodes truncated",
       kFormat41 + "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0",
       {"in.msh:11:4:", "unexpected end of file", "z coordinate of node 2"}},
      {"4.1 fewer nodes than announced",
       kFormat41 + "$Nodes\n1 4 1 4\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n",
       {"in.msh:5:3:", "announces 4 nodes, but its 1 blocks hold 3"}},
      {"4.1 more nodes in a block than announced",
       kFormat41 + "$Nodes\n1 2 1 2\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n",
       {"in.msh:6:7:", "number of nodes of node block 1 from 0 to 2, found 3"}},
      {"4.1 node nan",
       kFormat41 + "$Nodes\n1 1 1 1\n2 1 0 1\n1\nnan 0 0\n$EndNodes\n",
       {"in.msh:8:1:", "x coordinate of node 1", "'nan'"}},
      {"4.1 node off the plane",
       kFormat41 + "$Nodes\n1 1 1 1\n2 1 0 1\n1\n0 0 2\n$EndNodes\n",
       {"in.msh:8:5:", "node 1 lies at z = 2"}},
      {"4.1 node tag 0",
       kFormat41 + "$Nodes\n1 1 0 0\n2 1 0 1\n0\n0 0 0\n$EndNodes\n",
       {"in.msh:7:1:", "tags start at 1"}},
      {"4.1 duplicate node",
       kFormat41 + "$Nodes\n1 2 1 1\n2 1 0 2\n1\n1\n0 0 0\n1 0 0\n$EndNodes\n",
       {"in.msh:8:1:", "node 1 is listed twice"}},
      {"4.1 node count beyond ids",
       kFormat41 + "$Nodes\n1 1000000000000 1 1000000000000\n",
       {"in.msh:5:3:", "number of nodes from 0 to 4294967294"}},
      {"4.1 huge node count",
       kFormat41 + "$Nodes\n1 4000000000 1 4000000000\n",
       {"in.msh:5:3:", "announces 4000000000 nodes"}},
      {"4.1 huge element count",
       elements41 + "1 1000000000000 1 1000000000000\n",
       {"in.msh:15:3:", "announces 1000000000000 elements"}},
      {"4.1 fewer elements than announced",
       elements41 + "1 2 1 2\n2 1 2 1\n1 1 2 3\n$EndElements\n",
       {"in.msh:15:3:", "announces 2 elements, but its 1 blocks hold 1"}},
      {"4.1 element to a missing node",
       elements41 + "1 1 1 1\n2 1 2 1\n1 1 2 7\n$EndElements\n",
       {"in.msh:17:7:", "element 1 refers to node 7"}},
      {"4.1 element repeating a node",
       elements41 + "1 1 1 1\n2 1 2 1\n1 1 2 1\n$EndElements\n",
       {"in.msh:17:1:", "element 1 repeats node 1"}},
      {"4.1 duplicate element",
       elements41 + "1 2 1 1\n2 1 2 2\n1 1 2 3\n1 1 2 3\n$EndElements\n",
       {"in.msh:18:1:", "element 1 is listed twice"}},
      {"4.1 quadrangles",
       elements41 + "1 1 1 1\n2 1 3 1\n1 1 2 3 1\n$EndElements\n",
       {"in.msh:16:5:", "element type 3 (4-node quadrangle) is not supported"}},
      {"4.1 element word",
       elements41 + "1 1 1 1\n2 1 2 1\n1 1 two 3\n$EndElements\n",
       {"in.msh:17:5:", "node of element 1", "'two'"}},
      {"4.1 elements truncated",
       elements41 + "1 1 1 1\n2 1 2 1\n1 1 2",
       {"in.msh:17:6:", "unexpected end of file", "node of element 1"}},
      {"4.1 elements before nodes",
       kFormat41 + "$Elements\n0 0 0 0\n$EndElements\n",
       {"in.msh:4:1:", "before the $Nodes section"}},
      {"4.1 two node sections",
       kFormat41 + kNodes41 + kNodes41,
       {"in.msh:14:1:", "a second $Nodes section"}},
      {"4.1 entities truncated",
       kFormat41 + "$Entities\n0 0 1 0\n1 0 0 0 1 1",
       {"in.msh:6:12:", "unexpected end of file", "bounding box of surface entity 1"}},
      {"4.1 huge entity count",
       kFormat41 + "$Entities\n0 0 2000000000 0\n",
       {"in.msh:5:5:", "2000000000 surface entity"}},
      {"physical name unquoted",
       kFormat41 + "$PhysicalNames\n1\n2 1 region\n$EndPhysicalNames\n",
       {"in.msh:6:5:", "name of physical group 1", "double quotes"}},
      {"physical name unclosed",
       kFormat41 + "$PhysicalNames\n1\n2 1 \"region\n$EndPhysicalNames\n",
       {"in.msh:6:5:", "no closing quote"}},
      {"huge physical name count",
       kFormat41 + "$PhysicalNames\n2000000000\n",
       {"in.msh:5:1:", "2000000000 physical names"}},
      {"2.2 nodes truncated",
       kFormat22 + "$Nodes\n3\n1 0 0 0\n2 1 0 0\n",
       {"in.msh:5:1:", "announces 3 nodes"}},
      {"2.2 nodes cut in a line",
       kFormat22 + "$Nodes\n2\n1 0 0 0\n2 1 0\n$EndNodes\n",
       {"in.msh:8:1:", "z coordinate of node 2", "'$EndNodes'"}},
      {"2.2 more nodes than announced",
       kFormat22 + "$Nodes\n1\n1 0 0 0\n2 1 0 0\n$EndNodes\n",
       {"in.msh:7:1:", "expected '$EndNodes', found '2'"}},
      {"2.2 node inf",
       kFormat22 + "$Nodes\n1\n1 inf 0 0\n$EndNodes\n",
       {"in.msh:6:3:", "x coordinate of node 1"}},
      {"2.2 duplicate node",
       kFormat22 + "$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n",
       {"in.msh:7:1:", "node 1 is listed twice"}},
      {"2.2 node count beyond ids",
       kFormat22 + "$Nodes\n1000000000000\n",
       {"in.msh:5:1:", "number of nodes from 0 to 4294967294"}},
      {"2.2 huge node count",
       kFormat22 + "$Nodes\n4000000000\n1 0 0 0\n$EndNodes\n",
       {"in.msh:5:1:", "announces 4000000000 nodes"}},
      {"2.2 element to a missing node",
       elements22 + "1\n1 2 2 0 1 1 2 4\n$EndElements\n",
       {"in.msh:12:15:", "element 1 refers to node 4"}},
      {"2.2 element of too few nodes",
       elements22 + "1\n1 2 2 0 1 1 2\n$EndElements\n",
       {"in.msh:13:1:", "node of element 1", "'$EndElements'"}},
      {"2.2 fewer elements than announced",
       elements22 + "3\n1 2 2 0 1 1 2 3\n$EndElements\n",
       {"in.msh:13:1:", "number of element 2", "'$EndElements'"}},
      {"2.2 more elements than announced",
       elements22 + "1\n1 2 2 0 1 1 2 3\n2 1 2 0 1 1 2\n$EndElements\n",
       {"in.msh:13:1:", "expected '$EndElements', found '2'"}},
      {"2.2 duplicate element",
       elements22 + "2\n1 2 2 0 1 1 2 3\n1 1 2 0 1 1 2\n$EndElements\n",
       {"in.msh:13:1:", "element 1 is listed twice (as a triangle and as a line)"}},
      {"2.2 huge tag count",
       elements22 + "1\n1 2 2000000000 0 1 1 2 3\n$EndElements\n",
       {"in.msh:13:1:", "tag of element 1", "'$EndElements'"}},
      {"2.2 tetrahedron",
       elements22 + "1\n1 4 2 0 1 1 2 3 3\n$EndElements\n",
       {"in.msh:12:3:", "element type 4 (4-node tetrahedron)"}},
      {"2.2 negative element count",
       elements22 + "-1\n$EndElements\n",
       {"in.msh:11:1:", "number of elements from 0"}},
  };
  const std::size_t run =
      expect_rejected(cases, [](const std::string& text) { io::parse_gmsh(text, "in.msh"); });
  RecordProperty("cases", static_cast<int>(run));
}

std::size_t section_data(const std::string& file, const std::string& keyword) {
  const std::size_t at = file.find(keyword + "\n");
  EXPECT_NE(at, std::string::npos) << keyword;
  return at + keyword.size() + 1;
}

template <typename T>
void put_raw(std::string& file, std::size_t offset, T value) {
  std::memcpy(file.data() + offset, &value, sizeof value);
}

std::string error_of(const std::string& bytes) {
  try {
    io::parse_gmsh(bytes, "in.msh");
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kParse) << error.what();
    return error.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

// Every cut of a file of our writer before its last section is complete fails, at a position
// in the file: a byte offset for binary files, a line for ASCII ones.
TEST(BadInput, MshTruncatedAtEveryPoint) {
  std::size_t cuts = 0;
  for (const io::GmshOptions options :
       {io::GmshOptions{io::GmshVersion::k41, false}, io::GmshOptions{io::GmshVersion::k41, true},
        io::GmshOptions{io::GmshVersion::k22, false},
        io::GmshOptions{io::GmshVersion::k22, true}}) {
    const std::string file = io::format_gmsh(square_mesh(), options);
    ASSERT_NO_THROW(io::parse_gmsh(file, "in.msh"));
    const std::size_t complete = file.rfind("$EndElements") + std::strlen("$EndElements");
    for (std::size_t cut = 0; cut < complete; ++cut) {
      SCOPED_TRACE(std::to_string(cut) + (options.binary ? " binary" : " ASCII") +
                   (options.version == io::GmshVersion::k41 ? " 4.1" : " 2.2"));
      const std::string message = error_of(file.substr(0, cut));
      // The header is text even in a binary file, up to the byte-order integer.
      const bool in_binary_part = options.binary && cut > file.find("8\n") + 1;
      EXPECT_THAT(message, HasSubstr(in_binary_part ? "in.msh: byte offset " : "in.msh:"));
      ++cuts;
    }
  }
  RecordProperty("cases", static_cast<int>(cuts));
}

TEST(BadInput, MshBinaryFiles) {
  const std::string v41 = io::format_gmsh(square_mesh(), {io::GmshVersion::k41, true});
  const std::string v22 = io::format_gmsh(square_mesh(), {io::GmshVersion::k22, true});
  const std::size_t nodes41 = section_data(v41, "$Nodes");
  const std::size_t elements41 = section_data(v41, "$Elements");
  // 2.2 binary: "$Nodes\n<count>\n" in text, then per node an int tag and three doubles.
  const std::size_t nodes22 = section_data(v22, "$Nodes") + std::strlen("4\n");
  const std::size_t elements22 = section_data(v22, "$Elements") + std::strlen("6\n");
  std::size_t cases = 0;
  const auto expect = [&](const std::string& name, std::string bytes,
                          const std::vector<std::string>& pieces) {
    SCOPED_TRACE(name);
    const std::string message = error_of(bytes);
    for (const std::string& piece : pieces) EXPECT_THAT(message, HasSubstr(piece));
    ++cases;
  };
  {
    std::string f = v41;
    put_raw(f, nodes41 + 8, std::uint64_t{4000000000});
    expect("4.1 huge node count", f,
           {"byte offset " + std::to_string(nodes41 + 8), "announces 4000000000 nodes"});
  }
  {
    std::string f = v41;
    put_raw(f, nodes41 + 8, std::uint64_t{1000000000000});
    expect("4.1 node count beyond ids", f,
           {"byte offset " + std::to_string(nodes41 + 8), "number of nodes from 0 to 4294967294"});
  }
  {
    std::string f = v41;
    put_raw(f, elements41 + 8, std::uint64_t{1} << 62);
    expect("4.1 huge element count", f,
           {"byte offset " + std::to_string(elements41 + 8), "elements"});
  }
  {
    std::string f = v41;
    put_raw(f, nodes41, std::uint64_t{1} << 40);
    expect("4.1 huge block count", f, {"byte offset", "number of node blocks"});
  }
  {
    // The first node block: dim, entity, parametric (ints), count, then the tags.
    std::string f = v41;
    const std::size_t block = nodes41 + 32;
    const std::size_t first_x = block + 12 + 8 + 8 * 1;
    std::uint64_t in_block = 0;
    std::memcpy(&in_block, f.data() + block + 12, 8);
    const std::size_t x = first_x + 8 * (in_block - 1);
    put_raw(f, x, std::numeric_limits<double>::quiet_NaN());
    expect("4.1 node nan", f, {"byte offset " + std::to_string(x), "x coordinate of node"});
  }
  {
    std::string f = v41;
    const std::size_t block = nodes41 + 32;
    put_raw(f, block + 12 + 8, std::uint64_t{0});
    expect("4.1 node tag 0", f, {"byte offset " + std::to_string(block + 20), "tags start at 1"});
  }
  {
    std::string f = v41;
    // The first element block: dim, entity, type (ints), count, then tag and nodes.
    const std::size_t block = elements41 + 32;
    put_raw(f, block + 8, std::int32_t{5});
    expect("4.1 hexahedra", f,
           {"byte offset " + std::to_string(block + 8), "element type 5 (8-node hexahedron)"});
  }
  {
    std::string f = v41;
    const std::size_t first_node = elements41 + 32 + 12 + 8 + 8;
    put_raw(f, first_node, std::uint64_t{99});
    expect("4.1 element to a missing node", f,
           {"byte offset " + std::to_string(first_node), "refers to node 99"});
  }
  {
    std::string f = v22;
    put_raw(f, nodes22 + 4, std::numeric_limits<double>::infinity());
    expect("2.2 node inf", f, {"byte offset " + std::to_string(nodes22 + 4), "x coordinate"});
  }
  {
    std::string f = v22;
    put_raw(f, nodes22 + 28, std::int32_t{1});
    expect("2.2 duplicate node", f, {"byte offset", "node 1 is listed twice"});
  }
  {
    std::string f = v22;
    // Element group header: type, count, tags (ints); then per element its number, tags, nodes.
    put_raw(f, elements22 + 4, std::int32_t{1000000});
    expect("2.2 group beyond the count", f,
           {"byte offset " + std::to_string(elements22 + 4), "number of elements"});
  }
  {
    std::string f = v22;
    put_raw(f, elements22 + 8, std::int32_t{2000000000});
    expect("2.2 huge tag count", f, {"byte offset", "tag of element"});
  }
  {
    std::string f = v22;
    f.replace(f.find("$Nodes\n4\n"), std::strlen("$Nodes\n4\n"), "$Nodes\n400000000\n");
    expect("2.2 node count beyond the file", f, {"byte offset", "announces 400000000 nodes"});
  }
  {
    std::string f = v41;
    put_raw(f, section_data(f, "$MeshFormat") + std::strlen("4.1 1 8\n"), std::int32_t{7});
    expect("byte order integer 7", f, {"byte offset 20", "integer 1", "found 7"});
  }
  RecordProperty("cases", static_cast<int>(cases));
}

TEST(BadInput, MshHugeCountsFailFastWithoutAllocating) {
  std::string v41 = io::format_gmsh(square_mesh(), {io::GmshVersion::k41, true});
  put_raw(v41, section_data(v41, "$Nodes") + 8, std::uint64_t{4000000000});
  std::string v22 = io::format_gmsh(square_mesh(), {io::GmshVersion::k22, false});
  v22.replace(v22.find("$Elements\n6\n"), std::strlen("$Elements\n6\n"), "$Elements\n2000000000\n");
  const std::vector<std::function<void()>> parses = {
      [&] { io::parse_gmsh(v41, "in.msh"); },
      [&] { io::parse_gmsh(v22, "in.msh"); },
      [] { io::parse_gmsh(kFormat41 + "$Nodes\n1 4000000000 1 4000000000\n", "in.msh"); },
      [] { io::parse_gmsh(kFormat41 + "$Entities\n2000000000 0 0 0\n", "in.msh"); },
  };
  for (std::size_t i = 0; i < parses.size(); ++i) {
    SCOPED_TRACE(i);
    const Footprint f = footprint_of_refusal(parses[i]);
    EXPECT_LT(f.largest_allocation, kSmallAllocation);
    EXPECT_LT(f.cpu_seconds, 0.5);
  }
}

// ---------------------------------------------------------------------------------------------
// Domains that read well but break the rules of a domain. validate() names the items by their
// ids, which are the indices of the JSON lists and the numbers of a 0-based .poly file.

struct BadDomain {
  const char* name;
  std::string text;
  std::vector<std::string> expected;  // in the messages of the violations
};

std::size_t expect_violations(const std::vector<BadDomain>& cases,
                              const std::function<Domain(const std::string&)>& read) {
  for (const BadDomain& c : cases) {
    SCOPED_TRACE(c.name);
    const DomainReport report = validate(read(c.text));
    std::string messages;
    for (const Violation& v : report.violations) {
      if (v.severity == Severity::kError) messages += v.message + "\n";
    }
    for (const std::string& piece : c.expected) EXPECT_THAT(messages, HasSubstr(piece));
    try {
      throw_if_invalid(report);
      ADD_FAILURE() << "accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), ErrorCode::kInvalidDomain);
      EXPECT_THAT(error.what(), HasSubstr(c.expected.front()));
    }
  }
  return cases.size();
}

TEST(BadInput, InvalidPolyDomains) {
  const std::string square = "4 2 0 0\n0 0 0\n1 4 0\n2 4 4\n3 0 4\n";
  const std::string sides = "0 0 1\n1 1 2\n2 2 3\n3 3 0\n";
  const std::vector<BadDomain> cases = {
      {"self-intersecting boundary",
       "4 2 0 0\n0 0 0\n1 1 1\n2 1 0\n3 0 1\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n",
       {"[edge-crossing] edge 0 (vertices 0 -> 1) and edge 2 (vertices 2 -> 3) cross at "
        "(0.5, 0.5)"}},
      {"crossing inner segments",
       square + "6 0\n" + sides + "4 0 2\n5 1 3\n0\n",
       {"[edge-crossing] edge 4 (vertices 0 -> 2) and edge 5 (vertices 1 -> 3) cross at (2, 2)"}},
      {"duplicate segment",
       square + "5 0\n" + sides + "4 1 0\n0\n",
       {"[duplicate-edge] edge 4 (vertices 1 -> 0) and edge 0 (vertices 0 -> 1)"}},
      {"zero-length segment",
       "5 2 0 0\n0 0 0\n1 4 0\n2 4 4\n3 0 4\n4 4 0\n5 0\n" + sides + "4 1 4\n0\n",
       {"edge 4 (vertices 1 -> 4) has zero length: both vertices are at (4, 0)"}},
      {"segment on one vertex",
       square + "5 0\n" + sides + "4 2 2\n0\n",
       {"[self-loop] edge 4 (vertices 2 -> 2)"}},
  };
  const std::size_t run = expect_violations(cases, [](const std::string& text) {
    return io::domain_from_poly(io::parse_poly(text, "in.poly")).domain;
  });
  RecordProperty("cases", static_cast<int>(run));
}

TEST(BadInput, InvalidJsonDomains) {
  const std::string square =
      "{\"vertices\": [[0, 0], [4, 0], [4, 4], [0, 4]],\n"
      "\"edges\": [{\"vertices\": [0, 1]}, {\"vertices\": [1, 2]}, {\"vertices\": [2, 3]},\n"
      "          {\"vertices\": [3, 0]}";
  const std::vector<BadDomain> cases = {
      {"bow tie",
       "{\"vertices\": [[0, 0], [1, 1], [1, 0], [0, 1]],\n\"edges\": [{\"vertices\": [0, 1]}, "
       "{\"vertices\": [1, 2]}, {\"vertices\": [2, 3]}, {\"vertices\": [3, 0]}]}",
       {"[edge-crossing] edge 0 (vertices 0 -> 1) and edge 2 (vertices 2 -> 3)"}},
      {"duplicate edge",
       square + ", {\"vertices\": [1, 0]}]}",
       {"[duplicate-edge] edge 4 (vertices 1 -> 0) and edge 0 (vertices 0 -> 1)"}},
      {"zero-length edge",
       "{\"vertices\": [[0, 0], [4, 0], [4, 4], [4, 0]],\n\"edges\": [{\"vertices\": [0, 1]}, "
       "{\"vertices\": [1, 2]}, {\"vertices\": [2, 0]}, {\"vertices\": [1, 3]}]}",
       {"edge 3 (vertices 1 -> 3) has zero length: both vertices are at (4, 0)"}},
      {"loop with no area",
       "{\"vertices\": [[0, 0], [1, 0], [2, 0]],\n\"edges\": [{\"vertices\": [0, 1]}, "
       "{\"vertices\": [1, 2]}, {\"vertices\": [2, 0]}]}",
       {"vertex 1 at (1, 0)", "edge 2 (vertices 2 -> 0)"}},
      {"region bound of no area",
       square + "],\n\"regions\": [{\"seed\": [1, 1], \"max_area\": 0}]}",
       {"region 0 (seed (1, 1)) has maximum area 0"}},
      {"negative weight",
       "{\"vertices\": [{\"x\": 0, \"y\": 0, \"weight\": -1}, [1, 0], [0, 1]],\n\"edges\": "
       "[{\"vertices\": [0, 1]}, {\"vertices\": [1, 2]}, {\"vertices\": [2, 0]}]}",
       {"vertex 0 at (0, 0) has weight -1"}},
  };
  const std::size_t run = expect_violations(
      cases, [](const std::string& text) { return io::parse_domain_json(text, "in.json"); });
  RecordProperty("cases", static_cast<int>(run));
}

}  // namespace
}  // namespace planemesh
