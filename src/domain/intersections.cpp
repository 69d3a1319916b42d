// Crossing, touching and vertex-on-edge checks for all edges of a domain at once.
//
// The straight edges go first through a sweep line (segment_sweep.hpp), which finds the vertices
// inside them and proves that no two of them cross or overlap in O(n log n), however closely they
// run. Every curve is cut into flat pieces (pieces.hpp) that go into a sparse grid of cells about
// as large as the pieces; only pieces whose boxes share a cell are compared, and each pair is
// compared once, in the cell that holds the lower-left corner of the intersection of their
// boxes. This keeps the work near-linear, for boundaries of a million edges as for pieces spread
// over the area. Each straight edge is compared with the curve pieces in the cells it covers.
// When the sweep finds two straight edges that cross or overlap, the straight edges go into the
// grid too and are compared pair by pair, so that every such pair is named; unless that would
// compare far more pairs than there are pieces (edges that run close together, as in a comb),
// when the sweep's pair is the one named.
//
// Two straight edges are compared exactly with orient2d: a proper crossing is an edge crossing;
// an end point on the other segment (a T-junction, or a collinear overlap) is found by the vertex
// test instead, which names the vertex. Any pair that involves a curve is refined by branch and
// bound: a pair of pieces is dropped when their convex hulls are separated, or, when they meet
// at a common vertex (or, for one edge, at the parameter where two of its pieces join), when the
// cones they span from that point meet only at the point. Otherwise the larger piece is split.
// Hulls closer than the resolution count as touching. A pair that survives until both pieces
// are smaller than the resolution (or that exhausts a fixed amount of work) is reported: as a
// crossing or touch, or, at a common vertex, as two edges leaving it in the same direction. So
// the test never misses a contact, and reports as touching only curves that come closer than the
// resolution. Curves that leave a common vertex along the same tangent are found first, from
// their tangents: they stay within the resolution of each other over a stretch that refinement
// could only cover at great cost.
#include "domain/intersections.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <span>
#include <utility>

#include "domain/format.hpp"
#include "domain/hull.hpp"
#include "domain/report.hpp"
#include "domain/segment_sweep.hpp"
#include "domain/sparse_cells.hpp"

namespace planemesh::detail {

namespace {

constexpr int kMaxContactIterations = 20000;
// Above this many pairs of pieces in the grid's cells, straight edges that cross somewhere are not
// compared pair by pair.
constexpr double kMaxPairsPerItem = 64.0;
constexpr double kMinPairBudget = 1 << 23;

struct Item {
  const Piece* piece;
  const Curve* curve;
  BoundingBox reach;  // the piece's box grown by the resolution: what it may touch
};

// Stores only the occupied cells, as runs of a list of (cell key, item) sorted by key, so the
// cells can be as small as the pieces: a boundary puts its n pieces into a band of the box, and
// cells sized from the box's area would hold about sqrt(n) pieces each. The cell side starts at
// the median size of the pieces' boxes and doubles until the cells that all boxes cover together
// stay within a small multiple of the number of pieces, so a few long pieces cannot multiply the
// work. Works on half coordinates, whose differences cannot overflow: a box across most of the
// double range would otherwise have an infinite width and no cells.
class PieceGrid {
 public:
  using Key = SparseCells::Key;
  using Cell = SparseCells::Cell;

  // The cell size is chosen for all the items, so that the others can look up the cells they
  // cover; only curve pieces are stored unless `store_straight`.
  PieceGrid(const BoundingBox& box, const std::vector<Item>& items, bool store_straight)
      : box_(box) {
    choose_cell_size(items);
    std::vector<std::pair<Key, std::uint32_t>> entries;
    entries.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (!store_straight && items[i].curve->is_straight()) continue;
      const auto item = static_cast<std::uint32_t>(i);
      for_each_key(items[i].reach, [&](Key key) { entries.emplace_back(key, item); });
    }
    cells_ = SparseCells(std::move(entries));
  }

