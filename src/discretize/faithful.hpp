// Whether the sub-edges of a discretisation keep the faces of the domain. The later stages see
// only the chords of curved sub-edges, so a chord that cuts across another edge, passes on the
// wrong side of a node, or coincides with another chord (an arc and the straight edge between
// the same two vertices, with no node on the arc) gives them another planar graph: faces merge,
// change their nesting or turn inside out.
#pragma once

#include <cstddef>
#include <vector>

#include "planemesh/discretize.hpp"
#include "planemesh/domain.hpp"

namespace planemesh::detail {

// The edges with a sub-edge whose region between curve and chord (the cap) is not free:
// it holds a node other than the sub-edge's ends, or another sub-edge's chord meets it other
// than at those ends. When no cap is, each curve can be moved onto its chords within its caps
// without touching anything else, so the chords bound the same faces with the same nesting and
// orientation. A cap is tested through the convex hull of its curve's control points, so the
// answer is conservative; it tightens as the sub-edges get shorter. A straight edge whose nodes,
// rounded to doubles, leave its line has caps too: the strips between line and chords, which
// vanish when it keeps no new node. Only curved edges and such straight ones are named; another
// edge's chord or node that meets their caps names its own edge too when it is one of them. The
// edges come sorted.
//
// The tests are found by descending two trees of boxes, which visits pairs in the square of the
// chords where many long ones lie close together (the sides of a star polygon). When straight
// edges have strips, the descent stops after `descent_pairs_per_item` pairs of tree nodes per
// chord, node and cap, and the strips are shown clear another way, or else the descent runs to
// its end: the edges named are the same for any value.
inline constexpr std::size_t kDescentPairsPerItem = 16;
[[nodiscard]] std::vector<EdgeId> edges_with_unfaithful_chords(
    const Domain& domain, const Discretization& result,
    std::size_t descent_pairs_per_item = kDescentPairsPerItem);

}  // namespace planemesh::detail
