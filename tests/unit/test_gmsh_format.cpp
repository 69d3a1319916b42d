// Gmsh's MSH format: bit-exact round trips of the four variants, the physical groups and entities
// the writer lays out, files as Gmsh and other programs write them (sparse tags, parametric
// nodes, point elements, clockwise triangles, the other byte order), and refused input with the
// place the message must name.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/io/gmsh_format.hpp"
#include "support/test_support.hpp"

namespace planemesh::io {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr GmshOptions kVariants[] = {{GmshVersion::k41, false},
                                     {GmshVersion::k41, true},
                                     {GmshVersion::k22, false},
                                     {GmshVersion::k22, true}};

std::string variant_name(const GmshOptions& options) {
  return std::string(options.version == GmshVersion::k41 ? "4.1" : "2.2") +
         (options.binary ? " binary" : " ASCII");
}

// A grid of (columns + 1) x (rows + 1) vertices at coordinates with long binary expansions far
// from the origin, two counter-clockwise triangles per cell, three bands of regions (a negative
// id, 0 and a positive one), boundary segments marked by side (0, a negative and a large marker),
// one inner constraint, and one vertex in no triangle (as a merged duplicate is).
Mesh grid_mesh(int columns, int rows) {
  Mesh mesh;
  const auto id = [&](int i, int j) { return static_cast<VertexId>(j * (columns + 1) + i); };
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i <= columns; ++i) {
      mesh.points.push_back({1e6 + i / 3.0, -7.25 + j * std::sqrt(2.0) / 3 + i * 1e-7});
    }
  }
  mesh.points.push_back({1e6 + 1.0 / 7, -7.0});
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const int region = i < columns / 3 ? -2 : i < 2 * columns / 3 ? 0 : 7;
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      mesh.triangle_regions.insert(mesh.triangle_regions.end(), 2, region);
    }
  }
  for (int i = 0; i < columns; ++i) {
    mesh.segments.push_back({id(i, 0), id(i + 1, 0), 0});
    mesh.segments.push_back({id(i + 1, rows), id(i, rows), 1000000});
  }
  for (int j = 0; j < rows; ++j) {
    mesh.segments.push_back({id(columns, j), id(columns, j + 1), -5});
    mesh.segments.push_back({id(0, j + 1), id(0, j), -5});
    mesh.segments.push_back({id(columns / 3, j), id(columns / 3, j + 1), 3});
  }
  return mesh;
}

// Neighbours by brute force: across edge k of t, the triangle with the reversed edge.
std::vector<std::array<TriangleId, 3>> brute_neighbors(const Mesh& mesh) {
  std::vector<std::array<TriangleId, 3>> result(mesh.triangles.size(),
                                                {kInvalid, kInvalid, kInvalid});
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const VertexId a = mesh.triangles[t][(k + 1) % 3];
      const VertexId b = mesh.triangles[t][(k + 2) % 3];
      for (std::size_t u = 0; u < mesh.triangles.size(); ++u) {
        for (std::size_t m = 0; m < 3; ++m) {
          if (mesh.triangles[u][(m + 1) % 3] == b && mesh.triangles[u][(m + 2) % 3] == a) {
            result[t][k] = static_cast<TriangleId>(u);
          }
        }
      }
    }
  }
  return result;
}

void expect_same_points_bits(const Mesh& read, const Mesh& written) {
  ASSERT_EQ(read.points.size(), written.points.size());
  for (std::size_t v = 0; v < written.points.size(); ++v) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(read.points[v].x),
              std::bit_cast<std::uint64_t>(written.points[v].x))
        << "vertex " << v;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(read.points[v].y),
              std::bit_cast<std::uint64_t>(written.points[v].y))
        << "vertex " << v;
  }
}

void expect_same_segments(const Mesh& read, const Mesh& written) {
  ASSERT_EQ(read.segments.size(), written.segments.size());
  for (std::size_t s = 0; s < written.segments.size(); ++s) {
    EXPECT_EQ(read.segments[s].a, written.segments[s].a) << "segment " << s;
    EXPECT_EQ(read.segments[s].b, written.segments[s].b) << "segment " << s;
    EXPECT_EQ(read.segments[s].marker, written.segments[s].marker) << "segment " << s;
  }
}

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

