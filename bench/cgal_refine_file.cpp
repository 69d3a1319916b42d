// The CGAL peer of `planemesh mesh DOMAIN --min-angle DEG --max-area A` for the refinement
// benchmark: reads a Triangle .poly file (segments and hole points), builds its constrained
// Delaunay triangulation with CGAL, refines it with CGAL's Delaunay mesher and writes the
// triangles inside the domain as Triangle .node and .ele files.
//
//   cgal_refine_file DOMAIN.poly -o OUT.ele [--min-angle DEG] [--max-area A]
//
// The bounds default to 20.7 degrees, about CGAL's default B = 0.125, and no size bound.
// CGAL's criteria are not planemesh's, so they are mapped:
// - the shape bound B of Delaunay_mesh_size_criteria_2 is a lower bound on the squared sine of
//   the smallest angle: B = sin^2(DEG). CGAL guarantees termination only up to about 20.7
//   degrees (B = 0.125); above that it usually terminates in practice.
// - CGAL bounds the longest edge, not the area: S is the side of the equilateral triangle of area
//   A, S = sqrt(4 A / sqrt(3)). Every triangle whose longest edge is at most S has an area of at
//   most A, so CGAL's bound is the stricter one and it makes more triangles for the same A.
// Regional attributes and area bounds of the .poly file are not used; a note says so.
//
// The .poly file is read and the output written by planemesh's own readers and writers, the ones
// `planemesh mesh` uses, so that the total times differ by the meshers only. Prints on stderr
// the counts and the CPU and wall seconds of the refinement alone (refine_Delaunay_mesh_2, which
// also marks the faces inside the domain) and the CPU seconds of the whole process up to the
// written files, one line ending in "refinement C s CPU W s wall; total T s CPU".
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/mesh.hpp"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// The info is the output vertex number, set once the mesh is final.
using VertexInfo = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<Kernel, VertexInfo>;
using Fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Options {
  std::string input;
  std::string output;  // the .ele path; the .node path beside it
  double min_angle = 20.7;
  double max_area = 0;  // 0: no size bound
};

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: cgal_refine_file DOMAIN.poly -o OUT.ele [--min-angle DEG] [--max-area A]\n");
  std::exit(2);
}

double number(const char* text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    usage();
  }
  if (text[used] != '\0' || !std::isfinite(value) || value < 0) usage();
  return value;
}

Options parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    if ((arg == "-o" || arg == "--output") && has_value) {
      options.output = argv[++i];
    } else if (arg == "--min-angle" && has_value) {
      options.min_angle = number(argv[++i]);
    } else if (arg == "--max-area" && has_value) {
      options.max_area = number(argv[++i]);
    } else if (options.input.empty() && !arg.starts_with("-")) {
      options.input = arg;
    } else {
      usage();
    }
  }
  if (options.input.empty() || !options.output.ends_with(".ele") || options.min_angle >= 60) {
    usage();
  }
  return options;
}

Cdt constrained_triangulation(const planemesh::io::PolyFile& poly) {
  std::vector<Kernel::Point_2> points;
  points.reserve(poly.nodes.points.size());
  for (const planemesh::Point& p : poly.nodes.points) points.emplace_back(p.x, p.y);
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  segments.reserve(poly.segments.size());
  for (const auto& s : poly.segments) segments.emplace_back(s.a, s.b);
  Cdt cdt;
  cdt.insert_constraints(points.begin(), points.end(), segments.begin(), segments.end());
  return cdt;
}

planemesh::Mesh in_domain_mesh(Cdt& cdt) {
  planemesh::Mesh mesh;
  mesh.points.reserve(cdt.number_of_vertices());
  for (const auto v : cdt.finite_vertex_handles()) {
    v->info() = static_cast<std::uint32_t>(mesh.points.size());
    mesh.points.push_back({v->point().x(), v->point().y()});
  }
  for (const auto f : cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    mesh.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  return mesh;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  try {
    const planemesh::io::PolyFile poly = planemesh::io::read_poly(options.input);
    if (!poly.regions.empty()) {
      std::fprintf(stderr, "cgal_refine_file: note: the %zu regions of %s are not used\n",
                   poly.regions.size(), options.input.c_str());
    }
    Cdt cdt = constrained_triangulation(poly);

    std::vector<Kernel::Point_2> holes;
    for (const planemesh::Point& p : poly.holes) holes.emplace_back(p.x, p.y);
    const double sine = std::sin(options.min_angle * std::numbers::pi / 180.0);
    const double max_edge = std::sqrt(4.0 * options.max_area / std::sqrt(3.0));
    const double refine_start = cpu_seconds();
    const auto refine_wall_start = std::chrono::steady_clock::now();
    CGAL::refine_Delaunay_mesh_2(cdt, holes.begin(), holes.end(), Criteria(sine * sine, max_edge));
    const double refine_seconds = cpu_seconds() - refine_start;
    const double refine_wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - refine_wall_start).count();

    const planemesh::Mesh mesh = in_domain_mesh(cdt);
    std::string base = options.output;
    base.resize(base.size() - 4);
    planemesh::io::write_node(base + ".node", mesh);
    planemesh::io::write_ele(base + ".ele", mesh);
    std::fprintf(stderr,
                 "cgal: B %.6g, S %.6g: %zu vertices, %zu triangles; refinement %.3f s CPU %.3f s "
                 "wall; total %.3f s CPU\n",
                 sine * sine, max_edge, mesh.points.size(), mesh.triangles.size(), refine_seconds,
                 refine_wall_seconds, cpu_seconds());
  } catch (const planemesh::Error& e) {
    std::fprintf(stderr, "cgal_refine_file: %s\n", e.what());
    return 1;
  }
  return 0;
}
