// Plain geometric value types shared by every stage.
#pragma once

#include <algorithm>
#include <cmath>

namespace planemesh {

struct Point {
  double x = 0.0;
  double y = 0.0;

  friend bool operator==(const Point&, const Point&) = default;
};

struct BoundingBox {
  Point min{};
  Point max{};

  [[nodiscard]] double width() const { return max.x - min.x; }
  [[nodiscard]] double height() const { return max.y - min.y; }
};

// The distance from p to the closed segment a b (to a when a == b), in floating point: a measure
// for tolerances and bounds, never for a decision that the exact predicates take.
[[nodiscard]] inline double distance_to_segment(Point p, Point a, Point b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double squared = dx * dx + dy * dy;
  const double t =
      squared > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / squared, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace planemesh
