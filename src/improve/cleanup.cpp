// Topological clean-up by adjusting the local spacing of nodes (paper §6.3.1): sparse interior
// nodes are deleted (Fig. 25-26), dense ones get new nodes beside them (Fig. 27-29).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include "delaunay/locate.hpp"
#include "improve/improve_internal.hpp"
#include "planemesh/error.hpp"

namespace planemesh::improve {

namespace {

using Corners = std::array<VertexId, 3>;

double corners_min_angle(const Triangulation& mesh, const Corners& t) {
  return min_angle_measure(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]));
}

double min_alpha_of(const Triangulation& mesh, std::span<const Corners> triangles) {
  double worst = 1.0;
  for (const Corners& t : triangles) {
    worst = std::min(worst, alpha_quality(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])));
  }
  return worst;
}

// Replaces `old` (at most four triangles of one region) by `fresh` (at most four), which cover
// the same polygon: the polygon's edges keep their outside twins and constraint bits, the edges
// inside it join the new triangles to each other. Writes the new ids to `created`.
void retriangulate(Triangulation& mesh, std::span<const TriangleId> old,
                   std::span<const Corners> fresh, std::span<TriangleId> created) {
  struct Outer {
    VertexId from;
    VertexId to;
    HalfEdge twin;
    bool constrained;
  };
  std::array<Outer, 6> outer{};
  std::size_t outer_count = 0;
  const int region = mesh.region(old[0]);
  for (const TriangleId t : old) {
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      const HalfEdge g = mesh.twin(h);
      if (g != kInvalid && std::find(old.begin(), old.end(), triangle_of(g)) != old.end()) {
        continue;
      }
      outer[outer_count++] = {mesh.origin(h), mesh.destination(h), g, mesh.is_constrained(h)};
    }
  }
  for (const TriangleId t : old) mesh.remove_triangle(t);
  for (std::size_t j = 0; j < fresh.size(); ++j) {
    created[j] = mesh.add_triangle(fresh[j][0], fresh[j][1], fresh[j][2], region);
  }
  for (std::size_t j = 0; j < fresh.size(); ++j) {
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(created[j], k);
      const VertexId from = mesh.origin(h);
      const VertexId to = mesh.destination(h);
      const auto on_polygon =
          std::find_if(outer.begin(), outer.begin() + static_cast<std::ptrdiff_t>(outer_count),
                       [&](const Outer& e) { return e.from == from && e.to == to; });
      if (on_polygon != outer.begin() + static_cast<std::ptrdiff_t>(outer_count)) {
        mesh.link(h, on_polygon->twin);
        if (on_polygon->constrained) mesh.set_constrained(h, true);
        continue;
      }
      for (std::size_t other = 0; other < fresh.size(); ++other) {
        for (int m = 0; m < 3 && other != j; ++m) {
          const HalfEdge e = half_edge(created[other], m);
          if (mesh.origin(e) == to && mesh.destination(e) == from) mesh.link(h, e);
        }
      }
    }
  }
}

// The smallest angle of the triangles around v.
double star_min_angle(const Triangulation& mesh, const Ring& ring) {
  double worst = kAboveEveryAngle;
  for (const TriangleId t : ring.triangles) worst = std::min(worst, min_angle_of(mesh, t));
  return worst;
}

// The largest area of the triangles around v.
double star_max_area(const Triangulation& mesh, const Ring& ring) {
  double largest = 0.0;
  for (const TriangleId t : ring.triangles) largest = std::max(largest, area_of_triangle(mesh, t));
  return largest;
}

