// Triangle's file formats: parsing (every accepted variant and every refused input, with the
// position and item the message must name), formatting, bit-exact round trips, atomic writes
// and reading whole meshes back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_json.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/predicates.hpp"
#include "support/test_support.hpp"

namespace planemesh::io {
namespace {

using ::testing::HasSubstr;

// Runs `parse` and returns the message of the Error it must throw with `code`.
template <typename Parse>
std::string error_of(const Parse& parse, ErrorCode code = ErrorCode::kParse) {
  try {
    parse();
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), code) << error.what();
    return error.what();
  }
  ADD_FAILURE() << "no error thrown";
  return {};
}

std::string node_error(const std::string& text) {
  return error_of([&] { parse_node(text, "in.node"); });
}
std::string poly_error(const std::string& text) {
  return error_of([&] { parse_poly(text, "in.poly"); });
}
std::string ele_error(const std::string& text, std::size_t vertices = 4, int first = 1) {
  return error_of([&] { parse_ele(text, "in.ele", vertices, first); });
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::filesystem::path data_dir() {
  return testing::source_dir() / "tests" / "data";
}

std::vector<std::string> folder_entries(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The unit square of tests/data: 0(0,0) 1(1,0) 2(1,1) 3(0,1), triangles (0,1,2) and (0,2,3).
Mesh unit_square() {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

std::vector<double> coordinates(const std::vector<Point>& points) {
  std::vector<double> values;
  for (const Point& p : points) {
    values.push_back(p.x);
    values.push_back(p.y);
  }
  return values;
}

// ---------------------------------------------------------------------------------------------
// .node

TEST(ParseNode, OneBasedWithAttributesAndMarkers) {
  const NodeFile nodes = parse_node(
      "# comment line\n"
      "3 2 2 1\n"
      "1 0.5 -1.5  7 8  3\n"
      "\n"
      "2 1e3 2E-2  9 10 0   # trailing comment\n"
      "3 -0 4  11 12 -5\n",
      "in.node");
  EXPECT_EQ(nodes.first_index, 1);
  ASSERT_EQ(nodes.points.size(), 3u);
  EXPECT_EQ(nodes.points[0], (Point{0.5, -1.5}));
  EXPECT_EQ(nodes.points[1], (Point{1000.0, 0.02}));
  EXPECT_TRUE(std::signbit(nodes.points[2].x));
  EXPECT_EQ(nodes.attribute_count, 2);
  EXPECT_EQ(nodes.attributes, (std::vector<double>{7, 8, 9, 10, 11, 12}));
  EXPECT_TRUE(nodes.has_markers);
  EXPECT_EQ(nodes.markers, (std::vector<int>{3, 0, -5}));
}

TEST(ParseNode, ZeroBasedNumbering) {
  const NodeFile nodes = parse_node("2 2 0 0\n0 1 2\n1 3 4\n", "in.node");
  EXPECT_EQ(nodes.first_index, 0);
  EXPECT_EQ(nodes.points, (std::vector<Point>{{1, 2}, {3, 4}}));
  EXPECT_FALSE(nodes.has_markers);
  EXPECT_TRUE(nodes.markers.empty());
}

TEST(ParseNode, WhitespaceVariantsAndNumberForms) {
  // CRLF line ends, tabs, no newline at the end, and the number forms real files use.
  const NodeFile nodes = parse_node(
      "4\t2\t0\t0\r\n"
      "1\t-.000000E+00\t+1.5\r\n"
      "2  .5  5.\r\n"
      "3  0.418893E+02  -1e-300\r\n"
      "4  4e-320  1.7976931348623157e308",
      "in.node");
  ASSERT_EQ(nodes.points.size(), 4u);
  EXPECT_EQ(nodes.points[0].x, 0.0);
  EXPECT_TRUE(std::signbit(nodes.points[0].x));
  EXPECT_EQ(nodes.points[0].y, 1.5);
  EXPECT_EQ(nodes.points[1], (Point{0.5, 5.0}));
  EXPECT_EQ(nodes.points[2], (Point{41.8893, -1e-300}));
  EXPECT_EQ(nodes.points[3].x, 4e-320);  // subnormal
  EXPECT_EQ(nodes.points[3].y, std::numeric_limits<double>::max());
}

TEST(ParseNode, OmittedHeaderFieldsTakeTriangleDefaults) {
  const NodeFile nodes = parse_node("2\n1 0 0\n2 1 1\n", "in.node");
  EXPECT_EQ(nodes.points.size(), 2u);
  EXPECT_EQ(nodes.attribute_count, 0);
  EXPECT_FALSE(nodes.has_markers);
}

TEST(ParseNode, EmptyVertexList) {
  const NodeFile nodes = parse_node("0 2 0 0\n", "in.node");
  EXPECT_TRUE(nodes.points.empty());
}

TEST(ParseNodeErrors, EmptyOrTruncatedFile) {
  EXPECT_THAT(node_error(""),
              HasSubstr("in.node:1:1: unexpected end of file: expected the header"));
  EXPECT_THAT(node_error("# only a comment\n"), HasSubstr("in.node:2:1: unexpected end of file"));
  EXPECT_THAT(node_error("3 2 0 0\n1 0.5 0.5\n2 1.5 0.5\n"),
              HasSubstr("in.node:4:1: unexpected end of file: expected vertex 3 of the 3 "
                        "vertices that the header announces"));
}

TEST(ParseNodeErrors, HeaderValues) {
  EXPECT_THAT(node_error("1 3 0 0\n1 0 0 0\n"),
              HasSubstr("in.node:1:3: expected the dimension 2 (the vertices of a planar "
                        "mesh), found 3"));
  EXPECT_THAT(node_error("1 2 0 2\n1 0 0 0\n"),
              HasSubstr("in.node:1:7: expected the number of vertex boundary markers from 0 to "
                        "1, found 2"));
  EXPECT_THAT(node_error("-1 2 0 0\n"),
              HasSubstr("in.node:1:1: expected the number of vertices from 0 to 4294967294, "
                        "found -1"));
  EXPECT_THAT(node_error("1000000000000 2 0 0\n1 0 0\n"), HasSubstr("found 1000000000000"));
  EXPECT_THAT(node_error("1 2 0 0 9\n1 0 0\n"),
              HasSubstr("in.node:1:9: expected the end of the vertex header, found an extra "
                        "field '9'"));
  EXPECT_THAT(node_error("two 2 0 0\n"),
              HasSubstr("in.node:1:1: expected the number of vertices (an integer), found "
                        "'two'"));
  EXPECT_THAT(node_error("99999999999999999999 2 0 0\n"),
              HasSubstr("(an integer in the 64-bit range), found '99999999999999999999'"));
}

TEST(ParseNodeErrors, AbsurdCountIsRefusedBeforeAllocating) {
  // A count the rest of the file cannot hold: one record takes at least 6 bytes here.
  const std::string message = node_error("1000000000 2 0 0\n1 0 0\n2 1 1\n");
  EXPECT_THAT(message, HasSubstr("in.node:1:1: the header announces 1000000000 vertices, but the "
                                 "13 bytes left in the file can hold at most 2"));
  // Attributes count too: 4 billion attributes per vertex cannot fit either.
  EXPECT_THAT(node_error("3 2 2000000000 0\n1 0 0\n"),
              HasSubstr("the header announces 3 vertices"));
}

TEST(ParseNodeErrors, BadNumbers) {
  EXPECT_THAT(node_error("1 2 0 0\n1 abc 0\n"),
              HasSubstr("in.node:2:3: expected the x coordinate of vertex 1 (a number), found "
                        "'abc'"));
  EXPECT_THAT(node_error("1 2 0 0\n1 0 nan\n"),
              HasSubstr("in.node:2:5: expected the y coordinate of vertex 1 (a finite number), "
                        "found 'nan'"));
  EXPECT_THAT(node_error("1 2 0 0\n1 -inf 0\n"), HasSubstr("(a finite number), found '-inf'"));
  EXPECT_THAT(node_error("1 2 0 0\n1 1e999 0\n"),
              HasSubstr("(a number within the range of a double), found '1e999'"));
  EXPECT_THAT(node_error("1 2 0 0\n1 1.5x 0\n"), HasSubstr("(a number), found '1.5x'"));
  EXPECT_THAT(node_error("1 2 0 0\n1 0x10 0\n"), HasSubstr("(a number), found '0x10'"));
  EXPECT_THAT(node_error("1 2 0 0\n1 +-1 0\n"), HasSubstr("(a number), found '+-1'"));
  EXPECT_THAT(node_error("1 2 0 0\n1 1,5 0\n"), HasSubstr("(a number), found '1,5'"));
  EXPECT_THAT(node_error("1 2 0 1\n1 0 0 1.5\n"),
              HasSubstr("in.node:2:7: expected the boundary marker of vertex 1 (an integer), "
                        "found '1.5'"));
  EXPECT_THAT(node_error("1 2 0 1\n1 0 0 3000000000\n"),
              HasSubstr("expected the boundary marker of vertex 1 from -2147483648 to "
                        "2147483647, found 3000000000"));
  EXPECT_THAT(node_error(std::string("1 2 0 0\n1 \x01\xff 0\n")), HasSubstr("found '\\x01\\xff'"));
}

TEST(ParseNodeErrors, VertexNumbering) {
  EXPECT_THAT(node_error("2 2 0 0\n5 0 0\n6 1 1\n"),
              HasSubstr("in.node:2:1: expected the first vertex to be numbered 0 or 1, found 5"));
  EXPECT_THAT(node_error("3 2 0 0\n1 0 0\n2 1 1\n2 2 2\n"),
              HasSubstr("in.node:4:1: expected vertex number 3, found 2: vertex 2 is listed "
                        "twice"));
  EXPECT_THAT(node_error("3 2 0 0\n1 0 0\n2 1 1\n4 2 2\n"),
              HasSubstr("in.node:4:1: expected vertex number 3, found 4: vertices must be "
                        "numbered consecutively from 1"));
  EXPECT_THAT(node_error("2 2 0 0\n0 0 0\n0 1 1\n"),
              HasSubstr("expected vertex number 1, found 0: vertex 0 is listed twice"));
}

TEST(ParseNodeErrors, WrongFieldCounts) {
  EXPECT_THAT(node_error("1 2 0 0\n1 0 0 7\n"),
              HasSubstr("in.node:2:7: expected the end of the line of vertex 1, found an extra "
                        "field '7' (the header announces 0 attributes and no boundary marker "
                        "per vertex)"));
  EXPECT_THAT(node_error("2 2 1 1\n1 0 0 5 1\n2 1 1 6\n"),
              HasSubstr("in.node:3:8: expected the boundary marker of vertex 2, found the end "
                        "of the line"));
  EXPECT_THAT(node_error("1 2 0 0\n1 0\n"),
              HasSubstr("in.node:2:4: expected the y coordinate of vertex 1, found the end of "
                        "the line"));
  EXPECT_THAT(node_error("1 2 0 0\n1 0 0\n2 1 1\n"),
              HasSubstr("in.node:3:1: expected the end of the file after the last vertex, found "
                        "'2'"));
}

// ---------------------------------------------------------------------------------------------
// Plain point lists

TEST(ParsePointList, PointsCommentsAndBlankLines) {
  const NodeFile nodes =
      parse_point_list("# x y\n0 0\n\n  1.5 -2   # a point\n\t3e2 4\r\n", "in.xy");
  EXPECT_EQ(nodes.points, (std::vector<Point>{{0, 0}, {1.5, -2}, {300, 4}}));
  EXPECT_EQ(nodes.first_index, 1);
  EXPECT_EQ(nodes.attribute_count, 0);
  EXPECT_FALSE(nodes.has_markers);
  EXPECT_TRUE(parse_point_list("", "in.xy").points.empty());
}

TEST(ParsePointList, Errors) {
  EXPECT_THAT(error_of([] { parse_point_list("0 0\n1 1 1\n", "in.xy"); }),
              HasSubstr("in.xy:2:5: expected the end of the line of point 2, found an extra "
                        "field '1' (a point list holds one 'x y' pair per line"));
  EXPECT_THAT(error_of([] { parse_point_list("0 0\n\n1\n", "in.xy"); }),
              HasSubstr("in.xy:3:2: expected the y coordinate of point 2, found the end of the "
                        "line"));
  EXPECT_THAT(error_of([] { parse_point_list("0 inf\n", "in.xy"); }),
              HasSubstr("in.xy:1:3: expected the y coordinate of point 1 (a finite number)"));
}

// ---------------------------------------------------------------------------------------------
// .poly

const char* const kPoly =
    "# A square with a hole and two regions\n"
    "4 2 0 1\n"
    "1 0 0 1\n"
    "2 4 0 1\n"
    "3 4 4 2\n"
    "4 0 4 2\n"
    "4 1\n"
    "1 1 2 10\n"
    "2 2 3 11\n"
    "3 3 4 12\n"
    "4 4 1 13\n"
    "1\n"
    "1 2 2\n"
    "3\n"
    "1 1 1 5 0.25\n"
    "2 3 3 6\n"
    "3 3 1 7 -1\n";

TEST(ParsePoly, AllSections) {
  const PolyFile poly = parse_poly(kPoly, "in.poly");
  EXPECT_FALSE(poly.vertices_in_node_file);
  EXPECT_EQ(poly.nodes.points.size(), 4u);
  EXPECT_EQ(poly.nodes.markers, (std::vector<int>{1, 1, 2, 2}));
  EXPECT_TRUE(poly.has_segment_markers);
  ASSERT_EQ(poly.segments.size(), 4u);
  EXPECT_EQ(poly.segments[0].a, 0u);
  EXPECT_EQ(poly.segments[0].b, 1u);
  EXPECT_EQ(poly.segments[0].marker, 10);
  EXPECT_EQ(poly.segments[3].a, 3u);
  EXPECT_EQ(poly.segments[3].b, 0u);
  EXPECT_EQ(poly.holes, (std::vector<Point>{{2, 2}}));
  ASSERT_EQ(poly.regions.size(), 3u);
  EXPECT_EQ(poly.regions[0].point, (Point{1, 1}));
  EXPECT_EQ(poly.regions[0].attribute, 5.0);
  EXPECT_TRUE(poly.regions[0].has_max_area);
  EXPECT_EQ(poly.regions[0].max_area, 0.25);
  // No max-area column, and a negative bound: both mean no area constraint.
  EXPECT_FALSE(poly.regions[1].has_max_area);
  EXPECT_EQ(poly.regions[1].max_area, -1.0);
  EXPECT_FALSE(poly.regions[2].has_max_area);
  EXPECT_EQ(poly.regions[2].attribute, 7.0);
}

TEST(ParsePoly, RegionSectionIsOptionalAndSegmentMarkersDefaultToZero) {
  const PolyFile poly = parse_poly("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2\n1 1 2\n2 2 3\n0\n", "p");
  EXPECT_FALSE(poly.has_segment_markers);
  ASSERT_EQ(poly.segments.size(), 2u);
  EXPECT_EQ(poly.segments[1].marker, 0);
  EXPECT_TRUE(poly.holes.empty());
  EXPECT_TRUE(poly.regions.empty());
}

TEST(ParsePoly, ZeroBasedFileFromDataFolder) {
  const PolyFile poly = read_poly(data_dir() / "frame_zero_based.poly");
  EXPECT_EQ(poly.nodes.first_index, 0);
  ASSERT_EQ(poly.nodes.points.size(), 8u);
  EXPECT_EQ(poly.nodes.points[0], (Point{-1, -1}));
  EXPECT_EQ(poly.nodes.points[4], (Point{-0.5, -0.5}));
  ASSERT_EQ(poly.segments.size(), 8u);
  EXPECT_EQ(poly.segments[3].a, 3u);
  EXPECT_EQ(poly.segments[3].b, 0u);
  EXPECT_EQ(poly.segments[7].marker, 2);
  EXPECT_EQ(poly.holes, (std::vector<Point>{{0, 0}}));
  ASSERT_EQ(poly.regions.size(), 2u);
  EXPECT_TRUE(poly.regions[0].has_max_area);
  EXPECT_EQ(poly.regions[0].max_area, 0.01);
  EXPECT_FALSE(poly.regions[1].has_max_area);
}

TEST(ParsePoly, VerticesInSeparateNodeFile) {
  const std::string text = "0 2 0 0\n2 1\n1 0 1 5\n2 1 2 6\n0\n";
  const NodeFile nodes = parse_node("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n", "in.node");
  const PolyFile poly = parse_poly(text, "in.poly", &nodes);
  EXPECT_TRUE(poly.vertices_in_node_file);
  EXPECT_TRUE(poly.nodes.points.empty());
  // The .node file numbers from 0, so the endpoint numbers are the indices.
  ASSERT_EQ(poly.segments.size(), 2u);
  EXPECT_EQ(poly.segments[0].a, 0u);
  EXPECT_EQ(poly.segments[0].b, 1u);
  EXPECT_EQ(poly.segments[1].b, 2u);
  EXPECT_THAT(error_of([&] { parse_poly("0 2 0 0\n1 0\n1 1 3\n0\n", "in.poly", &nodes); }),
              HasSubstr("in.poly:3:5: second endpoint of segment 1 is 3, out of range: vertices "
                        "are numbered 0 to 2"));
  EXPECT_THAT(poly_error("0 2 0 0\n1 0\n1 1 2\n0\n"),
              HasSubstr("in.poly:3:3: first endpoint of segment 1 is 1, out of range: the file "
                        "lists no vertices, and no .node file was given"));
}

TEST(ReadPoly, LoadsTheSiblingNodeFile) {
  const PolyFile poly = read_poly(data_dir() / "unit_square.poly");
  EXPECT_TRUE(poly.vertices_in_node_file);
  ASSERT_EQ(poly.nodes.points.size(), 4u);
  EXPECT_EQ(poly.nodes.attributes, (std::vector<double>{10.5, 11.5, 12.5, 13.5}));
  ASSERT_EQ(poly.segments.size(), 4u);
  EXPECT_EQ(poly.segments[3].a, 3u);
  EXPECT_EQ(poly.segments[3].b, 0u);
  EXPECT_EQ(poly.segments[3].marker, 8);
}

TEST(ParsePolyErrors, SegmentsHolesRegions) {
  const std::string vertices = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
  EXPECT_THAT(poly_error(vertices + "2 0\n1 1 2\n2 2 9\n0\n"),
              HasSubstr("in.poly:8:5: second endpoint of segment 2 is 9, out of range: vertices "
                        "are numbered 1 to 4"));
  EXPECT_THAT(poly_error(vertices + "1 0\n1 0 2\n0\n"),
              HasSubstr("in.poly:7:3: first endpoint of segment 1 is 0, out of range"));
  EXPECT_THAT(poly_error(vertices + "1 0\n1 -9223372036854775808 2\n0\n"),
              HasSubstr("first endpoint of segment 1 is -9223372036854775808, out of range"));
  EXPECT_THAT(poly_error(vertices + "1 0\n1 1 2\n"),
              HasSubstr("in.poly:8:1: unexpected end of file: expected the number of holes"));
  EXPECT_THAT(poly_error(vertices),
              HasSubstr("in.poly:6:1: unexpected end of file: expected the segment header"));
  EXPECT_THAT(poly_error(vertices + "2 0\n1   1   2\n"),
              HasSubstr("in.poly:8:1: unexpected end of file: expected segment 2 of the 2 segments "
                        "that the header announces"));
  EXPECT_THAT(poly_error(vertices + "1 0\n1 1 2 4\n0\n"),
              HasSubstr("in.poly:7:7: expected the end of the line of segment 1, found an extra "
                        "field '4' (the header announces no markers)"));
  EXPECT_THAT(poly_error(vertices + "1 1\n1 1 2\n0\n"),
              HasSubstr("in.poly:7:6: expected the boundary marker of segment 1, found the end "
                        "of the line"));
  EXPECT_THAT(poly_error(vertices + "2 0\n1 1 2\n3 2 3\n0\n"),
              HasSubstr("in.poly:8:1: expected segment number 2, found 3"));
  EXPECT_THAT(poly_error(vertices + "0\n1\n1 nan 0\n"),
              HasSubstr("in.poly:8:3: expected the x coordinate of hole 1 (a finite number)"));
  EXPECT_THAT(poly_error(vertices + "0\n1\n1 0 0 1\n"),
              HasSubstr("in.poly:8:7: expected the end of the line of hole 1"));
  EXPECT_THAT(poly_error(vertices + "0\n0\n1\n1 0.5 0.5\n"),
              HasSubstr("in.poly:9:10: expected the attribute of region 1, found the end of the "
                        "line"));
  EXPECT_THAT(poly_error(vertices + "0\n0\n1\n1 0.5 0.5 1 0.1 9\n"),
              HasSubstr("expected the end of the line of region 1, found an extra field '9'"));
  EXPECT_THAT(poly_error(vertices + "0\n0\n0\n0\n"),
              HasSubstr("in.poly:9:1: expected the end of the file after the regions section, "
                        "found '0'"));
  EXPECT_THAT(poly_error(vertices + "0\n0\n5\n1 0 0 0\n"),
              HasSubstr("in.poly:8:1: the header announces 5 regions"));
}

// ---------------------------------------------------------------------------------------------
// .ele and .edge

TEST(ParseEle, ThreeNodeTrianglesWithAttributes) {
  const EleFile ele = parse_ele("2 3 2\n1 1 2 3 0.5 7\n2 1 3 4 1.5 8\n", "in.ele", 4, 1);
  EXPECT_EQ(ele.first_index, 1);
  EXPECT_EQ(ele.nodes_per_triangle, 3);
  EXPECT_EQ(ele.triangles, (std::vector<std::array<VertexId, 3>>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_TRUE(ele.midpoints.empty());
  EXPECT_EQ(ele.attribute_count, 2);
  EXPECT_EQ(ele.attributes, (std::vector<double>{0.5, 7, 1.5, 8}));
}

TEST(ParseEle, ZeroBasedTrianglesAndVertices) {
  const EleFile ele = parse_ele("1 3 0\n0 0 1 2\n", "in.ele", 3, 0);
  EXPECT_EQ(ele.first_index, 0);
  EXPECT_EQ(ele.triangles, (std::vector<std::array<VertexId, 3>>{{0, 1, 2}}));
  // Triangle numbers and vertex numbers have their own starts.
  const EleFile mixed = parse_ele("1\n1 0 1 2\n", "in.ele", 3, 0);
  EXPECT_EQ(mixed.first_index, 1);
  EXPECT_EQ(mixed.triangles[0], (std::array<VertexId, 3>{0, 1, 2}));
}

TEST(ParseEle, SixNodeTriangles) {
  // Corners 1 2 3; node 4 is the midpoint opposite corner 1 (on edge 2-3), and so on.
  const EleFile ele = parse_ele("1 6 0\n1 1 2 3 5 6 4\n", "in.ele", 6, 1);
  EXPECT_EQ(ele.nodes_per_triangle, 6);
  EXPECT_EQ(ele.triangles[0], (std::array<VertexId, 3>{0, 1, 2}));
  ASSERT_EQ(ele.midpoints.size(), 1u);
  EXPECT_EQ(ele.midpoints[0], (std::array<VertexId, 3>{4, 5, 3}));
}

TEST(ParseEleErrors, Messages) {
  EXPECT_THAT(ele_error("1 3 0\n1 1 2 5\n"),
              HasSubstr("in.ele:2:7: third corner of triangle 1 is 5, out of range: vertices "
                        "are numbered 1 to 4"));
  EXPECT_THAT(ele_error("1 3 0\n1 1 2 2\n"),
              HasSubstr("in.ele:2:1: triangle 1 repeats a vertex: its corners are 1, 2 and 2"));
  EXPECT_THAT(ele_error("1 4 0\n1 1 2 3 4\n"),
              HasSubstr("in.ele:1:3: expected 3 or 6 nodes per triangle, found 4"));
  EXPECT_THAT(ele_error("2 3 0\n1   1   2   3\n"),
              HasSubstr("in.ele:3:1: unexpected end of file: expected triangle 2 of the 2 "
                        "triangles that the header announces"));
  EXPECT_THAT(ele_error("1 3 1\n1 1 2 3\n"),
              HasSubstr("in.ele:2:8: expected the attribute of triangle 1, found the end of the "
                        "line"));
  EXPECT_THAT(ele_error("1 3 0\n1 1 2 3 1\n"),
              HasSubstr("expected the end of the line of triangle 1, found an extra field '1' "
                        "(the header announces 3 nodes and 0 attributes per triangle)"));
  EXPECT_THAT(ele_error("1 6 0\n1 1 2 3 4 5 7\n", 6),
              HasSubstr("in.ele:2:13: sixth node of triangle 1 is 7, out of range"));
  EXPECT_THAT(ele_error("1 3 0\n1 1 2 3\n", 0),
              HasSubstr("first corner of triangle 1 is 1, out of range: the .node file lists no "
                        "vertices"));
  EXPECT_THAT(ele_error("4000000000 3 0\n1 1 2 3\n"),
              HasSubstr("in.ele:1:1: the header announces 4000000000 triangles"));
}

TEST(ParseEdge, EdgesMarkersAndRays) {
  const EdgeFile edges = parse_edge("2 1\n1 1 2 5\n2 2 3 0\n", "in.edge", 3, 1);
  EXPECT_EQ(edges.edges, (std::vector<std::array<VertexId, 2>>{{0, 1}, {1, 2}}));
  EXPECT_EQ(edges.markers, (std::vector<int>{5, 0}));
  EXPECT_THAT(error_of([] { parse_edge("1 0\n1 1 -1 0.5 0.5\n", "v.edge", 3, 1); }),
              HasSubstr("v.edge:2:5: edge 1 is a Voronoi ray (second endpoint -1), not an edge "
                        "of a mesh"));
}

// ---------------------------------------------------------------------------------------------
// Real files

TEST(Corpus, EveryPolyFileParses) {
  const std::filesystem::path corpus = std::filesystem::path(PLANEMESH_SHARED_DIR) / "corpus";
  if (!std::filesystem::is_directory(corpus)) {
    GTEST_SKIP() << "no corpus folder at " << corpus.string();
  }
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus)) {
    if (entry.path().extension() != ".poly") continue;
    ++files;
    SCOPED_TRACE(entry.path().filename().string());
    PolyFile poly;
    ASSERT_NO_THROW(poly = read_poly(entry.path()));
    EXPECT_FALSE(poly.nodes.points.empty());
    const std::string name = entry.path().stem().string();
    if (name == "A") {
      EXPECT_EQ(poly.nodes.points.size(), 29u);
      EXPECT_EQ(poly.nodes.attribute_count, 1);
      EXPECT_EQ(poly.segments.size(), 29u);
      EXPECT_EQ(poly.holes.size(), 1u);
    } else if (name == "la") {
      // -.000000E+00 coordinates, markers, regions without a max-area column.
      EXPECT_EQ(poly.nodes.points.size(), 141u);
      EXPECT_TRUE(std::signbit(poly.nodes.points[0].y));
      EXPECT_EQ(poly.nodes.markers[0], 101);
      EXPECT_EQ(poly.segments.size(), 148u);
      ASSERT_EQ(poly.regions.size(), 6u);
      EXPECT_FALSE(poly.regions[0].has_max_area);
      EXPECT_EQ(poly.regions[0].attribute, 0.05);
    } else if (name == "face") {
      EXPECT_EQ(poly.nodes.points.size(), 26u);
      EXPECT_EQ(poly.segments.size(), 22u);
      EXPECT_EQ(poly.holes.size(), 3u);
    } else if (name == "gmsh_many_holes") {
      EXPECT_EQ(poly.nodes.points.size(), 19795u);
      EXPECT_EQ(poly.holes.size(), 1521u);
    } else if (name == "gmsh_machine") {
      EXPECT_EQ(poly.regions.size(), 142u);
    }
  }
  EXPECT_GE(files, 1);
}

// Every truncation and many random byte changes of a valid file are either read or refused with
// a parse error: nothing else may escape, and nothing may crash.
TEST(Robustness, DamagedFilesFailCleanly) {
  const std::string original = kPoly;
  const auto attempt = [](const std::string& text) {
    try {
      parse_poly(text, "in.poly");
      parse_node(text, "in.node");
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), ErrorCode::kParse) << error.what();
    }
  };
  for (std::size_t length = 0; length <= original.size(); ++length) {
    attempt(original.substr(0, length));
  }
  std::mt19937 random(12345);
  static constexpr char kAlphabet[] = "0123456789 \n\t#.-+eE\r\x7f\0xnaif";
  const std::string alphabet(kAlphabet, sizeof kAlphabet - 1);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = original;
    const int changes = 1 + static_cast<int>(random() % 4);
    for (int c = 0; c < changes; ++c) {
      text[random() % text.size()] = alphabet[random() % alphabet.size()];
    }
    attempt(text);
  }
}

