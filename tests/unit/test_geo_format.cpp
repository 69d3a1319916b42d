// The Gmsh .geo reader: every statement kind and its mapping onto the domain (vertices and
// weights, curve shapes, loop orientation with the surface on the left, shared curves as kBoth,
// seeds, physical groups), the expression language and control flow, transformations, ignored
// and refused statements with their positions, round trips through the JSON format, and the
// Gmsh files of the shared corpus.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "planemesh/error.hpp"
#include "planemesh/io/domain_json.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "support/test_support.hpp"

namespace planemesh::io {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

GeoDomain geo(const std::string& text) {
  return parse_geo(text, "t.geo");
}

// The message of the Error(kParse) the script must raise.
std::string geo_error(const std::string& text, ErrorCode code = ErrorCode::kParse) {
  try {
    geo(text);
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), code) << error.what();
    return error.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

// The value of an expression, through a point's x coordinate.
double value_of(const std::string& prelude, const std::string& expression) {
  const GeoDomain result = geo(prelude + "\nPoint(1) = {" + expression +
                               ", 0, 0};\nPoint(2) = {1e9, 1, 0};\nLine(1) = {1, 2};\n");
  return result.domain.vertices[0].position.x;
}

bool has_diagnostic(const GeoDomain& result, const std::string& text) {
  for (const Diagnostic& diagnostic : result.diagnostics) {
    if (diagnostic.message.find(text) != std::string::npos) return true;
  }
  return false;
}

double filled_area(const Domain& domain) {
  const DomainReport report = validate(domain);
  EXPECT_TRUE(report.ok()) << (report.violations.empty() ? "" : report.violations[0].message);
  if (!report.subdivision) return std::nan("");
  double area = 0.0;
  for (const FaceId face : report.subdivision->subdomains()) {
    area += report.subdivision->faces[face].area;
  }
  return area;
}

// The face a region's seed names.
const Face& seeded_face(const Subdivision& subdivision, std::size_t region) {
  for (const Face& face : subdivision.faces) {
    if (face.region == region) return face;
  }
  ADD_FAILURE() << "region " << region << " names no face";
  return subdivision.faces.front();
}

const std::string kSquare =
    "Point(1) = {0, 0, 0, 0.5};\n"
    "Point(2) = {2, 0, 0, 0.5};\n"
    "Point(3) = {2, 2, 0, 0.25};\n"
    "Point(4) = {0, 2, 0};\n"
    "Line(1) = {1, 2};\nLine(2) = {2, 3};\nLine(3) = {3, 4};\nLine(4) = {4, 1};\n";

// -- Points, lines, loops and surfaces -----------------------------------------------------------

TEST(GeoStatements, SquareSurface) {
  const GeoDomain result =
      geo(kSquare + "Curve Loop(5) = {1, 2, 3, 4};\nPlane Surface(6) = {5};\n");
  const Domain& d = result.domain;
  ASSERT_EQ(d.vertices.size(), 4u);
  EXPECT_EQ(result.vertex_tags, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(d.vertices[1].position, (Point{2, 0}));
  EXPECT_EQ(d.vertices[0].weight, 2.0) << "w = 1/lc";
  EXPECT_EQ(d.vertices[2].weight, 4.0);
  EXPECT_EQ(d.vertices[3].weight, 2.0) << "no lc: the coarsest size given";
  EXPECT_TRUE(
      has_diagnostic(result, "vertices without a size lc (1) take the coarsest size given, 0.5"));
  ASSERT_EQ(d.edges.size(), 4u);
  EXPECT_EQ(result.edge_tags, (std::vector<int>{1, 2, 3, 4}));
  for (EdgeId e = 0; e < 4; ++e) {
    EXPECT_EQ(d.edges[e].first, e);
    EXPECT_EQ(d.edges[e].second, (e + 1) % 4);
    EXPECT_EQ(d.edges[e].filled, FilledSide::kLeft);
    EXPECT_EQ(d.edges[e].marker, static_cast<int>(e + 1)) << "no physical group: the curve tag";
    EXPECT_FALSE(result.edge_reversed[e]);
  }
  ASSERT_EQ(d.regions.size(), 1u);
  EXPECT_EQ(d.regions[0].attribute, 6) << "no physical group: the surface tag";
  EXPECT_EQ(result.region_surface_tags, (std::vector<int>{6}));
  const Point seed = d.regions[0].seed;
  EXPECT_GT(seed.x, 0.0);
  EXPECT_LT(seed.x, 2.0);
  EXPECT_GT(seed.y, 0.0);
  EXPECT_LT(seed.y, 2.0);
  EXPECT_DOUBLE_EQ(filled_area(d), 4.0);
}

TEST(GeoStatements, LineLoopOldSyntaxAndNoSizesAtAll) {
  const GeoDomain result =
      geo("Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {0, 1, 0};\n"
          "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};\n"
          "Line Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};\n");
  for (const DomainVertex& vertex : result.domain.vertices) EXPECT_EQ(vertex.weight, 1.0);
  EXPECT_FALSE(has_diagnostic(result, "without a size"));
  EXPECT_DOUBLE_EQ(filled_area(result.domain), 0.5);
}

TEST(GeoOrientation, ClockwiseOuterLoopIsTurnedSoTheSurfaceIsOnTheLeft) {
  const GeoDomain result =
      geo(kSquare + "Curve Loop(1) = {-4, -3, -2, -1};\nPlane Surface(1) = {1};\n");
  const Domain& d = result.domain;
  for (EdgeId e = 0; e < 4; ++e) {
    // The curves run counter-clockwise already, so no edge is turned.
    EXPECT_FALSE(result.edge_reversed[e]);
    EXPECT_EQ(d.edges[e].filled, FilledSide::kLeft);
  }
  EXPECT_DOUBLE_EQ(filled_area(d), 4.0);

  // Now the curves themselves run clockwise: each edge is turned round.
  const GeoDomain turned = geo(
      "Point(1) = {0, 0, 0}; Point(2) = {0, 2, 0}; Point(3) = {2, 2, 0}; Point(4) = {2, 0, 0};\n"
      "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
      "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n");
  for (EdgeId e = 0; e < 4; ++e) {
    EXPECT_TRUE(turned.edge_reversed[e]);
    EXPECT_EQ(turned.domain.edges[e].first, (e + 1) % 4) << "runs from the curve's end";
    EXPECT_EQ(turned.domain.edges[e].second, e);
  }
  EXPECT_DOUBLE_EQ(filled_area(turned.domain), 4.0);
}

TEST(GeoOrientation, CurvedEdgesTurnedRoundKeepTheirShape) {
  // One outline of a segment, an elliptic arc, an arc, a Catmull-Rom spline and a B-spline,
  // with its curves drawn counter-clockwise round it and then clockwise.
  const std::string points =
      "Point(1) = {0, 0, 0}; Point(2) = {4, 0, 0}; Point(3) = {3, 1.5, 0};\n"
      "Point(4) = {2, 2.5, 0}; Point(5) = {0, 2.5, 0}; Point(6) = {2, 1.5, 0};\n"
      "Point(9) = {1, 3, 0}; Point(10) = {0.5, 1.25, 0}; Point(12) = {2, 0, 0};\n"
      "Point(13) = {3, 0, 0};\n";
  const GeoDomain ccw =
      geo(points +
          "Line(1) = {1, 2}; Ellipse(2) = {2, 12, 13, 3}; Circle(3) = {3, 6, 4};\n"
          "Spline(4) = {4, 9, 5}; BSpline(5) = {5, 10, 1};\n"
          "Curve Loop(1) = {1, 2, 3, 4, 5}; Plane Surface(1) = {1};\n");
  const GeoDomain cw = geo(points +
                           "Line(1) = {2, 1}; Ellipse(2) = {3, 12, 13, 2}; Circle(3) = {4, 6, 3};\n"
                           "Spline(4) = {5, 9, 4}; BSpline(5) = {1, 10, 5};\n"
                           "Curve Loop(1) = {5, 4, 3, 2, 1}; Plane Surface(1) = {1};\n");
  EXPECT_EQ(ccw.edge_reversed, std::vector<bool>(5, false));
  EXPECT_EQ(cw.edge_reversed, std::vector<bool>(5, true));
  ASSERT_EQ(cw.vertex_tags, ccw.vertex_tags);
  for (EdgeId e = 0; e < 5; ++e) {
    SCOPED_TRACE(e);
    EXPECT_EQ(cw.domain.edges[e].first, ccw.domain.edges[e].first);
    EXPECT_EQ(cw.domain.edges[e].second, ccw.domain.edges[e].second);
    EXPECT_EQ(cw.domain.edges[e].shape.index(), ccw.domain.edges[e].shape.index());
    const Curve turned = cw.domain.curve(e);
    const Curve straight = ccw.domain.curve(e);
    for (const double s : {0.1, 0.5, 0.8}) {
      EXPECT_NEAR(turned.point(s).x, straight.point(s).x, 1e-12);
      EXPECT_NEAR(turned.point(s).y, straight.point(s).y, 1e-12);
    }
  }
  const double area = filled_area(ccw.domain);
  EXPECT_GT(area, 7.0);
  EXPECT_NEAR(filled_area(cw.domain), area, 1e-12);
}

TEST(GeoOrientation, HoleLoopsRunClockwiseWhicheverWayTheyAreGiven) {
  const std::string plate =
      kSquare +
      "Point(5) = {0.5, 0.5, 0}; Point(6) = {1.5, 0.5, 0}; Point(7) = {1.5, 1.5, 0};\n"
      "Point(8) = {0.5, 1.5, 0};\n"
      "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};\n"
      "Curve Loop(1) = {1, 2, 3, 4};\n";
  for (const std::string hole : {"{5, 6, 7, 8}", "{-8, -7, -6, -5}"}) {
    SCOPED_TRACE(hole);
    const GeoDomain result =
        geo(plate + "Curve Loop(2) = " + hole + ";\nPlane Surface(1) = {1, 2};\n");
    const Domain& d = result.domain;
    for (EdgeId e = 4; e < 8; ++e) {
      EXPECT_TRUE(result.edge_reversed[e]) << "the hole's curves run counter-clockwise";
      EXPECT_EQ(d.edges[e].filled, FilledSide::kLeft);
    }
    // Edge of curve 5 now runs from point 6 to point 5: the plate (below y = 0.5) on its left.
    EXPECT_EQ(result.vertex_tags[d.edges[4].first], 6);
    EXPECT_DOUBLE_EQ(filled_area(d), 3.0);
    const DomainReport report = validate(d);
    const Face& face = seeded_face(*report.subdivision, 0);
    EXPECT_TRUE(face.filled);
    EXPECT_DOUBLE_EQ(face.area, 3.0) << "the seed is in the plate, not in the hole";
  }
}

TEST(GeoOrientation, CurveSharedByTwoSurfacesIsBidirectional) {
  const GeoDomain result =
      read_geo(testing::source_dir() / "tests" / "data" / "geo_two_materials.geo");
  const Domain& d = result.domain;
  // Curve 2 lies between the two squares; curve 8 is embedded in the left one.
  for (EdgeId e = 0; e < d.edges.size(); ++e) {
    const int tag = result.edge_tags[e];
    SCOPED_TRACE(tag);
    EXPECT_EQ(d.edges[e].filled, tag == 2 || tag == 8 ? FilledSide::kBoth : FilledSide::kLeft);
  }
  // The right square's curves 5, 6, 7 run clockwise round it, so they are turned round.
  EXPECT_EQ(result.edge_reversed,
            (std::vector<bool>{false, false, false, false, true, true, true, false}));
  ASSERT_EQ(d.regions.size(), 2u);
  EXPECT_EQ(d.regions[0].name, "left");
  EXPECT_EQ(d.regions[0].attribute, 1) << "Physical Surface(\"left\") gets tag 1";
  EXPECT_EQ(d.regions[1].name, "right");
  EXPECT_EQ(d.regions[1].attribute, 2);
  // Point 7 is embedded, points 8 and 9 end the embedded curve: all are vertices.
  EXPECT_EQ(result.vertex_tags, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(d.vertices[6].weight, 10.0);
  const DomainReport report = validate(d);
  ASSERT_TRUE(report.ok()) << report.violations.front().message;
  ASSERT_EQ(report.subdivision->subdomains().size(), 2u);
  const Face& left = seeded_face(*report.subdivision, 0);
  const Face& right = seeded_face(*report.subdivision, 1);
  EXPECT_NE(left.id, right.id);
  EXPECT_DOUBLE_EQ(left.area, 1.0);
  EXPECT_DOUBLE_EQ(right.area, 1.0);
  EXPECT_EQ(left.isolated_vertices, (std::vector<VertexId>{6}));
}

TEST(GeoOrientation, SeedsStayOffEmbeddedPoints) {
  // (1, 0.9375) is where the seed of this square would go without the embedded point there.
  const GeoDomain plain = geo(kSquare + "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n");
  EXPECT_EQ(plain.domain.regions[0].seed, (Point{1, 0.9375}));
  const GeoDomain result = geo(kSquare +
                               "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                               "Point(5) = {1, 0.9375, 0}; Point{5} In Surface{1};\n");
  EXPECT_NE(result.domain.regions[0].seed, (Point{1, 0.9375}));
  const DomainReport report = validate(result.domain);
  ASSERT_TRUE(report.ok()) << report.violations.front().message;
  EXPECT_EQ(seeded_face(*report.subdivision, 0).isolated_vertices, (std::vector<VertexId>{4}));
}

TEST(GeoOrientation, SurfaceInTheHoleOfAnother) {
  // As in Gmsh's tutorial t4: the inner loop is the hole of the outer surface and the boundary
  // of the inner one.
  const GeoDomain result =
      geo(kSquare +
          "Point(5) = {0.5, 0.5, 0}; Point(6) = {1.5, 0.5, 0}; Point(7) = {1, 1.5, 0};\n"
          "Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 5};\n"
          "Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7};\n"
          "Plane Surface(1) = {2};\nPlane Surface(2) = {1, 2};\n");
  const Domain& d = result.domain;
  for (EdgeId e = 4; e < 7; ++e) EXPECT_EQ(d.edges[e].filled, FilledSide::kBoth);
  EXPECT_DOUBLE_EQ(filled_area(d), 4.0);
  const DomainReport report = validate(d);
  EXPECT_DOUBLE_EQ(seeded_face(*report.subdivision, 0).area, 0.5) << "surface 1, the triangle";
  EXPECT_DOUBLE_EQ(seeded_face(*report.subdivision, 1).area, 3.5) << "surface 2 around it";
}

TEST(GeoOrientation, SlitUsedBothWaysByOneLoop) {
  const GeoDomain result = geo(kSquare +
                               "Point(5) = {1, 1, 0};\nLine(5) = {1, 5};\n"
                               "Curve Loop(1) = {5, -5, 1, 2, 3, 4};\nPlane Surface(1) = {1};\n");
  EXPECT_EQ(result.domain.edges[4].filled, FilledSide::kBoth);
  EXPECT_DOUBLE_EQ(filled_area(result.domain), 4.0);
}

TEST(GeoStatements, LoopOutOfOrderIsChainedWithAWarning) {
  const GeoDomain result =
      geo(kSquare + "Line Loop(9) = {1, 3, -2, 4};\nPlane Surface(1) = {9};\n");
  EXPECT_TRUE(has_diagnostic(result,
                             "t.geo:9:1: curve loop 9 lists its curves out of order; "
                             "chained as {1, 2, 3, 4}"));
  EXPECT_DOUBLE_EQ(filled_area(result.domain), 4.0);
}

TEST(GeoStatements, FreeCurvesAreUnspecifiedEdges) {
  const GeoDomain result = geo(kSquare);
  for (const DomainEdge& edge : result.domain.edges) {
    EXPECT_EQ(edge.filled, FilledSide::kUnspecified);
  }
  EXPECT_TRUE(has_diagnostic(result, "curves 1, 2, 3, 4 bound no surface"));
  EXPECT_TRUE(result.domain.regions.empty());
}

TEST(GeoStatements, OnlyCurveEndsAndEmbeddedPointsAreVertices) {
  const GeoDomain result =
      geo("Point(1) = {1, 0, 0}; Point(2) = {0, 0, 0}; Point(3) = {0, 1, 0};\n"
          "Point(4) = {-1, 0.5, 0}; Point(5) = {-1, -1, 0};\n"
          "Point(9) = {5, 5, 0};\n"
          "Circle(1) = {1, 2, 3};\nSpline(2) = {3, 4, 5, 1};\n"
          "Curve Loop(1) = {1, 2};\nPlane Surface(1) = {1};\n");
  // The centre 2 and the spline's inner points 4 and 5 are not vertices; 9 is used by nothing.
  EXPECT_EQ(result.vertex_tags, (std::vector<int>{1, 3}));
  EXPECT_TRUE(has_diagnostic(result, "1 point(s) belong to no curve"));
  EXPECT_TRUE(validate(result.domain).ok());
}

// -- Curve shapes --------------------------------------------------------------------------------

TEST(GeoShapes, CircleArcsBecomeBulges) {
  const std::string points =
      "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {0, 1, 0}; Point(4) = {-1, 0, 0};\n"
      "Point(5) = {0.6, -0.8, 0};\n";
  const GeoDomain result =
      geo(points +
          "Circle(1) = {2, 1, 3};\nCircle(2) = {3, 1, 2};\nCircle(3) = {2, 1, 4};\n"
          "Circle(4) = {2, 1, 5};\n");
  const auto bulge = [&](EdgeId e) {
    return std::get<CircularArcShape>(result.domain.edges[e].shape).bulge;
  };
  EXPECT_DOUBLE_EQ(bulge(0), std::tan(kPi / 8)) << "a quarter turn counter-clockwise";
  EXPECT_DOUBLE_EQ(bulge(1), -std::tan(kPi / 8)) << "the same arc the other way";
  EXPECT_DOUBLE_EQ(bulge(2), 1.0) << "a half turn runs counter-clockwise";
  EXPECT_LT(bulge(3), 0.0) << "the short way round is clockwise";
  const Curve arc = result.domain.curve(0);
  EXPECT_NEAR(arc.point(0.5).x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(arc.point(0.5).y, std::sqrt(0.5), 1e-15);
  EXPECT_FALSE(has_diagnostic(result, "different distances"));
}

TEST(GeoShapes, CircleEndOffTheCircle) {
  const std::string points =
      "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {0, 1.01, 0};\n";
  const GeoDomain result = geo(points + "Circle(7) = {2, 1, 3};\n");
  EXPECT_TRUE(has_diagnostic(result, "the end points of Circle 7 are at different distances"));
  EXPECT_EQ(result.domain.curve(0).end(), (Point{0, 1.01}));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {0, 1.2, 0};\n"
                        "Circle(7) = {2, 1, 3};\n"),
              HasSubstr("t.geo:2:1: Circle(7): the end points are not on one circle about the "
                        "centre (radii 1 and 1.2)"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 0, 0};\n"
                        "Circle(7) = {2, 1, 3};\n"),
              HasSubstr("both end points lie in one direction from the centre"));
}

TEST(GeoShapes, EllipseThroughBothEndsWithTheGivenAxis) {
  const GeoDomain result = geo(
      "Point(1) = {0, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {5, 0, 0}; Point(4) = {0, 1, 0};\n"
      "Ellipse(1) = {2, 1, 3, 4};\nEllipse(2) = {4, 1, 3, 2};\n");
  const auto& quarter = std::get<EllipticArcShape>(result.domain.edges[0].shape);
  EXPECT_EQ(quarter.center, (Point{0, 0}));
  EXPECT_DOUBLE_EQ(quarter.semi_axis_a, 2.0);
  EXPECT_DOUBLE_EQ(quarter.semi_axis_b, 1.0);
  EXPECT_DOUBLE_EQ(quarter.rotation, 0.0);
  EXPECT_DOUBLE_EQ(quarter.start_angle, 0.0);
  EXPECT_DOUBLE_EQ(quarter.end_angle, kPi / 2);
  const auto& back = std::get<EllipticArcShape>(result.domain.edges[1].shape);
  EXPECT_DOUBLE_EQ(back.start_angle, kPi / 2);
  EXPECT_DOUBLE_EQ(back.end_angle, 0.0) << "clockwise, the short way";

  // A tilted ellipse, a = 2 along (1, 1)/sqrt 2, b = 1: both end points lie on it.
  const double c = std::sqrt(0.5);
  const GeoDomain tilted =
      geo("c = Sqrt(0.5);\n"
          "Point(1) = {1, 1, 0}; Point(2) = {1 + 2 * c, 1 + 2 * c, 0}; Point(3) = {2, 2, 0};\n"
          "Point(4) = {1 - 2 * c, 1 - 0.4 * c, 0};\n"
          "Ellipse(1) = {2, 1, 3, 4};\n");
  const auto& shape = std::get<EllipticArcShape>(tilted.domain.edges[0].shape);
  EXPECT_NEAR(shape.rotation, kPi / 4, 1e-15);
  EXPECT_NEAR(shape.semi_axis_a, 2.0, 1e-14);
  EXPECT_NEAR(shape.semi_axis_b, 1.0, 1e-14);
  EXPECT_NEAR(shape.start_angle, 0.0, 1e-15);
  EXPECT_NEAR(shape.end_angle, std::acos(-0.6), 1e-14) << "counter-clockwise, the short way";
  const Point middle = tilted.domain.curve(0).point(0.5);
  const double t = std::acos(-0.6) / 2;
  EXPECT_NEAR(middle.x, 1 + c * (2 * std::cos(t) - std::sin(t)), 1e-14);
  EXPECT_NEAR(middle.y, 1 + c * (2 * std::cos(t) + std::sin(t)), 1e-14);
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0};\n"
                        "Point(4) = {0, 1, 0};\nEllipse(1) = {2, 1, 3, 4};\n"),
              HasSubstr("t.geo:3:1: Ellipse(1): no ellipse with that centre and axis passes "
                        "through both end points"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {0, 1, 0};\n"
                        "Ellipse(1) = {2, 1, 3};\n"),
              HasSubstr("Ellipse(1) needs {start, centre, point on the major axis, end}, got 3"));
}