// Deletes v of degree 3 or 4 (Fig. 26); false when the angle guarantee forbids it or, for a
// flat quadrilateral, no diagonal is valid.
bool remove_node(Context& context, VertexId v, const Ring& ring) {
  Triangulation& mesh = context.mesh;
  const auto& w = ring.vertices;
  std::array<Corners, 2> fill{};
  std::size_t fill_size = 1;
  std::array<VertexId, 2> losers{};  // the ring vertices that lose an edge, for degree 4
  if (ring.size() == 3) {
    // The three counter-clockwise triangles of v make up (w0, w1, w2), which is therefore
    // counter-clockwise too.
    fill[0] = {w[0], w[1], w[2]};
  } else {
    // The diagonal w0-w2 needs w1 and w3 on opposite strict sides; w1-w3 likewise.
    const bool first = mesh.orient(w[0], w[1], w[2]) == Sign::kPositive &&
                       mesh.orient(w[2], w[3], w[0]) == Sign::kPositive;
    const bool second = mesh.orient(w[1], w[2], w[3]) == Sign::kPositive &&
                        mesh.orient(w[3], w[0], w[1]) == Sign::kPositive;
    if (!first && !second) return false;
    const std::array<Corners, 2> split02{{{w[0], w[1], w[2]}, {w[2], w[3], w[0]}}};
    const std::array<Corners, 2> split13{{{w[1], w[2], w[3]}, {w[3], w[0], w[1]}}};
    const bool use02 =
        first && (!second || min_alpha_of(mesh, split02) >= min_alpha_of(mesh, split13));
    fill = use02 ? split02 : split13;
    losers = use02 ? std::array<VertexId, 2>{w[1], w[3]} : std::array<VertexId, 2>{w[0], w[2]};
    fill_size = 2;
  }
  double created_angle = kAboveEveryAngle;
  double created_area = 0.0;
  for (std::size_t j = 0; j < fill_size; ++j) {
    const Corners& t = fill[j];
    created_angle = std::min(created_angle, corners_min_angle(mesh, t));
    created_area =
        std::max(created_area, area_of(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2])));
  }
  if (!keeps_angle_guarantee(
          context, star_min_angle(mesh, ring), created_angle, fill_size,
          [&](std::size_t j) { return fill[j]; },
          [&](std::size_t j) { return corners_min_angle(mesh, fill[j]); }) ||
      !keeps_area_bound(context.area_bound_of(ring.triangles[0]), star_max_area(mesh, ring),
                        created_area)) {
    return false;
  }
  // v was in these triangles only, so removing them leaves it in no triangle.
  for (const VertexId u : w) context.star_changes(u);
  std::array<TriangleId, 2> created{};
  retriangulate(mesh, ring.triangles, std::span<const Corners>(fill.data(), fill_size), created);
  if (ring.size() == 3) {
    for (const VertexId u : w) --context.degree[u];
  } else {
    for (const VertexId u : losers) --context.degree[u];
  }
  context.degree[v] = 0;
  context.removed.push_back(v);
  return true;
}

class DenseSplitter {
 public:
  explicit DenseSplitter(Context& context) : context_(context), mesh_(context.mesh) {}

