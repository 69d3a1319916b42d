// Triangle quality coefficients, the background spacing grid and mesh statistics.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/predicates.hpp"
#include "planemesh/quality.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;
constexpr double kSqrt3 = std::numbers::sqrt3;
constexpr double kPi = std::numbers::pi;

constexpr std::array<QualityCriterion, 6> kShapeCriteria{
    QualityCriterion::kAlpha,
    QualityCriterion::kRadiusRatio,
    QualityCriterion::kInradiusSemiperimeter,
    QualityCriterion::kIncircleArea,
    QualityCriterion::kSemiperimeterProduct,
    QualityCriterion::kInradiusLongestEdge,
};

constexpr std::array<QualityCriterion, 8> kAllCriteria{
    QualityCriterion::kWeighted,
    QualityCriterion::kAlpha,
    QualityCriterion::kRadiusRatio,
    QualityCriterion::kInradiusSemiperimeter,
    QualityCriterion::kIncircleArea,
    QualityCriterion::kSemiperimeterProduct,
    QualityCriterion::kInradiusLongestEdge,
    QualityCriterion::kSize,
};

std::string name_of(QualityCriterion criterion) {
  return std::string(criterion_name(criterion));
}

Point transformed(Point p, double scale, Point shift) {
  return {p.x * scale + shift.x, p.y * scale + shift.y};
}

double distance(Point p, Point q) {
  return std::hypot(q.x - p.x, q.y - p.y);
}

// --- coefficients ------------------------------------------------------------------------------

TEST(ShapeQuality, EquilateralScoresOneForEveryCriterion) {
  const Point a{0, 0};
  const Point b{1, 0};
  const Point c{0.5, kSqrt3 / 2};
  for (const double scale : {1.0, 1e-3, 250.0}) {
    for (const Point shift : {Point{0, 0}, Point{-3.5, 12.25}}) {
      const Point p = transformed(a, scale, shift);
      const Point q = transformed(b, scale, shift);
      const Point r = transformed(c, scale, shift);
      for (const QualityCriterion criterion : kShapeCriteria) {
        EXPECT_NEAR(shape_quality(criterion, p, q, r), 1.0, 1e-12)
            << name_of(criterion) << " scale " << scale;
      }
      EXPECT_NEAR(alpha_quality(p, q, r), 1.0, 1e-12);
      EXPECT_NEAR(min_angle_degrees(p, q, r), 60.0, 1e-10);
      EXPECT_NEAR(max_angle_degrees(p, q, r), 60.0, 1e-10);
    }
  }
}

TEST(ShapeQuality, DegenerateAndClockwiseScoreZero) {
  const std::vector<std::array<Point, 3>> triangles{
      {Point{0, 0}, Point{1, 1}, Point{3, 3}},  // collinear
      {Point{2, 5}, Point{2, 5}, Point{2, 5}},  // one point
      {Point{0, 0}, Point{1, 0}, Point{1, 0}},  // two coincide
      {Point{0, 0}, Point{0, 1}, Point{1, 0}},  // clockwise
  };
  for (const auto& [a, b, c] : triangles) {
    for (const QualityCriterion criterion : kShapeCriteria) {
      EXPECT_EQ(shape_quality(criterion, a, b, c), 0.0) << name_of(criterion);
    }
    EXPECT_EQ(alpha_quality(a, b, c), 0.0);
    EXPECT_EQ(weighted_quality(a, b, c, 1, 1, 1), std::numeric_limits<double>::infinity());
  }
}

TEST(ShapeQuality, ExactlyCollinearPointsScoreZeroWhereRoundingSaysCounterClockwise) {
  // On the line y = 3x; each x has a 51-bit significand, so 3x is exact.
  const auto on_line = [](double x) { return Point{x, 3.0 * x}; };
  const Point a = on_line(6.722972002987319);
  const Point b = on_line(0.555819876596833);
  const Point c = on_line(0.8287687260012273);
  ASSERT_EQ(orient2d(a, b, c), Sign::kZero);
  ASSERT_GT(signed_area(a, b, c), 0.0);  // the rounded cross product misjudges them
  for (const QualityCriterion criterion : kShapeCriteria) {
    EXPECT_EQ(shape_quality(criterion, a, b, c), 0.0) << name_of(criterion);
  }
  EXPECT_EQ(weighted_quality(a, b, c, 1, 1, 1), std::numeric_limits<double>::infinity());
}

