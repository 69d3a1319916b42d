// Point location by walking through the mesh toward the point (paper §4.2, Fig. 11-12).
#pragma once

#include <cstdint>

#include "planemesh/triangulation.hpp"

namespace planemesh {

enum class LocationKind {
  kInTriangle,  // strictly inside `triangle`
  kOnEdge,      // in the relative interior of edge `local` of `triangle`
  kOnVertex,    // coincides with vertex `local` of `triangle`
  kOutside,     // beyond edge `local` of `triangle`, which lies on the boundary of the mesh
};

struct Location {
  LocationKind kind = LocationKind::kOutside;
  TriangleId triangle = kInvalid;
  int local = -1;
};

// The location of a point in triangle t, given the side of each edge k it lies on (none
// negative): inside, on the one edge whose side is zero, or on the vertex two zeros meet at.
[[nodiscard]] Location classify_inside(TriangleId t, const Sign (&side)[3]);

// Whether a located point coincides with a vertex or lies on a constrained edge: inserting it
// would not make it a free node.
[[nodiscard]] inline bool on_vertex_or_constraint(const Triangulation& mesh,
                                                  const Location& where) {
  return where.kind == LocationKind::kOnVertex ||
         (where.kind == LocationKind::kOnEdge &&
          mesh.is_constrained(half_edge(where.triangle, where.local)));
}

// Walks from `start` toward p. In each triangle the exact orient2d tells which edges have p
// strictly beyond them; when two do, the one whose outward normal at its midpoint points most
// directly at p is crossed (the paper's choice; any of them is correct). On a Delaunay
// triangulation this walk always terminates; the step bound turns a walk that would cycle on some
// other triangulation into an Error(kInternal). Adds the triangles visited to `steps`.
[[nodiscard]] Location locate_by_walk(const Triangulation& mesh, const Point& p, TriangleId start,
                                      std::uint64_t& steps);

// Walks along the straight line from vertex `from` (a vertex of the mesh) to p, crossing whatever
// edges the line crosses (constrained or not): the location of p in any triangulation whose
// triangles cover the segment from `from` to p. Where the line runs through a vertex the walk
// continues from that vertex. Returns kOutside when the line leaves the mesh.
[[nodiscard]] Location locate_from_vertex(const Triangulation& mesh, VertexId from, const Point& p,
                                          std::uint64_t& steps);

// The half-edge running from a to b, or kInvalid when the mesh has no edge a-b. Rotates around a
// starting from vertex_triangle(a); works at boundary vertices too.
[[nodiscard]] HalfEdge find_half_edge(const Triangulation& mesh, VertexId a, VertexId b);

}  // namespace planemesh
