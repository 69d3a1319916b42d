// The domain model: one test per validation rule (each asserting that the finding names the
// right items), the faces of the paper's Fig. 1 domain and of a curved domain, Triangle-style
// domains of unspecified edges with hole seeds, and the real domains of the shared corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_json.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

constexpr double kPi = std::numbers::pi;

// A closed loop of straight edges through the points, in their order.
std::vector<EdgeId> add_loop(Domain& d, const std::vector<Point>& points,
                             FilledSide filled = FilledSide::kLeft) {
  std::vector<VertexId> ids;
  for (const Point p : points) ids.push_back(d.add_vertex(p));
  std::vector<EdgeId> edges;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    edges.push_back(d.add_edge(ids[i], ids[(i + 1) % ids.size()], StraightShape{}, filled));
  }
  return edges;
}

// The square [0, 4]^2, counter-clockwise: vertices 0..3, edges 0..3 (edge 0 runs along y = 0).
Domain square() {
  Domain d;
  add_loop(d, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  return d;
}

std::vector<const Violation*> of_kind(const DomainReport& report, ViolationKind kind) {
  std::vector<const Violation*> result;
  for (const Violation& v : report.violations) {
    if (v.kind == kind) result.push_back(&v);
  }
  return result;
}

// The one violation of `kind`, after checking there is exactly one.
Violation only(const DomainReport& report, ViolationKind kind) {
  const auto found = of_kind(report, kind);
  EXPECT_EQ(found.size(), 1u) << "violations of kind " << to_string(kind);
  return found.empty() ? Violation{} : *found.front();
}

bool mentions(const Violation& v, const std::string& text) {
  return v.message.find(text) != std::string::npos;
}

std::string all_messages(const DomainReport& report) {
  std::string text;
  for (const Violation& v : report.violations) text += v.message + "\n";
  return text;
}

// --- structural rules -----------------------------------------------------------------------

TEST(Validate, ValidSquareHasOneFilledFace) {
  const DomainReport report = validate(square());
  ASSERT_TRUE(report.violations.empty()) << all_messages(report);
  ASSERT_TRUE(report.subdivision);
  const Subdivision& s = *report.subdivision;
  ASSERT_EQ(s.faces.size(), 2u);
  EXPECT_FALSE(s.faces[kUnboundedFace].filled);
  EXPECT_FALSE(s.faces[kUnboundedFace].bounded);
  EXPECT_TRUE(s.faces[1].filled);
  EXPECT_DOUBLE_EQ(s.faces[1].area, 16.0);
  EXPECT_EQ(s.subdomains(), (std::vector<FaceId>{1}));
  for (EdgeId e = 0; e < 4; ++e) {
    EXPECT_EQ(s.face(e, Side::kLeft), 1u);
    EXPECT_EQ(s.face(e, Side::kRight), kUnboundedFace);
  }
  EXPECT_EQ(s.faces[1].loops.front(),
            (Loop{{0, Side::kLeft}, {1, Side::kLeft}, {2, Side::kLeft}, {3, Side::kLeft}}));
}

TEST(Validate, EmptyDomainHasOnlyTheUnboundedFace) {
  const DomainReport report = validate(Domain{});
  EXPECT_TRUE(report.violations.empty());
  ASSERT_TRUE(report.subdivision);
  ASSERT_EQ(report.subdivision->faces.size(), 1u);
  EXPECT_TRUE(report.subdivision->subdomains().empty());
}

TEST(Validate, NonFiniteCoordinate) {
  Domain d = square();
  d.vertices[2].position.x = NAN;
  const Violation v = only(validate(d), ViolationKind::kNonFiniteCoordinate);
  EXPECT_EQ(v.vertices, (std::vector<VertexId>{2}));
  EXPECT_TRUE(mentions(v, "vertex 2 at (nan, 4)")) << v.message;
}

TEST(Validate, InvalidWeights) {
  Domain d = square();
  d.vertices[1].weight = 0.0;
  d.vertices[3].weight = INFINITY;
  const DomainReport report = validate(d);
  const auto found = of_kind(report, ViolationKind::kInvalidWeight);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0]->vertices, (std::vector<VertexId>{1}));
  EXPECT_TRUE(mentions(*found[0], "vertex 1 at (4, 0) has weight 0")) << found[0]->message;
  EXPECT_EQ(found[1]->vertices, (std::vector<VertexId>{3}));
  EXPECT_TRUE(mentions(*found[1], "weight inf"));
}

TEST(Validate, VertexOutOfRange) {
  Domain d = square();
  d.add_edge(1, 9);
  const Violation v = only(validate(d), ViolationKind::kVertexOutOfRange);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{4}));
  EXPECT_TRUE(mentions(v, "edge 4 joins vertices 1 and 9, but there are only 4 vertices"))
      << v.message;
}

TEST(Validate, SelfLoop) {
  Domain d = square();
  d.add_edge(2, 2, CircularArcShape{1.0});
  const Violation v = only(validate(d), ViolationKind::kSelfLoop);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{4}));
  EXPECT_TRUE(mentions(v, "edge 4 (vertices 2 -> 2) starts and ends at the same vertex"));
}

TEST(Validate, CoincidentVertices) {
  Domain d = square();
  d.add_vertex({1, 1});
  d.add_vertex({2, 2});
  d.add_vertex({1, 1});
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kCoincidentVertices);
  EXPECT_EQ(v.vertices, (std::vector<VertexId>{4, 6}));
  EXPECT_TRUE(mentions(v, "vertices 4 and 6 are all at (1, 1)")) << v.message;
  EXPECT_FALSE(report.subdivision);
}

