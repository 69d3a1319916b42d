// Merging sorts the exact coordinates (with -0 equal to +0). Vertices on straight edges are
// found by a sweep line over the edges, in O(n log n) however closely the edges run. When two
// edges cross or overlap the sweep stops, and a sparse grid of vertex buckets with cells about as
// large as the edges finds them instead: each edge visits the cells its bounding box covers, so
// the work stays near-linear both for vertices spread over the area and for a boundary of a
// million edges, unless many long edges run close together. A domain without coincident
// vertices or vertices on edges keeps its vertices and edges as they are, uncopied.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <utility>
#include <vector>

#include "domain/segment_sweep.hpp"
#include "domain/sparse_cells.hpp"
#include "planemesh/predicates.hpp"
#include "planemesh/repair.hpp"

namespace planemesh {

namespace {

std::string point_text(const Point& p) {
  std::ostringstream text;
  text.precision(17);
  text << "(" << p.x << ", " << p.y << ")";
  return text.str();
}

bool is_finite(const Point& p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// For each vertex, the first vertex at its position (itself when it is the first), from one sort
// of the coordinates; -0 equals +0. Vertices with a non-finite coordinate are never merged.
std::vector<VertexId> first_at_each_position(const std::vector<DomainVertex>& vertices) {
  struct Entry {
    Point at;
    VertexId vertex;
  };
  std::vector<Entry> entries;
  entries.reserve(vertices.size());
  for (VertexId v = 0; v < vertices.size(); ++v) {
    if (is_finite(vertices[v].position)) entries.push_back({vertices[v].position, v});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    if (a.at.x != b.at.x) return a.at.x < b.at.x;
    if (a.at.y != b.at.y) return a.at.y < b.at.y;
    return a.vertex < b.vertex;
  });
  std::vector<VertexId> first(vertices.size());
  for (VertexId v = 0; v < vertices.size(); ++v) first[v] = v;
  for (std::size_t i = 1; i < entries.size(); ++i) {
    if (entries[i].at == entries[i - 1].at) first[entries[i].vertex] = first[entries[i - 1].vertex];
  }
  return first;
}

std::uint64_t vertex_pair_key(VertexId a, VertexId b) {
  return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

void merge_coincident_vertices(RepairResult& r) {
  // The repaired domain keeps the first vertex at each position; ids are compacted in order.
  const auto count = static_cast<VertexId>(r.domain.vertices.size());
  const std::vector<VertexId> first_at = first_at_each_position(r.domain.vertices);
  r.vertex_of.resize(count);
  r.input_vertex.reserve(count);
  std::vector<bool> merged(count, false);
  for (VertexId v = 0; v < count; ++v) {
    if (first_at[v] == v) {
      r.vertex_of[v] = static_cast<VertexId>(r.input_vertex.size());
      r.input_vertex.push_back(v);
      continue;
    }
    r.vertex_of[v] = r.vertex_of[first_at[v]];
    merged[v] = true;
    r.diagnostics.push_back(
        {Diagnostic::Level::kWarning,
         "vertex " + std::to_string(v) + " at " + point_text(r.domain.vertices[v].position) +
             " has the coordinates of vertex " + std::to_string(first_at[v]) + ": merged into it"});
  }
  r.source_edge.resize(r.domain.edges.size());
  for (EdgeId e = 0; e < r.domain.edges.size(); ++e) r.source_edge[e] = e;
  if (r.input_vertex.size() == count) return;
  std::vector<DomainVertex> kept_vertices;
  kept_vertices.reserve(r.input_vertex.size());
  for (const VertexId v : r.input_vertex) kept_vertices.push_back(std::move(r.domain.vertices[v]));
  r.domain.vertices = std::move(kept_vertices);

  const auto remapped = [&](const DomainEdge& edge) {
    return merged[edge.first] || merged[edge.second];
  };
  const auto in_range = [count](const DomainEdge& edge) {
    return edge.first < count && edge.second < count;
  };
  // Only edges on a pair of vertices that a remapped straight edge joins can be dropped as
  // repeats; the pairs of the others need not be looked up at all.
  std::vector<std::uint64_t> touched;
  for (const DomainEdge& edge : r.domain.edges) {
    if (!in_range(edge) || !remapped(edge) || !std::holds_alternative<StraightShape>(edge.shape))
      continue;
    touched.push_back(vertex_pair_key(r.vertex_of[edge.first], r.vertex_of[edge.second]));
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  struct StraightEdge {
    EdgeId edge = kInvalid;
    bool remapped = false;
  };
  std::vector<StraightEdge> first_between(touched.size());

  std::vector<DomainEdge> kept;
  std::vector<EdgeId> source;
  kept.reserve(r.domain.edges.size());
  source.reserve(r.domain.edges.size());
  for (EdgeId e = 0; e < r.domain.edges.size(); ++e) {
    DomainEdge& edge = r.domain.edges[e];
    if (in_range(edge)) {
      const bool was_loop = edge.first == edge.second;
      const bool is_remapped = remapped(edge);
      edge.first = r.vertex_of[edge.first];
      edge.second = r.vertex_of[edge.second];
      if (!was_loop && edge.first == edge.second) {
        r.diagnostics.push_back(
            {Diagnostic::Level::kWarning,
             "edge " + std::to_string(e) + " joins two merged vertices: dropped"});
        continue;
      }
      if (std::holds_alternative<StraightShape>(edge.shape) && !was_loop) {
        const std::uint64_t key = vertex_pair_key(edge.first, edge.second);
        const auto at = std::lower_bound(touched.begin(), touched.end(), key);
        if (at != touched.end() && *at == key) {
          StraightEdge& first = first_between[static_cast<std::size_t>(at - touched.begin())];
          if (first.edge == kInvalid) {
            first = {e, is_remapped};
          } else if (is_remapped || first.remapped) {
            // Duplicates made by merging are dropped; duplicates in the input stay for validation.
            r.diagnostics.push_back({Diagnostic::Level::kWarning,
                                     "edge " + std::to_string(e) + " repeats edge " +
                                         std::to_string(first.edge) + " after merging: dropped"});
            continue;
          }
        }
      }
    }
    kept.push_back(std::move(edge));
    source.push_back(e);
  }
  r.domain.edges = std::move(kept);
  r.source_edge = std::move(source);
}

// Above this many vertices looked at by the grid, the search stops at the sweep's findings.
constexpr double kMaxVisitsPerItem = 16.0;
constexpr double kMinVisitBudget = 1 << 22;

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
  using Key = detail::SparseCells::Key;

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
    std::vector<std::pair<Key, std::uint32_t>> entries;
    entries.reserve(domain.vertices.size());
    for (VertexId v = 0; v < domain.vertices.size(); ++v) {
      const Point& p = domain.vertices[v].position;
      if (is_finite(p)) entries.emplace_back(key(column(p.x), row(p.y)), v);
    }
    cells_ = detail::SparseCells(std::move(entries));
  }

  template <typename Visit>
  void visit_box(const Point& a, const Point& b, Visit&& visit) const {
    for_each_key(a, b, [&](Key key) {
      const std::uint32_t found = cells_.find(key);
      if (found == detail::SparseCells::kNoCell) return;
      const detail::SparseCells::Cell& cell = cells_.cells()[found];
      for (std::uint32_t at = cell.begin; at < cell.end; ++at) visit(cells_.item(at));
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
  detail::SparseCells cells_;  // the vertices of each occupied cell
};

// Orders points of the line a -> b from a towards b by the coordinate in which a and b differ,
// which changes monotonically along the line; a dot product could overflow to a tie.
bool nearer_a(const Point& a, const Point& b, const Point& p, const Point& q) {
  if (a.x != b.x) return a.x < b.x ? p.x < q.x : p.x > q.x;
  return a.y < b.y ? p.y < q.y : p.y > q.y;
}

// (edge, vertex strictly inside it), by edge. The sweep finds them in O(n log n) however closely
// the edges run; when two straight edges cross or overlap it stops, and the grid finds them,
// unless the edges run so close together that the grid would compare too many pairs: then the
// domain keeps the vertices the sweep found before it stopped, and validation names the crossing.
std::vector<std::pair<EdgeId, VertexId>> vertices_inside_straight_edges(RepairResult& r) {
  const Domain& domain = r.domain;
  std::vector<EdgeId> straight;
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    if (is_testable_straight_edge(domain, domain.edges[e])) straight.push_back(e);
  }
  const detail::SweepResult swept = detail::sweep_edges(domain, straight);
  const auto swept_ones = [&] {
    std::vector<std::pair<EdgeId, VertexId>> found;
    found.reserve(swept.points_on_segments.size());
    for (const auto& [vertex, edge] : swept.points_on_segments) found.emplace_back(edge, vertex);
    std::sort(found.begin(), found.end());
    return found;
  };
  if (swept.complete) return swept_ones();
  const VertexGrid grid(domain);
  const double budget =
      kMaxVisitsPerItem * static_cast<double>(domain.edges.size() + domain.vertices.size()) +
      kMinVisitBudget;
  double visits = 0.0;
  std::vector<std::pair<EdgeId, VertexId>> found;
  for (const EdgeId e : straight) {
    const DomainEdge& edge = domain.edges[e];
    if (visits > budget) {
      r.diagnostics.push_back(
          {Diagnostic::Level::kWarning,
           "edges " + std::to_string(r.source_edge[swept.conflict[0]]) + " and " +
               std::to_string(r.source_edge[swept.conflict[1]]) +
               " cross or overlap among straight edges that run too close together to compare "
               "every pair: vertices on edges beyond the crossing are not looked for"});
      return swept_ones();
    }
    const Point& a = domain.vertices[edge.first].position;
    const Point& b = domain.vertices[edge.second].position;
    grid.visit_box(a, b, [&](VertexId v) {
      ++visits;
      if (v == edge.first || v == edge.second) return;
      const Point& p = domain.vertices[v].position;
      if (p == a || p == b) return;
      // Strictly between a and b on the line: collinear, and the angle at p is straight.
      if (orient2d(a, b, p) == Sign::kZero && dot_sign(a, p, b) == Sign::kNegative)
        found.emplace_back(e, v);
    });
  }
  return found;
}

void split_edges_at_vertices_on_them(RepairResult& r) {
  const Domain& domain = r.domain;
  // Most domains have none and keep their edges.
  const std::vector<std::pair<EdgeId, VertexId>> found = vertices_inside_straight_edges(r);
  if (found.empty()) return;
  std::vector<DomainEdge> edges;
  std::vector<EdgeId> source;
  edges.reserve(domain.edges.size() + found.size());
  source.reserve(domain.edges.size() + found.size());
  std::size_t next = 0;
  std::vector<VertexId> inside;
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    const DomainEdge& edge = domain.edges[e];
    inside.clear();
    for (; next < found.size() && found[next].first == e; ++next)
      inside.push_back(found[next].second);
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
