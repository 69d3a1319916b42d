// Quality figures of a whole mesh.
//
// Vertex degrees come from the triangles alone, not from the neighbour arrays, so that they are
// right for any triangle list: each vertex gathers the other two vertices of every triangle it is
// in, and its degree is the number of distinct ones among them. The lists are laid out in one
// array by counting first, which keeps the cost linear with one small sort per vertex.
//
// Areas are signed, so that an inverted triangle shows as a negative minimum area.
#include "planemesh/quality.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "planemesh/error.hpp"

namespace planemesh {

namespace {

constexpr double kAngleBinDegrees = 10.0;

void check_vertices(const Mesh& mesh) {
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexId v : mesh.triangles[t]) {
      if (v >= mesh.points.size()) {
        throw Error(ErrorCode::kInvalidInput, "quality_stats: triangle " + std::to_string(t) +
                                                  " names vertex " + std::to_string(v) +
                                                  ", but the mesh has " +
                                                  std::to_string(mesh.points.size()) + " vertices");
      }
    }
  }
}

// The bin of [0, 10), [10, 20), ... [50, 60]; a NaN angle counts in the first.
std::size_t angle_bin(double degrees, std::size_t bins) {
  std::size_t bin = 0;
  while (bin + 1 < bins && degrees >= kAngleBinDegrees * static_cast<double>(bin + 1)) ++bin;
  return bin;
}

void count_degrees(const Mesh& mesh, QualityStats& stats) {
  const std::size_t n = mesh.points.size();
  std::vector<std::size_t> start(n + 1, 0);
  for (const auto& triangle : mesh.triangles) {
    for (const VertexId v : triangle) start[v + 1] += 2;
  }
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<VertexId> others(start[n]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (const auto& triangle : mesh.triangles) {
    for (std::size_t k = 0; k < 3; ++k) {
      const VertexId v = triangle[k];
      others[fill[v]++] = triangle[(k + 1) % 3];
      others[fill[v]++] = triangle[(k + 2) % 3];
    }
  }
  auto& histogram = stats.degree_histogram;
  for (std::size_t v = 0; v < n; ++v) {
    if (start[v] == start[v + 1]) continue;
    const auto first = others.begin() + static_cast<std::ptrdiff_t>(start[v]);
    const auto last = others.begin() + static_cast<std::ptrdiff_t>(start[v + 1]);
    std::sort(first, last);
    const auto degree = static_cast<std::size_t>(std::unique(first, last) - first);
    ++histogram[std::min(degree, histogram.size() - 1)];
  }
}

}  // namespace

QualityStats quality_stats(const Mesh& mesh) {
  check_vertices(mesh);
  QualityStats stats;
  stats.triangles = mesh.triangles.size();
  if (mesh.triangles.empty()) return stats;

  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  stats.min_alpha = kInfinity;
  stats.min_angle = kInfinity;
  stats.max_angle = -kInfinity;
  stats.min_area = kInfinity;
  stats.max_area = -kInfinity;
  double alpha_sum = 0.0;
  for (const auto& triangle : mesh.triangles) {
    const Point& a = mesh.points[triangle[0]];
    const Point& b = mesh.points[triangle[1]];
    const Point& c = mesh.points[triangle[2]];
    const double alpha = alpha_quality(a, b, c);
    const double smallest = min_angle_degrees(a, b, c);
    const double area = signed_area(a, b, c);
    stats.min_alpha = std::min(stats.min_alpha, alpha);
    alpha_sum += alpha;
    stats.min_angle = std::min(stats.min_angle, smallest);
    stats.max_angle = std::max(stats.max_angle, max_angle_degrees(a, b, c));
    stats.min_area = std::min(stats.min_area, area);
    stats.max_area = std::max(stats.max_area, area);
    ++stats.min_angle_histogram[angle_bin(smallest, stats.min_angle_histogram.size())];
  }
  stats.mean_alpha = alpha_sum / static_cast<double>(mesh.triangles.size());
  count_degrees(mesh, stats);
  return stats;
}

}  // namespace planemesh
