// The generic curve algorithms, written once against the CurveKind interface.
//
// A Curve is its kind's curve plus the linear end correction (1 - s) d0 + s d1 that puts its
// ends exactly on the vertices. Three tools do all the work:
//  - control hulls: every piece between two breakpoints is enclosed by the convex hull of a few
//    computed points (the kind's points, moved by the linear correction);
//  - branch and bound over pieces for the maximum of a convex function along the curve (the
//    maximum over a hull is attained at one of its points, so each piece has a cheap upper
//    bound, and splitting a piece shrinks the bound quadratically) -- used for bounding boxes and
//    chord deviations, and for the deviation test that drives the flattening;
//  - adaptive Gauss-Legendre quadrature for lengths and areas, piece by piece, since a spline is
//    smooth only between its knots.
#include "planemesh/curve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "domain/curve_kinds.hpp"
#include "domain/format.hpp"
#include "planemesh/error.hpp"

namespace planemesh {

namespace detail {

struct CurveState {
  Point start{};
  Point end{};
  std::unique_ptr<CurveKind> kind;
  Point gap_start{};  // start - kind point at 0
  Point gap_end{};    // end - kind point at 1
  std::vector<double> breaks;
  std::vector<double> cumulative;  // arc length from 0 to each breakpoint
  double size = 0.0;               // diagonal of the box of all initial hull points
};

}  // namespace detail

namespace {

using detail::CurveState;

constexpr int kMaxBranchIterations = 4000;
constexpr int kMaxQuadratureDepth = 16;

Point correction(const CurveState& c, double s) {
  return {(1.0 - s) * c.gap_start.x + s * c.gap_end.x, (1.0 - s) * c.gap_start.y + s * c.gap_end.y};
}

Point point_at(const CurveState& c, double s) {
  if (s <= 0.0) return c.start;
  if (s >= 1.0) return c.end;
  const Point p = c.kind->point(s);
  const Point d = correction(c, s);
  return {p.x + d.x, p.y + d.y};
}

Point derivative_at(const CurveState& c, double s) {
  const Point d = c.kind->derivative(s);
  return {d.x + c.gap_end.x - c.gap_start.x, d.y + c.gap_end.y - c.gap_start.y};
}

// The kind's hull points, each moved by the correction at its own share of the piece: for the
// Bezier points of a spline piece these are exactly the Bezier points of the corrected curve (a
// linear function's Bernstein coefficients are its values at equally spaced parameters); for the
// apex of a conic piece the error is of the order of the rounding that made the correction.
std::vector<Point> hull_of(const CurveState& c, double s0, double s1) {
  std::vector<Point> points = c.kind->control_hull(s0, s1);
  const std::size_t last = points.size() - 1;
  for (std::size_t i = 1; i < last; ++i) {
    const double s = s0 + (s1 - s0) * static_cast<double>(i) / static_cast<double>(last);
    const Point d = correction(c, s);
    points[i] = {points[i].x + d.x, points[i].y + d.y};
  }
  points.front() = point_at(c, s0);
  points.back() = point_at(c, s1);
  return points;
}

// Calls f(a, b) for each non-empty intersection of [s0, s1] with a breakpoint interval.
template <class F>
void for_each_span(const CurveState& c, double s0, double s1, const F& f) {
  for (std::size_t i = 0; i + 1 < c.breaks.size(); ++i) {
    const double a = std::max(s0, c.breaks[i]);
    const double b = std::min(s1, c.breaks[i + 1]);
    if (a < b) f(a, b);
  }
}

struct GaussLegendre {
  static constexpr int kOrder = 10;
  std::array<double, kOrder> nodes{};
  std::array<double, kOrder> weights{};
};

// The rule's nodes are the roots of the Legendre polynomial, found by Newton's method.
const GaussLegendre& gauss_legendre() {
  static const GaussLegendre rule = [] {
    GaussLegendre r;
    constexpr int n = GaussLegendre::kOrder;
    for (int i = 0; i < n; ++i) {
      double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double slope = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0;
        double p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        slope = n * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / slope;
        x -= step;
        if (std::abs(step) < 1e-16) break;
      }
      r.nodes[static_cast<std::size_t>(i)] = x;
      r.weights[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * slope * slope);
    }
    return r;
  }();
  return rule;
}

template <class F>
double gauss(const F& f, double a, double b) {
  const GaussLegendre& rule = gauss_legendre();
  const double half = 0.5 * (b - a);
  const double middle = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < GaussLegendre::kOrder; ++i) {
    const auto k = static_cast<std::size_t>(i);
    sum += rule.weights[k] * f(middle + half * rule.nodes[k]);
  }
  return sum * half;
}

// Splits until the two halves agree with the whole within the tolerance (halved per level).
template <class F>
double adaptive(const F& f, double a, double b, double whole, double tolerance, int depth) {
  const double middle = 0.5 * (a + b);
  const double left = gauss(f, a, middle);
  const double right = gauss(f, middle, b);
  if (depth <= 0 || std::abs(left + right - whole) <= tolerance) return left + right;
  return adaptive(f, a, middle, left, 0.5 * tolerance, depth - 1) +
         adaptive(f, middle, b, right, 0.5 * tolerance, depth - 1);
}