TEST(Validate, ZeroLengthEdge) {
  Domain d = square();
  const VertexId a = d.add_vertex({1, 1});
  const VertexId b = d.add_vertex({1, 1});
  d.add_edge(a, b, StraightShape{}, FilledSide::kBoth);
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kZeroLengthEdge);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{4}));
  EXPECT_EQ(v.vertices, (std::vector<VertexId>{4, 5}));
  EXPECT_TRUE(mentions(v, "edge 4 (vertices 4 -> 5) has zero length")) << v.message;
  EXPECT_EQ(of_kind(report, ViolationKind::kCoincidentVertices).size(), 1u);
}

TEST(Validate, DuplicateStraightEdges) {
  Domain d = square();
  d.add_edge(2, 1, StraightShape{}, FilledSide::kBoth);  // edge 1 backwards
  const Violation v = only(validate(d), ViolationKind::kDuplicateEdge);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{1, 4}));
  EXPECT_TRUE(mentions(v, "edge 4 (vertices 2 -> 1) and edge 1 (vertices 1 -> 2)")) << v.message;
}

TEST(Validate, CurvedAndStraightEdgeOnTheSameVerticesMakeALens) {
  Domain d;
  const VertexId a = d.add_vertex({0, 0});
  const VertexId b = d.add_vertex({2, 0});
  d.add_edge(a, b);
  d.add_edge(b, a, CircularArcShape{1.0});  // the upper half circle, counter-clockwise
  const DomainReport report = validate(d);
  ASSERT_TRUE(report.ok()) << all_messages(report);
  ASSERT_EQ(report.subdivision->faces.size(), 2u);
  EXPECT_NEAR(report.subdivision->faces[1].area, kPi / 2, 1e-14);
  EXPECT_TRUE(report.subdivision->faces[1].filled);
}

TEST(Validate, MalformedCurve) {
  Domain d = square();
  d.edges[1].shape = CircularArcShape{0.0};
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kMalformedCurve);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{1}));
  EXPECT_TRUE(mentions(v, "edge 1 (vertices 1 -> 2): arc bulge must be a finite non-zero number"))
      << v.message;
}

TEST(Validate, CurveEndpointMismatch) {
  Domain d = square();
  d.edges[2].shape = BSplineShape{1, {{4, 4}, {2, 5}, {0, 4.5}}, {0, 0, 1, 2, 2}, 0, 2};
  const Violation v = only(validate(d), ViolationKind::kCurveEndpointMismatch);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{2}));
  EXPECT_TRUE(mentions(v,
                       "edge 2 (vertices 2 -> 3): B-spline ends at (0, 4.5), not at its "
                       "second vertex (0, 4)"))
      << v.message;
}

// --- geometric rules ------------------------------------------------------------------------

TEST(Validate, StraightEdgesCross) {
  Domain d = square();
  const VertexId a = d.add_vertex({1, 1});
  const VertexId b = d.add_vertex({5, 3});
  d.add_edge(a, b, StraightShape{}, FilledSide::kBoth);
  const Violation v = only(validate(d), ViolationKind::kEdgeCrossing);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{1, 4}));
  EXPECT_TRUE(
      mentions(v, "edge 1 (vertices 1 -> 2) and edge 4 (vertices 4 -> 5) cross at (4, 2.5)"))
      << v.message;
  ASSERT_TRUE(v.location);
  EXPECT_EQ(*v.location, (Point{4, 2.5}));
}

TEST(Validate, ArcCrossesSegment) {
  Domain d = square();
  d.edges[2].shape = CircularArcShape{-0.5};  // the top edge bulges inwards, through (2, 3)
  const VertexId a = d.add_vertex({2, 1});
  const VertexId b = d.add_vertex({2, 3.5});
  d.add_edge(a, b, StraightShape{}, FilledSide::kBoth);
  const Violation v = only(validate(d), ViolationKind::kEdgeCrossing);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{2, 4}));
  EXPECT_TRUE(mentions(v,
                       "edge 2 (vertices 2 -> 3) and edge 4 (vertices 4 -> 5) cross or touch "
                       "(come closer than 5.65"))
      << v.message;
  ASSERT_TRUE(v.location);
  EXPECT_NEAR(v.location->x, 2.0, 1e-6);
  EXPECT_NEAR(v.location->y, 3.0, 1e-6);
}

TEST(Validate, ArcTouchingASegmentIsReported) {
  Domain d;
  const VertexId a = d.add_vertex({-1, 0});
  const VertexId b = d.add_vertex({1, 0});
  d.add_edge(a, b, CircularArcShape{-1.0}, FilledSide::kBoth);  // through (0, 1)
  const VertexId c = d.add_vertex({-2, 1});
  const VertexId e = d.add_vertex({2, 1});
  d.add_edge(c, e, StraightShape{}, FilledSide::kBoth);
  const Violation v = only(validate(d), ViolationKind::kEdgeCrossing);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{0, 1}));
  ASSERT_TRUE(v.location);
  EXPECT_NEAR(v.location->x, 0.0, 1e-6);
  EXPECT_NEAR(v.location->y, 1.0, 1e-6);
}

