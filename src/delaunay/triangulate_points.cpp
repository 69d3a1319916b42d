// The point-set driver of the Delaunay stage: validate, order, insert into the enclosing
// rectangle, remove the rectangle while restoring the convex hull.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "delaunay/enclosing_rectangle.hpp"
#include "delaunay/insert_vertices.hpp"
#include "planemesh/delaunay.hpp"

namespace planemesh {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

[[noreturn]] void throw_degenerate(std::size_t count, std::size_t distinct) {
  std::ostringstream text;
  if (distinct < 3) {
    text << "no triangle: fewer than three distinct points (" << count << " given, " << distinct
         << " distinct)";
  } else {
    text << "no triangle: all " << distinct << " distinct points are collinear";
  }
  throw Error(ErrorCode::kDegenerate, text.str());
}

}  // namespace

DelaunayResult triangulate_points(std::span<const Point> points, const DelaunayOptions& options) {
  DelaunayResult result;
  if (points.empty()) throw_degenerate(0, 0);
  const BoundingBox box = bounding_box_of_finite(points);

  auto start = Clock::now();
  const std::vector<VertexId> order = insertion_order(points, options.order, options.seed);
  result.stats.order_seconds = seconds_since(start);

  // The working vertex ids are insertion ranks: consecutive insertions then touch neighbouring
  // memory. The input numbering is restored at the end.
  start = Clock::now();
  Triangulation& mesh = result.triangulation;
  mesh.reserve(points.size() + 4, 2 * points.size() + 8);
  // The gather reads the input in the order's random sequence: fetching ahead hides the misses.
  constexpr std::size_t kPrefetchDistance = 16;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i + kPrefetchDistance < order.size())
      __builtin_prefetch(&points[order[i + kPrefetchDistance]]);
    mesh.add_vertex(points[order[i]], 1.0, kVertexFixed);
  }
  const VertexId first_corner = add_enclosing_rectangle(mesh, box);

  LargeArray<VertexId> ranks(points.size());
  for (std::size_t i = 0; i < ranks.size(); ++i) ranks[i] = static_cast<VertexId>(i);
  insert_vertices(mesh, ranks, first_corner, options, result.stats, result.duplicates);
  for (DuplicatePoint& d : result.duplicates) d = {order[d.vertex], order[d.kept]};
  result.stats.insert_seconds = seconds_since(start);

  start = Clock::now();
  remove_enclosing_rectangle(mesh, first_corner);
  mesh.renumber_vertices(order);
  result.stats.hull_seconds = seconds_since(start);
  if (mesh.live_triangle_count() == 0) {
    throw_degenerate(points.size(), points.size() - result.duplicates.size());
  }
  std::sort(result.duplicates.begin(), result.duplicates.end(),
            [](const DuplicatePoint& a, const DuplicatePoint& b) { return a.vertex < b.vertex; });

  for (const DuplicatePoint& d : result.duplicates) {
    std::ostringstream text;
    text.precision(17);
    text << "point " << d.vertex << " at (" << points[d.vertex].x << ", " << points[d.vertex].y
         << ") duplicates point " << d.kept << ": merged";
    result.diagnostics.push_back({Diagnostic::Level::kWarning, text.str()});
  }
  return result;
}

Mesh to_mesh(const Triangulation& triangulation) {
  Mesh mesh;
  mesh.points.assign(triangulation.points().begin(), triangulation.points().end());
  const auto capacity = static_cast<TriangleId>(triangulation.triangle_capacity());
  std::vector<TriangleId> dense(capacity, kInvalid);
  TriangleId next = 0;
  for (TriangleId t = 0; t < capacity; ++t) {
    if (triangulation.is_live(t)) dense[t] = next++;
  }
  mesh.triangles.reserve(next);
  mesh.neighbors.reserve(next);
  mesh.triangle_regions.reserve(next);
  for (TriangleId t = 0; t < capacity; ++t) {
    if (dense[t] == kInvalid) continue;
    mesh.triangles.push_back(triangulation.vertices(t));
    std::array<TriangleId, 3> around{};
    for (int k = 0; k < 3; ++k) {
      const TriangleId n = triangulation.neighbor(t, k);
      around[k] = n == kInvalid ? kInvalid : dense[n];
    }
    mesh.neighbors.push_back(around);
    mesh.triangle_regions.push_back(triangulation.region(t));
  }
  return mesh;
}

}  // namespace planemesh
