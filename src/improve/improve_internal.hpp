// State and helpers shared by the methods of the improvement stage.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "planemesh/improve.hpp"
#include "planemesh/large_array.hpp"
#include "planemesh/quality.hpp"

namespace planemesh::improve {

// The triangles around a vertex v in counter-clockwise order: triangles[i] is (v, vertices[i],
// vertices[i + 1]) up to rotation; for a closed ring the last one wraps around to vertices[0].
struct Ring {
  std::vector<VertexId> vertices;
  std::vector<TriangleId> triangles;
  bool closed = false;

  [[nodiscard]] std::size_t size() const { return vertices.size(); }
  [[nodiscard]] VertexId after(std::size_t i) const {
    return vertices[i + 1 == vertices.size() ? 0 : i + 1];
  }
};

// Fills `ring` for vertex v (which must be in a triangle). An open ring starts at the border of
// the mesh: vertices has one entry more than triangles.
void collect_ring(const Triangulation& mesh, VertexId v, Ring& ring);

// The smallest angle of a triangle only enters comparisons here, so the methods keep sin^2 of it
// instead of degrees: twice the area squared over the squared lengths of the two longer edges,
// which meet at the smallest angle. The smallest angle never exceeds 60 degrees, where the sine
// is increasing, so the order is that of the angles; and there is no atan2 per candidate.
// 0 for a degenerate or clockwise triangle.
[[nodiscard]] inline double min_angle_measure(const Point& a, const Point& b, const Point& c) {
  const double abx = b.x - a.x, aby = b.y - a.y;
  const double acx = c.x - a.x, acy = c.y - a.y;
  const double bcx = c.x - b.x, bcy = c.y - b.y;
  const double area2 = abx * acy - aby * acx;
  if (!(area2 > 0.0)) return 0.0;
  const double ab = abx * abx + aby * aby;
  const double ac = acx * acx + acy * acy;
  const double bc = bcx * bcx + bcy * bcy;
  return area2 * area2 * std::min({ab, ac, bc}) / (ab * ac * bc);
}
// Above the measure of every triangle (sin^2 of 60 degrees is 0.75).
inline constexpr double kAboveEveryAngle = 1.0;

[[nodiscard]] inline double angle_measure_of_degrees(double degrees) {
  const double s = std::sin(degrees * std::numbers::pi / 180.0);
  return s * s;
}

// The triangles around every vertex as the pairs (q, r) that make (v, q, r) counter-clockwise,
// in no particular order: what smoothing reads for each node, gathered in one sweep over the
// triangles rather than by a walk around each node; of(v) is the star of vertex v. Valid until
// the connectivity changes.
struct StarIndex {
  using Pair = std::array<VertexId, 2>;
  // Three pairs per triangle, tens of megabytes: in huge pages, since with 4 KiB pages the
  // faults of the first fill and the TLB misses of the sweeps that read it cost a tenth of the
  // stage's time on the 1M-triangle benchmark.
  LargeArray<std::uint32_t> offset;  // per vertex, then the end
  LargeArray<Pair> pairs;
  LargeArray<std::uint32_t> cursor;  // scratch of build

  void build(const Triangulation& mesh);
  [[nodiscard]] std::span<const Pair> of(VertexId v) const {
    return {pairs.data() + offset[v], pairs.data() + offset[v + 1]};
  }
};

// The small input angles inside the mesh, below the angle guarantee, and what lies on their
// edges. A triangle there may stay or be made below the guarantee only when such an angle
// forces it: when it touches the angle's apex or has corners on both of its edges (how the
// independent checker, like Triangle's users, reads "forced"). Any other triangle that a move,
// a swap or a clean-up makes must meet the guarantee, so that improvement cannot trade a forced
// triangle for an unforced one of the same angle.
struct ForcedAngles {
  std::unordered_set<std::uint64_t> pairs;  // edge pairs of the angles (both orders in one key)
  std::vector<std::uint8_t> apex;           // per vertex: the apex of such an angle
  std::vector<EdgeId> edge_of_node;         // per boundary node that is no domain vertex
  std::unordered_map<VertexId, std::vector<EdgeId>> edges_of_vertex;  // per domain vertex