TEST(ShapeQuality, BetterShapedIsoscelesTrianglesScoreHigher) {
  // Base (0, 0)-(1, 0), apex (0.5, h): the best shape is at h = sqrt(3) / 2; flatter and taller
  // triangles are worse the further h is from it.
  std::vector<double> heights;
  for (double h = 0.02; h < kSqrt3 / 2; h += 0.02) heights.push_back(h);
  heights.push_back(kSqrt3 / 2);
  for (double h = 0.9; h < 20.0; h *= 1.2) heights.push_back(h);
  for (const QualityCriterion criterion : kShapeCriteria) {
    double previous = -1.0;
    bool rising = true;
    for (const double h : heights) {
      const double q = shape_quality(criterion, {0, 0}, {1, 0}, {0.5, h});
      EXPECT_GT(q, 0.0);
      EXPECT_LE(q, 1.0 + 1e-12);
      if (rising) {
        EXPECT_GT(q, previous) << name_of(criterion) << " h " << h;
      } else {
        EXPECT_LT(q, previous) << name_of(criterion) << " h " << h;
      }
      rising = h < kSqrt3 / 2;
      previous = q;
    }
  }
}

TEST(ShapeQuality, RightIsoscelesTriangleHasHandComputedValues) {
  // Legs 1, hypotenuse sqrt(2): area 1/2, semiperimeter p = 1 + sqrt(2)/2,
  // inradius r = 1 - sqrt(2)/2, circumradius R = sqrt(2)/2.
  const Point a{0, 0};
  const Point b{1, 0};
  const Point c{0, 1};
  const double p = 1 + kSqrt2 / 2;
  const double r = 1 - kSqrt2 / 2;
  const double big_r = kSqrt2 / 2;
  const double area = 0.5;
  EXPECT_NEAR(alpha_quality(a, b, c), 2 * kSqrt3 * 1 / (1 + 1 + 2), 1e-15);
  EXPECT_NEAR(shape_quality(QualityCriterion::kAlpha, a, b, c), kSqrt3 / 2, 1e-15);
  EXPECT_NEAR(shape_quality(QualityCriterion::kRadiusRatio, a, b, c), 2 * r / big_r, 1e-15);
  EXPECT_NEAR(shape_quality(QualityCriterion::kRadiusRatio, a, b, c), 2 * kSqrt2 - 2, 1e-15);
  EXPECT_NEAR(shape_quality(QualityCriterion::kInradiusSemiperimeter, a, b, c), 3 * kSqrt3 * r / p,
              1e-15);
  EXPECT_NEAR(shape_quality(QualityCriterion::kIncircleArea, a, b, c),
              3 * kSqrt3 / kPi * kPi * r * r / area, 1e-15);
  // (p - a)(p - b)(p - c) with the hypotenuse and the two legs.
  EXPECT_NEAR(shape_quality(QualityCriterion::kSemiperimeterProduct, a, b, c),
              27 * (p - kSqrt2) * (p - 1) * (p - 1) / (p * p * p), 1e-15);
  EXPECT_NEAR(shape_quality(QualityCriterion::kInradiusLongestEdge, a, b, c),
              2 * kSqrt3 * r / kSqrt2, 1e-15);
  EXPECT_NEAR(shape_quality(QualityCriterion::kInradiusLongestEdge, a, b, c), kSqrt3 * (kSqrt2 - 1),
              1e-15);
}

