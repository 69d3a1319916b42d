// State and helpers shared by the methods of the improvement stage.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "planemesh/improve.hpp"
#include "planemesh/quality.hpp"

namespace planemesh::improve {

// The triangles around a vertex v in counter-clockwise order: triangles[i] is (v, vertices[i],
// vertices[i + 1]) up to rotation; for a closed ring the last one wraps around to vertices[0].
struct Ring {
  std::vector<VertexId> vertices;
  std::vector<TriangleId> triangles;
  bool closed = false;

  [[nodiscard]] std::size_t size() const { return vertices.size(); }
  [[nodiscard]] VertexId after(std::size_t i) const {
    return vertices[i + 1 == vertices.size() ? 0 : i + 1];
  }
};

// Fills `ring` for vertex v (which must be in a triangle). An open ring starts at the border of
// the mesh: vertices has one entry more than triangles.
void collect_ring(const Triangulation& mesh, VertexId v, Ring& ring);

struct Context {
  Context(Triangulation& m, std::vector<ConstraintSegment>& s, const Domain& d,
          const ImproveOptions& o)
      : mesh(m), segments(s), domain(d), options(o) {}

  Triangulation& mesh;
  std::vector<ConstraintSegment>& segments;
  const Domain& domain;
  const ImproveOptions& options;
  // Per vertex: an endpoint of a constrained edge, on the border of the mesh, or flagged
  // kVertexBoundary. Such vertices are never moved (but by sliding) nor deleted.
  std::vector<std::uint8_t> boundary;
  std::vector<std::uint32_t> degree;  // incident edges
  std::vector<VertexId> removed;      // deleted nodes, whose ids are unused until compaction
  // For slide_on_curves: per vertex the index of the segment starting and of the one ending
  // there, or an index >= segments.size() when there is none or more than one; and the curves,
  // evaluated on first use.
  std::vector<std::uint32_t> segment_from;
  std::vector<std::uint32_t> segment_to;
  std::vector<std::optional<Curve>> curves;
  Ring ring;  // scratch

  [[nodiscard]] bool movable(VertexId v) const {
    return !boundary[v] && !(mesh.vertex_flags(v) & kVertexFixed) &&
           mesh.vertex_triangle(v) != kInvalid;
  }
  // Registers a vertex added to the mesh (an interior node).
  void add_vertex_slot();
  const Curve& curve(EdgeId edge);
};

// True when new triangles whose smallest angle is `created` may replace triangles whose
// smallest angle is `replaced` under the guarantee (see ImproveOptions::min_angle_degrees).
[[nodiscard]] inline bool keeps_angle_guarantee(double guarantee, double replaced, double created) {
  return guarantee <= 0.0 || created >= std::min(guarantee, replaced);
}

[[nodiscard]] inline double min_angle_of(const Triangulation& mesh, TriangleId t) {
  const auto v = mesh.vertices(t);
  return min_angle_degrees(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
}

// Whether flipping half-edge h (unconstrained, with a twin) gives two strictly counter-clockwise
// triangles, i.e. whether its quadrilateral is strictly convex.
[[nodiscard]] bool flip_is_valid(const Triangulation& mesh, HalfEdge h);
// Whether the flip of h keeps the angle guarantee.
[[nodiscard]] bool flip_keeps_guarantee(const Triangulation& mesh, HalfEdge h, double guarantee);
// Flips h and updates the degrees of the four vertices involved.
void flip_counted(Context& context, HalfEdge h);

// The methods of one pass; each returns the number of operations it made.
std::size_t remove_sparse_nodes(Context& context);
std::size_t split_dense_nodes(Context& context);
std::size_t balance_degrees(Context& context);
std::size_t smooth_nodes(Context& context, SmoothingMethod method);
std::size_t swap_edges(Context& context);

}  // namespace planemesh::improve
