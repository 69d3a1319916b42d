// Node placement within one edge (paper Fig. 4) and the per-edge bounds that depend on it.
//
// The graded arc lengths come from the closed form of a geometric series, written with expm1
// so that nearly equal weights lose no accuracy and extreme weight ratios do not overflow. The
// arc length is inverted to curve parameters in closed form for segments and circular arcs
// (Curve::parameter_at_length is exact and cheap for them) and node by node otherwise: each
// node solves length(previous node, s) = its sub-edge length by safeguarded Newton steps, so
// every quadrature spans one short sub-edge only. The maximum chord deviation of a circular arc
// is that of its longest sub-edge (constant curvature); for other curves every sub-edge is
// bounded by its control hulls first, and the exact deviation is computed only for sub-edges
// whose bound exceeds the best value found so far.
#include "discretize/grading.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <variant>

namespace planemesh::detail {

namespace {

constexpr int kMaxNewtonIterations = 60;
// Flattening tolerance for the turning of general curves, relative to the edge length. The
// turning of a polyline framed by the end tangents is exact on every convex piece of the curve
// whatever the tolerance; the tolerance only limits what an inflection inside one chord hides.
constexpr double kTurningFlatness = 1e-4;

double speed(const Curve& curve, double s) {
  const Point d = curve.derivative(s);
  return std::hypot(d.x, d.y);
}

void general_parameters(const WeightedEdge& edge, const Grading& grading,
                        LargeArray<double>& parameters) {
  const Curve& curve = edge.curve;
  double previous = 0.0;
  double reached = 0.0;  // arc length from the first vertex to `previous`
  for (std::uint64_t k = 1; k < grading.sub_edges(); ++k) {
    const double wanted = grading.fraction(k) * edge.length - reached;
    double low = previous;
    double high = 1.0;
    const double start_speed = speed(curve, previous);
    double s = start_speed > 0.0 ? previous + wanted / start_speed : 0.5 * (low + high);
    if (!(s > low && s < high)) s = 0.5 * (low + high);
    double length = curve.length(previous, s);
    for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
      const double excess = length - wanted;
      // The absolute term is what the resolution of s allows: near s = 1 one ulp of s moves
      // the node by about 1e-16 of the curve's length.
      if (std::abs(excess) <= 1e-12 * wanted + 1e-15 * edge.length) break;
      (excess > 0.0 ? high : low) = s;
      const double v = speed(curve, s);
      double next = v > 0.0 ? s - excess / v : 0.5 * (low + high);
      if (!(next > low && next < high)) next = 0.5 * (low + high);
      if (next == s) break;
      s = next;
      length = curve.length(previous, s);
    }
    parameters[k] = s;
    reached += length;
    previous = s;
  }
}

// An upper bound of the chord deviation on [s0, s1]: the curve lies in the union of the control
// hulls of its pieces between breakpoints, and the distance to a segment is convex, so its
// maximum over each hull is at one of the hull's points.
double hull_bound(const Curve& curve, double s0, double s1) {
  const Point a = curve.point(s0);
  const Point b = curve.point(s1);
  const std::vector<double>& breaks = curve.breakpoints();
  auto i =
      static_cast<std::size_t>(std::upper_bound(breaks.begin(), breaks.end(), s0) - breaks.begin());
  i = i == 0 ? 0 : i - 1;
  double bound = 0.0;
  for (; i + 1 < breaks.size() && breaks[i] < s1; ++i) {
    const double x = std::max(s0, breaks[i]);
    const double y = std::min(s1, breaks[i + 1]);
    if (!(x < y)) continue;
    for (const Point p : curve.control_hull(x, y)) {
      bound = std::max(bound, distance_to_segment(p, a, b));
    }
  }
  return bound;
}

double pruned_max_deviation(const Curve& curve, std::span<const double> parameters) {
  const std::size_t count = parameters.size() - 1;
  std::vector<double> upper(count);
  for (std::size_t j = 0; j < count; ++j) {
    upper[j] = hull_bound(curve, parameters[j], parameters[j + 1]);
  }
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&upper](std::size_t a, std::size_t b) { return upper[a] > upper[b]; });
  double best = 0.0;
  for (const std::size_t j : order) {
    if (upper[j] <= best) break;
    best = std::max(best, curve.chord_deviation(parameters[j], parameters[j + 1]));
  }
  return best;
}

// The angle (0 .. pi) between two non-zero directions.
double angle_between(Point u, Point v) {
  return std::abs(std::atan2(u.x * v.y - u.y * v.x, u.x * v.x + u.y * v.y));
}

double polyline_turning(const WeightedEdge& edge) {
  const Polyline line = edge.curve.flatten(kTurningFlatness * edge.length);
  std::vector<Point> directions;
  const auto add = [&directions](Point d) {
    if (d.x != 0.0 || d.y != 0.0) directions.push_back(d);
  };
  add(edge.curve.derivative(0.0));
  for (std::size_t i = 1; i < line.points.size(); ++i) {
    add({line.points[i].x - line.points[i - 1].x, line.points[i].y - line.points[i - 1].y});
  }
  add(edge.curve.derivative(1.0));
  double turning = 0.0;
  for (std::size_t i = 1; i < directions.size(); ++i) {
    turning += angle_between(directions[i - 1], directions[i]);
  }
  return turning;
}

}  // namespace

