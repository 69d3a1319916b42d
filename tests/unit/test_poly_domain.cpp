// Triangle .poly and .node files as domains: vertex numbering from 0 or 1, segments as
// kUnspecified edges with their markers, holes and regional attributes as regions, the data the
// domain has no place for, and every real .poly file of the shared corpus.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "planemesh/error.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "support/test_support.hpp"

namespace planemesh::io {
namespace {

PolyDomain poly_domain(const std::string& text) {
  return domain_from_poly(parse_poly(text, "in.poly"));
}

TEST(PolyDomain, OneBasedFileKeepsItsNumberingShiftedToZero) {
  const PolyDomain result = poly_domain(
      "4 2 0 0\n"
      "1 0 0\n2 2 0\n3 2 2\n4 0 2\n"
      "4 0\n"
      "1 1 2\n2 2 3\n3 3 4\n4 4 1\n"
      "0\n");
  const Domain& domain = result.domain;
  EXPECT_EQ(result.first_index, 1);
  ASSERT_EQ(domain.vertices.size(), 4u);
  EXPECT_EQ(domain.vertices[2].position, (Point{2, 2}));
  for (const DomainVertex& vertex : domain.vertices) EXPECT_EQ(vertex.weight, 1.0);
  ASSERT_EQ(domain.edges.size(), 4u);
  EXPECT_EQ(domain.edges[3].first, 3u);
  EXPECT_EQ(domain.edges[3].second, 0u);
  for (const DomainEdge& edge : domain.edges) {
    EXPECT_EQ(edge.filled, FilledSide::kUnspecified);
    EXPECT_TRUE(std::holds_alternative<StraightShape>(edge.shape));
    EXPECT_FALSE(edge.marker.has_value()) << "the file has no segment markers";
  }
  EXPECT_TRUE(domain.regions.empty());
  EXPECT_FALSE(result.has_vertex_markers);
  const DomainReport report = validate(domain);
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report.subdivision->subdomains().size(), 1u) << "a bounded face nobody speaks for";
}

TEST(PolyDomain, ZeroBasedFileWithHoleRegionsAndMarkers) {
  const PolyDomain result =
      read_poly_domain(testing::source_dir() / "tests" / "data" / "frame_zero_based.poly");
  const Domain& domain = result.domain;
  EXPECT_EQ(result.first_index, 0);
  ASSERT_EQ(domain.vertices.size(), 8u);
  EXPECT_EQ(domain.vertices[4].position, (Point{-0.5, -0.5}));
  ASSERT_TRUE(result.has_vertex_markers);
  EXPECT_EQ(result.vertex_markers, (std::vector<int>{1, 1, 1, 1, 2, 2, 2, 2}));
  ASSERT_EQ(domain.edges.size(), 8u);
  EXPECT_EQ(domain.edges[4].first, 4u);
  EXPECT_EQ(domain.edges[4].second, 5u);
  EXPECT_EQ(domain.edges[0].marker, 1);
  EXPECT_EQ(domain.edges[7].marker, 2);

  // The hole point first, then the two regional attribute lines.
  ASSERT_EQ(domain.regions.size(), 3u);
  EXPECT_TRUE(domain.regions[0].hole);
  EXPECT_EQ(domain.regions[0].seed, (Point{0, 0}));
  EXPECT_FALSE(domain.regions[1].hole);
  EXPECT_EQ(domain.regions[1].seed, (Point{-0.75, 0}));
  EXPECT_EQ(domain.regions[1].attribute, 3);
  EXPECT_EQ(domain.regions[1].max_area, 0.01);
  EXPECT_EQ(domain.regions[2].attribute, 4);
  EXPECT_FALSE(domain.regions[2].max_area.has_value()) << "no max-area column";

  // Both region points lie in the frame with different attributes: the mapping keeps them as
  // the file gives them, and validation names the conflict.
  const DomainReport report = validate(domain);
  ASSERT_EQ(report.error_count(), 1u);
  EXPECT_EQ(report.violations[0].kind, ViolationKind::kConflictingRegions);
  EXPECT_EQ(report.violations[0].regions, (std::vector<std::size_t>{1, 2}));

  Domain one_region = domain;
  one_region.regions.pop_back();
  const DomainReport sound = validate(one_region);
  ASSERT_TRUE(sound.ok()) << sound.violations.front().message;
  ASSERT_EQ(sound.subdivision->subdomains().size(), 1u) << "the frame; the hole is empty";
  const Face& frame = sound.subdivision->faces[sound.subdivision->subdomains()[0]];
  EXPECT_DOUBLE_EQ(frame.area, 3.0);
}

TEST(PolyDomain, NegativeOrZeroAreaMeansNoBound) {
  const PolyDomain result = poly_domain(
      "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n"
      "3 1\n1 1 2 7\n2 2 3 0\n3 3 1 -4\n"
      "0\n"
      "3\n1 0.2 0.2 1 -1\n2 0.3 0.2 1 0\n3 0.2 0.3 1 0.5\n");
  const Domain& domain = result.domain;
  EXPECT_EQ(domain.edges[0].marker, 7);
  EXPECT_EQ(domain.edges[1].marker, 0) << "a marker 0 in a file with markers is kept";
  EXPECT_EQ(domain.edges[2].marker, -4);
  ASSERT_EQ(domain.regions.size(), 3u);
  EXPECT_FALSE(domain.regions[0].max_area.has_value());
  EXPECT_FALSE(domain.regions[1].max_area.has_value());
  EXPECT_EQ(domain.regions[2].max_area, 0.5);
}

TEST(PolyDomain, RegionAttributesAreRealNumbers) {
  const PolyDomain result = poly_domain(
      "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n"
      "2\n1 0.2 0.2 0.05\n2 0.3 0.2 -2\n");
  ASSERT_EQ(result.domain.regions.size(), 2u);
  EXPECT_EQ(result.domain.regions[0].attribute, 0.05);
  EXPECT_EQ(result.domain.regions[1].attribute, -2.0);
}

TEST(PolyDomain, VerticesFromASeparateNodeFile) {
  // unit_square.poly lists 0 vertices: they come from unit_square.node, with an attribute and
  // a marker each.
  const PolyDomain result =
      read_poly_domain(testing::source_dir() / "tests" / "data" / "unit_square.poly");
  ASSERT_EQ(result.domain.vertices.size(), 4u);
  EXPECT_EQ(result.domain.vertices[1].position, (Point{1, 0}));
  EXPECT_EQ(result.vertex_attribute_count, 1);
  EXPECT_EQ(result.vertex_attributes, (std::vector<double>{10.5, 11.5, 12.5, 13.5}));
  EXPECT_EQ(result.vertex_markers, (std::vector<int>{1, 2, 3, 4}));
  ASSERT_EQ(result.domain.edges.size(), 4u);
  EXPECT_EQ(result.domain.edges[0].marker, 5);
  EXPECT_EQ(result.domain.edges[3].first, 3u);
  EXPECT_EQ(result.domain.edges[3].second, 0u);
  EXPECT_TRUE(validate(result.domain).ok());
}

TEST(PolyDomain, NodeFileAloneGivesIsolatedVertices) {
  const PolyDomain result =
      read_node_domain(testing::source_dir() / "tests" / "data" / "unit_square.node");
  EXPECT_EQ(result.first_index, 1);
  ASSERT_EQ(result.domain.vertices.size(), 4u);
  EXPECT_EQ(result.domain.vertices[3].position, (Point{0, 1}));
  EXPECT_TRUE(result.domain.edges.empty());
  EXPECT_TRUE(result.domain.regions.empty());
  EXPECT_EQ(result.vertex_markers, (std::vector<int>{1, 2, 3, 4}));

  const PolyDomain from_text = domain_from_node(parse_node("2 2 0 0\n0 5 5\n1 6 5\n", "in.node"));
  EXPECT_EQ(from_text.first_index, 0);
  EXPECT_EQ(from_text.domain.vertices[1].position, (Point{6, 5}));
  EXPECT_FALSE(from_text.has_vertex_markers);
}

TEST(PolyDomain, ReaderErrorsAreTheFileReadersErrors) {
  try {
    read_poly_domain(testing::source_dir() / "tests" / "data" / "no_such_file.poly");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kParse);
  }
  try {
    poly_domain("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 9\n0\n");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kParse);
    EXPECT_NE(std::string(error.what()).find("in.poly:"), std::string::npos) << error.what();
  }
}

TEST(PolyDomainCorpus, EveryPolyFileMapsAndValidates) {
  const auto shared = testing::shared_dir();
  if (!shared || !std::filesystem::is_directory(*shared / "corpus")) {
    GTEST_SKIP() << "the shared corpus is not available beside the checkout";
  }
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(*shared / "corpus")) {
    if (entry.path().extension() != ".poly") continue;
    ++files;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const PolyFile poly = read_poly(entry.path());
    const PolyDomain result = domain_from_poly(poly);
    EXPECT_EQ(result.domain.vertices.size(), poly.nodes.points.size());
    EXPECT_EQ(result.domain.edges.size(), poly.segments.size());
    EXPECT_EQ(result.domain.regions.size(), poly.holes.size() + poly.regions.size());
    const DomainReport report = validate(result.domain);
    // ISSM's Greenland outline really crosses itself (SOURCES.md); every other file is sound.
    EXPECT_EQ(report.ok(), name != "issm_greenland")
        << (report.violations.empty() ? std::string() : report.violations.front().message);
  }
  EXPECT_GE(files, 29);
}

}  // namespace
}  // namespace planemesh::io