TEST(Validate, CloseButSeparateCurvesAreAccepted) {
  Domain d;
  const VertexId a = d.add_vertex({-1, 0});
  const VertexId b = d.add_vertex({1, 0});
  d.add_edge(a, b, CircularArcShape{-1.0}, FilledSide::kBoth);
  const VertexId c = d.add_vertex({-2, 1 + 1e-7});
  const VertexId e = d.add_vertex({2, 1 + 1e-7});
  d.add_edge(c, e, StraightShape{}, FilledSide::kBoth);
  EXPECT_TRUE(of_kind(validate(d), ViolationKind::kEdgeCrossing).empty());
}

TEST(Validate, ThinAndHugeDomainsKeepTheirPiecesInTheGrid) {
  // The pieces' boxes grow by the resolution, 1e-10 of the domain's size: for this triangle,
  // 1e-21 wide, that is about 1e12 cell widths past the grid.
  Domain thin;
  add_loop(thin, {{-5.7220458984375e-06, 8.87843137254902},
                  {-5.7220458984375025e-06, -5.7220458984375025e-06},
                  {-5.7220458984375e-06, -5.7220458984375025e-06}});
  EXPECT_TRUE(validate(thin).ok()) << all_messages(validate(thin));
  // A box wider than the largest double: its width is infinite, half of it is not.
  Domain huge;
  add_loop(huge, {{-1e308, -1e308}, {1e308, -1e308}, {1e308, 1e308}, {-1e308, 1e308}});
  huge.add_vertex({0, 1e308});
  huge.add_vertex({0, 0});
  huge.add_edge(5, 4);
  const DomainReport report = validate(huge);
  const Violation on_edge = only(report, ViolationKind::kVertexOnEdge);
  EXPECT_TRUE(mentions(on_edge, "vertex 4")) << on_edge.message;
}

TEST(Validate, SplineLoopIntersectsItself) {
  Domain d;
  const VertexId a = d.add_vertex({0, 0});
  const VertexId b = d.add_vertex({1, 0});
  d.add_edge(a, b,
             BSplineShape{3, {{0, 0}, {1.5, 1}, {-0.5, 1}, {1, 0}}, {0, 0, 0, 0, 1, 1, 1, 1}, 0, 1},
             FilledSide::kBoth);
  const Violation v = only(validate(d), ViolationKind::kSelfIntersection);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{0}));
  ASSERT_TRUE(v.location);
  EXPECT_NEAR(v.location->x, 0.49974, 1e-3);
  EXPECT_NEAR(v.location->y, 0.42823, 1e-3);
  EXPECT_TRUE(mentions(v, "edge 0 (vertices 0 -> 1) crosses or touches itself")) << v.message;
}

TEST(Validate, EdgesLeavingAVertexInTheSameDirection) {
  Domain d;
  const VertexId o = d.add_vertex({0, 0});
  const VertexId a = d.add_vertex({2, 0});
  const VertexId b = d.add_vertex({1, 1});
  d.add_edge(o, a, StraightShape{}, FilledSide::kBoth);
  // The quarter circle about (0, 1) from the origin leaves it along +x as well.
  d.add_edge(o, b, CircularArcShape{std::tan(kPi / 8)}, FilledSide::kBoth);
  const Violation v = only(validate(d), ViolationKind::kTangentEdges);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{0, 1}));
  EXPECT_EQ(v.vertices, (std::vector<VertexId>{0}));
  EXPECT_TRUE(mentions(v, "leave vertex 0 at (0, 0) in the same direction")) << v.message;
}

TEST(Validate, TangentContinuationAtAVertexIsFine) {
  // A rounded end: the half circle continues the straight sides without a corner.
  Domain d;
  const VertexId a = d.add_vertex({0, 0});
  const VertexId b = d.add_vertex({4, 0});
  const VertexId c = d.add_vertex({4, 2});
  const VertexId e = d.add_vertex({0, 2});
  d.add_edge(a, b);
  d.add_edge(b, c, CircularArcShape{1.0});
  d.add_edge(c, e);
  d.add_edge(e, a, CircularArcShape{1.0});
  const DomainReport report = validate(d);
  ASSERT_TRUE(report.violations.empty()) << all_messages(report);
  EXPECT_NEAR(report.subdivision->faces[1].area, 8 + kPi, 1e-13);
}

TEST(Validate, VertexOnStraightEdge) {
  Domain d = square();
  const VertexId t = d.add_vertex({2, 0});  // on edge 0
  const VertexId u = d.add_vertex({2, 1});
  d.add_edge(t, u, StraightShape{}, FilledSide::kBoth);
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kVertexOnEdge);
  EXPECT_EQ(v.vertices, (std::vector<VertexId>{4}));
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{0}));
  EXPECT_TRUE(mentions(v, "vertex 4 at (2, 0) lies on edge 0 (vertices 0 -> 1)")) << v.message;
  EXPECT_EQ(report.error_count(), 1u) << all_messages(report);  // no crossing besides
}

