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
// node graph, linear in the mesh size:
//   * kBfs, the paper's scheme: a forward breadth-first numbering, then three more passes in
//     alternating directions (backward, forward, backward), each starting from the node the
//     previous pass numbered last; a pass takes the neighbours of a node in the order of the
//     previous pass's numbering. The passes run from a George-Liu pseudo-peripheral node; each
//     of the four passes, numbered against its scan, is a candidate, and so is kRcm's numbering
//     of the part; the one with the smallest worse ratio to the band and envelope of the latter
//     is kept, so the result is never worse than kRcm in both. On the meshes of the shared
//     corpus (refined and improved at 30 degrees, and the bare constrained triangulation) band
//     and envelope are at most kRcm's, on average 0.94 and 0.97 of them.
//   * kBfsDistance, the paper's "correction for distances": kBfs, then one more scan from the
//     start of the kept pass that takes the new neighbours of each node nearest (Euclidean) to
//     that start first. The breadth-first levels stay, so the band stays that of a level
//     structure; sorting a whole part by distance numbers across holes and bends.
//   * kRcm, the baseline: reverse Cuthill-McKee from a pseudo-peripheral node (George and Liu),
//     neighbours visited in increasing degree, ties by id.
//   * kNone keeps the numbering. The pipeline (pipeline.hpp) defaults to kBfs, since a solver
//     expects a small band without asking; with kNone it keeps the input vertices' numbers, as
//     Triangle does, and numbers the nodes it added after them along a Hilbert curve over their
//     positions, which costs a fraction of kBfs and gives an envelope within a small factor of
//     kBfs's (1.3x on the benchmark mesh) but a band of about the vertex count.
#pragma once

#include <cstdint>
#include <span>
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

// Band and envelope of the stiffness pattern of the elements: entry (i, j) is nonzero when
// i == j or the two nodes belong to one element (its 3 corners, or its 6 nodes in a
// second-order mesh).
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

// Renumbers the mesh in place by a given order, as renumber() applies its own: `new_id` is
// indexed by old id and must be a permutation of 0 .. vertex_count() - 1. A second-order mesh
// is renumbered too, its mid-side nodes moving with their triangles and segments. Throws
// Error(kInvalidInput), leaving the mesh unchanged, when it is not or the mesh is inconsistent.
void apply_renumbering(Mesh& mesh, std::span<const VertexId> new_id);

}  // namespace planemesh
