// Face tracing of the domain's planar graph.
//
// 1. Around each vertex the outgoing half-edges are sorted counter-clockwise by the direction in
//    which they leave it: towards the other end for a segment, along the tangent for a curve
//    (the second control-hull point of its end piece lies on the tangent). The comparison is
//    exact: first the half plane (above the vertex, or level and to its right, comes first), then
//    orient2d. Validation has ruled out two edges leaving a vertex in the same direction, so
//    ties are only broken by id to keep the order strict.
// 2. Each half-edge's successor along its face (kept on the left) is the half-edge just before
//    its twin in that order; following successors gives the boundary cycles.
// 3. Per connected part of the graph, the cycle with the smallest signed area (curve integrals
//    by quadrature, relative to a vertex of the part to limit rounding) is its outer boundary,
//    the others are bounded faces. A part of straight edges is decided exactly instead: its
//    outer cycle leaves its lowest vertex along the last half-edge in counter-clockwise order.
// 4. Each part is placed in the innermost bounded face of another part that holds one of its
//    vertices; isolated vertices and region seeds are placed the same way. Point location is a
//    winding number over the chords of edge pieces: a piece and its chord wind the same way
//    around any point outside the piece's convex hull, so pieces whose hulls hold the point (or,
//    for curves, come within the resolution of it) are split until they do not, or until,
//    smaller than the resolution, they show that the point is on them.
// 5. Faces are numbered: 0 for the unbounded face, the others in the order of the smallest
//    (edge, side) on their boundary.
#include "domain/faces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>

#include "domain/format.hpp"
#include "domain/hull.hpp"
#include "domain/report.hpp"
#include "planemesh/error.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh::detail {

namespace {

using HalfEdge = std::uint32_t;

EdgeId edge_of(HalfEdge h) {
  return h / 2;
}
bool is_reversed(HalfEdge h) {
  return (h & 1u) != 0;
}
LoopEdge loop_edge(HalfEdge h) {
  return {edge_of(h), is_reversed(h) ? Side::kRight : Side::kLeft};
}

bool loop_edge_less(const LoopEdge& a, const LoopEdge& b) {
  return a.edge < b.edge || (a.edge == b.edge && a.side == Side::kLeft && b.side == Side::kRight);
}

// The contribution of the directed chord a -> b to the winding number around p (Sunday's
// crossing rule with exact orientation tests).
int chord_winding(Point a, Point b, Point p) {
  if (a.y <= p.y) {
    return b.y > p.y && orient2d(a, b, p) == Sign::kPositive ? 1 : 0;
  }
  return b.y <= p.y && orient2d(a, b, p) == Sign::kNegative ? -1 : 0;
}

struct Cycle {
  std::vector<HalfEdge> half_edges;
  double area = 0.0;
  BoundingBox box{};
};

struct Component {
  VertexId representative = 0;
  std::vector<std::uint32_t> cycles;
  std::uint32_t outer = 0;
  BoundingBox box{};
};

struct Winding {
  int turns = 0;
  std::optional<EdgeId> on_edge;
};

struct Location {
  std::optional<std::uint32_t> cycle;  // the bounded cycle holding the point; none: unbounded
  std::optional<EdgeId> on_edge;
};

class FaceBuilder {
 public:
  FaceBuilder(const Domain& domain, const std::vector<std::optional<EdgeGeometry>>& geometry,
              double resolution)
      : domain_(domain), geometry_(geometry), resolution_(resolution) {}

  Subdivision build(std::vector<Violation>& out) {
    sort_around_vertices();
    trace_cycles();
    find_components();
    measure_cycles();
    std::vector<Face> faces = assemble_faces(out);
    return number_faces(std::move(faces));
  }

 private:
  VertexId origin(HalfEdge h) const {
    const DomainEdge& e = domain_.edges[edge_of(h)];
    return is_reversed(h) ? e.second : e.first;
  }

  const EdgeGeometry& geometry(EdgeId e) const { return *geometry_[e]; }

  Point direction_point(HalfEdge h) const {
    return tangent_point(geometry(edge_of(h)), !is_reversed(h));
  }

