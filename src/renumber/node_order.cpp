// The node orders of the renumbering stage (paper §7) and the matrix profile they are judged by.
//
// The node graph is built once in compressed rows (CSR): row v lists the vertices that share a
// triangle edge with v, without repeats, the vertices named along a Hilbert curve so that a scan
// in any direction reads nearby rows. Every method then scans each connected part
// breadth-first; a scan takes the not yet visited neighbours of each vertex in increasing order
// of a key that the method chooses, which makes every order deterministic. The scratch marks of
// a scan are cleared through its own visiting list, or are the numbering a pass writes anyway
// (reset in one sweep of the part), so a part costs time in its own size only and the whole
// order is linear in the mesh size (the only sorts are of the few new neighbours of one vertex).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>

#include "planemesh/delaunay.hpp"
#include "planemesh/error.hpp"
#include "planemesh/large_array.hpp"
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

// Offset is the type of the row offsets: 32 bits whenever the rows fit, which makes the graph
// smaller in cache during the many scans.
template <class Offset>
class NodeGraph {
 public:
  NodeGraph() = default;

  // The graph of the mesh with vertex v named name[v].
  NodeGraph(const Mesh& mesh, std::span<const VertexId> name) : start_(mesh.points.size() + 1, 0) {
    const std::size_t n = mesh.points.size();
    auto for_each_edge = [&](auto&& visit) {
      for (const auto& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
          const VertexId a = name[t[static_cast<std::size_t>(k)]];
          const VertexId b = name[t[static_cast<std::size_t>(k == 2 ? 0 : k + 1)]];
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
    // The row starts serve as fill cursors: afterwards start_[v] is where row v ends.
    for_each_edge([&](VertexId a, VertexId b) {
      adjacent_[start_[a]++] = b;
      adjacent_[start_[b]++] = a;
    });
    // A row holds a dozen entries or so, most of them twice. The repeats are dropped in one
    // sweep with a mark per vertex (the row that last listed it), which leaves each row in the
    // order the triangles filled it: every scan sorts the neighbours it takes by a key of its
    // own, and the other uses of a row (degrees, levels, extremes) do not depend on its order.
    // The marks stay in cache, since a row names vertices close to its own along the curve.
    std::vector<VertexId> listed_by(n, kInvalid);
    std::size_t kept = 0;
    std::size_t begin = 0;
    for (std::size_t v = 0; v < n; ++v) {
      const std::size_t row = kept;
      const std::size_t end = start_[v];
      for (std::size_t j = begin; j < end; ++j) {
        const VertexId w = adjacent_[j];
        if (listed_by[w] == v) continue;
        listed_by[w] = static_cast<VertexId>(v);
        adjacent_[kept++] = w;
      }
      start_[v] = row;
      begin = end;
    }
    start_[n] = kept;
    adjacent_.resize(kept);
  }

  // Replaces this graph by the part of `graph` made of `members` (a connected part, in
  // increasing order), its vertices renamed 0 .. size - 1 in that order: the rows are copied in
  // one sweep in the order they lie in memory. `local` (one entry per vertex of `graph`)
  // receives the new names.
  template <class Graph>
  void assign_part(const Graph& graph, std::span<const VertexId> members,
                   std::vector<VertexId>& local) {
    for (std::size_t i = 0; i < members.size(); ++i) local[members[i]] = static_cast<VertexId>(i);
    start_.resize(members.size() + 1);
    std::size_t entries = 0;
    for (const VertexId v : members) entries += graph.degree(v);
    adjacent_.resize(entries);
    std::size_t end = 0;
    start_[0] = 0;
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (const VertexId w : graph.neighbours(members[i])) adjacent_[end++] = local[w];
      start_[i + 1] = static_cast<Offset>(end);
    }
  }

  [[nodiscard]] std::size_t vertex_count() const { return start_.size() - 1; }
  [[nodiscard]] std::size_t entry_count() const { return adjacent_.size(); }
  [[nodiscard]] std::uint32_t degree(VertexId v) const {
    return static_cast<std::uint32_t>(start_[v + 1] - start_[v]);
  }
  [[nodiscard]] std::span<const VertexId> neighbours(VertexId v) const {
    return {adjacent_.data() + start_[v], degree(v)};
  }
  // Asks for the row of v ahead of its use. A breadth-first front crosses the part, so the rows
  // of the vertices in visiting order lie apart in memory: a scan asks for the row of the vertex
  // kRowsAhead places on in its visiting list, so that the loads overlap.
  void prefetch_row(VertexId v) const { __builtin_prefetch(adjacent_.data() + start_[v]); }

 private:
  // Tens of megabytes for a large mesh, filled once: in huge pages, where a fault per 4 KiB
  // page would cost more than the fill.
  LargeArray<Offset> start_;
  LargeArray<VertexId> adjacent_;
};

inline constexpr std::size_t kRowsAhead = 8;

template <class Graph>
void prefetch_ahead(const Graph& graph, const std::vector<VertexId>& visit, std::size_t i) {
  if (i + kRowsAhead < visit.size()) graph.prefetch_row(visit[i + kRowsAhead]);
}

// The visited marks of the scans, a byte per vertex so that they stay in cache even on the whole
// mesh's graph in a random numbering. A scan clears the marks it set through its visiting list,
// so it costs time in the size of its part only.
class Marks {
 public:
  explicit Marks(std::size_t count) : mark_(count, 0) {}