// ---------------------------------------------------------------------------------------------
// Formatting

TEST(FormatNode, ExactText) {
  Mesh mesh = unit_square();
  mesh.points[1] = {0.1, -2.5e-300};
  EXPECT_EQ(format_node(mesh), "4 2 0 0\n1 0 0\n2 0.1 -2.5e-300\n3 1 1\n4 0 1\n");
  mesh.attribute_count = 1;
  mesh.point_attributes = {1, 2, 3, 4.5};
  mesh.point_markers = {0, 1, 2, -3};
  EXPECT_EQ(format_node(mesh, 0),
            "4 2 1 1\n0 0 0 1 0\n1 0.1 -2.5e-300 2 1\n2 1 1 3 2\n3 0 1 4.5 -3\n");
}

TEST(FormatNode, IntegersAtEveryDigitCount) {
  const std::vector<int> values = {
      0,          9,          10,     99,      100,       999,        1000,      9999,
      10000,      99999,      100000, 9999999, 10000000,  99999999,   100000000, 999999999,
      1000000000, 2147483647, -1,     -10000,  -99999999, -100000000, INT_MIN};
  Mesh mesh;
  mesh.points.assign(values.size(), {0.5, 0.25});
  mesh.point_markers = values;
  const std::string text = format_node(mesh);
  std::string expected = std::to_string(values.size()) + " 2 0 1\n";
  for (std::size_t v = 0; v < values.size(); ++v) {
    expected += std::to_string(v + 1) + " 0.5 0.25 " + std::to_string(values[v]) + "\n";
  }
  EXPECT_EQ(text, expected);
  EXPECT_EQ(parse_node(text, "out.node").markers, values);
}