  // Calls f with the items of each occupied cell that b covers.
  template <class F>
  void for_each_cell(const BoundingBox& b, const F& f) const {
    for_each_key(b, [&](Key key) {
      const std::uint32_t found = cells_.find(key);
      if (found != SparseCells::kNoCell) f(cells_.cells()[found]);
    });
  }

  [[nodiscard]] Key cell_of(Point p) const { return key(column_of(p.x), row_of(p.y)); }
  [[nodiscard]] const std::vector<Cell>& cells() const { return cells_.cells(); }
  [[nodiscard]] std::uint32_t item(std::uint32_t at) const { return cells_.item(at); }
  // Pairs of items that share a cell, each counted once per cell.
  [[nodiscard]] double pairs() const {
    double total = 0.0;
    for (const Cell& cell : cells_.cells()) {
      const double n = static_cast<double>(cell.end - cell.begin);
      total += 0.5 * n * (n - 1.0);
    }
    return total;
  }

 private:
  // Bounds the key to 48 bits and the conversion of an offset to a cell number to int.
  static constexpr double kMaxGridSide = 16777216.0;
  // The cells the boxes cover together, in pieces: more than this and the cells grow.
  static constexpr double kCoverPerPiece = 8.0;

  void choose_cell_size(const std::vector<Item>& items) {
    const double w = 0.5 * box_.max.x - 0.5 * box_.min.x;
    const double h = 0.5 * box_.max.y - 0.5 * box_.min.y;
    const double extent = std::max(w, h);
    if (!(extent > 0.0) || items.empty()) return;
    std::vector<double> sizes;
    sizes.reserve(items.size());
    for (const Item& item : items) {
      const BoundingBox& b = item.reach;
      sizes.push_back(std::max(0.5 * b.max.x - 0.5 * b.min.x, 0.5 * b.max.y - 0.5 * b.min.y));
    }
    const auto middle = sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2);
    std::nth_element(sizes.begin(), middle, sizes.end());
    const double smallest = extent / kMaxGridSide;
    cell_size_ = std::min(extent, std::max(*middle, smallest));
    const double budget = kCoverPerPiece * static_cast<double>(items.size()) + 64.0;
    while (cell_size_ < extent && covered_cells(items) > budget) {
      cell_size_ = std::min(extent, 2.0 * cell_size_);
    }
    set_counts();
  }

  void set_counts() {
    const double w = 0.5 * box_.max.x - 0.5 * box_.min.x;
    const double h = 0.5 * box_.max.y - 0.5 * box_.min.y;
    columns_ = static_cast<int>(std::clamp(std::ceil(w / cell_size_), 1.0, kMaxGridSide));
    rows_ = static_cast<int>(std::clamp(std::ceil(h / cell_size_), 1.0, kMaxGridSide));
  }

  [[nodiscard]] double covered_cells(const std::vector<Item>& items) {
    set_counts();
    double total = 0.0;
    for (const Item& item : items) {
      const BoundingBox& b = item.reach;
      total += static_cast<double>(column_of(b.max.x) - column_of(b.min.x) + 1) *
               static_cast<double>(row_of(b.max.y) - row_of(b.min.y) + 1);
    }
    return total;
  }

  template <class F>
  void for_each_key(const BoundingBox& b, const F& f) const {
    for (int row = row_of(b.min.y); row <= row_of(b.max.y); ++row) {
      for (int column = column_of(b.min.x); column <= column_of(b.max.x); ++column) {
        f(key(column, row));
      }
    }
  }

  // Clamped before the conversion: the boxes grown by the resolution reach past the grid, by
  // many cells in a thin domain, and a value outside int has no conversion.
  [[nodiscard]] int column_of(double x) const {
    return cell(0.5 * x - 0.5 * box_.min.x, cell_size_, columns_);
  }
  [[nodiscard]] int row_of(double y) const {
    return cell(0.5 * y - 0.5 * box_.min.y, cell_size_, rows_);
  }
  [[nodiscard]] static int cell(double offset, double size, int count) {
    return static_cast<int>(std::clamp(offset / size, 0.0, static_cast<double>(count - 1)));
  }
  [[nodiscard]] Key key(int column, int row) const {
    return static_cast<Key>(row) * static_cast<Key>(columns_) + static_cast<Key>(column);
  }

