#include "refine/placement.hpp"

#include <cmath>
#include <numbers>

#include "planemesh/error.hpp"
#include "planemesh/quality.hpp"

namespace planemesh {

namespace {

double squared_distance(const Point& a, const Point& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  return dx * dx + dy * dy;
}

// The local index of the vertex opposite the edge chosen by `better` among the three edges.
template <typename Better>
int opposite_vertex_of_edge(const std::array<Point, 3>& corner, Better better) {
  int chosen = 0;
  double chosen_length = squared_distance(corner[1], corner[2]);
  for (int k = 1; k < 3; ++k) {
    const double length = squared_distance(corner[(k + 1) % 3], corner[(k + 2) % 3]);
    if (better(length, chosen_length)) {
      chosen = k;
      chosen_length = length;
    }
  }
  return chosen;
}

}  // namespace

PlacedNode place_node(Placement placement, const std::array<Point, 3>& corner,
                      const std::array<double, 3>& weight, double offcentre_angle_degrees,
                      double centroid_factor) {
  const double mean_weight = (weight[0] + weight[1] + weight[2]) / 3.0;
  switch (placement) {
    case Placement::kMidpoint: {
      const int k = opposite_vertex_of_edge(corner, [](double l, double best) { return l > best; });
      const Point& a = corner[(k + 1) % 3];
      const Point& b = corner[(k + 2) % 3];
      return {{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)},
              0.5 * (weight[(k + 1) % 3] + weight[(k + 2) % 3]),
              k};
    }
    case Placement::kCentroid: {
      const double total = weight[0] + weight[1] + weight[2];
      Point p{};
      for (int k = 0; k < 3; ++k) {
        p.x += weight[k] * corner[k].x;
        p.y += weight[k] * corner[k].y;
      }
      return {{p.x / total, p.y / total}, centroid_factor * mean_weight};
    }
    case Placement::kCircumcentre:
      return {circumcentre(corner[0], corner[1], corner[2]), centroid_factor * mean_weight};
    case Placement::kOffcentre: {
      const Point c = circumcentre(corner[0], corner[1], corner[2]);
      const int k = opposite_vertex_of_edge(corner, [](double l, double best) { return l < best; });
      const Point& a = corner[(k + 1) % 3];
      const Point& b = corner[(k + 2) % 3];
      const Point m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
      // On the bisector of the shortest edge ab, the point that sees ab under the bound angle
      // lies cot(angle / 2) |ab| / 2 from its midpoint; a little nearer (0.95 of that) makes the
      // new triangle on ab strictly better than the bound. The circumcentre is used when it is
      // nearer still.
      const double half_angle = 0.5 * offcentre_angle_degrees * std::numbers::pi / 180.0;
      const double reach = 0.95 * 0.5 * std::sqrt(squared_distance(a, b)) / std::tan(half_angle);
      const double to_centre = std::sqrt(squared_distance(m, c));
      if (!(to_centre > reach)) return {c, centroid_factor * mean_weight};
      const double f = reach / to_centre;
      return {{m.x + f * (c.x - m.x), m.y + f * (c.y - m.y)}, centroid_factor * mean_weight};
    }
  }
  throw Error(ErrorCode::kInternal, "unknown placement");
}

}  // namespace planemesh