TEST(FormatEle, ExactTextWithAndWithoutRegions) {
  Mesh mesh = unit_square();
  EXPECT_EQ(format_ele(mesh), "2 3 0\n1 1 2 3\n2 1 3 4\n");
  mesh.triangle_regions = {4, -2};
  EXPECT_EQ(format_ele(mesh, 0), "2 3 1\n0 0 1 2 4\n1 0 2 3 -2\n");
}

TEST(FormatPoly, VerticesSegmentsAndNoHoles) {
  Mesh mesh = unit_square();
  mesh.segments = {{0, 1, 5}, {3, 0, 0}};
  EXPECT_EQ(format_poly(mesh), "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n2 1\n1 1 2 5\n2 4 1 0\n0\n");
  const PolyFile poly = parse_poly(format_poly(mesh, 0), "out.poly");
  EXPECT_EQ(poly.nodes.first_index, 0);
  ASSERT_EQ(poly.segments.size(), 2u);
  EXPECT_EQ(poly.segments[1].a, 3u);
  EXPECT_EQ(poly.segments[0].marker, 5);
}

// The unit cells of an n x n grid but the `removed` ones, each cut along its diagonal; every
// boundary edge is a segment, and the cell (i, j) is the square [i, i + 1] x [j, j + 1].
Mesh grid_without(int n, const std::vector<std::pair<int, int>>& removed) {
  Mesh mesh;
  const auto id = [n](int i, int j) { return static_cast<VertexId>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.points.push_back({double(i), double(j)});
  std::map<std::pair<VertexId, VertexId>, int> edge_uses;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (std::find(removed.begin(), removed.end(), std::pair{i, j}) != removed.end()) continue;
      const VertexId a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
      for (const auto& [u, v] : {std::pair{a, b}, {b, c}, {c, d}, {d, a}})
        ++edge_uses[{std::min(u, v), std::max(u, v)}];
    }
  }
  for (const auto& [edge, uses] : edge_uses)
    if (uses == 1) mesh.segments.push_back({edge.first, edge.second, 0});
  mesh.triangle_regions.assign(mesh.triangles.size(), 0);
  return mesh;
}