TEST(GeoShapes, BSplineIsClampedUniform) {
  const GeoDomain result = geo(
      "Point(1) = {0, 0, 0}; Point(2) = {1, 2, 0}; Point(3) = {2, -1, 0}; Point(4) = {3, 1, 0};\n"
      "Point(5) = {4, 0, 0};\n"
      "BSpline(1) = {1, 2, 3, 4, 5};\nBSpline(2) = {5, 3, 1};\n");
  const auto& cubic = std::get<BSplineShape>(result.domain.edges[0].shape);
  EXPECT_EQ(cubic.degree, 3);
  EXPECT_EQ(cubic.control_points.size(), 5u);
  EXPECT_EQ(cubic.control_points[1], (Point{1, 2}));
  EXPECT_EQ(cubic.knots, clamped_uniform_knots(3, 5));
  EXPECT_EQ(cubic.t_start, 0.0);
  EXPECT_EQ(cubic.t_end, 2.0);
  const auto& quadratic = std::get<BSplineShape>(result.domain.edges[1].shape);
  EXPECT_EQ(quadratic.degree, 2) << "three control points: a quadratic Bezier, as in Gmsh";
  const Curve curve = result.domain.curve(1);
  EXPECT_NEAR(curve.point(0.5).x, 2.0, 1e-15);  // (P0 + 2 P1 + P2) / 4
  EXPECT_NEAR(curve.point(0.5).y, -0.5, 1e-15);
  EXPECT_EQ(result.vertex_tags, (std::vector<int>{1, 5}));
}

