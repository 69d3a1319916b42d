// The driver of the improvement stage: state set-up, the passes, the reports, and the compaction
// of vertex ids at the end; plus the helpers the methods share.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "improve/improve_internal.hpp"
#include "planemesh/delaunay.hpp"
#include "planemesh/error.hpp"

namespace planemesh {

namespace improve {

namespace {

// A ring has at most as many triangles as the mesh: a walk that goes on longer circles without
// returning to its start, which only broken twin links make.
[[noreturn]] void ring_does_not_close(const Triangulation& mesh, VertexId v) {
  const Point& p = mesh.point(v);
  throw Error(ErrorCode::kInternal, "the triangles around vertex " + std::to_string(v) + " at (" +
                                        std::to_string(p.x) + ", " + std::to_string(p.y) +
                                        ") do not close into a ring: their neighbour links are "
                                        "inconsistent");
}

}  // namespace

void collect_ring(const Triangulation& mesh, VertexId v, Ring& ring) {
  ring.vertices.clear();
  ring.triangles.clear();
  const std::size_t bound = mesh.live_triangle_count();
  const TriangleId start = mesh.vertex_triangle(v);
  // Counter-clockwise from the start: for an interior vertex this closes the ring at once. The
  // next triangle counter-clockwise lies across edge next(i), which runs from vertices[i + 1] to v.
  TriangleId t = start;
  for (;;) {
    const int i = mesh.index_of(t, v);
    if (i < 0 || ring.triangles.size() >= bound) ring_does_not_close(mesh, v);
    ring.vertices.push_back(mesh.vertex(t, next_index(i)));
    ring.triangles.push_back(t);
    const HalfEdge across = mesh.twin(half_edge(t, next_index(i)));
    if (across == kInvalid) break;
    t = triangle_of(across);
    if (t == start) {
      ring.closed = true;
      return;
    }
  }
  // An open ring: restart from its clockwise end, across edges prev(i) (from v to vertices[i]).
  ring.closed = false;
  ring.vertices.clear();
  ring.triangles.clear();
  t = start;
  for (std::size_t steps = 0;; ++steps) {
    const int i = mesh.index_of(t, v);
    if (i < 0 || steps >= bound) ring_does_not_close(mesh, v);
    const HalfEdge across = mesh.twin(half_edge(t, prev_index(i)));
    if (across == kInvalid) break;
    t = triangle_of(across);
  }
  for (;;) {
    const int i = mesh.index_of(t, v);
    if (i < 0 || ring.triangles.size() >= bound) ring_does_not_close(mesh, v);
    ring.vertices.push_back(mesh.vertex(t, next_index(i)));
    ring.triangles.push_back(t);
    const HalfEdge across = mesh.twin(half_edge(t, next_index(i)));
    if (across == kInvalid) {
      ring.vertices.push_back(mesh.vertex(t, prev_index(i)));
      return;
    }
    t = triangle_of(across);
  }
}

void Context::add_vertex_slot() {
  boundary.push_back(0);
  degree.push_back(0);
  if (options.slide_on_curves) {
    segment_from.push_back(kInvalid);
    segment_to.push_back(kInvalid);
  }
  const auto v = static_cast<VertexId>(mesh.vertex_count() - 1);
  // The star index has no entry for the new node: a walk collects its star.
  if (stars_current) {
    star_changed.push_back(0);
    star_changes(v);
  }
}

const Curve& Context::curve(EdgeId edge) {
  if (!curves[edge]) curves[edge] = domain.curve(edge);
  return *curves[edge];
}

bool flip_is_valid(const Triangulation& mesh, HalfEdge h) {
  const VertexId a = mesh.apex(h);
  const VertexId b = mesh.origin(h);
  const VertexId c = mesh.destination(h);
  const VertexId d = mesh.apex(mesh.twin(h));
  return mesh.orient(a, b, d) == Sign::kPositive && mesh.orient(d, c, a) == Sign::kPositive;
}

bool flip_keeps_bounds(const Context& context, HalfEdge h) {
  const Triangulation& mesh = context.mesh;
  const double guarantee = context.angle_guarantee;
  const double bound = context.area_bound_of(triangle_of(h));
  if (guarantee <= 0.0 && bound == std::numeric_limits<double>::infinity()) return true;
  const HalfEdge g = mesh.twin(h);
  const Point& a = mesh.point(mesh.apex(h));
  const Point& b = mesh.point(mesh.origin(h));
  const Point& c = mesh.point(mesh.destination(h));
  const Point& d = mesh.point(mesh.apex(g));
  const double replaced_angle = std::min(min_angle_measure(b, c, a), min_angle_measure(c, b, d));
  const std::array<double, 2> created{min_angle_measure(a, b, d), min_angle_measure(d, c, a)};
  const double replaced_area = std::max(area_of(b, c, a), area_of(c, b, d));
  const double created_area = std::max(area_of(a, b, d), area_of(d, c, a));
  const std::array<std::array<VertexId, 3>, 2> corners{
      {{mesh.apex(h), mesh.origin(h), mesh.apex(g)},
       {mesh.apex(g), mesh.destination(h), mesh.apex(h)}}};
  return keeps_angle_guarantee(
             context, replaced_angle, std::min(created[0], created[1]), 2,
             [&](std::size_t i) { return corners[i]; },
             [&](std::size_t i) { return created[i]; }) &&
         keeps_area_bound(bound, replaced_area, created_area);
}

void flip_counted(Context& context, HalfEdge h) {
  Triangulation& mesh = context.mesh;
  const VertexId a = mesh.apex(h);
  const VertexId b = mesh.origin(h);
  const VertexId c = mesh.destination(h);
  const VertexId d = mesh.apex(mesh.twin(h));
  mesh.flip(h);
  for (const VertexId v : {a, b, c, d}) context.star_changes(v);
  ++context.degree[a];
  ++context.degree[d];
  --context.degree[b];
  --context.degree[c];
}

}  // namespace improve

namespace {

using Clock = std::chrono::steady_clock;
using improve::Context;

void check_options(const ImproveOptions& options) {
  auto fail = [](const char* name, double value, const char* rule) {
    std::ostringstream text;
    text << "improvement option " << name << " = " << value << ": " << rule;
    throw Error(ErrorCode::kInvalidInput, text.str());
  };
  if (options.passes < 0) fail("passes", options.passes, "must not be negative");
  if (options.max_passes_until_stable < 1) {
    fail("max_passes_until_stable", options.max_passes_until_stable, "must be at least 1");
  }
  if (!std::isfinite(options.min_gain) || options.min_gain < 0.0) {
    fail("min_gain", options.min_gain, "must be a finite number >= 0");
  }
  if (!(options.optimise_below > 0.0 && options.optimise_below <= 1.0)) {
    fail("optimise_below", options.optimise_below, "must lie in (0, 1]");
  }
  if (options.max_area && !(*options.max_area > 0.0 && std::isfinite(*options.max_area))) {
    fail("max_area", *options.max_area, "must be a finite number > 0");
  }
  for (const double bound : options.max_area_by_region) {
    if (!(bound > 0.0)) fail("max_area_by_region", bound, "must hold numbers > 0 (or infinity)");
  }
  if (!(options.min_angle_degrees >= 0.0 && options.min_angle_degrees < 60.0)) {
    fail("min_angle_degrees", options.min_angle_degrees, "must lie in [0, 60)");
  }
}

// Every per-vertex array of the stage is indexed by the triangles' and segments' vertex ids, and
// the sweeps follow the twins: a reference out of range is refused before any of them is built.
void check_references(const BoundaryTriangulation& boundary) {
  const Triangulation& mesh = boundary.mesh;
  const std::size_t vertices = mesh.vertex_count();
  const std::size_t half_edges = 3 * mesh.triangle_capacity();
  const auto fail = [vertices](const std::string& what, VertexId v) {
    throw Error(ErrorCode::kInvalidInput, "improvement: " + what + " refers to vertex " +
                                              std::to_string(v) + ", but the mesh has " +
                                              std::to_string(vertices) + " vertices");
  };
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const VertexId v = mesh.vertex(t, k);
      if (v >= vertices) fail("triangle " + std::to_string(t), v);
      const HalfEdge h = half_edge(t, k);
      const HalfEdge g = mesh.twin(h);
      if (g != kInvalid &&
          (g >= half_edges || !mesh.is_live(triangle_of(g)) || mesh.twin(g) != h)) {
        throw Error(ErrorCode::kInvalidInput, "improvement: side " + std::to_string(k) +
                                                  " of triangle " + std::to_string(t) +
                                                  " has a neighbour that does not have it back");
      }
    }
  }
  for (std::size_t i = 0; i < boundary.segments.size(); ++i) {
    const ConstraintSegment& s = boundary.segments[i];
    if (s.a >= vertices || s.b >= vertices)
      fail("segment " + std::to_string(i), std::max(s.a, s.b));
  }
}