  BoundingBox box_;
  double cell_size_ = 1.0;
  int columns_ = 1;
  int rows_ = 1;
  SparseCells cells_;
};

// A point where two pieces are allowed to meet: a vertex of both edges, or (vertex kInvalid) the
// parameter where two pieces of one edge join.
struct CommonPoint {
  Point point;
  VertexId vertex;
};

std::vector<CommonPoint> common_points(const Domain& domain, const Piece& a, const Piece& b) {
  std::vector<CommonPoint> result;
  if (a.edge == b.edge) {
    if (a.s1 == b.s0) result.push_back({a.last, kInvalid});
    if (b.s1 == a.s0) result.push_back({a.first, kInvalid});
    return result;
  }
  const auto ends = [&domain](const Piece& p) {
    const DomainEdge& e = domain.edges[p.edge];
    return std::array<std::pair<VertexId, Point>, 2>{
        {{p.s0 == 0.0 ? e.first : kInvalid, p.first}, {p.s1 == 1.0 ? e.second : kInvalid, p.last}}};
  };
  for (const auto& [va, pa] : ends(a)) {
    for (const auto& [vb, pb] : ends(b)) {
      if (va != kInvalid && va == vb) result.push_back({pa, va});
    }
  }
  return result;
}

struct Contact {
  Point where;
  std::optional<CommonPoint> at;  // set when the pieces could not be told apart at a common point
};

std::optional<Contact> find_contact(const Domain& domain, const Item& first, const Item& second,
                                    double resolution) {
  std::vector<std::pair<Piece, Piece>> stack{{*first.piece, *second.piece}};
  for (int iteration = 0; !stack.empty(); ++iteration) {
    auto [a, b] = std::move(stack.back());
    stack.pop_back();
    if (hulls_apart(a.hull, b.hull, resolution)) continue;
    const std::vector<CommonPoint> common = common_points(domain, a, b);
    if (common.size() == 1 && cones_disjoint(common[0].point, a.points, b.points)) continue;
    if ((a.size <= resolution && b.size <= resolution) || iteration >= kMaxContactIterations) {
      if (common.empty()) return Contact{a.first, std::nullopt};
      return Contact{common[0].point, common[0]};
    }
    if (a.size >= b.size) {
      for (Piece& half : split_piece(*first.curve, a)) stack.emplace_back(std::move(half), b);
    } else {
      for (Piece& half : split_piece(*second.curve, b)) stack.emplace_back(a, std::move(half));
    }
  }
  return std::nullopt;
}

