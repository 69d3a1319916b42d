#include "delaunay/lawson.hpp"

#include <string>

#include "planemesh/error.hpp"

namespace planemesh {

std::uint64_t restore_delaunay(Triangulation& mesh, std::vector<HalfEdge>& stack) {
  std::uint64_t flips = 0;
  const std::uint64_t vertices = mesh.vertex_count();
  const std::uint64_t limit = vertices * vertices / 2 + 1024;
  while (!stack.empty()) {
    if (flips > limit)
      throw Error(ErrorCode::kInternal, "restoring the Delaunay property took more than " +
                                            std::to_string(limit) + " flips on " +
                                            std::to_string(vertices) + " vertices");
    const HalfEdge h = stack.back();
    stack.pop_back();
    const TriangleId t = triangle_of(h);
    if (!mesh.is_live(t)) continue;
    const HalfEdge g = mesh.twin(h);
    if (g == kInvalid || mesh.is_constrained(h)) continue;
    if (mesh.in_circumcircle(t, mesh.point(mesh.apex(g))) != Sign::kPositive) continue;
    const TriangleId u = triangle_of(g);
    const int k = local_of(h);
    const int ku = local_of(g);
    mesh.flip(h);
    ++flips;
    stack.push_back(half_edge(t, k));
    stack.push_back(half_edge(t, prev_index(k)));
    stack.push_back(half_edge(u, ku));
    stack.push_back(half_edge(u, prev_index(ku)));
  }
  return flips;
}

}  // namespace planemesh