TEST(GeoShapes, SplineInterpolatesItsPointsAsCatmullRom) {
  const std::vector<Point> p = {{0, 0}, {1, 1}, {2, 0.5}, {3, 2}, {4, 0}};
  const GeoDomain result = geo(
      "Point(1) = {0, 0, 0}; Point(2) = {1, 1, 0}; Point(3) = {2, 0.5, 0}; Point(4) = {3, 2, 0};\n"
      "Point(5) = {4, 0, 0};\nSpline(1) = {1, 2, 3, 4, 5};\nSpline(2) = {1, 5};\n");
  const auto& shape = std::get<BSplineShape>(result.domain.edges[0].shape);
  EXPECT_EQ(shape.degree, 3);
  EXPECT_EQ(shape.control_points.size(), 13u) << "four cubic pieces";
  EXPECT_EQ(shape.t_end, 4.0);
  const Curve curve = result.domain.curve(0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point q = curve.point(static_cast<double>(i) / 4.0);
    EXPECT_NEAR(q.x, p[i].x, 1e-14);
    EXPECT_NEAR(q.y, p[i].y, 1e-14);
  }
  // Uniform Catmull-Rom on the second piece at t = 0.5: (-P0 + 9 P1 + 9 P2 - P3) / 16.
  const Point mid = curve.point(1.5 / 4.0);
  EXPECT_NEAR(mid.x, (-p[0].x + 9 * p[1].x + 9 * p[2].x - p[3].x) / 16, 1e-14);
  EXPECT_NEAR(mid.y, (-p[0].y + 9 * p[1].y + 9 * p[2].y - p[3].y) / 16, 1e-14);
  // The end pieces use reflected points: the first piece's tangent at P0 is P1 - P0.
  const Point start_tangent = curve.derivative(0.0);
  EXPECT_NEAR(start_tangent.y / start_tangent.x, 1.0, 1e-12);
  EXPECT_TRUE(std::holds_alternative<StraightShape>(result.domain.edges[1].shape))
      << "a two-point Catmull-Rom spline is the segment";
}