bool in_some_triangle(const Mesh& mesh, Point p) {
  return std::any_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const auto& t) {
    const Point a = mesh.points[t[0]], b = mesh.points[t[1]], c = mesh.points[t[2]];
    return orient2d(a, b, p) != Sign::kNegative && orient2d(b, c, p) != Sign::kNegative &&
           orient2d(c, a, p) != Sign::kNegative;
  });
}

bool in_cell(Point p, std::pair<int, int> cell) {
  return p.x > cell.first && p.x < cell.first + 1 && p.y > cell.second && p.y < cell.second + 1;
}

// Two holes that touch at a corner, and a notch of the outer boundary touching one of them: the
// loops meet at vertices, and each hole still gets one point inside it.
TEST(FormatPoly, OneHolePointInsideEachHoleOfTheMesh) {
  const Mesh mesh = grid_without(4, {{1, 1}, {2, 2}, {3, 3}});
  const PolyFile poly = parse_poly(format_poly(mesh), "out.poly");
  ASSERT_EQ(poly.holes.size(), 2u);
  for (const Point& hole : poly.holes) {
    EXPECT_FALSE(in_some_triangle(mesh, hole)) << hole.x << " " << hole.y;
    EXPECT_TRUE(in_cell(hole, {1, 1}) || in_cell(hole, {2, 2})) << hole.x << " " << hole.y;
  }
  EXPECT_NE(in_cell(poly.holes[0], {1, 1}), in_cell(poly.holes[1], {1, 1}));
  ASSERT_EQ(poly.regions.size(), 1u);
  EXPECT_TRUE(in_some_triangle(mesh, poly.regions[0].point));
}