  // True the first time v is reached since the last clear.
  bool reach(VertexId v) {
    if (mark_[v] != 0) return false;
    mark_[v] = 1;
    return true;
  }
  void clear(std::span<const VertexId> reached) {
    for (const VertexId v : reached) mark_[v] = 0;
  }

 private:
  std::vector<std::uint8_t> mark_;
};

// Sorts visit[first, end) by increasing key. Mostly a handful of new neighbours at a time, where
// an insertion sort beats std::sort; but a node may have hundreds of thousands (the corner of a
// comb of unrefined teeth), which an insertion sort would take quadratic time over.
template <class Key>
void sort_new_neighbours(std::vector<VertexId>& visit, std::size_t first, std::size_t end,
                         Key key) {
  constexpr std::size_t kInsertionSortMax = 32;
  if (end - first > kInsertionSortMax) {
    std::sort(visit.begin() + static_cast<std::ptrdiff_t>(first),
              visit.begin() + static_cast<std::ptrdiff_t>(end),
              [&key](VertexId a, VertexId b) { return key(a) < key(b); });
    return;
  }
  for (std::size_t j = first + 1; j < end; ++j) {
    const VertexId w = visit[j];
    const auto wk = key(w);
    std::size_t p = j;
    for (; p > first && key(visit[p - 1]) > wk; --p) visit[p] = visit[p - 1];
    visit[p] = w;
  }
}

// Visits the part of `root` breadth-first into `visit`, the new neighbours of each vertex in
// increasing key(v) (keys are unique within a part).
template <class Graph, class Key>
void scan(const Graph& graph, Marks& marks, VertexId root, Key key, std::vector<VertexId>& visit) {
  visit.clear();
  visit.push_back(root);
  marks.reach(root);
  for (std::size_t i = 0; i < visit.size(); ++i) {
    prefetch_ahead(graph, visit, i);
    const std::size_t first_new = visit.size();
    for (const VertexId w : graph.neighbours(visit[i])) {
      if (marks.reach(w)) visit.push_back(w);
    }
    sort_new_neighbours(visit, first_new, visit.size(), key);
  }
  marks.clear(visit);
}

// The rooted level structure of George and Liu: visits the part of `root` level by level into
// `visit`; returns the number of levels and sets `last_level` to where the last begins.
template <class Graph>
std::size_t levels(const Graph& graph, Marks& marks, VertexId root, std::vector<VertexId>& visit,
                   std::size_t& last_level) {
  visit.clear();
  visit.push_back(root);
  marks.reach(root);
  std::size_t count = 0;
  for (std::size_t begin = 0; begin < visit.size();) {
    const std::size_t end = visit.size();
    last_level = begin;
    ++count;
    for (std::size_t i = begin; i < end; ++i) {
      prefetch_ahead(graph, visit, i);
      for (const VertexId w : graph.neighbours(visit[i])) {
        if (marks.reach(w)) visit.push_back(w);
      }
    }
    begin = end;
  }
  marks.clear(visit);
  return count;
}

// George and Liu's pseudo-peripheral node finder: from a root, move to a node of least degree in
// the last level as long as that lengthens the level structure; ties go to the lowest id(v).
template <class Graph, class Id>
VertexId pseudo_peripheral(VertexId root, const Graph& graph, Marks& marks,
                           std::vector<VertexId>& visit, Id id) {
  std::size_t last = 0;
  std::size_t depth = levels(graph, marks, root, visit, last);
  for (;;) {
    VertexId candidate = visit[last];
    for (std::size_t i = last + 1; i < visit.size(); ++i) {
      const VertexId v = visit[i];
      const std::uint32_t dv = graph.degree(v);
      const std::uint32_t dc = graph.degree(candidate);
      if (dv < dc || (dv == dc && id(v) < id(candidate))) candidate = v;
    }
    const std::size_t candidate_depth = levels(graph, marks, candidate, visit, last);
    if (candidate_depth <= depth) return candidate;
    depth = candidate_depth;
  }
}

// Band and envelope of a part numbered against a pass (its last node first), from the pass's
// numbering `rank` of the part's vertices 0 .. size - 1. Numbered against a forward pass, the
// highest-ranked neighbour of a row is its lowest column; against a backward pass, the
// lowest-ranked one. A row adds its distance to that column.
class ReversedPassQuality {
 public:
  explicit ReversedPassQuality(bool forward) : forward_(forward) {}

