#include "delaunay/locate.hpp"

#include <cmath>
#include <string>

#include "planemesh/error.hpp"

namespace planemesh {

namespace {

// Cosine of the angle between the outward normal of edge (a, b) of a counter-clockwise triangle
// and the direction from the edge's midpoint to p.
double exit_score(const Point& a, const Point& b, const Point& p) {
  const double nx = b.y - a.y;
  const double ny = a.x - b.x;
  const double dx = p.x - 0.5 * (a.x + b.x);
  const double dy = p.y - 0.5 * (a.y + b.y);
  const double norm = std::sqrt((nx * nx + ny * ny) * (dx * dx + dy * dy));
  return norm > 0 ? (nx * dx + ny * dy) / norm : 0.0;
}

}  // namespace

Location classify_inside(TriangleId t, const Sign (&side)[3]) {
  int zeros = 0;
  int zero_edge = -1;
  int nonzero_edge = -1;
  for (int k = 0; k < 3; ++k) {
    if (side[k] == Sign::kZero) {
      ++zeros;
      zero_edge = k;
    } else {
      nonzero_edge = k;
    }
  }
  if (zeros == 0) return {LocationKind::kInTriangle, t, -1};
  if (zeros == 1) return {LocationKind::kOnEdge, t, zero_edge};
  // On two edge lines: the vertex they share is the one opposite the third edge.
  return {LocationKind::kOnVertex, t, nonzero_edge};
}

Location locate_by_walk(const Triangulation& mesh, const Point& p, TriangleId start,
                        std::uint64_t& steps) {
  TriangleId t = start;
  int entered_by = -1;
  const std::size_t limit = 4 * mesh.live_triangle_count() + 64;
  for (std::size_t step = 0; step < limit; ++step) {
    const auto v = mesh.vertices(t);
    const Point* corner[3] = {&mesh.point(v[0]), &mesh.point(v[1]), &mesh.point(v[2])};
    Sign side[3];
    int exits[2];
    int exit_count = 0;
    for (int k = 0; k < 3; ++k) {
      // The walk came through this edge, so p is strictly on this triangle's side of it.
      side[k] = k == entered_by ? Sign::kPositive
                                : orient2d(*corner[next_index(k)], *corner[prev_index(k)], p);
      if (side[k] == Sign::kNegative) exits[exit_count++] = k;
    }
    if (exit_count == 0) {
      ++steps;
      return classify_inside(t, side);
    }
    int exit = exits[0];
    if (exit_count == 2) {
      const int other = exits[1];
      if (exit_score(*corner[next_index(other)], *corner[prev_index(other)], p) >
          exit_score(*corner[next_index(exit)], *corner[prev_index(exit)], p)) {
        exit = other;
      }
    }
    const HalfEdge across = mesh.twin(half_edge(t, exit));
    ++steps;
    if (across == kInvalid) return {LocationKind::kOutside, t, exit};
    t = triangle_of(across);
    entered_by = local_of(across);
  }
  throw Error(ErrorCode::kInternal, "point location did not terminate while walking toward (" +
                                        std::to_string(p.x) + ", " + std::to_string(p.y) + ")");
}

HalfEdge find_half_edge(const Triangulation& mesh, VertexId a, VertexId b) {
  const TriangleId start = mesh.vertex_triangle(a);
  if (start == kInvalid) return kInvalid;
  // Counter-clockwise first: the half-edge a -> v[i+1] of each triangle around a.
  TriangleId t = start;
  for (;;) {
    const int i = mesh.index_of(t, a);
    if (mesh.vertex(t, next_index(i)) == b) return half_edge(t, prev_index(i));
    if (mesh.vertex(t, prev_index(i)) == b) return mesh.twin(half_edge(t, next_index(i)));
    const HalfEdge across = mesh.twin(half_edge(t, next_index(i)));
    if (across == kInvalid) break;
    t = triangle_of(across);
    if (t == start) return kInvalid;  // all the way round an interior vertex
  }
  // A boundary vertex: the triangles clockwise from the start were not visited yet.
  t = start;
  for (;;) {
    const int i = mesh.index_of(t, a);
    const HalfEdge across = mesh.twin(half_edge(t, prev_index(i)));
    if (across == kInvalid) return kInvalid;
    t = triangle_of(across);
    const int j = mesh.index_of(t, a);
    if (mesh.vertex(t, next_index(j)) == b) return half_edge(t, prev_index(j));
    if (mesh.vertex(t, prev_index(j)) == b) return mesh.twin(half_edge(t, next_index(j)));
  }
}

namespace {

// The triangle around vertex a whose wedge contains the direction toward p, as the triangle and
// the local index of a in it; kInvalid when p lies outside every wedge (a on the mesh boundary).
std::pair<TriangleId, int> wedge_towards(const Triangulation& mesh, VertexId a, const Point& p) {
  const TriangleId start = mesh.vertex_triangle(a);
  const Point& pa = mesh.point(a);
  TriangleId t = start;
  for (int pass = 0; pass < 2; ++pass) {
    // Pass 0 rotates counter-clockwise, pass 1 clockwise from the start (for boundary vertices).
    t = start;
    for (;;) {
      const int i = mesh.index_of(t, a);
      const Point& q1 = mesh.point(mesh.vertex(t, next_index(i)));
      const Point& q2 = mesh.point(mesh.vertex(t, prev_index(i)));
      if (orient2d(pa, q1, p) != Sign::kNegative && orient2d(pa, q2, p) != Sign::kPositive) {
        return {t, i};
      }
      const HalfEdge across = mesh.twin(half_edge(t, pass == 0 ? next_index(i) : prev_index(i)));
      if (across == kInvalid) break;
      t = triangle_of(across);
      if (t == start) return {kInvalid, -1};
    }
  }
  return {kInvalid, -1};
}

}  // namespace

Location locate_from_vertex(const Triangulation& mesh, VertexId from, const Point& p,
                            std::uint64_t& steps) {
  const std::size_t limit = 4 * mesh.live_triangle_count() + 64;
  VertexId origin = from;
  for (std::size_t step = 0; step < limit; ++step) {
    const auto [t0, i0] = wedge_towards(mesh, origin, p);
    if (t0 == kInvalid) return {LocationKind::kOutside, mesh.vertex_triangle(origin), -1};
    if (mesh.point(origin) == p) return {LocationKind::kOnVertex, t0, i0};
    // In the wedge triangle, the line from the origin leaves through the edge opposite it.
    TriangleId t = t0;
    int entry = -1;  // local index of the edge the walk entered t through; -1 for the wedge
    int apex_of_entry = i0;
    for (; step < limit; ++step) {
      ++steps;
      const auto v = mesh.vertices(t);
      Sign side[3];
      for (int k = 0; k < 3; ++k) {
        side[k] = k == entry
                      ? Sign::kPositive
                      : orient2d(mesh.point(v[next_index(k)]), mesh.point(v[prev_index(k)]), p);
      }
      if (side[0] != Sign::kNegative && side[1] != Sign::kNegative && side[2] != Sign::kNegative) {
        return classify_inside(t, side);
      }
      // The line crosses the entry triangle's far side: for the wedge, the edge opposite the
      // origin; otherwise one of the two edges beside the apex w opposite the entry edge.
      int exit;
      if (entry < 0) {
        // p beyond a wedge side: the line runs through that side's far vertex.
        const VertexId q1 = v[next_index(apex_of_entry)];
        const VertexId q2 = v[prev_index(apex_of_entry)];
        if (orient2d(mesh.point(origin), mesh.point(q1), p) == Sign::kZero) {
          origin = q1;
          break;
        }
        if (orient2d(mesh.point(origin), mesh.point(q2), p) == Sign::kZero) {
          origin = q2;
          break;
        }
        exit = apex_of_entry;
      } else {
        const Point& w = mesh.point(v[entry]);
        const Sign turn = orient2d(mesh.point(origin), p, w);
        if (turn == Sign::kZero) {
          origin = v[entry];  // the line runs through w: continue from there
          break;
        }
        // w left of the line: the line crosses the edge from w to the right-hand vertex.
        exit = turn == Sign::kPositive ? next_index(entry) : prev_index(entry);
      }
      const HalfEdge across = mesh.twin(half_edge(t, exit));
      if (across == kInvalid) return {LocationKind::kOutside, t, exit};
      t = triangle_of(across);
      entry = local_of(across);
    }
  }
  throw Error(ErrorCode::kInternal, "point location along a segment did not terminate toward (" +
                                        std::to_string(p.x) + ", " + std::to_string(p.y) + ")");
}

}  // namespace planemesh