TEST(ShapeQuality, InvariantUnderScalingTranslationAndVertexRotation) {
  const Point a{0.3, 0.1};
  const Point b{1.7, 0.4};
  const Point c{0.9, 1.3};
  for (const QualityCriterion criterion : kShapeCriteria) {
    const double q = shape_quality(criterion, a, b, c);
    ASSERT_GT(q, 0.1);
    EXPECT_NEAR(shape_quality(criterion, b, c, a), q, 1e-14 * q) << name_of(criterion);
    EXPECT_NEAR(shape_quality(criterion, c, a, b), q, 1e-14 * q) << name_of(criterion);
    for (const double scale : {1e-6, 0.5, 3.0, 1e5}) {
      for (const Point shift : {Point{0, 0}, Point{1e3, -5e2}, Point{-7.25, 0.125}}) {
        const double moved =
            shape_quality(criterion, transformed(a, scale, shift), transformed(b, scale, shift),
                          transformed(c, scale, shift));
        // A shift much larger than the triangle costs the digits it rounds away.
        const double tolerance = 1e-14 + 1e-15 * distance({}, shift) / scale;
        EXPECT_NEAR(moved, q, tolerance * q) << name_of(criterion) << " scale " << scale;
      }
    }
    // Products of three edge lengths would underflow or overflow at these scales.
    for (const double scale : {1e-120, 1e120}) {
      const double moved = shape_quality(criterion, transformed(a, scale, {}),
                                         transformed(b, scale, {}), transformed(c, scale, {}));
      EXPECT_NEAR(moved, q, 1e-14 * q) << name_of(criterion) << " scale " << scale;
    }
  }
}

TEST(ShapeQuality, WeightedAndSizeAreNotShapeCoefficients) {
  for (const QualityCriterion criterion : {QualityCriterion::kWeighted, QualityCriterion::kSize}) {
    try {
      (void)shape_quality(criterion, {0, 0}, {1, 0}, {0, 1});
      ADD_FAILURE() << "no error for " << name_of(criterion);
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), ErrorCode::kInternal);
      EXPECT_NE(std::string(error.what()).find(name_of(criterion)), std::string::npos);
    }
  }
}

TEST(WeightedQuality, IsSquaredGeometricMeanWeightOverArea) {
  // Right isosceles triangle of area 1/2; G = cbrt(1 * 8 * 27) = 6.
  EXPECT_NEAR(weighted_quality({0, 0}, {1, 0}, {0, 1}, 1, 8, 27), 36 / 0.5, 1e-12);
  const Point a{0.2, -0.4};
  const Point b{3.1, 0.5};
  const Point c{1.0, 2.2};
  const double area = signed_area(a, b, c);
  const double expected = std::pow(0.5 * 2.0 * 0.02, 2.0 / 3.0) / area;
  EXPECT_NEAR(weighted_quality(a, b, c, 0.5, 2.0, 0.02), expected, 1e-13 * expected);
  // Extreme weights whose product would underflow.
  const double tiny = 1e-200;
  const double g = 1e-200;
  EXPECT_NEAR(weighted_quality({0, 0}, {1, 0}, {0, 1}, tiny, tiny, tiny), g * g / 0.5,
              1e-12 * g * g);
}

TEST(Measurements, SignedAreaIsPositiveCounterClockwise) {
  EXPECT_DOUBLE_EQ(signed_area({0, 0}, {2, 0}, {0, 3}), 3.0);
  EXPECT_DOUBLE_EQ(signed_area({0, 0}, {0, 3}, {2, 0}), -3.0);
  EXPECT_DOUBLE_EQ(signed_area({1, 1}, {2, 2}, {4, 4}), 0.0);
}

TEST(Measurements, AnglesOfA30_60_90Triangle) {
  const Point a{0, 0};       // 90 degrees
  const Point b{kSqrt3, 0};  // 30 degrees
  const Point c{0, 1};       // 60 degrees
  EXPECT_NEAR(min_angle_degrees(a, b, c), 30.0, 1e-12);
  EXPECT_NEAR(max_angle_degrees(a, b, c), 90.0, 1e-12);
  EXPECT_NEAR(min_angle_degrees(c, a, b), 30.0, 1e-12);
  EXPECT_NEAR(max_angle_degrees(b, c, a), 90.0, 1e-12);
  // Angles are geometric: the clockwise order measures the same.
  EXPECT_NEAR(min_angle_degrees(a, c, b), 30.0, 1e-12);
  EXPECT_NEAR(max_angle_degrees(a, c, b), 90.0, 1e-12);
}