// For the message only: the exact predicates decided that the segments cross. Nearly parallel
// segments round the denominator to nothing, or to a sign that puts t beyond them; the point is
// then kept on ab.
Point crossing_point(Point a, Point b, Point c, Point d) {
  const double denominator = (b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x);
  double t = ((c.x - a.x) * (d.y - c.y) - (c.y - a.y) * (d.x - c.x)) / denominator;
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.5;
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

class Checker {
 public:
  Checker(const Domain& domain, const std::vector<std::optional<EdgeGeometry>>& geometry,
          double resolution, std::vector<Violation>& out)
      : domain_(domain),
        geometry_(geometry),
        resolution_(resolution),
        out_(out),
        items_(collect(geometry, resolution)),
        straight_(sweep_straight_edges(domain, geometry)),
        grid_(bounds(domain, geometry), items_, !straight_.complete) {
    index_incident_edges();
    // Straight edges that cross somewhere and run close together elsewhere: comparing all their
    // pairs would take quadratic time, so the sweep's finding is the one named.
    if (!straight_.complete &&
        grid_.pairs() > kMaxPairsPerItem * static_cast<double>(items_.size()) + kMinPairBudget) {
      too_dense_ = true;
      grid_ = PieceGrid(bounds(domain, geometry), items_, false);
    }
  }

  void run() {
    find_vertices_on_edges();
    find_tangent_edges();
    if (too_dense_) report_first_straight_conflict();
    for (const PieceGrid::Cell& cell : grid_.cells()) {
      for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
        for (std::uint32_t j = i + 1; j < cell.end; ++j) {
          compare(cell.key, items_[grid_.item(i)], items_[grid_.item(j)]);
        }
      }
    }
    if (straight_in_grid() || grid_.cells().empty()) return;
    for (const Item& straight : items_) {
      if (!straight.curve->is_straight()) continue;
      grid_.for_each_cell(straight.reach, [&](const PieceGrid::Cell& cell) {
        for (std::uint32_t at = cell.begin; at < cell.end; ++at)
          compare(cell.key, straight, items_[grid_.item(at)]);
      });
    }
  }

 private:
  static std::vector<Item> collect(const std::vector<std::optional<EdgeGeometry>>& geometry,
                                   double resolution) {
    std::size_t count = 0;
    for (const auto& g : geometry) count += g ? g->pieces.size() : 0;
    std::vector<Item> items;
    items.reserve(count);
    for (const auto& g : geometry) {
      if (!g) continue;
      for (const Piece& piece : g->pieces) {
        const BoundingBox& b = piece.box;
        items.push_back({&piece,
                         &g->curve,
                         {{b.min.x - resolution, b.min.y - resolution},
                          {b.max.x + resolution, b.max.y + resolution}}});
      }
    }
    return items;
  }

  // Finds the vertices inside straight edges, and whether two of them cross or overlap.
  static SweepResult sweep_straight_edges(
      const Domain& domain, const std::vector<std::optional<EdgeGeometry>>& geometry) {
    std::vector<EdgeId> straight;
    for (EdgeId e = 0; e < geometry.size(); ++e) {
      if (geometry[e] && geometry[e]->curve.is_straight()) straight.push_back(e);
    }
    return sweep_edges(domain, straight);
  }

  // The straight edges go into the grid, pair by pair, only when the sweep stopped at a crossing
  // or an overlap and they are not too many close together.
  [[nodiscard]] bool straight_in_grid() const { return !straight_.complete && !too_dense_; }

  static BoundingBox bounds(const Domain& domain,
                            const std::vector<std::optional<EdgeGeometry>>& geometry) {
    std::optional<BoundingBox> box;
    const auto add = [&box](Point p) {
      if (box) {
        extend_box(*box, p);
      } else {
        box = BoundingBox{p, p};
      }
    };
    for (const auto& g : geometry) {
      if (!g) continue;
      add(g->box.min);
      add(g->box.max);
    }
    for (const DomainVertex& v : domain.vertices) {
      if (std::isfinite(v.position.x) && std::isfinite(v.position.y)) add(v.position);
    }
    return box.value_or(BoundingBox{});
  }

  // The edges with geometry at each vertex, in increasing order, as runs of one flat array.
  void index_incident_edges() {
    incident_begin_.assign(domain_.vertices.size() + 1, 0);
    for (EdgeId e = 0; e < domain_.edges.size(); ++e) {
      if (!geometry_[e]) continue;
      ++incident_begin_[domain_.edges[e].first + 1];
      ++incident_begin_[domain_.edges[e].second + 1];
    }
    for (std::size_t v = 0; v < domain_.vertices.size(); ++v)
      incident_begin_[v + 1] += incident_begin_[v];
    incident_edges_.resize(incident_begin_.back());
    std::vector<std::uint32_t> next(incident_begin_.begin(), incident_begin_.end() - 1);
    for (EdgeId e = 0; e < domain_.edges.size(); ++e) {
      if (!geometry_[e]) continue;
      incident_edges_[next[domain_.edges[e].first]++] = e;
      incident_edges_[next[domain_.edges[e].second]++] = e;
    }
  }

  [[nodiscard]] std::span<const EdgeId> incident(VertexId v) const {
    return {incident_edges_.data() + incident_begin_[v],
            incident_edges_.data() + incident_begin_[v + 1]};
  }

  // Straight edges hold a vertex when orient2d says so; curves when it is within the resolution
  // (the same test that point location in faces.cpp applies, so the two never disagree).
  void find_vertices_on_edges() {
    std::set<std::pair<VertexId, EdgeId>> found;
    if (!straight_in_grid())
      found.insert(straight_.points_on_segments.begin(), straight_.points_on_segments.end());
    for (VertexId v = 0; v < domain_.vertices.size(); ++v) {
      const Point p = domain_.vertices[v].position;
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      const BoundingBox near{{p.x - resolution_, p.y - resolution_},
                             {p.x + resolution_, p.y + resolution_}};
      grid_.for_each_cell(near, [&](const PieceGrid::Cell& cell) {
        for (std::uint32_t at = cell.begin; at < cell.end; ++at) {
          const Item& item = items_[grid_.item(at)];
          const Piece& piece = *item.piece;
          const DomainEdge& e = domain_.edges[piece.edge];
          if (v == e.first || v == e.second || found.count({v, piece.edge}) != 0) continue;
          if (p == item.curve->start() || p == item.curve->end()) continue;
          const bool on_edge = item.curve->is_straight()
                                   ? in_segment_interior(piece.first, piece.last, p)
                                   : piece_holds_point(*item.curve, piece, p, resolution_);
          if (on_edge) found.insert({v, piece.edge});
        }
      });
    }
    for (const auto& [v, edge] : found) report_vertex_on_edge(v, edge);
  }

  // Curves that leave a common vertex along the same tangent stay within the resolution of each
  // other over a stretch that no refinement can afford, so they are found by their tangents.
  void find_tangent_edges() {
    for (VertexId v = 0; v < domain_.vertices.size(); ++v) {
      const std::span<const EdgeId> around = incident(v);
      // Pairs with a curve only: a vertex may have a million straight edges.
      for (std::size_t i = 0; i < around.size(); ++i) {
        if (geometry_[around[i]]->curve.is_straight()) continue;
        for (std::size_t j = 0; j < around.size(); ++j) {
          const EdgeGeometry& a = *geometry_[around[i]];
          const EdgeGeometry& b = *geometry_[around[j]];
          if (j == i || (j < i && !b.curve.is_straight())) continue;
          const auto key = std::minmax(around[i], around[j]);
          if (settled_.count(key) != 0) continue;
          const Point p = domain_.vertices[v].position;
          const Point ta = tangent_point(a, domain_.edges[around[i]].first == v);
          const Point tb = tangent_point(b, domain_.edges[around[j]].first == v);
          if (!same_ray(p, ta, tb)) continue;
          settled_.insert(key);
          report_contact(key.first, key.second, Contact{p, CommonPoint{p, v}});
        }
      }
    }
  }

  // The sweep's crossing, or an end of one edge inside the other for an overlap (two edges at the
  // same positions are named as repeated edges or coincident vertices), unless already named.
  void report_first_straight_conflict() {
    const auto [ea, eb] = straight_.conflict;
    if (settled_.count(std::minmax(ea, eb)) != 0) return;
    const std::size_t before = out_.size();
    compare_segments(ea, eb);
    if (out_.size() == before) {
      const auto inside = [this](EdgeId end_of, EdgeId edge) {
        const DomainEdge& e = domain_.edges[edge];
        const Point a = domain_.vertices[e.first].position;
        const Point b = domain_.vertices[e.second].position;
        for (const VertexId v : {domain_.edges[end_of].first, domain_.edges[end_of].second}) {
          if (in_segment_interior(a, b, domain_.vertices[v].position)) {
            report_vertex_on_edge(v, edge);
            return true;
          }
        }
        return false;
      };
      if (!inside(ea, eb) && !inside(eb, ea)) return;
    }
    out_.back().message +=
        " (the straight edges run too close together to compare every pair, so only the first "
        "crossing or overlap found is named: correct it and validate again)";
  }

  void report_vertex_on_edge(VertexId v, EdgeId edge) {
    Violation violation = make_violation(
        ViolationKind::kVertexOnEdge,
        vertex_label(domain_, v) + " lies on " + edge_label(domain_, edge) +
            " but is not one of its ends: split the edge at the vertex or move the vertex");
    violation.vertices = {v};
    violation.edges = {edge};
    violation.location = domain_.vertices[v].position;
    out_.push_back(std::move(violation));
    // The edges at the vertex touch `edge` there; that contact is this finding, not another.
    for (const EdgeId other : incident(v)) settled_.insert(std::minmax(other, edge));
  }

  void compare(PieceGrid::Key cell, const Item& a, const Item& b) {
    const BoundingBox& ba = a.reach;
    const BoundingBox& bb = b.reach;
    if (!boxes_overlap(ba, bb)) return;
    if (grid_.cell_of({std::max(ba.min.x, bb.min.x), std::max(ba.min.y, bb.min.y)}) != cell) return;
    const auto key = std::minmax(a.piece->edge, b.piece->edge);
    if (settled_.count(key) != 0) return;
    if (a.curve->is_straight() && b.curve->is_straight()) {
      compare_segments(a.piece->edge, b.piece->edge);
      return;
    }
    if (const auto contact = find_contact(domain_, a, b, resolution_)) {
      settled_.insert(key);
      report_contact(key.first, key.second, *contact);
    }
  }

  void compare_segments(EdgeId ea, EdgeId eb) {
    const DomainEdge& a = domain_.edges[ea];
    const DomainEdge& b = domain_.edges[eb];
    if (a.first == b.first || a.first == b.second || a.second == b.first || a.second == b.second) {
      return;
    }
    const Point p = domain_.vertices[a.first].position;
    const Point q = domain_.vertices[a.second].position;
    const Point r = domain_.vertices[b.first].position;
    const Point s = domain_.vertices[b.second].position;
    if (!segments_cross(p, q, r, s)) return;
    const Point at = crossing_point(p, q, r, s);
    add_contact(ViolationKind::kEdgeCrossing, {ea, eb}, at,
                edge_label(domain_, ea) + " and " + edge_label(domain_, eb) + " cross at " +
                    format_point(at));
  }

  void report_contact(EdgeId ea, EdgeId eb, const Contact& contact) {
    const std::string where = format_point(contact.where);
    if (ea == eb) {
      const std::string how = contact.at ? " turns back on itself (a cusp) near "
                                         : " crosses or touches itself (comes closer than " +
                                               format_number(resolution_) + ") near ";
      add_contact(ViolationKind::kSelfIntersection, {ea}, contact.where,
                  edge_label(domain_, ea) + how + where);
      return;
    }
    const std::string pair = edge_label(domain_, ea) + " and " + edge_label(domain_, eb);
    if (contact.at) {
      add_contact(ViolationKind::kTangentEdges, {ea, eb}, contact.where,
                  pair + " leave " + vertex_label(domain_, contact.at->vertex) +
                      " in the same direction: they meet at a zero angle");
      out_.back().vertices = {contact.at->vertex};
      return;
    }
    add_contact(ViolationKind::kEdgeCrossing, {ea, eb}, contact.where,
                pair + " cross or touch (come closer than " + format_number(resolution_) +
                    ") near " + where);
  }

  void add_contact(ViolationKind kind, std::vector<EdgeId> edges, Point at,
                   const std::string& text) {
    Violation violation = make_violation(kind, text);
    violation.edges = std::move(edges);
    violation.location = at;
    out_.push_back(std::move(violation));
  }

  const Domain& domain_;
  const std::vector<std::optional<EdgeGeometry>>& geometry_;
  double resolution_;
  std::vector<Violation>& out_;
  std::vector<Item> items_;
  SweepResult straight_;  // of the straight edges: (vertex, edge) pairs, a conflict of two edges
  PieceGrid grid_;
  bool too_dense_ = false;
  std::vector<std::uint32_t> incident_begin_;  // per vertex, its run of incident_edges_
  std::vector<EdgeId> incident_edges_;
  std::set<std::pair<EdgeId, EdgeId>> settled_;  // edge pairs already reported
};

}  // namespace

void find_geometric_violations(const Domain& domain,
                               const std::vector<std::optional<EdgeGeometry>>& geometry,
                               double resolution, std::vector<Violation>& out) {
  Checker checker(domain, geometry, resolution, out);
  checker.run();
}

}  // namespace planemesh::detail
