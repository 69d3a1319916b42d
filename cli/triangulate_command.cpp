#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "commands.hpp"
#include "outputs.hpp"
#include "planemesh/check.hpp"
#include "planemesh/delaunay.hpp"
#include "planemesh/io/output_files.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "report.hpp"
#include "triangle_switches.hpp"

namespace planemesh::cli {

const char* const kTriangulateHelp =
    "usage: planemesh triangulate POINTS -o OUT [-o OUT ...] [options]\n"
    "\n"
    "Delaunay triangulation of a point set (its boundary is the convex hull).\n"
    "POINTS is a Triangle .node file, a .poly file (its vertices), or a text file with one \"x "
    "y\"\n"
    "per line. OUT name.ele or name.node writes both name.node and name.ele; vertices keep the\n"
    "input order and numbering.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE            output file, may repeat: .node, .ele, .svg, .msh (Gmsh),\n"
    "                               .vtu (VTK), .json (statistics)\n"
    "  --msh-version V              Gmsh format of .msh output: 4.1 or 2.2; default 4.1\n"
    "  --msh-binary                 binary .msh output; default ASCII\n"
    "  --svg-colour NAME            .svg fill: region (a colour per sub-domain) or quality (a\n"
    "                               ramp by the alpha coefficient, with a legend); default region\n"
    "  --svg-window X0,Y0,X1,Y1     .svg shows only this part of the plane (a zoom)\n"
    "  --algorithm NAME             bowyer-watson (empty circumcircle) or flip (inner angles);\n"
    "                               default flip\n"
    "  --insertion-order NAME       brio, hilbert or random; default brio (also accepted as\n"
    "                               --order NAME, as in the mesh command)\n"
    "  --locate NAME                start of the point location walk: auto (quadtree for random\n"
    "                               order, last triangle otherwise), last or quadtree; default "
    "auto\n"
    "  --seed N                     seed of the random and brio orders; default 1\n"
    "  --check                      verify the result (topology, orientation, Delaunay) exactly\n"
    "  --quiet                      no progress lines and no warnings on stderr\n"
    "  --triangle-switches STRING   Triangle's switches that apply to points: z, e, n, c, i,\n"
    "                               C, Q, V (README); the others are refused with the reason\n";

namespace {

using Clock = std::chrono::steady_clock;

std::string seconds(Clock::time_point start) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s",
                std::chrono::duration<double>(Clock::now() - start).count());
  return text;
}

DelaunayOptions delaunay_options(Arguments& args) {
  DelaunayOptions options;
  if (auto v = args.value({"--algorithm"})) {
    options.retriangulation = choice("--algorithm", *v, {"bowyer-watson", "flip"}) == "flip"
                                  ? Retriangulation::kInnerAngles
                                  : Retriangulation::kEmptyCircumcircle;
  }
  auto take_insertion_order = [&](const char* option, const std::string& value) {
    const auto name = choice(option, value, {"hilbert", "brio", "random"});
    options.order = name == "random" ? InsertionOrder::kRandom
                    : name == "brio" ? InsertionOrder::kBrio
                                     : InsertionOrder::kHilbert;
  };
  if (auto v = args.value({"--order"})) take_insertion_order("--order", *v);
  if (auto v = args.value({"--insertion-order"})) take_insertion_order("--insertion-order", *v);
  if (auto v = args.value({"--locate"})) {
    const auto name = choice("--locate", *v, {"auto", "last", "quadtree"});
    options.location = name == "last"       ? PointLocation::kLastTriangle
                       : name == "quadtree" ? PointLocation::kQuadtree
                                            : PointLocation::kAutomatic;
  }
  if (auto v = args.value({"--seed"})) options.seed = parse_unsigned("--seed", *v);
  return options;
}

}  // namespace

int run_triangulate(Arguments& args) {
  const auto switches = take_triangulate_switches(args);
  const bool quiet = args.flag("--quiet") || (switches && switches->quiet);
  const bool check = args.flag("--check") || (switches && switches->check);
  const auto outputs = args.values({"-o", "--output"});
  DelaunayOptions options = delaunay_options(args);
  if (switches && switches->incremental) options.retriangulation = Retriangulation::kInnerAngles;
  const auto inputs = args.positionals();
  if (inputs.size() != 1) throw UsageError("planemesh triangulate takes exactly one POINTS file");
  check_output_names(outputs);
  const Reporter report(quiet);

  auto start = Clock::now();
  const io::NodeFile input = io::read_points(inputs[0]);
  report.info("read " + std::to_string(input.points.size()) + " points from " + inputs[0] + " in " +
              seconds(start));

  DelaunayResult result = triangulate_points(input.points, options);
  report.diagnostics(result.diagnostics);
  const auto& stats = result.stats;
  std::ostringstream timing;
  timing.precision(3);
  timing << std::fixed << "  order       " << stats.order_seconds << " s\n"
         << "  insertion   " << stats.insert_seconds << " s ("
         << static_cast<double>(stats.walk_steps) /
                static_cast<double>(std::max<std::size_t>(input.points.size(), 1))
         << " triangles visited per point)\n"
         << "  convex hull " << stats.hull_seconds << " s";
  report.info(timing.str());
  if (check) {
    const auto problems =
        check_triangulation(result.triangulation, {DelaunayCheck::kUnconstrained, 20});
    if (!problems.empty()) {
      throw Error(ErrorCode::kInternal, "the triangulation failed its check", problems);
    }
    report.info("  check passed: topology, orientation and Delaunay property");
  }

  start = Clock::now();
  Mesh mesh = to_mesh(result.triangulation);
  mesh.attribute_count = input.attribute_count;
  mesh.point_attributes = input.attributes;
  if (input.has_markers) mesh.point_markers = input.markers;
  io::OutputFiles files;
  const int first_index =
      switches ? switch_first_index(*switches, input.first_index) : input.first_index;
  queue_outputs(files, outputs, mesh, first_index);
  if (switches) queue_switch_outputs(files, *switches, outputs, mesh, first_index);
  files.commit();
  report.info(std::to_string(mesh.vertex_count()) + " vertices, " +
              std::to_string(mesh.triangle_count()) + " triangles written in " + seconds(start));
  return 0;
}

}  // namespace planemesh::cli