TEST(Measurements, AnglesOfNeedlesKeepTheirRelativeAccuracy) {
  // Apex angle 2 atan(1e-9 / 1) at (0, 0) of the isosceles needle (0,0), (1,-1e-9), (1,1e-9).
  const double expected = 2.0 * std::atan(1e-9) * 180.0 / kPi;
  EXPECT_NEAR(min_angle_degrees({0, 0}, {1, -1e-9}, {1, 1e-9}), expected, 1e-12 * expected);
  EXPECT_NEAR(max_angle_degrees({-1, 0}, {1, 0}, {0, 1e-9}), 180.0 - 2 * 1e-9 * 180.0 / kPi, 1e-12);
  EXPECT_EQ(min_angle_degrees({0, 0}, {1, 1}, {3, 3}), 0.0);
  EXPECT_EQ(max_angle_degrees({0, 0}, {1, 1}, {3, 3}), 180.0);
}

TEST(Measurements, CircumcentreOfARightTriangleIsTheHypotenuseMidpoint) {
  const Point centre = circumcentre({0, 0}, {2, 0}, {0, 2});
  EXPECT_DOUBLE_EQ(centre.x, 1.0);
  EXPECT_DOUBLE_EQ(centre.y, 1.0);
}

TEST(Measurements, CircumcentreIsEquidistantFromTheVertices) {
  const std::vector<Point> unit = testing::random_points(3000, 17);
  for (const double offset : {0.0, 1e6}) {
    double worst = 0.0;
    int measured = 0;
    for (std::size_t k = 0; k + 2 < unit.size(); k += 3) {
      Point a = unit[k];
      Point b = unit[k + 1];
      Point c = unit[k + 2];
      if (orient2d(a, b, c) == Sign::kNegative) std::swap(b, c);
      // Needles have circumcentres that no formula places accurately from rounded inputs.
      if (alpha_quality(a, b, c) < 0.05) continue;
      a = {a.x + offset, a.y - offset};
      b = {b.x + offset, b.y - offset};
      c = {c.x + offset, c.y - offset};
      const Point centre = circumcentre(a, b, c);
      const double da = distance(centre, a);
      const double db = distance(centre, b);
      const double dc = distance(centre, c);
      const double spread = std::max({da, db, dc}) - std::min({da, db, dc});
      worst = std::max(worst, spread / da);
      ++measured;
    }
    EXPECT_GT(measured, 800);
    // At offset 1e6 the result itself is rounded to about 1e-10; a formula in absolute
    // coordinates would lose about twelve digits there instead.
    EXPECT_LT(worst, offset == 0.0 ? 1e-13 : 1e-8) << "offset " << offset;
  }
}

TEST(Criteria, NamesRoundTrip) {
  const std::array<std::string_view, 8> names{"weighted",
                                              "alpha",
                                              "radius-ratio",
                                              "inradius-semiperimeter",
                                              "incircle-area",
                                              "semiperimeter-product",
                                              "inradius-longest-edge",
                                              "size"};
  for (std::size_t k = 0; k < kAllCriteria.size(); ++k) {
    EXPECT_EQ(criterion_name(kAllCriteria[k]), names[k]);
    EXPECT_EQ(parse_criterion(names[k]), kAllCriteria[k]);
  }
}

TEST(Criteria, UnknownNameListsTheAcceptedOnes) {
  try {
    (void)parse_criterion("Alpha");
    FAIL() << "accepted an unknown name";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kInvalidInput);
    const std::string message = error.what();
    EXPECT_NE(message.find("'Alpha'"), std::string::npos) << message;
    for (const QualityCriterion criterion : kAllCriteria) {
      EXPECT_NE(message.find(name_of(criterion)), std::string::npos) << message;
    }
  }
}

// --- spacing grid ------------------------------------------------------------------------------

struct Boundary {
  std::vector<Point> points;
  std::vector<std::array<std::uint32_t, 2>> edges;

