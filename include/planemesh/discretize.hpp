// Stage: boundary discretisation (paper §3, Fig. 2-4).
//
// The edges of a domain are split into sub-edges by new boundary nodes placed on their curves;
// the domain's vertices stay where they are. The result lists the nodes (the domain vertices
// first, node i = domain vertex i, then the new nodes edge by edge) and the sub-edges as
// segments, each new node remembering its edge and curve parameter so that later stages can add
// further nodes exactly on the curve.
//
// Which edges are discretised: every edge with a filled face on at least one side. An edge with
// empty faces on both sides (a constraint segment inside a hole, say) bounds nothing that is
// meshed: it gets no nodes and no segments, and a note says so. Every domain vertex is a node,
// whether or not an edge or a filled face uses it.
//
// Weighted length. Each edge i of arc length l_i between vertices of weights w_a and w_b has the
// weighted length l_i' = sqrt(w_a w_b) l_i: a higher weight asks for more, shorter sub-edges.
//
// How many sub-edges each edge gets -- three modes:
//
//  * Count (boundary_nodes = N): exactly N new nodes in total, distributed in proportion to the
//    weighted lengths by the loop of Fig. 2. The paper's l_ave = l_t / (n_e + N) is the average
//    weighted sub-edge length, so x_i = l_i' / l_ave is the ideal number of SUB-EDGES of edge i
//    (they add up to n_e + N); edge i then receives max(m_i, floor(x_i + d)) - 1 new nodes in the
//    round with offset d = 0, 0.2, 0.4, ... (m_i: the edge's minimum, below). Two corrections
//    make the promised properties hold:
//      - an edge whose share x_i is below its minimum m_i (a short edge: m_i = 1) is held at m_i
//        and its length is taken out of the average, which is recomputed over the remaining
//        edges and budget until every remaining edge has x_i >= m_i. Without this a short edge
//        would take a whole sub-edge it was not budgeted for, and the first round would already
//        ask for more nodes than there are;
//      - in the round where the edges' demand exceeds the nodes still to give, the remaining
//        nodes go one at a time to the demanding edge whose weighted sub-edges are currently the
//        longest (l_i' / sub-edges), ties broken by the edge's geometry (its end points and
//        midpoint), never by its index. The paper's loop gives them to whichever edges it
//        inspects first instead.
//    The result is independent of the order of the edges and meets N exactly. A unit square
//    with N = 96 gets 24 new nodes per side: 100 sub-edges of length 0.04.
//  * Size (size = H): edge i gets max(m_i, ceil(l_i' / H)) sub-edges, so its mean weighted
//    sub-edge length l_i' / sub-edges is at most H (a ratio l_i' / H that exceeds an integer by
//    less than 1e-9 of itself counts as that integer, so that rounding cannot add a sub-edge).
//    In true length, the sub-edges near a vertex of weight w are about H / w long.
//  * Default (neither given): the size mode with
//        H = min(E / 20, max(l'_min, E / 200)),
//    E the larger side of the bounding box of the discretised edges and l'_min the shortest
//    weighted edge length. E / 20 gives a fair mesh of a compact domain (a square gets 20
//    sub-edges per side); the size shrinks down to the shortest weighted edge, so that short
//    features are resolved by elements of their own size; but never below E / 200, so that a
//    tiny detail cannot multiply the node count of the whole boundary (it keeps a single
//    sub-edge instead). A note in the diagnostics gives the H chosen.
// Giving both boundary_nodes and size is an error.
//
// Minimum per curved edge (m_i, at least 1 sub-edge):
//  * turning: max_turn_degrees (theta) bounds the turning of the tangent along one sub-edge.
//    With Theta the total absolute turning of the edge's curve (exact for circular arcs, from a
//    fine polyline with its end tangents otherwise), m_i is the smallest count for which
//    Theta * (longest sub-edge / edge length) <= theta under the edge's grading: exactly "no
//    sub-edge turns more than theta" for a circular arc; for other curves it assumes the
//    turning is spread evenly over the arc length. A full circle of four quarter arcs gets at
//    least 24 sub-edges at the default 15 degrees. 0 disables it.
//  * chord deviation: with max_chord_deviation, m_i also has to keep every sub-edge within that
//    distance of its curve (a count near the smallest one that does; see chord_deviation below).
// In the size and default modes the minimums simply raise the counts. In the count mode they
// are served first: the nodes they need are part of the N and the rest is distributed as
// above. If they alone need more than N nodes, N wins -- the output still has exactly N new
// nodes -- the minimums are ignored, the plain distribution is used, and a warning names the
// numbers (so N = 0 returns just the vertices, with the domain's edges as segments, unless
// the faces forbid it, below).
//
// Minimum for the faces. The later stages see the chords of the sub-edges, not the curves, so
// the chords must bound the same faces as the curves: no chord may cut across another edge,
// pass on the other side of a node than its curve, or lie on another chord (an arc and a
// straight edge between the same two vertices need a node on the arc). It is enough that the
// cap of every curved sub-edge -- the region between its curve and its chord -- holds no other
// node and meets no other chord away from its own ends, for then each curve moves onto its
// chords without touching anything else. After placing the nodes, every cap is tested through
// the convex hull of its curve's control points (exact orientation tests); an edge with a cap
// that is not clear gets twice its sub-edges and the nodes are placed again, until all caps
// are clear. This minimum is served in every mode and overrides N: in the count mode the N
// nodes are redistributed to meet it, and when it alone needs more than N it is an error. A
// note names the edges it raised.
//
// Maximum for the faces. The new nodes of a straight edge are rounded to doubles, up to an ulp or
// two off its line; where another edge runs within that distance (a vertex an ulp off an edge),
// they can land on or across the other edge's chords. So a straight edge with a node off its
// line has caps too, the strips between its line and its chords over their extent along the
// edge's main axis, tested the same way; an edge with a strip that is not clear gets half its
// sub-edges (one sub-edge, the edge itself, is always clear) and the nodes are placed again. In
// the count mode the edges so held keep their counts and the other edges share the rest of N;
// when no other edge is left it is Error(kDegenerate). A note names the edges it lowered.
//
// Placement within an edge (Fig. 4): with n new nodes there are n + 1 sub-edges whose lengths
// have the constant ratio q = (w0 / w1)^(1/n) from one to the next (w0 at the edge's first
// vertex, w1 at its second), so the last is w0 / w1 times the first: the sub-edges are shorter
// near the vertex of higher weight. Lengths are arc lengths: the nodes lie on the curve, at the
// parameters where the arc length from the first vertex has the graded values.
//
// Weights of new nodes: sub-edge j (0..n) carries the weight w0 (w1 / w0)^(j / n), interpolated
// geometrically from w0 to w1 like the lengths; node k (1..n) gets the geometric mean of its
// two sub-edges, w0 (w1 / w0)^((k - 1/2) / n). Between two new nodes the weight ratio is then
// the inverse of the ratio of their neighbouring sub-edge lengths, the rule of Fig. 3; one new
// node in the middle of an edge gets sqrt(w0 w1). (The refinement of §5.2.1 may set weights
// of its own.)
//
// Chord deviation: the largest distance between a sub-edge and its piece of curve, over every
// sub-edge, is reported. With max_chord_deviation set and the bound still exceeded at the end
// (possible in the count mode when the minimums are ignored, or in rare curves where more nodes
// do not mean a smaller deviation), a warning names the worst edge.
//
// Errors: Error(kInvalidInput) for a bad option (both modes, a size or deviation bound that is
// not a positive finite number, a turning angle outside [0, 180], max_nodes above 4294967294,
// a max_chord_deviation below 1e-10 of a curved edge's length, finer than the curve evaluation,
// a count below what the faces need), a vertex weight that is not positive and finite, a
// subdivision that does not belong to the domain, or nodes requested for a domain without a
// discretised edge; Error(kLimitReached) before anything big is allocated when the total node count
// would exceed max_nodes; Error(kDegenerate) when an edge cannot hold its nodes at distinct double
// positions (an extreme weight ratio or count on a tiny edge: a node rounded onto the previous one
// or onto the edge's far vertex), or when the count mode's nodes find no edge that keeps them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/geometry.hpp"
#include "planemesh/ids.hpp"
#include "planemesh/large_array.hpp"