// The boundary marks and the degrees in one sweep over the edges.
void mark_boundary_and_count_degrees(Context& context) {
  const Triangulation& mesh = context.mesh;
  context.boundary.assign(mesh.vertex_count(), 0);
  context.degree.assign(mesh.vertex_count(), 0);
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      const HalfEdge g = mesh.twin(h);
      const bool border = g == kInvalid || mesh.is_constrained(h);
      if (border) {
        context.boundary[mesh.origin(h)] = 1;
        context.boundary[mesh.destination(h)] = 1;
      }
      if (g != kInvalid && g < h) continue;
      ++context.degree[mesh.origin(h)];
      ++context.degree[mesh.destination(h)];
    }
  }
  for (VertexId v = 0; v < mesh.vertex_count(); ++v) {
    if (mesh.vertex_flags(v) & kVertexBoundary) context.boundary[v] = 1;
  }
}

// The vertex references of `boundary` beside its mesh, after mesh.renumber_vertices(new_id).
void rename_vertices(BoundaryTriangulation& boundary, std::span<const VertexId> new_id) {
  for (ConstraintSegment& s : boundary.segments) {
    s.a = new_id[s.a];
    s.b = new_id[s.b];
  }
  for (DuplicatePoint& d : boundary.merged) {
    d.vertex = new_id[d.vertex];
    d.kept = new_id[d.kept];
  }
}