  // The half-edges around all vertices are runs of one flat array: a million vertices would
  // otherwise each hold a vector of their own.
  void sort_around_vertices() {
    const std::size_t half_edges = 2 * domain_.edges.size();
    outgoing_begin_.assign(domain_.vertices.size() + 1, 0);
    for (HalfEdge h = 0; h < half_edges; ++h) ++outgoing_begin_[origin(h) + 1];
    for (std::size_t v = 0; v < domain_.vertices.size(); ++v)
      outgoing_begin_[v + 1] += outgoing_begin_[v];
    outgoing_.resize(half_edges);
    std::vector<std::uint32_t> next_free(outgoing_begin_.begin(), outgoing_begin_.end() - 1);
    std::vector<Point> towards(half_edges);
    for (HalfEdge h = 0; h < half_edges; ++h) {
      outgoing_[next_free[origin(h)]++] = h;
      towards[h] = direction_point(h);
    }
    position_.assign(half_edges, 0);
    for (VertexId v = 0; v < domain_.vertices.size(); ++v) {
      const Point o = domain_.vertices[v].position;
      const auto upper = [o](Point q) { return q.y > o.y || (q.y == o.y && q.x > o.x); };
      const std::span<HalfEdge> around = outgoing(v);
      std::sort(around.begin(), around.end(), [&](HalfEdge a, HalfEdge b) {
        const Point qa = towards[a];
        const Point qb = towards[b];
        if (upper(qa) != upper(qb)) return upper(qa);
        const Sign turn = orient2d(o, qa, qb);
        if (turn != Sign::kZero) return turn == Sign::kPositive;
        return a < b;
      });
      for (std::uint32_t i = 0; i < around.size(); ++i) position_[around[i]] = i;
    }
  }

  [[nodiscard]] std::span<HalfEdge> outgoing(VertexId v) {
    return {outgoing_.data() + outgoing_begin_[v], outgoing_.data() + outgoing_begin_[v + 1]};
  }
  [[nodiscard]] std::span<const HalfEdge> outgoing(VertexId v) const {
    return {outgoing_.data() + outgoing_begin_[v], outgoing_.data() + outgoing_begin_[v + 1]};
  }

  HalfEdge next(HalfEdge h) const {
    const HalfEdge twin = h ^ 1u;
    const std::span<const HalfEdge> around = outgoing(origin(twin));
    return around[(position_[twin] + around.size() - 1) % around.size()];
  }

  void trace_cycles() {
    const std::size_t half_edges = 2 * domain_.edges.size();
    cycle_of_.assign(half_edges, kInvalid);
    for (HalfEdge start = 0; start < half_edges; ++start) {
      if (cycle_of_[start] != kInvalid) continue;
      Cycle cycle;
      HalfEdge h = start;
      do {
        cycle_of_[h] = static_cast<std::uint32_t>(cycles_.size());
        cycle.half_edges.push_back(h);
        h = next(h);
      } while (h != start);
      cycles_.push_back(std::move(cycle));
    }
  }

  void find_components() {
    std::vector<VertexId> parent(domain_.vertices.size());
    std::iota(parent.begin(), parent.end(), VertexId{0});
    const auto root = [&parent](VertexId v) {
      while (parent[v] != v) v = parent[v] = parent[parent[v]];
      return v;
    };
    for (const DomainEdge& e : domain_.edges) parent[root(e.first)] = root(e.second);
    component_of_.assign(domain_.vertices.size(), kInvalid);
    std::vector<std::uint32_t> component_of_root(domain_.vertices.size(), kInvalid);
    for (VertexId v = 0; v < domain_.vertices.size(); ++v) {
      if (outgoing(v).empty()) continue;
      std::uint32_t& c = component_of_root[root(v)];
      if (c == kInvalid) {
        c = static_cast<std::uint32_t>(components_.size());
        components_.push_back({v, {}, 0, {}});
      }
      component_of_[v] = c;
    }
    for (std::uint32_t k = 0; k < cycles_.size(); ++k) {
      components_[component_of_[origin(cycles_[k].half_edges.front())]].cycles.push_back(k);
    }
  }