// -- Expressions, variables and control flow ----------------------------------------------------

TEST(GeoExpressions, ArithmeticPrecedenceAndFunctions) {
  EXPECT_EQ(value_of("", "1 + 2 * 3"), 7.0);
  EXPECT_EQ(value_of("", "(1 + 2) * 3"), 9.0);
  EXPECT_EQ(value_of("", "2 ^ 3 ^ 2"), 512.0) << "right-associative";
  EXPECT_EQ(value_of("", "-2 ^ 2"), -4.0) << "^ binds tighter than unary minus";
  EXPECT_EQ(value_of("", "2 ^ -1"), 0.5);
  EXPECT_EQ(value_of("", "7 % 4 - 8 / 2"), -1.0);
  EXPECT_EQ(value_of("", "1.e-3 * 1e3 + .5 + 2.5E+1"), 26.5);
  EXPECT_DOUBLE_EQ(value_of("", "Pi / 2 - Atan2(1, 0)"), 0.0);
  EXPECT_DOUBLE_EQ(value_of("", "Sqrt(16) + Sin(Pi / 2) + Cos(0) + Hypot(3, 4) + Fabs(-1)"), 12.0);
  EXPECT_EQ(value_of("", "Floor(2.7) + Ceil(0.2) + Round(1.5) + Min(3, 4) + Max(3, 4)"), 12.0);
  EXPECT_EQ(value_of("", "(1 < 2) + (2 <= 2) + (3 > 4) + (1 == 1) + (1 != 1) + !0"), 4.0);
  EXPECT_EQ(value_of("", "(1 && 0) + (1 || 0) * 10"), 10.0);
  EXPECT_EQ(value_of("", "2 > 1 ? 5 : 6"), 5.0);
}

TEST(GeoExpressions, VariablesAndCompoundAssignments) {
  EXPECT_EQ(value_of("lc = 0.1; a = 2; a += 3; a *= 2; a -= 1; a /= 3; a++; a--; a++;", "a"), 4.0);
  EXPECT_EQ(value_of("cm = 1e-02; e1 = 4.5 * cm;", "e1 / cm"), 4.5);
}

TEST(GeoExpressions, NewTagCounters) {
  const GeoDomain result = geo(
      "p = newp; Point(p) = {0, 0, 0}; q = newp; Point(q) = {1, 0, 0}; Point(newp) = {1, 1, 0};\n"
      "l = newl; Line(l) = {p, q}; Line(newl) = {q, 3}; Line(newc) = {3, p};\n"
      "ll = newll; Curve Loop(ll) = {1, 2, 3}; s = news; Plane Surface(s) = {ll};\n"
      "r = newreg; Point(10) = {r, 5, 0}; Point(11) = {r, 6, 0}; Line(20) = {10, 11};\n");
  EXPECT_EQ(result.vertex_tags, (std::vector<int>{1, 2, 3, 10, 11}));
  EXPECT_EQ(result.edge_tags, (std::vector<int>{1, 2, 3, 20}));
  EXPECT_EQ(result.region_surface_tags, (std::vector<int>{1}));
  EXPECT_EQ(result.domain.vertices[3].position.x, 4.0) << "newreg: after curves, loops, surfaces";
}

TEST(GeoControlFlow, ForLoopsAndRanges) {
  const GeoDomain result =
      geo("n = 0;\n"
          "For i In {1:4}\n  Point(i) = {Cos(i * Pi / 2), Sin(i * Pi / 2), 0};\n  n += 1;\nEndFor\n"
          "For i In {1:4}\n  Line(i) = {i, i % 4 + 1};\nEndFor\n"
          "For (1:3)\n  n += 10;\nEndFor\n"
          "For j In {5:1:-2}\n  n += 100;\nEndFor\n"
          "For k In {}\n  Point(1) = {9, 9, 9};\nEndFor\n"
          "For k In {1:0}\n  n += 1000;\nEndFor\n"
          "Curve Loop(1) = {1 ... 4}; Plane Surface(1) = {1};\n"
          "Point(100) = {n, 5, 0}; Point(101) = {n, 6, 0}; Line(100) = {100, 101};\n");
  EXPECT_EQ(result.domain.vertices.size(), 6u);
  EXPECT_DOUBLE_EQ(filled_area(result.domain), 2.0);
  // 4 + 3 * 10 + 3 * 100 + 2 * 1000 ({1:0} counts down: 1, 0).
  EXPECT_EQ(result.domain.vertices[4].position.x, 2334.0);
}

TEST(GeoControlFlow, NestedLoopsWithConditions) {
  const GeoDomain result =
      geo("count = 0;\n"
          "For i In {1:5}\n  For j In {1:5}\n    If (i == j)\n      count += 1;\n"
          "    ElseIf (i < j)\n      count += 100;\n    Else\n      count += 10000;\n    EndIf\n"
          "  EndFor\nEndFor\n"
          "If (0)\n  Undefined(1) = {what ever};\nEndIf\n"
          "If (0)\n  count += 0.5;\nElse\n  If (1)\n    count += 0.25;\n  EndIf\nEndIf\n"
          "Point(1) = {count, 0, 0}; Point(2) = {count, 1, 0}; Line(1) = {1, 2};\n");
  EXPECT_EQ(result.domain.vertices[0].position.x, 5 + 10 * 100 + 10 * 10000 + 0.25);
}

TEST(GeoControlFlow, FunctionsAndCalls) {
  // The hole maker of Gmsh's many_holes benchmark, in small.
  const GeoDomain result =
      geo("Function Square\n"
          "  p1 = newp; Point(p1) = {x, y, 0};\n  p2 = newp; Point(p2) = {x + s, y, 0};\n"
          "  p3 = newp; Point(p3) = {x + s, y + s, 0};\n  p4 = newp; Point(p4) = {x, y + s, 0};\n"
          "  l1 = newl; Line(l1) = {p1, p2}; l2 = newl; Line(l2) = {p2, p3};\n"
          "  l3 = newl; Line(l3) = {p3, p4}; l4 = newl; Line(l4) = {p4, p1};\n"
          "  K += 1; Curve Loop(K) = {l1, l2, l3, l4};\n"
          "Return\n"
          "K = 0;\n"
          "x = 0; y = 0; s = 10; Call Square;\n"
          "For i In {0:1}\n  x = 2 + 5 * i; y = 4; s = 2; Call Square;\nEndFor\n"
          "Plane Surface(1) = {1, 2:K};\n");
  EXPECT_EQ(result.domain.vertices.size(), 12u);
  EXPECT_DOUBLE_EQ(filled_area(result.domain), 100.0 - 2 * 4.0);
}

