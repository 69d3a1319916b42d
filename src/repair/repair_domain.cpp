// Merging uses a hash of the exact coordinates (with -0 folded into +0). Vertices on straight
// edges are found through a sparse grid of vertex buckets with cells about as large as the edges:
// each edge visits the cells its bounding box covers, so the work stays near-linear both for
// vertices spread over the area and for a boundary of a million edges.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planemesh/predicates.hpp"
#include "planemesh/repair.hpp"

namespace planemesh {

namespace {

struct CoordinateHash {
  std::size_t operator()(const std::pair<double, double>& p) const {
    const std::size_t hx = std::hash<double>()(p.first);
    return hx ^ (std::hash<double>()(p.second) + 0x9e3779b97f4a7c15ull + (hx << 6) + (hx >> 2));
  }
};

std::string point_text(const Point& p) {
  std::ostringstream text;
  text.precision(17);
  text << "(" << p.x << ", " << p.y << ")";
  return text.str();
}

bool is_finite(const Point& p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

void merge_coincident_vertices(RepairResult& r) {
  // The repaired domain keeps the first vertex at each position; ids are compacted in order.
  std::unordered_map<std::pair<double, double>, VertexId, CoordinateHash> first_at;
  const std::vector<DomainVertex> input = std::move(r.domain.vertices);
  const auto count = static_cast<VertexId>(input.size());
  first_at.reserve(count);
  r.domain.vertices.clear();
  r.domain.vertices.reserve(count);
  r.vertex_of.resize(count);
  std::vector<bool> merged(count, false);
  std::vector<VertexId>& input_of = r.input_vertex;
  input_of.reserve(count);
  for (VertexId v = 0; v < count; ++v) {
    const Point& p = input[v].position;
    const auto new_id = static_cast<VertexId>(r.domain.vertices.size());
    const auto [it, inserted] = first_at.try_emplace({p.x + 0.0, p.y + 0.0}, new_id);
    if (inserted || !is_finite(p)) {
      r.vertex_of[v] = new_id;
      r.domain.vertices.push_back(input[v]);
      input_of.push_back(v);
      continue;
    }
    r.vertex_of[v] = it->second;
    merged[v] = true;
    const VertexId kept = input_of[it->second];
    r.diagnostics.push_back(
        {Diagnostic::Level::kWarning, "vertex " + std::to_string(v) + " at " + point_text(p) +
                                          " has the coordinates of vertex " + std::to_string(kept) +
                                          ": merged into it"});
  }
  std::vector<DomainEdge> kept;
  std::vector<EdgeId> source;
  kept.reserve(r.domain.edges.size());
  source.reserve(r.domain.edges.size());
  struct StraightEdge {
    EdgeId edge;
    bool remapped;
  };
  std::unordered_map<std::uint64_t, StraightEdge> straight_between;
  straight_between.reserve(r.domain.edges.size());
  for (EdgeId e = 0; e < r.domain.edges.size(); ++e) {
    DomainEdge edge = r.domain.edges[e];
    if (edge.first < count && edge.second < count) {
      const bool was_loop = edge.first == edge.second;
      const bool remapped = merged[edge.first] || merged[edge.second];
      edge.first = r.vertex_of[edge.first];
      edge.second = r.vertex_of[edge.second];
      if (!was_loop && edge.first == edge.second) {
        r.diagnostics.push_back(
            {Diagnostic::Level::kWarning,
             "edge " + std::to_string(e) + " joins two merged vertices: dropped"});
        continue;
      }
      if (std::holds_alternative<StraightShape>(edge.shape) && !was_loop) {
        const auto lo = std::min(edge.first, edge.second);
        const auto hi = std::max(edge.first, edge.second);
        const auto [it, inserted] =
            straight_between.try_emplace((std::uint64_t{lo} << 32) | hi, StraightEdge{e, remapped});
        // Duplicates made by merging are dropped; duplicates in the input stay for validation.
        if (!inserted && (remapped || it->second.remapped)) {
          r.diagnostics.push_back(
              {Diagnostic::Level::kWarning, "edge " + std::to_string(e) + " repeats edge " +
                                                std::to_string(it->second.edge) +
                                                " after merging: dropped"});
          continue;
        }
      }
    }
    kept.push_back(std::move(edge));
    source.push_back(e);
  }
  r.domain.edges = std::move(kept);
  r.source_edge = std::move(source);
}

// The straight edges that have a line to test against: finite, distinct ends. An edge with a
// non-finite end has none (the predicates need finite coordinates, the grid a finite box);
// validate() reports its vertex.
bool is_testable_straight_edge(const Domain& domain, const DomainEdge& edge) {
  const auto count = domain.vertices.size();
  return std::holds_alternative<StraightShape>(edge.shape) && edge.first < count &&
         edge.second < count && edge.first != edge.second &&
         is_finite(domain.vertices[edge.first].position) &&
         is_finite(domain.vertices[edge.second].position);
}

// Stores only the occupied cells, as runs of the vertices sorted by cell key. The cell side
// starts at the median extent of the straight edges, so a boundary's vertices spread over many
// cells, and doubles until the cells the edges' boxes cover together stay within a small multiple
// of the number of edges and vertices, so a few long edges cannot multiply the work.
class VertexGrid {
 public:
  using Key = std::uint64_t;

  explicit VertexGrid(const Domain& domain) {
    bool any = false;
    for (const auto& v : domain.vertices) {
      if (!is_finite(v.position)) continue;
      if (!any) box_ = {v.position, v.position};
      any = true;
      box_.min = {std::min(box_.min.x, v.position.x), std::min(box_.min.y, v.position.y)};
      box_.max = {std::max(box_.max.x, v.position.x), std::max(box_.max.y, v.position.y)};
    }
    choose_cell_size(domain);
    std::vector<std::pair<Key, VertexId>> entries;
    entries.reserve(domain.vertices.size());
    for (VertexId v = 0; v < domain.vertices.size(); ++v) {
      const Point& p = domain.vertices[v].position;
      if (is_finite(p)) entries.emplace_back(key(column(p.x), row(p.y)), v);
    }
    std::sort(entries.begin(), entries.end());
    vertices_.reserve(entries.size());
    for (const auto& [cell, v] : entries) {
      const auto at = static_cast<std::uint32_t>(vertices_.size());
      ++cell_at_.try_emplace(cell, at, at).first->second.second;
      vertices_.push_back(v);
    }
  }

  template <typename Visit>
  void visit_box(const Point& a, const Point& b, Visit&& visit) const {
    for_each_key(a, b, [&](Key cell) {
      const auto found = cell_at_.find(cell);
      if (found == cell_at_.end()) return;
      for (std::uint32_t at = found->second.first; at < found->second.second; ++at) {
        visit(vertices_[at]);
      }
    });
  }

 private:
  // Bounds the key to 48 bits and the conversion of an offset to a cell number to int.
  static constexpr double kMaxGridSide = 16777216.0;
  // The cells the edges' boxes cover together, in edges and vertices: more and the cells grow.
  static constexpr double kCoverPerItem = 8.0;

  void choose_cell_size(const Domain& domain) {
    const double extent = std::max(half_width(), half_height());
    if (!(extent > 0.0)) return;
    std::vector<double> sizes;
    for (const DomainEdge& edge : domain.edges) {
      if (!is_testable_straight_edge(domain, edge)) continue;
      const Point& a = domain.vertices[edge.first].position;
      const Point& b = domain.vertices[edge.second].position;
      sizes.push_back(std::max(std::abs(0.5 * a.x - 0.5 * b.x), std::abs(0.5 * a.y - 0.5 * b.y)));
    }
    cell_size_ = extent;
    if (!sizes.empty()) {
      const auto middle = sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2);
      std::nth_element(sizes.begin(), middle, sizes.end());
      cell_size_ = std::min(extent, std::max(*middle, extent / kMaxGridSide));
    }
    const double budget =
        kCoverPerItem * static_cast<double>(sizes.size() + domain.vertices.size()) + 64.0;
    while (cell_size_ < extent && covered_cells(domain) > budget) {
      cell_size_ = std::min(extent, 2.0 * cell_size_);
    }
    set_counts();
  }

  void set_counts() {
    columns_ =
        static_cast<int>(std::clamp(std::ceil(half_width() / cell_size_), 1.0, kMaxGridSide));
    rows_ = static_cast<int>(std::clamp(std::ceil(half_height() / cell_size_), 1.0, kMaxGridSide));
  }

  [[nodiscard]] double covered_cells(const Domain& domain) {
    set_counts();
    double total = 0.0;
    for (const DomainEdge& edge : domain.edges) {
      if (!is_testable_straight_edge(domain, edge)) continue;
      const Point& a = domain.vertices[edge.first].position;
      const Point& b = domain.vertices[edge.second].position;
      total += static_cast<double>(std::abs(column(a.x) - column(b.x)) + 1) *
               static_cast<double>(std::abs(row(a.y) - row(b.y)) + 1);
    }
    return total;
  }

  template <typename F>
  void for_each_key(const Point& a, const Point& b, const F& f) const {
    const int c0 = column(std::min(a.x, b.x));
    const int c1 = column(std::max(a.x, b.x));
    const int r0 = row(std::min(a.y, b.y));
    const int r1 = row(std::max(a.y, b.y));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) f(key(c, r));
    }
  }