  void measure_cycles() {
    std::vector<double> edge_area(domain_.edges.size());
    for (EdgeId e = 0; e < domain_.edges.size(); ++e) {
      const Component& c = components_[component_of_[domain_.edges[e].first]];
      edge_area[e] = geometry(e).curve.area_integral(domain_.vertices[c.representative].position);
    }
    for (Cycle& cycle : cycles_) {
      const Point first = geometry(edge_of(cycle.half_edges.front())).box.min;
      cycle.box = {first, first};
      for (const HalfEdge h : cycle.half_edges) {
        cycle.area += is_reversed(h) ? -edge_area[edge_of(h)] : edge_area[edge_of(h)];
        extend_box(cycle.box, geometry(edge_of(h)).box.min);
        extend_box(cycle.box, geometry(edge_of(h)).box.max);
      }
    }
    // A part of straight edges has its lowest (then leftmost) vertex on its outer boundary, and
    // the outer face in the corner below it, between its last and first outgoing half-edge: the
    // cycle leaving along the last one is the outer one. This is exact, where the areas of a
    // sliver a few ulps wide may come out with the wrong signs.
    const std::size_t parts = components_.size();
    std::vector<bool> straight(parts, true);
    std::vector<VertexId> lowest(parts, kInvalid);
    for (EdgeId e = 0; e < domain_.edges.size(); ++e) {
      if (!geometry(e).curve.is_straight()) straight[component_of_[domain_.edges[e].first]] = false;
    }
    for (VertexId v = 0; v < domain_.vertices.size(); ++v) {
      if (component_of_[v] == kInvalid) continue;
      VertexId& low = lowest[component_of_[v]];
      const Point p = domain_.vertices[v].position;
      if (low == kInvalid) {
        low = v;
        continue;
      }
      const Point q = domain_.vertices[low].position;
      if (p.y < q.y || (p.y == q.y && p.x < q.x)) low = v;
    }
    for (std::size_t k = 0; k < parts; ++k) {
      Component& c = components_[k];
      if (straight[k]) {
        c.outer = cycle_of_[outgoing(lowest[k]).back()];
      } else {
        c.outer = *std::min_element(
            c.cycles.begin(), c.cycles.end(),
            [&](std::uint32_t a, std::uint32_t b) { return cycles_[a].area < cycles_[b].area; });
      }
      c.box = cycles_[c.outer].box;
    }
  }

  // Adds the winding of the piece around p to `turns`; false when p is on the piece. A piece
  // contributes its chord once p is outside its hull (for a curve: farther than the resolution,
  // as the vertex-on-edge test demands).
  bool wind(const EdgeGeometry& g, const Piece& piece, bool reversed, Point p, int& turns) const {
    const auto away = [&p](const Piece& q) {
      return p.y < q.box.min.y || p.y > q.box.max.y || q.box.max.x < p.x;
    };
    const auto settled = [&](const Piece& q) {
      if (g.curve.is_straight() ? hull_contains(q.hull, p) : !point_apart(q.hull, p, resolution_)) {
        return false;
      }
      turns += reversed ? chord_winding(q.last, q.first, p) : chord_winding(q.first, q.last, p);
      return true;
    };
    if (away(piece) || settled(piece)) return true;
    if (g.curve.is_straight()) return false;
    std::vector<Piece> stack{piece};
    while (!stack.empty()) {
      const Piece current = std::move(stack.back());
      stack.pop_back();
      if (away(current) || settled(current)) continue;
      const double middle = 0.5 * (current.s0 + current.s1);
      if (current.size <= resolution_ || !(current.s0 < middle && middle < current.s1)) {
        return false;
      }
      for (Piece& half : split_piece(g.curve, current)) stack.push_back(std::move(half));
    }
    return true;
  }

  Winding winding(const Cycle& cycle, Point p) const {
    Winding result;
    for (const HalfEdge h : cycle.half_edges) {
      const EdgeGeometry& g = geometry(edge_of(h));
      for (const Piece& piece : g.pieces) {
        if (!wind(g, piece, is_reversed(h), p, result.turns)) {
          result.on_edge = edge_of(h);
          return result;
        }
      }
    }
    return result;
  }

  // The innermost bounded cycle, of a component other than `exclude`, that holds p.
  Location locate(Point p, std::uint32_t exclude) const {
    Location location;
    double best_area = std::numeric_limits<double>::infinity();
    for (std::uint32_t c = 0; c < components_.size(); ++c) {
      const Component& component = components_[c];
      if (c == exclude || !box_contains(component.box, p)) continue;
      const Winding outer = winding(cycles_[component.outer], p);
      if (outer.on_edge) return {std::nullopt, outer.on_edge};
      if (outer.turns == 0) continue;
      for (const std::uint32_t k : component.cycles) {
        if (k == component.outer || !box_contains(cycles_[k].box, p)) continue;
        const Winding inside = winding(cycles_[k], p);
        if (inside.on_edge) return {std::nullopt, inside.on_edge};
        if (inside.turns == 0) continue;
        if (cycles_[k].area < best_area) {
          best_area = cycles_[k].area;
          location.cycle = k;
        }
        break;
      }
    }
    return location;
  }

  Loop loop_of(std::uint32_t cycle) const {
    Loop loop;
    for (const HalfEdge h : cycles_[cycle].half_edges) loop.push_back(loop_edge(h));
    return loop;
  }

  // Where a point that validation keeps off every edge lies.
  std::uint32_t face_holding(Point p, std::uint32_t exclude, const char* what) const {
    const Location location = locate(p, exclude);
    if (location.on_edge) {
      throw Error(ErrorCode::kInternal, std::string(what) + " at " + format_point(p) +
                                            " was found on edge " +
                                            std::to_string(*location.on_edge));
    }
    return location.cycle ? face_of_cycle_[*location.cycle] : 0;
  }

