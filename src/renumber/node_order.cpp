// The node orders of the renumbering stage (paper §7) and the matrix profile they are judged by.
//
// The node graph is built once in compressed rows (CSR): row v lists the vertices that share a
// triangle edge with v, sorted by id and without repeats. Every method then scans each connected
// part breadth-first; a scan takes the not yet visited neighbours of each vertex in increasing
// order of a key that the method chooses, which makes every order deterministic. The scratch
// marks of a scan are cleared through its own visiting list, so a part costs time in its own
// size only and the whole order is near-linear (the only sorts are of one vertex's neighbours,
// and the distance correction's sort of each part).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>

#include "planemesh/error.hpp"
#include "planemesh/renumber.hpp"

namespace planemesh {

namespace {

void check_triangle_vertices(const Mesh& mesh) {
  const std::size_t n = mesh.points.size();
  if (n >= kInvalid) {
    throw Error(ErrorCode::kInvalidInput,
                "cannot renumber " + std::to_string(n) + " vertices: ids are 32-bit");
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexId v : mesh.triangles[t]) {
      if (v >= n) {
        throw Error(ErrorCode::kInvalidInput,
                    "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                        " of a mesh with " + std::to_string(n) + " vertices");
      }
    }
  }
}

class NodeGraph {
 public:
  explicit NodeGraph(const Mesh& mesh) : start_(mesh.points.size() + 1, 0) {
    const std::size_t n = mesh.points.size();
    auto for_each_edge = [&](auto&& visit) {
      for (const auto& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
          const VertexId a = t[static_cast<std::size_t>(k)];
          const VertexId b = t[static_cast<std::size_t>(k == 2 ? 0 : k + 1)];
          if (a != b) visit(a, b);
        }
      }
    };
    // Each interior edge arrives once from either triangle; the repeats go after the fill.
    for_each_edge([&](VertexId a, VertexId b) {
      ++start_[a + 1];
      ++start_[b + 1];
    });
    for (std::size_t v = 0; v < n; ++v) start_[v + 1] += start_[v];
    adjacent_.resize(start_[n]);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for_each_edge([&](VertexId a, VertexId b) {
      adjacent_[fill[a]++] = b;
      adjacent_[fill[b]++] = a;
    });
    std::size_t kept = 0;
    for (std::size_t v = 0; v < n; ++v) {
      const auto first = adjacent_.begin() + static_cast<std::ptrdiff_t>(start_[v]);
      const auto last = adjacent_.begin() + static_cast<std::ptrdiff_t>(start_[v + 1]);
      std::sort(first, last);
      const auto unique_end = std::unique(first, last);
      start_[v] = kept;
      kept = static_cast<std::size_t>(
          std::copy(first, unique_end, adjacent_.begin() + static_cast<std::ptrdiff_t>(kept)) -
          adjacent_.begin());
    }
    start_[n] = kept;
    adjacent_.resize(kept);
  }

  [[nodiscard]] std::size_t vertex_count() const { return start_.size() - 1; }
  [[nodiscard]] std::uint32_t degree(VertexId v) const {
    return static_cast<std::uint32_t>(start_[v + 1] - start_[v]);
  }
  [[nodiscard]] std::span<const VertexId> neighbours(VertexId v) const {
    return {adjacent_.data() + start_[v], degree(v)};
  }

 private:
  std::vector<std::size_t> start_;
  std::vector<VertexId> adjacent_;
};

class Scanner {
 public:
  explicit Scanner(const NodeGraph& graph) : graph_(graph), seen_(graph.vertex_count(), 0) {}

  // Visits the part of `root` breadth-first into `visit`, the new neighbours of each vertex in
  // increasing key(v) (keys are unique within a part).
  template <class Key>
  void scan(VertexId root, Key key, std::vector<VertexId>& visit) {
    visit.clear();
    visit.push_back(root);
    seen_[root] = 1;
    for (std::size_t i = 0; i < visit.size(); ++i) {
      const std::size_t first_new = visit.size();
      for (const VertexId w : graph_.neighbours(visit[i])) {
        if (seen_[w]) continue;
        seen_[w] = 1;
        visit.push_back(w);
      }
      // A handful of new neighbours at a time: insertion sort beats std::sort here.
      for (std::size_t j = first_new + 1; j < visit.size(); ++j) {
        const VertexId w = visit[j];
        const auto wk = key(w);
        std::size_t p = j;
        for (; p > first_new && key(visit[p - 1]) > wk; --p) visit[p] = visit[p - 1];
        visit[p] = w;
      }
    }
    clear(visit);
  }