std::string parse_error(const std::string& text, ErrorCode code = ErrorCode::kParse) {
  return error_of([&] { parse_gmsh(text, "m.msh"); }, code);
}

TEST(GmshFormat, EveryVariantRoundTripsBitExact) {
  const Mesh mesh = grid_mesh(9, 4);
  for (const GmshOptions& options : kVariants) {
    SCOPED_TRACE(variant_name(options));
    const Mesh read = parse_gmsh(format_gmsh(mesh, options), "m.msh");
    expect_same_points_bits(read, mesh);
    EXPECT_EQ(read.triangles, mesh.triangles);
    EXPECT_EQ(read.triangle_regions, mesh.triangle_regions);
    expect_same_segments(read, mesh);
    EXPECT_EQ(read.neighbors, brute_neighbors(mesh));
    EXPECT_TRUE(read.point_markers.empty()) << "Gmsh files carry no point markers";
  }
}

TEST(GmshFormat, ExtremeCoordinatesKeepTheirBits) {
  Mesh mesh;
  mesh.points = {{-0.0, 5e-324},
                 {1.7976931348623157e308, -2.2250738585072014e-308},
                 {0.1, 1.0 / 3},
                 {-1e-300, 123456789.123456789}};
  for (const GmshOptions& options : kVariants) {
    SCOPED_TRACE(variant_name(options));
    expect_same_points_bits(parse_gmsh(format_gmsh(mesh, options), "m.msh"), mesh);
  }
}

TEST(GmshFormat, MeshWithoutRegionsReadsBackAsRegionZero) {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  for (const GmshOptions& options : kVariants) {
    SCOPED_TRACE(variant_name(options));
    const Mesh read = parse_gmsh(format_gmsh(mesh, options), "m.msh");
    EXPECT_EQ(read.triangles, mesh.triangles);
    EXPECT_EQ(read.triangle_regions, (std::vector<int>{0, 0}));
    EXPECT_TRUE(read.segments.empty());
  }
}

TEST(GmshFormat, EmptyMeshRoundTrips) {
  for (const GmshOptions& options : kVariants) {
    SCOPED_TRACE(variant_name(options));
    const Mesh read = parse_gmsh(format_gmsh(Mesh{}, options), "m.msh");
    EXPECT_TRUE(read.points.empty());
    EXPECT_TRUE(read.triangles.empty());
  }
}

TEST(GmshFormat, PhysicalGroupsAreNamedByIdAndTaggedPositive) {
  const std::string text = format_gmsh(grid_mesh(9, 2));
  // Regions -2, 0, 7 shift by 3 to positive tags; markers -5, 0, 3, 1000000 shift by 6.
  EXPECT_THAT(text, HasSubstr("$PhysicalNames\n7\n"
                              "1 1 \"marker_-5\"\n"
                              "1 6 \"marker_0\"\n"
                              "1 9 \"marker_3\"\n"
                              "1 1000006 \"marker_1000000\"\n"
                              "2 1 \"region_-2\"\n"
                              "2 3 \"region_0\"\n"
                              "2 10 \"region_7\"\n"
                              "$EndPhysicalNames\n"));
  // Four curves and three surfaces, no points or volumes; each entity in its physical group.
  EXPECT_THAT(text, HasSubstr("$Entities\n0 4 3 0\n"));
  // Curve 4 holds the top edge, marker 1000000: its box, its physical tag, no boundary.
  const std::size_t entities = text.find("$Entities\n0 4 3 0\n") + 18;
  std::istringstream curves(text.substr(entities));
  std::string line;
  for (int c = 0; c < 4; ++c) std::getline(curves, line);
  std::istringstream fields(line);
  int tag = 0;
  double box[6] = {};
  std::size_t physicals = 0;
  int physical = 0;
  std::size_t bounding = 1;
  fields >> tag >> box[0] >> box[1] >> box[2] >> box[3] >> box[4] >> box[5] >> physicals >>
      physical >> bounding;
  EXPECT_EQ(tag, 4) << line;
  EXPECT_EQ(box[0], 1e6);
  EXPECT_EQ(box[3], 1e6 + 3);
  EXPECT_EQ(box[1], -7.25 + 2 * std::sqrt(2.0) / 3);
  EXPECT_EQ(physicals, 1u);
  EXPECT_EQ(physical, 1000006);
  EXPECT_EQ(bounding, 0u);

  Mesh positive;
  positive.points = {{0, 0}, {1, 0}, {1, 1}};
  positive.triangles = {{0, 1, 2}};
  positive.triangle_regions = {4};
  positive.segments = {{0, 1, 2}};
  EXPECT_THAT(format_gmsh(positive, {GmshVersion::k22, false}),
              HasSubstr("$PhysicalNames\n2\n1 2 \"marker_2\"\n2 4 \"region_4\"\n"));
}