// One long edge among many short ones coarsens the grid that finds nearby pieces: the crossings
// and the vertex on it must still all be found.
TEST(Validate, LongEdgeAcrossAFineBoundary) {
  Domain d;
  constexpr int kSides = 4096;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * std::numbers::pi * i / kSides;
    d.add_vertex({std::cos(a), std::sin(a)});
  }
  for (VertexId v = 0; v < kSides; ++v) d.add_edge(v, (v + 1) % kSides);
  const VertexId from = d.add_vertex({-3, 0.5});
  const VertexId to = d.add_vertex({3, 0.5});
  const EdgeId chord = d.add_edge(from, to, StraightShape{}, FilledSide::kBoth);
  d.add_vertex({0.25, 0.5});  // on the chord, inside the circle
  const DomainReport report = validate(d);
  const auto crossings = of_kind(report, ViolationKind::kEdgeCrossing);
  ASSERT_EQ(crossings.size(), 2u) << all_messages(report);
  for (const Violation* v : crossings) {
    EXPECT_NE(std::find(v->edges.begin(), v->edges.end(), chord), v->edges.end()) << v->message;
  }
  const Violation on = only(report, ViolationKind::kVertexOnEdge);
  EXPECT_EQ(on.vertices, (std::vector<VertexId>{kSides + 2}));
  EXPECT_EQ(on.edges, (std::vector<EdgeId>{chord}));
}

TEST(Validate, VertexOnCurvedEdge) {
  Domain d = square();
  d.edges[2].shape = CircularArcShape{-0.5};  // through (2, 3)
  d.add_vertex({2, 3});
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kVertexOnEdge);
  EXPECT_EQ(v.vertices, (std::vector<VertexId>{4}));
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{2}));
}

TEST(Validate, CollinearOverlapIsReportedThroughTheVertices) {
  Domain d = square();
  const VertexId a = d.add_vertex({1, 0});
  const VertexId b = d.add_vertex({5, 0});
  d.add_edge(a, b, StraightShape{}, FilledSide::kBoth);
  const DomainReport report = validate(d);
  const auto found = of_kind(report, ViolationKind::kVertexOnEdge);
  ASSERT_EQ(found.size(), 2u) << all_messages(report);
  EXPECT_EQ(found[0]->vertices, (std::vector<VertexId>{1}));  // (4, 0) on the new edge 4
  EXPECT_EQ(found[0]->edges, (std::vector<EdgeId>{4}));
  EXPECT_EQ(found[1]->vertices, (std::vector<VertexId>{4}));  // (1, 0) on edge 0
  EXPECT_EQ(found[1]->edges, (std::vector<EdgeId>{0}));
}

// A straight edge at mid-height from inside tooth `tooth` of a comb of `teeth` to inside tooth
// `tooth` + 2: across four sides.
EdgeId add_edge_across_teeth(Domain& d, int teeth, int tooth) {
  const double w = 0.5 / teeth;
  const VertexId a = d.add_vertex({2 * tooth * w + 0.5 * w, -0.5});
  const VertexId b = d.add_vertex({(2 * tooth + 4) * w + 0.5 * w, -0.5});
  return d.add_edge(a, b, StraightShape{}, FilledSide::kBoth);
}

// The edges the crossings name beside `edge`, sorted, each crossing naming `edge` last.
std::vector<EdgeId> crossed_by(const DomainReport& report, EdgeId edge) {
  std::vector<EdgeId> crossed;
  for (const Violation* v : of_kind(report, ViolationKind::kEdgeCrossing)) {
    EXPECT_EQ(v->edges.size(), 2u) << v->message;
    if (v->edges.size() != 2) continue;
    EXPECT_EQ(v->edges[1], edge) << v->message;
    crossed.push_back(v->edges[0]);
  }
  std::sort(crossed.begin(), crossed.end());
  return crossed;
}

TEST(Validate, CombOfManyTeethIsValid) {
  Domain d;
  add_loop(d, testing::comb_points(20000));
  const DomainReport report = validate(d);
  EXPECT_TRUE(report.ok()) << all_messages(report).substr(0, 2000);
}

TEST(Validate, EveryTeethCrossingOfAStraightEdgeIsNamed) {
  constexpr int kTeeth = 500;
  Domain d;
  add_loop(d, testing::comb_points(kTeeth));
  const EdgeId across = add_edge_across_teeth(d, kTeeth, 200);
  const DomainReport report = validate(d);
  EXPECT_EQ(crossed_by(report, across), (std::vector<EdgeId>{801, 803, 805, 807}))
      << all_messages(report);
}

// Too many long close edges to compare pair by pair once two of them cross: the first crossing
// is named, at once rather than after a quadratic search.
TEST(Validate, CrossingInADenseCombIsNamedAlone) {
  constexpr int kTeeth = 50000;
  Domain d;
  add_loop(d, testing::comb_points(kTeeth));
  const EdgeId across = add_edge_across_teeth(d, kTeeth, 500);
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kEdgeCrossing);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{2001, across}));
  EXPECT_TRUE(mentions(v, "only the first crossing or overlap found is named")) << v.message;
}

TEST(Validate, VertexOnOneToothOfAComb) {
  constexpr int kTeeth = 2000;
  Domain d;
  const std::vector<Point> outline = testing::comb_points(kTeeth);
  add_loop(d, outline);
  const VertexId on = d.add_vertex({outline[4 * 700 + 1].x, -0.5});  // on tooth 700's right side
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kVertexOnEdge);
  EXPECT_EQ(v.vertices, (std::vector<VertexId>{on}));
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{2801}));
  EXPECT_EQ(report.error_count(), 1u) << all_messages(report);
}