  void add_row(VertexId rank, VertexId lowest_neighbour_rank, VertexId highest_neighbour_rank) {
    const VertexId reach = forward_ ? std::max(highest_neighbour_rank, rank) - rank
                                    : rank - std::min(lowest_neighbour_rank, rank);
    quality_.profile += reach;
    quality_.bandwidth = std::max<std::uint64_t>(quality_.bandwidth, reach);
  }
  [[nodiscard]] const MatrixProfile& quality() const { return quality_; }

 private:
  bool forward_;
  MatrixProfile quality_;
};

// Two numberings of a part's vertices side by side, the previous pass's and the one being made:
// a scan reads both for every neighbour it meets, from one cache line.
using PassNumbers = LargeArray<std::array<VertexId, 2>>;

template <class Graph>
MatrixProfile reversed_pass_quality(const Graph& graph, const PassNumbers& numbers,
                                    std::size_t column, bool forward) {
  ReversedPassQuality quality(forward);
  for (VertexId v = 0; v < numbers.size(); ++v) {
    const VertexId rank = numbers[v][column];
    VertexId lowest = rank;
    VertexId highest = rank;
    for (const VertexId w : graph.neighbours(v)) {
      lowest = std::min(lowest, numbers[w][column]);
      highest = std::max(highest, numbers[w][column]);
    }
    quality.add_row(rank, lowest, highest);
  }
  return quality.quality();
}

// One of the paper's passes over a part from `start`: a breadth-first scan that takes the new
// neighbours of a vertex in increasing (forward) or decreasing (backward) number of the previous
// pass, column `from` of `numbers`. It writes its own numbering, upward in visiting order
// (forward) or downward (backward), to the other column and returns the node it numbered last;
// that column, cleared to kInvalid first, also marks the vertices already reached. The scan
// reads the number of every neighbour of every vertex anyway, so it also measures the previous
// numbering into `measured`, which saves a sweep per pass.
template <class Graph>
VertexId paper_pass(const Graph& graph, VertexId start, bool forward, PassNumbers& numbers,
                    std::size_t from, std::vector<VertexId>& visit, ReversedPassQuality& measured) {
  const std::size_t to = 1 - from;
  const auto size = static_cast<VertexId>(numbers.size());
  for (auto& number : numbers) number[to] = kInvalid;
  auto number = [&](std::size_t i) {
    numbers[visit[i]][to] =
        forward ? static_cast<VertexId>(i) : size - 1 - static_cast<VertexId>(i);
  };
  visit.clear();
  visit.push_back(start);
  number(0);
  for (std::size_t i = 0; i < visit.size(); ++i) {
    prefetch_ahead(graph, visit, i);
    const VertexId v = visit[i];
    const std::size_t first_new = visit.size();
    const VertexId rank = numbers[v][from];
    VertexId lowest = rank;
    VertexId highest = rank;
    for (const VertexId w : graph.neighbours(v)) {
      auto& pair = numbers[w];
      lowest = std::min(lowest, pair[from]);
      highest = std::max(highest, pair[from]);
      if (pair[to] == kInvalid) {
        pair[to] = 0;
        visit.push_back(w);
      }
    }
    measured.add_row(rank, lowest, highest);
    if (forward) {
      sort_new_neighbours(visit, first_new, visit.size(),
                          [&](VertexId w) { return numbers[w][from]; });
    } else {
      sort_new_neighbours(visit, first_new, visit.size(),
                          [&](VertexId w) { return kInvalid - numbers[w][from]; });
    }
    for (std::size_t j = first_new; j < visit.size(); ++j) number(j);
  }
  return visit.back();
}

double squared_distance(const Point& a, const Point& b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// One part by the paper's scheme: new_id[part[v]] = first_id + the new number of v within the
// part, for `graph` the part's own graph (NodeGraph::assign_part).
//
// §7 leaves the start open ("the choice of the first (starting) node has significant impact on
// the effectiveness") and answers with the alternating passes: a forward breadth-first
// numbering, then three more in alternating directions, each from the node the previous pass
// numbered last; a pass takes the neighbours of a node in the order of the previous pass's
// numbering (at first the input ids). The passes run from a pseudo-peripheral node of George
// and Liu. Every pass is then a candidate, numbered against its scan (its last node first): as
// in reverse Cuthill-McKee, that keeps the envelope lower than numbering along the scan, with
// the same band (on the corpus the numbering along the scan never won). The choice among them
// is measured against reverse Cuthill-McKee (see below). A second start, the node of lowest x,
// ran four more passes: over the shared corpus (54 meshes) it lowered the mean ratios of band
// and envelope to reverse Cuthill-McKee's from 0.937 and 0.969 to 0.930 and 0.960, no mesh
// came within 5% of Cuthill-McKee's without it, and on the 1M-triangle benchmark mesh no pass
// from either start beat Cuthill-McKee's numbering while the second start cost a sixth of the
// stage's time.
// The correction for distances then scans once more from the start of the chosen pass, taking
// the new neighbours of each node nearest to that start first: the fronts stay breadth-first
// levels, so the band stays that of a level structure (sorting the whole part by distance, as
// the paper's words also read, numbers across holes and bends and multiplied the band by up to
// 13 on the corpus), and only the order within them follows the distance.
template <class Graph>
void number_part(const Mesh& mesh, const Graph& graph, std::span<const VertexId> part,
                 bool correct_for_distances, Marks& marks, std::vector<VertexId>& visit,
                 VertexId first_id, std::vector<VertexId>& new_id) {
  const auto size = static_cast<VertexId>(part.size());
  // George and Liu search from the node of lowest input id; local names.
  VertexId lowest_id = 0;
  for (VertexId i = 1; i < size; ++i) {
    if (part[i] < part[lowest_id]) lowest_id = i;
  }
  const VertexId root =
      pseudo_peripheral(lowest_id, graph, marks, visit, [&](VertexId v) { return part[v]; });

  // Cuthill and McKee's scan from the pseudo-peripheral node, reversed, is the yardstick and
  // the last candidate: it takes the neighbours by degree where the paper's passes take them by
  // the previous numbering. The one chosen has the smallest worse ratio to its band and
  // envelope, the first on a tie, so a pass of the paper wins whenever it is the better
  // balance, and the numbering is never worse than Cuthill-McKee's in both at once. With the
  // best of the paper's passes as the yardstick instead, an improved mesh around a flap kept a pass
  // whose envelope was 5% above Cuthill-McKee's. Measured first, it lets every pass be judged as
  // soon as it is measured: only the best numbering so far is kept, in one buffer.
  PassNumbers numbers(size);
  scan(
      graph, marks, root, [&](VertexId v) { return std::make_pair(graph.degree(v), part[v]); },
      visit);
  for (VertexId i = 0; i < size; ++i) numbers[visit[i]][0] = i;
  const MatrixProfile yardstick = reversed_pass_quality(graph, numbers, 0, true);
  auto worse_ratio = [&](const MatrixProfile& q) {
    return std::max(static_cast<double>(q.bandwidth) /
                        static_cast<double>(std::max<std::uint64_t>(yardstick.bandwidth, 1)),
                    static_cast<double>(q.profile) /
                        static_cast<double>(std::max<std::uint64_t>(yardstick.profile, 1)));
  };
  struct Chosen {
    double ratio;
    VertexId start;
    bool forward;
    bool yardstick;
  };
  Chosen chosen{worse_ratio(yardstick), root, true, true};
  std::vector<VertexId> numbering(size);
  for (VertexId v = 0; v < size; ++v) numbering[v] = numbers[v][0];
  auto add_candidate = [&](const MatrixProfile& quality, VertexId start, bool forward,
                           std::size_t column) {
    const double ratio = worse_ratio(quality);
    if (!(ratio < chosen.ratio || (chosen.yardstick && ratio == chosen.ratio))) return;
    chosen = {ratio, start, forward, false};
    for (VertexId v = 0; v < size; ++v) numbering[v] = numbers[v][column];
  };
  constexpr int kPasses = 4;
  std::size_t from = 0;
  for (VertexId i = 0; i < size; ++i) numbers[i][from] = part[i];
  VertexId start = root;
  VertexId previous_start = start;
  for (int pass = 0; pass < kPasses; ++pass) {
    const bool forward = pass % 2 == 0;
    ReversedPassQuality previous(!forward);
    const VertexId last = paper_pass(graph, start, forward, numbers, from, visit, previous);
    if (pass > 0) add_candidate(previous.quality(), previous_start, !forward, from);
    from = 1 - from;
    previous_start = start;
    start = last;
  }
  constexpr bool kLastForward = kPasses % 2 == 1;
  add_candidate(reversed_pass_quality(graph, numbers, from, kLastForward), previous_start,
                kLastForward, from);
  if (correct_for_distances) {
    const Point& origin = mesh.points[part[chosen.start]];
    std::vector<double> distance(size);
    for (VertexId i = 0; i < size; ++i) {
      distance[i] = squared_distance(mesh.points[part[i]], origin);
    }
    scan(
        graph, marks, chosen.start,
        [&](VertexId v) { return std::make_pair(distance[v], part[v]); }, visit);
    for (VertexId i = 0; i < size; ++i) new_id[part[visit[size - 1 - i]]] = first_id + i;
    return;
  }
  // Numbered against the pass: the node it visited last comes first.
  for (VertexId v = 0; v < size; ++v) {
    new_id[part[v]] = first_id + (chosen.forward ? size - 1 - numbering[v] : numbering[v]);
  }
}

// Reverse Cuthill-McKee over the part of `first`, numbered from first_id; returns the part's
// size. One scan is about what copying the part into a graph of its own would cost, so it runs
// on the whole mesh's graph, whose vertex v is vertex old_id[v] of the mesh.
template <class Graph>
VertexId number_part_rcm(const Graph& graph, std::span<const VertexId> old_id, VertexId first,
                         Marks& marks, std::vector<VertexId>& visit, VertexId first_id,
                         std::vector<VertexId>& new_id) {
  const VertexId root =
      pseudo_peripheral(first, graph, marks, visit, [&](VertexId v) { return old_id[v]; });
  scan(
      graph, marks, root,
      [&](VertexId v) {
        return (static_cast<std::uint64_t>(graph.degree(v)) << 32) | std::uint64_t{old_id[v]};
      },
      visit);
  const auto size = static_cast<VertexId>(visit.size());
  for (VertexId i = 0; i < size; ++i) new_id[old_id[visit[size - 1 - i]]] = first_id + i;
  return size;
}

// The vertices along a Hilbert curve over the points (old ids in that order), or in id order
// when a coordinate is not finite. The scans read the graph in this naming: breadth-first
// fronts in any direction then stay within a few stretches of memory, where the input
// numbering (or a numbering by one breadth-first scan, good for scans in its own direction
// only) made the passes miss the cache on most rows.
std::vector<VertexId> spatial_order(const Mesh& mesh) {
  const bool finite = std::all_of(mesh.points.begin(), mesh.points.end(), [](const Point& p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
  });
  if (finite) return insertion_order(mesh.points, InsertionOrder::kHilbert, 0);
  std::vector<VertexId> order(mesh.points.size());
  for (std::size_t v = 0; v < order.size(); ++v) order[v] = static_cast<VertexId>(v);
  return order;
}

// The connected parts of the graph, each a run of `members` listing its vertices in increasing
// order: part p is members[begin[p], begin[p + 1]). The parts come in the order of their lowest
// old id; vertices without an edge belong to none.
struct Parts {
  std::vector<VertexId> members;
  std::vector<std::size_t> begin;
};

template <class Graph>
Parts find_parts(const Graph& graph, std::span<const VertexId> name, std::vector<VertexId>& visit) {
  const std::size_t n = name.size();
  std::vector<VertexId> part_of(n, kInvalid);
  std::vector<std::size_t> size_of;
  for (std::size_t first = 0; first < n; ++first) {
    const VertexId root = name[first];
    if (part_of[root] != kInvalid || graph.degree(root) == 0) continue;
    const auto part = static_cast<VertexId>(size_of.size());
    visit.clear();
    visit.push_back(root);
    part_of[root] = part;
    for (std::size_t i = 0; i < visit.size(); ++i) {
      prefetch_ahead(graph, visit, i);
      for (const VertexId w : graph.neighbours(visit[i])) {
        if (part_of[w] == kInvalid) {
          part_of[w] = part;
          visit.push_back(w);
        }
      }
    }
    size_of.push_back(visit.size());
  }
  Parts parts;
  parts.begin.assign(size_of.size() + 1, 0);
  for (std::size_t p = 0; p < size_of.size(); ++p) parts.begin[p + 1] = parts.begin[p] + size_of[p];
  parts.members.resize(parts.begin.back());
  std::vector<std::size_t> cursor(parts.begin.begin(), parts.begin.end() - 1);
  for (VertexId v = 0; v < n; ++v) {
    if (part_of[v] != kInvalid) parts.members[cursor[part_of[v]]++] = v;
  }
  return parts;
}

// The order of every method but kNone on the mesh's graph in the naming `name` (old_id its
// inverse), whose row offsets are of type Offset.
template <class Offset>
void number_graph(const Mesh& mesh, RenumberMethod method, std::span<const VertexId> old_id,
                  std::span<const VertexId> name, std::vector<VertexId>& new_id) {
  const auto n = static_cast<VertexId>(mesh.points.size());
  const NodeGraph<Offset> graph(mesh, name);
  std::vector<VertexId> visit;
  visit.reserve(n);
  Marks marks(n);
  VertexId next = 0;
  if (method == RenumberMethod::kRcm) {
    for (VertexId first = 0; first < n; ++first) {
      if (new_id[first] != kInvalid || graph.degree(name[first]) == 0) continue;
      next += number_part_rcm(graph, old_id, name[first], marks, visit, next, new_id);
    }
  } else {
    const bool distances = method == RenumberMethod::kBfsDistance;
    const Parts parts = find_parts(graph, name, visit);
    if (parts.begin.size() == 2 && parts.members.size() == n) {
      // One part holds every vertex: its graph is the mesh's own.
      number_part(mesh, graph, old_id, distances, marks, visit, next, new_id);
      next = n;
    } else {
      std::vector<VertexId> local(n);
      std::vector<VertexId> part;
      part.reserve(parts.members.size());
      NodeGraph<Offset> local_graph;
      for (std::size_t p = 0; p + 1 < parts.begin.size(); ++p) {
        const std::span<const VertexId> members(parts.members.data() + parts.begin[p],
                                                parts.begin[p + 1] - parts.begin[p]);
        local_graph.assign_part(graph, members, local);
        part.clear();
        for (const VertexId v : members) part.push_back(old_id[v]);
        number_part(mesh, local_graph, part, distances, marks, visit, next, new_id);
        next += static_cast<VertexId>(part.size());
      }
    }
  }
  for (VertexId v = 0; v < n; ++v) {
    if (new_id[v] == kInvalid) new_id[v] = next++;
  }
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
  const std::vector<VertexId> old_id = spatial_order(mesh);
  std::vector<VertexId> name(n);
  for (VertexId v = 0; v < n; ++v) name[old_id[v]] = v;
  // The rows hold every edge twice while they are filled: six entries per triangle.
  if (mesh.triangles.size() <= std::numeric_limits<std::uint32_t>::max() / 6) {
    number_graph<std::uint32_t>(mesh, method, old_id, name, new_id);
  } else {
    number_graph<std::size_t>(mesh, method, old_id, name, new_id);
  }
  return new_id;
}

MatrixProfile matrix_profile(const Mesh& mesh) {
  check_triangle_vertices(mesh);
  const auto n = static_cast<VertexId>(mesh.points.size());
  const bool quadratic = !mesh.midside_nodes.empty();
  if (quadratic && mesh.midside_nodes.size() != mesh.triangles.size()) {
    throw Error(ErrorCode::kInvalidInput, std::to_string(mesh.midside_nodes.size()) +
                                              " mid-side node triples for " +
                                              std::to_string(mesh.triangles.size()) + " triangles");
  }
  // All nodes of an element couple, so the lowest column of row v is the lowest node of the
  // elements around v.
  std::vector<VertexId> lowest(n);
  for (VertexId v = 0; v < n; ++v) lowest[v] = v;
  MatrixProfile result;
  std::array<VertexId, 6> nodes{};
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::copy(mesh.triangles[t].begin(), mesh.triangles[t].end(), nodes.begin());
    std::size_t count = 3;
    if (quadratic) {
      for (const VertexId m : mesh.midside_nodes[t]) {
        if (m >= n) {
          throw Error(ErrorCode::kInvalidInput,
                      "triangle " + std::to_string(t) + " has mid-side node " + std::to_string(m) +
                          " of a mesh with " + std::to_string(n) + " vertices");
        }
        nodes[count++] = m;
      }
    }
    const auto element = std::span(nodes).first(count);
    const VertexId lo = *std::min_element(element.begin(), element.end());
    const VertexId hi = *std::max_element(element.begin(), element.end());
    result.bandwidth = std::max<std::uint64_t>(result.bandwidth, hi - lo);
    for (const VertexId v : element) lowest[v] = std::min(lowest[v], lo);
  }
  for (VertexId v = 0; v < n; ++v) result.profile += v - lowest[v];
  return result;
}

}  // namespace planemesh