TEST(GmshFormat, Version22ElementsCarryPhysicalAndEntityTags) {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {1, 1}};
  mesh.triangles = {{0, 1, 2}};
  mesh.triangle_regions = {4};
  mesh.segments = {{0, 1, 2}, {1, 2, 9}};
  const std::string text = format_gmsh(mesh, {GmshVersion::k22, false});
  EXPECT_THAT(text, HasSubstr("$Elements\n3\n1 2 2 4 1 1 2 3\n2 1 2 2 1 1 2\n3 1 2 9 2 2 3\n"
                              "$EndElements\n"));
  EXPECT_THAT(format_gmsh(mesh, {GmshVersion::k22, true}), StartsWith("$MeshFormat\n2.2 1 8\n"));
  EXPECT_THAT(format_gmsh(mesh, {GmshVersion::k41, true}), StartsWith("$MeshFormat\n4.1 1 8\n"));
}

// The square of Gmsh's own output for a .geo with `Physical Curve("bottom", 7)` and
// `Physical Surface("plate", 3)`, rewritten with sparse node tags, parametric coordinates, a
// point element, element tags out of order and one clockwise triangle.
const char* const kGmshStyle41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
    "$Comments\nwritten by hand\n$EndComments\n"
    "$PhysicalNames\n2\n1 7 \"bottom\"\n2 3 \"plate\"\n$EndPhysicalNames\n"
    "$Entities\n4 1 1 0\n"
    "1 0 0 0 0 \n2 1 0 0 0 \n3 1 1 0 0 \n4 0 1 0 0 \n"
    "1 0 0 0 1 0 0 1 7 2 1 -2 \n"
    "1 0 0 0 1 1 0 1 3 4 1 2 3 4 \n"
    "$EndEntities\n"
    "$Nodes\n2 5 10 50\n"
    "0 1 0 1\n10\n0 0 0\n"
    "2 1 1 4\n50\n20\n40\n30\n"
    "0.5 0.5 0 0.5 0.5\n1 0 0 0 0\n0 1 0 1 1\n1 1 0 1 0\n"
    "$EndNodes\n"
    "$Elements\n3 6 1 6\n"
    "0 1 15 1\n1 10\n"
    "1 1 1 1\n2 10 20\n"
    "2 1 2 4\n6 10 20 50\n4 20 30 50\n5 30 40 50\n3 10 40 50\n"
    "$EndElements\n"
    "$NodeData\n1\n\"a view\"\n1\n0.0\n3\n0\n1\n1\n10 1.5\n$EndNodeData\n";

TEST(GmshFormat, ReadsFilesAsGmshWritesThem) {
  const Mesh mesh = parse_gmsh(kGmshStyle41, "m.msh");
  EXPECT_EQ(mesh.points, (std::vector<Point>{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}}))
      << "vertices in increasing tag order";
  // Element tags 3, 4, 5, 6; tag 3 was clockwise and is turned counter-clockwise.
  EXPECT_EQ(mesh.triangles,
            (std::vector<std::array<VertexId, 3>>{{0, 4, 3}, {1, 2, 4}, {2, 3, 4}, {0, 1, 4}}));
  EXPECT_EQ(mesh.triangle_regions, (std::vector<int>{3, 3, 3, 3})) << "the physical tag";
  ASSERT_EQ(mesh.segments.size(), 1u);
  EXPECT_EQ(mesh.segments[0].a, 0u);
  EXPECT_EQ(mesh.segments[0].b, 1u);
  EXPECT_EQ(mesh.segments[0].marker, 7);
  EXPECT_EQ(mesh.neighbors, brute_neighbors(mesh));
}