// -- Transformations -----------------------------------------------------------------------------

TEST(GeoTransforms, TranslateRotateDilateAndDuplicata) {
  const GeoDomain result = geo(kSquare +
                               "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                               "Translate {10, 0, 0} { Surface{1}; }\n"
                               "Point(5) = {1, 0, 0}; Point(6) = {2, 0, 0}; Line(5) = {5, 6};\n"
                               "Rotate { {0, 0, 1}, {0, 0, 0}, Pi / 2 } { Line{5}; }\n"
                               "Point(7) = {1, 1, 0}; Point(8) = {2, 1, 0}; Line(6) = {7, 8};\n"
                               "Dilate { {0, 1, 0}, 3 } { Curve{6}; }\n"
                               "Translate {0, -5, 0} { Duplicata { Point{7, 8}; } }\n"
                               "Line(7) = {9, 10};\n");
  const auto at = [&](int tag) {
    for (std::size_t v = 0; v < result.vertex_tags.size(); ++v) {
      if (result.vertex_tags[v] == tag) return result.domain.vertices[v].position;
    }
    ADD_FAILURE() << "no vertex for point " << tag;
    return Point{};
  };
  EXPECT_EQ(at(3), (Point{12, 2}));
  EXPECT_NEAR(at(5).x, 0.0, 1e-15);
  EXPECT_NEAR(at(5).y, 1.0, 1e-15);
  EXPECT_NEAR(at(6).y, 2.0, 1e-15);
  EXPECT_EQ(at(7), (Point{3, 1}));
  EXPECT_EQ(at(8), (Point{6, 1}));
  EXPECT_EQ(at(9), (Point{3, -4})) << "copies get newp tags and move, the originals stay";
  EXPECT_EQ(at(10), (Point{6, -4}));
}

TEST(GeoTransforms, RotationOutOfAndBackIntoThePlane) {
  // Gmsh's naca12 benchmark draws its airfoil in the x-z plane and rotates it into x-y.
  const GeoDomain result =
      geo("Point(1) = {0, 0, 0}; Point(2) = {1, 0, -0.5}; Point(3) = {2, 0, 0};\n"
          "Spline(1) = {1, 2, 3};\n"
          "Rotate { {1, 0, 0}, {0, 0, 0}, Pi / 2 } { Line{1}; }\n");
  EXPECT_EQ(result.vertex_tags, (std::vector<int>{1, 3}));
  const auto& spline = std::get<BSplineShape>(result.domain.edges[0].shape);
  EXPECT_NEAR(spline.control_points[3].y, 0.5, 1e-15) << "z = -0.5 turned to y = 0.5";
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1, 0, -0.5};\nLine(1) = {1, 2};\n"),
              HasSubstr("t.geo:1:23: point 2 lies at z = -0.5 once the script has run"));
}

// -- Lists, parameters and Coherence -------------------------------------------------------------

TEST(GeoLists, WholeListsSlicesAppendsAndCounts) {
  EXPECT_EQ(value_of("a[] = {1, 2, 3}; b[] = a[]; b[] += {4, 5}; c[] = {b[{1:3}], 10};",
                     "#c[] * 100 + c[0] * 10 + c[3]"),
            430.0);
  EXPECT_EQ(value_of("a[] = {1, 2, 3, 2}; a[] -= {2};", "#a[] * 10 + a[1]"), 23.0);
  EXPECT_EQ(value_of("a[] = {1, 2, 3, 4}; a[{1, 3}] = {20, 40};", "a[0] + a[1] + a[2] + a[3]"),
            64.0);
  EXPECT_EQ(value_of("x = 5; y[] = {x[], 6};", "y[0] + y[1] + #x[]"), 12.0)
      << "a number is a list of one value";
  EXPECT_EQ(value_of("a = {7, 8};", "a[1]"), 8.0);
  EXPECT_EQ(value_of("a[] = {}; a[] += {3};", "a[0] + #a[]"), 4.0);
  EXPECT_EQ(value_of("a[] = 2; a[] += 3 * a[0];", "a[1] * 10 + #a[]"), 62.0)
      << "one number stands for a list of one";
}

TEST(GeoLists, ElementsGrowTheListAndTakeCompoundAssignments) {
  EXPECT_EQ(value_of("L[2] = 7; L[0] += 1; L[1]++; L[2] *= 2;",
                     "#L[] * 1000 + L[0] * 100 + L[1] * 10 + L[2]"),
            3124.0)
      << "assigning past the end fills the gap with zeros";
  EXPECT_EQ(value_of("i = 1; L[i] = 5; i++; L[i] = L[i - 1] + 1;", "L[2] * 10 + #L[]"), 63.0);
}

TEST(GeoLists, ListsInEntitiesLoopsAndTernaries) {
  const GeoDomain result =
      geo("xy[] = {0, 0, 2, 0, 2, 2, 0, 2};\n"
          "For i In {0:3}\n  Point(i + 1) = {xy[2 * i], xy[2 * i + 1], 0};\nEndFor\n"
          "For i In {1:4}\n  L[i] = newreg; Line(newreg) = {i, i % 4 + 1};\nEndFor\n"
          "sign[] = {1, 1, -1, 1};\n"
          "For j In {0:3}\n  K[j] = ((sign[j] > 0) ? 1 : -1) * L[j + 1];\nEndFor\n"
          "Curve Loop(10) = {K[{0:1}], -K[2], K[3]};\nPlane Surface(11) = {10};\n");
  EXPECT_EQ(result.domain.edges.size(), 4u);
  EXPECT_DOUBLE_EQ(filled_area(result.domain), 4.0);
}

TEST(GeoLists, ErrorsNameTheListAndTheIndex) {
  EXPECT_THAT(geo_error("a[] = {1, 2};\nb = a[5];\n"),
              HasSubstr("t.geo:2:7: the index 5 of 'a' is out of its 2 values"));
  EXPECT_THAT(geo_error("a[] = {1, 2};\nb = a + 1;\n"),
              HasSubstr("t.geo:2:5: 'a' is a list of 2 values, not a number"));
  EXPECT_THAT(geo_error("a[1.5] = 2;\n"),
              HasSubstr("t.geo:1:3: the index 1.5 of 'a' is not an integer from 0 to 9999999"));
  EXPECT_THAT(geo_error("a[] = {1, 2};\na[{0, 1}] = {1};\n"),
              HasSubstr("t.geo:2:3: 2 indices of 'a' but 1 values"));
  EXPECT_THAT(geo_error("b = #c[];\n"), HasSubstr("t.geo:1:6: unknown variable 'c'"));
  EXPECT_THAT(geo_error("a[] = ;\n"),
              HasSubstr("t.geo:1:7: expected a number, a variable or '(', found ';'"));
  EXPECT_THAT(geo_error("a[] = {1};\nb = a[];\n"),
              HasSubstr("t.geo:2:5: the list 'a[...]' stands where one number is expected"));
  EXPECT_THAT(geo_error("a[] = {1};\nFor i In {1:30}\n  a[] += a[];\nEndFor\n"),
              HasSubstr("t.geo:3:3: the list 'a' would hold more than 10000000 values"));
  EXPECT_THAT(geo_error("a[] += {1};\na[] -= {1};\nb[] -= {1};\n"),
              HasSubstr("t.geo:3:1: unknown variable 'b'"));
}

TEST(GeoParameters, GetValueTakesItsDefault) {
  EXPECT_EQ(value_of("n = GetValue(\"number of teeth\", 36);", "n"), 36.0);
  EXPECT_EQ(value_of("", "2 * GetValue(\"scale\", 1.5 + 1)"), 5.0);
  EXPECT_THAT(geo_error("n = GetValue(36);\n"),
              HasSubstr("t.geo:1:14: expected a string with the question of 'GetValue'"));
}

