// Where the node that refines a triangle goes, and its weight (§5.3).
#pragma once

#include <array>

#include "planemesh/geometry.hpp"
#include "planemesh/refine.hpp"

namespace planemesh {

struct PlacedNode {
  Point position;
  double weight;
  int edge = -1;  // midpoint placement: the local index of the edge it halves
};

// The triangle's corners and their weights, counter-clockwise. `offcentre_angle_degrees` is the
// angle bound the off-centre aims for; `centroid_factor` the alpha_w of formula (5).
[[nodiscard]] PlacedNode place_node(Placement placement, const std::array<Point, 3>& corner,
                                    const std::array<double, 3>& weight,
                                    double offcentre_angle_degrees, double centroid_factor);

}  // namespace planemesh
