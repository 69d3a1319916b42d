// Merging uses a hash of the exact coordinates (with -0 folded into +0). Vertices on straight
// edges are found through a uniform grid of vertex buckets over the domain's box: each edge
// visits the cells its bounding box covers, so the work stays near-linear for domains whose edges
// are short next to the domain, which is the common case.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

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
  r.domain.vertices.clear();
  r.vertex_of.resize(count);
  std::vector<bool> merged(count, false);
  std::vector<VertexId>& input_of = r.input_vertex;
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
  struct StraightEdge {
    EdgeId edge;
    bool remapped;
  };
  std::unordered_map<std::uint64_t, StraightEdge> straight_between;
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

class VertexGrid {
 public:
  explicit VertexGrid(const Domain& domain) {
    bool any = false;
    for (const auto& v : domain.vertices) {
      if (!is_finite(v.position)) continue;
      if (!any) box_ = {v.position, v.position};
      any = true;
      box_.min = {std::min(box_.min.x, v.position.x), std::min(box_.min.y, v.position.y)};
      box_.max = {std::max(box_.max.x, v.position.x), std::max(box_.max.y, v.position.y)};
    }
    const double n = std::max<double>(1.0, static_cast<double>(domain.vertices.size()));
    side_ = static_cast<int>(std::clamp(std::sqrt(n), 1.0, 2048.0));
    cells_.resize(static_cast<std::size_t>(side_) * side_);
    for (VertexId v = 0; v < domain.vertices.size(); ++v) {
      const Point& p = domain.vertices[v].position;
      if (!is_finite(p)) continue;
      cells_[cell_index(column(p.x), row(p.y))].push_back(v);
    }
  }

  template <typename Visit>
  void visit_box(const Point& a, const Point& b, Visit&& visit) const {
    const int c0 = column(std::min(a.x, b.x));
    const int c1 = column(std::max(a.x, b.x));
    const int r0 = row(std::min(a.y, b.y));
    const int r1 = row(std::max(a.y, b.y));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        for (const VertexId v : cells_[cell_index(c, r)]) visit(v);
      }
    }
  }

 private:
  int column(double x) const { return bucket(x, box_.min.x, box_.max.x); }
  int row(double y) const { return bucket(y, box_.min.y, box_.max.y); }
  // Halved before subtracting: a box across most of the double range has an infinite width,
  // and infinity over infinity is no cell.
  int bucket(double value, double low, double high) const {
    const double half_extent = 0.5 * high - 0.5 * low;
    if (!(half_extent > 0)) return 0;
    const double f = (0.5 * value - 0.5 * low) / half_extent * side_;
    return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(side_ - 1)));
  }
  std::size_t cell_index(int c, int r) const { return static_cast<std::size_t>(r) * side_ + c; }

  BoundingBox box_{};
  int side_ = 1;
  std::vector<std::vector<VertexId>> cells_;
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
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    const DomainEdge& edge = domain.edges[e];
    std::vector<VertexId> inside;
    const auto count = domain.vertices.size();
    // An edge with a non-finite end has no line to test against (the predicates need finite
    // coordinates, the grid a finite box); validate() reports its vertex.
    if (std::holds_alternative<StraightShape>(edge.shape) && edge.first < count &&
        edge.second < count && edge.first != edge.second &&
        is_finite(domain.vertices[edge.first].position) &&
        is_finite(domain.vertices[edge.second].position)) {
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