// An island of mesh inside a hole: one hole point, in the ring around the island, and a region
// line for the island as for the rest.
TEST(FormatPoly, IslandInsideAHoleGetsItsOwnRegion) {
  std::vector<std::pair<int, int>> ring;
  for (int j = 1; j <= 3; ++j)
    for (int i = 1; i <= 3; ++i)
      if (i != 2 || j != 2) ring.emplace_back(i, j);
  Mesh mesh = grid_without(5, ring);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    if (mesh.points[mesh.triangles[t][0]].x == 2 && mesh.points[mesh.triangles[t][0]].y == 2)
      mesh.triangle_regions[t] = 7;
  mesh.region_attributes = {0.5, 1, 2, 3, 4, 5, 6, 7.25};
  const PolyFile poly = parse_poly(format_poly(mesh, 0), "out.poly");
  ASSERT_EQ(poly.holes.size(), 1u);
  const Point hole = poly.holes[0];
  EXPECT_FALSE(in_some_triangle(mesh, hole));
  EXPECT_TRUE(
      std::any_of(ring.begin(), ring.end(), [&](auto cell) { return in_cell(hole, cell); }));
  ASSERT_EQ(poly.regions.size(), 2u);
  std::vector<double> attributes;
  for (const auto& region : poly.regions) {
    EXPECT_TRUE(in_some_triangle(mesh, region.point));
    EXPECT_EQ(in_cell(region.point, {2, 2}), region.attribute == 7.25);
    EXPECT_FALSE(region.has_max_area);
    attributes.push_back(region.attribute);
  }
  std::sort(attributes.begin(), attributes.end());
  EXPECT_EQ(attributes, (std::vector<double>{0.5, 7.25}));
}