  // Fig. 27; counts the nodes inserted in `inserted`.
  void relieve(VertexId v, std::size_t& inserted) {
    collect_ring(mesh_, v, ring_);
    const std::size_t n = ring_.size();
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i) {
      const VertexId a = ring_.vertices[i];
      const VertexId b = ring_.vertices[best];
      if (context_.degree[a] > context_.degree[b] ||
          (context_.degree[a] == context_.degree[b] &&
           context_.input_id(a) < context_.input_id(b))) {
        best = i;
      }
    }
    std::array<VertexId, 2> targets{};
    std::size_t target_count = 1;
    if (n == 8) {
      targets[0] = ring_.vertices[(best + 4) % n];  // the opposite edge (Fig. 28)
    } else {
      // E1 and E2 split the n edges into three groups as even as integers allow (Fig. 29).
      targets[0] = ring_.vertices[(best + (n + 1) / 3) % n];
      targets[1] = ring_.vertices[(best + (2 * n + 1) / 3) % n];
      target_count = 2;
    }
    move_towards(v, mesh_.point(ring_.vertices[best]));
    for (std::size_t i = 0; i < target_count; ++i) {
      // The first insertion may have flipped the second edge away.
      const HalfEdge h = find_half_edge(mesh_, v, targets[i]);
      if (h != kInvalid && insert_midpoint(h)) ++inserted;
    }
  }

 private:
  // Moves v a third of the way to `toward` unless that inverts a triangle or breaks the angle
  // guarantee; the insertions go ahead either way.
  void move_towards(VertexId v, const Point& toward) {
    const Point p = mesh_.point(v);
    const Point target{p.x + (toward.x - p.x) / 3.0, p.y + (toward.y - p.y) / 3.0};
    double replaced = kAboveEveryAngle;
    double created = kAboveEveryAngle;
    double replaced_area = 0.0;
    double created_area = 0.0;
    for (std::size_t i = 0; i < ring_.triangles.size(); ++i) {
      const Point& q = mesh_.point(ring_.vertices[i]);
      const Point& r = mesh_.point(ring_.after(i));
      if (orient2d(target, q, r) != Sign::kPositive) return;
      replaced = std::min(replaced, min_angle_measure(p, q, r));
      created = std::min(created, min_angle_measure(target, q, r));
      replaced_area = std::max(replaced_area, area_of(p, q, r));
      created_area = std::max(created_area, area_of(target, q, r));
    }
    const auto corners = [&](std::size_t i) {
      return std::array<VertexId, 3>{v, ring_.vertices[i], ring_.after(i)};
    };
    const auto measure = [&](std::size_t i) {
      return min_angle_measure(target, mesh_.point(ring_.vertices[i]), mesh_.point(ring_.after(i)));
    };
    if (!keeps_angle_guarantee(context_, replaced, created, ring_.triangles.size(), corners,
                               measure) ||
        !keeps_area_bound(context_.area_bound_of(ring_.triangles[0]), replaced_area,
                          created_area)) {
      return;
    }
    mesh_.set_point(v, target);
  }

  // Inserts a node at the midpoint of the unconstrained edge h: the triangle containing it is
  // split in three (in four with the triangle across, when it falls on an edge), then edges
  // opposite the node are swapped while they fail the inner-angle criterion, as the Delaunay
  // stage's flip variant does. The rounded midpoint is located exactly; a location on a
  // constrained edge or on a vertex (possible only in degenerate slivers) is refused. Under an
  // angle guarantee the result is measured and, if it fails, undone: the swaps in reverse
  // order, then the split.
  bool insert_midpoint(HalfEdge h) {
    const VertexId a = mesh_.origin(h);
    const VertexId b = mesh_.destination(h);
    const Point& pa = mesh_.point(a);
    const Point& pb = mesh_.point(b);
    const Point p{0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y)};
    std::uint64_t steps = 0;
    const Location where = locate_by_walk(mesh_, p, triangle_of(h), steps);
    if (where.kind == LocationKind::kOnVertex || where.kind == LocationKind::kOutside) {
      return false;
    }
    std::array<TriangleId, 2> seeds{where.triangle, kInvalid};
    std::size_t seed_count = 1;
    HalfEdge split = kInvalid;
    HalfEdge split_twin = kInvalid;
    if (where.kind == LocationKind::kOnEdge) {
      split = half_edge(where.triangle, where.local);
      split_twin = mesh_.twin(split);
      if (split_twin == kInvalid || mesh_.is_constrained(split)) return false;
      seeds[seed_count++] = triangle_of(split_twin);
    }
    const double guarantee = context_.angle_guarantee;
    const double bound = context_.area_bound_of(seeds[0]);
    const bool bounded = guarantee > 0.0 || bound != std::numeric_limits<double>::infinity();
    double replaced = kAboveEveryAngle;
    double replaced_area = 0.0;
    std::array<Corners, 2> original{};
    std::array<Corners, 4> fan{};
    std::size_t fan_size = 0;
    for (std::size_t i = 0; i < seed_count; ++i) {
      original[i] = mesh_.vertices(seeds[i]);
      replaced = std::min(replaced, min_angle_of(mesh_, seeds[i]));
      replaced_area = std::max(replaced_area, area_of_triangle(mesh_, seeds[i]));
    }
    const double weight = std::sqrt(mesh_.weight(a) * mesh_.weight(b));
    const VertexId v = mesh_.add_vertex(p, weight, 0);
    context_.add_vertex_slot();
    for (std::size_t i = 0; i < seed_count; ++i) {
      for (int k = 0; k < 3; ++k) {
        const HalfEdge e = half_edge(seeds[i], k);
        if (e == split || e == split_twin) continue;
        fan[fan_size++] = {v, mesh_.origin(e), mesh_.destination(e)};
      }
    }
    // The corners that gain an edge to v: all three, or the two apexes of the split edge.
    std::array<VertexId, 3> gaining{};
    std::size_t gaining_count = 0;
    if (split == kInvalid) {
      gaining = original[0];
      gaining_count = 3;
    } else {
      gaining = {mesh_.apex(split), mesh_.apex(split_twin), kInvalid};
      gaining_count = 2;
    }
    for (std::size_t i = 0; i < seed_count; ++i) {
      for (const VertexId u : original[i]) context_.star_changes(u);
    }
    std::array<TriangleId, 4> created{};
    retriangulate(mesh_, std::span<const TriangleId>(seeds.data(), seed_count),
                  std::span<const Corners>(fan.data(), fan_size), created);
    for (std::size_t i = 0; i < gaining_count; ++i) ++context_.degree[gaining[i]];
    context_.degree[v] = static_cast<std::uint32_t>(fan_size);

    stack_.clear();
    flipped_to_.clear();
    for (std::size_t i = 0; i < fan_size; ++i) stack_.push_back(half_edge(created[i], 0));
    // Every swap gives the new node one more neighbour, so there are fewer swaps than vertices;
    // more means broken links, an error rather than an endless loop.
    const std::size_t swap_bound = mesh_.vertex_count();
    while (!stack_.empty()) {
      const HalfEdge e = stack_.back();
      stack_.pop_back();
      const HalfEdge g = mesh_.twin(e);
      if (g == kInvalid || mesh_.is_constrained(e)) continue;
      const TriangleId t = triangle_of(e);
      if (mesh_.in_circumcircle(t, mesh_.point(mesh_.apex(g))) != Sign::kPositive) continue;
      if (flipped_to_.size() >= swap_bound) {
        throw Error(ErrorCode::kInternal,
                    "the swaps after inserting a node at (" + std::to_string(p.x) + ", " +
                        std::to_string(p.y) +
                        ") did not terminate: " + std::to_string(flipped_to_.size()) +
                        " swaps in a mesh of " + std::to_string(swap_bound) + " vertices");
      }
      const TriangleId u = triangle_of(g);
      replaced = std::min(replaced, min_angle_of(mesh_, u));
      replaced_area = std::max(replaced_area, area_of_triangle(mesh_, u));
      const int k = local_of(e);
      const int ku = local_of(g);
      flipped_to_.push_back(mesh_.apex(g));
      flip_counted(context_, e);
      // v stays at index k of t and moves to index prev(ku) of u; the edges opposite it follow.
      stack_.push_back(half_edge(t, k));
      stack_.push_back(half_edge(u, prev_index(ku)));
    }
    if (!bounded) return true;
    collect_ring(mesh_, v, ring_);
    double made = kAboveEveryAngle;
    double made_area = 0.0;
    for (const TriangleId t : ring_.triangles) {
      made = std::min(made, min_angle_of(mesh_, t));
      made_area = std::max(made_area, area_of_triangle(mesh_, t));
    }
    if (keeps_angle_guarantee(
            context_, replaced, made, ring_.triangles.size(),
            [&](std::size_t i) { return mesh_.vertices(ring_.triangles[i]); },
            [&](std::size_t i) { return min_angle_of(mesh_, ring_.triangles[i]); }) &&
        keeps_area_bound(bound, replaced_area, made_area)) {
      return true;
    }

    for (std::size_t i = flipped_to_.size(); i-- > 0;) {
      flip_counted(context_, find_half_edge(mesh_, v, flipped_to_[i]));
    }
    collect_ring(mesh_, v, ring_);
    retriangulate(mesh_, ring_.triangles, std::span<const Corners>(original.data(), seed_count),
                  created);
    for (std::size_t i = 0; i < gaining_count; ++i) --context_.degree[gaining[i]];
    context_.degree[v] = 0;
    context_.removed.push_back(v);
    return false;
  }

  Context& context_;
  Triangulation& mesh_;
  Ring ring_;
  std::vector<HalfEdge> stack_;
  std::vector<VertexId> flipped_to_;  // per swap, the far end of the new edge from v
};

}  // namespace