  void add_loop(const std::vector<Point>& loop) {
    const auto first = static_cast<std::uint32_t>(points.size());
    const auto n = static_cast<std::uint32_t>(loop.size());
    points.insert(points.end(), loop.begin(), loop.end());
    for (std::uint32_t k = 0; k < n; ++k) edges.push_back({first + k, first + (k + 1) % n});
  }
};

// The square [low, high]^2 counter-clockwise with `per_side` equal edges on each side.
std::vector<Point> square_loop(double low, double high, int per_side) {
  std::vector<Point> loop;
  const double step = (high - low) / per_side;
  for (int k = 0; k < per_side; ++k) loop.push_back({low + k * step, low});
  for (int k = 0; k < per_side; ++k) loop.push_back({high, low + k * step});
  for (int k = 0; k < per_side; ++k) loop.push_back({high - k * step, high});
  for (int k = 0; k < per_side; ++k) loop.push_back({low, high - k * step});
  return loop;
}

std::vector<Point> circle_loop(double radius, int count) {
  std::vector<Point> loop;
  for (int k = 0; k < count; ++k) {
    const double angle = 2 * kPi * k / count;
    loop.push_back({radius * std::cos(angle), radius * std::sin(angle)});
  }
  return loop;
}

double area_of(double length) {
  return kSqrt3 / 4 * length * length;
}

// The edge length a requested area stands for.
double length_of(double area) {
  return std::sqrt(area / (kSqrt3 / 4));
}

TEST(SpacingGrid, UniformBoundaryGivesUniformRequest) {
  Boundary boundary;
  boundary.add_loop(square_loop(0, 10, 10));
  const SpacingGrid grid(boundary.points, boundary.edges);
  EXPECT_FALSE(grid.empty());
  EXPECT_DOUBLE_EQ(grid.cell_size(), 1.0);
  const double expected = area_of(1.0);
  for (double y = -3; y <= 13; y += 0.37) {
    for (double x = -3; x <= 13; x += 0.41) {
      EXPECT_NEAR(grid.requested_area({x, y}), expected, 0.01 * expected) << x << " " << y;
    }
  }
  EXPECT_NEAR(grid.requested_area({1, 1}, {4, 2}, {2, 5}), expected, 0.01 * expected);
}

TEST(SpacingGrid, TriangleRequestIsTheCentroidRequest) {
  Boundary boundary;
  boundary.add_loop(square_loop(-1, 1, 40));
  boundary.add_loop(square_loop(-10, 10, 10));
  const SpacingGrid grid(boundary.points, boundary.edges);
  const Point a{2.0, 1.0};
  const Point b{6.5, 1.5};
  const Point c{3.0, 5.5};
  EXPECT_DOUBLE_EQ(grid.requested_area(a, b, c), grid.requested_area({11.5 / 3, 8.0 / 3}));
}

TEST(SpacingGrid, RequestNearABoundaryEdgeIsItsEquilateralArea) {
  // Square [0, 8]^2: bottom edges of length 1, right 2, top 4, left 8. Points on an edge, more
  // than a cell away from any edge of another length, read that edge's value.
  Boundary boundary;
  std::vector<Point> loop;
  for (int k = 0; k < 8; ++k) loop.push_back({double(k), 0});
  for (int k = 0; k < 4; ++k) loop.push_back({8, 2.0 * k});
  for (int k = 0; k < 2; ++k) loop.push_back({8 - 4.0 * k, 8});
  loop.push_back({0, 8});
  boundary.add_loop(loop);
  const SpacingGrid grid(boundary.points, boundary.edges);
  ASSERT_DOUBLE_EQ(grid.cell_size(), 1.0);
  const std::vector<std::pair<Point, double>> probes{
      {{3.5, 0.0}, 1.0}, {{5.2, 0.0}, 1.0}, {{8.0, 3.0}, 2.0}, {{8.0, 4.6}, 2.0},
      {{2.0, 8.0}, 4.0}, {{5.5, 8.0}, 4.0}, {{0.0, 4.0}, 8.0}, {{0.0, 4.5}, 8.0},
  };
  for (const auto& [p, length] : probes) {
    EXPECT_NEAR(grid.requested_area(p), area_of(length), 1e-12 * area_of(length))
        << p.x << " " << p.y;
  }
  // Inside, the request lies between the extremes of the boundary.
  for (double y = 0.5; y < 8; y += 0.5) {
    for (double x = 0.5; x < 8; x += 0.5) {
      const double area = grid.requested_area({x, y});
      EXPECT_GE(area, area_of(1.0) * (1 - 1e-12));
      EXPECT_LE(area, area_of(8.0) * (1 + 1e-12));
    }
  }
}