TEST(GeoParameters, DefineConstantWithValuesAndOptions) {
  EXPECT_EQ(value_of("DefineConstant[ a = 2, b = {3, Name \"Parameters/b\", Min 0, Max 10,\n"
                     "  Step 1, Choices {1, 3}, Visible 1}, c = {a * b, Choices {0=\"x\", 6=\"y\"},"
                     " Highlight \"Red\"} ];",
                     "a * 100 + b * 10 + c"),
            236.0);
  EXPECT_EQ(value_of("a = 7; DefineConstant[ a = {2, Name \"a\"} ];", "a"), 7.0)
      << "a constant keeps a value it already has";
  EXPECT_EQ(value_of("DefineConstant[ a = {2, Name \"a\"} ]; DefineConstant[ a = 5 ];", "a"), 2.0);
}

TEST(GeoParameters, UnsupportedDefineConstantFormsAreRefused) {
  EXPECT_THAT(geo_error("DefineConstant[ s = {\"file\", Name \"s\"} ];\n"),
              HasSubstr("t.geo:1:22: string constants are not supported"));
  EXPECT_THAT(geo_error("DefineConstant[ a[] = {1, 2} ];\n"),
              HasSubstr("t.geo:1:17: list constants ('a[]') in 'DefineConstant' are not "
                        "supported"));
  EXPECT_THAT(geo_error("DefineConstant[ a = {1, Min StrCat(\"x\")} ];\n"),
              HasSubstr("t.geo:1:29: unknown or unsupported function 'StrCat'"));
  EXPECT_THAT(geo_error("DefineConstant[ a = {1, Name \"a\" ];\n"),
              HasSubstr("t.geo:1:34: expected '}' to close the value and options of 'a'"));
  EXPECT_THAT(geo_error("DefineConstant[ newp = 1 ];\n"),
              HasSubstr("t.geo:1:17: 'newp' cannot be assigned"));
  EXPECT_THAT(geo_error("DefineConstant[ a = 1 ]\n"), HasSubstr("t.geo:2:1: expected ';'"));
}

// Half a unit square, and its copy turned half a turn about the centre: the copies' ends meet
// the originals' only up to rounding, which Coherence joins.
const std::string kHalfSquareAndItsCopy =
    "Point(0) = {0.5, 0.5, 0};\n"
    "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3};\n"
    "c = newreg;\n"
    "Rotate {{0, 0, 1}, {0.5, 0.5, 0}, Pi} { Duplicata { Line{1, 2}; } }\n";

TEST(GeoCoherence, DuplicatedCurvesTakeNewregAndCoherenceJoinsThem) {
  const GeoDomain result = geo(kHalfSquareAndItsCopy +
                               "Coherence;\n"
                               "Curve Loop(1) = {1, 2, c, c + 1}; Plane Surface(1) = {1};\n");
  const Domain& d = result.domain;
  EXPECT_EQ(d.vertices.size(), 4u);
  EXPECT_EQ(result.edge_tags, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_NEAR(d.vertices[3].position.x, 0.0, 1e-15);
  EXPECT_NEAR(d.vertices[3].position.y, 1.0, 1e-15);
  EXPECT_NEAR(filled_area(d), 1.0, 1e-14);
  EXPECT_THAT(geo_error(kHalfSquareAndItsCopy +
                        "Curve Loop(1) = {1, 2, c, c + 1}; Plane Surface(1) = {1};\n"),
              HasSubstr("t.geo:6:1: curve loop 1 is not closed"))
      << "without Coherence the copies do not meet the originals";
}

TEST(GeoCoherence, CurvesThroughTheSamePointsBecomeOne) {
  const GeoDomain result = geo(kSquare +
                               "Line(5) = {3, 2};\nCurve Loop(1) = {1, -5, 3, 4};\n"
                               "Physical Curve(7) = {5};\nCoherence;\nPlane Surface(1) = {1};\n");
  const Domain& d = result.domain;
  EXPECT_EQ(d.vertices.size(), 4u);
  ASSERT_EQ(result.edge_tags, (std::vector<int>{1, 2, 3, 4})) << "line 5 is line 2 reversed";
  EXPECT_EQ(d.edges[1].marker, 7) << "its physical group goes to the curve kept";
  EXPECT_EQ(d.edges[1].filled, FilledSide::kLeft) << "the loop runs along line 2 forwards";
  EXPECT_DOUBLE_EQ(filled_area(d), 4.0);
  EXPECT_THAT(
      geo_error(kSquare + "Line(5) = {3, 2};\nCoherence;\nCurve Loop(1) = {1, -5, 3, 4};\n"),
      HasSubstr("t.geo:11:1: unknown curve 5"))
      << "the curve merged away is gone";
}

TEST(GeoCoherence, CurvesItWouldShrinkToAPointAreAnError) {
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1e-12, 0, 0};\n"
                        "Point(3) = {1, 0, 0};\nLine(1) = {1, 2};\nCoherence;\n"),
              HasSubstr("t.geo:4:1: Coherence would merge points 1 and 2 of curve 1, which are "
                        "closer than the tolerance"));
}

// -- Physical groups and embedded entities -------------------------------------------------------

TEST(GeoPhysical, MarkersNamesAndAttributes) {
  const GeoDomain result =
      read_geo(testing::source_dir() / "tests" / "data" / "geo_plate_with_hole.geo");
  const Domain& d = result.domain;
  ASSERT_EQ(d.edges.size(), 8u);
  for (EdgeId e = 0; e < 8; ++e) {
    const int tag = result.edge_tags[e];
    SCOPED_TRACE(tag);
    const int expected = tag == 1 || tag == 3 ? 10 : tag >= 5 ? 11 : tag;
    EXPECT_EQ(d.edges[e].marker, expected);
    EXPECT_EQ(d.edges[e].name, tag == 1 || tag == 3 ? "walls" : tag >= 5 ? "hole" : "");
    EXPECT_EQ(d.edges[e].filled, FilledSide::kLeft);
    EXPECT_EQ(result.edge_reversed[e], tag >= 5) << "the hole's arcs run counter-clockwise";
    if (tag >= 5) {
      EXPECT_NEAR(std::get<CircularArcShape>(d.edges[e].shape).bulge, -std::tan(kPi / 8), 1e-15);
    }
  }
  ASSERT_EQ(d.regions.size(), 1u);
  EXPECT_EQ(d.regions[0].name, "steel");
  EXPECT_EQ(d.regions[0].attribute, 100);
  EXPECT_EQ(d.vertices[0].weight, 5.0);
  EXPECT_EQ(d.vertices[4].weight, 20.0) << "the hole's points: lc / 4";
  EXPECT_TRUE(has_diagnostic(result,
                             "geo_plate_with_hole.geo:34:1: ignored option "
                             "assignments (1,"));
  EXPECT_NEAR(filled_area(d), 8.0 - kPi * 0.25, 1e-12);
}

TEST(GeoPhysical, PhysicalPointsAndOldSyntax) {
  const GeoDomain result = geo(kSquare +
                               "Physical Point(7) = {2, 4};\nPhysical Line(3) = {-1, -2};\n"
                               "Physical Line(3) += {3};\nPhysical Curve(\"top\") = {3};\n");
  EXPECT_EQ(result.vertex_markers, (std::vector<int>{0, 7, 0, 7}));
  EXPECT_EQ(result.domain.edges[0].marker, 3);
  EXPECT_EQ(result.domain.edges[2].marker, 3) << "the group with the smallest tag";
  EXPECT_EQ(result.domain.edges[3].marker, 4);
  EXPECT_TRUE(has_diagnostic(result, "curves 3 belong to several physical groups"));
}

// -- Ignored statements --------------------------------------------------------------------------

