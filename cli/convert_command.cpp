#include <string>

#include "commands.hpp"
#include "outputs.hpp"
#include "report.hpp"

namespace planemesh::cli {

const char* const kConvertHelp =
    "usage: planemesh convert IN OUT [options]\n"
    "\n"
    "Writes the mesh IN in the format of OUT, chosen by the extension. IN is a Gmsh .msh file\n"
    "(4.1 or 2.x, ASCII or binary) or a Triangle .node/.ele pair (NAME.ele, NAME.node or NAME).\n"
    "OUT is .node or .ele (both files of the pair), .poly, .msh, .vtu, .svg or .json (the\n"
    "statistics of planemesh stats).\n"
    "\n"
    "options:\n"
    "  --msh-version V              Gmsh format version of .msh output: 4.1 or 2.2; default 4.1\n"
    "  --msh-binary                 binary .msh output; default ASCII\n"
    "  --svg-colour NAME            .svg fill: region (a colour per sub-domain) or quality (a\n"
    "                               ramp by the alpha coefficient, with a legend); default region\n"
    "  --svg-window X0,Y0,X1,Y1     .svg shows only this part of the plane (a zoom)\n"
    "  --quiet                      no progress lines on stderr\n";

int run_convert(Arguments& args) {
  const bool quiet = args.flag("--quiet");
  const auto names = args.positionals();
  if (names.size() != 2) throw UsageError("planemesh convert takes an IN and an OUT file");
  const std::vector<std::string> outputs{names[1]};
  check_output_names(outputs);
  const Reporter report(quiet);
  const Mesh mesh = read_mesh_file(names[0]);
  report.info("read " + std::to_string(mesh.vertex_count()) + " vertices, " +
              std::to_string(mesh.triangle_count()) + " triangles and " +
              std::to_string(mesh.segments.size()) + " segments from " + names[0]);
  write_outputs(outputs, mesh, 1, report);
  return 0;
}

}  // namespace planemesh::cli