// Meshed again from its .poly, a mesh with holes and sub-domains covers the same area in each
// sub-domain: without the hole points the holes would be filled.
TEST(FormatPoly, MeshingTheWrittenFileCoversTheSameDomain) {
  const MeshResult original =
      generate(read_domain_json(testing::source_dir() / "examples/multi_region.json"));
  const PolyFile poly = parse_poly(format_poly(original.mesh), "out.poly");
  EXPECT_GE(poly.holes.size(), 1u);
  MeshOptions exact;
  exact.refine.mode = RefineMode::kNone;
  const MeshResult again = generate(domain_from_poly(poly).domain, exact);
  const auto areas = [](const Mesh& mesh) {
    std::map<double, double> by_attribute;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Point a = mesh.points[mesh.triangles[t][0]], b = mesh.points[mesh.triangles[t][1]],
                  c = mesh.points[mesh.triangles[t][2]];
      const int region = mesh.triangle_regions[t];
      const double attribute = mesh.region_attributes.empty()
                                   ? region
                                   : mesh.region_attributes[static_cast<std::size_t>(region)];
      by_attribute[attribute] += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    }
    return by_attribute;
  };
  const auto before = areas(original.mesh);
  const auto after = areas(again.mesh);
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [attribute, area] : before) {
    ASSERT_TRUE(after.count(attribute)) << attribute;
    EXPECT_NEAR(after.at(attribute), area, 1e-9 * area) << attribute;
  }
}

TEST(FormatEdge, EveryEdgeOnceWithTriangleMarkers) {
  Mesh mesh = unit_square();
  mesh.segments = {{1, 0, 9}, {0, 2, 4}, {2, 3, 0}};
  // Computed neighbours (none given): the diagonal 0-2 is the one interior edge.
  EXPECT_EQ(format_edge(mesh),
            "5 1\n"
            "1 2 3 1\n"    // triangle 0, edge opposite vertex 0: boundary
            "2 3 1 4\n"    // the diagonal, a segment with marker 4
            "3 1 2 9\n"    // boundary segment with marker 9
            "4 3 4 1\n"    // boundary segment with marker 0: boundary gets 1
            "5 4 1 1\n");  // boundary
  mesh.segments.clear();
  const EdgeFile edges = parse_edge(format_edge(mesh, 0), "out.edge", 4, 0);
  EXPECT_EQ(edges.markers, (std::vector<int>{1, 0, 1, 1, 1}));
}

TEST(FormatNeigh, MinusOneForNoNeighbour) {
  Mesh mesh = unit_square();
  EXPECT_EQ(format_neigh(mesh), "2 3\n1 -1 2 -1\n2 -1 -1 1\n");
  mesh.neighbors = {{kInvalid, 1, kInvalid}, {kInvalid, kInvalid, 0}};
  EXPECT_EQ(format_neigh(mesh, 0), "2 3\n0 -1 1 -1\n1 -1 -1 0\n");
}

