// Exact convex-hull and cone tests for the domain checks.
//
// Every decision is the sign of an exact orient2d or a comparison of coordinates, so the tests
// never disagree with each other on the same points. Separation of two convex polygons is
// decided by looking for a line through an edge of one of them with the other strictly outside;
// for a degenerate hull (a segment) both sides of the segment are tried, and the box test catches
// collinear segments that lie apart on one line. Cones at a common apex are bounded by their two
// extreme directions, found by orientation tests and then verified, so that a set of directions
// spanning a half plane or more is never mistaken for a narrow cone.
#include "domain/hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planemesh/predicates.hpp"

namespace planemesh::detail {

namespace {

// Radians; directions from rounded points are good to about 1e-16, so this is safely above noise.
constexpr double kMinConeGap = 1e-10;

int turn(Point a, Point b, Point c) {
  return static_cast<int>(orient2d(a, b, c));
}

bool lexicographic_less(Point a, Point b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// For collinear vectors from `apex`, exact: they point the same way when each coordinate of both
// lies on the same side of the apex (a difference of doubles never changes sign on rounding).
bool same_direction(Point apex, Point a, Point b) {
  const auto side = [](double value, double origin) { return (value > origin) - (value < origin); };
  return side(a.x, apex.x) == side(b.x, apex.x) && side(a.y, apex.y) == side(b.y, apex.y);
}

// Every point strictly on the right of the directed line pq.
bool all_right_of(Point p, Point q, const std::vector<Point>& points) {
  return std::all_of(points.begin(), points.end(), [&](Point r) { return turn(p, q, r) < 0; });
}

bool outside_some_edge(const std::vector<Point>& hull, const std::vector<Point>& other) {
  if (hull.size() == 2) {
    return all_right_of(hull[0], hull[1], other) || all_right_of(hull[1], hull[0], other);
  }
  if (hull.size() < 3) return false;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (all_right_of(hull[i], hull[(i + 1) % hull.size()], other)) return true;
  }
  return false;
}

// The distance from p to the boundary of the polygon (p outside it).
double distance_outside(const std::vector<Point>& hull, Point p) {
  if (hull.size() == 1) return std::hypot(p.x - hull[0].x, p.y - hull[0].y);
  double result = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    result = std::min(result, distance_to_segment(p, hull[i], hull[(i + 1) % hull.size()]));
  }
  return result;
}

bool boxes_apart(const BoundingBox& a, const BoundingBox& b, double gap) {
  return a.min.x - b.max.x > gap || b.min.x - a.max.x > gap || a.min.y - b.max.y > gap ||
         b.min.y - a.max.y > gap;
}

struct Cone {
  Point first;  // most clockwise direction point
  Point last;   // most counter-clockwise direction point
  bool valid = false;
};

bool in_cone(Point apex, const Cone& cone, Point d) {
  const int from_first = turn(apex, cone.first, d);
  const int to_last = turn(apex, d, cone.last);
  if (from_first < 0 || to_last < 0) return false;
  if (from_first == 0 && !same_direction(apex, cone.first, d)) return false;
  return to_last != 0 || same_direction(apex, cone.last, d);
}

Cone cone_of(Point apex, const std::vector<Point>& points) {
  Cone cone;
  bool found = false;
  for (const Point d : points) {
    if (d == apex) continue;
    if (!found) {
      cone.first = cone.last = d;
      found = true;
      continue;
    }
    if (turn(apex, cone.first, d) < 0) cone.first = d;
    if (turn(apex, cone.last, d) > 0) cone.last = d;
  }
  if (!found) return cone;
  const int width = turn(apex, cone.first, cone.last);
  if (width < 0 || (width == 0 && !same_direction(apex, cone.first, cone.last))) return cone;
  cone.valid = std::all_of(points.begin(), points.end(),
                           [&](Point d) { return d == apex || in_cone(apex, cone, d); });
  return cone;
}

}  // namespace