TEST(Validate, ArcAcrossTheTeethOfACombCrossesEachSide) {
  constexpr int kTeeth = 1000;
  Domain d;
  const std::vector<EdgeId> outline = add_loop(d, testing::comb_points(kTeeth));
  const VertexId a = d.add_vertex({-0.25, -0.5});
  const VertexId b = d.add_vertex({1.25, -0.5});
  const EdgeId arc = d.add_edge(a, b, CircularArcShape{0.05}, FilledSide::kBoth);
  std::vector<EdgeId> sides{outline.back()};  // the bar's left side is the first tooth's
  for (EdgeId k = 0; k < kTeeth; ++k) {
    if (k > 0) sides.push_back(4 * k - 1);
    sides.push_back(4 * k + 1);
  }
  std::sort(sides.begin(), sides.end());
  EXPECT_EQ(crossed_by(validate(d), arc), sides);
}

// --- face rules -----------------------------------------------------------------------------

TEST(Validate, InconsistentDirectionsNameTheFaceAndItsEdges) {
  Domain d = square();
  std::swap(d.edges[2].first, d.edges[2].second);  // the top edge runs the wrong way
  const DomainReport report = validate(d);
  const auto found = of_kind(report, ViolationKind::kInconsistentFace);
  ASSERT_EQ(found.size(), 2u) << all_messages(report);
  const Violation& outer = *found[0];
  EXPECT_EQ(outer.face, kUnboundedFace);
  EXPECT_EQ(outer.edges, (std::vector<EdgeId>{2, 0, 1, 3}));
  EXPECT_TRUE(mentions(outer,
                       "the unbounded outer face 0 is filled according to edge 2 (on its "
                       "left), but empty according to being outside every boundary; edges "
                       "0, 1 and 3 (on their right)"))
      << outer.message;
  const Violation& inner = *found[1];
  EXPECT_EQ(inner.face, 1u);
  EXPECT_TRUE(mentions(inner,
                       "face 1 is filled according to edges 0, 1 and 3 (on their left), "
                       "but empty according to edge 2 (on its right)"))
      << inner.message;
}

TEST(Validate, MessagesNameTwentyItemsOfALongList) {
  Domain d;
  std::vector<Point> clockwise;
  for (int i = 0; i < 100; ++i) {
    const double a = -2 * kPi * i / 100;
    clockwise.push_back({std::cos(a), std::sin(a)});
  }
  add_loop(d, clockwise);
  const DomainReport report = validate(d);
  const auto found = of_kind(report, ViolationKind::kInconsistentFace);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0]->edges.size(), 100u);
  EXPECT_TRUE(mentions(*found[0],
                       "according to edges 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, "
                       "13, 14, 15, 16, 17, 18, 19 and 80 more (on their left)"))
      << found[0]->message;
}

TEST(Validate, DanglingDirectedEdge) {
  Domain d = square();
  const VertexId a = d.add_vertex({1, 1});
  const VertexId b = d.add_vertex({2, 2});
  const VertexId c = d.add_vertex({3, 1});
  d.add_edge(a, b);
  d.add_edge(b, c);
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kDanglingDirectedEdge);
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{4, 5}));
  EXPECT_EQ(v.face, 1u);
  EXPECT_TRUE(mentions(v, "edges 4 and 5 are directed but have face 1 on both sides")) << v.message;
  EXPECT_EQ(report.error_count(), 1u) << all_messages(report);
}

TEST(Validate, FreeEdgeInsideAFilledFace) {
  Domain d = square();
  const VertexId a = d.add_vertex({1, 1});
  const VertexId b = d.add_vertex({2, 2});
  d.add_edge(a, b, StraightShape{}, FilledSide::kBoth);
  const DomainReport report = validate(d);
  ASSERT_TRUE(report.violations.empty()) << all_messages(report);
  const Subdivision& s = *report.subdivision;
  EXPECT_EQ(s.face(4, Side::kLeft), 1u);
  EXPECT_EQ(s.face(4, Side::kRight), 1u);
  ASSERT_EQ(s.faces[1].loops.size(), 2u);
  EXPECT_EQ(s.faces[1].loops[1], (Loop{{4, Side::kLeft}, {4, Side::kRight}}));
}

TEST(Validate, FreeEdgeOutsideTheDomain) {
  Domain d = square();
  const VertexId a = d.add_vertex({5, 1});
  const VertexId b = d.add_vertex({6, 2});
  d.add_edge(a, b, StraightShape{}, FilledSide::kBoth);
  const Violation v = only(validate(d), ViolationKind::kInconsistentFace);
  EXPECT_EQ(v.face, kUnboundedFace);
  EXPECT_TRUE(mentions(v, "edge 4 (bidirectional)")) << v.message;
}

TEST(Validate, SeedOnTheBoundary) {
  Domain d = square();
  d.regions.push_back({{4, 1}, false, "steel", 3, std::nullopt});
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kSeedOnBoundary);
  EXPECT_EQ(v.regions, (std::vector<std::size_t>{0}));
  EXPECT_EQ(v.edges, (std::vector<EdgeId>{1}));
  EXPECT_TRUE(mentions(v, "region 0 \"steel\" (seed (4, 1)) lies on edge 1 (vertices 1 -> 2)"))
      << v.message;
}

TEST(Validate, ConflictingRegionsInOneFace) {
  Domain d = square();
  d.regions.push_back({{1, 1}, false, "", 1, std::nullopt});
  d.regions.push_back({{3, 3}, false, "", 1, std::nullopt});
  d.regions.push_back({{2, 3}, false, "", 2, std::nullopt});
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kConflictingRegions);
  EXPECT_EQ(v.regions, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(v.face, 1u);
  EXPECT_TRUE(mentions(v, "region 0 (seed (1, 1)) and region 2 (seed (2, 3)) both lie in face 1"))
      << v.message;
}