  // Halved before subtracting: a box across most of the double range has an infinite width,
  // and infinity over infinity is no cell.
  [[nodiscard]] double half_width() const { return 0.5 * box_.max.x - 0.5 * box_.min.x; }
  [[nodiscard]] double half_height() const { return 0.5 * box_.max.y - 0.5 * box_.min.y; }
  [[nodiscard]] int column(double x) const { return bucket(0.5 * x - 0.5 * box_.min.x, columns_); }
  [[nodiscard]] int row(double y) const { return bucket(0.5 * y - 0.5 * box_.min.y, rows_); }
  [[nodiscard]] int bucket(double offset, int count) const {
    return static_cast<int>(std::clamp(offset / cell_size_, 0.0, static_cast<double>(count - 1)));
  }
  [[nodiscard]] Key key(int c, int r) const {
    return static_cast<Key>(r) * static_cast<Key>(columns_) + static_cast<Key>(c);
  }

  BoundingBox box_{};
  double cell_size_ = 1.0;
  int columns_ = 1;
  int rows_ = 1;
  std::vector<VertexId> vertices_;  // the vertices of each occupied cell, in a run
  std::unordered_map<Key, std::pair<std::uint32_t, std::uint32_t>> cell_at_;  // run of each cell
};

// Orders points of the line a -> b from a towards b by the coordinate in which a and b differ,
// which changes monotonically along the line; a dot product could overflow to a tie.
bool nearer_a(const Point& a, const Point& b, const Point& p, const Point& q) {
  if (a.x != b.x) return a.x < b.x ? p.x < q.x : p.x > q.x;
  return a.y < b.y ? p.y < q.y : p.y > q.y;
}

