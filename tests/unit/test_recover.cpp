// Boundary recovery (paper §4.3) by both methods, on configurations where the segments really
// are missing from the Delaunay triangulation, checked for presence, constraint marks and the
// constrained Delaunay property.
#include <gtest/gtest.h>

#include <cmath>

#include "delaunay/enclosing_rectangle.hpp"
#include "delaunay/insert_vertices.hpp"
#include "delaunay/locate.hpp"
#include "recover/recover_segments.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

struct Scene {
  Triangulation mesh;
  VertexId first_corner = kInvalid;
  std::vector<ConstraintSegment> segments;
};

Scene triangulate(const std::vector<Point>& points) {
  Scene s;
  for (const Point& p : points) s.mesh.add_vertex(p);
  s.first_corner = add_enclosing_rectangle(s.mesh, bounding_box_of_finite(points));
  std::vector<VertexId> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<VertexId>(i);
  DelaunayStats stats;
  std::vector<DuplicatePoint> duplicates;
  insert_vertices(s.mesh, order, s.first_corner, {}, stats, duplicates);
  return s;
}

Point chord_point(const Triangulation& mesh, const ConstraintSegment& s, double t) {
  const Point a = mesh.point(s.a);
  const Point b = mesh.point(s.b);
  const double u = (t - s.s_a) / (s.s_b - s.s_a);
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
}

void expect_recovered(Scene& s, RecoveryMethod method, std::size_t expected_missing_at_least) {
  const Triangulation& mesh = s.mesh;
  auto curve = [&](const ConstraintSegment& seg, double t) { return chord_point(mesh, seg, t); };
  const std::size_t before = s.mesh.vertex_count();
  const RecoveryStats stats = recover_segments(s.mesh, s.segments, curve, {method, 40});
  EXPECT_GE(stats.missing, expected_missing_at_least)
      << "the test must start with missing segments";
  for (const auto& seg : s.segments) {
    const HalfEdge h = find_half_edge(s.mesh, seg.a, seg.b);
    ASSERT_NE(h, kInvalid) << "segment " << seg.a << "-" << seg.b << " missing";
    EXPECT_TRUE(s.mesh.is_constrained(h));
  }
  if (method == RecoveryMethod::kSwap) {
    EXPECT_EQ(s.mesh.vertex_count(), before) << "swapping adds no node";
  } else {
    EXPECT_EQ(s.mesh.vertex_count(), before + stats.inserted_nodes);
  }
  testing::expect_valid(s.mesh, DelaunayCheck::kConstrained);
}

class BothMethods : public ::testing::TestWithParam<RecoveryMethod> {};

TEST_P(BothMethods, EdgeCrossedByOneEdgeAsInFig14) {
  // Two vertices just above and below the middle of a-b are joined by a Delaunay edge.
  Scene s = triangulate({{0, 0}, {10, 0}, {5, 0.5}, {5, -0.5}, {5, 6}, {5, -6}});
  ASSERT_EQ(find_half_edge(s.mesh, 0, 1), kInvalid);
  s.segments = {{0, 1, 0, 0.0, 1.0}};
  expect_recovered(s, GetParam(), 1);
}

TEST_P(BothMethods, EdgeWhoseFirstCrossingQuadrilateralIsConcaveAsInFig17) {
  // A fan of vertices close to a-b, so that the segment crosses many edges and several of the
  // quadrilaterals it meets first are concave.
  std::vector<Point> points{{0, 0}, {1, 0}};
  for (int i = 1; i < 40; ++i) {
    const double x = i / 40.0;
    points.push_back({x, 0.01 + 0.02 * std::sin(7.0 * i)});
    points.push_back({x + 0.0123, -0.011 - 0.02 * std::cos(5.0 * i)});
  }
  Scene s = triangulate(points);
  ASSERT_EQ(find_half_edge(s.mesh, 0, 1), kInvalid);
  s.segments = {{0, 1, 0, 0.0, 1.0}};
  expect_recovered(s, GetParam(), 1);
}

TEST_P(BothMethods, ClosedPolygonAmongRandomPoints) {
  // A star-shaped polygon of 300 vertices with 2000 random points around it.
  std::vector<Point> points;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    const double angle = 2 * M_PI * i / n;
    const double radius = 0.3 + 0.15 * std::sin(11 * angle) + 0.05 * std::cos(37 * angle);
    points.push_back({0.5 + radius * std::cos(angle), 0.5 + radius * std::sin(angle)});
  }
  for (const Point& p : testing::random_points(2000, 4)) points.push_back(p);
  Scene s = triangulate(points);
  for (int i = 0; i < n; ++i)
    s.segments.push_back({VertexId(i), VertexId((i + 1) % n), 0, 0.0, 1.0});
  expect_recovered(s, GetParam(), 10);
}