TEST(GeoIgnored, MeshAndDisplayStatementsAreSkippedWithWarnings) {
  const GeoDomain result =
      geo("Mesh.Algorithm = 6; Mesh.CharacteristicLengthMax = 0.5;\nGeometry.AutoCoherence = 1;\n"
          "General.Terminal = 1;\nSetFactory(\"Built-in\");\n" +
          kSquare +
          "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
          "Field[1] = Box; Field[1].VIn = 0.1; Field[1].FieldsList = {1, 2};\n"
          "Background Field = 1;\nBoundaryLayer Field = 1;\nRecombine Surface {1};\n"
          "Color Red { Surface{1}; }\nView \"notes\" { T2(10, -10, 0){ \"a; b\" }; };\n"
          "View[0].Visible = 0;\nPrintf(\"area %g\", 4);\n");
  EXPECT_TRUE(has_diagnostic(result, "t.geo:1:1: ignored option assignments (4, the first here)"));
  EXPECT_TRUE(has_diagnostic(result, "t.geo:14:1: ignored mesh size fields (5,"));
  EXPECT_TRUE(has_diagnostic(result, "ignored Recombine statements (1,"));
  EXPECT_TRUE(has_diagnostic(result, "ignored Color blocks (1,"));
  EXPECT_TRUE(has_diagnostic(result, "ignored View blocks (1,"));
  EXPECT_TRUE(has_diagnostic(result, "ignored view options (1,"));
  EXPECT_TRUE(has_diagnostic(result, "ignored Printf statements (1,"));
  EXPECT_DOUBLE_EQ(filled_area(result.domain), 4.0);
}

// -- Errors --------------------------------------------------------------------------------------

TEST(GeoErrors, SyntaxErrorsNameFileLineAndColumn) {
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}\nPoint(2) = {1, 0, 0};\n"),
              HasSubstr("t.geo:2:1: expected ';' after the point's coordinates, found 'Point'"));
  EXPECT_THAT(geo_error("lc = 0.1;\nPoint(1) = {0, 0, 0, lc * };\n"),
              HasSubstr("t.geo:2:27: expected a number, a variable or '(', found '}'"));
  EXPECT_THAT(geo_error("x = (1 + 2;\n"), HasSubstr("t.geo:1:11: expected ')' to close the "
                                                    "parenthesis, found ';'"));
  EXPECT_THAT(geo_error("a = 1;\n/* never\nclosed\n"),
              HasSubstr("t.geo:2:1: unterminated comment"));
  EXPECT_THAT(geo_error("Physical Surface(\"oops) = {1};\n"),
              HasSubstr("t.geo:1:18: unterminated string"));
  EXPECT_THAT(geo_error("a = 1;\n  b = 2 @ 3;\n"),
              HasSubstr("t.geo:2:9: unexpected character '@'"));
  EXPECT_THAT(geo_error("a = 12abc;\n"), HasSubstr("t.geo:1:5: malformed number '12a'"));
  EXPECT_THAT(geo_error("a = 1e999;\n"), HasSubstr("t.geo:1:5: number '1e999' is out of the "
                                                   "range of a double"));
  EXPECT_THAT(geo_error("x = \xe9;\n"), HasSubstr("t.geo:1:5: unexpected character byte 0xE9"));
}

TEST(GeoErrors, UnknownNamesAndBadValues) {
  EXPECT_THAT(geo_error("Point(1) = {x, 0, 0};\n"), HasSubstr("t.geo:1:13: unknown variable 'x'"));
  EXPECT_THAT(geo_error("a = 1 / 0;\n"),
              HasSubstr("t.geo:1:5: the expression has no finite value (inf)"));
  EXPECT_THAT(geo_error("a = Sqrt(-1);\n"), HasSubstr("no finite value (nan)"));
  EXPECT_THAT(geo_error("a = Gamma(2);\n"),
              HasSubstr("t.geo:1:5: unknown or unsupported function 'Gamma'"));
  EXPECT_THAT(geo_error("a += 1;\n"), HasSubstr("t.geo:1:1: unknown variable 'a'"));
  EXPECT_THAT(geo_error("newp = 3;\n"), HasSubstr("t.geo:1:1: 'newp' cannot be assigned"));
  EXPECT_THAT(geo_error("Point(1.5) = {0, 0, 0};\n"),
              HasSubstr("t.geo:1:7: a point tag must be an integer, got 1.5"));
  EXPECT_THAT(geo_error("Point(-1) = {0, 0, 0};\n"),
              HasSubstr("point tags must be zero or positive, got -1"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};\nLine(0) = {1, 2};\n"),
              HasSubstr("t.geo:2:1: curve tags must be positive, got 0"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0};\n"),
              HasSubstr("t.geo:1:1: Point(1) needs {x, y, z} or {x, y, z, lc}, got 2 values"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0};\nPoint(1) = {1, 0, 0};\n"),
              HasSubstr("t.geo:2:1: point 1 is already defined (at 1:1)"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0};\nLine(1) = {1, 2};\n"),
              HasSubstr("t.geo:2:1: unknown point 2"));
  EXPECT_THAT(geo_error(kSquare + "Curve Loop(1) = {1, 2, 5};\n"),
              HasSubstr("t.geo:9:1: unknown curve 5"));
  EXPECT_THAT(geo_error(kSquare + "Plane Surface(1) = {3};\n"),
              HasSubstr("t.geo:9:1: unknown curve loop 3"));
  EXPECT_THAT(geo_error("a = {1:1e12};\n"),
              HasSubstr("t.geo:1:6: the range 1:1e+12 has more than 1e+07 values"));
  EXPECT_THAT(geo_error("For i In {1:1e12}\nEndFor\n"),
              HasSubstr("t.geo:1:11: the range 1:1e+12 has more than 1e+07 values"));
}

TEST(GeoErrors, GeometryThatCannotBeBuilt) {
  EXPECT_THAT(geo_error(kSquare + "Curve Loop(1) = {1, 2, 3};\n"),
              HasSubstr("t.geo:9:1: curve loop 1 is not closed: it ends at point 4, not where it "
                        "starts"));
  EXPECT_THAT(geo_error(kSquare + "Point(5) = {5, 5, 0};\nLine(5) = {4, 5};\n"
                                  "Curve Loop(1) = {1, 2, 5};\n"),
              HasSubstr("curve loop 1 is not closed"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1, 1, 0};\n"
                        "Spline(1) = {1, 2, 1};\n"),
              HasSubstr("t.geo:2:1: Spline(1) starts and ends at point 1: closed curves are not "
                        "supported, split it in two"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0};\nLine(1) = {1, 1};\n"),
              HasSubstr("starts and ends at point 1"));
  EXPECT_THAT(geo_error("Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0};\n"
                        "Line(1) = {1, 2}; Line(2) = {2, 1};\n"
                        "Curve Loop(1) = {1, 2}; Plane Surface(1) = {1};\n"),
              HasSubstr("t.geo:3:1: curve loop 1 of surface 1 encloses no area"));
  EXPECT_THAT(geo_error(kSquare + "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                                  "Plane Surface(2) = {1};\n"),
              HasSubstr("curve 1 has surfaces 1 and 2 on the same side: they overlap"));
}