  std::vector<Face> assemble_faces(std::vector<Violation>& out) {
    std::vector<Face> faces(1);
    face_of_cycle_.assign(cycles_.size(), kInvalid);
    for (const Component& c : components_) {
      for (const std::uint32_t k : c.cycles) {
        if (k == c.outer) continue;
        face_of_cycle_[k] = static_cast<std::uint32_t>(faces.size());
        Face face;
        face.bounded = true;
        face.loops.push_back(loop_of(k));
        face.area = cycles_[k].area;
        faces.push_back(std::move(face));
      }
    }
    for (std::uint32_t c = 0; c < components_.size(); ++c) {
      const Component& component = components_[c];
      const Point p = domain_.vertices[component.representative].position;
      const std::uint32_t target = face_holding(p, c, "a vertex of a nested part");
      face_of_cycle_[component.outer] = target;
      faces[target].loops.push_back(loop_of(component.outer));
      faces[target].area += cycles_[component.outer].area;
    }
    for (VertexId v = 0; v < domain_.vertices.size(); ++v) {
      if (!outgoing(v).empty()) continue;
      const Point p = domain_.vertices[v].position;
      faces[face_holding(p, kInvalid, "an isolated vertex")].isolated_vertices.push_back(v);
    }
    place_seeds(faces, out);
    faces[0].area = std::numeric_limits<double>::infinity();
    return faces;
  }

  void place_seeds(std::vector<Face>& faces, std::vector<Violation>& out) const {
    for (std::size_t r = 0; r < domain_.regions.size(); ++r) {
      const Point seed = domain_.regions[r].seed;
      if (!std::isfinite(seed.x) || !std::isfinite(seed.y)) continue;
      const Location location = locate(seed, kInvalid);
      if (location.on_edge) {
        Violation v = make_violation(
            ViolationKind::kSeedOnBoundary,
            region_label(domain_, r) + " lies on " + edge_label(domain_, *location.on_edge) +
                " (or within the resolution of it), so it names no face: move it inside a face");
        v.regions = {r};
        v.edges = {*location.on_edge};
        v.location = seed;
        out.push_back(std::move(v));
        continue;
      }
      faces[location.cycle ? face_of_cycle_[*location.cycle] : 0].seeds.push_back(r);
    }
  }

  Subdivision number_faces(std::vector<Face> faces) const {
    std::vector<LoopEdge> key(faces.size());
    for (std::size_t f = 1; f < faces.size(); ++f) {
      key[f] = faces[f].loops.front().front();
      for (const Loop& loop : faces[f].loops) {
        for (const LoopEdge& le : loop) {
          if (loop_edge_less(le, key[f])) key[f] = le;
        }
      }
    }
    std::vector<std::uint32_t> order(faces.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin() + 1, order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return loop_edge_less(key[a], key[b]); });
    std::vector<FaceId> new_id(faces.size());
    Subdivision result;
    for (std::uint32_t i = 0; i < order.size(); ++i) {
      new_id[order[i]] = i;
      result.faces.push_back(std::move(faces[order[i]]));
      result.faces.back().id = i;
    }
    result.edge_faces.resize(domain_.edges.size());
    for (EdgeId e = 0; e < domain_.edges.size(); ++e) {
      result.edge_faces[e] = {new_id[face_of_cycle_[cycle_of_[2 * e]]],
                              new_id[face_of_cycle_[cycle_of_[2 * e + 1]]]};
    }
    return result;
  }

  const Domain& domain_;
  const std::vector<std::optional<EdgeGeometry>>& geometry_;
  double resolution_;
  std::vector<std::uint32_t> outgoing_begin_;  // per vertex, its run of outgoing_
  std::vector<HalfEdge> outgoing_;             // around each vertex, counter-clockwise
  std::vector<std::uint32_t> position_;        // of each half-edge around its origin
  std::vector<Cycle> cycles_;
  std::vector<std::uint32_t> cycle_of_;      // per half-edge
  std::vector<std::uint32_t> component_of_;  // per vertex; kInvalid when isolated
  std::vector<Component> components_;
  std::vector<std::uint32_t> face_of_cycle_;  // provisional face index
};

}  // namespace

Subdivision build_faces(const Domain& domain,
                        const std::vector<std::optional<EdgeGeometry>>& geometry, double resolution,
                        std::vector<Violation>& out) {
  return FaceBuilder(domain, geometry, resolution).build(out);
}

}  // namespace planemesh::detail