TEST_P(BothMethods, SegmentThroughAVertexIsAnErrorNamingIt) {
  Scene s = triangulate({{0, 0}, {10, 0}, {4, 0}, {5, 3}, {5, -3}, {6, 0.001}});
  s.segments = {{0, 1, 7, 0.0, 1.0}};
  const Triangulation& mesh = s.mesh;
  auto curve = [&](const ConstraintSegment& seg, double t) { return chord_point(mesh, seg, t); };
  try {
    (void)recover_segments(s.mesh, s.segments, curve, {GetParam(), 40});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string text = e.what();
    EXPECT_TRUE(e.code() == ErrorCode::kInvalidDomain || e.code() == ErrorCode::kLimitReached)
        << text;
    EXPECT_NE(text.find("edge 7"), std::string::npos) << text;
  }
}

INSTANTIATE_TEST_SUITE_P(Recovery, BothMethods,
                         ::testing::Values(RecoveryMethod::kSplit, RecoveryMethod::kSwap),
                         [](const auto& info) {
                           return std::string(info.param == RecoveryMethod::kSplit ? "Split"
                                                                                   : "Swap");
                         });

TEST(RecoveryBySplit, InsertsNodesOnTheCurveNotTheChord) {
  // The curve is a circle arc bulging above the chord; split nodes must lie on it.
  Scene s = triangulate({{-1, 0}, {1, 0}, {0, 0.05}, {0, -0.05}, {0, 3}, {0, -3}});
  s.segments = {{0, 1, 0, 0.0, 1.0}};
  auto arc = [](const ConstraintSegment&, double t) {
    const double angle = M_PI * (1 - t);  // upper half of the unit circle, from (-1,0) to (1,0)
    return Point{std::cos(angle), std::sin(angle) * 0.2};
  };
  const std::size_t before = s.mesh.vertex_count();
  (void)recover_segments(s.mesh, s.segments, arc, {RecoveryMethod::kSplit, 40});
  ASSERT_GT(s.mesh.vertex_count(), before);
  for (VertexId v = static_cast<VertexId>(before); v < s.mesh.vertex_count(); ++v) {
    const Point p = s.mesh.point(v);
    EXPECT_NEAR(p.x * p.x + (p.y / 0.2) * (p.y / 0.2), 1.0, 1e-12);
    EXPECT_GT(p.y, 0.0);
  }
}

TEST(RecoveryBySplit, MidpointOnAConstrainedEdgeIsNotInsertedAndTheSegmentIsSwappedIn) {
  // Segment 0-1 along y = 0 is missing: the edge between (0, 0.05) and (0, -0.05) crosses it.
  // Its curve's midpoint (0, 1) stands for a point rounded onto another boundary edge: it lies
  // on the constrained segment 2-4 up the y axis. Inserted, it would split that segment and
  // join it to 0-1; the segment is recovered by flips instead, with no new node.
  Scene s = triangulate({{-1, 0}, {1, 0}, {0, 0.05}, {0, -0.05}, {0, 3}, {0, -3}});
  s.segments = {{2, 4, 1, 0.0, 1.0}, {0, 1, 0, 0.0, 1.0}};
  const Triangulation& mesh = s.mesh;
  auto curve = [&](const ConstraintSegment& seg, double t) {
    return seg.edge == 0 && t == 0.5 ? Point{0, 1} : chord_point(mesh, seg, t);
  };
  const std::size_t before = s.mesh.vertex_count();
  const RecoveryStats stats =
      recover_segments(s.mesh, s.segments, curve, {RecoveryMethod::kSplit, 40});
  EXPECT_EQ(stats.missing, 1u);
  EXPECT_EQ(stats.inserted_nodes, 0u);
  EXPECT_EQ(s.mesh.vertex_count(), before);
  for (const auto& seg : s.segments) {
    const HalfEdge h = find_half_edge(s.mesh, seg.a, seg.b);
    ASSERT_NE(h, kInvalid) << "segment " << seg.a << "-" << seg.b << " missing";
    EXPECT_TRUE(s.mesh.is_constrained(h));
  }
  testing::expect_valid(s.mesh, DelaunayCheck::kConstrained);
}

}  // namespace
}  // namespace planemesh