TEST(GmshFormat, Version2ElementsOutsidePhysicalGroupsTakeTheirEntityTag) {
  const Mesh mesh = parse_gmsh(
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n1\n2 4 \"region_12\"\n$EndPhysicalNames\n"
      "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
      "$Elements\n4\n1 15 2 0 1 1\n2 1 2 0 5 1 2\n3 2 2 4 1 1 2 3\n4 2 2 0 9 1 3 4\n"
      "$EndElements\n",
      "m.msh");
  EXPECT_EQ(mesh.triangle_regions, (std::vector<int>{12, 9}));
  ASSERT_EQ(mesh.segments.size(), 1u);
  EXPECT_EQ(mesh.segments[0].marker, 5);
}

// Big-endian raw values, as a machine of the other byte order writes them.
void put_big_endian(std::string& out, const void* value, std::size_t size) {
  const auto* bytes = static_cast<const char*>(value);
  for (std::size_t i = size; i-- > 0;) out += bytes[i];
}
void put_int(std::string& out, std::int32_t value) {
  put_big_endian(out, &value, sizeof value);
}
void put_double(std::string& out, double value) {
  put_big_endian(out, &value, sizeof value);
}

TEST(GmshFormat, ReadsBinaryFilesOfTheOtherByteOrder) {
  static_assert(std::endian::native == std::endian::little, "the test swaps to big-endian");
  std::string file = "$MeshFormat\n2.2 1 8\n";
  put_int(file, 1);
  file += "\n$EndMeshFormat\n$Nodes\n3\n";
  const double coordinates[3][2] = {{0, 0}, {2, 0.1}, {0.5, 3}};
  for (int v = 0; v < 3; ++v) {
    put_int(file, v + 1);
    put_double(file, coordinates[v][0]);
    put_double(file, coordinates[v][1]);
    put_double(file, 0.0);
  }
  file += "\n$EndNodes\n$Elements\n1\n";
  for (const std::int32_t value : {2, 1, 2, 1, 6, 9, 1, 2, 3}) put_int(file, value);
  file += "\n$EndElements\n";
  const Mesh mesh = parse_gmsh(file, "m.msh");
  EXPECT_EQ(mesh.points, (std::vector<Point>{{0, 0}, {2, 0.1}, {0.5, 3}}));
  EXPECT_EQ(mesh.triangles, (std::vector<std::array<VertexId, 3>>{{0, 1, 2}}));
  EXPECT_EQ(mesh.triangle_regions, (std::vector<int>{6}));
}

const char* const kSquare22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
    "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n"
    "$Elements\n2\n1 2 2 1 1 1 2 3\n2 2 2 1 1 1 3 4\n$EndElements\n";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(GmshFormat, RefusedTextNamesFileLineAndColumn) {
  EXPECT_THAT(parse_error("3 2 0 0\n"),
              StartsWith("m.msh:1:1: expected '$MeshFormat' at the start of a Gmsh mesh file"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "2.2 0 8", "4 0 8")),
              StartsWith("m.msh:2:1: the MSH format version '4' is not supported"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "2.2 0 8", "2.2 0 4")),
              StartsWith("m.msh:2:7: expected the data size 8, found 4"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "3 1 1 0\n", "3 1 x 0\n")),
              StartsWith("m.msh:8:5: expected the y coordinate of node 3 (a finite number), "
                         "found 'x'"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "3 1 1 0\n", "3 1 1 0.25\n")),
              StartsWith("m.msh:8:7: node 3 lies at z = 0.250000, off the plane z = 0"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "2 2 2 1 1 1 3 4", "2 3 2 1 1 1 3 4 2")),
              StartsWith("m.msh:14:3: element type 3 (4-node quadrangle) is not supported"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "1 3 4\n", "1 3 9\n")),
              StartsWith("m.msh:14:15: element 2 refers to node 9, which the $Nodes section "
                         "does not list"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "1 3 4\n", "1 3 1\n")),
              StartsWith("m.msh:14:1: element 2 repeats node 1"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "4 0 1 0\n", "3 0 1 0\n")),
              StartsWith("m.msh:9:1: node 3 is listed twice"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "2 2 2 1 1 1 3 4", "1 2 2 1 1 1 3 4")),
              StartsWith("m.msh:14:1: element 1 is listed twice"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "$Nodes\n4\n", "$Nodes\n4000\n")),
              StartsWith("m.msh:5:1: the header announces 4000 nodes, but the"));
  const std::string square(kSquare22);
  EXPECT_THAT(parse_error(square.substr(0, square.find("1 3 4\n") + 3)),
              StartsWith("m.msh:14:14: unexpected end of file: expected the node of element 2"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "$Nodes\n4\n", "$Nodes\n4000\n")),
              HasSubstr("the 100 bytes left in the file can hold at most 12"));
  EXPECT_THAT(parse_error(replaced(kSquare22, "$EndElements\n", "")),
              StartsWith("m.msh:15:1: unexpected end of file: expected '$EndElements'"));
  EXPECT_THAT(parse_error(replaced(kGmshStyle41, "$Nodes", "$PartitionedEntities\n$Nodes")),
              HasSubstr("partitioned meshes are not supported"));
}