double span_length(const CurveState& c, double a, double b) {
  if (const auto speed = c.kind->constant_speed()) return *speed * (b - a);
  const auto f = [&c](double s) {
    const Point d = derivative_at(c, s);
    return std::hypot(d.x, d.y);
  };
  const double whole = gauss(f, a, b);
  return adaptive(f, a, b, whole, 1e-14 * whole, kMaxQuadratureDepth);
}

double length_between(const CurveState& c, double s0, double s1) {
  double total = 0.0;
  for_each_span(c, s0, s1, [&](double a, double b) { total += span_length(c, a, b); });
  return total;
}

// An upper bound of the maximum of the convex function `value` along the curve on [s0, s1],
// within relative * best + absolute of the true maximum.
template <class Value>
double maximize(const CurveState& c, double s0, double s1, const Value& value, double relative,
                double absolute) {
  struct Piece {
    double a;
    double b;
    double upper;
    bool operator<(const Piece& other) const { return upper < other.upper; }
  };
  std::priority_queue<Piece> queue;
  double best = -std::numeric_limits<double>::infinity();
  const auto push = [&](double a, double b) {
    double upper = -std::numeric_limits<double>::infinity();
    for (const Point p : hull_of(c, a, b)) upper = std::max(upper, value(p));
    queue.push({a, b, upper});
  };
  for_each_span(c, s0, s1, [&](double a, double b) {
    best = std::max({best, value(point_at(c, a)), value(point_at(c, b))});
    push(a, b);
  });
  for (int iteration = 0; !queue.empty(); ++iteration) {
    const Piece top = queue.top();
    const double middle = 0.5 * (top.a + top.b);
    if (top.upper <= best + relative * std::abs(best) + absolute ||
        iteration >= kMaxBranchIterations || !(top.a < middle && middle < top.b)) {
      return std::max(best, top.upper);
    }
    queue.pop();
    best = std::max(best, value(point_at(c, middle)));
    push(top.a, middle);
    push(middle, top.b);
  }
  return best;
}

// How far the points of a control hull may be from the chord between its first and last point.
double hull_deviation(const std::vector<Point>& hull) {
  double result = 0.0;
  for (const Point p : hull) {
    result = std::max(result, distance_to_segment(p, hull.front(), hull.back()));
  }
  return result;
}

}  // namespace

Curve::Curve(Point start, Point end, const EdgeShape& shape) {
  if (auto problem = check_curve(start, end, shape);
      problem && problem->kind == CurveProblem::Kind::kMalformed) {
    throw Error(ErrorCode::kInvalidInput,
                std::string("cannot build the ") + shape_name(shape) + ": " + problem->message);
  }
  auto state = std::make_shared<detail::CurveState>();
  state->start = start;
  state->end = end;
  state->kind = detail::make_curve_kind(start, end, shape);
  const Point first = state->kind->point(0.0);
  const Point last = state->kind->point(1.0);
  state->gap_start = {start.x - first.x, start.y - first.y};
  state->gap_end = {end.x - last.x, end.y - last.y};
  state->breaks = state->kind->breakpoints();
  BoundingBox box{start, start};
  double total = 0.0;
  state->cumulative.reserve(state->breaks.size());
  state->cumulative.push_back(0.0);
  for (std::size_t i = 0; i + 1 < state->breaks.size(); ++i) {
    const double a = state->breaks[i];
    const double b = state->breaks[i + 1];
    const auto grow = [&box](Point p) {
      box = {{std::min(box.min.x, p.x), std::min(box.min.y, p.y)},
             {std::max(box.max.x, p.x), std::max(box.max.y, p.y)}};
    };
    // A segment's hull is its two ends: no need to build it for each of a million edges.
    if (state->kind->is_straight()) {
      grow(start);
      grow(end);
    } else {
      for (const Point p : hull_of(*state, a, b)) grow(p);
    }
    total += span_length(*state, a, b);
    state->cumulative.push_back(total);
  }
  state->size = std::hypot(box.width(), box.height());
  state_ = std::move(state);
}

Point Curve::start() const {
  return state_->start;
}
Point Curve::end() const {
  return state_->end;
}
bool Curve::is_straight() const {
  return state_->kind->is_straight();
}
Point Curve::point(double s) const {
  return point_at(*state_, s);
}
Point Curve::derivative(double s) const {
  return derivative_at(*state_, s);
}
Point Curve::second_derivative(double s) const {
  return state_->kind->second_derivative(s);
}

double Curve::curvature(double s) const {
  const Point d = derivative(s);
  const Point dd = second_derivative(s);
  const double speed = std::hypot(d.x, d.y);
  if (speed == 0.0) return 0.0;
  return (d.x * dd.y - d.y * dd.x) / (speed * speed * speed);
}