std::size_t remove_sparse_nodes(Context& context) {
  // The candidates are fixed first: a deletion lowers its neighbours' degrees, and letting that
  // cascade within one sweep would thin out whole areas.
  std::vector<VertexId> sparse;
  const auto count = static_cast<VertexId>(context.mesh.vertex_count());
  for (VertexId i = 0; i < count; ++i) {
    const VertexId v = context.vertex_of_input_id(i);
    if (context.degree[v] <= 4 && context.movable(v)) sparse.push_back(v);
  }
  std::size_t removed = 0;
  Ring& ring = context.ring;
  for (const VertexId v : sparse) {
    if (!context.movable(v) || context.degree[v] > 4) continue;
    collect_ring(context.mesh, v, ring);
    if (remove_node(context, v, ring)) ++removed;
  }
  return removed;
}

std::size_t split_dense_nodes(Context& context) {
  DenseSplitter splitter(context);
  std::size_t inserted = 0;
  // Nodes inserted by this sweep are not visited by it.
  const auto count = static_cast<VertexId>(context.mesh.vertex_count());
  for (VertexId i = 0; i < count; ++i) {
    const VertexId v = context.vertex_of_input_id(i);
    if (context.degree[v] >= 8 && context.movable(v)) splitter.relieve(v, inserted);
  }
  return inserted;
}

}  // namespace planemesh::improve
