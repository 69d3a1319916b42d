// Improvement stage benchmark: a unit square whose boundary is discretised at the spacing of N
// random interior points, which are inserted into the constrained triangulation (about 2N
// triangles); then improve_mesh runs and each pass is reported. Wall seconds.
//
//   bench_improve [--points N] [--passes P] [--until-stable] [--smoothing laplacian|smart|optimise]
//                 [--final laplacian|smart|optimise] [--no-smooth] [--no-swap] [--no-cleanup]
//                 [--min-angle DEGREES] [--seed S]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "delaunay/locate.hpp"
#include "delaunay/point_inserter.hpp"
#include "planemesh/check.hpp"
#include "planemesh/delaunay.hpp"
#include "planemesh/discretize.hpp"
#include "planemesh/improve.hpp"
#include "planemesh/recover.hpp"
#include "planemesh/regions.hpp"

namespace {

using namespace planemesh;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

SmoothingMethod parse_method(const char* name) {
  if (std::strcmp(name, "laplacian") == 0) return SmoothingMethod::kLaplacian;
  if (std::strcmp(name, "smart") == 0) return SmoothingMethod::kSmart;
  if (std::strcmp(name, "optimise") == 0) return SmoothingMethod::kOptimise;
  std::fprintf(stderr, "unknown smoothing method %s\n", name);
  std::exit(2);
}

// A splitmix64 stream: the same points on every platform.
struct Random {
  std::uint64_t state;
  double uniform() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1p-53;
  }
};

BoundaryTriangulation square_mesh(std::size_t points, std::uint64_t seed, Domain& domain) {
  for (const Point& p : {Point{0, 0}, Point{1, 0}, Point{1, 1}, Point{0, 1}}) domain.add_vertex(p);
  for (VertexId v = 0; v < 4; ++v) domain.add_edge(v, (v + 1) % 4);
  const Subdivision faces = compute_subdivision(domain);
  DiscretizeOptions discretize_options;
  // The spacing of N points spread evenly over the unit square.
  discretize_options.size = std::sqrt(2.0 / std::sqrt(3.0) / static_cast<double>(points));
  const Discretization nodes = discretize(domain, faces, discretize_options);
  BoundaryTriangulation boundary = triangulate_boundary(domain, nodes);
  (void)remove_obsolete_triangles(boundary, faces);

  Triangulation& mesh = boundary.mesh;
  Random random{seed};
  std::vector<Point> interior(points);
  for (Point& p : interior) p = {random.uniform(), random.uniform()};
  const std::vector<VertexId> order = insertion_order(interior, InsertionOrder::kBrio, seed);
  PointInserter inserter(mesh, Retriangulation::kEmptyCircumcircle);
  TriangleId hint = 0;
  while (!mesh.is_live(hint)) ++hint;
  std::uint64_t steps = 0;
  for (const VertexId i : order) {
    const Point& p = interior[i];
    const Location where = locate_by_walk(mesh, p, hint, steps);
    if (where.kind == LocationKind::kOutside || where.kind == LocationKind::kOnVertex) continue;
    if (where.kind == LocationKind::kOnEdge &&
        mesh.is_constrained(half_edge(where.triangle, where.local))) {
      continue;
    }
    const VertexId v = mesh.add_vertex(p);
    (void)inserter.insert(v, where);
    hint = inserter.last_triangle();
  }
  return boundary;
}

void print_row(const char* label, const PassReport& r) {
  std::printf("%-8s %8.3f %9.4f %9.4f %8.2f %9zu %9zu %9zu %9zu %8zu %8zu %8zu %8zu\n", label,
              r.seconds, r.min_alpha, r.mean_alpha, r.min_angle, r.low_degree, r.high_degree,
              r.triangles, r.moved, r.swapped, r.balanced, r.removed_nodes, r.inserted_nodes);
}

void print_histogram(const char* label, const PassReport& r) {
  std::printf("%-8s degrees", label);
  for (std::size_t d = 3; d < r.degree_histogram.size(); ++d) {
    std::printf(" %zu%s:%zu", d, d + 1 == r.degree_histogram.size() ? "+" : "",
                r.degree_histogram[d]);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t points = 500'000;
  std::uint64_t seed = 1;
  ImproveOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--points") {
      points = std::strtoull(value(), nullptr, 10);
    } else if (arg == "--passes") {
      options.passes = std::atoi(value());
    } else if (arg == "--until-stable") {
      options.until_stable = true;
    } else if (arg == "--smoothing") {
      options.smoothing = parse_method(value());
    } else if (arg == "--final") {
      options.final_smoothing = parse_method(value());
    } else if (arg == "--no-smooth") {
      options.smooth = false;
    } else if (arg == "--no-swap") {
      options.swap = false;
    } else if (arg == "--no-cleanup") {
      options.cleanup = false;
    } else if (arg == "--min-angle") {
      options.min_angle_degrees = std::atof(value());
    } else if (arg == "--seed") {
      seed = std::strtoull(value(), nullptr, 10);
    } else {
      std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
      return 2;
    }
  }

  auto start = Clock::now();
  Domain domain;
  BoundaryTriangulation boundary = square_mesh(points, seed, domain);
  std::printf("mesh: %zu vertices, %zu triangles, built in %.2f s\n", boundary.mesh.vertex_count(),
              boundary.mesh.live_triangle_count(), seconds_since(start));

  start = Clock::now();
  const ImproveStats stats = improve_mesh(boundary, domain, options);
  const double wall = seconds_since(start);
  std::printf("%-8s %8s %9s %9s %8s %9s %9s %9s %9s %8s %8s %8s %8s\n", "pass", "seconds",
              "min alpha", "mean", "min ang", "deg<=4", "deg>=8", "triangles", "moved", "swapped",
              "balanced", "removed", "inserted");
  print_row("initial", stats.initial);
  for (std::size_t p = 0; p < stats.passes.size(); ++p) {
    print_row(std::to_string(p + 1).c_str(), stats.passes[p]);
  }
  print_histogram("initial", stats.initial);
  if (!stats.passes.empty()) print_histogram("final", stats.passes.back());
  std::printf("improve_mesh: %.2f s in all (%.2f s reported by the call)\n", wall, stats.seconds);

  CheckOptions check;
  const std::vector<std::string> problems = check_triangulation(boundary.mesh, check);
  for (const std::string& p : problems) std::fprintf(stderr, "check: %s\n", p.c_str());
  if (problems.empty()) std::printf("check_triangulation: no problem\n");
  return problems.empty() ? 0 : 1;
}
