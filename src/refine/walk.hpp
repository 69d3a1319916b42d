// Where a new inner node lands: the straight walk from the triangle being refined to the node,
// which must not cross a constrained edge (§5.3.3: a node behind a boundary edge is not placed).
#pragma once

#include <cstdint>

#include "delaunay/locate.hpp"
#include "planemesh/triangulation.hpp"

namespace planemesh {

struct WalkOutcome {
  // kInTriangle, kOnEdge (an unconstrained edge) or kOnVertex when the node was reached;
  // kOutside when the walk was stopped.
  Location location;
  // The constrained edge that stopped the walk or that the node lies on; kInvalid when the walk
  // could not start (a triangle too thin for its centroid to round inside it).
  HalfEdge blocking = kInvalid;
};

// Walks along the segment from the centroid of t to p, deciding every side by orient2d. Passing
// exactly through a vertex, it continues into the wedge around that vertex that the segment
// enters, rotating only across unconstrained edges.
[[nodiscard]] WalkOutcome walk_within_face(const Triangulation& mesh, TriangleId t, const Point& p,
                                           std::uint64_t& steps);

}  // namespace planemesh