TEST(FormatErrors, InconsistentMeshes) {
  Mesh mesh = unit_square();
  EXPECT_THAT(error_of([&] { format_node(mesh, 2); }, ErrorCode::kInvalidInput),
              HasSubstr("first index of a Triangle file must be 0 or 1, not 2"));
  mesh.attribute_count = 2;
  EXPECT_THAT(error_of([&] { format_node(mesh); }, ErrorCode::kInvalidInput),
              HasSubstr("0 point attributes for 4 vertices of 2 attributes"));
  mesh.attribute_count = 0;
  mesh.points[2].y = std::nan("");
  EXPECT_THAT(error_of([&] { format_node(mesh); }, ErrorCode::kInvalidInput),
              HasSubstr("vertex id 2 has a non-finite coordinate"));
  mesh.points[2].y = 1;
  mesh.triangles[1][2] = 4;
  EXPECT_THAT(error_of([&] { format_ele(mesh); }, ErrorCode::kInvalidInput),
              HasSubstr("triangle id 1 refers to vertex id 4 of 4"));
  mesh = unit_square();
  mesh.triangles.push_back({0, 2, 1});  // a third triangle on the diagonal
  EXPECT_THAT(error_of([&] { format_edge(mesh); }, ErrorCode::kInvalidInput),
              HasSubstr("is shared by more than two triangles"));
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(RoundTrip, CoordinatesKeepEveryBit) {
  std::mt19937_64 random(99);
  Mesh mesh;
  const double special[] = {0.0,
                            -0.0,
                            std::numeric_limits<double>::max(),
                            std::numeric_limits<double>::lowest(),
                            std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::denorm_min(),
                            -std::numeric_limits<double>::denorm_min(),
                            0.1,
                            1.0 / 3.0,
                            1e22,
                            1e23,
                            123456789012345678.0,
                            5e-324};
  for (const double value : special) mesh.points.push_back({value, -value});
  // Random bit patterns cover every exponent; non-finite ones are not coordinates.
  while (mesh.points.size() < 20000) {
    const double x = std::bit_cast<double>(random());
    const double y = std::bit_cast<double>(random());
    if (std::isfinite(x) && std::isfinite(y)) mesh.points.push_back({x, y});
  }
  mesh.attribute_count = 1;
  for (const Point& p : mesh.points) mesh.point_attributes.push_back(p.x * 0.5);
  mesh.point_markers.assign(mesh.points.size(), 3);
  for (const int first : {0, 1}) {
    const NodeFile nodes = parse_node(format_node(mesh, first), "out.node");
    EXPECT_EQ(nodes.first_index, first);
    EXPECT_TRUE(same_bits(coordinates(nodes.points), coordinates(mesh.points)));
    EXPECT_TRUE(same_bits(nodes.attributes, mesh.point_attributes));
    EXPECT_EQ(nodes.markers, mesh.point_markers);
  }
}

TEST(RoundTrip, LargeMeshAcrossManyChunks) {
  // Enough rows for many chunks, so the two formatting threads and the ordered hand-over run.
  const std::vector<Point> points = testing::random_points(300000, 5, -1e6, 1e6);
  Mesh mesh;
  mesh.points = points;
  for (VertexId v = 0; v + 2 < points.size(); v += 3) mesh.triangles.push_back({v, v + 1, v + 2});
  mesh.triangle_regions.assign(mesh.triangles.size(), 1);
  const NodeFile nodes = parse_node(format_node(mesh), "big.node");
  EXPECT_TRUE(same_bits(coordinates(nodes.points), coordinates(points)));
  const EleFile ele = parse_ele(format_ele(mesh), "big.ele", points.size(), 1);
  EXPECT_EQ(ele.triangles, mesh.triangles);

  const auto dir = testing::scratch_dir("triangle-format-large");
  write_node(dir / "big.node", mesh);
  write_ele(dir / "big.ele", mesh);
  EXPECT_EQ(read_text(dir / "big.node"), format_node(mesh));
  EXPECT_EQ(read_text(dir / "big.ele"), format_ele(mesh));
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// Files

TEST(Files, WritersLeaveOnlyTheTarget) {
  const auto dir = testing::scratch_dir("triangle-format-write");
  Mesh mesh = unit_square();
  mesh.segments = {{0, 1, 2}};
  write_node(dir / "m.node", mesh);
  write_ele(dir / "m.ele", mesh);
  write_poly(dir / "m.poly", mesh);
  write_edge(dir / "m.edge", mesh);
  write_neigh(dir / "m.neigh", mesh);
  EXPECT_EQ(folder_entries(dir),
            (std::vector<std::string>{"m.edge", "m.ele", "m.neigh", "m.node", "m.poly"}));
  EXPECT_EQ(read_text(dir / "m.node"), format_node(mesh));
  EXPECT_EQ(read_text(dir / "m.neigh"), format_neigh(mesh));
  // Overwriting replaces the file.
  mesh.points[0].x = -1;
  write_node(dir / "m.node", mesh);
  EXPECT_EQ(read_text(dir / "m.node"), format_node(mesh));
  std::filesystem::remove_all(dir);
}

TEST(Files, FailedWritesLeaveNoPartialFile) {
  const auto dir = testing::scratch_dir("triangle-format-fail");
  Mesh mesh = unit_square();
  EXPECT_THAT(error_of([&] { write_node(dir / "missing" / "m.node", mesh); }, ErrorCode::kIo),
              HasSubstr("missing"));
  // An invalid mesh leaves the previous file as it was, and no temporary.
  write_text(dir / "m.ele", "old");
  mesh.triangles[0][0] = 99;
  EXPECT_THAT(error_of([&] { write_ele(dir / "m.ele", mesh); }, ErrorCode::kInvalidInput),
              HasSubstr("refers to vertex id 99"));
  EXPECT_EQ(read_text(dir / "m.ele"), "old");
  // A writer dropped before commit leaves the target untouched.
  {
    detail::AtomicFile file(dir / "m.ele");
    file.write("new contents");
  }
  EXPECT_EQ(read_text(dir / "m.ele"), "old");
  EXPECT_EQ(folder_entries(dir), (std::vector<std::string>{"m.ele"}));
  std::filesystem::remove_all(dir);
}

TEST(Files, ReadErrorsNameTheFile) {
  EXPECT_THAT(error_of([] { read_node("/nonexistent-folder/x.node"); }, ErrorCode::kParse),
              HasSubstr("cannot open /nonexistent-folder/x.node"));
  const auto dir = testing::scratch_dir("triangle-format-read");
  write_text(dir / "bad.node", "1 2 0 0\n1 0 x\n");
  EXPECT_THAT(error_of([&] { read_node(dir / "bad.node"); }),
              HasSubstr((dir / "bad.node").string() + ":2:5: expected the y coordinate"));
  EXPECT_THAT(error_of([&] { read_node(dir); }, ErrorCode::kParse), HasSubstr("cannot read"));
  std::filesystem::remove_all(dir);
}

TEST(Files, ReadPointsByExtension) {
  const auto dir = testing::scratch_dir("triangle-format-points");
  write_text(dir / "p.xy", "0 0\n1 0\n0 1\n");
  write_text(dir / "p.node", "2 2 0 0\n0 5 5\n1 6 6\n");
  EXPECT_EQ(read_points(dir / "p.xy").points.size(), 3u);
  EXPECT_EQ(read_points(dir / "p.node").first_index, 0);
  EXPECT_EQ(read_points(data_dir() / "frame_zero_based.poly").points.size(), 8u);
  // A .node file read as a plain list is refused with a hint.
  write_text(dir / "q.txt", "2 2 0 0\n0 5 5\n1 6 6\n");
  EXPECT_THAT(error_of([&] { read_points(dir / "q.txt"); }),
              HasSubstr("Triangle's format needs the extension .node"));
  std::filesystem::remove_all(dir);
}

TEST(ReadTriangleMesh, DataFolderSquare) {
  for (const char* name : {"unit_square", "unit_square.ele", "unit_square.node"}) {
    SCOPED_TRACE(name);
    const Mesh mesh = read_triangle_mesh(data_dir() / name);
    EXPECT_EQ(mesh.points, unit_square().points);
    EXPECT_EQ(mesh.triangles, unit_square().triangles);
    EXPECT_EQ(mesh.point_markers, (std::vector<int>{1, 2, 3, 4}));
    EXPECT_EQ(mesh.attribute_count, 1);
    EXPECT_EQ(mesh.triangle_regions, (std::vector<int>{7, 8}));
    // Neighbour k lies across the edge opposite corner k: the diagonal 0-2.
    EXPECT_EQ(mesh.neighbors, (std::vector<std::array<TriangleId, 3>>{{kInvalid, 1, kInvalid},
                                                                      {kInvalid, kInvalid, 0}}));
    ASSERT_EQ(mesh.segments.size(), 4u);  // from unit_square.poly, which lists 0 vertices
    EXPECT_EQ(mesh.segments[0].marker, 5);
  }
}

TEST(ReadTriangleMesh, WrittenMeshReadsBack) {
  const auto dir = testing::scratch_dir("triangle-format-mesh");
  Mesh mesh = unit_square();
  mesh.points[1] = {1.0000000000000002, 1e-17};
  mesh.triangle_regions = {3, 4};
  mesh.segments = {{0, 1, 6}, {2, 3, 7}};
  mesh.point_markers = {1, 1, 0, 0};
  // Triangle names its output "box.1.node" and so on: the base has a dot of its own.
  for (const int first : {0, 1}) {
    write_node(dir / "box.1.node", mesh, first);
    write_ele(dir / "box.1.ele", mesh, first);
    write_poly(dir / "box.1.poly", mesh, first);
    const Mesh back = read_triangle_mesh(dir / "box.1");
    EXPECT_TRUE(same_bits(coordinates(back.points), coordinates(mesh.points)));
    EXPECT_EQ(back.triangles, mesh.triangles);
    EXPECT_EQ(back.triangle_regions, mesh.triangle_regions);
    EXPECT_EQ(back.point_markers, mesh.point_markers);
    ASSERT_EQ(back.segments.size(), 2u);
    EXPECT_EQ(back.segments[1].a, 2u);
    EXPECT_EQ(back.segments[1].marker, 7);
  }
  // Without a .poly, the segments come from the edges with a nonzero marker.
  std::filesystem::remove(dir / "box.1.poly");
  write_edge(dir / "box.1.edge", mesh);
  const Mesh back = read_triangle_mesh(dir / "box.1.ele");
  // Boundary edges are marked (6, 7, or 1 for the unmarked ones); the diagonal is not.
  EXPECT_EQ(back.segments.size(), 4u);
  // A .poly with vertices of its own is an input domain, not a description of this mesh.
  write_text(dir / "box.1.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 2\n0\n");
  EXPECT_EQ(read_triangle_mesh(dir / "box.1").segments.size(), 4u);
  std::filesystem::remove_all(dir);
}

TEST(ReadTriangleMesh, RealValuedAttributesAreNotRegions) {
  const auto dir = testing::scratch_dir("triangle-format-attr");
  write_text(dir / "m.node", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");
  write_text(dir / "m.ele", "1 3 1\n1 1 2 3 0.05\n");
  EXPECT_TRUE(read_triangle_mesh(dir / "m").triangle_regions.empty());
  std::filesystem::remove_all(dir);
}

TEST(ReadTriangleMesh, InconsistentTriangles) {
  const auto dir = testing::scratch_dir("triangle-format-bad-mesh");
  write_text(dir / "m.node", "5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0 -1\n");
  // Both run from vertex 1 to vertex 2: they lie on the same side of that edge and overlap.
  write_text(dir / "m.ele", "2 3 0\n1 1 2 3\n2 1 2 4\n");
  EXPECT_THAT(error_of([&] { read_triangle_mesh(dir / "m"); }, ErrorCode::kInvalidInput),
              HasSubstr("m.ele: triangles 1 and 2 run along the edge between vertices"));
  // Three triangles on the edge 1-2, like the pages of a book.
  write_text(dir / "m.ele", "3 3 0\n1 1 2 3\n2 2 1 5\n3 1 2 4\n");
  EXPECT_THAT(error_of([&] { read_triangle_mesh(dir / "m"); }, ErrorCode::kInvalidInput),
              HasSubstr("is shared by more than two triangles (1, 2, 3)"));
  write_text(dir / "m.ele", "1 3 0\n1 1 2 6\n");
  EXPECT_THAT(error_of([&] { read_triangle_mesh(dir / "m"); }),
              HasSubstr("m.ele:2:7: third corner of triangle 1 is 6, out of range"));
  std::filesystem::remove(dir / "m.ele");
  EXPECT_THAT(error_of([&] { read_triangle_mesh(dir / "m"); }), HasSubstr("m.ele"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh::io