void split_edges_at_vertices_on_them(RepairResult& r) {
  const Domain& domain = r.domain;
  const VertexGrid grid(domain);
  std::vector<DomainEdge> edges;
  std::vector<EdgeId> source;
  edges.reserve(domain.edges.size());
  source.reserve(domain.edges.size());
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    const DomainEdge& edge = domain.edges[e];
    std::vector<VertexId> inside;
    if (is_testable_straight_edge(domain, edge)) {
      const Point& a = domain.vertices[edge.first].position;
      const Point& b = domain.vertices[edge.second].position;
      grid.visit_box(a, b, [&](VertexId v) {
        if (v == edge.first || v == edge.second) return;
        const Point& p = domain.vertices[v].position;
        if (p == a || p == b) return;
        // Strictly between a and b on the line: collinear, and the angle at p is straight.
        if (orient2d(a, b, p) == Sign::kZero && dot_sign(a, p, b) == Sign::kNegative)
          inside.push_back(v);
      });
    }
    if (inside.empty()) {
      edges.push_back(edge);
      source.push_back(r.source_edge[e]);
      continue;
    }
    const Point& a = domain.vertices[edge.first].position;
    const Point& b = domain.vertices[edge.second].position;
    std::sort(inside.begin(), inside.end(), [&](VertexId u, VertexId v) {
      return nearer_a(a, b, domain.vertices[u].position, domain.vertices[v].position);
    });
    VertexId from = edge.first;
    for (const VertexId v : inside) {
      r.diagnostics.push_back({Diagnostic::Level::kWarning,
                               "vertex " + std::to_string(r.input_vertex[v]) + " at " +
                                   point_text(domain.vertices[v].position) + " lies on edge " +
                                   std::to_string(r.source_edge[e]) + ": the edge is split there"});
      DomainEdge piece = edge;
      piece.first = from;
      piece.second = v;
      edges.push_back(piece);
      source.push_back(r.source_edge[e]);
      from = v;
    }
    DomainEdge last = edge;
    last.first = from;
    edges.push_back(last);
    source.push_back(r.source_edge[e]);
  }
  r.domain.edges = std::move(edges);
  r.source_edge = std::move(source);
}

// Merged vertices keep the place of the one kept, pieces of a split edge the place of the edge.
void carry_source_positions(const SourcePositions& input, RepairResult& r) {
  SourcePositions& source = r.domain.source;
  if (!input.vertex_lines.empty()) {
    source.vertex_lines.resize(r.input_vertex.size());
    for (VertexId v = 0; v < r.input_vertex.size(); ++v)
      source.vertex_lines[v] = input.vertex_line(r.input_vertex[v]);
  }
  if (!input.edge_lines.empty()) {
    source.edge_lines.resize(r.source_edge.size());
    for (EdgeId e = 0; e < r.source_edge.size(); ++e)
      source.edge_lines[e] = input.edge_line(r.source_edge[e]);
  }
}

}  // namespace

RepairResult repair_domain(const Domain& domain) {
  RepairResult r;
  r.domain = domain;
  merge_coincident_vertices(r);
  split_edges_at_vertices_on_them(r);
  carry_source_positions(domain.source, r);
  return r;
}

}  // namespace planemesh