namespace planemesh {

struct DiscretizeOptions {
  std::optional<std::size_t> boundary_nodes;  // N: exactly this many new nodes (count mode)
  std::optional<double> size;                 // H > 0: target weighted sub-edge length
  double max_turn_degrees = 15.0;             // per sub-edge of a curved edge; 0 disables
  std::optional<double> max_chord_deviation;  // > 0, in the domain's length unit
  std::size_t max_nodes = 50'000'000;         // on the total: domain vertices + new nodes
};

enum class DiscretizeMode : std::uint8_t { kCount, kSize, kDefaultSize };

// A mesh node on the boundary, or an isolated domain vertex.
struct BoundaryNode {
  Point position{};
  double weight = 1.0;                // the domain vertex's, or interpolated (see above)
  VertexId domain_vertex = kInvalid;  // the domain vertex it is; kInvalid for a new node
  EdgeId edge = kInvalid;             // new node: its domain edge; kInvalid for a vertex
  double parameter = 0.0;             // new node: curve parameter s in (0, 1) on that edge
};

// A sub-edge: two consecutive nodes along a domain edge, in the edge's direction, and the curve
// parameters of its ends on that edge (s_first < s_second; 0 and 1 at the edge's vertices).
struct BoundarySegment {
  std::uint32_t first = 0;
  std::uint32_t second = 0;
  EdgeId edge = kInvalid;
  double s_first = 0.0;
  double s_second = 0.0;
};

// What happened to one domain edge.
struct EdgeDiscretization {
  bool discretized = false;         // has a filled face on a side (otherwise all below is 0)
  double length = 0.0;              // arc length l_i
  double weighted_length = 0.0;     // l_i' = sqrt(w_a w_b) l_i
  double turning = 0.0;             // total absolute turning of the tangent, radians
  std::uint32_t minimum_nodes = 0;  // new nodes the turning and chord bounds ask for
  std::uint32_t new_nodes = 0;      // new nodes placed on it
  std::uint32_t first_node = 0;     // index of its first new node in Discretization::nodes
  std::uint32_t first_segment = 0;  // index of its first segment; it has new_nodes + 1
  double chord_deviation = 0.0;     // the largest over its sub-edges
};

struct Discretization {
  // Large arrays (std::vectors on huge pages): a million nodes would otherwise spend as long in
  // page faults as in their computation.
  LargeArray<BoundaryNode> nodes;         // domain vertices (in order), then the new nodes
  LargeArray<BoundarySegment> segments;   // edge by edge, each edge's in its direction
  std::vector<EdgeDiscretization> edges;  // per domain edge
  DiscretizeMode mode = DiscretizeMode::kDefaultSize;
  // kCount: the average weighted sub-edge length the count was distributed with (l_ave, after
  // the edges held at their minimum are set aside); kSize, kDefaultSize: the size H used.
  double size = 0.0;
  double max_chord_deviation = 0.0;  // over all sub-edges
  EdgeId max_chord_deviation_edge = kInvalid;
  Diagnostics diagnostics;
};

// Discretises the boundary of a domain whose faces are `subdivision` (compute_subdivision).
[[nodiscard]] Discretization discretize(const Domain& domain, const Subdivision& subdivision,
                                        const DiscretizeOptions& options = {});

// The same after compute_subdivision(domain), which throws Error(kInvalidDomain) for an invalid
// domain.
[[nodiscard]] Discretization discretize(const Domain& domain,
                                        const DiscretizeOptions& options = {});

}  // namespace planemesh