TEST(GeoErrors, UnsupportedStatementsAreRefusedNotIgnored) {
  EXPECT_THAT(geo_error(kSquare + "Extrude {0, 0, 1} { Surface{1}; }\n"),
              HasSubstr("t.geo:9:1: unsupported statement 'Extrude'"));
  EXPECT_THAT(geo_error(kSquare + "Transfinite Curve {1} = 10;\n"),
              HasSubstr("t.geo:9:1: unsupported statement 'Transfinite'"));
  EXPECT_THAT(geo_error("Include \"other.geo\";\n"),
              HasSubstr("t.geo:1:1: unsupported statement 'Include'"));
  EXPECT_THAT(geo_error("Coherence Mesh;\n"),
              HasSubstr("t.geo:1:1: unsupported statement 'Coherence'"));
  EXPECT_THAT(geo_error("SetFactory(\"OpenCASCADE\");\nRectangle(1) = {0, 0, 0, 1, 1};\n"),
              HasSubstr("t.geo:1:12: only the \"Built-in\" geometry kernel is supported"));
  EXPECT_THAT(geo_error("Surface(1) = {1};\n"),
              HasSubstr("t.geo:1:1: unsupported statement 'Surface': only 'Plane Surface'"));
  EXPECT_THAT(geo_error("Physical Volume(1) = {1};\n"),
              HasSubstr("t.geo:1:10: unsupported statement 'Physical Volume'"));
  EXPECT_THAT(geo_error("a() = {1, 2};\n"),
              HasSubstr("t.geo:1:1: lists written 'a()' are not supported: write 'a[]'"));
  EXPECT_THAT(geo_error(kSquare + "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                                  "Translate {1, 0, 0} { Duplicata { Surface{1}; } }\n"),
              HasSubstr("t.geo:10:35: Duplicata of 'Surface' is not supported, only of points "
                        "and curves"));
  EXPECT_THAT(geo_error("3 = a;\n"), HasSubstr("t.geo:1:1: expected a statement, found '3'"));
}

TEST(GeoErrors, UnbalancedControlFlow) {
  EXPECT_THAT(geo_error("For i In {1:3}\n  a = i;\n"),
              HasSubstr("t.geo:1:1: 'For' without 'EndFor'"));
  EXPECT_THAT(geo_error("EndFor\n"), HasSubstr("t.geo:1:1: 'EndFor' without an open 'For'"));
  EXPECT_THAT(geo_error("If (1)\n  a = 1;\n"), HasSubstr("t.geo:1:1: 'If' without 'EndIf'"));
  EXPECT_THAT(geo_error("If (0)\n  a = 1;\n"), HasSubstr("t.geo:1:1: 'If' without 'EndIf'"));
  EXPECT_THAT(geo_error("a = 1;\nEndIf\n"), HasSubstr("t.geo:2:1: 'EndIf' without an open 'If'"));
  EXPECT_THAT(geo_error("Function F\n  a = 1;\n"),
              HasSubstr("t.geo:1:1: 'Function' without 'Return'"));
  EXPECT_THAT(geo_error("Return\n"), HasSubstr("t.geo:1:1: 'Return' outside a function"));
  EXPECT_THAT(geo_error("Call G;\n"), HasSubstr("t.geo:1:6: unknown function 'G'"));
  EXPECT_THAT(geo_error("Function F\n  Call F;\nReturn\nCall F;\n"),
              HasSubstr("calls nested deeper than 100"));
  EXPECT_THAT(geo_error("For i In {1:3}\n  If (1)\nEndFor\n"),
              HasSubstr("t.geo:3:1: 'EndFor' without an open 'For'"));
}

TEST(GeoErrors, FilesThatCannotBeRead) {
  try {
    read_geo(testing::source_dir() / "tests" / "data" / "no_such_file.geo");
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kParse);
  }
}

// -- Round trips ---------------------------------------------------------------------------------

TEST(GeoRoundTrip, DomainSurvivesTheJsonFormat) {
  // Every shape the reader makes, in a valid domain: written as JSON and read back, the domain
  // is the same.
  const GeoDomain result =
      geo("Point(1) = {0, 0, 0, 0.1}; Point(2) = {4, 0, 0}; Point(4) = {3, 3, 0};\n"
          "Point(5) = {0, 3, 0}; Point(6) = {3, 2, 0}; Point(7) = {4, 2, 0};\n"
          "Point(8) = {1, 3.5, 0}; Point(9) = {0.5, 2, 0};\n"
          "Line(1) = {1, 2};\nLine(2) = {2, 7};\nCircle(3) = {7, 6, 4};\n"
          "Spline(4) = {4, 8, 5};\nBSpline(5) = {5, 9, 1};\n"
          "Curve Loop(1) = {1, 2, 3, 4, 5}; Plane Surface(1) = {1};\n"
          "Physical Surface(\"all\", 3) = {1};\n"
          "Point(11) = {10, 0, 0}; Point(12) = {13, 0, 0}; Point(13) = {12, 0, 0};\n"
          "Point(14) = {10, 1, 0};\nEllipse(6) = {13, 11, 12, 14};\n");
  ASSERT_TRUE(validate(result.domain).ok()) << validate(result.domain).violations.front().message;
  const Domain back = parse_domain_json(format_domain_json(result.domain), "back.json");
  EXPECT_EQ(back, result.domain);
}

TEST(GeoRoundTrip, GeoAndPolyOfTheSameStraightDomainAgree) {
  const GeoDomain from_geo =
      geo(kSquare + "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n");
  const PolyDomain from_poly = domain_from_poly(parse_poly(
      "4 2 0 0\n1 0 0\n2 2 0\n3 2 2\n4 0 2\n4 1\n1 1 2 1\n2 2 3 2\n3 3 4 3\n4 4 1 4\n0\n",
      "in.poly"));
  ASSERT_EQ(from_geo.domain.edges.size(), from_poly.domain.edges.size());
  for (EdgeId e = 0; e < 4; ++e) {
    EXPECT_EQ(from_geo.domain.edges[e].first, from_poly.domain.edges[e].first);
    EXPECT_EQ(from_geo.domain.edges[e].second, from_poly.domain.edges[e].second);
    EXPECT_EQ(from_geo.domain.edges[e].marker, from_poly.domain.edges[e].marker);
  }
  EXPECT_DOUBLE_EQ(filled_area(from_geo.domain), filled_area(from_poly.domain));
}

// -- The Gmsh files of the shared corpus ---------------------------------------------------------

struct CorpusCase {
  const char* name;
  std::size_t vertices;
  std::size_t edges;
  std::size_t both;  // kBoth edges
  std::size_t regions;
  // Relative difference allowed between the filled areas of the .geo and of its .poly
  // conversion, which replaces arcs and splines by chords.
  double area_tolerance;
};

constexpr CorpusCase kCorpus[] = {
    {"gmsh_fissure", 7, 7, 0, 1, 1e-14},
    {"gmsh_fx79_steering", 133, 134, 0, 1, 1e-14},
    {"gmsh_wing_flap", 530, 530, 0, 1, 1e-14},
    {"gmsh_transformer", 451, 455, 443, 95, 1e-14},
    {"gmsh_thin_layers", 50, 51, 29, 10, 1e-14},
    {"gmsh_embedded_points", 86, 16, 0, 1, 1e-14},
    {"gmsh_t4", 20, 20, 6, 2, 2e-4},
    {"gmsh_ipe_beams", 32, 32, 0, 2, 1e-3},
    {"gmsh_naca12_spline", 8, 8, 0, 1, 1e-5},
    {"gmsh_many_holes", 4566, 4566, 0, 1, 3e-2},
    {"gmsh_machine", 816, 952, 916, 142, 5e-4},
};

TEST(GeoCorpus, GmshFilesBecomeValidDomains) {
  const auto shared = testing::shared_dir();
  if (!shared || !std::filesystem::is_directory(*shared / "corpus")) {
    GTEST_SKIP() << "the shared corpus is not available beside the checkout";
  }
  for (const CorpusCase& file : kCorpus) {
    SCOPED_TRACE(file.name);
    const std::filesystem::path path = *shared / "corpus" / (std::string(file.name) + ".geo");
    const GeoDomain result = read_geo(path);
    const Domain& d = result.domain;
    EXPECT_EQ(d.vertices.size(), file.vertices);
    EXPECT_EQ(d.edges.size(), file.edges);
    EXPECT_EQ(d.regions.size(), file.regions);
    std::size_t both = 0;
    for (const DomainEdge& edge : d.edges) both += edge.filled == FilledSide::kBoth ? 1 : 0;
    EXPECT_EQ(both, file.both);
    const DomainReport report = validate(d);
    ASSERT_TRUE(report.ok()) << report.violations.front().message;
    EXPECT_EQ(report.subdivision->subdomains().size(), file.regions);
    for (std::size_t r = 0; r < d.regions.size(); ++r) {
      EXPECT_TRUE(seeded_face(*report.subdivision, r).filled);
    }
    const PolyDomain poly =
        read_poly_domain(path.parent_path() / (std::string(file.name) + ".poly"));
    const double area = filled_area(d);
    const double poly_area = filled_area(poly.domain);
    EXPECT_NEAR(area, poly_area, file.area_tolerance * poly_area);
  }
}

}  // namespace
}  // namespace planemesh::io