TEST(Validate, InvalidMaximumArea) {
  Domain d = square();
  d.regions.push_back({{1, 1}, false, "", std::nullopt, -0.5});
  const DomainReport report = validate(d);
  const Violation v = only(report, ViolationKind::kInvalidRegion);
  EXPECT_EQ(v.regions, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(mentions(v, "region 0 (seed (1, 1)) has maximum area -0.5")) << v.message;
  EXPECT_TRUE(report.subdivision);  // the number does not stop the faces
}

TEST(Validate, HoleSeedInADirectedFaceThatIsFilled) {
  Domain d = square();
  d.regions.push_back({{1, 1}, true, "", std::nullopt, std::nullopt});
  const Violation v = only(validate(d), ViolationKind::kInconsistentFace);
  EXPECT_EQ(v.face, 1u);
  EXPECT_EQ(v.regions, (std::vector<std::size_t>{0}));
  EXPECT_TRUE(mentions(v, "empty according to hole seeds 0")) << v.message;
}

TEST(Validate, IsolatedVertexInAHoleIsOnlyAWarning) {
  Domain d = square();
  add_loop(d, {{1, 1}, {1, 3}, {3, 3}, {3, 1}});  // clockwise: a hole
  const VertexId lonely = d.add_vertex({2, 2});
  const VertexId kept = d.add_vertex({0.5, 0.5});
  const DomainReport report = validate(d);
  EXPECT_TRUE(report.ok());
  const Violation v = only(report, ViolationKind::kIsolatedVertexInEmptyFace);
  EXPECT_EQ(v.severity, Severity::kWarning);
  EXPECT_EQ(v.vertices, (std::vector<VertexId>{lonely}));
  const Subdivision& s = *report.subdivision;
  EXPECT_EQ(s.faces[s.face(0, Side::kLeft)].isolated_vertices, (std::vector<VertexId>{kept}));
  EXPECT_NO_THROW(throw_if_invalid(report));
}

TEST(Validate, ReportsEveryViolationAtOnce) {
  Domain d = square();
  d.vertices[0].weight = -1;
  d.add_edge(0, 0);
  d.add_edge(3, 2, StraightShape{}, FilledSide::kBoth);
  const VertexId a = d.add_vertex({1, -1});
  const VertexId b = d.add_vertex({1, 5});
  d.add_edge(a, b, StraightShape{}, FilledSide::kBoth);
  const DomainReport report = validate(d);
  EXPECT_EQ(of_kind(report, ViolationKind::kInvalidWeight).size(), 1u);
  EXPECT_EQ(of_kind(report, ViolationKind::kSelfLoop).size(), 1u);
  EXPECT_EQ(of_kind(report, ViolationKind::kDuplicateEdge).size(), 1u);
  // Edge 6 crosses edges 0, 2 and 5 (the duplicate of 2).
  EXPECT_EQ(of_kind(report, ViolationKind::kEdgeCrossing).size(), 3u);
  EXPECT_EQ(report.error_count(), 6u) << all_messages(report);
  EXPECT_FALSE(report.subdivision);
  try {
    throw_if_invalid(report);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidDomain);
    EXPECT_EQ(e.details().size(), 6u);
    EXPECT_NE(std::string(e.what()).find("invalid domain: 6 problems found"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[self-loop] edge 4"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)compute_subdivision(d), Error);
}

TEST(Validate, ViolationKindsHaveStableNames) {
  EXPECT_STREQ(to_string(ViolationKind::kEdgeCrossing), "edge-crossing");
  EXPECT_STREQ(to_string(ViolationKind::kVertexOnEdge), "vertex-on-edge");
  EXPECT_STREQ(to_string(ViolationKind::kDanglingDirectedEdge), "dangling-directed-edge");
}

// --- faces ----------------------------------------------------------------------------------

TEST(Faces, UnspecifiedEdgesWithHoleSeedsBehaveLikeAPolyFile) {
  Domain d;
  add_loop(d, {{0, 0}, {4, 0}, {4, 4}, {0, 4}}, FilledSide::kUnspecified);
  add_loop(d, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}, FilledSide::kUnspecified);
  Subdivision both = compute_subdivision(d);
  EXPECT_EQ(both.subdomains().size(), 2u);
  d.regions.push_back({{2, 2}, true, "", std::nullopt, std::nullopt});
  d.regions.push_back({{0.5, 0.5}, false, "ring", 7, 0.25});
  const Subdivision s = compute_subdivision(d);
  ASSERT_EQ(s.faces.size(), 3u);
  const Face& ring = s.faces[s.face(0, Side::kLeft)];
  const Face& hole = s.faces[s.face(4, Side::kLeft)];
  EXPECT_TRUE(ring.filled);
  EXPECT_FALSE(hole.filled);
  EXPECT_EQ(ring.region, 1u);
  EXPECT_EQ(hole.seeds, (std::vector<std::size_t>{0}));
  EXPECT_DOUBLE_EQ(ring.area, 12.0);
  EXPECT_EQ(s.face(4, Side::kRight), ring.id);
}

TEST(Faces, Fig1ComplexDomain) {
  const Domain d =
      io::read_domain_json(testing::source_dir() / "examples/fig1_complex_domain.json");
  const DomainReport report = validate(d);
  ASSERT_TRUE(report.violations.empty()) << all_messages(report);
  const Subdivision& s = *report.subdivision;
  ASSERT_EQ(s.faces.size(), 6u);
  // Ids in the order of the smallest edge: a (left of AB), b (right of BF), the hole IJKL (right
  // of IJ), the hole MNO (right of MN), the island c (left of ST).
  const auto name_of = [&](const Face& f) { return f.region ? d.regions[*f.region].name : ""; };
  EXPECT_EQ(name_of(s.faces[1]), "a");
  EXPECT_EQ(name_of(s.faces[2]), "b");
  EXPECT_EQ(name_of(s.faces[5]), "c");
  EXPECT_EQ(s.subdomains(), (std::vector<FaceId>{1, 2, 5}));
  EXPECT_FALSE(s.faces[3].filled);
  EXPECT_FALSE(s.faces[4].filled);
  EXPECT_EQ(s.face(9, Side::kRight), 3u);   // IJ
  EXPECT_EQ(s.face(13, Side::kRight), 4u);  // MN
  // BF separates a and b; the free edge PR has b on both sides.
  EXPECT_EQ(s.edge_faces[1], (std::array<FaceId, 2>{1, 2}));
  EXPECT_EQ(s.edge_faces[16], (std::array<FaceId, 2>{2, 2}));
  EXPECT_TRUE(s.filled(16, Side::kLeft));
  // Outer loops, nesting and isolated vertices.
  EXPECT_EQ(s.faces[1].loops[0], (Loop{{0, Side::kLeft},
                                       {1, Side::kLeft},
                                       {2, Side::kLeft},
                                       {3, Side::kLeft},
                                       {4, Side::kLeft}}));
  EXPECT_EQ(s.faces[1].loops.size(), 2u);  // and the hole IJKL
  EXPECT_EQ(s.faces[2].loops.size(), 3u);  // the hole MNO and the free edge PR
  EXPECT_EQ(s.faces[3].loops.size(), 2u);  // and the island STUV
  EXPECT_EQ(s.faces[1].isolated_vertices, (std::vector<VertexId>{16}));  // Q
  EXPECT_NEAR(s.faces[1].area, 48 - 9, 1e-12);
  EXPECT_NEAR(s.faces[2].area, 48 - 4.5, 1e-12);
  EXPECT_NEAR(s.faces[3].area, 9 - 1, 1e-12);
  EXPECT_NEAR(s.faces[4].area, 4.5, 1e-12);
  EXPECT_NEAR(s.faces[5].area, 1, 1e-12);
  EXPECT_TRUE(std::isinf(s.faces[0].area));
}

TEST(Faces, CurvedDomain) {
  const Domain d = io::read_domain_json(testing::source_dir() / "examples/curved_domain.json");
  const DomainReport report = validate(d);
  ASSERT_TRUE(report.violations.empty()) << all_messages(report);
  const Subdivision& s = *report.subdivision;
  ASSERT_EQ(s.faces.size(), 3u);
  EXPECT_EQ(s.subdomains(), (std::vector<FaceId>{1}));
  // The signed area between the Bezier top and the line y = 4 (Green: the integral of x dy,
  // which vanishes along the line), by the trapezoid rule on its Bernstein form.
  const auto bezier = [](double t) {
    const double u = 1 - t;
    const double b[] = {u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t};
    return Point{b[0] * 10 + b[1] * 7 + b[2] * 3, b[0] * 4 + b[1] * 6 + b[2] * 3 + b[3] * 4};
  };
  double bump = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Point p = bezier(static_cast<double>(i) / n);
    const Point q = bezier(static_cast<double>(i + 1) / n);
    bump += 0.5 * (p.x + q.x) * (q.y - p.y);
  }
  // Rectangle, bump, half disc of radius 2, half ellipse 1.5 x 2, minus the unit hole.
  const double expected = 40 + bump + 2 * kPi + 1.5 * kPi - kPi;
  EXPECT_NEAR(s.faces[1].area, expected, 1e-8);
  EXPECT_EQ(s.faces[1].loops.size(), 2u);
  EXPECT_FALSE(s.faces[2].filled);
  EXPECT_NEAR(s.faces[2].area, kPi, 1e-13);
}

TEST(Faces, OrderAroundAVertexFollowsTangentsNotChords) {
  // At v the arc leaves 10 degrees above the segment v -> a, although its chord to b points 18.4
  // degrees below it: only the tangent order gives the face between them.
  Domain d;
  const VertexId v = d.add_vertex({0, 0});
  const VertexId a = d.add_vertex({1, 0});
  const VertexId b = d.add_vertex({3, -1});
  const double half_sweep = 10 * kPi / 180 + std::atan(1.0 / 3.0);
  d.add_edge(v, a);
  d.add_edge(a, b);
  d.add_edge(b, v, CircularArcShape{std::tan(half_sweep / 2)});
  const DomainReport report = validate(d);
  ASSERT_TRUE(report.violations.empty()) << all_messages(report);
  const Subdivision& s = *report.subdivision;
  ASSERT_EQ(s.faces.size(), 2u);
  const double radius = std::sqrt(10.0) / (2 * std::sin(half_sweep));
  const double sweep = 2 * half_sweep;
  const double circular_segment = radius * radius / 2 * (sweep - std::sin(sweep));
  EXPECT_NEAR(s.faces[1].area, circular_segment - 0.5, 1e-13);
  EXPECT_EQ(s.faces[1].loops[0], (Loop{{0, Side::kLeft}, {1, Side::kLeft}, {2, Side::kLeft}}));
}

TEST(Faces, SliverTriangleAnUlpWideIsBoundedOnTheSideItsCornersTurnTo) {
  // Two vertices an ulp apart and a third far off: the triangle's area is far below the
  // rounding of the area integrals taken from the far vertex, so only exact orientation tells
  // inside from outside.
  const double x = std::ldexp(1.0, -19);
  for (const bool counter_clockwise : {true, false}) {
    Domain d;
    const VertexId far = d.add_vertex({-4 * x, -4 * x});
    const VertexId near = d.add_vertex({x, 0});
    const VertexId next = d.add_vertex({std::nextafter(x, 1.0), 0});
    if (counter_clockwise) {
      d.add_edge(near, far, StraightShape{}, FilledSide::kUnspecified);
      d.add_edge(far, next, StraightShape{}, FilledSide::kUnspecified);
      d.add_edge(next, near, StraightShape{}, FilledSide::kUnspecified);
    } else {
      d.add_edge(near, next, StraightShape{}, FilledSide::kUnspecified);
      d.add_edge(next, far, StraightShape{}, FilledSide::kUnspecified);
      d.add_edge(far, near, StraightShape{}, FilledSide::kUnspecified);
    }
    const DomainReport report = validate(d);
    ASSERT_TRUE(report.violations.empty()) << all_messages(report);
    const Subdivision& s = *report.subdivision;
    ASSERT_EQ(s.faces.size(), 2u);
    EXPECT_FALSE(s.faces[0].bounded);
    EXPECT_TRUE(s.faces[1].bounded);
    const Side inside = counter_clockwise ? Side::kLeft : Side::kRight;
    const Side outside = counter_clockwise ? Side::kRight : Side::kLeft;
    for (EdgeId e = 0; e < 3; ++e) {
      EXPECT_EQ(s.face(e, inside), 1u) << "edge " << e << (counter_clockwise ? " ccw" : " cw");
      EXPECT_EQ(s.face(e, outside), 0u) << "edge " << e << (counter_clockwise ? " ccw" : " cw");
    }
  }
}

// --- the shared corpus ----------------------------------------------------------------------

Domain domain_of(const io::PolyFile& poly) {
  Domain d;
  for (const Point p : poly.nodes.points) d.add_vertex(p);
  for (const auto& segment : poly.segments) {
    const EdgeId e = d.add_edge(segment.a, segment.b, StraightShape{}, FilledSide::kUnspecified);
    if (poly.has_segment_markers) d.edges[e].marker = segment.marker;
  }
  for (const Point hole : poly.holes) d.regions.push_back({hole, true, "", std::nullopt, {}});
  for (const auto& region : poly.regions) {
    Region r{region.point, false, "", std::nullopt, std::nullopt};
    if (region.attribute == std::round(region.attribute)) {
      r.attribute = static_cast<int>(region.attribute);
    }
    if (region.has_max_area) r.max_area = region.max_area;
    d.regions.push_back(r);
  }
  return d;
}

TEST(Corpus, EveryDomainButTheSelfIntersectingOutlineIsValid) {
  const auto shared = testing::shared_dir();
  if (!shared) GTEST_SKIP() << "the shared corpus is not available";
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(*shared / "corpus")) {
    if (entry.path().extension() != ".poly") continue;
    ++files;
    const Domain d = domain_of(io::read_poly(entry.path()));
    const DomainReport report = validate(d);
    const std::string name = entry.path().stem().string();
    if (name == "issm_greenland") {
      // Segments 705 and 707 of the file (numbered from 1) cross.
      const Violation v = only(report, ViolationKind::kEdgeCrossing);
      EXPECT_EQ(v.edges, (std::vector<EdgeId>{704, 706}));
      EXPECT_EQ(report.error_count(), 1u) << all_messages(report);
      continue;
    }
    EXPECT_TRUE(report.ok()) << name << ":\n" << all_messages(report);
    ASSERT_TRUE(report.subdivision) << name;
    for (std::size_t r = 0; r < d.regions.size(); ++r) {
      const bool placed = std::any_of(
          report.subdivision->faces.begin(), report.subdivision->faces.end(), [r](const Face& f) {
            return std::find(f.seeds.begin(), f.seeds.end(), r) != f.seeds.end();
          });
      EXPECT_TRUE(placed) << name << ": region " << r;
    }
  }
  EXPECT_GE(files, 29u);
}

TEST(Corpus, ManyHolesIsFast) {
  const auto shared = testing::shared_dir();
  if (!shared) GTEST_SKIP() << "the shared corpus is not available";
  const Domain d = domain_of(io::read_poly(*shared / "corpus/gmsh_many_holes.poly"));
  ASSERT_EQ(d.edges.size(), 19795u);
  const double start = testing::thread_cpu_seconds();
  const DomainReport report = validate(d);
  const double seconds = testing::thread_cpu_seconds() - start;
  ASSERT_TRUE(report.ok()) << all_messages(report);
  const Subdivision& s = *report.subdivision;
  std::size_t empty_bounded = 0;
  for (const Face& f : s.faces) empty_bounded += f.bounded && !f.filled ? 1 : 0;
  EXPECT_EQ(empty_bounded, 1521u);
  EXPECT_EQ(s.subdomains().size(), 1u);
  EXPECT_EQ(s.faces[s.subdomains().front()].loops.size(), 1522u);
  EXPECT_LT(seconds, 5.0);
}

}  // namespace
}  // namespace planemesh
