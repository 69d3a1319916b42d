// Stage: triangulation of the boundary nodes and recovery of the boundary (paper §4.1, §4.3).
//
// The boundary nodes (and isolated vertices) of a discretised domain are inserted into an
// enclosing rectangle by the Delaunay stage; then every boundary segment is checked and, when
// missing, recovered either by inserting points on it (on the curve, for curved edges) or by
// swapping the edges that cross it. Recovered and existing segments become constrained edges:
// from here on no cavity crosses them and no flip removes them, and the triangulation is
// constrained Delaunay.
#pragma once

#include <cstdint>
#include <vector>

#include "planemesh/delaunay.hpp"
#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/monitor.hpp"
#include "planemesh/triangulation.hpp"

namespace planemesh {

struct Discretization;  // discretize.hpp

enum class RecoveryMethod {
  kSplit,  // insert the midpoint (on the curve) and recurse on both halves (paper Fig. 15)
  kSwap,   // flip the edges crossing the missing one (paper Fig. 16-17); no new nodes
};

struct RecoveryOptions {
  RecoveryMethod method = RecoveryMethod::kSplit;
  // A missing segment is halved at most this many times, and gets at most max_splits nodes in
  // all; what is still missing then is swapped in. Where two boundary edges run closer than
  // their node spacing (a sliver), the halves would have to be as short as the gap is wide.
  int max_split_depth = 40;
  int max_splits = 256;
};

// A constrained edge of the mesh: part of domain edge `edge` between curve parameters s_a and
// s_b (a is at s_a). Segments run in the direction of their domain edge.
struct ConstraintSegment {
  VertexId a = kInvalid;
  VertexId b = kInvalid;
  EdgeId edge = kInvalid;
  double s_a = 0.0;
  double s_b = 1.0;
};

struct RecoveryStats {
  std::size_t segments = 0;          // segments to recover
  std::size_t missing = 0;           // of them absent after the Delaunay triangulation
  std::size_t inserted_nodes = 0;    // by kSplit
  std::uint64_t swaps = 0;           // flips made by kSwap
  std::uint64_t delaunay_flips = 0;  // flips that restored the constrained Delaunay property
  double seconds = 0.0;
};

struct BoundaryOptions {
  // Boundary nodes and refinement insert by the cavity criterion unless asked otherwise, so that
  // meshes do not follow the point-set default of DelaunayOptions.
  DelaunayOptions delaunay{.retriangulation = Retriangulation::kEmptyCircumcircle};
  RecoveryOptions recovery{};
};

struct BoundaryTriangulation {
  // Vertex ids: the discretisation's nodes first (same ids), then the 4 corners of the enclosing
  // rectangle (first_corner ..), then the nodes inserted by recovery.
  Triangulation mesh;
  VertexId first_corner = kInvalid;
  std::vector<ConstraintSegment> segments;  // every constrained edge of the mesh
  std::vector<DuplicatePoint> merged;       // nodes that coincided with an earlier node
  DelaunayStats delaunay;
  RecoveryStats recovery;
  Diagnostics diagnostics;
};

// Triangulates the nodes of `boundary` and recovers its segments: the two steps below.
[[nodiscard]] BoundaryTriangulation triangulate_boundary(const Domain& domain,
                                                         const Discretization& boundary,
                                                         const BoundaryOptions& options = {});

// The Delaunay triangulation of the boundary nodes in the enclosing rectangle; `segments` lists
// the boundary segments, which are not edges of the mesh yet, nor constrained.
[[nodiscard]] BoundaryTriangulation triangulate_boundary_nodes(const Discretization& boundary,
                                                               const DelaunayOptions& options = {});

// Recovers every segment of `triangulation` (from triangulate_boundary_nodes) and constrains it;
// split nodes lie on the curves of `domain`. A monitor gets progress and enforces the time limit.
void recover_boundary(BoundaryTriangulation& triangulation, const Domain& domain,
                      const RecoveryOptions& options = {}, StageMonitor* monitor = nullptr);

}  // namespace planemesh
