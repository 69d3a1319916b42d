#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <span>
#include <sstream>

#include <sys/resource.h>

#include "pipeline/local_frame.hpp"
#include "planemesh/delaunay.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/regions.hpp"
#include "planemesh/repair.hpp"

namespace planemesh {

namespace {

using Clock = std::chrono::steady_clock;

struct Stopwatch {
  Clock::time_point wall = Clock::now();
  std::clock_t cpu = std::clock();
};

std::size_t peak_resident_bytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // kilobytes on Linux
}

StageReport stage_report(const Stopwatch& since, std::string stage, std::size_t vertices,
                         std::size_t triangles) {
  return {std::move(stage),
          std::chrono::duration<double>(Clock::now() - since.wall).count(),
          vertices,
          triangles,
          static_cast<double>(std::clock() - since.cpu) / static_cast<double>(CLOCKS_PER_SEC),
          peak_resident_bytes()};
}

void append(Diagnostics& to, const Diagnostics& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// Segments and point markers of the output: each constrained edge with its domain edge's marker,
// each vertex with the marker of a segment through it (0 inside).
void add_segments(Mesh& mesh, const BoundaryTriangulation& boundary, const Domain& domain) {
  mesh.segments.reserve(boundary.segments.size());
  mesh.point_markers.assign(mesh.points.size(), 0);
  for (const ConstraintSegment& s : boundary.segments) {
    const int marker = domain.edges[s.edge].marker.value_or(1);
    mesh.segments.push_back({s.a, s.b, marker, s.edge, s.s_a, s.s_b});
    for (const VertexId v : {s.a, s.b}) {
      if (mesh.point_markers[v] == 0) mesh.point_markers[v] = marker;
    }
  }
}

// Gives the mesh the input's vertex numbering: input vertex v is output vertex v (a merged
// duplicate shares its kept vertex's position but is in no triangle), and the nodes the stages
// added follow all input vertices.
void restore_input_numbering(Mesh& mesh, const RepairResult& repaired, std::size_t input_vertices) {
  const std::size_t domain_vertices = repaired.domain.vertices.size();
  std::vector<VertexId> output_of(mesh.points.size());
  for (std::size_t m = domain_vertices; m < mesh.points.size(); ++m) {
    output_of[m] = static_cast<VertexId>(input_vertices + (m - domain_vertices));
  }
  for (VertexId v = static_cast<VertexId>(input_vertices); v-- > 0;)
    output_of[repaired.vertex_of[v]] = v;
  std::vector<Point> points(input_vertices + (mesh.points.size() - domain_vertices));
  std::vector<int> markers(points.size(), 0);
  for (std::size_t v = 0; v < input_vertices; ++v) {
    points[v] = mesh.points[repaired.vertex_of[v]];
    markers[v] = mesh.point_markers[repaired.vertex_of[v]];
  }
  for (std::size_t m = domain_vertices; m < mesh.points.size(); ++m) {
    points[output_of[m]] = mesh.points[m];
    markers[output_of[m]] = mesh.point_markers[m];
  }
  for (auto& t : mesh.triangles) {
    for (VertexId& v : t) v = output_of[v];
  }
  for (auto& s : mesh.segments) {
    s.a = output_of[s.a];
    s.b = output_of[s.b];
  }
  mesh.points = std::move(points);
  mesh.point_markers = std::move(markers);
}

// RenumberMethod::kNone keeps the input vertices' numbers, but the insertion order of the added
// nodes scatters neighbours over the whole id range: they take their ids, after the input
// vertices, along a Hilbert curve over their positions instead, so that nodes of one element
// lie close in memory. A breadth-first order would also make the band small, but it cost as
// much as the bfs renumbering, which is what the user declined.
void order_added_nodes(Mesh& mesh, std::size_t input_vertices) {
  const std::span<const Point> added(mesh.points.data() + input_vertices,
                                     mesh.points.size() - input_vertices);
  const std::vector<VertexId> along = insertion_order(added, InsertionOrder::kHilbert, 0);
  std::vector<VertexId> new_id(mesh.points.size());
  for (std::size_t v = 0; v < input_vertices; ++v) new_id[v] = static_cast<VertexId>(v);
  for (std::size_t i = 0; i < along.size(); ++i) {
    new_id[input_vertices + along[i]] = static_cast<VertexId>(input_vertices + i);
  }
  apply_renumbering(mesh, new_id);
}

// The refinement's area bounds, which the improvement keeps: the global one, and per face id
// (the triangles' region labels) the bound of its sub-domain.
void improve_area_bounds(ImproveOptions& improve, const RefineOptions& refine, const Domain& domain,
                         const Subdivision& faces) {
  if (refine.max_area) {
    improve.max_area =
        improve.max_area ? std::min(*improve.max_area, *refine.max_area) : *refine.max_area;
  }
  if (!refine.region_max_area) return;
  std::vector<double> bounds = region_area_bounds(domain, faces);
  if (std::any_of(bounds.begin(), bounds.end(), [](double b) { return std::isfinite(b); }))
    improve.max_area_by_region = std::move(bounds);
}

// Regional attributes per sub-domain, as Triangle writes them into .ele files (0 for a face
// without one); none at all when the domain gives no attribute.
std::vector<double> region_attributes(const Domain& domain, const Subdivision& faces) {
  bool any = false;
  for (const Region& r : domain.regions) any |= r.attribute.has_value();
  if (!any) return {};
  std::vector<double> values(faces.faces.size(), 0.0);
  for (const Face& f : faces.faces) {
    if (f.region) values[f.id] = domain.regions[*f.region].attribute.value_or(0.0);
  }
  return values;
}

// What the user must know about triangles the refinement could not mend.
void report_refinement(const RefineStats& stats, const RefineOptions& options,
                       Diagnostics& diagnostics) {
  auto warn = [&](const std::string& text) {
    diagnostics.push_back({Diagnostic::Level::kWarning, text});
  };
  if (stats.node_limit_reached) {
    warn("refinement stopped at the limit of " +
         std::to_string(options.max_inner_nodes.value_or(RefineOptions::kDefaultMaxInnerNodes)) +
         " inner nodes; " + std::to_string(stats.left_by_limit) +
         " triangles still fail the quality bound");
  }
  if (stats.left_small_angle > 0) {
    warn(std::to_string(stats.left_small_angle) +
         " triangles keep an angle below the bound because a smaller input angle forces it");
  }
  if (stats.left_cancelled > 0) {
    warn(std::to_string(stats.left_cancelled) +
         " triangles fail the quality bound: their new node would lie outside the domain or "
         "behind a boundary edge");
  }
}

// The faces of the domain in the frame, or nothing when the frame cannot be used. An exact map
// keeps every predicate's decision, and so the faces; a rounded one can move a vertex onto or
// across an edge that passes within an ulp of it, so the local domain must then be valid in its
// own right, with the same faces.
std::optional<Subdivision> faces_in_frame(const Domain& domain, const Domain& local_domain,
                                          const Subdivision& faces,
                                          const detail::LocalFrame& frame) {
  std::optional<Subdivision> local;
  if (detail::exact_in_frame(domain, frame)) {
    local = faces;
    for (Face& f : local->faces) f.area = frame.area_to_local(f.area);
    return local;
  }
  DomainReport report = validate(local_domain);
  if (report.ok() && detail::same_faces(*report.subdivision, faces))
    local = std::move(report.subdivision);
  return local;
}

// A run in the local frame whose outcome cannot stand in the input's coordinates: the stages
// run again in those.
struct FrameFallback {};

// What one run of the stages meshes: the repaired domain in the input's coordinates, and the
// domain, faces and options the stages see (the same, or all three in the local frame).
struct StageInput {
  const RepairResult& repaired;
  const Domain& domain;
  const Subdivision& faces;
  const MeshOptions& options;
  const detail::LocalFrame* frame = nullptr;  // none: the input's coordinates
};

// Runs every stage after validation into `result`, which holds the domain stage. Stages already
// shown to the observer by an earlier run (`reported`) are not shown again.
MeshResult run_stages(MeshResult result, const StageInput& in, std::size_t input_vertices,
                      const MeshOptions& options, Clock::time_point started,
                      std::vector<bool>& reported) {
  const Domain& domain = in.domain;
  const MeshOptions& local = in.options;
  StageMonitor monitor(options.observer.on_progress, options.limits, started);
  const Discretization* nodes_so_far = nullptr;
  const BoundaryTriangulation* triangulation_so_far = nullptr;
  // Records the stage and shows the observer what exists now, in the input's coordinates.
  const auto stage_done = [&](StageId id, const Stopwatch& since, std::string name,
                              std::size_t vertices, std::size_t triangles,
                              const Mesh* mesh = nullptr) {
    result.stages.push_back(stage_report(since, std::move(name), vertices, triangles));
    const auto index = static_cast<std::size_t>(id);
    if (!options.observer.on_stage_end || reported[index]) return;
    reported[index] = true;
    std::optional<Discretization> nodes;
    std::optional<BoundaryTriangulation> triangulation;
    if (in.frame && nodes_so_far) nodes = detail::to_input(*nodes_so_far, *in.frame);
    if (in.frame && triangulation_so_far)
      triangulation = detail::to_input(*triangulation_so_far, *in.frame);
    options.observer.on_stage_end({id, result.stages.back(), in.repaired.domain, result.faces,
                                   nodes ? &*nodes : nodes_so_far,
                                   triangulation ? &*triangulation : triangulation_so_far, mesh});
  };

  monitor.check_time_before("boundary discretisation");
  Stopwatch start;
  const Discretization boundary_nodes = discretize(domain, in.faces, local.discretize);
  // The discretisation's warnings speak of lengths, which must be the input's.
  const auto warning = [](const Diagnostic& d) { return d.level == Diagnostic::Level::kWarning; };
  if (in.frame &&
      std::any_of(boundary_nodes.diagnostics.begin(), boundary_nodes.diagnostics.end(), warning))
    throw FrameFallback{};
  append(result.diagnostics, boundary_nodes.diagnostics);
  monitor.check_nodes(boundary_nodes.nodes.size(), "boundary discretisation");
  nodes_so_far = &boundary_nodes;
  stage_done(StageId::kBoundaryNodes, start, "boundary nodes", boundary_nodes.nodes.size(), 0);

  monitor.check_time_before("Delaunay triangulation");
  start = Stopwatch{};
  BoundaryTriangulation boundary =
      triangulate_boundary_nodes(boundary_nodes, local.boundary.delaunay);
  // Merged nodes are reported with their coordinates.
  if (in.frame && !boundary.merged.empty()) throw FrameFallback{};
  append(result.diagnostics, boundary.diagnostics);
  triangulation_so_far = &boundary;
  const auto mesh_stage_done = [&](StageId id, const Stopwatch& since, std::string name) {
    stage_done(id, since, std::move(name), boundary.mesh.vertex_count(),
               boundary.mesh.live_triangle_count());
  };
  mesh_stage_done(StageId::kDelaunay, start, "delaunay triangulation");

  monitor.check_time_before("boundary recovery");
  start = Stopwatch{};
  recover_boundary(boundary, domain, local.boundary.recovery, &monitor);
  monitor.check_nodes(boundary.mesh.vertex_count() - 4, "boundary recovery");
  mesh_stage_done(StageId::kRecovery, start, "boundary recovery");

  if (local.refine.mode != RefineMode::kNone) {
    monitor.check_time_before("refinement");
    start = Stopwatch{};
    RefineOptions refine_options = local.refine;
    refine_options.retriangulation = local.boundary.delaunay.retriangulation;
    result.refinement = refine(boundary, domain, in.faces, refine_options, &monitor);
    report_refinement(result.refinement, refine_options, result.diagnostics);
    mesh_stage_done(StageId::kRefinement, start, "refinement");
  }

  monitor.check_time_before("removal of obsolete triangles");
  start = Stopwatch{};
  (void)remove_obsolete_triangles(boundary, in.faces);
  mesh_stage_done(StageId::kObsoleteRemoved, start, "obsolete triangles removed");

  if (local.refine.mode != RefineMode::kNone &&
      (local.improve.until_stable || local.improve.passes > 0)) {
    monitor.check_time_before("improvement");
    start = Stopwatch{};
    ImproveOptions improve_options = local.improve;
    if (local.refine.mode == RefineMode::kGuaranteed) {
      improve_options.min_angle_degrees =
          std::max(improve_options.min_angle_degrees, local.refine.min_angle_degrees);
      improve_area_bounds(improve_options, local.refine, domain, in.faces);
    }
    result.improvement = improve_mesh(boundary, domain, improve_options, &monitor);
    mesh_stage_done(StageId::kImprovement, start, "improvement");
  }
  triangulation_so_far = nullptr;

  monitor.check_time_before("renumbering");
  result.mesh = to_mesh(boundary.mesh);
  add_segments(result.mesh, boundary, domain);
  restore_input_numbering(result.mesh, in.repaired, input_vertices);
  result.mesh.region_attributes = region_attributes(domain, in.faces);

  start = Stopwatch{};
  if (local.renumber == RenumberMethod::kNone) order_added_nodes(result.mesh, input_vertices);
  result.renumbering = renumber(result.mesh, local.renumber);
  if (in.frame) {
    detail::move_to_input(result.mesh, *in.frame, domain, in.repaired.domain);
    // Rounding onto the input's doubles can flatten or turn over a small triangle.
    if (!detail::all_counter_clockwise(result.mesh)) throw FrameFallback{};
  }
  stage_done(StageId::kRenumbering, start, "renumbering", result.mesh.vertex_count(),
             result.mesh.triangle_count(), &result.mesh);

  if (local.order == 2) {
    monitor.check_time_before("curvilinear elements");
    start = Stopwatch{};
    CurvilinearResult curvilinear =
        make_quadratic(result.mesh, in.repaired.domain, options.curvilinear);
    append(result.diagnostics, curvilinear.diagnostics);
    result.curvilinear = curvilinear.stats;
    stage_done(StageId::kCurvilinear, start, "curvilinear elements", result.mesh.vertex_count(),
               result.mesh.triangle_count(), &result.mesh);
  }
  return result;
}

}  // namespace

MeshResult generate(const Domain& input, const MeshOptions& options) {
  if (options.order != 1 && options.order != 2) {
    throw Error(ErrorCode::kInvalidInput,
                "the element order must be 1 or 2, not " + std::to_string(options.order));
  }
  MeshResult result;
  const Stopwatch start;
  detail::check_resolution(input);
  const Domain enclosed = options.convex_hull ? enclose_in_convex_hull(input) : Domain{};
  const Domain& source = options.convex_hull ? enclosed : input;
  RepairResult repaired;
  DomainReport report;
  // Far beyond unit size the repair's and validation's own arithmetic (grids, areas) leaves the
  // double range: a domain that needs no repair and breaks no rule is checked scaled by a power
  // of two, which every predicate decides alike. Anything to report is reported in the input's
  // coordinates.
  bool checked = false;
  if (const int exponent = detail::extreme_exponent(source); exponent != 0) {
    if (const std::optional<Domain> scaled = detail::scaled_exactly(source, -exponent)) {
      RepairResult scaled_repair = repair_domain(*scaled);
      DomainReport scaled_report = validate(scaled_repair.domain);
      std::optional<Domain> back;
      if (scaled_repair.diagnostics.empty() && scaled_report.violations.empty())
        back = detail::scaled_exactly(scaled_repair.domain, exponent);
      if (back) {
        repaired = std::move(scaled_repair);
        repaired.domain = std::move(*back);
        report = std::move(scaled_report);
        for (Face& f : report.subdivision->faces) f.area = std::ldexp(f.area, 2 * exponent);
        checked = true;
      }
    }
  }
  if (!checked) {
    repaired = repair_domain(source);
    report = validate(repaired.domain);
  }
  append(result.diagnostics, repaired.diagnostics);
  const Domain& domain = repaired.domain;
  throw_if_invalid(report);
  for (const Violation& v : report.violations) {
    if (v.severity == Severity::kWarning)
      result.diagnostics.push_back({Diagnostic::Level::kWarning, v.message});
  }
  result.faces = *report.subdivision;
  if (result.faces.subdomains().empty()) {
    // Name the edges, as every domain message does: a sliver whose vertices rounded onto each
    // other leaves a repaired domain of open linework, and the warnings say what was merged.
    std::string edges = domain.edges.size() == 1 ? "edge 0" : "edges ";
    constexpr std::size_t kListed = 20;
    for (std::size_t e = 0; e < domain.edges.size() && e < kListed && domain.edges.size() > 1;
         ++e) {
      if (e > 0) edges += e + 1 == domain.edges.size() ? " and " : ", ";
      edges += std::to_string(e);
    }
    if (domain.edges.size() > kListed)
      edges += " and " + std::to_string(domain.edges.size() - kListed) + " more";
    if (domain.edges.empty()) edges = "no edge";
    throw Error(ErrorCode::kInvalidDomain,
                "nothing to mesh: no face of the domain is filled (" + edges +
                    (repaired.diagnostics.empty() ? "" : " after repair") +
                    " bound no region); to mesh the convex hull of open linework, set "
                    "MeshOptions::convex_hull (the CLI's --convex-hull, Triangle's -c)");
  }
  // Triangle ignores hole and region points outside every region, and real files rely on it.
  for (const std::size_t seed : result.faces.faces[kUnboundedFace].seeds) {
    const Region& region = domain.regions[seed];
    std::ostringstream text;
    text.precision(17);
    if (const std::size_t line = domain.source.region_line(seed); line != 0)
      text << (domain.source.file.empty() ? "line " : domain.source.file + ":") << line << ": ";
    text << (region.hole ? "hole" : "region") << " point " << seed << " at (" << region.seed.x
         << ", " << region.seed.y << ") lies outside every region: ignored";
    result.diagnostics.push_back({Diagnostic::Level::kWarning, text.str()});
  }
  const std::optional<detail::LocalFrame> frame = detail::frame_of(domain);
  std::optional<Domain> local_domain;
  std::optional<Subdivision> local_faces;
  if (frame) {
    local_domain = detail::to_local(domain, *frame);
    local_faces = faces_in_frame(domain, *local_domain, result.faces, *frame);
  }
  result.stages.push_back(stage_report(start, "domain", domain.vertices.size(), 0));
  std::vector<bool> reported(static_cast<std::size_t>(StageId::kCurvilinear) + 1, false);
  if (options.observer.on_stage_end) {
    reported[static_cast<std::size_t>(StageId::kDomain)] = true;
    options.observer.on_stage_end(
        {StageId::kDomain, result.stages.back(), domain, result.faces, nullptr, nullptr, nullptr});
  }

  const std::size_t input_vertices = input.vertices.size();
  if (local_faces) {
    const MeshOptions local_options = detail::to_local(options, *frame);
    try {
      return run_stages(result, {repaired, *local_domain, *local_faces, local_options, &*frame},
                        input_vertices, options, start.wall, reported);
    } catch (const FrameFallback&) {
    } catch (const Error& e) {
      // Other errors come again from the run in the input's coordinates, which names them in
      // those; the limits would only be reached again.
      if (e.code() == ErrorCode::kResourceLimit) throw;
    }
  }
  const Subdivision faces = result.faces;
  return run_stages(std::move(result), {repaired, domain, faces, options}, input_vertices, options,
                    start.wall, reported);
}

}  // namespace planemesh
