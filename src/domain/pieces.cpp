// Construction and splitting of edge pieces. Hull points come from Curve::control_hull, whose
// first and last points are the curve's own points at the piece's ends, so neighbouring pieces
// meet at bit-identical points and the end pieces of an edge start exactly at its vertices.
#include "domain/pieces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "domain/hull.hpp"

namespace planemesh::detail {

namespace {

// The largest distance of a control point from the chord, over the chord's length. The
// differences are scaled by a power of two (exact) so that their squares neither underflow nor
// overflow: a chord 1e-303 long is as flat as one of length 1.
double relative_deviation(const Piece& piece) {
  const Point a = piece.first;
  double largest = 0.0;
  for (const Point p : piece.points)
    largest = std::fmax(largest, std::fmax(std::fabs(p.x - a.x), std::fabs(p.y - a.y)));
  if (!(largest > 0.0)) return 0.0;
  const int exponent = std::ilogb(largest);
  const auto scaled = [&](double d) { return std::scalbn(d, -exponent); };
  const double dx = scaled(piece.last.x - a.x);
  const double dy = scaled(piece.last.y - a.y);
  const double squared = dx * dx + dy * dy;
  double result = 0.0;
  for (const Point p : piece.points) {
    const double px = scaled(p.x - a.x);
    const double py = scaled(p.y - a.y);
    double t = squared > 0.0 ? (px * dx + py * dy) / squared : 0.0;
    t = std::fmax(0.0, std::fmin(1.0, t));
    result = std::fmax(result, std::hypot(px - t * dx, py - t * dy));
  }
  const double chord = std::sqrt(squared);
  return chord > 0.0 ? result / chord : std::numeric_limits<double>::infinity();
}

}  // namespace

Piece make_piece(const Curve& curve, EdgeId edge, double s0, double s1) {
  Piece piece;
  piece.edge = edge;
  piece.s0 = s0;
  piece.s1 = s1;
  piece.points = curve.control_hull(s0, s1);
  piece.first = piece.points.front();
  piece.last = piece.points.back();
  piece.hull = convex_hull(piece.points);
  piece.box = box_of(piece.points);
  piece.size = std::hypot(piece.box.width(), piece.box.height());
  return piece;
}

std::array<Piece, 2> split_piece(const Curve& curve, const Piece& piece) {
  const double middle = 0.5 * (piece.s0 + piece.s1);
  return {make_piece(curve, piece.edge, piece.s0, middle),
          make_piece(curve, piece.edge, middle, piece.s1)};
}

EdgeGeometry make_edge_geometry(const Curve& curve, EdgeId edge) {
  EdgeGeometry geometry{curve, {}, {curve.start(), curve.start()}};
  const std::vector<double>& breaks = curve.breakpoints();
  // A piece a few thousand ulps across counts as flat whatever its control points say: their
  // rounding is then the deviation, and halving it again resolves nothing, where splitting on
  // to the parameter's resolution could take 2^52 pieces.
  const auto flat = [](const Piece& piece) {
    const double middle = 0.5 * (piece.s0 + piece.s1);
    const double magnitude =
        std::fmax(std::fmax(std::fabs(piece.box.min.x), std::fabs(piece.box.max.x)),
                  std::fmax(std::fabs(piece.box.min.y), std::fabs(piece.box.max.y)));
    return relative_deviation(piece) <= 0.125 || piece.size <= 0x1p-40 * magnitude ||
           !(piece.s0 < middle && middle < piece.s1);
  };
  // Most intervals are flat at once (every segment is): the stack is only for those that are not.
  std::vector<Piece> stack;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    Piece whole = make_piece(curve, edge, breaks[i], breaks[i + 1]);
    if (flat(whole)) {
      geometry.pieces.push_back(std::move(whole));
      continue;
    }
    stack.push_back(std::move(whole));
    while (!stack.empty()) {
      Piece piece = std::move(stack.back());
      stack.pop_back();
      if (flat(piece)) {
        geometry.pieces.push_back(std::move(piece));
        continue;
      }
      auto halves = split_piece(curve, piece);
      stack.push_back(std::move(halves[1]));
      stack.push_back(std::move(halves[0]));
    }
  }
  for (const Piece& piece : geometry.pieces) {
    extend_box(geometry.box, piece.box.min);
    extend_box(geometry.box, piece.box.max);
  }
  return geometry;
}

Point tangent_point(const EdgeGeometry& geometry, bool at_start) {
  const Curve& curve = geometry.curve;
  const Point from = at_start ? curve.start() : curve.end();
  const Point to = at_start ? curve.end() : curve.start();
  if (curve.is_straight()) return to;
  const std::vector<Point>& points =
      at_start ? geometry.pieces.front().points : geometry.pieces.back().points;
  const auto first_other = [&](auto begin, auto end) {
    const auto it = std::find_if(begin, end, [&](Point p) { return p != from; });
    return it == end ? to : *it;
  };
  return at_start ? first_other(points.begin(), points.end())
                  : first_other(points.rbegin(), points.rend());
}

bool piece_holds_point(const Curve& curve, const Piece& piece, Point p, double resolution) {
  std::vector<Piece> stack{piece};
  while (!stack.empty()) {
    const Piece current = std::move(stack.back());
    stack.pop_back();
    if (point_apart(current.hull, p, resolution)) continue;
    const double middle = 0.5 * (current.s0 + current.s1);
    if (current.size <= resolution || !(current.s0 < middle && middle < current.s1)) return true;
    for (Piece& half : split_piece(curve, current)) stack.push_back(std::move(half));
  }
  return false;
}

}  // namespace planemesh::detail
