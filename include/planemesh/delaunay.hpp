// Stage: Delaunay triangulation of a point set (paper §4.1-4.2).
//
// Points are inserted one by one into an enclosing rectangle split into two triangles. After each
// insertion the triangulation is restored to Delaunay by one of the paper's two criteria:
//   * empty circumcircle: the Bowyer-Watson cavity of triangles whose circumcircle contains the
//     point, found by breadth-first search from the containing triangle, then re-filled by a fan;
//   * inner angles: the containing triangle is split in three (in four when the point falls on an
//     edge) and edges are flipped while the two angles opposite an edge sum to more than pi.
// The containing triangle is found by walking through the mesh toward the point, starting from the
// last created triangle or from the quadtree of preferred triangles (paper Fig. 13).
// Every decision is taken by the exact predicates, so the result is the exact Delaunay
// triangulation of the input doubles, whatever their degeneracy.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/geometry.hpp"
#include "planemesh/mesh.hpp"
#include "planemesh/triangulation.hpp"

namespace planemesh {

enum class Retriangulation {
  kEmptyCircumcircle,  // Bowyer-Watson cavity (paper Fig. 6)
  kInnerAngles,        // split, then Lawson flips (paper Fig. 9)
};

enum class InsertionOrder {
  kRandom,   // uniformly shuffled with the seed (the paper's randomised order)
  kHilbert,  // along a Hilbert curve over the bounding box: consecutive points are close
  kBrio,     // biased randomised insertion order: random rounds, each seven times the size of
             // all before it and sorted along a Hilbert curve (Amenta, Choi, Rote)
};

enum class PointLocation {
  kAutomatic,     // the quadtree for random order, the last triangle otherwise
  kLastTriangle,  // walk from the last created triangle
  kQuadtree,      // walk from the preferred triangle that the quadtree proposes (paper Fig. 13)
};

struct DelaunayOptions {
  // Flips by default: in BRIO order they were 3 to 23 % faster than the cavity search on 1M
  // uniform points, in every alternating run, and as fast at 4M points (both give the same
  // triangulation in general position). The meshing pipeline keeps the cavity
  // (BoundaryOptions).
  Retriangulation retriangulation = Retriangulation::kInnerAngles;
  InsertionOrder order = InsertionOrder::kBrio;
  PointLocation location = PointLocation::kAutomatic;
  std::uint64_t seed = 1;
};

struct DuplicatePoint {
  VertexId vertex;  // the input point that was merged ...
  VertexId kept;    // ... into this earlier one with identical coordinates
};

struct DelaunayStats {
  double order_seconds = 0;
  double insert_seconds = 0;
  double hull_seconds = 0;
  std::uint64_t walk_steps = 0;  // triangles visited while locating points
};

struct DelaunayResult {
  // Vertex ids are the input indices. Merged duplicates are in no triangle.
  Triangulation triangulation;
  std::vector<DuplicatePoint> duplicates;
  DelaunayStats stats;
  Diagnostics diagnostics;
};

// The Delaunay triangulation of `points`; its boundary is their convex hull.
// Throws Error(kInvalidInput) for a NaN or infinite coordinate and Error(kDegenerate) when the
// points span no triangle (fewer than three distinct points, or all of them collinear).
[[nodiscard]] DelaunayResult triangulate_points(std::span<const Point> points,
                                                const DelaunayOptions& options = {});

// The order in which triangulate_points inserts the points (a permutation of their indices).
[[nodiscard]] std::vector<VertexId> insertion_order(std::span<const Point> points,
                                                    InsertionOrder order, std::uint64_t seed);

// The live triangles of a triangulation as plain arrays (vertex ids unchanged, triangles renumbered
// densely in id order).
[[nodiscard]] Mesh to_mesh(const Triangulation& triangulation);

}  // namespace planemesh
