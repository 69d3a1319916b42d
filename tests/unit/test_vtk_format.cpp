// VTK's .vtu writer: the grid's counts and arrays, the quality fields per triangle, the boundary
// markers per vertex (the mesh's, or derived from its segments), coordinates that keep their bits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/io/vtk_format.hpp"
#include "support/test_support.hpp"

namespace planemesh::io {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// The whitespace-separated values of the DataArray called `name`.
std::vector<std::string> array_values(const std::string& xml, const std::string& name) {
  const std::size_t tag = xml.find("Name=\"" + name + "\"");
  EXPECT_NE(tag, std::string::npos) << name;
  if (tag == std::string::npos) return {};
  const std::size_t begin = xml.find('>', tag) + 1;
  const std::size_t end = xml.find("</DataArray>", begin);
  std::istringstream text(xml.substr(begin, end - begin));
  std::vector<std::string> values;
  for (std::string value; text >> value;) values.push_back(value);
  return values;
}

double as_double(const std::string& text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  EXPECT_TRUE(error == std::errc() && end == text.data() + text.size()) << text;
  return value;
}

// Two equilateral triangles side by side in two regions, two marked boundary segments.
Mesh two_triangles() {
  Mesh mesh;
  const double h = std::sqrt(3.0) / 2;
  mesh.points = {{0, 0}, {1, 0}, {0.5, h}, {1.5, h}};
  mesh.triangles = {{0, 1, 2}, {1, 3, 2}};
  mesh.triangle_regions = {4, 9};
  mesh.segments = {{0, 1, 3}, {1, 3, 5}};
  return mesh;
}

TEST(VtkFormat, WritesTheGridWithQualityFields) {
  const Mesh mesh = two_triangles();
  const std::string xml = format_vtu(mesh);
  EXPECT_THAT(xml, HasSubstr("<VTKFile type=\"UnstructuredGrid\""));
  EXPECT_THAT(xml, HasSubstr("<Piece NumberOfPoints=\"4\" NumberOfCells=\"2\">"));
  EXPECT_THAT(array_values(xml, "connectivity"), ElementsAre("0", "1", "2", "1", "3", "2"));
  EXPECT_THAT(array_values(xml, "offsets"), ElementsAre("3", "6"));
  EXPECT_THAT(array_values(xml, "types"), ElementsAre("5", "5"));
  EXPECT_THAT(array_values(xml, "region"), ElementsAre("4", "9"));
  for (const std::string& alpha : array_values(xml, "alpha_quality")) {
    EXPECT_NEAR(as_double(alpha), 1.0, 1e-12);
  }
  for (const std::string& angle : array_values(xml, "min_angle_degrees")) {
    EXPECT_NEAR(as_double(angle), 60.0, 1e-9);
  }
  // No point markers: the first segment through each vertex gives it, 0 for the apex.
  EXPECT_THAT(array_values(xml, "boundary_marker"), ElementsAre("3", "3", "0", "5"));
}

TEST(VtkFormat, PointsKeepEveryBit) {
  Mesh mesh = two_triangles();
  mesh.points[0] = {1.0 / 3, -1e-300};
  mesh.points[3] = {1e6 + 1.0 / 7, 2.5};
  const std::vector<std::string> values = array_values(format_vtu(mesh), "Points");
  ASSERT_EQ(values.size(), 3 * mesh.points.size());
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(as_double(values[3 * v])),
              std::bit_cast<std::uint64_t>(mesh.points[v].x));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(as_double(values[3 * v + 1])),
              std::bit_cast<std::uint64_t>(mesh.points[v].y));
    EXPECT_EQ(values[3 * v + 2], "0");
  }
}

TEST(VtkFormat, UsesThePointMarkersAndRegionZeroWhenAbsent) {
  Mesh mesh = two_triangles();
  mesh.point_markers = {7, 0, -1, 2};
  mesh.triangle_regions.clear();
  const std::string xml = format_vtu(mesh);
  EXPECT_THAT(array_values(xml, "boundary_marker"), ElementsAre("7", "0", "-1", "2"));
  EXPECT_THAT(array_values(xml, "region"), ElementsAre("0", "0"));
}

TEST(VtkFormat, LongArraysAreWrittenInRows) {
  Mesh mesh;
  for (int i = 0; i < 30; ++i) mesh.points.push_back({double(i), double(i % 2)});
  for (VertexId i = 0; i + 2 < 30; ++i) {
    mesh.triangles.push_back(i % 2 == 0 ? std::array<VertexId, 3>{i, i + 2, i + 1}
                                        : std::array<VertexId, 3>{i, i + 1, i + 2});
  }
  const std::string xml = format_vtu(mesh);
  EXPECT_EQ(array_values(xml, "boundary_marker").size(), 30u);
  EXPECT_EQ(array_values(xml, "region").size(), 28u);
  EXPECT_THAT(xml, HasSubstr("\n          0 0 0 0 0 0 0 0\n"));
}

TEST(VtkFormat, RefusesBrokenMeshesAndWritesFiles) {
  Mesh mesh = two_triangles();
  mesh.segments.push_back({2, 7, 1});
  try {
    (void)format_vtu(mesh);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
    EXPECT_THAT(e.what(), HasSubstr("segment id 2 refers to a vertex beyond the 4 of the mesh"));
  }
  const auto dir = testing::scratch_dir("vtk-files");
  write_vtu(dir / "m.vtu", two_triangles());
  std::ifstream in(dir / "m.vtu");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), format_vtu(two_triangles()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh::io