TEST(SpacingGrid, GradesFromAFineHoleToACoarseOuterBoundary) {
  Boundary boundary;
  boundary.add_loop(square_loop(-10, 10, 10));  // edges of length 2
  boundary.add_loop(square_loop(-1, 1, 20));    // hole, edges of length 0.1
  const SpacingGrid grid(boundary.points, boundary.edges);
  EXPECT_NEAR(grid.cell_size(), 0.1, 1e-12);

  const double at_hole = grid.requested_area({1.0, 0.0});
  const double midway = grid.requested_area({5.5, 0.0});
  const double at_outer = grid.requested_area({10.0, 0.0});
  EXPECT_NEAR(at_hole, area_of(0.1), 1e-12);
  EXPECT_NEAR(at_outer, area_of(2.0), 1e-12);
  EXPECT_LT(at_hole, midway);
  EXPECT_LT(midway, at_outer);
  // Along rays from the hole to the outer boundary the request never falls by more than what
  // the iterative solution leaves.
  const std::vector<std::pair<Point, Point>> rays{{{1.05, 0}, {9.95, 0}},
                                                  {{0, -1.05}, {0, -9.95}},
                                                  {{1.05, 1.05}, {9.95, 9.95}},
                                                  {{-1.05, 0.5}, {-9.95, 3.0}}};
  for (const auto& [from, to] : rays) {
    double previous = 0.0;
    for (int s = 0; s <= 100; ++s) {
      const double t = s / 100.0;
      const double area =
          grid.requested_area({from.x + t * (to.x - from.x), from.y + t * (to.y - from.y)});
      EXPECT_GE(area, previous * (1 - 1e-3)) << from.x << " " << from.y << " t " << t;
      previous = area;
    }
  }
}

TEST(SpacingGrid, InteriorRequestIsHarmonicBetweenConcentricCircles) {
  // Lengths h1 on the circle of radius r1 and h2 on radius r2: the harmonic interpolation is
  // h(r) = h1 + (h2 - h1) ln(r / r1) / ln(r2 / r1). The grid fixes the nodes up to a cell from
  // each circle, which moves them by a few percent of r1 here.
  const double r1 = 1.0;
  const double r2 = 4.0;
  const int count = 200;
  Boundary boundary;
  boundary.add_loop(circle_loop(r1, count));
  boundary.add_loop(circle_loop(r2, count));
  const double h1 = 2 * r1 * std::sin(kPi / count);
  const double h2 = 2 * r2 * std::sin(kPi / count);
  const SpacingGrid grid(boundary.points, boundary.edges);
  EXPECT_NEAR(grid.cell_size(), h1, 1e-12);
  for (const double r : {1.5, 2.0, 3.0}) {
    const double expected = h1 + (h2 - h1) * std::log(r / r1) / std::log(r2 / r1);
    for (const double angle : {0.1, 1.3, 2.9, 4.4}) {
      const double h = length_of(grid.requested_area({r * std::cos(angle), r * std::sin(angle)}));
      EXPECT_NEAR(h, expected, 0.03 * expected) << "r " << r << " angle " << angle;
    }
  }
}

