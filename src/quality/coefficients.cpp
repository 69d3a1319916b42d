// Triangle quality coefficients (paper §5.2.1-5.2.2) and the measurements they are built from.
//
// Whether a triangle is degenerate or inverted is decided by the exact orientation predicate:
// collinear points whose rounded cross product is a tiny nonzero number still get 0, and no
// floating-point determinant is compared with zero. The value of a coefficient is then computed
// in floating point.
//
// Two identities are used on purpose. Heron's formula, S^2 = p (p - a)(p - b)(p - c), turns the
// semiperimeter product into 27 S^2 / p^4: forming p - a directly cancels catastrophically on
// needles, while S comes from a cross product of edge vectors that keeps its relative accuracy.
// And with r = S / p the incircle-area coefficient 3 sqrt(3) r^2 / S equals the
// inradius-semiperimeter one 3 sqrt(3) r / p (the semiperimeter product is its square); all are
// kept because the paper and the command line name them, and they rank the same way.
#include "planemesh/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "planemesh/error.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh {

namespace {

constexpr double kSqrt3 = std::numbers::sqrt3;

struct NamedCriterion {
  QualityCriterion criterion;
  std::string_view name;
};

constexpr std::array<NamedCriterion, 8> kCriteria{{
    {QualityCriterion::kWeighted, "weighted"},
    {QualityCriterion::kAlpha, "alpha"},
    {QualityCriterion::kRadiusRatio, "radius-ratio"},
    {QualityCriterion::kInradiusSemiperimeter, "inradius-semiperimeter"},
    {QualityCriterion::kIncircleArea, "incircle-area"},
    {QualityCriterion::kSemiperimeterProduct, "semiperimeter-product"},
    {QualityCriterion::kInradiusLongestEdge, "inradius-longest-edge"},
    {QualityCriterion::kSize, "size"},
}};

// (p - o) x (q - o) and (p - o) . (q - o).
double cross(const Point& o, const Point& p, const Point& q) {
  return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
}
double dot(const Point& o, const Point& p, const Point& q) {
  return (p.x - o.x) * (q.x - o.x) + (p.y - o.y) * (q.y - o.y);
}
double squared_distance(const Point& p, const Point& q) {
  const double dx = q.x - p.x;
  const double dy = q.y - p.y;
  return dx * dx + dy * dy;
}

bool counter_clockwise(const Point& a, const Point& b, const Point& c) {
  return orient2d(a, b, c) == Sign::kPositive;
}

// The inner angle at o of the triangle o, p, q, in radians. atan2 keeps full relative accuracy
// for angles near 0 and near pi, where acos of a normalised dot product loses half the digits.
double angle_at(const Point& o, const Point& p, const Point& q) {
  return std::atan2(std::abs(cross(o, p, q)), dot(o, p, q));
}

std::array<double, 3> angles(const Point& a, const Point& b, const Point& c) {
  return {angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)};
}

double to_degrees(double radians) {
  return radians * (180.0 / std::numbers::pi);
}

}  // namespace

std::string_view criterion_name(QualityCriterion criterion) {
  for (const NamedCriterion& entry : kCriteria) {
    if (entry.criterion == criterion) return entry.name;
  }
  throw Error(ErrorCode::kInternal, "criterion_name: invalid QualityCriterion value " +
                                        std::to_string(static_cast<int>(criterion)));
}

QualityCriterion parse_criterion(std::string_view name) {
  std::string accepted;
  for (const NamedCriterion& entry : kCriteria) {
    if (entry.name == name) return entry.criterion;
    if (!accepted.empty()) accepted += ", ";
    accepted += entry.name;
  }
  throw Error(ErrorCode::kInvalidInput, "unknown quality criterion '" + std::string(name) +
                                            "' (expected one of: " + accepted + ")");
}

