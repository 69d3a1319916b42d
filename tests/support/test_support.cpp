#include "support/test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

namespace planemesh::testing {

std::vector<Point> random_points(std::size_t count, std::uint64_t seed, double low, double high) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(low, high);
  std::vector<Point> points(count);
  for (auto& p : points) {
    p.x = coordinate(rng);
    p.y = coordinate(rng);
  }
  return points;
}

std::vector<Point> grid_points(int columns, int rows, double spacing, Point origin) {
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(columns) * rows);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i)
      points.push_back({origin.x + i * spacing, origin.y + j * spacing});
  }
  return points;
}

std::vector<Point> circle_points(std::size_t count, double radius, Point centre) {
  std::vector<Point> points(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double angle = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(count);
    points[i] = {centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle)};
  }
  return points;
}

std::vector<Point> comb_points(int teeth) {
  const double w = 0.5 / teeth;
  std::vector<Point> points;
  for (int k = 0; k < teeth; ++k) {
    const double left = 2 * w * k;
    points.insert(points.end(), {{left, -1}, {left + w, -1}, {left + w, 0}});
    if (k + 1 < teeth) points.push_back({left + 2 * w, 0});
  }
  points.insert(points.end(), {{1 - w, 1}, {0, 1}});
  return points;
}

Domain comb_domain(int teeth) {
  Domain domain;
  const std::vector<Point> points = comb_points(teeth);
  for (const Point p : points) domain.add_vertex(p);
  const auto n = static_cast<VertexId>(points.size());
  for (VertexId v = 0; v < n; ++v) domain.add_edge(v, (v + 1) % n);
  return domain;
}

std::vector<Point> convex_hull_with_collinear(std::vector<Point> points) {
  std::sort(points.begin(), points.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Point> hull;
  // Lower then upper chain; a point is popped only on a strict clockwise turn, so collinear
  // boundary points stay.
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (const Point& p : points) {
      while (hull.size() >= start + 2 &&
             orient2d(hull[hull.size() - 2], hull.back(), p) == Sign::kNegative) {
        hull.pop_back();
      }
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(points.begin(), points.end());
  }
  return hull;
}

std::set<std::array<VertexId, 3>> canonical_triangles(const Triangulation& mesh) {
  std::set<std::array<VertexId, 3>> result;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    auto v = mesh.vertices(t);
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
    result.insert(v);
  }
  return result;
}

std::vector<std::pair<Point, Point>> boundary_edges(const Triangulation& mesh) {
  std::vector<std::pair<Point, Point>> edges;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      if (mesh.twin(h) == kInvalid)
        edges.emplace_back(mesh.point(mesh.origin(h)), mesh.point(mesh.destination(h)));
    }
  }
  return edges;
}

void expect_valid(const Triangulation& mesh, DelaunayCheck delaunay) {
  const auto problems = check_triangulation(mesh, {delaunay, 10});
  for (const auto& p : problems) ADD_FAILURE() << p;
}

void expect_convex_hull_boundary(const Triangulation& mesh, const std::vector<Point>& points) {
  std::vector<Point> used;
  for (VertexId v = 0; v < mesh.vertex_count(); ++v) {
    if (mesh.vertex_triangle(v) != kInvalid) used.push_back(mesh.point(v));
  }
  const std::vector<Point> hull = convex_hull_with_collinear(points);
  std::map<std::pair<double, double>, Point> next_on_hull;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    next_on_hull[{hull[i].x, hull[i].y}] = hull[(i + 1) % hull.size()];
  }
  const auto edges = boundary_edges(mesh);
  EXPECT_EQ(edges.size(), hull.size()) << "boundary edges vs convex hull vertices";
  for (const auto& [a, b] : edges) {
    const auto it = next_on_hull.find({a.x, a.y});
    if (it == next_on_hull.end()) {
      ADD_FAILURE() << "boundary vertex (" << a.x << ", " << a.y << ") is not on the convex hull";
    } else if (!(it->second == b)) {
      ADD_FAILURE() << "boundary edge from (" << a.x << ", " << a.y << ") is not a hull edge";
    }
  }
  const auto vertex_count = static_cast<long>(used.size());
  const auto hull_count = static_cast<long>(hull.size());
  EXPECT_EQ(static_cast<long>(mesh.live_triangle_count()), 2 * vertex_count - 2 - hull_count)
      << "Euler's formula for a triangulated disk";

  // Areas relative to the first hull vertex keep the sums well conditioned.
  const Point o = hull[0];
  auto cross = [&](const Point& a, const Point& b, const Point& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  long double hull_area = 0;
  for (std::size_t i = 1; i + 1 < hull.size(); ++i) hull_area += cross(o, hull[i], hull[i + 1]);
  long double triangle_area = 0;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    const auto v = mesh.vertices(t);
    triangle_area += cross(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
  }
  EXPECT_NEAR(static_cast<double>(triangle_area), static_cast<double>(hull_area),
              1e-9 * static_cast<double>(std::abs(hull_area)));
}

std::optional<std::filesystem::path> shared_dir() {
  const std::filesystem::path dir = PLANEMESH_SHARED_DIR;
  if (std::filesystem::is_directory(dir)) return dir;
  return std::nullopt;
}

std::filesystem::path source_dir() {
  return PLANEMESH_SOURCE_DIR;
}
std::filesystem::path cli_path() {
  return PLANEMESH_CLI_PATH;
}

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("planemesh-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

CommandResult run_command(const std::string& command) {
  static int counter = 0;
  const auto dir = scratch_dir("cmd" + std::to_string(counter++));
  const auto out = dir / "out";
  const auto err = dir / "err";
  CommandResult result;
  const std::string full = command + " >" + out.string() + " 2>" + err.string();
  const int raw = std::system(full.c_str());
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  result.out = slurp(out);
  result.err = slurp(err);
  std::filesystem::remove_all(dir);
  return result;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::optional<std::string> python_with_module(const std::string& module) {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    if (run_command(std::string(python) + " -c 'import " + module + "'").status == 0) return python;
  }
  return std::nullopt;
}

}  // namespace planemesh::testing