  [[nodiscard]] bool empty() const { return pairs.empty(); }
  // Whether a small input angle forces the triangle with these corners.
  [[nodiscard]] bool forces(const std::array<VertexId, 3>& corners) const;
};

// The small angles of `mesh` (after the obsolete triangles are gone, so that a sector between
// two constrained edges holds triangles exactly when it lies inside the domain) whose measure
// is below `guarantee` (a min_angle_measure).
[[nodiscard]] ForcedAngles find_forced_angles(const Triangulation& mesh,
                                              std::span<const ConstraintSegment> segments,
                                              double guarantee);

struct Context {
  Context(Triangulation& m, std::vector<ConstraintSegment>& s, const Domain& d,
          const ImproveOptions& o)
      : mesh(m),
        segments(s),
        domain(d),
        options(o),
        angle_guarantee(angle_measure_of_degrees(o.min_angle_degrees)),
        global_area_bound(o.max_area.value_or(std::numeric_limits<double>::infinity())),
        region_area_bound(o.max_area_by_region) {
    for (double& bound : region_area_bound) bound = std::min(bound, global_area_bound);
  }

  Triangulation& mesh;
  std::vector<ConstraintSegment>& segments;
  const Domain& domain;
  const ImproveOptions& options;
  double angle_guarantee;  // options.min_angle_degrees as a min_angle_measure
  // The area bounds of the options, the global one folded into those by region.
  double global_area_bound;
  std::vector<double> region_area_bound;
  // Per vertex: an endpoint of a constrained edge, on the border of the mesh, or flagged
  // kVertexBoundary. Such vertices are never moved (but by sliding) nor deleted.
  std::vector<std::uint8_t> boundary;
  std::vector<std::uint32_t> degree;  // incident edges
  std::vector<VertexId> removed;      // deleted nodes, whose ids are unused until the end
  // The stage numbers the vertices along a Hilbert curve while it runs (see order_spatially in
  // improve.cpp): old_id[v] is the id vertex v had before, new_id the inverse. The clean-up
  // sweeps and the ties follow the caller's numbering, so that the result does not depend on
  // this renaming.
  std::span<const VertexId> old_id;
  std::span<const VertexId> new_id;
  // For slide_on_curves: per vertex the index of the segment starting and of the one ending
  // there, or an index >= segments.size() when there is none or more than one; and the curves,
  // evaluated on first use. Empty without sliding.
  std::vector<std::uint32_t> segment_from;
  std::vector<std::uint32_t> segment_to;
  std::vector<std::optional<Curve>> curves;
  ForcedAngles forced;
  Ring ring;  // scratch
  // Built by a smoothing sweep and kept for the later ones: every change of the connectivity
  // (flip_counted, the clean-up's removals and insertions) lists the vertices whose triangles
  // changed in `star_changed`, whose stars the next sweeps collect by a walk. After the first
  // pass the clean-up and the swaps touch a few percent of the stars, where a rebuild would
  // read every triangle; a sweep rebuilds only when the walks would be the larger cost
  // (kStarRebuildShare).
  StarIndex stars;
  bool stars_current = false;
  std::vector<std::uint8_t> star_changed;  // per vertex of the index
  std::vector<VertexId> changed_stars;     // the vertices flagged in star_changed
  std::vector<HalfEdge> edge_stack;        // scratch