TEST(SpacingGrid, MillionNodeGridIsHarmonicToo) {
  // The default cap, about a million nodes: cell 1 on a box of 1000.
  const double r1 = 50.0;
  const double r2 = 500.0;
  Boundary boundary;
  boundary.add_loop(circle_loop(r1, 314));
  boundary.add_loop(circle_loop(r2, 314));
  const double h1 = 2 * r1 * std::sin(kPi / 314);
  const double h2 = 2 * r2 * std::sin(kPi / 314);
  const SpacingGrid grid(boundary.points, boundary.edges);
  EXPECT_LE(grid.columns() * grid.rows(), SpacingGrid::Options{}.max_cells);
  EXPECT_GT(grid.columns() * grid.rows(), 1'000'000u);
  for (const double r : {100.0, 200.0, 350.0}) {
    const double expected = h1 + (h2 - h1) * std::log(r / r1) / std::log(r2 / r1);
    for (const double angle : {0.2, 2.5, 4.0}) {
      const double h = length_of(grid.requested_area({r * std::cos(angle), r * std::sin(angle)}));
      EXPECT_NEAR(h, expected, 0.03 * expected) << "r " << r << " angle " << angle;
    }
  }
}

TEST(SpacingGrid, CellCountStaysWithinTheCap) {
  // One edge of 1e-3 among edges of 10: the cell size cannot follow the shortest edge.
  Boundary boundary;
  std::vector<Point> loop = square_loop(0, 100, 10);
  loop.insert(loop.begin() + 1, Point{1e-3, 0});
  boundary.add_loop(loop);
  for (const std::size_t cap : {9u, 10u, 100u, 10'000u, 250'000u}) {
    const SpacingGrid grid(boundary.points, boundary.edges, {.max_cells = cap});
    EXPECT_LE(grid.columns() * grid.rows(), cap);
    EXPECT_GT(grid.cell_size(), 1e-3);
    // The cell is the smallest that fits: a bit smaller and the grid would not.
    const double extent = 100.0;
    const double nodes_smaller = std::floor(extent / (grid.cell_size() * (1 - 1e-9))) + 3;
    EXPECT_GT(nodes_smaller * nodes_smaller, static_cast<double>(cap)) << cap;
    EXPECT_GT(grid.requested_area({50, 50}), 0.0);
  }
  // Within the cap, the cell is the shortest edge.
  Boundary plain;
  plain.add_loop(square_loop(0, 100, 10));
  EXPECT_DOUBLE_EQ(SpacingGrid(plain.points, plain.edges, {.max_cells = 10'000}).cell_size(), 10.0);
}

TEST(SpacingGrid, CollinearBoundariesGiveTheirLengthEverywhere) {
  // Bounding boxes of zero height and of zero width: single edges, on a grid too small for
  // coarser levels, and a chain of 300 unit edges, on a grid 303 nodes long and 3 high.
  std::vector<Boundary> boundaries(3);
  boundaries[0].points = {{0, 0}, {3, 0}};
  boundaries[1].points = {{0, 0}, {0, 3}};
  for (Boundary& boundary : boundaries) boundary.edges = {{0, 1}};
  for (std::uint32_t k = 0; k <= 300; ++k) {
    boundaries[2].points.push_back({static_cast<double>(k), 0});
    if (k > 0) boundaries[2].edges.push_back({k - 1, k});
  }
  for (const Boundary& boundary : boundaries) {
    const SpacingGrid grid(boundary.points, boundary.edges);
    const double length = distance(boundary.points[0], boundary.points[1]);
    EXPECT_GE(grid.columns(), 3u);
    EXPECT_GE(grid.rows(), 3u);
    for (const Point p :
         {boundary.points.front(), boundary.points.back(), Point{1, 1}, Point{-50, 70}}) {
      EXPECT_NEAR(grid.requested_area(p), area_of(length), 1e-9 * area_of(length));
    }
  }
}

TEST(SpacingGrid, RejectsBoundariesWithoutLengthAndBadInput) {
  const auto expect_invalid = [](const std::vector<Point>& points,
                                 const std::vector<std::array<std::uint32_t, 2>>& edges,
                                 std::size_t cap, const std::string& fragment) {
    try {
      const SpacingGrid grid(points, edges, {.max_cells = cap});
      ADD_FAILURE() << "accepted, expected an error with '" << fragment << "'";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), ErrorCode::kInvalidInput);
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  };
  const std::vector<Point> points{{0, 0}, {0, 0}, {1, 0}};
  expect_invalid(points, {}, 100, "positive length");
  expect_invalid(points, {{0, 1}, {1, 0}}, 100, "positive length");
  expect_invalid(points, {{0, 2}, {2, 3}}, 100, "vertex 3");
  expect_invalid({{0, 0}, {std::nan(""), 1}}, {{0, 1}}, 100, "non-finite");
  expect_invalid(points, {{0, 2}}, 8, "max_cells");
  EXPECT_TRUE(SpacingGrid().empty());
}

// --- statistics --------------------------------------------------------------------------------

TEST(QualityStats, TwoTrianglesMatchHandValues) {
  // T0 = A B C: right isosceles, right angle at C, area 1, alpha sqrt(3)/2, angles 45 45 90.
  // T1 = A D B: isosceles, area 2, squared edges 4, 5, 5, alpha 2 sqrt(3) 4 / 14,
  //      apex angle acos(0.6) = 53.13, base angles acos(1 / sqrt(5)) = 63.43.
  // E lies in no triangle.
  Mesh mesh;
  mesh.points = {{0, 0}, {2, 0}, {1, 1}, {1, -2}, {5, 5}};  // A B C D E
  mesh.triangles = {{0, 1, 2}, {0, 3, 1}};
  const QualityStats stats = quality_stats(mesh);
  EXPECT_EQ(stats.triangles, 2u);
  EXPECT_NEAR(stats.min_alpha, kSqrt3 / 2, 1e-15);
  EXPECT_NEAR(stats.mean_alpha, (kSqrt3 / 2 + 8 * kSqrt3 / 14) / 2, 1e-15);
  EXPECT_NEAR(stats.min_angle, 45.0, 1e-12);
  EXPECT_NEAR(stats.max_angle, 90.0, 1e-12);
  EXPECT_DOUBLE_EQ(stats.min_area, 1.0);
  EXPECT_DOUBLE_EQ(stats.max_area, 2.0);
  EXPECT_EQ(stats.min_angle_histogram, (std::array<std::size_t, 6>{0, 0, 0, 0, 1, 1}));
  // A and B have three neighbours (the shared edge A-B counted once), C and D two.
  EXPECT_EQ(stats.degree_histogram, (std::array<std::size_t, 12>{0, 0, 2, 2}));
}

TEST(QualityStats, HighDegreesShareTheLastBin) {
  // A fan of 13 triangles around the origin: centre degree 13, each rim vertex 3; every triangle
  // has its smallest angle, 360/13 = 27.7 degrees, at the centre.
  Mesh mesh;
  mesh.points.push_back({0, 0});
  for (const Point& p : circle_loop(1.0, 13)) mesh.points.push_back(p);
  for (VertexId k = 0; k < 13; ++k) mesh.triangles.push_back({0, 1 + k, 1 + (k + 1) % 13});
  const QualityStats stats = quality_stats(mesh);
  EXPECT_NEAR(stats.min_angle, 360.0 / 13, 1e-10);
  EXPECT_NEAR(stats.max_angle, (180.0 - 360.0 / 13) / 2, 1e-10);
  EXPECT_EQ(stats.min_angle_histogram, (std::array<std::size_t, 6>{0, 0, 13, 0, 0, 0}));
  std::array<std::size_t, 12> degrees{};
  degrees[3] = 13;
  degrees[11] = 1;
  EXPECT_EQ(stats.degree_histogram, degrees);
}

TEST(QualityStats, EmptyMeshAndBadVertexIds) {
  const QualityStats empty = quality_stats(Mesh{});
  EXPECT_EQ(empty.triangles, 0u);
  EXPECT_EQ(empty.min_alpha, 0.0);
  EXPECT_EQ(empty.degree_histogram, (std::array<std::size_t, 12>{}));
  Mesh bad;
  bad.points = {{0, 0}, {1, 0}, {0, 1}};
  bad.triangles = {{0, 1, 3}};
  try {
    (void)quality_stats(bad);
    FAIL() << "accepted a triangle naming a missing vertex";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kInvalidInput);
    EXPECT_NE(std::string(error.what()).find("vertex 3"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace planemesh
