// Edge curves: evaluation against closed forms, arc length accuracy, parameter at length,
// bounding boxes, chord deviation and the flattening bound, and the checks of malformed shapes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planemesh/curve.hpp"
#include "planemesh/error.hpp"

namespace planemesh {
namespace {

constexpr double kPi = std::numbers::pi;

double distance(Point a, Point b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// Composite Simpson rule, independent of the library's quadrature.
template <class F>
double simpson(const F& f, double a, double b, int intervals) {
  const double h = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += f(a + i * h) * (i % 2 == 1 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

Point ellipse_at(const EllipticArcShape& e, double t) {
  const double x = e.semi_axis_a * std::cos(t);
  const double y = e.semi_axis_b * std::sin(t);
  return {e.center.x + std::cos(e.rotation) * x - std::sin(e.rotation) * y,
          e.center.y + std::sin(e.rotation) * x + std::cos(e.rotation) * y};
}

Curve ellipse_curve(const EllipticArcShape& e) {
  return Curve(ellipse_at(e, e.start_angle), ellipse_at(e, e.end_angle), e);
}

Curve quarter_circle() {
  return Curve({1, 0}, {0, 1}, CircularArcShape{std::tan(kPi / 8)});
}

// The parabola y = x^2 on [-1, 1] as a quadratic Bezier curve.
BSplineShape parabola() {
  return {2, {{-1, 1}, {0, -1}, {1, 1}}, {0, 0, 0, 1, 1, 1}, 0.0, 1.0};
}

// The same parabola with a knot inserted at 0.5 (two polynomial pieces).
BSplineShape parabola_two_spans() {
  return {2, {{-1, 1}, {-0.5, 0}, {0.5, 0}, {1, 1}}, {0, 0, 0, 0.5, 1, 1, 1}, 0.0, 1.0};
}

const double kParabolaLength = std::sqrt(5.0) + std::asinh(2.0) / 2.0;

TEST(Segment, EvaluatesExactly) {
  const Curve c({1, 2}, {4, 6}, StraightShape{});
  EXPECT_TRUE(c.is_straight());
  EXPECT_EQ(c.point(0.0), (Point{1, 2}));
  EXPECT_EQ(c.point(1.0), (Point{4, 6}));
  EXPECT_EQ(c.point(0.5), (Point{2.5, 4}));
  EXPECT_EQ(c.derivative(0.3), (Point{3, 4}));
  EXPECT_DOUBLE_EQ(c.length(), 5.0);
  EXPECT_DOUBLE_EQ(c.parameter_at_length(1.0), 0.2);
  EXPECT_EQ(c.chord_deviation(0.0, 1.0), 0.0);
  const BoundingBox box = c.bounding_box();
  EXPECT_EQ(box.min, (Point{1, 2}));
  EXPECT_EQ(box.max, (Point{4, 6}));
  EXPECT_EQ(c.flatten(1e-6).points.size(), 2u);
}

TEST(CircularArc, QuarterCircleMatchesClosedForms) {
  const Curve c = quarter_circle();
  EXPECT_EQ(c.point(0.0), (Point{1, 0}));
  EXPECT_EQ(c.point(1.0), (Point{0, 1}));
  const Point middle = c.point(0.5);
  EXPECT_NEAR(middle.x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(middle.y, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(c.length(), kPi / 2, 1e-15);
  EXPECT_NEAR(c.curvature(0.3), 1.0, 1e-14);
  const Point d = c.derivative(0.0);
  EXPECT_NEAR(d.x, 0.0, 1e-15);
  EXPECT_NEAR(d.y, kPi / 2, 1e-15);
  EXPECT_NEAR(c.parameter_at_length(kPi / 4), 0.5, 1e-15);
  EXPECT_NEAR(c.chord_deviation(0.0, 1.0), 1.0 - std::sqrt(0.5), 1e-12);
  const BoundingBox box = c.bounding_box();
  EXPECT_NEAR(box.min.x, 0.0, 1e-12);
  EXPECT_NEAR(box.min.y, 0.0, 1e-12);
  EXPECT_NEAR(box.max.x, 1.0, 1e-12);
  EXPECT_NEAR(box.max.y, 1.0, 1e-12);
  EXPECT_LE(box.max.x, 1.0 + 1e-11);
  EXPECT_GE(box.max.x, 1.0);
}

TEST(CircularArc, NegativeBulgeRunsClockwise) {
  const Curve c({1, 0}, {0, -1}, CircularArcShape{-std::tan(kPi / 8)});
  const Point middle = c.point(0.5);
  EXPECT_NEAR(middle.x, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(middle.y, -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(c.curvature(0.5), -1.0, 1e-14);
}

TEST(CircularArc, HalfAndMajorArcs) {
  // Counter-clockwise from (-1, 0) to (1, 0) passes below the chord.
  const Curve half({-1, 0}, {1, 0}, CircularArcShape{1.0});
  EXPECT_NEAR(half.point(0.5).x, 0.0, 1e-15);
  EXPECT_NEAR(half.point(0.5).y, -1.0, 1e-15);
  EXPECT_NEAR(half.length(), kPi, 1e-14);
  // Bulge 2 sweeps 4 atan 2 (about 253.7 degrees): more than a half circle, in quarter pieces.
  const double sweep = 4 * std::atan(2.0);
  const double radius = 1.0 / std::sin(sweep / 2);
  const Curve major({-1, 0}, {1, 0}, CircularArcShape{2.0});
  EXPECT_NEAR(major.length(), radius * sweep, 1e-13);
  EXPECT_EQ(major.breakpoints().size(), 4u);
  EXPECT_NEAR(major.bounding_box().min.y, -radius - std::sqrt(radius * radius - 1), 1e-12);
}

TEST(CircularArc, NearlyStraightArcKeepsItsDigits) {
  // Bulge b means a sagitta of b times half the chord; the centre is 1e12 away.
  const Curve c({0, 0}, {1, 0}, CircularArcShape{1e-12});
  EXPECT_NEAR(c.point(0.5).y, -5e-13, 1e-26);
  EXPECT_NEAR(c.point(0.5).x, 0.5, 1e-15);
  EXPECT_NEAR(c.chord_deviation(0.0, 1.0), 5e-13, 1e-20);
}

TEST(EllipticArc, PointsLengthAndCurvature) {
  const EllipticArcShape shape{{1, 1}, 2.0, 1.0, 0.0, 0.0, kPi / 2};
  const Curve c({3, 1}, {1, 2}, shape);
  EXPECT_NEAR(c.point(0.5).x, 1 + 2 * std::cos(kPi / 4), 1e-15);
  EXPECT_NEAR(c.point(0.5).y, 1 + std::sin(kPi / 4), 1e-15);
  const double reference = simpson(
      [](double t) { return std::hypot(2 * std::sin(t), std::cos(t)); }, 0.0, kPi / 2, 20000);
  EXPECT_NEAR(c.length(), reference, 1e-13 * reference);
  EXPECT_NEAR(c.curvature(0.0), 2.0, 1e-12);  // a / b^2 at the end of the major axis
  const double half = c.parameter_at_length(reference / 3);
  EXPECT_NEAR(c.length(0.0, half), reference / 3, 1e-13);
}

TEST(EllipticArc, BoundingBoxIsTight) {
  const EllipticArcShape shape{{1, 1}, 2.0, 1.0, 0.0, -kPi / 4, 3 * kPi / 4};
  const Curve c = ellipse_curve(shape);
  const BoundingBox box = c.bounding_box();
  EXPECT_NEAR(box.min.x, 1 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(box.max.x, 3.0, 1e-12);
  EXPECT_NEAR(box.min.y, 1 - std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(box.max.y, 2.0, 1e-12);
  EXPECT_GE(box.max.x, 3.0);
  EXPECT_GE(box.max.y, 2.0);
}

TEST(EllipticArc, RotatedBoxContainsTheCurve) {
  // The extremes in x and y lie at t = 0.195, 3.0, 3.337 and 6.144: all inside the arc.
  const EllipticArcShape shape{{-2, 5}, 3.0, 0.5, 0.7, 0.1, 6.2};
  const Curve c = ellipse_curve(shape);
  const BoundingBox box = c.bounding_box();
  for (int i = 0; i <= 10000; ++i) {
    const Point p = c.point(i / 10000.0);
    ASSERT_GE(p.x, box.min.x);
    ASSERT_LE(p.x, box.max.x);
    ASSERT_GE(p.y, box.min.y);
    ASSERT_LE(p.y, box.max.y);
  }
  // Tight: the full ellipse's half-widths bound the box, and the arc covers all four extremes.
  const double wx = std::hypot(3.0 * std::cos(0.7), 0.5 * std::sin(0.7));
  const double wy = std::hypot(3.0 * std::sin(0.7), 0.5 * std::cos(0.7));
  EXPECT_NEAR(box.max.x - box.min.x, 2 * wx, 1e-11);
  EXPECT_NEAR(box.max.y - box.min.y, 2 * wy, 1e-11);
}

TEST(BSpline, BezierMatchesBernsteinForm) {
  const BSplineShape shape{3, {{0, 0}, {1, 2}, {3, 3}, {4, 0}}, {0, 0, 0, 0, 1, 1, 1, 1}, 0, 1};
  const Curve c({0, 0}, {4, 0}, shape);
  for (const double t : {0.1, 0.37, 0.5, 0.9}) {
    const double u = 1 - t;
    const Point expected{3 * u * u * t * 1 + 3 * u * t * t * 3 + t * t * t * 4,
                         3 * u * u * t * 2 + 3 * u * t * t * 3};
    EXPECT_NEAR(c.point(t).x, expected.x, 1e-15);
    EXPECT_NEAR(c.point(t).y, expected.y, 1e-15);
    const double h = 1e-6;
    const Point a = c.point(t - h);
    const Point b = c.point(t + h);
    EXPECT_NEAR(c.derivative(t).x, (b.x - a.x) / (2 * h), 1e-8);
    EXPECT_NEAR(c.derivative(t).y, (b.y - a.y) / (2 * h), 1e-8);
  }
}

TEST(BSpline, ParabolaLengthMatchesClosedForm) {
  const Curve one({-1, 1}, {1, 1}, parabola());
  const Curve two({-1, 1}, {1, 1}, parabola_two_spans());
  EXPECT_NEAR(one.length(), kParabolaLength, 1e-13);
  EXPECT_NEAR(two.length(), kParabolaLength, 1e-13);
  EXPECT_EQ(two.breakpoints(), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_NEAR(two.point(0.25).y, 0.25, 1e-15);  // x = -0.5
  EXPECT_NEAR(one.curvature(0.5), 2.0, 1e-12);  // y'' = 2 at the vertex of the parabola
}

TEST(BSpline, ParameterAtLength) {
  const Curve c({-1, 1}, {1, 1}, parabola_two_spans());
  EXPECT_NEAR(c.parameter_at_length(kParabolaLength / 2), 0.5, 1e-13);  // by symmetry
  for (const double fraction : {0.1, 0.3, 0.77}) {
    const double s = c.parameter_at_length(fraction * kParabolaLength);
    EXPECT_NEAR(c.length(0.0, s), fraction * kParabolaLength, 1e-12);
  }
  EXPECT_EQ(c.parameter_at_length(-1.0), 0.0);
  EXPECT_EQ(c.parameter_at_length(10.0), 1.0);
}

TEST(BSpline, ChordDeviationAndBox) {
  const Curve c({-1, 1}, {1, 1}, parabola());
  const double deviation = c.chord_deviation(0.0, 1.0);
  EXPECT_GE(deviation, 1.0);  // an upper bound: the vertex (0, 0) is 1 below the chord
  EXPECT_LE(deviation, 1.0 + 1e-8);
  // On x in [0, 1] the chord is y = x and the largest gap, 1/4 at x = 1/2, is 1/(4 sqrt 2) away.
  EXPECT_NEAR(c.chord_deviation(0.5, 1.0), 0.25 / std::sqrt(2.0), 1e-9);
  const BoundingBox box = c.bounding_box();
  EXPECT_NEAR(box.min.y, 0.0, 1e-12);
  EXPECT_LE(box.min.y, 0.0);
  EXPECT_EQ(box.max, (Point{1, 1}));
  EXPECT_EQ(box.min.x, -1.0);
}

TEST(BSpline, UnclampedFragmentAndReversal) {
  // A uniform cubic B-spline starts at (P0 + 4 P1 + P2) / 6 on its valid range [3, 4].
  const std::vector<Point> control{{0, 0}, {6, 0}, {6, 6}, {0, 6}};
  const BSplineShape shape{3, control, {0, 1, 2, 3, 4, 5, 6, 7}, 3.0, 4.0};
  const Point start{5, 1};  // (0 + 24 + 6, 0 + 0 + 6) / 6
  const Point end{5, 5};
  EXPECT_FALSE(check_curve(start, end, shape));
  const Curve forward(start, end, shape);
  BSplineShape backward_shape = shape;
  std::swap(backward_shape.t_start, backward_shape.t_end);
  const Curve backward(end, start, backward_shape);
  for (const double s : {0.2, 0.5, 0.8}) {
    EXPECT_NEAR(distance(forward.point(s), backward.point(1 - s)), 0.0, 1e-14);
  }
  const auto problem = check_curve({5, 1.1}, end, shape);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->kind, CurveProblem::Kind::kEndpointMismatch);
  EXPECT_NE(problem->message.find("(5, 1)"), std::string::npos) << problem->message;
}

TEST(Curve, SnapsEndsExactlyOntoTheVertices) {
  // The ellipse's own end point differs from the vertex by rounding of cos(pi / 2).
  const EllipticArcShape shape{{0, 0}, 1.0, 1.0, 0.0, 0.0, kPi / 2};
  const Curve c({1, 0}, {0, 1}, shape);
  EXPECT_EQ(c.point(1.0), (Point{0, 1}));
  EXPECT_EQ(c.control_hull(0.0, 0.5).front(), (Point{1, 0}));
  EXPECT_EQ(c.control_hull(0.5, 1.0).back(), (Point{0, 1}));
}

TEST(Curve, FlattenHonoursItsTolerance) {
  const std::vector<Curve> curves{
      quarter_circle(),
      Curve({-1, 1}, {1, 1}, parabola_two_spans()),
      Curve({3, 0}, {-3, 0}, EllipticArcShape{{0, 0}, 3.0, 1.0, 0.0, 0.0, kPi}),
  };
  for (const Curve& c : curves) {
    for (const double tolerance : {1e-2, 1e-4, 1e-7}) {
      const Polyline line = c.flatten(tolerance);
      ASSERT_GE(line.points.size(), 2u);
      EXPECT_EQ(line.points.front(), c.start());
      EXPECT_EQ(line.points.back(), c.end());
      for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
        EXPECT_LE(c.chord_deviation(line.parameters[i], line.parameters[i + 1]), tolerance);
        for (int k = 1; k < 8; ++k) {
          const double s =
              line.parameters[i] + (line.parameters[i + 1] - line.parameters[i]) * k / 8;
          EXPECT_LE(distance_to_segment(c.point(s), line.points[i], line.points[i + 1]), tolerance);
        }
      }
      // A chord of length h deviates by about h^2 k / 8: the count grows like 1/sqrt(tolerance).
      EXPECT_LT(line.points.size(), 4 + 4 * c.length() / std::sqrt(tolerance));
    }
  }
  EXPECT_THROW((void)quarter_circle().flatten(0.0), Error);
}

TEST(Curve, AreaIntegralsCloseToEnclosedAreas) {
  const Curve upper({1, 0}, {-1, 0}, CircularArcShape{1.0});
  const Curve lower({-1, 0}, {1, 0}, CircularArcShape{1.0});
  const Point origin{0.3, -0.2};
  EXPECT_NEAR(upper.area_integral(origin) + lower.area_integral(origin), kPi, 1e-14);
  // A quarter ellipse sector: arc plus two radii.
  const Curve arc({2, 0}, {0, 1}, EllipticArcShape{{0, 0}, 2.0, 1.0, 0.0, 0.0, kPi / 2});
  const Curve down({0, 1}, {0, 0}, StraightShape{});
  const Curve right({0, 0}, {2, 0}, StraightShape{});
  EXPECT_NEAR(arc.area_integral(origin) + down.area_integral(origin) + right.area_integral(origin),
              kPi / 2, 1e-14);
}

TEST(CheckCurve, NamesWhatIsMalformed) {
  const auto message = [](const EdgeShape& shape) {
    const auto problem = check_curve({0, 0}, {1, 0}, shape);
    EXPECT_TRUE(problem);
    if (!problem) return std::string();
    EXPECT_EQ(problem->kind, CurveProblem::Kind::kMalformed);
    return problem->message;
  };
  EXPECT_NE(message(CircularArcShape{0.0}).find("bulge"), std::string::npos);
  EXPECT_NE(message(CircularArcShape{NAN}).find("bulge"), std::string::npos);
  EXPECT_NE(message(EllipticArcShape{{0, 0}, -1.0, 1.0, 0.0, 0.0, 1.0}).find("semi-axes"),
            std::string::npos);
  EXPECT_NE(message(EllipticArcShape{{0, 0}, 1.0, 1.0, 0.0, 0.0, 7.0}).find("2 pi"),
            std::string::npos);
  BSplineShape spline = parabola();
  spline.knots = {0, 0, 0.5, 0.2, 1, 1};
  EXPECT_NE(message(spline).find("knot 3 (0.2) is smaller than knot 2 (0.5)"), std::string::npos);
  spline = parabola();
  spline.knots.pop_back();
  EXPECT_NE(message(spline).find("needs 6 knots"), std::string::npos);
  spline = parabola();
  spline.degree = 0;
  EXPECT_NE(message(spline).find("degree"), std::string::npos);
  spline = parabola();
  spline.t_end = 2.0;
  EXPECT_NE(message(spline).find("interval"), std::string::npos);
  spline = {1, {{0, 0}, {1, 1}, {2, 0}, {3, 1}}, {0, 0, 0.5, 0.5, 1, 1}, 0, 1};
  EXPECT_NE(message(spline).find("appears 2 times"), std::string::npos);
}

TEST(CheckCurve, BadShapesAreRefusedByTheConstructor) {
  try {
    const Curve c({0, 0}, {1, 0}, CircularArcShape{0.0});
    FAIL() << "a zero bulge was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("bulge"), std::string::npos);
  }
  EXPECT_THROW(Curve({0, 0}, {0, 0}, StraightShape{}), Error);
}

TEST(ClampedUniformKnots, StartAndEndWithDegreePlusOneEqualKnots) {
  EXPECT_EQ(clamped_uniform_knots(3, 6), (std::vector<double>{0, 0, 0, 0, 1, 2, 3, 3, 3, 3}));
  EXPECT_EQ(clamped_uniform_knots(1, 2), (std::vector<double>{0, 0, 1, 1}));
}

}  // namespace
}  // namespace planemesh