  [[nodiscard]] bool movable(VertexId v) const {
    return !boundary[v] && !(mesh.vertex_flags(v) & kVertexFixed) &&
           mesh.vertex_triangle(v) != kInvalid;
  }
  // The area bound of the triangles of region label `region` (infinity when there is none).
  [[nodiscard]] double area_bound(int region) const {
    const auto r = static_cast<std::size_t>(region);
    return region >= 0 && r < region_area_bound.size() ? region_area_bound[r] : global_area_bound;
  }
  // Without bounds by region the triangle's label is not read: one cache miss less per node.
  [[nodiscard]] double area_bound_of(TriangleId t) const {
    return region_area_bound.empty() ? global_area_bound : area_bound(mesh.region(t));
  }
  // The id of v in the caller's numbering; a node inserted by the stage keeps its own.
  [[nodiscard]] VertexId input_id(VertexId v) const { return v < old_id.size() ? old_id[v] : v; }
  // The vertex of input id i (see input_id).
  [[nodiscard]] VertexId vertex_of_input_id(VertexId i) const {
    return i < new_id.size() ? new_id[i] : i;
  }
  // Registers a vertex added to the mesh (an interior node).
  void add_vertex_slot();
  // Records that the triangles around v changed (see stars).
  void star_changes(VertexId v) {
    if (!stars_current || star_changed[v]) return;
    star_changed[v] = 1;
    changed_stars.push_back(v);
  }
  const Curve& curve(EdgeId edge);
};

// The sweeps over the triangles read data of each one's corners (coordinates, degrees), and
// the triangles lie in the refinement's order, so those data are anywhere in memory: at each
// triangle a sweep asks for the data of the triangle kPrefetchAhead ids on, so that the loads
// overlap instead of waiting for main memory one after the other. `address` gives the address
// of a vertex's data.
inline constexpr TriangleId kPrefetchAhead = 16;
template <class Address>
void prefetch_corners(const Triangulation& mesh, TriangleId t, Address address) {
  if (t >= mesh.triangle_capacity() || !mesh.is_live(t)) return;
  for (const VertexId v : mesh.vertices(t)) __builtin_prefetch(address(v));
}

// alpha (formula 2) of a triangle known to be counter-clockwise.
[[nodiscard]] inline double alpha_of_ccw(const Point& a, const Point& b, const Point& c) {
  const double abx = b.x - a.x, aby = b.y - a.y;
  const double acx = c.x - a.x, acy = c.y - a.y;
  const double bcx = c.x - b.x, bcy = c.y - b.y;
  const double squares = abx * abx + aby * aby + acx * acx + acy * acy + bcx * bcx + bcy * bcy;
  return 2.0 * std::numbers::sqrt3 * (abx * acy - aby * acx) / squares;
}

[[nodiscard]] inline double area_of(const Point& a, const Point& b, const Point& c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

// True when new triangles whose largest area is `created` may replace triangles whose largest
// area is `replaced` under the area bound `bound` (see ImproveOptions::max_area).
[[nodiscard]] inline bool keeps_area_bound(double bound, double replaced, double created) {
  return created <= std::max(bound, replaced);
}

// True when new triangles whose smallest angle measures `created` may replace triangles whose
// smallest angle measures `replaced` under the guarantee (ImproveOptions::min_angle_degrees as
// a measure; 0 when there is none).
[[nodiscard]] inline bool keeps_angle_guarantee(double guarantee, double replaced, double created) {
  return guarantee <= 0.0 || created >= std::min(guarantee, replaced);
}

// Whether triangles whose smallest angle measures `created` may replace triangles whose
// smallest angle measures `replaced`, where `corners(i)` gives the corners of created triangle i
// of `count` and `measure(i)` its smallest angle: keeps_angle_guarantee, and every created
// triangle below the guarantee forced by a small input angle.
template <typename Corners, typename Measure>
[[nodiscard]] bool keeps_angle_guarantee(const Context& context, double replaced, double created,
                                         std::size_t count, const Corners& corners,
                                         const Measure& measure) {
  const double guarantee = context.angle_guarantee;
  if (!keeps_angle_guarantee(guarantee, replaced, created)) return false;
  if (created >= guarantee) return true;
  for (std::size_t i = 0; i < count; ++i) {
    if (measure(i) < guarantee && !context.forced.forces(corners(i))) return false;
  }
  return true;
}

[[nodiscard]] inline double min_angle_of(const Triangulation& mesh, TriangleId t) {
  const auto v = mesh.vertices(t);
  return min_angle_measure(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
}

[[nodiscard]] inline double area_of_triangle(const Triangulation& mesh, TriangleId t) {
  const auto v = mesh.vertices(t);
  return area_of(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
}

// Whether flipping half-edge h (unconstrained, with a twin) gives two strictly counter-clockwise
// triangles, i.e. whether its quadrilateral is strictly convex.
[[nodiscard]] bool flip_is_valid(const Triangulation& mesh, HalfEdge h);
// Whether the flip of h keeps the angle guarantee and the area bound.
[[nodiscard]] bool flip_keeps_bounds(const Context& context, HalfEdge h);
// Flips h and updates the degrees of the four vertices involved.
void flip_counted(Context& context, HalfEdge h);

// The methods of one pass; each returns the number of operations it made.
std::size_t remove_sparse_nodes(Context& context);
std::size_t split_dense_nodes(Context& context);
std::size_t balance_degrees(Context& context);
std::size_t smooth_nodes(Context& context, SmoothingMethod method);
std::size_t swap_edges(Context& context);

}  // namespace planemesh::improve
