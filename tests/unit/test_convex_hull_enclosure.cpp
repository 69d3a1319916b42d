// enclose_in_convex_hull (Triangle's -c): open linework becomes a filled face bounded by its
// convex hull, through every vertex on the hull, and the pipeline meshes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "planemesh/domain.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/pipeline.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

std::set<std::pair<VertexId, VertexId>> added_edges(const Domain& before, const Domain& after) {
  std::set<std::pair<VertexId, VertexId>> edges;
  for (std::size_t e = before.edges.size(); e < after.edges.size(); ++e) {
    EXPECT_EQ(after.edges[e].filled, FilledSide::kUnspecified);
    edges.insert(std::minmax(after.edges[e].first, after.edges[e].second));
  }
  return edges;
}

TEST(ConvexHullEnclosure, CrossOfSegmentsGetsItsHullThroughEveryVertexOnIt) {
  // A plus sign of two crossing-free open polylines, with vertices on the hull's sides: (1, 0)
  // lies on the side (0, 0)-(2, 0), (2, 1) on (2, 0)-(2, 2), the inner (1, 1) is not on the hull.
  Domain domain;
  const VertexId a = domain.add_vertex({0, 0});
  const VertexId b = domain.add_vertex({1, 0});
  const VertexId c = domain.add_vertex({2, 0});
  const VertexId d = domain.add_vertex({2, 1});
  const VertexId e = domain.add_vertex({2, 2});
  const VertexId f = domain.add_vertex({0, 2});
  const VertexId g = domain.add_vertex({1, 1});
  domain.add_edge(b, g, StraightShape{}, FilledSide::kUnspecified);
  domain.add_edge(g, d, StraightShape{}, FilledSide::kUnspecified);
  domain.add_edge(a, b, StraightShape{}, FilledSide::kUnspecified);  // already on the hull
  const Domain enclosed = enclose_in_convex_hull(domain);
  const std::set<std::pair<VertexId, VertexId>> expected{{b, c}, {c, d}, {d, e}, {e, f}, {a, f}};
  EXPECT_EQ(added_edges(domain, enclosed), expected);

  const DomainReport report = validate(enclosed);
  ASSERT_TRUE(report.ok()) << report.violations.front().message;
  const std::vector<FaceId> filled = report.subdivision->subdomains();
  ASSERT_EQ(filled.size(), 2u) << "the hull's inside, cut in two by the open polyline";
  double area = 0;
  for (const FaceId face : filled) area += report.subdivision->faces[face].area;
  EXPECT_DOUBLE_EQ(area, 4.0);
}

TEST(ConvexHullEnclosure, CollinearAndCoincidentVerticesAddNothingBroken) {
  Domain line;
  for (int i = 0; i < 5; ++i) line.add_vertex({1.0 * i, 2.0 * i});
  EXPECT_EQ(enclose_in_convex_hull(line), line) << "no area to enclose";

  Domain twice;
  twice.add_vertex({0, 0});
  twice.add_vertex({1, 0});
  twice.add_vertex({0, 1});
  twice.add_vertex({1, 0});  // coincident: validation reports it, the hull uses the first
  const Domain enclosed = enclose_in_convex_hull(twice);
  const std::set<std::pair<VertexId, VertexId>> expected{{0, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(added_edges(twice, enclosed), expected);
}

TEST(ConvexHullEnclosure, VerticalSidesAtBothEndsOfTheSortOrder) {
  // Collinear vertices on the leftmost and rightmost vertical sides: the ends of the
  // lexicographic order, where monotone chains most easily drop or repeat a vertex.
  Domain domain;
  for (int y = 0; y <= 3; ++y) domain.add_vertex({0, 1.0 * y});
  for (int y = 0; y <= 3; ++y) domain.add_vertex({5, 1.0 * y});
  const Domain enclosed = enclose_in_convex_hull(domain);
  EXPECT_EQ(enclosed.edges.size(), 8u) << "3 + 3 vertical pieces, bottom and top";
  std::vector<int> degree(domain.vertices.size(), 0);
  for (const DomainEdge& edge : enclosed.edges) {
    ++degree[edge.first];
    ++degree[edge.second];
  }
  EXPECT_TRUE(std::all_of(degree.begin(), degree.end(), [](int k) { return k == 2; }));
  EXPECT_TRUE(validate(enclosed).ok());
}

TEST(ConvexHullEnclosure, RandomPointCloudsMeshInsideTheirHull) {
  for (const std::uint64_t seed : {3u, 8u, 21u}) {
    const std::vector<Point> points = testing::random_points(300, seed);
    Domain domain;
    for (const Point& p : points) domain.add_vertex(p);
    const Domain enclosed = enclose_in_convex_hull(domain);
    const MeshResult result = generate(enclosed);
    ASSERT_GT(result.mesh.triangle_count(), 0u);
    // The mesh covers the hull exactly: its area is the hull's.
    double mesh_area = 0;
    for (const auto& t : result.mesh.triangles) {
      const Point& p = result.mesh.points[t[0]];
      const Point& q = result.mesh.points[t[1]];
      const Point& r = result.mesh.points[t[2]];
      mesh_area += 0.5 * ((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
    }
    const Subdivision faces = compute_subdivision(enclosed);
    double hull_area = 0;
    for (const FaceId face : faces.subdomains()) hull_area += faces.faces[face].area;
    EXPECT_NEAR(mesh_area, hull_area, 1e-12 * hull_area) << seed;
  }
}

TEST(ConvexHullEnclosure, OpenLineworkOfTheCorpusMeshes) {
  const auto shared = testing::shared_dir();
  if (!shared) GTEST_SKIP() << "no shared corpus beside the checkout";
  const auto path = *shared / "corpus" / "cgal_img5.poly";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "corpus file cgal_img5.poly is absent";
  const io::PolyDomain poly = io::domain_from_poly(io::read_poly(path));
  MeshOptions options;
  options.convex_hull = true;
  // The constrained triangulation only: refining the fans of tiny segments of this file is a
  // matter of the refinement's tests.
  options.refine.mode = RefineMode::kNone;
  const MeshResult result = generate(poly.domain, options);
  EXPECT_GT(result.mesh.triangle_count(), 7000u);
  std::set<std::pair<VertexId, VertexId>> mesh_edges;
  for (const auto& t : result.mesh.triangles) {
    for (int k = 0; k < 3; ++k) mesh_edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  }
  for (const MeshSegment& s : result.mesh.segments) {
    EXPECT_EQ(mesh_edges.count(std::minmax(s.a, s.b)), 1u) << "segment " << s.a << "-" << s.b;
  }
}

}  // namespace
}  // namespace planemesh
