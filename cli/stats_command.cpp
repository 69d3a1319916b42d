#include <cstdio>
#include <string>

#include "commands.hpp"
#include "outputs.hpp"
#include "planemesh/io/stats_json.hpp"

namespace planemesh::cli {

const char* const kStatsHelp =
    "usage: planemesh stats MESH [--json]\n"
    "\n"
    "Quality report of a mesh on stdout: counts, smallest and largest angle, alpha and\n"
    "radius-ratio coefficients, areas, matrix bandwidth and profile, histograms of smallest\n"
    "angles and of vertex degrees. MESH is a Gmsh .msh file (4.1 or 2.x, ASCII or binary) or a\n"
    "Triangle .node/.ele pair (NAME.ele, NAME.node or NAME). Every mesh is measured by the same\n"
    "code, so reports of meshes from different generators compare directly.\n"
    "\n"
    "options:\n"
    "  --json                       the report as JSON (the keys of -o FILE.json)\n";

namespace {

std::string text_report(const std::string& name, const io::MeshStatistics& s) {
  const QualityStats& q = s.quality;
  std::string text;
  char line[160];
  const auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    text += line;
  };
  add("mesh              %s\n", name.c_str());
  add("vertices          %zu (%zu in triangles)\n", s.vertices, s.triangle_vertices);
  add("triangles         %zu\n", s.triangles);
  add("segments          %zu\n", s.segments);
  add("regions           %zu\n", s.regions);
  add("angles            min %.4f, max %.4f degrees\n", q.min_angle, q.max_angle);
  add("alpha             min %.6f, mean %.6f\n", q.min_alpha, q.mean_alpha);
  add("radius ratio      min %.6f, mean %.6f\n", s.min_radius_ratio, s.mean_radius_ratio);
  add("area              min %.6g, max %.6g\n", q.min_area, q.max_area);
  add("matrix            bandwidth %llu, profile %llu\n",
      static_cast<unsigned long long>(s.profile.bandwidth),
      static_cast<unsigned long long>(s.profile.profile));
  text += "smallest angle    triangles\n";
  const std::size_t bins = q.min_angle_histogram.size();
  for (std::size_t b = 0; b < bins; ++b) {
    add("  [%2zu, %2zu%c        %zu\n", 10 * b, 10 * (b + 1), b + 1 == bins ? ']' : ')',
        q.min_angle_histogram[b]);
  }
  text += "vertex degree     vertices\n";
  // A corner of a triangle has at least two neighbours: degrees 0 and 1 never occur.
  const std::size_t last = q.degree_histogram.size() - 1;
  for (std::size_t d = 2; d <= last; ++d) {
    add("  %2zu%s             %zu\n", d, d == last ? "+" : " ", q.degree_histogram[d]);
  }
  return text;
}

}  // namespace

int run_stats(Arguments& args) {
  const bool json = args.flag("--json");
  const auto inputs = args.positionals();
  if (inputs.size() != 1) throw UsageError("planemesh stats takes exactly one MESH file");
  const Mesh mesh = read_mesh_file(inputs[0]);
  const std::string report =
      json ? io::format_stats_json(mesh) : text_report(inputs[0], io::mesh_statistics(mesh));
  std::fputs(report.c_str(), stdout);
  return 0;
}

}  // namespace planemesh::cli