// Gives the vertices the ids of their order along a Hilbert curve over their positions: fills
// old_id (the old id of each vertex) and new_id (the inverse). Smoothing sweeps the nodes in id
// order and reads all the neighbours of each node: in this order they lie close to it in
// memory, mostly in cache, where in the refinement's insertion order nearly every neighbour's
// coordinates came from main memory. The nodes the clean-up inserts follow in the order of
// their insertion.
void order_spatially(BoundaryTriangulation& boundary, std::vector<VertexId>& old_id,
                     std::vector<VertexId>& new_id) {
  old_id = insertion_order(boundary.mesh.points(), InsertionOrder::kHilbert, 0);
  new_id.resize(old_id.size());
  for (std::size_t i = 0; i < old_id.size(); ++i) new_id[old_id[i]] = static_cast<VertexId>(i);
  boundary.mesh.renumber_vertices(new_id);
  rename_vertices(boundary, new_id);
}

void index_segments(Context& context) {
  if (!context.options.slide_on_curves) return;
  // A second segment at the same end makes the node a junction, which never slides.
  constexpr std::uint32_t kJunction = kInvalid - 1;
  const std::size_t n = context.mesh.vertex_count();
  context.segment_from.assign(n, kInvalid);
  context.segment_to.assign(n, kInvalid);
  const std::size_t edges = context.domain.edges.size();
  for (std::uint32_t i = 0; i < context.segments.size(); ++i) {
    const ConstraintSegment& s = context.segments[i];
    if (s.edge >= edges) {
      std::ostringstream text;
      text << "segment " << s.a << "-" << s.b << " lies on edge " << s.edge
           << ", but the domain has " << edges << " edges: it cannot slide on its curve";
      throw Error(ErrorCode::kInvalidInput, text.str());
    }
    auto& from = context.segment_from[s.a];
    from = from == kInvalid ? i : kJunction;
    auto& to = context.segment_to[s.b];
    to = to == kInvalid ? i : kJunction;
  }
  context.curves.assign(edges, std::nullopt);
}

PassReport measure(const Context& context) {
  const Triangulation& mesh = context.mesh;
  PassReport report;
  report.min_alpha = 1.0;
  double min_measure = improve::kAboveEveryAngle;
  double sum = 0.0;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    improve::prefetch_corners(mesh, t + improve::kPrefetchAhead,
                              [&](VertexId u) { return &mesh.point(u); });
    if (!mesh.is_live(t)) continue;
    const auto v = mesh.vertices(t);
    const Point& a = mesh.point(v[0]);
    const Point& b = mesh.point(v[1]);
    const Point& c = mesh.point(v[2]);
    const double alpha = improve::alpha_of_ccw(a, b, c);
    sum += alpha;
    report.min_alpha = std::min(report.min_alpha, alpha);
    min_measure = std::min(min_measure, improve::min_angle_measure(a, b, c));
    ++report.triangles;
  }
  if (report.triangles == 0) {
    report.min_alpha = 0.0;
  } else {
    report.mean_alpha = sum / static_cast<double>(report.triangles);
    report.min_angle = std::asin(std::sqrt(min_measure)) * 180.0 / std::numbers::pi;
  }
  for (VertexId v = 0; v < mesh.vertex_count(); ++v) {
    if (mesh.vertex_triangle(v) == kInvalid) continue;
    ++report.vertices;
    if (context.boundary[v]) continue;
    const std::uint32_t d = context.degree[v];
    ++report.degree_histogram[std::min<std::size_t>(d, report.degree_histogram.size() - 1)];
    if (d <= 4) ++report.low_degree;
    if (d >= 8) ++report.high_degree;
  }
  return report;
}

int sweeps_per_pass(const ImproveOptions& options) {
  return (options.cleanup ? 3 : 0) + (options.smooth ? 1 : 0) + (options.swap ? 1 : 0) +
         (options.smooth && options.swap ? 1 : 0);
}

// Where the passes are, for progress reports and the time limit: a sweep is O(n), so checking
// between sweeps costs nothing and overshoots the limit by one sweep at most.
struct PassProgress {
  StageMonitor* monitor = nullptr;
  int pass = 0;  // from 1
  int passes = 0;
  std::size_t sweeps_done = 0;

