// Each edge is filed under its smaller vertex (a counting sort, so the work is linear in the
// triangle count), and the edges filed under one vertex are sorted by their other vertex so that
// equal edges sit side by side.
#include "io/mesh_neighbors.hpp"

#include <algorithm>
#include <utility>

#include "planemesh/error.hpp"

namespace planemesh::io::detail {

std::vector<std::array<TriangleId, 3>> compute_neighbors(
    const std::vector<std::array<VertexId, 3>>& triangles, std::size_t vertex_count,
    const MeshItemNames& names) {
  struct Entry {
    VertexId other;
    TriangleId triangle;
  };
  const auto edge_of = [&](std::size_t t, int k) {
    return std::pair{triangles[t][(k + 1) % 3], triangles[t][(k + 2) % 3]};
  };
  std::vector<std::size_t> start(vertex_count + 1, 0);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = edge_of(t, k);
      ++start[std::min(a, b) + 1];
    }
  }
  for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<Entry> entries(start[vertex_count]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const auto [a, b] = edge_of(t, k);
        entries[fill[std::min(a, b)]++] = {std::max(a, b), static_cast<TriangleId>(t)};
      }
    }
  }
  // The local index k of the edge {low, high} in triangle t.
  const auto local_edge = [&](TriangleId t, VertexId low, VertexId high) {
    for (int k = 0; k < 3; ++k) {
      const auto [a, b] = edge_of(t, k);
      if (std::min(a, b) == low && std::max(a, b) == high) return k;
    }
    return 0;
  };

  std::vector<std::array<TriangleId, 3>> neighbors(triangles.size(),
                                                   {kInvalid, kInvalid, kInvalid});
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const auto low = static_cast<VertexId>(v);
    Entry* begin = entries.data() + start[v];
    Entry* end = entries.data() + start[v + 1];
    // Ties broken by triangle, so that messages list the triangles in file order.
    std::sort(begin, end, [](const Entry& p, const Entry& q) {
      return p.other != q.other ? p.other < q.other : p.triangle < q.triangle;
    });
    for (Entry* run = begin; run != end;) {
      Entry* run_end = run + 1;
      while (run_end != end && run_end->other == run->other) ++run_end;
      const VertexId high = run->other;
      if (run_end - run > 2) {
        throw Error(ErrorCode::kInvalidInput,
                    names.source + ": the edge between vertices " + names.vertex(low) + " and " +
                        names.vertex(high) + " is shared by more than two triangles (" +
                        names.triangle(run[0].triangle) + ", " + names.triangle(run[1].triangle) +
                        ", " + names.triangle(run[2].triangle) + ")");
      }
      if (run_end - run == 2) {
        const TriangleId t0 = run[0].triangle;
        const TriangleId t1 = run[1].triangle;
        const int k0 = local_edge(t0, low, high);
        const int k1 = local_edge(t1, low, high);
        if (edge_of(t0, k0).first == edge_of(t1, k1).first) {
          throw Error(ErrorCode::kInvalidInput,
                      names.source + ": triangles " + names.triangle(t0) + " and " +
                          names.triangle(t1) + " run along the edge between vertices " +
                          names.vertex(low) + " and " + names.vertex(high) +
                          " in the same direction: they overlap, or one is not counter-clockwise");
        }
        neighbors[t0][static_cast<std::size_t>(k0)] = t1;
        neighbors[t1][static_cast<std::size_t>(k1)] = t0;
      }
      run = run_end;
    }
  }
  return neighbors;
}

}  // namespace planemesh::io::detail
