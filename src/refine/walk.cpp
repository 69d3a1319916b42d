#include "refine/walk.hpp"

#include <string>

#include "planemesh/error.hpp"

namespace planemesh {

namespace {

WalkOutcome stopped(HalfEdge h) {
  return {{LocationKind::kOutside, kInvalid, -1}, h};
}

// p is in t (no side negative): in it, on an edge or on a vertex; a constrained edge stops.
WalkOutcome arrive(const Triangulation& mesh, TriangleId t, const Sign (&side)[3]) {
  const Location where = classify_inside(t, side);
  if (where.kind == LocationKind::kOnEdge && mesh.is_constrained(half_edge(t, where.local)))
    return stopped(half_edge(t, where.local));
  return {where, kInvalid};
}

struct Wedge {
  TriangleId triangle = kInvalid;
  int local = -1;                // index of the pivot vertex in it
  HalfEdge blocking = kInvalid;  // the first constrained edge met when there is no wedge
};

// The triangle around v, reachable from `from` without crossing a constrained edge, whose wedge
// at v contains the direction toward p.
Wedge wedge_towards(const Triangulation& mesh, VertexId v, TriangleId from, const Point& p) {
  const Point& pv = mesh.point(v);
  Wedge none;
  for (int pass = 0; pass < 2; ++pass) {
    // Pass 0 rotates counter-clockwise (across the edge v -> next), pass 1 clockwise.
    TriangleId t = from;
    for (;;) {
      const int i = mesh.index_of(t, v);
      const Point& q1 = mesh.point(mesh.vertex(t, next_index(i)));
      const Point& q2 = mesh.point(mesh.vertex(t, prev_index(i)));
      if (orient2d(pv, q1, p) != Sign::kNegative && orient2d(pv, q2, p) != Sign::kPositive) {
        return {t, i, kInvalid};
      }
      const HalfEdge side = half_edge(t, pass == 0 ? prev_index(i) : next_index(i));
      const HalfEdge across = mesh.twin(side);
      if (across == kInvalid || mesh.is_constrained(side)) {
        if (none.blocking == kInvalid) none.blocking = side;
        break;
      }
      t = triangle_of(across);
      if (t == from) return none;
    }
  }
  return none;
}

}  // namespace

WalkOutcome walk_within_face(const Triangulation& mesh, TriangleId start, const Point& p,
                             std::uint64_t& steps) {
  const auto v0 = mesh.vertices(start);
  const Point& a = mesh.point(v0[0]);
  const Point& b = mesh.point(v0[1]);
  const Point& c = mesh.point(v0[2]);
  const Point s{(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0};
  if (orient2d(a, b, s) != Sign::kPositive || orient2d(b, c, s) != Sign::kPositive ||
      orient2d(c, a, s) != Sign::kPositive) {
    return stopped(kInvalid);
  }
  const std::size_t limit = 4 * mesh.live_triangle_count() + 64;
  TriangleId t = start;
  int entry = -1;
  for (std::size_t step = 0; step < limit; ++step) {
    ++steps;
    const auto v = mesh.vertices(t);
    Sign side[3];
    for (int k = 0; k < 3; ++k) {
      side[k] = k == entry
                    ? Sign::kPositive
                    : orient2d(mesh.point(v[next_index(k)]), mesh.point(v[prev_index(k)]), p);
    }
    if (side[0] != Sign::kNegative && side[1] != Sign::kNegative && side[2] != Sign::kNegative) {
      return arrive(mesh, t, side);
    }
    // The segment leaves t through the edge (u, w), counter-clockwise, with u right of the line
    // s -> p and w left of it; a vertex on the line is passed through.
    int exit = -1;
    VertexId through = kInvalid;
    for (int k = 0; k < 3 && exit < 0 && through == kInvalid; ++k) {
      if (k == entry || side[k] != Sign::kNegative) continue;
      const VertexId u = v[next_index(k)];
      const VertexId w = v[prev_index(k)];
      const Sign su = orient2d(s, p, mesh.point(u));
      const Sign sw = orient2d(s, p, mesh.point(w));
      if (su == Sign::kNegative && sw == Sign::kPositive) {
        exit = k;
      } else if (su == Sign::kZero && sw == Sign::kPositive) {
        through = u;
      } else if (sw == Sign::kZero && su == Sign::kNegative) {
        through = w;
      }
    }
    if (through != kInvalid) {
      // Continue from the vertex: into the wedge the segment enters, and from there across the
      // edge opposite the vertex, or along an edge of the wedge to its far vertex.
      for (; step < limit; ++step) {
        if (mesh.point(through) == p) {
          return {{LocationKind::kOnVertex, t, mesh.index_of(t, through)}, kInvalid};
        }
        const Wedge wedge = wedge_towards(mesh, through, t, p);
        if (wedge.triangle == kInvalid) return stopped(wedge.blocking);
        t = wedge.triangle;
        const int i = wedge.local;
        const VertexId q1 = mesh.vertex(t, next_index(i));
        const VertexId q2 = mesh.vertex(t, prev_index(i));
        const Point& pv = mesh.point(through);
        const VertexId along = orient2d(pv, mesh.point(q1), p) == Sign::kZero   ? q1
                               : orient2d(pv, mesh.point(q2), p) == Sign::kZero ? q2
                                                                                : kInvalid;
        if (along == kInvalid) break;
        // p lies on the ray from the vertex through `along`: before it, on it, or beyond.
        const Sign beyond = dot_sign(pv, mesh.point(along), p);
        if (beyond == Sign::kPositive) {
          const int k = along == q1 ? prev_index(i) : next_index(i);
          const HalfEdge h = half_edge(t, k);
          if (mesh.is_constrained(h)) return stopped(h);
          return {{LocationKind::kOnEdge, t, k}, kInvalid};
        }
        through = along;
      }
      entry = -1;
      const int k = mesh.index_of(t, through);
      if (orient2d(mesh.point(mesh.vertex(t, next_index(k))),
                   mesh.point(mesh.vertex(t, prev_index(k))), p) != Sign::kNegative) {
        Sign inside[3];
        for (int j = 0; j < 3; ++j) {
          inside[j] = orient2d(mesh.point(mesh.vertex(t, next_index(j))),
                               mesh.point(mesh.vertex(t, prev_index(j))), p);
        }
        return arrive(mesh, t, inside);
      }
      exit = k;
    }
    if (exit < 0) {
      throw Error(ErrorCode::kInternal, "the walk toward (" + std::to_string(p.x) + ", " +
                                            std::to_string(p.y) + ") found no exit");
    }
    const HalfEdge h = half_edge(t, exit);
    const HalfEdge across = mesh.twin(h);
    if (across == kInvalid || mesh.is_constrained(h)) return stopped(h);
    t = triangle_of(across);
    entry = local_of(across);
  }
  throw Error(ErrorCode::kInternal, "the walk toward (" + std::to_string(p.x) + ", " +
                                        std::to_string(p.y) + ") did not terminate");
}

}  // namespace planemesh
