// Stage: renumbering of the mesh nodes (paper §7, Fig. 32).
//
// A finite element solver assembles one matrix row per node; with linear (P1) triangles, entry
// (i, j) is nonzero exactly when nodes i and j share a triangle edge. Numbering neighbouring
// nodes with close numbers shrinks the band and the envelope (profile) of that matrix, which
// banded and skyline solvers pay for, and keeps the nodes of one element close in memory.
//
// Every method numbers each connected part of the mesh (each "disjoint area") in a block of its
// own, the parts in the order of their lowest old node id; nodes that lie in no triangle (merged
// duplicates) come last in their old relative order. The methods are breadth-first scans of the
// node graph:
//   * kBfs, the paper's scheme: a forward breadth-first numbering from the node of lowest x,
//     then three more passes in alternating directions (backward, forward, backward), each
//     starting from the node the previous pass numbered last. A backward pass hands out the
//     numbers from the top down, so the node a pass starts from keeps the number the previous
//     pass ended on.
//   * kBfsDistance, the paper's "correction for distances": kBfs, then the nodes of each part
//     sorted by their Euclidean distance from the node the last pass started from.
//   * kRcm, the baseline: reverse Cuthill-McKee from a pseudo-peripheral node (George and Liu),
//     neighbours visited in increasing degree, ties by id.
// All of them are deterministic and run in time near-linear in the mesh size.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "planemesh/ids.hpp"
#include "planemesh/mesh.hpp"

namespace planemesh {

enum class RenumberMethod { kNone, kBfs, kBfsDistance, kRcm };

// The command-line names: none, bfs, bfs-distance, rcm.
[[nodiscard]] std::string_view renumber_method_name(RenumberMethod method);
// Throws Error(kInvalidInput) naming the accepted names for an unknown one.
[[nodiscard]] RenumberMethod parse_renumber_method(std::string_view name);

// Band and envelope of the P1 stiffness pattern: entry (i, j) is nonzero when i == j or the two
// nodes share a triangle edge.
struct MatrixProfile {
  std::uint64_t bandwidth = 0;  // max |i - j| over the edges
  // Sum over the rows i of i - f(i), f(i) the lowest column j <= i of row i (f(i) = i for a row
  // with nothing left of the diagonal).
  std::uint64_t profile = 0;
};

// Throws Error(kInvalidInput) when a triangle refers to a vertex that does not exist.
[[nodiscard]] MatrixProfile matrix_profile(const Mesh& mesh);

struct RenumberStats {
  MatrixProfile before;
  MatrixProfile after;
  double seconds = 0.0;  // the renumbering, without the two profile measurements
};

// The new id of every vertex (indexed by old id), a permutation of 0 .. vertex_count() - 1.
// Throws Error(kInvalidInput) when a triangle refers to a vertex that does not exist.
[[nodiscard]] std::vector<VertexId> renumbering_order(const Mesh& mesh, RenumberMethod method);

// Renumbers the mesh in place by renumbering_order: points, point attributes and markers move
// with their vertex; triangles and segments refer to the new ids. The triangles are then
// reordered to follow the nodes (by their lowest new vertex id, then the middle one, then the
// highest, old order among equals); each triangle keeps its own vertex rotation, so neighbour k
// is still across the edge opposite vertex k. Neighbours and regions follow their triangle.
// kNone leaves the mesh as it is and only measures it.
// A mesh whose arrays do not fit together (sizes, references out of range) is an
// Error(kInvalidInput) and is left unchanged.
RenumberStats renumber(Mesh& mesh, RenumberMethod method);

}  // namespace planemesh
