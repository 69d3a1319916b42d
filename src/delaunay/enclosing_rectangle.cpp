#include "delaunay/enclosing_rectangle.hpp"

#include <algorithm>
#include <cmath>

#include "delaunay/lawson.hpp"

namespace planemesh {

namespace {

// Moves a bound outward by `margin`, and further if rounding would leave it on the box.
double outward(double bound, double margin, double direction) {
  double value = bound + direction * margin;
  while ((direction < 0 && !(value < bound)) || (direction > 0 && !(value > bound))) {
    margin *= 2;
    value = bound + direction * margin;
  }
  return value;
}

// Walks clockwise around corner c from any of its triangles to the one whose edge c -> next
// vertex is on the hull, then counter-clockwise collecting the link vertices q_0 .. q_m and the
// triangles (c, q_j, q_j+1).
void collect_corner_fan(const Triangulation& mesh, VertexId c, std::vector<VertexId>& link,
                        std::vector<TriangleId>& fan) {
  link.clear();
  fan.clear();
  TriangleId t = mesh.vertex_triangle(c);
  for (;;) {
    const int i = mesh.index_of(t, c);
    const HalfEdge before = mesh.twin(half_edge(t, prev_index(i)));  // across c -> v[i+1]
    if (before == kInvalid) break;
    t = triangle_of(before);
  }
  for (;;) {
    const int i = mesh.index_of(t, c);
    if (link.empty()) link.push_back(mesh.vertex(t, next_index(i)));
    link.push_back(mesh.vertex(t, prev_index(i)));
    fan.push_back(t);
    const HalfEdge after = mesh.twin(half_edge(t, next_index(i)));  // across v[i+2] -> c
    if (after == kInvalid) break;
    t = triangle_of(after);
  }
}

void remove_corner(Triangulation& mesh, VertexId c, std::vector<HalfEdge>& to_legalize) {
  std::vector<VertexId> link;
  std::vector<TriangleId> fan;
  collect_corner_fan(mesh, c, link, fan);

  std::vector<VertexId> chain{link[0]};
  std::vector<TriangleId> chain_fan;  // chain_fan[j] = (c, chain[j], chain[j+1])
  for (std::size_t j = 1; j < link.size(); ++j) {
    chain.push_back(link[j]);
    chain_fan.push_back(fan[j - 1]);
    while (chain.size() >= 3) {
      const VertexId x = chain[chain.size() - 3];
      const VertexId y = chain[chain.size() - 2];
      const VertexId z = chain[chain.size() - 1];
      // y is reflex seen from the rest of the mesh: flipping c-y makes (x, y, z) and (c, x, z).
      // The corner angle is at most 90 degrees, so (c, x, z) is counter-clockwise whenever
      // (x, y, z) is; the second test only guards that reasoning.
      if (mesh.orient(x, y, z) != Sign::kPositive || mesh.orient(c, x, z) != Sign::kPositive) break;
      const TriangleId cxy = chain_fan[chain_fan.size() - 2];
      const int ix = mesh.index_of(cxy, x);
      const HalfEdge yc = half_edge(cxy, ix);  // the edge y -> c, opposite x
      const TriangleId cyz = triangle_of(mesh.twin(yc));
      mesh.flip(yc);
      // cxy is now (x, y, z) and cyz is (z, c, x).
      for (int k = 0; k < 3; ++k) to_legalize.push_back(half_edge(cxy, k));
      chain.erase(chain.end() - 2);
      chain_fan.pop_back();
      chain_fan.back() = cyz;
    }
  }
  // The chain edges become hull edges; their vertices keep the triangle across as their own.
  for (std::size_t j = 0; j < chain_fan.size(); ++j) {
    const TriangleId t = chain_fan[j];
    const HalfEdge outer = mesh.twin(half_edge(t, mesh.index_of(t, c)));
    mesh.remove_triangle(t);
    if (outer == kInvalid) continue;
    mesh.set_vertex_triangle(chain[j], triangle_of(outer));
    mesh.set_vertex_triangle(chain[j + 1], triangle_of(outer));
  }
}

}  // namespace

VertexId add_enclosing_rectangle(Triangulation& mesh, const BoundingBox& box) {
  const double extent = std::max(box.width(), box.height());
  const double margin =
      extent > 0 ? 0.5 * extent : std::max(1.0, std::abs(box.min.x) + std::abs(box.min.y));
  const double x0 = outward(box.min.x, margin, -1);
  const double x1 = outward(box.max.x, margin, +1);
  const double y0 = outward(box.min.y, margin, -1);
  const double y1 = outward(box.max.y, margin, +1);
  const auto flags = static_cast<std::uint8_t>(kVertexEnclosing | kVertexFixed);
  const VertexId first = mesh.add_vertex({x0, y0}, 1.0, flags);
  mesh.add_vertex({x1, y0}, 1.0, flags);
  mesh.add_vertex({x1, y1}, 1.0, flags);
  mesh.add_vertex({x0, y1}, 1.0, flags);
  // (c0, c1, c2) and (c0, c2, c3) share the diagonal c0-c2: edge 1 of the first, edge 2 of the
  // second.
  const TriangleId lower = mesh.add_triangle(first, first + 1, first + 2);
  const TriangleId upper = mesh.add_triangle(first, first + 2, first + 3);
  mesh.link(half_edge(lower, 1), half_edge(upper, 2));
  return first;
}

void remove_enclosing_rectangle(Triangulation& mesh, VertexId first_corner) {
  std::vector<HalfEdge> to_legalize;
  for (VertexId c = first_corner; c < first_corner + 4; ++c) {
    if (mesh.vertex_triangle(c) == kInvalid) mesh.rebuild_vertex_triangles();
    if (mesh.vertex_triangle(c) == kInvalid) continue;  // every triangle around it is gone
    remove_corner(mesh, c, to_legalize);
  }
  restore_delaunay(mesh, to_legalize);
  mesh.rebuild_vertex_triangles();
  mesh.truncate_vertices(first_corner);
}

}  // namespace planemesh