Grading::Grading(std::uint64_t sub_edges, double w0, double w1)
    : sub_edges_(sub_edges),
      w0_(w0),
      log_q_(sub_edges > 1 && w0 != w1
                 ? (std::log(w0) - std::log(w1)) / static_cast<double>(sub_edges - 1)
                 : 0.0) {}

double Grading::fraction(std::uint64_t k) const {
  if (k == 0) return 0.0;
  if (k >= sub_edges_) return 1.0;
  const auto kd = static_cast<double>(k);
  const auto m = static_cast<double>(sub_edges_);
  if (log_q_ == 0.0) return kd / m;
  // (q^k - 1) / (q^m - 1); for q > 1 divided through by q^m so that nothing overflows.
  if (log_q_ < 0.0) return std::expm1(kd * log_q_) / std::expm1(m * log_q_);
  return std::exp((kd - m) * log_q_) * std::expm1(-kd * log_q_) / std::expm1(-m * log_q_);
}

double Grading::node_weight(std::uint64_t k) const {
  if (log_q_ == 0.0) return w0_;
  return w0_ * std::exp(-(static_cast<double>(k) - 0.5) * log_q_);
}

double Grading::largest_fraction() const {
  const auto m = static_cast<double>(sub_edges_);
  if (log_q_ == 0.0) return 1.0 / m;
  const double g = std::abs(log_q_);
  return std::expm1(-g) / std::expm1(-m * g);
}

std::uint64_t Grading::longest_sub_edge() const {
  return log_q_ > 0.0 ? sub_edges_ - 1 : 0;
}

WeightedEdge weighted_edge(const Domain& domain, EdgeId edge) {
  const DomainEdge& e = domain.edges[edge];
  WeightedEdge geometry{domain.curve(edge), CurveClass::kGeneral, 0.0,
                        domain.vertices[e.first].weight, domain.vertices[e.second].weight};
  if (std::holds_alternative<StraightShape>(e.shape)) geometry.kind = CurveClass::kStraight;
  if (std::holds_alternative<CircularArcShape>(e.shape)) geometry.kind = CurveClass::kCircularArc;
  geometry.length = geometry.curve.length();
  return geometry;
}

void node_parameters(const WeightedEdge& edge, const Grading& grading,
                     LargeArray<double>& parameters) {
  const std::uint64_t m = grading.sub_edges();
  parameters.resize(m + 1);
  parameters.front() = 0.0;
  parameters.back() = 1.0;
  if (edge.kind == CurveClass::kGeneral) {
    general_parameters(edge, grading, parameters);
    return;
  }
  for (std::uint64_t k = 1; k < m; ++k) {
    parameters[k] = edge.curve.parameter_at_length(grading.fraction(k) * edge.length);
  }
}

double max_chord_deviation(const WeightedEdge& edge, const Grading& grading,
                           std::span<const double> parameters) {
  switch (edge.kind) {
    case CurveClass::kStraight:
      return 0.0;
    case CurveClass::kCircularArc: {
      const std::uint64_t j = grading.longest_sub_edge();
      return edge.curve.chord_deviation(parameters[j], parameters[j + 1]);
    }
    case CurveClass::kGeneral:
      return pruned_max_deviation(edge.curve, parameters);
  }
  return 0.0;
}

double total_turning(const WeightedEdge& edge, const EdgeShape& shape) {
  switch (edge.kind) {
    case CurveClass::kStraight:
      return 0.0;
    case CurveClass::kCircularArc:
      return 4.0 * std::abs(std::atan(std::get<CircularArcShape>(shape).bulge));
    case CurveClass::kGeneral:
      return polyline_turning(edge);
  }
  return 0.0;
}

std::uint64_t turning_minimum(double turning, double max_turn, double w0, double w1,
                              std::uint64_t at_least, std::uint64_t limit) {
  const auto passes = [&](std::uint64_t m) {
    return turning * Grading(m, w0, w1).largest_fraction() <= max_turn * (1.0 + kCountSlack);
  };
  const double even = std::ceil(turning / max_turn * (1.0 - kCountSlack));
  if (even > static_cast<double>(limit)) return limit + 1;
  std::uint64_t low = std::max(at_least, static_cast<std::uint64_t>(std::max(even, 1.0)));
  if (passes(low)) return low;
  // The longest sub-edge's share falls as sub-edges are added: double, then bisect.
  std::uint64_t high = low;
  while (!passes(high)) {
    if (high > limit) return limit + 1;
    low = high;
    high *= 2;
  }
  while (high - low > 1) {
    const std::uint64_t middle = low + (high - low) / 2;
    (passes(middle) ? high : low) = middle;
  }
  return std::min(high, limit + 1);
}

std::uint64_t chord_minimum(const WeightedEdge& edge, double bound, std::uint64_t at_least,
                            std::uint64_t limit) {
  if (edge.kind == CurveClass::kStraight) return at_least;
  LargeArray<double> parameters;
  std::uint64_t m = at_least;
  while (m <= limit) {
    const Grading grading(m, edge.w0, edge.w1);
    node_parameters(edge, grading, parameters);
    const double deviation = max_chord_deviation(edge, grading, parameters);
    if (deviation <= bound) return m;
    // The deviation of a smooth curve falls with the square of the sub-edge length: jump to the
    // count that this predicts, at least one more.
    const double predicted = std::ceil(static_cast<double>(m) * std::sqrt(deviation / bound));
    if (predicted > static_cast<double>(limit)) return limit + 1;
    m = std::max(m + 1, static_cast<std::uint64_t>(predicted));
  }
  return limit + 1;
}

}  // namespace planemesh::detail