TEST(GmshFormat, RefusedVersion41FieldsNameTheItem) {
  EXPECT_THAT(parse_error(replaced(kGmshStyle41, "2 1 1 4\n50\n", "2 1 1 5\n50\n")),
              HasSubstr("expected the number of nodes of node block 2 from 0 to 4, found 5"));
  EXPECT_THAT(parse_error(replaced(kGmshStyle41, "2 1 2 4\n", "2 1 2 5\n")),
              HasSubstr("expected the number of elements of element block 3 from 0 to 4"));
  EXPECT_THAT(parse_error(replaced(kGmshStyle41, "\n10\n0 0 0\n", "\n0\n0 0 0\n")),
              HasSubstr("node tags start at 1, found the tag 0"));
}

TEST(GmshFormat, RefusedBinaryDataNamesTheByteOffset) {
  const std::string file = format_gmsh(grid_mesh(3, 2), {GmshVersion::k41, true});
  const std::size_t end = file.find("\n$EndElements");
  EXPECT_THAT(parse_error(file.substr(0, end - 5)),
              StartsWith("m.msh: byte offset " + std::to_string(end - 8) +
                         ": unexpected end of file: expected the node of element"));
  const std::size_t nodes = file.find("$Nodes\n") + 7;
  EXPECT_THAT(parse_error(file.substr(0, nodes + 100)),
              StartsWith("m.msh: byte offset " + std::to_string(nodes + 8) +
                         ": the header announces 13 nodes, but the"));

  std::string bad_one = file;
  bad_one[file.find("8\n") + 2] = 7;
  EXPECT_THAT(parse_error(bad_one),
              HasSubstr("expected the integer 1 that tells the byte order of the file, found 7"));
}

TEST(GmshFormat, NonManifoldMeshIsInvalidInputNamingTags) {
  const std::string text =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
      "$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 -1 0\n5 1 1 0\n$EndNodes\n"
      "$Elements\n3\n7 2 0 1 2 3\n8 2 0 2 1 4\n9 2 0 1 2 5\n$EndElements\n";
  EXPECT_THAT(parse_error(text, ErrorCode::kInvalidInput),
              StartsWith("m.msh: the edge between vertices 1 and 2 is shared by more than two "
                         "triangles (7, 8, 9)"));
}

TEST(GmshFormat, WriterRefusesBrokenMeshes) {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {1, 1}};
  mesh.triangles = {{0, 1, 3}};
  EXPECT_THAT(error_of([&] { (void)format_gmsh(mesh); }, ErrorCode::kInvalidInput),
              HasSubstr("triangle id 0 refers to vertex id 3 of 3"));
  mesh.triangles = {{0, 1, 2}};
  mesh.segments = {{0, 1, INT_MAX}, {1, 2, 0}};
  EXPECT_THAT(error_of([&] { (void)format_gmsh(mesh); }, ErrorCode::kInvalidInput),
              HasSubstr("the segment markers from 0 to 2147483647 span more values than"));
}

TEST(GmshFormat, WritesAndReadsFiles) {
  const auto dir = testing::scratch_dir("gmsh-files");
  const Mesh mesh = grid_mesh(4, 3);
  write_gmsh(dir / "m.msh", mesh, {GmshVersion::k22, true});
  const Mesh read = read_gmsh(dir / "m.msh");
  EXPECT_EQ(read.triangles, mesh.triangles);
  EXPECT_THAT(error_of([&] { read_gmsh(dir / "missing.msh"); }, ErrorCode::kParse),
              HasSubstr("missing.msh"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh::io