std::vector<Point> convex_hull(std::vector<Point> points) {
  std::sort(points.begin(), points.end(), lexicographic_less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Point> hull;
  const auto chain = [&](auto begin, auto end) {
    const std::size_t base = hull.size();
    for (auto it = begin; it != end; ++it) {
      while (hull.size() >= base + 2 && turn(hull[hull.size() - 2], hull.back(), *it) <= 0) {
        hull.pop_back();
      }
      hull.push_back(*it);
    }
    hull.pop_back();  // the last point starts the other chain
  };
  chain(points.begin(), points.end());
  chain(points.rbegin(), points.rend());
  return hull;
}

BoundingBox box_of(const std::vector<Point>& points) {
  BoundingBox box{points.front(), points.front()};
  for (const Point p : points) extend_box(box, p);
  return box;
}

void extend_box(BoundingBox& box, Point p) {
  box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
  box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
}

bool boxes_overlap(const BoundingBox& a, const BoundingBox& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

bool box_contains(const BoundingBox& box, Point p) {
  return p.x >= box.min.x && p.x <= box.max.x && p.y >= box.min.y && p.y <= box.max.y;
}

bool hull_contains(const std::vector<Point>& hull, Point p) {
  if (hull.size() == 1) return hull[0] == p;
  if (hull.size() == 2) return turn(hull[0], hull[1], p) == 0 && box_contains(box_of(hull), p);
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (turn(hull[i], hull[(i + 1) % hull.size()], p) < 0) return false;
  }
  return true;
}

bool hulls_separated(const std::vector<Point>& a, const std::vector<Point>& b) {
  if (!boxes_overlap(box_of(a), box_of(b))) return true;
  return outside_some_edge(a, b) || outside_some_edge(b, a);
}

bool hulls_apart(const std::vector<Point>& a, const std::vector<Point>& b, double gap) {
  if (boxes_apart(box_of(a), box_of(b), gap)) return true;
  if (!hulls_separated(a, b)) return false;
  // Two disjoint convex polygons are closest at a vertex of one of them.
  for (const Point p : a) {
    if (!(distance_outside(b, p) > gap)) return false;
  }
  for (const Point p : b) {
    if (!(distance_outside(a, p) > gap)) return false;
  }
  return true;
}

bool point_apart(const std::vector<Point>& hull, Point p, double gap) {
  if (boxes_apart(box_of(hull), {p, p}, gap)) return true;
  return !hull_contains(hull, p) && distance_outside(hull, p) > gap;
}

bool cones_disjoint(Point apex, const std::vector<Point>& a, const std::vector<Point>& b) {
  const Cone ca = cone_of(apex, a);
  const Cone cb = cone_of(apex, b);
  if (!ca.valid || !cb.valid) return false;
  if (in_cone(apex, ca, cb.first) || in_cone(apex, ca, cb.last) || in_cone(apex, cb, ca.first) ||
      in_cone(apex, cb, ca.last)) {
    return false;
  }
  // The directions are computed points: an exact gap narrower than their rounding could as well
  // be no gap, so the cones must also be clearly apart.
  return !same_ray(apex, ca.first, cb.first) && !same_ray(apex, ca.first, cb.last) &&
         !same_ray(apex, ca.last, cb.first) && !same_ray(apex, ca.last, cb.last);
}

bool same_ray(Point apex, Point p, Point q) {
  const double ux = p.x - apex.x;
  const double uy = p.y - apex.y;
  const double vx = q.x - apex.x;
  const double vy = q.y - apex.y;
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) <= kMinConeGap;
}

bool in_segment_interior(Point a, Point b, Point p) {
  if (p == a || p == b || turn(a, b, p) != 0) return false;
  return box_contains(box_of({a, b}), p);
}

bool segments_cross(Point a, Point b, Point c, Point d) {
  const int c_side = turn(a, b, c);
  const int d_side = turn(a, b, d);
  const int a_side = turn(c, d, a);
  const int b_side = turn(c, d, b);
  return c_side * d_side < 0 && a_side * b_side < 0;
}

}  // namespace planemesh::detail
