#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "outputs.hpp"
#include "planemesh/delaunay.hpp"
#include "planemesh/io/domain_json.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "planemesh/io/output_files.hpp"
#include "planemesh/io/svg_format.hpp"
#include "planemesh/io/svg_outline.hpp"
#include "planemesh/pipeline.hpp"
#include "report.hpp"
#include "triangle_switches.hpp"

namespace planemesh::cli {

const char* const kMeshHelp =
    "usage: planemesh mesh DOMAIN -o OUT [-o OUT ...] [options]\n"
    "\n"
    "Triangular mesh of a planar domain. DOMAIN is a planemesh .json domain, a Triangle .poly\n"
    "file or a Gmsh .geo file.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE            output file, may repeat: .node, .ele, .poly, .svg, .msh\n"
    "                               (Gmsh), .vtu (VTK), .json (statistics)\n"
    "  --msh-version V              Gmsh format of .msh output: 4.1 or 2.2; default 4.1\n"
    "  --msh-binary                 binary .msh output; default ASCII\n"
    "  --svg-colour NAME            .svg fill: region (a colour per sub-domain) or quality (a\n"
    "                               ramp by the alpha coefficient, with a legend); default region\n"
    "  --svg-window X0,Y0,X1,Y1     .svg shows only this part of the plane (a zoom)\n"
    "  --boundary-nodes N           add exactly N nodes along the boundary, distributed by\n"
    "                               weighted length (paper Fig. 2); default: from --size\n"
    "  --size H                     target boundary edge length (weighted); default: derived\n"
    "                               from the domain's size and features\n"
    "  --max-turn DEG               at most DEG degrees of turning per boundary edge on curves;\n"
    "                               default 15\n"
    "  --max-chord-deviation D      add boundary nodes until no chord is farther than D from its\n"
    "                               curve; default: no bound\n"
    "  --recovery NAME              boundary recovery: split (insert nodes) or swap (edge\n"
    "                               flips); default split\n"
    "  --refine NAME                guaranteed: Delaunay refinement with an angle bound;\n"
    "                               criterion: the paper's loop (--criterion, --threshold);\n"
    "                               none: stop after the constrained triangulation;\n"
    "                               default guaranteed\n"
    "  --min-angle DEG              smallest angle of the guaranteed mode, 0-40; default 30\n"
    "  --max-area A                 largest triangle area (with the per-region bounds of the\n"
    "                               domain); default: none\n"
    "  --no-size-field              guaranteed mode: do not bound areas by the boundary edge\n"
    "                               lengths (only angles and --max-area refine)\n"
    "  --no-boundary-steiner        never split boundary segments (Triangle's -Y)\n"
    "  --convex-hull                mesh the convex hull of the domain's vertices, so that\n"
    "                               open linework is meshed (Triangle's -c)\n"
    "  --criterion NAME             weighted, alpha, radius-ratio, inradius-semiperimeter,\n"
    "                               incircle-area, semiperimeter-product, inradius-longest-edge\n"
    "                               or size; implies --refine criterion\n"
    "  --threshold Q                refine while a triangle's quality is below Q; default 2 for\n"
    "                               weighted, 1 for size, 0.8 for the shape criteria\n"
    "  --placement NAME             midpoint, centroid, circumcentre or offcentre; default\n"
    "                               offcentre (guaranteed), circumcentre (criterion)\n"
    "  --centroid-factor F          weight factor alpha_w of new nodes (paper formula 5); 1\n"
    "  --no-min-area                criterion mode: also split triangles smaller than the\n"
    "                               smallest boundary equilateral triangle\n"
    "  --max-inner-nodes N          stop refining after N new nodes; default 20000000\n"
    "  --improve PASSES             passes of smoothing, swapping and clean-up after\n"
    "                               refinement, keeping --min-angle and the area bounds;\n"
    "                               0 turns it off; default 3\n"
    "  --improve-until-stable       repeat passes until a pass gains little\n"
    "  --smoothing NAME             laplacian, smart (moves that keep the worst alpha) or\n"
    "                               optimise (laplacian, then lift triangles with alpha\n"
    "                               below 0.8); default laplacian, the last pass optimise\n"
    "  --slide-on-curves            let boundary nodes slide along their curve\n"
    "  --renumber NAME              node order: bfs (the paper's alternating passes),\n"
    "                               bfs-distance, rcm (reverse Cuthill-McKee), or none (input\n"
    "                               vertices keep their numbers); default bfs\n"
    "  --algorithm NAME             bowyer-watson or flip; default bowyer-watson\n"
    "  --order N                    element order: 1 (3-node triangles, default) or 2 (6-node\n"
    "                               triangles whose mid-side nodes on curved boundary edges lie\n"
    "                               on the curve)\n"
    "  --insertion-order NAME       brio, hilbert or random; default brio (also accepted as\n"
    "                               --order NAME)\n"
    "  --seed N                     seed of the random and brio orders; default 1\n"
    "  --triangle-switches STRING   Triangle's switches, e.g. pq30a0.1zen: each maps onto the\n"
    "                               options above or is refused with the reason (README);\n"
    "                               an option that sets the same thing as a switch is an error\n"
    "  --time-limit SECONDS         stop with an error (exit code 5, nothing written) when the\n"
    "                               run takes longer; the message names the stage reached and\n"
    "                               what it had done; default: none\n"
    "  --max-nodes N                at most N nodes in the mesh: refuse early when the\n"
    "                               refinement's estimate exceeds N (or the machine's memory),\n"
    "                               stop with an error (exit code 5) when the mesh would get\n"
    "                               node N + 1; default: none (--max-inner-nodes truncates\n"
    "                               instead, with a warning)\n"
    "  --max-memory MIB             memory the run may take: refuse early when the\n"
    "                               refinement's estimate exceeds it, stop with an error (exit\n"
    "                               code 5) when the nodes made would need more by the end of\n"
    "                               the run or the process holds more; default: the machine's\n"
    "                               physical memory\n"
    "  --dump-stages DIR            one SVG per stage into DIR (created if missing):\n"
    "                               1-domain.svg, 2-boundary-nodes.svg, 3-delaunay.svg,\n"
    "                               4-boundary-recovered.svg, 5-refined.svg (before the\n"
    "                               obsolete triangles are removed), 6-obsolete-removed.svg,\n"
    "                               7-improved.svg; numbered in order when a stage is off\n"
    "  --quiet                      no progress and no warnings on stderr, only errors\n"
    "  --verbose                    also the wall and CPU time of every stage and the\n"
    "                               quality after every improvement pass\n"
    "\n"
    "On a terminal, refinement and improvement running longer than a second draw a progress\n"
    "bar; otherwise one line per stage. Exit codes: 0 success, 1 input cannot be meshed, 2\n"
    "command-line mistake, 3 output not written, 4 internal error, 5 --time-limit, --max-nodes\n"
    "or --max-memory (the machine's memory) reached.\n";

namespace {

std::string lowercase_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

struct DomainInput {
  Domain domain;
  Diagnostics diagnostics;
  int first_index = 1;
};

DomainInput read_domain(const std::string& name) {
  const std::filesystem::path path(name);
  const std::string ext = lowercase_extension(path);
  DomainInput input;
  if (ext == ".json") {
    input.domain = io::read_domain_json(path);
  } else if (ext == ".poly") {
    io::PolyDomain poly = io::read_poly_domain(path);
    input.domain = std::move(poly.domain);
    input.first_index = poly.first_index;
    input.diagnostics = std::move(poly.diagnostics);
  } else if (ext == ".geo") {
    io::GeoDomain geo = io::read_geo(path);
    input.domain = std::move(geo.domain);
    input.diagnostics = std::move(geo.diagnostics);
  } else {
    throw UsageError("cannot read '" + name + "': the domain must be a .json, .poly or .geo file");
  }
  return input;
}

double parse_number(std::string_view option, const std::string& value) {
  std::size_t used = 0;
  double number = 0;
  try {
    number = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != value.size() || !std::isfinite(number)) {
    throw UsageError("option " + std::string(option) + " needs a number, not '" + value + "'");
  }
  return number;
}

double parse_positive(std::string_view option, const std::string& value) {
  const double number = parse_number(option, value);
  if (!(number > 0)) {
    throw UsageError("option " + std::string(option) + " needs a positive number, not '" + value +
                     "'");
  }
  return number;
}

// The library's name parsers report unknown names as input errors; here they are usage errors.
template <typename Parse>
auto parse_name(const std::string& value, Parse parse) {
  try {
    return parse(value);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

MeshOptions mesh_options(Arguments& args) {
  MeshOptions options;
  options.convex_hull = args.flag("--convex-hull");
  if (auto v = args.value({"--boundary-nodes"}))
    options.discretize.boundary_nodes = parse_unsigned("--boundary-nodes", *v);
  if (auto v = args.value({"--size"})) options.discretize.size = parse_positive("--size", *v);
  if (auto v = args.value({"--max-turn"}))
    options.discretize.max_turn_degrees = parse_positive("--max-turn", *v);
  if (auto v = args.value({"--max-chord-deviation"})) {
    options.discretize.max_chord_deviation = parse_positive("--max-chord-deviation", *v);
  }
  if (auto v = args.value({"--recovery"})) {
    options.boundary.recovery.method = choice("--recovery", *v, {"split", "swap"}) == "swap"
                                           ? RecoveryMethod::kSwap
                                           : RecoveryMethod::kSplit;
  }
  RefineOptions& refine = options.refine;
  if (auto v = args.value({"--criterion"})) {
    refine.mode = RefineMode::kCriterion;
    refine.criterion = parse_name(*v, parse_criterion);
  }
  if (auto v = args.value({"--refine"})) {
    const auto name = choice("--refine", *v, {"guaranteed", "criterion", "none"});
    refine.mode = name == "none"        ? RefineMode::kNone
                  : name == "criterion" ? RefineMode::kCriterion
                                        : RefineMode::kGuaranteed;
  }
  if (auto v = args.value({"--min-angle"})) {
    refine.min_angle_degrees = parse_number("--min-angle", *v);
    if (!(refine.min_angle_degrees >= 0 && refine.min_angle_degrees <= 40))
      throw UsageError("option --min-angle needs a number of degrees in [0, 40], not '" + *v + "'");
  }
  if (auto v = args.value({"--max-area"})) refine.max_area = parse_positive("--max-area", *v);
  if (args.flag("--no-size-field")) refine.size_from_boundary = false;
  if (args.flag("--no-boundary-steiner")) refine.boundary_steiner = false;
  if (auto v = args.value({"--threshold"})) refine.threshold = parse_positive("--threshold", *v);
  if (auto v = args.value({"--placement"})) refine.placement = parse_name(*v, parse_placement);
  if (auto v = args.value({"--centroid-factor"}))
    refine.centroid_factor = parse_positive("--centroid-factor", *v);
  if (args.flag("--no-min-area")) refine.minimum_area_rule = false;
  if (auto v = args.value({"--improve"})) {
    const std::uint64_t passes = parse_unsigned("--improve", *v);
    if (passes > 1000) throw UsageError("option --improve takes at most 1000 passes");
    options.improve.passes = static_cast<int>(passes);
  }
  if (args.flag("--improve-until-stable")) options.improve.until_stable = true;
  if (auto v = args.value({"--smoothing"})) {
    const auto name = choice("--smoothing", *v, {"laplacian", "smart", "optimise"});
    options.improve.smoothing = name == "laplacian" ? SmoothingMethod::kLaplacian
                                : name == "smart"   ? SmoothingMethod::kSmart
                                                    : SmoothingMethod::kOptimise;
  }
  if (args.flag("--slide-on-curves")) options.improve.slide_on_curves = true;
  if (auto v = args.value({"--renumber"})) options.renumber = parse_name(*v, parse_renumber_method);
  if (auto v = args.value({"--max-inner-nodes"}))
    refine.max_inner_nodes = parse_unsigned("--max-inner-nodes", *v);
  if (auto v = args.value({"--algorithm"})) {
    options.boundary.delaunay.retriangulation =
        choice("--algorithm", *v, {"bowyer-watson", "flip"}) == "flip"
            ? Retriangulation::kInnerAngles
            : Retriangulation::kEmptyCircumcircle;
  }
  // --order names the element order (1, 2) and, for the scripts written before there was a
  // choice of elements, still the insertion order (a name).
  const auto take_insertion_order = [&](std::string_view option, const std::string& value) {
    const auto name = choice(option, value, {"hilbert", "brio", "random"});
    options.boundary.delaunay.order = name == "random" ? InsertionOrder::kRandom
                                      : name == "brio" ? InsertionOrder::kBrio
                                                       : InsertionOrder::kHilbert;
  };
  for (const std::string& v : args.values({"--order"})) {
    if (v == "1" || v == "2") {
      options.order = v == "2" ? 2 : 1;
    } else if (!v.empty() && std::isdigit(static_cast<unsigned char>(v[0]))) {
      throw UsageError("option --order takes the element order 1 or 2, not '" + v + "'");
    } else {
      take_insertion_order("--order", v);
    }
  }
  if (auto v = args.value({"--insertion-order"})) take_insertion_order("--insertion-order", *v);
  if (auto v = args.value({"--seed"}))
    options.boundary.delaunay.seed = parse_unsigned("--seed", *v);
  return options;
}

// How the run reports and what bounds it: --quiet, --verbose, --time-limit, --max-nodes,
// --max-memory and --dump-stages.
struct RunSettings {
  Reporter::Level level = Reporter::Level::kNormal;
  RunLimits limits;
  std::optional<std::filesystem::path> dump_stages;
};

// The switches' Q and V count as --quiet and --verbose.
RunSettings run_settings(Arguments& args, std::chrono::steady_clock::time_point start,
                         const TriangleSwitches* switches) {
  RunSettings settings;
  const bool quiet = args.flag("--quiet") || (switches && switches->quiet);
  const bool verbose = args.flag("--verbose") || (switches && switches->verbose);
  if (quiet && verbose) throw UsageError("options --quiet and --verbose exclude each other");
  settings.level = quiet     ? Reporter::Level::kQuiet
                   : verbose ? Reporter::Level::kVerbose
                             : Reporter::Level::kNormal;
  if (auto v = args.value({"--time-limit"})) {
    settings.limits.time_limit_seconds = parse_positive("--time-limit", *v);
    settings.limits.time_origin = start;
  }
  if (auto v = args.value({"--max-nodes"})) {
    settings.limits.max_nodes = parse_unsigned("--max-nodes", *v);
    if (settings.limits.max_nodes < 3) throw UsageError("option --max-nodes needs at least 3");
  }
  if (auto v = args.value({"--max-memory"})) {
    const std::size_t mebibytes = parse_unsigned("--max-memory", *v);
    if (mebibytes == 0 || mebibytes > (std::numeric_limits<std::size_t>::max() >> 20))
      throw UsageError("option --max-memory needs a positive number of MiB");
    settings.limits.max_memory_bytes = mebibytes << 20;
  }
  if (auto v = args.value({"--dump-stages"})) {
    if (v->empty()) throw UsageError("option --dump-stages needs a directory");
    settings.dump_stages = *v;
  }
  return settings;
}

// The pictures of --dump-stages, named after what each shows, in the order the stages run.
std::optional<std::string> stage_picture_name(StageId id) {
  switch (id) {
    case StageId::kDomain:
      return "domain";
    case StageId::kBoundaryNodes:
      return "boundary-nodes";
    case StageId::kDelaunay:
      return "delaunay";
    case StageId::kRecovery:
      return "boundary-recovered";
    case StageId::kRefinement:
      return "refined";
    case StageId::kObsoleteRemoved:
      return "obsolete-removed";
    case StageId::kImprovement:
      return "improved";
    case StageId::kRenumbering:
    case StageId::kCurvilinear:
      return std::nullopt;  // the same picture as the last one
  }
  return std::nullopt;
}

std::string stage_picture(const StageSnapshot& stage) {
  if (stage.id == StageId::kDomain) return io::format_svg_domain(stage.domain);
  if (stage.id == StageId::kBoundaryNodes)
    return io::format_svg_boundary_nodes(*stage.boundary_nodes);
  const BoundaryTriangulation& triangulation = *stage.triangulation;
  Mesh mesh = to_mesh(triangulation.mesh);
  io::SvgOptions options;
  if (stage.id == StageId::kDelaunay) {
    // Segments are no edges yet: the nodes alone show what the triangulation joined.
    options.show_vertices = true;
  } else {
    for (const ConstraintSegment& s : triangulation.segments) mesh.segments.push_back({s.a, s.b});
  }
  return io::format_svg(mesh, options);
}

// Stage lines and the progress bar on stderr, and the pictures of --dump-stages.
MeshObserver make_observer(const Reporter& report, ProgressBar& bar, io::OutputFiles& pictures,
                           const std::optional<std::filesystem::path>& dump_stages) {
  MeshObserver observer;
  if (!report.quiet()) observer.on_progress = [&bar](const StageProgress& p) { bar.update(p); };
  auto count = std::make_shared<int>(0);
  observer.on_stage_end = [&report, &bar, &pictures, dump_stages,
                           count](const StageSnapshot& stage) {
    bar.clear();
    const StageReport& r = stage.report;
    char line[192];
    if (report.verbose()) {
      std::snprintf(line, sizeof line,
                    "  %-28s %8.3f s  %9zu vertices %10zu triangles  (cpu %.3f s, peak %.0f MB)",
                    r.stage.c_str(), r.seconds, r.vertices, r.triangles, r.cpu_seconds,
                    static_cast<double>(r.peak_memory_bytes) / 1e6);
    } else {
      std::snprintf(line, sizeof line, "  %-28s %9zu vertices %10zu triangles", r.stage.c_str(),
                    r.vertices, r.triangles);
    }
    report.info(line);
    if (!dump_stages) return;
    const auto name = stage_picture_name(stage.id);
    if (!name) return;
    pictures.add(*dump_stages / (std::to_string(++*count) + "-" + *name + ".svg"),
                 stage_picture(stage));
  };
  return observer;
}

}  // namespace

int run_mesh(Arguments& args) {
  const auto start = std::chrono::steady_clock::now();
  const auto switches = take_mesh_switches(args);
  const RunSettings settings = run_settings(args, start, switches ? &switches->switches : nullptr);
  const auto outputs = args.values({"-o", "--output"});
  MeshOptions options = mesh_options(args);
  if (switches) apply_mesh_switches(*switches, options);
  const auto inputs = args.positionals();
  if (inputs.size() != 1) throw UsageError("planemesh mesh takes exactly one DOMAIN file");
  check_output_names(outputs);
  const Reporter report(settings.level);
  ProgressBar bar(!report.quiet());
  io::OutputFiles files;
  options.limits = settings.limits;
  options.observer = make_observer(report, bar, files, settings.dump_stages);

  DomainInput input = read_domain(inputs[0]);
  report.diagnostics(input.diagnostics);
  report.info("read " + std::to_string(input.domain.vertices.size()) + " vertices and " +
              std::to_string(input.domain.edges.size()) + " edges from " + inputs[0]);
  MeshResult result = [&] {
    try {
      return generate(input.domain, options);
    } catch (...) {
      bar.clear();
      throw;
    }
  }();
  report.diagnostics(result.diagnostics);
  if (result.refinement.estimated_nodes > 0) {
    report.detail(
        "refinement estimate: about " + std::to_string(result.refinement.estimated_nodes) +
        " nodes, " +
        std::to_string(result.refinement.estimated_nodes * SizeEstimate::kBytesPerNode >> 20) +
        " MiB");
  }
  const ImproveStats& improvement = result.improvement;
  for (std::size_t i = 0; i <= improvement.passes.size() && !improvement.passes.empty(); ++i) {
    const PassReport& pass = i == 0 ? improvement.initial : improvement.passes[i - 1];
    const std::string label = i == 0 ? "before improvement:" : "pass " + std::to_string(i) + ":";
    char line[200];
    std::snprintf(line, sizeof line,
                  "  %s alpha min %.4f mean %.4f, min angle %.2f, nodes of degree <= 4: %zu, "
                  ">= 8: %zu",
                  label.c_str(), pass.min_alpha, pass.mean_alpha, pass.min_angle, pass.low_degree,
                  pass.high_degree);
    report.detail(line);
  }
  if (options.order == 2) {
    const CurvilinearStats& c = result.curvilinear;
    report.info("6-node triangles: " + std::to_string(c.midside_nodes) + " mid-side nodes, " +
                std::to_string(c.curved_midside_nodes) + " on curves, " +
                std::to_string(c.moved_midside_nodes) + " moved toward their chord");
  }
  const RenumberStats& numbering = result.renumbering;
  report.info("matrix bandwidth " + std::to_string(numbering.before.bandwidth) + " -> " +
              std::to_string(numbering.after.bandwidth) + ", profile " +
              std::to_string(numbering.before.profile) + " -> " +
              std::to_string(numbering.after.profile));
  const int first_index =
      switches ? switch_first_index(switches->switches, input.first_index) : input.first_index;
  queue_outputs(files, outputs, result, first_index);
  if (switches) queue_switch_outputs(files, switches->switches, outputs, result.mesh, first_index);
  if (settings.dump_stages) {
    std::error_code error;
    std::filesystem::create_directories(*settings.dump_stages, error);
    if (error) {
      throw Error(ErrorCode::kIo, "cannot create the directory '" + settings.dump_stages->string() +
                                      "': " + error.message());
    }
  }
  files.commit();
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.info(std::to_string(result.mesh.vertex_count()) + " vertices, " +
              std::to_string(result.mesh.triangle_count()) + " triangles in " +
              std::to_string(total) + " s");
  return 0;
}

}  // namespace planemesh::cli
