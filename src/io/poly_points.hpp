// The hole and region points of a mesh's .poly file: where a reader of the file (Triangle, or
// planemesh itself) must not mesh, and which sub-domain each part bounded by segments is.
#pragma once

#include <array>
#include <vector>

#include "planemesh/geometry.hpp"
#include "planemesh/ids.hpp"
#include "planemesh/mesh.hpp"

namespace planemesh::io::detail {

struct RegionPoint {
  Point point;
  int region;  // the sub-domain id of the triangles around the point
};

struct PolyPoints {
  std::vector<Point> holes;
  std::vector<RegionPoint> regions;
};

// One point strictly inside each hole of the mesh (each bounded part of the plane that its
// triangles leave uncovered), and, when the mesh has regions, one point strictly inside a
// triangle of each part of the mesh that its segments bound. Both describe the mesh only when
// its whole boundary consists of segments; otherwise there is nothing a reader could stop at,
// and the result is empty. Decided with exact orientation tests; throws Error(kInvalidInput)
// when no point can be placed (a hole or a part made only of triangles too thin for the doubles
// between their corners).
PolyPoints poly_points(const Mesh& mesh, const std::vector<std::array<TriangleId, 3>>& neighbors);

}  // namespace planemesh::io::detail
