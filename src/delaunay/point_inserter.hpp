// Insertion of one vertex into a (constrained) Delaunay triangulation, by either retriangulation
// criterion of the paper. Later stages (boundary recovery, refinement, clean-up) insert through
// this class as well, so it respects constrained edges: a cavity never crosses one and no flip
// removes one; a vertex that falls on a constrained edge splits it into two constrained halves.
#pragma once

#include <span>
#include <vector>

#include "delaunay/locate.hpp"
#include "delaunay/quadtree.hpp"
#include "planemesh/delaunay.hpp"

namespace planemesh {

struct InsertOutcome {
  bool inserted = false;
  VertexId duplicate_of = kInvalid;  // set when the point coincides with this existing vertex
  // The constrained edge (a, b) that the new vertex split, if it fell on one.
  VertexId split_a = kInvalid;
  VertexId split_b = kInvalid;
};

class PointInserter {
 public:
  // `tree` (optional) is kept up to date with every triangle created and removed.
  PointInserter(Triangulation& mesh, Retriangulation method,
                PreferredTriangleQuadtree* tree = nullptr);

  // An edge of the boundary of a cavity, counter-clockwise around it, with the half-edge outside
  // it (kInvalid on the boundary of the mesh) and the region of the cavity triangle inside it.
  struct CavityEdge {
    VertexId a;
    VertexId b;
    HalfEdge outer;
    bool constrained;
    int region;
  };

  // Inserts vertex v (already added to the mesh with its position) at the location found for its
  // point. A location kOutside is rejected with Error(kInvalidInput).
  InsertOutcome insert(VertexId v, const Location& where);

  // Finds the empty-circumcircle cavity that inserting p at `where` (kInTriangle or kOnEdge)
  // would remove, without changing the mesh, and returns its boundary: the edges that will join
  // p. Either commit_preview or cancel_preview must follow before anything else edits the mesh.
  // With either criterion the triangles around p afterwards are those of this boundary (both
  // give the same constrained Delaunay triangulation).
  std::span<const CavityEdge> preview(const Location& where, const Point& p);
  // Inserts v (at the previewed point) into the previewed cavity.
  InsertOutcome commit_preview(VertexId v);
  void cancel_preview();

  // Triangles created or changed by the last insertion (possibly with repeats).
  [[nodiscard]] std::span<const TriangleId> changed_triangles() const { return changed_; }
  // Triangles the last insertion deleted (their ids are dead or on the free list).
  [[nodiscard]] std::span<const TriangleId> removed_triangles() const { return removed_; }
  // A live triangle incident to the last inserted vertex: a good start for the next walk.
  [[nodiscard]] TriangleId last_triangle() const { return last_; }
  [[nodiscard]] std::uint64_t flip_count() const { return flips_; }

 private:
  void seed_cavity(const Location& where, InsertOutcome& outcome);
  void grow_cavity(const Point& p);
  void collect_boundary_of_seed();
  void fill_cavity_with_fan(VertexId p, const InsertOutcome& outcome);
  void legalize_around();

  Triangulation& mesh_;
  Retriangulation method_;
  PreferredTriangleQuadtree* tree_;

  std::vector<TriangleId> cavity_;
  std::vector<HalfEdge> skipped_;  // half-edges of the seed that must not bound the cavity
  std::vector<CavityEdge> boundary_;
  std::vector<TriangleId> fan_by_first_vertex_;  // scratch indexed by vertex id
  std::vector<HalfEdge> stack_;
  std::vector<TriangleId> changed_;
  std::vector<TriangleId> removed_;
  Location previewed_{};
  TriangleId last_ = kInvalid;
  std::uint64_t flips_ = 0;
};

}  // namespace planemesh
