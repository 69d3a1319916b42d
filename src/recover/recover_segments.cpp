// Boundary recovery. Every segment is looked up by rotating around its first vertex; the missing
// ones are recovered by the selected method, and each segment is marked constrained as soon as it
// is present, so later insertions and flips keep it.
//
// Split (Fig. 15): the midpoint is computed on the segment's curve at the mean parameter, located
// by walking from the segment's first vertex along the chord, and inserted by constrained
// Delaunay insertion. Each half goes back on the work stack. The midpoint is rounded to doubles:
// where another boundary edge runs within an ulp or two of the curve, it can land on a node or
// on a constrained edge, and its halves would run along or across that edge. Such a segment is
// recovered by swaps instead, which keeps its chord and so needs no new point; so is one whose
// splits reach the depth or count bound (two edges running closer than their nodes' spacing,
// whose halves would have to shrink to the gap: a sliver 1e-300 wide).
//
// Swap (Fig. 16): the edges crossing the segment are collected by walking from its first vertex
// and queued; the first queued edge is flipped when its quadrilateral is strictly convex (else it
// goes to the back of the queue), and a new diagonal that still crosses the segment is queued
// again. In the plane some order always succeeds; a bound on the queue turns a bug into an
// error. Edges are queued by their end vertices, because flips renumber half-edges. Afterwards
// Lawson flips restore the constrained Delaunay property around the swapped area.
#include "recover/recover_segments.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <sstream>

#include "delaunay/lawson.hpp"
#include "delaunay/locate.hpp"
#include "delaunay/point_inserter.hpp"

