#include "outputs.hpp"

#include <cmath>
#include <filesystem>

#include "planemesh/io/stats_json.hpp"
#include "planemesh/io/svg_format.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/io/vtk_format.hpp"

namespace planemesh::cli {

namespace {

// The writer settings of the run, kept here rather than passed along so that every command's
// queue_outputs call applies them.
io::GmshOptions msh_options;
io::SvgOptions svg_options;

bool is_triangle_pair(const std::filesystem::path& ext) {
  return ext == ".node" || ext == ".ele";
}

}  // namespace

void take_output_options(Arguments& args) {
  if (auto v = args.value({"--msh-version"})) {
    msh_options.version = choice("--msh-version", *v, {"4.1", "2.2"}) == "2.2"
                              ? io::GmshVersion::k22
                              : io::GmshVersion::k41;
  }
  msh_options.binary = args.flag("--msh-binary");
  if (auto v = args.value({"--svg-colour", "--svg-color"})) {
    svg_options.colouring =
        io::parse_svg_colouring(choice("--svg-colour", *v, {"region", "quality"}));
  }
  if (auto v = args.value({"--svg-window"})) {
    double c[4] = {};
    std::size_t at = 0;
    for (int k = 0; k < 4; ++k) {
      const std::size_t end = k < 3 ? v->find(',', at) : v->size();
      std::size_t used = 0;
      const std::string field = end == std::string::npos ? "" : v->substr(at, end - at);
      try {
        c[k] = std::stod(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (field.empty() || used != field.size() || !std::isfinite(c[k])) {
        throw UsageError("option --svg-window needs XMIN,YMIN,XMAX,YMAX, not '" + *v + "'");
      }
      at = end + 1;
    }
    if (!(c[2] > c[0] && c[3] > c[1])) {
      throw UsageError("option --svg-window needs XMIN < XMAX and YMIN < YMAX, not '" + *v + "'");
    }
    svg_options.window = BoundingBox{{c[0], c[1]}, {c[2], c[3]}};
  }
}

void check_output_names(const std::vector<std::string>& outputs) {
  if (outputs.empty()) throw UsageError("no output file: give one with -o FILE");
  for (const auto& o : outputs) {
    const auto ext = std::filesystem::path(o).extension();
    if (!is_triangle_pair(ext) && ext != ".svg" && ext != ".poly" && ext != ".msh" &&
        ext != ".vtu" && ext != ".json") {
      throw UsageError("cannot write '" + o + "': no writer for '" + ext.string() +
                       "' (supported: .node, .ele, .poly, .svg, .msh, .vtu, .json)");
    }
  }
}

namespace {

// `result`, when there is one, gives the statistics report its stage times and refinement.
void queue(io::OutputFiles& files, const std::vector<std::string>& outputs, const Mesh& mesh,
           const MeshResult* result, int first_index) {
  for (const auto& o : outputs) {
    const std::filesystem::path path(o);
    const auto ext = path.extension();
    if (is_triangle_pair(ext)) {
      auto base = path;
      files.add(base.replace_extension(".node"), io::format_node(mesh, first_index));
      files.add(base.replace_extension(".ele"), io::format_ele(mesh, first_index));
    } else if (ext == ".poly") {
      files.add(path, io::format_poly(mesh, first_index));
    } else if (ext == ".msh") {
      files.add(path, io::format_gmsh(mesh, msh_options));
    } else if (ext == ".vtu") {
      files.add(path, io::format_vtu(mesh));
    } else if (ext == ".json") {
      files.add(path, result ? io::format_stats_json(*result) : io::format_stats_json(mesh));
    } else {
      files.add(path, io::format_svg(mesh, svg_options));
    }
  }
}

}  // namespace

void queue_outputs(io::OutputFiles& files, const std::vector<std::string>& outputs,
                   const Mesh& mesh, int first_index) {
  queue(files, outputs, mesh, nullptr, first_index);
}

void queue_outputs(io::OutputFiles& files, const std::vector<std::string>& outputs,
                   const MeshResult& result, int first_index) {
  queue(files, outputs, result.mesh, &result, first_index);
}

void write_outputs(const std::vector<std::string>& outputs, const Mesh& mesh, int first_index,
                   const Reporter& report) {
  io::OutputFiles files;
  queue_outputs(files, outputs, mesh, first_index);
  const auto written = files.paths();
  files.commit();
  for (const auto& path : written) report.info("wrote " + path.string());
}

Mesh read_mesh_file(const std::string& name) {
  const std::filesystem::path path(name);
  const auto ext = path.extension();
  if (ext == ".msh") return io::read_gmsh(path);
  if (is_triangle_pair(ext) ||
      (std::filesystem::exists(name + ".node") && std::filesystem::exists(name + ".ele"))) {
    return io::read_triangle_mesh(path);
  }
  throw UsageError("cannot read '" + name +
                   "' as a mesh: give a Gmsh .msh file or a Triangle .node/.ele pair");
}

}  // namespace planemesh::cli
