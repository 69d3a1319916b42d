#include <string>

#include "commands.hpp"
#include "outputs.hpp"
#include "planemesh/renumber.hpp"
#include "report.hpp"

namespace planemesh::cli {

const char* const kRenumberHelp =
    "usage: planemesh renumber IN OUT [options]\n"
    "\n"
    "Renumbers the nodes of the mesh IN for a small band and envelope of a finite element\n"
    "matrix, puts the triangles in the order of their nodes, and writes the mesh to OUT in the\n"
    "format of its extension. IN is a Gmsh .msh file (4.1 or 2.x, ASCII or binary) or a Triangle\n"
    ".node/.ele pair (NAME.ele, NAME.node or NAME); OUT is .node or .ele (both files of the\n"
    "pair), .poly, .msh, .vtu, .svg or .json. The bandwidth and profile before and after go to\n"
    "stderr.\n"
    "\n"
    "options:\n"
    "  --renumber NAME              bfs (the paper's alternating passes), bfs-distance, rcm\n"
    "                               (reverse Cuthill-McKee) or none (keep the numbering);\n"
    "                               default bfs\n"
    "  --msh-version V              Gmsh format version of .msh output: 4.1 or 2.2; default 4.1\n"
    "  --msh-binary                 binary .msh output; default ASCII\n"
    "  --svg-colour NAME            .svg fill: region or quality (alpha ramp); default region\n"
    "  --svg-window X0,Y0,X1,Y1     .svg shows only this part of the plane (a zoom)\n"
    "  --quiet                      no progress lines on stderr\n";

namespace {

// An unknown method name is a mistake in the command line, not in the input.
RenumberMethod method_option(Arguments& args) {
  const auto name = args.value({"--renumber"});
  if (!name) return RenumberMethod::kBfs;
  try {
    return parse_renumber_method(*name);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

int run_renumber(Arguments& args) {
  const bool quiet = args.flag("--quiet");
  const RenumberMethod method = method_option(args);
  const auto names = args.positionals();
  if (names.size() != 2) throw UsageError("planemesh renumber takes an IN and an OUT file");
  const std::vector<std::string> outputs{names[1]};
  check_output_names(outputs);
  const Reporter report(quiet);
  Mesh mesh = read_mesh_file(names[0]);
  report.info("read " + std::to_string(mesh.vertex_count()) + " vertices and " +
              std::to_string(mesh.triangle_count()) + " triangles from " + names[0]);
  const RenumberStats stats = renumber(mesh, method);
  report.info("matrix bandwidth " + std::to_string(stats.before.bandwidth) + " -> " +
              std::to_string(stats.after.bandwidth) + ", profile " +
              std::to_string(stats.before.profile) + " -> " + std::to_string(stats.after.profile) +
              " (" + std::string(renumber_method_name(method)) + ")");
  write_outputs(outputs, mesh, 1, report);
  return 0;
}

}  // namespace planemesh::cli
