#include "io/poly_points.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

#include "planemesh/error.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh::io::detail {
namespace {

using Neighbors = std::vector<std::array<TriangleId, 3>>;

// Halvings of the offset of a hole point from its edge before the next edge is tried: 2^-60 of
// an edge is below the resolution of its coordinates.
constexpr int kMaxHalvings = 60;
constexpr std::size_t kMaxEdgesTried = 16;

std::uint64_t edge_key(VertexId a, VertexId b) {
  return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

// Edge k of a triangle runs counter-clockwise from corner k + 1 to corner k + 2, the triangle
// on its left.
struct BoundaryEdge {
  VertexId from;
  VertexId to;
};

struct Box {
  double min_x, min_y, max_x, max_y;
};

Box box_of(Point a, Point b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

bool overlap(const Box& a, const Box& b) {
  return a.min_x <= b.max_x && b.min_x <= a.max_x && a.min_y <= b.max_y && b.min_y <= a.max_y;
}

bool lexicographically_less(Point a, Point b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// The boundary edges of the mesh, chained into loops, each loop the boundary of one part of the
// plane the mesh leaves uncovered: the edges in order, the mesh on their left. Where several
// loops meet at a vertex, an edge arriving from a is followed by the first boundary edge leaving
// the vertex counter-clockwise from the direction back to a: the uncovered part on the edge's
// right spans the angle between them.
class BoundaryLoops {
 public:
  explicit BoundaryLoops(const Mesh& mesh, std::vector<BoundaryEdge> edges)
      : mesh_(mesh), edges_(std::move(edges)), first_(mesh.points.size() + 1, 0) {
    for (const BoundaryEdge& e : edges_) ++first_[e.from + 1];
    for (std::size_t v = 0; v < mesh.points.size(); ++v) first_[v + 1] += first_[v];
    leaving_.resize(edges_.size());
    std::vector<std::size_t> fill(first_.begin(), first_.end() - 1);
    for (std::size_t e = 0; e < edges_.size(); ++e) leaving_[fill[edges_[e].from]++] = e;
  }

  std::vector<std::vector<BoundaryEdge>> loops() const {
    std::vector<std::vector<BoundaryEdge>> result;
    std::vector<bool> visited(edges_.size(), false);
    for (std::size_t start = 0; start < edges_.size(); ++start) {
      if (visited[start]) continue;
      std::vector<BoundaryEdge> loop;
      for (std::size_t e = start; !visited[e]; e = successor(e)) {
        visited[e] = true;
        loop.push_back(edges_[e]);
      }
      if (loop.back().to != edges_[start].from) fail(edges_[start].from);
      result.push_back(std::move(loop));
    }
    return result;
  }

 private:
  [[noreturn]] void fail(VertexId v) const {
    throw Error(ErrorCode::kInvalidInput,
                "cannot write the mesh's .poly holes: its boundary does not close into loops at "
                "vertex " +
                    std::to_string(v));
  }

  std::size_t successor(std::size_t e) const {
    const VertexId pivot = edges_[e].to;
    const std::size_t begin = first_[pivot];
    const std::size_t end = first_[pivot + 1];
    if (begin == end) fail(pivot);
    if (end - begin == 1) return leaving_[begin];
    const Point centre = mesh_.points[pivot];
    const Point back = mesh_.points[edges_[e].from];
    // Directions counter-clockwise from `back`: first those within half a turn of it.
    const auto first_half = [&](Point p) {
      const Sign side = orient2d(centre, back, p);
      return side == Sign::kPositive ||
             (side == Sign::kZero && dot_sign(back, centre, p) == Sign::kNegative);
    };
    std::size_t best = leaving_[begin];
    for (std::size_t i = begin + 1; i < end; ++i) {
      const Point candidate = mesh_.points[edges_[leaving_[i]].to];
      const Point current = mesh_.points[edges_[best].to];
      const bool candidate_first = first_half(candidate);
      if (candidate_first != first_half(current)) {
        if (candidate_first) best = leaving_[i];
      } else if (orient2d(centre, candidate, current) == Sign::kPositive) {
        best = leaving_[i];
      }
    }
    return best;
  }

  const Mesh& mesh_;
  std::vector<BoundaryEdge> edges_;
  std::vector<std::size_t> first_;  // edges leaving vertex v: leaving_[first_[v] .. first_[v + 1])
  std::vector<std::size_t> leaving_;
};

// A hole loop runs clockwise around its hole, so it turns right at its lexicographically smallest
// vertex (where it cannot run straight on: both neighbours lie on the same side of it).
bool is_hole(const Mesh& mesh, const std::vector<BoundaryEdge>& loop) {
  std::size_t lowest = 0;
  for (std::size_t i = 1; i < loop.size(); ++i) {
    if (lexicographically_less(mesh.points[loop[i].from], mesh.points[loop[lowest].from]))
      lowest = i;
  }
  const BoundaryEdge& in = loop[(lowest + loop.size() - 1) % loop.size()];
  const BoundaryEdge& out = loop[lowest];
  return orient2d(mesh.points[in.from], mesh.points[out.from], mesh.points[out.to]) ==
         Sign::kNegative;
}

class HoleFinder {
 public:
  HoleFinder(const Mesh& mesh, std::vector<BoundaryEdge> boundary)
      : mesh_(mesh), boundary_(std::move(boundary)) {
    boxes_.reserve(boundary_.size());
    for (const BoundaryEdge& e : boundary_)
      boxes_.push_back(box_of(mesh_.points[e.from], mesh_.points[e.to]));
  }

  // A point strictly inside the hole on the right of the loop: a corner p of a triangle
  // (a, p, b) on the right of one of its edges a -> b that no other boundary edge touches, so
  // that the whole triangle but its edge a b lies in the hole.
  Point point_in(const std::vector<BoundaryEdge>& loop) const {
    std::vector<std::size_t> order(loop.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    const auto squared_length = [&](std::size_t i) {
      const Point a = mesh_.points[loop[i].from];
      const Point b = mesh_.points[loop[i].to];
      return (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
    };
    const std::size_t tried = std::min(order.size(), kMaxEdgesTried);
    std::partial_sort(
        order.begin(), order.begin() + static_cast<std::ptrdiff_t>(tried), order.end(),
        [&](std::size_t i, std::size_t j) { return squared_length(i) > squared_length(j); });
    for (std::size_t n = 0; n < tried; ++n) {
      const BoundaryEdge& edge = loop[order[n]];
      const Point a = mesh_.points[edge.from];
      const Point b = mesh_.points[edge.to];
      const double dx = b.x - a.x;
      const double dy = b.y - a.y;
      const Point middle{a.x + 0.5 * dx, a.y + 0.5 * dy};
      double offset = 0.5;
      for (int halving = 0; halving < kMaxHalvings; ++halving, offset *= 0.5) {
        const Point p{middle.x + offset * dy, middle.y - offset * dx};
        if (orient2d(a, b, p) == Sign::kNegative && untouched(edge, p)) return p;
      }
    }
    const Point corner = mesh_.points[loop.front().from];
    throw Error(ErrorCode::kInvalidInput,
                "cannot write the mesh's .poly holes: no hole point fits in the hole at vertex " +
                    std::to_string(loop.front().from) + " (" + std::to_string(corner.x) + ", " +
                    std::to_string(corner.y) + ")");
  }

 private:
  // Whether no boundary edge but `edge` meets the closed triangle (a, p, b), a = edge.from,
  // b = edge.to, other than at a or b.
  bool untouched(const BoundaryEdge& edge, Point p) const {
    const Point a = mesh_.points[edge.from];
    const Point b = mesh_.points[edge.to];
    const Box box{std::min({a.x, b.x, p.x}), std::min({a.y, b.y, p.y}), std::max({a.x, b.x, p.x}),
                  std::max({a.y, b.y, p.y})};
    for (std::size_t i = 0; i < boundary_.size(); ++i) {
      if (!overlap(box, boxes_[i])) continue;
      const BoundaryEdge& other = boundary_[i];
      const bool at_a = other.from == edge.from || other.to == edge.from;
      const bool at_b = other.from == edge.to || other.to == edge.to;
      if (at_a && at_b) continue;
      if (at_a || at_b) {
        const VertexId far =
            (other.from == edge.from || other.from == edge.to) ? other.to : other.from;
        const Point o = mesh_.points[far];
        // A segment from a corner enters the triangle only through the corner's closed wedge.
        const bool in_wedge =
            at_a ? orient2d(a, p, o) != Sign::kNegative && orient2d(a, b, o) != Sign::kPositive
                 : orient2d(b, a, o) != Sign::kNegative && orient2d(p, b, o) != Sign::kNegative;
        if (in_wedge) return false;
        continue;
      }
      if (meets(a, p, b, mesh_.points[other.from], mesh_.points[other.to])) return false;
    }
    return true;
  }

  // Whether segment u v meets the closed counter-clockwise triangle (x, y, z): no line of a
  // triangle side, nor the segment's line, separates them strictly.
  static bool meets(Point x, Point y, Point z, Point u, Point v) {
    const Point corners[3] = {x, y, z};
    for (int k = 0; k < 3; ++k) {
      const Point from = corners[k];
      const Point to = corners[(k + 1) % 3];
      if (orient2d(from, to, u) == Sign::kNegative && orient2d(from, to, v) == Sign::kNegative)
        return false;
    }
    const Sign sx = orient2d(u, v, x);
    const Sign sy = orient2d(u, v, y);
    const Sign sz = orient2d(u, v, z);
    const bool all_left = sx == Sign::kPositive && sy == Sign::kPositive && sz == Sign::kPositive;
    const bool all_right = sx == Sign::kNegative && sy == Sign::kNegative && sz == Sign::kNegative;
    return !all_left && !all_right;
  }

  const Mesh& mesh_;
  std::vector<BoundaryEdge> boundary_;
  std::vector<Box> boxes_;
};

bool strictly_inside(Point p, Point a, Point b, Point c) {
  return orient2d(a, b, p) == Sign::kPositive && orient2d(b, c, p) == Sign::kPositive &&
         orient2d(c, a, p) == Sign::kPositive;
}

// One point per part of the mesh bounded by segments: the centroid of its largest triangle, or
// of another one when rounding puts that centroid on or outside the triangle's sides.
std::vector<RegionPoint> region_points(const Mesh& mesh, const Neighbors& neighbors,
                                       const std::vector<std::uint64_t>& segment_keys) {
  const auto is_segment = [&](VertexId a, VertexId b) {
    return std::binary_search(segment_keys.begin(), segment_keys.end(), edge_key(a, b));
  };
  const auto doubled_area = [&](std::size_t t) {
    const auto& c = mesh.triangles[t];
    const Point a = mesh.points[c[0]], b = mesh.points[c[1]], d = mesh.points[c[2]];
    return (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
  };
  std::vector<RegionPoint> result;
  std::vector<bool> seen(mesh.triangles.size(), false);
  std::vector<std::size_t> part;
  for (std::size_t start = 0; start < mesh.triangles.size(); ++start) {
    if (seen[start]) continue;
    part.assign(1, start);
    seen[start] = true;
    for (std::size_t i = 0; i < part.size(); ++i) {
      const std::size_t t = part[i];
      const auto& c = mesh.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const TriangleId next = neighbors[t][k];
        if (next == kInvalid || seen[next] || is_segment(c[(k + 1) % 3], c[(k + 2) % 3])) continue;
        seen[next] = true;
        part.push_back(next);
      }
    }
    std::stable_sort(part.begin(), part.end(), [&](std::size_t s, std::size_t t) {
      return doubled_area(s) > doubled_area(t);
    });
    const auto placed = std::find_if(part.begin(), part.end(), [&](std::size_t t) {
      const auto& c = mesh.triangles[t];
      const Point a = mesh.points[c[0]], b = mesh.points[c[1]], d = mesh.points[c[2]];
      const Point centroid{(a.x + b.x + d.x) / 3.0, (a.y + b.y + d.y) / 3.0};
      if (!strictly_inside(centroid, a, b, d)) return false;
      result.push_back({centroid, mesh.triangle_regions[t]});
      return true;
    });
    if (placed == part.end()) {
      throw Error(ErrorCode::kInvalidInput,
                  "cannot write the mesh's .poly regions: no triangle of the part with triangle " +
                      std::to_string(start) + " holds its own centroid");
    }
  }
  return result;
}

}  // namespace

PolyPoints poly_points(const Mesh& mesh, const Neighbors& neighbors) {
  std::vector<std::uint64_t> segment_keys;
  segment_keys.reserve(mesh.segments.size());
  for (const MeshSegment& s : mesh.segments) segment_keys.push_back(edge_key(s.a, s.b));
  std::sort(segment_keys.begin(), segment_keys.end());
  std::vector<BoundaryEdge> boundary;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (neighbors[t][k] != kInvalid) continue;
      const BoundaryEdge e{mesh.triangles[t][(k + 1) % 3], mesh.triangles[t][(k + 2) % 3]};
      if (!std::binary_search(segment_keys.begin(), segment_keys.end(), edge_key(e.from, e.to)))
        return {};
      boundary.push_back(e);
    }
  }
  PolyPoints result;
  if (!boundary.empty()) {
    const HoleFinder finder(mesh, boundary);
    for (const auto& loop : BoundaryLoops(mesh, boundary).loops()) {
      if (is_hole(mesh, loop)) result.holes.push_back(finder.point_in(loop));
    }
  }
  if (!mesh.triangle_regions.empty()) result.regions = region_points(mesh, neighbors, segment_keys);
  return result;
}

}  // namespace planemesh::io::detail