  void sweep_done(const Context& context) {
    ++sweeps_done;
    if (!monitor) return;
    const std::size_t per_pass = static_cast<std::size_t>(sweeps_per_pass(context.options));
    monitor->checkpoint({.stage = "improvement",
                         .done = sweeps_done,
                         .total = per_pass * static_cast<std::size_t>(passes),
                         .unit = "sweeps",
                         .nodes = context.mesh.vertex_count() - context.removed.size(),
                         .pass = pass,
                         .passes = passes});
  }
};

PassReport run_pass(Context& context, SmoothingMethod smoothing, PassProgress& progress) {
  const ImproveOptions& options = context.options;
  const auto start = Clock::now();
  std::size_t removed = 0, inserted = 0, balanced = 0, moved = 0, swapped = 0;
  if (options.cleanup) {
    removed = improve::remove_sparse_nodes(context);
    progress.sweep_done(context);
    inserted = improve::split_dense_nodes(context);
    progress.sweep_done(context);
    balanced = improve::balance_degrees(context);
    progress.sweep_done(context);
  }
  if (options.smooth) {
    moved += improve::smooth_nodes(context, smoothing);
    progress.sweep_done(context);
  }
  if (options.swap) {
    swapped = improve::swap_edges(context);
    progress.sweep_done(context);
  }
  if (options.smooth && options.swap) {
    moved += improve::smooth_nodes(context, smoothing);
    progress.sweep_done(context);
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  PassReport report = measure(context);
  report.moved = moved;
  report.swapped = swapped;
  report.balanced = balanced;
  report.removed_nodes = removed;
  report.inserted_nodes = inserted;
  report.seconds = seconds;
  return report;
}

// Gives the vertices back their ids from before order_spatially and the deleted nodes' ids to
// nobody: the kept vertices keep their order and close ranks, the inserted ones follow.
void restore_ids(Context& context, BoundaryTriangulation& boundary) {
  Triangulation& mesh = context.mesh;
  const std::size_t count = mesh.vertex_count();
  std::vector<std::uint8_t> gone(count, 0);
  for (const VertexId v : context.removed) gone[v] = 1;
  std::vector<VertexId> final_id(count);
  VertexId next_kept = 0;
  auto next_gone = static_cast<VertexId>(count - context.removed.size());
  const VertexId kept = next_gone;
  for (VertexId i = 0; i < count; ++i) {
    const VertexId v = context.vertex_of_input_id(i);
    final_id[v] = gone[v] ? next_gone++ : next_kept++;
  }
  mesh.renumber_vertices(final_id);
  mesh.truncate_vertices(kept);
  rename_vertices(boundary, final_id);
}

}  // namespace

ImproveStats improve_mesh(BoundaryTriangulation& boundary, const Domain& domain,
                          const ImproveOptions& options, StageMonitor* monitor) {
  check_options(options);
  check_references(boundary);
  const auto start = Clock::now();
  std::vector<VertexId> old_id;
  std::vector<VertexId> new_id;
  order_spatially(boundary, old_id, new_id);
  Context context{boundary.mesh, boundary.segments, domain, options};
  context.old_id = old_id;
  context.new_id = new_id;
  ImproveStats stats;
  try {
    mark_boundary_and_count_degrees(context);
    index_segments(context);
    context.forced =
        improve::find_forced_angles(context.mesh, context.segments, context.angle_guarantee);

    stats.initial = measure(context);
    const int limit = options.until_stable ? options.max_passes_until_stable : options.passes;
    double previous_mean = stats.initial.mean_alpha;
    bool closing = false;
    PassProgress progress{monitor, 0, limit};
    for (int pass = 0; pass < limit; ++pass) {
      const bool last = closing || pass + 1 == limit;
      progress.pass = pass + 1;
      const PassReport& report = stats.passes.emplace_back(
          run_pass(context, last ? options.final_smoothing : options.smoothing, progress));
      if (monitor) monitor->check_nodes(report.vertices, "improvement");
      if (closing) break;
      if (options.until_stable) {
        const bool changed = report.moved + report.swapped + report.balanced +
                                 report.removed_nodes + report.inserted_nodes >
                             0;
        if (!changed || report.mean_alpha - previous_mean < options.min_gain) {
          // Stable under the ordinary smoothing: one closing pass with the final one, if it is
          // another method.
          if (options.final_smoothing == options.smoothing) break;
          closing = true;
        }
      }
      previous_mean = report.mean_alpha;
    }
  } catch (...) {
    // A bad segment or the time limit stops the stage with a valid mesh: its ids go back too.
    restore_ids(context, boundary);
    throw;
  }
  restore_ids(context, boundary);
  stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return stats;
}

}  // namespace planemesh
