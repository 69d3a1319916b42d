// The small input angles that the improvement may leave, or make, triangles below the angle
// guarantee in (see ForcedAngles).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "improve/improve_internal.hpp"

namespace planemesh::improve {

namespace {

std::uint64_t pair_key(EdgeId e, EdgeId f) {
  if (e > f) std::swap(e, f);
  return (static_cast<std::uint64_t>(e) << 32) | f;
}

// The angle at v of the counter-clockwise triangle (v, q, r), in radians.
double angle_at(const Point& v, const Point& q, const Point& r) {
  const double qx = q.x - v.x, qy = q.y - v.y;
  const double rx = r.x - v.x, ry = r.y - v.y;
  return std::atan2(qx * ry - qy * rx, qx * rx + qy * ry);
}

}  // namespace

bool ForcedAngles::forces(const std::array<VertexId, 3>& corners) const {
  if (pairs.empty()) return false;
  std::array<std::span<const EdgeId>, 3> edges;
  for (int i = 0; i < 3; ++i) {
    const VertexId v = corners[i];
    if (v < apex.size() && apex[v]) return true;
    if (const auto it = edges_of_vertex.find(v); it != edges_of_vertex.end()) {
      edges[i] = it->second;
    } else if (v < edge_of_node.size() && edge_of_node[v] != kInvalid) {
      edges[i] = {&edge_of_node[v], 1};
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      for (const EdgeId e : edges[i]) {
        for (const EdgeId f : edges[j]) {
          if (e != f && pairs.contains(pair_key(e, f))) return true;
        }
      }
    }
  }
  return false;
}

ForcedAngles find_forced_angles(const Triangulation& mesh,
                                std::span<const ConstraintSegment> segments, double guarantee) {
  ForcedAngles forced;
  if (guarantee <= 0.0) return forced;
  // The guarantee is sin^2 of the angle bound.
  const double bound = std::asin(std::sqrt(std::min(guarantee, 1.0)));
  const std::size_t n = mesh.vertex_count();
  const auto fixed = [&](VertexId v) { return (mesh.vertex_flags(v) & kVertexFixed) != 0; };
  std::unordered_map<std::uint64_t, EdgeId> edge_of_segment;  // those at a domain vertex
  forced.edge_of_node.assign(n, kInvalid);
  for (const ConstraintSegment& s : segments) {
    if (s.a >= n || s.b >= n) continue;
    if (fixed(s.a) || fixed(s.b)) edge_of_segment.emplace(pair_key(s.a, s.b), s.edge);
    for (const VertexId v : {s.a, s.b}) {
      if (!fixed(v)) {
        forced.edge_of_node[v] = s.edge;
        continue;
      }
      std::vector<EdgeId>& edges = forced.edges_of_vertex[v];
      if (std::find(edges.begin(), edges.end(), s.edge) == edges.end()) edges.push_back(s.edge);
    }
  }
  // Around each domain vertex: the sectors between consecutive constrained edges, measured
  // through the triangles of one fan (a vertex where the domain touches itself has several; the
  // others are left out, which only forbids more).
  Ring ring;
  forced.apex.assign(n, 0);
  for (const auto& entry : forced.edges_of_vertex) {
    const VertexId v =
        entry.first;  // a named variable: lambdas cannot capture a binding in clang 14
    if (entry.second.size() < 2 || mesh.vertex_triangle(v) == kInvalid) continue;
    collect_ring(mesh, v, ring);
    const std::size_t count = ring.triangles.size();
    // The vertex at ring position i (i <= count for an open ring, which has count + 1).
    const auto at = [&](std::size_t i) { return ring.vertices[ring.closed ? i % count : i]; };
    // The domain edge of the constrained edge from v to position i, or kInvalid.
    const auto edge_at = [&](std::size_t i) -> EdgeId {
      const auto it = edge_of_segment.find(pair_key(v, at(i)));
      return it == edge_of_segment.end() ? kInvalid : it->second;
    };
    std::size_t first = 0;
    while (first < count && edge_at(first) == kInvalid) ++first;
    if (first == count) continue;
    const std::size_t end = ring.closed ? first + count : count;
    const Point& p = mesh.point(v);
    double sector = 0.0;
    std::size_t from = first;
    for (std::size_t i = first; i < end; ++i) {
      sector += angle_at(p, mesh.point(at(i)), mesh.point(at(i + 1)));
      const EdgeId f = edge_at(i + 1);
      if (f == kInvalid) continue;
      const EdgeId e = edge_at(from);
      if (sector < bound && e != f) {
        forced.pairs.insert(pair_key(e, f));
        forced.apex[v] = 1;
      }
      sector = 0.0;
      from = i + 1;
    }
  }
  if (forced.pairs.empty()) forced = {};
  return forced;
}

}  // namespace planemesh::improve