double Curve::length() const {
  return state_->cumulative.back();
}

double Curve::length(double s0, double s1) const {
  s0 = std::clamp(s0, 0.0, 1.0);
  s1 = std::clamp(s1, 0.0, 1.0);
  if (s1 <= s0) return 0.0;
  return length_between(*state_, s0, s1);
}

double Curve::parameter_at_length(double arc_length) const {
  const CurveState& c = *state_;
  const double total = length();
  if (!(arc_length > 0.0)) return 0.0;
  if (arc_length >= total) return 1.0;
  if (c.kind->constant_speed()) return arc_length / total;
  const auto span = static_cast<std::size_t>(
      std::upper_bound(c.cumulative.begin(), c.cumulative.end(), arc_length) -
      c.cumulative.begin() - 1);
  const double base = c.breaks[span];
  const double target = arc_length - c.cumulative[span];
  double low = base;
  double high = c.breaks[span + 1];
  double s = low + (high - low) * target / (c.cumulative[span + 1] - c.cumulative[span]);
  // Newton's method on the arc length, kept inside a shrinking bracket by bisection.
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double excess = span_length(c, base, s) - target;
    if (std::abs(excess) <= 1e-14 * total) break;
    (excess > 0.0 ? high : low) = s;
    const Point d = derivative_at(c, s);
    const double speed = std::hypot(d.x, d.y);
    double next = speed > 0.0 ? s - excess / speed : 0.5 * (low + high);
    if (!(next > low && next < high)) next = 0.5 * (low + high);
    if (next == s) break;
    s = next;
  }
  return s;
}

BoundingBox Curve::bounding_box() const {
  const double tolerance = 1e-12 * state_->size;
  const auto reach = [&](double ux, double uy) {
    return maximize(
        *state_, 0.0, 1.0, [ux, uy](Point p) { return ux * p.x + uy * p.y; }, 0.0, tolerance);
  };
  return {{-reach(-1.0, 0.0), -reach(0.0, -1.0)}, {reach(1.0, 0.0), reach(0.0, 1.0)}};
}

double Curve::chord_deviation(double s0, double s1) const {
  s0 = std::clamp(s0, 0.0, 1.0);
  s1 = std::clamp(s1, 0.0, 1.0);
  if (s1 <= s0 || is_straight()) return 0.0;
  const Point a = point(s0);
  const Point b = point(s1);
  return maximize(
      *state_, s0, s1, [a, b](Point p) { return distance_to_segment(p, a, b); }, 1e-9,
      1e-15 * state_->size);
}

Polyline Curve::flatten(double tolerance) const {
  if (!(tolerance > 0.0)) {
    throw Error(ErrorCode::kInvalidInput,
                "flattening tolerance must be positive, got " + detail::format_number(tolerance));
  }
  const CurveState& c = *state_;
  Polyline line{{0.0}, {c.start}};
  for_each_span(c, 0.0, 1.0, [&](double a, double b) {
    // Depth first, left half first, so that accepted pieces come out in order.
    std::vector<std::pair<double, double>> stack{{a, b}};
    while (!stack.empty()) {
      const auto [x, y] = stack.back();
      stack.pop_back();
      const double middle = 0.5 * (x + y);
      if (hull_deviation(hull_of(c, x, y)) <= tolerance || !(x < middle && middle < y)) {
        line.parameters.push_back(y);
        line.points.push_back(point_at(c, y));
        continue;
      }
      stack.emplace_back(middle, y);
      stack.emplace_back(x, middle);
    }
  });
  return line;
}

const std::vector<double>& Curve::breakpoints() const {
  return state_->breaks;
}

std::vector<Point> Curve::control_hull(double s0, double s1) const {
  return hull_of(*state_, s0, s1);
}

double Curve::area_integral(Point origin) const {
  const CurveState& c = *state_;
  const Point from{c.start.x - origin.x, c.start.y - origin.y};
  const Point to{c.end.x - origin.x, c.end.y - origin.y};
  if (is_straight()) return 0.5 * (from.x * to.y - from.y * to.x);
  const auto f = [&](double s) {
    const Point p = point_at(c, s);
    const Point d = derivative_at(c, s);
    return 0.5 * ((p.x - origin.x) * d.y - (p.y - origin.y) * d.x);
  };
  // The integrand cannot be evaluated more accurately than the rounding of coordinates far from
  // the origin allows, so the tolerance never asks for more.
  const double reach = std::hypot(from.x, from.y);
  const double magnitude = std::max({std::abs(c.start.x), std::abs(c.start.y), reach});
  const double tolerance = 1e-14 * c.size * (c.size + reach) + 1e-15 * magnitude * c.size;
  double total = 0.0;
  for_each_span(c, 0.0, 1.0, [&](double a, double b) {
    total += adaptive(f, a, b, gauss(f, a, b), tolerance, kMaxQuadratureDepth);
  });
  return total;
}

}  // namespace planemesh