  // The rooted level structure of George and Liu: visits the part of `root` level by level
  // into `visit`; returns the number of levels and sets `last_level` to where the last begins.
  std::size_t levels(VertexId root, std::vector<VertexId>& visit, std::size_t& last_level) {
    visit.clear();
    visit.push_back(root);
    seen_[root] = 1;
    std::size_t count = 0;
    for (std::size_t begin = 0; begin < visit.size();) {
      const std::size_t end = visit.size();
      last_level = begin;
      ++count;
      for (std::size_t i = begin; i < end; ++i) {
        for (const VertexId w : graph_.neighbours(visit[i])) {
          if (seen_[w]) continue;
          seen_[w] = 1;
          visit.push_back(w);
        }
      }
      begin = end;
    }
    clear(visit);
    return count;
  }

 private:
  void clear(const std::vector<VertexId>& visit) {
    for (const VertexId v : visit) seen_[v] = 0;
  }

  const NodeGraph& graph_;
  std::vector<std::uint8_t> seen_;
};

// §7 leaves the starting node open ("the choice of the first (starting) node has significant
// impact on the effectiveness"). The node of lowest x (ties: lowest id) is an extreme of the part
// whatever the input numbering, and on the shared corpus it led the passes to narrower bands than
// the lowest id or a George-Liu pseudo-peripheral node did.
VertexId leftmost(VertexId first, const Mesh& mesh, Scanner& scanner,
                  std::vector<VertexId>& visit) {
  std::size_t last_level = 0;
  scanner.levels(first, visit, last_level);
  VertexId best = first;
  for (const VertexId v : visit) {
    const double x = mesh.points[v].x;
    const double bx = mesh.points[best].x;
    if (x < bx || (x == bx && v < best)) best = v;
  }
  return best;
}

// The paper's passes over one part. `rank` holds the numbering of the previous pass (at first
// the input ids) and receives the new one, within the part from 0 to size - 1. A forward pass
// numbers upward in visiting order and takes the neighbours of a vertex in increasing rank; a
// backward pass is the same pass on the reversed numbering: it numbers downward and takes them in
// decreasing rank. Leaves the last pass's visiting list in `visit` and returns its start.
VertexId paper_passes(VertexId start, Scanner& scanner, std::vector<VertexId>& rank,
                      std::vector<VertexId>& visit) {
  // One forward pass and three more. The last one runs backward, so the part is numbered against
  // its scan as in reverse Cuthill-McKee, which keeps the profile lower than a forward numbering
  // does (the band is the same either way).
  constexpr int kPasses = 4;
  for (int pass = 0; pass < kPasses; ++pass) {
    const bool forward = pass % 2 == 0;
    if (forward) {
      scanner.scan(
          start, [&](VertexId v) { return rank[v]; }, visit);
    } else {
      scanner.scan(
          start, [&](VertexId v) { return kInvalid - rank[v]; }, visit);
    }
    const auto size = static_cast<VertexId>(visit.size());
    for (VertexId i = 0; i < size; ++i) rank[visit[i]] = forward ? i : size - 1 - i;
    if (pass + 1 < kPasses) start = visit.back();
  }
  return start;
}

// George and Liu's pseudo-peripheral node finder: from a root (any node will do; the caller
// passes the part's lowest id), move to a node of least degree in the last level as long as that
// lengthens the level structure.
VertexId pseudo_peripheral(VertexId root, const NodeGraph& graph, Scanner& scanner,
                           std::vector<VertexId>& visit) {
  std::size_t last = 0;
  std::size_t depth = scanner.levels(root, visit, last);
  for (;;) {
    VertexId candidate = visit[last];
    for (std::size_t i = last + 1; i < visit.size(); ++i) {
      const VertexId v = visit[i];
      const std::uint32_t dv = graph.degree(v);
      const std::uint32_t dc = graph.degree(candidate);
      if (dv < dc || (dv == dc && v < candidate)) candidate = v;
    }
    const std::size_t candidate_depth = scanner.levels(candidate, visit, last);
    if (candidate_depth <= depth) return candidate;
    depth = candidate_depth;
  }
}

// Gives the part its block of new ids from `base`, the last visited vertex first: both the
// reverse Cuthill-McKee order and the paper's last (backward) pass number against the scan.
void place_reversed(std::span<const VertexId> visit, VertexId base, std::vector<VertexId>& new_id) {
  const auto size = static_cast<VertexId>(visit.size());
  for (VertexId i = 0; i < size; ++i) new_id[visit[i]] = base + size - 1 - i;
}

// The correction for distances: the part sorted by Euclidean distance from `start`, ties in the
// order of the passes. The last pass ran backward, so the distance grows toward the low ids.
void sort_by_distance(const Mesh& mesh, VertexId start, std::vector<VertexId>& visit) {
  const Point& s = mesh.points[start];
  std::vector<std::pair<double, VertexId>> keyed(visit.size());
  for (std::size_t i = 0; i < visit.size(); ++i) {
    const Point& p = mesh.points[visit[i]];
    const double dx = p.x - s.x;
    const double dy = p.y - s.y;
    keyed[i] = {dx * dx + dy * dy, static_cast<VertexId>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<VertexId> sorted(visit.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) sorted[i] = visit[keyed[i].second];
  visit.swap(sorted);
}

}  // namespace

std::vector<VertexId> renumbering_order(const Mesh& mesh, RenumberMethod method) {
  check_triangle_vertices(mesh);
  const auto n = static_cast<VertexId>(mesh.points.size());
  std::vector<VertexId> new_id(n, kInvalid);
  if (method == RenumberMethod::kNone) {
    for (VertexId v = 0; v < n; ++v) new_id[v] = v;
    return new_id;
  }
  const NodeGraph graph(mesh);
  Scanner scanner(graph);
  std::vector<VertexId> visit;
  std::vector<VertexId> rank;
  if (method != RenumberMethod::kRcm) {
    rank.resize(n);
    for (VertexId v = 0; v < n; ++v) rank[v] = v;
  }
  VertexId next = 0;
  for (VertexId first = 0; first < n; ++first) {
    if (new_id[first] != kInvalid || graph.degree(first) == 0) continue;
    if (method == RenumberMethod::kRcm) {
      const VertexId root = pseudo_peripheral(first, graph, scanner, visit);
      scanner.scan(
          root,
          [&](VertexId v) {
            return (static_cast<std::uint64_t>(graph.degree(v)) << 32) | std::uint64_t{v};
          },
          visit);
    } else {
      const VertexId start =
          paper_passes(leftmost(first, mesh, scanner, visit), scanner, rank, visit);
      if (method == RenumberMethod::kBfsDistance) sort_by_distance(mesh, start, visit);
    }
    place_reversed(visit, next, new_id);
    next += static_cast<VertexId>(visit.size());
  }
  for (VertexId v = 0; v < n; ++v) {
    if (new_id[v] == kInvalid) new_id[v] = next++;
  }
  return new_id;
}

MatrixProfile matrix_profile(const Mesh& mesh) {
  check_triangle_vertices(mesh);
  const auto n = static_cast<VertexId>(mesh.points.size());
  // Every vertex of a triangle shares an edge with the other two, so the lowest column of row v
  // is the lowest vertex of the triangles around v.
  std::vector<VertexId> lowest(n);
  for (VertexId v = 0; v < n; ++v) lowest[v] = v;
  MatrixProfile result;
  for (const auto& t : mesh.triangles) {
    const VertexId lo = std::min({t[0], t[1], t[2]});
    const VertexId hi = std::max({t[0], t[1], t[2]});
    result.bandwidth = std::max<std::uint64_t>(result.bandwidth, hi - lo);
    for (const VertexId v : t) lowest[v] = std::min(lowest[v], lo);
  }
  for (VertexId v = 0; v < n; ++v) result.profile += v - lowest[v];
  return result;
}

}  // namespace planemesh
