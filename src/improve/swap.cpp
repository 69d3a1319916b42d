// Edge swapping: by the inner-angle criterion (paper §6.2, Fig. 23-24) and to balance node
// degrees (§6.3.2, Fig. 30-31). Constrained edges are never swapped.
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <string>

#include "improve/improve_internal.hpp"
#include "planemesh/error.hpp"

namespace planemesh::improve {

std::size_t swap_edges(Context& context) {
  Triangulation& mesh = context.mesh;
  std::vector<HalfEdge>& stack = context.edge_stack;
  std::size_t swaps = 0;
  // Lawson's algorithm: a swap can make the four edges around its quadrilateral fail, so they
  // are queued and settled before the sweep goes on. Every swap lowers the lifted
  // triangulation, so an edge swapped away never comes back: a sweep makes fewer swaps than
  // there are pairs of vertices, and the stack holds four edges per swap at most. Past that
  // bound the mesh is broken, which is an error rather than an endless loop.
  const auto vertices = static_cast<std::uint64_t>(mesh.vertex_count());
  const std::uint64_t swap_bound = vertices * vertices / 2 + 1;
  auto settle = [&](HalfEdge h) {
    const HalfEdge g = mesh.twin(h);
    if (g == kInvalid || mesh.is_constrained(h)) return;
    const TriangleId t = triangle_of(h);
    if (mesh.in_circumcircle(t, mesh.point(mesh.apex(g))) != Sign::kPositive) return;
    // The two angles opposite the edge sum to more than pi. The fourth vertex then lies in the
    // part of the circumcircle beyond the edge, inside the angle of the apex: the quadrilateral
    // is strictly convex, so the concave case of Fig. 24b never passes the test.
    assert(flip_is_valid(mesh, h));
    if (!flip_keeps_bounds(context, h)) return;
    const TriangleId u = triangle_of(g);
    const int k = local_of(h);
    const int ku = local_of(g);
    if (swaps >= swap_bound) {
      throw Error(ErrorCode::kInternal,
                  "inner-angle swaps did not terminate: " + std::to_string(swaps) +
                      " swaps in one sweep over a mesh of " + std::to_string(vertices) +
                      " vertices, at the edge " + std::to_string(mesh.origin(h)) + "-" +
                      std::to_string(mesh.destination(h)));
    }
    flip_counted(context, h);
    ++swaps;
    // After the flip t = (a, b, d) keeps a at k and u = (d, c, a) keeps d at ku; the outer
    // edges are those opposite a and d and those opposite the new diagonal's far ends.
    stack.push_back(half_edge(t, k));
    stack.push_back(half_edge(t, prev_index(k)));
    stack.push_back(half_edge(u, ku));
    stack.push_back(half_edge(u, prev_index(ku)));
  };
  stack.clear();
  const auto capacity = static_cast<TriangleId>(mesh.triangle_capacity());
  // The triangles lie in the refinement's order, so the one across an edge, whose apex the test
  // reads, is anywhere in memory: nearly every edge waited for main memory. A block of
  // triangles first reads the apexes across its edges (and prefetches their points) in a loop of
  // independent loads, which the processor overlaps; the tests then find them in cache.
  constexpr TriangleId kBlock = 32;
  for (TriangleId block = 0; block < capacity; block += kBlock) {
    const TriangleId end = std::min<TriangleId>(capacity, block + kBlock);
    for (TriangleId t = block; t < end; ++t) {
      for (int k = 0; k < 3; ++k) {
        const HalfEdge g = mesh.twin(half_edge(t, k));
        if (g != kInvalid) __builtin_prefetch(&mesh.point(mesh.apex(g)));
      }
    }
    for (TriangleId t = block; t < end; ++t) {
      if (!mesh.is_live(t)) continue;
      for (int k = 0; k < 3; ++k) {
        const HalfEdge h = half_edge(t, k);
        if (h > mesh.twin(h)) continue;  // each edge once (kInvalid is the largest id)
        settle(h);
        while (!stack.empty()) {
          const HalfEdge e = stack.back();
          stack.pop_back();
          settle(e);
        }
      }
    }
  }
  return swaps;
}

std::size_t balance_degrees(Context& context) {
  Triangulation& mesh = context.mesh;
  const auto& boundary = context.boundary;
  const auto& degree = context.degree;
  std::size_t swaps = 0;
  const auto capacity = static_cast<TriangleId>(mesh.triangle_capacity());
  // A triangle whose three vertices all have degree 5 or 6 stops at the first test below on each
  // of its edges: checking the whole triangle at once saves the other reads where most
  // triangles end.
  auto regular = [](std::uint32_t d) { return d - 5 <= 1; };
  for (TriangleId t = 0; t < capacity; ++t) {
    prefetch_corners(mesh, t + kPrefetchAhead, [&](VertexId v) { return &degree[v]; });
    if (!mesh.is_live(t)) continue;
    const auto corners = mesh.vertices(t);
    if (regular(degree[corners[0]]) && regular(degree[corners[1]]) && regular(degree[corners[2]])) {
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      // Fig. 31: the edge 2-4 runs from origin to destination; 1 and 3 are the apexes.
      const VertexId n1 = mesh.apex(h);
      const VertexId n2 = mesh.origin(h);
      const VertexId n4 = mesh.destination(h);
      // n2 + n4 - n1 - n3 > 2 needs an end of degree >= 7 or an apex of degree <= 4 (with ends
      // of at most 6 and apexes of at least 5 it is at most 2). The edge is seen from both of
      // its triangles, so looking at this side's apex only is enough to skip it cheaply; most
      // edges end here, before the triangle across is read.
      if (degree[n2] < 7 && degree[n4] < 7 && degree[n1] > 4) continue;
      const HalfEdge g = mesh.twin(h);
      if (g == kInvalid || mesh.is_constrained(h)) continue;
      const VertexId n3 = mesh.apex(g);
      if (boundary[n1] || boundary[n2] || boundary[n3] || boundary[n4]) continue;
      const auto excess = static_cast<long>(degree[n2]) + degree[n4] - degree[n1] - degree[n3];
      if (excess <= 2) continue;
      if (!flip_is_valid(mesh, h) || !flip_keeps_bounds(context, h)) continue;
      flip_counted(context, h);
      ++swaps;
    }
  }
  return swaps;
}

}  // namespace planemesh::improve