double shape_quality(QualityCriterion criterion, const Point& a, const Point& b, const Point& c) {
  if (criterion == QualityCriterion::kWeighted || criterion == QualityCriterion::kSize) {
    throw Error(ErrorCode::kInternal, "shape_quality: '" + std::string(criterion_name(criterion)) +
                                          "' is not a shape coefficient");
  }
  if (criterion == QualityCriterion::kAlpha) return alpha_quality(a, b, c);
  if (!counter_clockwise(a, b, c)) return 0.0;

  // In units of the semiperimeter p, q = r / p = S / p^2 and l / p for the edge lengths, so that
  // no product of three lengths appears: it would underflow or overflow long before the squares
  // in the area and the lengths do.
  const double la = std::sqrt(squared_distance(b, c));
  const double lb = std::sqrt(squared_distance(c, a));
  const double lc = std::sqrt(squared_distance(a, b));
  const double p = 0.5 * (la + lb + lc);
  const double q = std::abs(signed_area(a, b, c)) / p / p;

  switch (criterion) {
    case QualityCriterion::kRadiusRatio:  // 2 r / R with R = la lb lc / (4 S)
      return 8.0 * q * q / ((la / p) * (lb / p) * (lc / p));
    case QualityCriterion::kInradiusSemiperimeter:
      return 3.0 * kSqrt3 * q;
    case QualityCriterion::kIncircleArea:  // pi r^2 / S = pi q
      return 3.0 * kSqrt3 / std::numbers::pi * (std::numbers::pi * q);
    case QualityCriterion::kSemiperimeterProduct:  // (p - a)(p - b)(p - c) = S^2 / p
      return 27.0 * q * q;
    case QualityCriterion::kInradiusLongestEdge:
      return 2.0 * kSqrt3 * q / (std::max({la, lb, lc}) / p);
    default:
      break;
  }
  throw Error(ErrorCode::kInternal, "shape_quality: invalid QualityCriterion value " +
                                        std::to_string(static_cast<int>(criterion)));
}

double alpha_quality(const Point& a, const Point& b, const Point& c) {
  if (!counter_clockwise(a, b, c)) return 0.0;
  const double squares = squared_distance(c, a) + squared_distance(a, b) + squared_distance(b, c);
  return 2.0 * kSqrt3 * std::abs(cross(c, a, b)) / squares;
}

double weighted_quality(const Point& a, const Point& b, const Point& c, double wa, double wb,
                        double wc) {
  if (!counter_clockwise(a, b, c)) return std::numeric_limits<double>::infinity();
  // The cube root of each weight rather than of their product: the product of three extreme
  // weights can overflow or underflow where G itself is representable. The weights are first
  // divided by 2^e, e the exponent of the largest: the cube root of 2^k w is no exact image of
  // the cube root of w unless 3 divides k, and the quality must not depend on the unit of length
  // (a domain scaled by a power of two is refined into the scaled mesh).
  const double largest = std::max({wa, wb, wc});
  const int e = largest > 0.0 && std::isfinite(largest) ? std::ilogb(largest) : 0;
  const double g =
      std::cbrt(std::ldexp(wa, -e)) * std::cbrt(std::ldexp(wb, -e)) * std::cbrt(std::ldexp(wc, -e));
  return std::ldexp(g * g, 2 * e) / std::abs(signed_area(a, b, c));
}

double signed_area(const Point& a, const Point& b, const Point& c) {
  return 0.5 * cross(a, b, c);
}

double min_angle_degrees(const Point& a, const Point& b, const Point& c) {
  const std::array<double, 3> inner = angles(a, b, c);
  return to_degrees(std::min({inner[0], inner[1], inner[2]}));
}

double max_angle_degrees(const Point& a, const Point& b, const Point& c) {
  const std::array<double, 3> inner = angles(a, b, c);
  return to_degrees(std::max({inner[0], inner[1], inner[2]}));
}

Point circumcentre(const Point& a, const Point& b, const Point& c) {
  // Solved relative to the vertex opposite the longest edge, which has the largest angle and
  // hence the largest sine of all three: the rounding error of the cross product in the
  // denominator, relative to the cross product itself, is about eps / sin(angle at the origin).
  // Working relative to a vertex also keeps the error independent of how far the triangle lies
  // from the coordinate origin.
  const std::array<Point, 3> v{a, b, c};
  const std::array<double, 3> opposite{squared_distance(b, c), squared_distance(c, a),
                                       squared_distance(a, b)};
  int o = 0;
  if (opposite[1] > opposite[o]) o = 1;
  if (opposite[2] > opposite[o]) o = 2;
  const Point& origin = v[o];
  const Point& p = v[(o + 1) % 3];
  const Point& q = v[(o + 2) % 3];
  const double px = p.x - origin.x;
  const double py = p.y - origin.y;
  const double qx = q.x - origin.x;
  const double qy = q.y - origin.y;
  const double p2 = px * px + py * py;
  const double q2 = qx * qx + qy * qy;
  const double denominator = 2.0 * (px * qy - py * qx);
  return {origin.x + (qy * p2 - py * q2) / denominator,
          origin.y + (px * q2 - qx * p2) / denominator};
}

}  // namespace planemesh