namespace planemesh {

namespace {

std::string describe_segment(const Triangulation& mesh, const ConstraintSegment& s) {
  std::ostringstream text;
  text.precision(17);
  text << "segment (" << s.a << ", " << s.b << ") of edge " << s.edge << " from ("
       << mesh.point(s.a).x << ", " << mesh.point(s.a).y << ") to (" << mesh.point(s.b).x << ", "
       << mesh.point(s.b).y << ")";
  return text.str();
}

[[noreturn]] void throw_through_vertex(const Triangulation& mesh, const ConstraintSegment& s,
                                       VertexId v) {
  std::ostringstream text;
  text.precision(17);
  text << describe_segment(mesh, s) << " runs through vertex " << v << " at (" << mesh.point(v).x
       << ", " << mesh.point(v).y << ")";
  throw Error(ErrorCode::kInvalidDomain, text.str());
}

[[noreturn]] void throw_crossing(const Triangulation& mesh, const ConstraintSegment& s, VertexId u,
                                 VertexId w) {
  std::ostringstream text;
  text << describe_segment(mesh, s) << " crosses the constrained edge (" << u << ", " << w << ")";
  throw Error(ErrorCode::kInvalidDomain, text.str());
}

bool crosses(const Triangulation& mesh, VertexId a, VertexId b, VertexId c, VertexId d) {
  const Sign c_side = mesh.orient(a, b, c);
  const Sign d_side = mesh.orient(a, b, d);
  if (c_side == Sign::kZero || d_side == Sign::kZero || c_side == d_side) return false;
  const Sign a_side = mesh.orient(c, d, a);
  const Sign b_side = mesh.orient(c, d, b);
  return a_side != Sign::kZero && b_side != Sign::kZero && a_side != b_side;
}

// The edges crossed by segment s, walking from s.a to s.b (the first loop of Fig. 16).
std::vector<std::pair<VertexId, VertexId>> crossing_edges(const Triangulation& mesh,
                                                          const ConstraintSegment& s) {
  std::vector<std::pair<VertexId, VertexId>> crossed;
  const Point& pa = mesh.point(s.a);
  const Point& pb = mesh.point(s.b);
  // The triangle around a whose opposite edge the segment crosses.
  TriangleId t = mesh.vertex_triangle(s.a);
  HalfEdge through = kInvalid;
  for (std::size_t guard = 0; guard < mesh.triangle_capacity() + 1; ++guard) {
    const int i = mesh.index_of(t, s.a);
    const VertexId q1 = mesh.vertex(t, next_index(i));
    const VertexId q2 = mesh.vertex(t, prev_index(i));
    const Sign s1 = orient2d(pa, mesh.point(q1), pb);
    const Sign s2 = orient2d(pa, mesh.point(q2), pb);
    if (s1 == Sign::kZero && dot_sign(mesh.point(q1), pa, pb) == Sign::kPositive)
      throw_through_vertex(mesh, s, q1);
    if (s1 == Sign::kPositive && s2 == Sign::kNegative) {
      through = half_edge(t, i);
      break;
    }
    const HalfEdge across = mesh.twin(half_edge(t, next_index(i)));
    if (across == kInvalid) break;
    t = triangle_of(across);
  }
  if (through == kInvalid)
    throw Error(ErrorCode::kInternal,
                "recovery: no triangle at the start of " + describe_segment(mesh, s));
  for (std::size_t guard = 0; guard < mesh.triangle_capacity() + 1; ++guard) {
    const VertexId u = mesh.origin(through);
    const VertexId w = mesh.destination(through);
    if (mesh.is_constrained(through)) throw_crossing(mesh, s, u, w);
    crossed.emplace_back(u, w);
    const HalfEdge back = mesh.twin(through);
    if (back == kInvalid)
      throw Error(ErrorCode::kInternal,
                  "recovery: walked off the mesh along " + describe_segment(mesh, s));
    const TriangleId next = triangle_of(back);
    const int k = local_of(back);
    const VertexId apex = mesh.vertex(next, k);
    if (apex == s.b) return crossed;
    const Sign turn = orient2d(pa, pb, mesh.point(apex));
    if (turn == Sign::kZero) throw_through_vertex(mesh, s, apex);
    // The segment leaves through the edge between the apex and the entry vertex on its other
    // side. back runs w -> u; u is right of a->b, w left.
    through =
        turn == Sign::kPositive ? half_edge(next, next_index(k)) : half_edge(next, prev_index(k));
  }
  throw Error(ErrorCode::kInternal,
              "recovery: the walk along " + describe_segment(mesh, s) + " did not end");
}

bool strictly_convex_flip(const Triangulation& mesh, HalfEdge h) {
  const HalfEdge g = mesh.twin(h);
  if (g == kInvalid || mesh.is_constrained(h)) return false;
  const VertexId a = mesh.apex(h);
  const VertexId b = mesh.origin(h);
  const VertexId c = mesh.destination(h);
  const VertexId d = mesh.apex(g);
  // The flipped triangles (a, b, d) and (d, c, a) must both be counter-clockwise.
  return mesh.orient(a, b, d) == Sign::kPositive && mesh.orient(d, c, a) == Sign::kPositive;
}

StageProgress recovery_progress(const Triangulation& mesh, std::size_t done, std::size_t total) {
  return {.stage = "boundary recovery",
          .done = done,
          .total = total,
          .unit = "segments",
          .nodes = mesh.vertex_count() - 4};
}

void recover_by_swaps(Triangulation& mesh, const ConstraintSegment& s, RecoveryStats& stats,
                      std::vector<TriangleId>& touched, std::size_t recovered,
                      StageMonitor* monitor) {
  const auto crossed = crossing_edges(mesh, s);
  std::deque<std::pair<VertexId, VertexId>> queue(crossed.begin(), crossed.end());
  const std::size_t limit = 16 * (crossed.size() + 4) * (crossed.size() + 4);
  for (std::size_t round = 0; !queue.empty(); ++round) {
    if (round > limit)
      throw Error(ErrorCode::kInternal,
                  "recovery by swapping did not finish for " + describe_segment(mesh, s));
    if (monitor && monitor->due())
      monitor->checkpoint(recovery_progress(mesh, recovered, stats.segments));
    const auto [u, w] = queue.front();
    queue.pop_front();
    const HalfEdge h = find_half_edge(mesh, u, w);
    if (h == kInvalid) continue;  // already flipped away through another queued edge
    if (!strictly_convex_flip(mesh, h)) {
      queue.emplace_back(u, w);
      continue;
    }
    touched.push_back(triangle_of(h));
    touched.push_back(triangle_of(mesh.twin(h)));
    const HalfEdge diagonal = mesh.flip(h);
    ++stats.swaps;
    const VertexId c = mesh.origin(diagonal);
    const VertexId d = mesh.destination(diagonal);
    if (crosses(mesh, s.a, s.b, c, d)) queue.emplace_back(c, d);
  }
}

// Adds the point m of s (its midpoint on the curve, located at `where`); returns the new vertex.
VertexId split_segment(Triangulation& mesh, PointInserter& inserter, const ConstraintSegment& s,
                       Point m, const Location& where) {
  const double weight = std::sqrt(mesh.weight(s.a) * mesh.weight(s.b));
  const VertexId v = mesh.add_vertex(m, weight, kVertexBoundary);
  const InsertOutcome outcome = inserter.insert(v, where);
  if (outcome.duplicate_of != kInvalid) throw_through_vertex(mesh, s, outcome.duplicate_of);
  if (outcome.split_a != kInvalid) throw_crossing(mesh, s, outcome.split_a, outcome.split_b);
  return v;
}

}  // namespace

RecoveryStats recover_segments(Triangulation& mesh, std::vector<ConstraintSegment>& segments,
                               const CurvePointFunction& curve_point,
                               const RecoveryOptions& options, StageMonitor* monitor) {
  const auto start = std::chrono::steady_clock::now();
  RecoveryStats stats;
  stats.segments = segments.size();
  PointInserter inserter(mesh, Retriangulation::kEmptyCircumcircle);
  std::uint64_t steps = 0;
  std::vector<TriangleId> touched;  // triangles changed by swaps
  std::vector<ConstraintSegment> recovered;
  recovered.reserve(segments.size());
  struct Work {
    ConstraintSegment segment;
    int depth;
  };
  std::vector<Work> stack;
  for (auto it = segments.rbegin(); it != segments.rend(); ++it) stack.push_back({*it, 0});
  // The halves of a segment are all taken off the stack before the next segment.
  int splits_of_segment = 0;
  while (!stack.empty()) {
    if (monitor && monitor->due())
      monitor->checkpoint(recovery_progress(mesh, recovered.size(), segments.size()));
    const Work work = stack.back();
    stack.pop_back();
    const ConstraintSegment& s = work.segment;
    if (work.depth == 0) splits_of_segment = 0;
    HalfEdge h = find_half_edge(mesh, s.a, s.b);
    if (h == kInvalid) {
      if (work.depth == 0) ++stats.missing;
      if (options.method == RecoveryMethod::kSwap) {
        recover_by_swaps(mesh, s, stats, touched, recovered.size(), monitor);
        h = find_half_edge(mesh, s.a, s.b);
      } else {
        const double s_mid = 0.5 * (s.s_a + s.s_b);
        const Point mid = curve_point(s, s_mid);
        const Location where = locate_from_vertex(mesh, s.a, mid, steps);
        if (work.depth >= options.max_split_depth || splits_of_segment >= options.max_splits ||
            on_vertex_or_constraint(mesh, where)) {
          recover_by_swaps(mesh, s, stats, touched, recovered.size(), monitor);
          h = find_half_edge(mesh, s.a, s.b);
        } else {
          const VertexId m = split_segment(mesh, inserter, s, mid, where);
          ++stats.inserted_nodes;
          ++splits_of_segment;
          stack.push_back({{m, s.b, s.edge, s_mid, s.s_b}, work.depth + 1});
          stack.push_back({{s.a, m, s.edge, s.s_a, s_mid}, work.depth + 1});
          continue;
        }
      }
    }
    if (h == kInvalid)
      throw Error(ErrorCode::kInternal, "recovery failed for " + describe_segment(mesh, s));
    mesh.set_constrained(h, true);
    mesh.set_vertex_flags(s.a, static_cast<std::uint8_t>(mesh.vertex_flags(s.a) | kVertexBoundary));
    mesh.set_vertex_flags(s.b, static_cast<std::uint8_t>(mesh.vertex_flags(s.b) | kVertexBoundary));
    recovered.push_back(s);
  }
  // Swaps keep triangle ids, so every edge that may now fail the incircle test is an edge of a
  // triangle they touched.
  std::vector<HalfEdge> check;
  for (const TriangleId t : touched) {
    for (int k = 0; k < 3; ++k) check.push_back(half_edge(t, k));
  }
  stats.delaunay_flips = restore_delaunay(mesh, check);
  segments.swap(recovered);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace planemesh
