// Recovery of missing boundary edges in a triangulation of the boundary nodes (paper §4.3).
#pragma once

#include <functional>
#include <vector>

#include "planemesh/monitor.hpp"
#include "planemesh/recover.hpp"
#include "planemesh/triangulation.hpp"

namespace planemesh {

// Where a segment's curve is at parameter s (used to split it on the curve, not the chord).
using CurvePointFunction = std::function<Point(const ConstraintSegment&, double s)>;

// Makes every segment an edge of `mesh` and marks it constrained; afterwards the mesh is
// constrained Delaunay. With kSplit, a missing segment is split at its curve midpoint, the new
// vertex inserted (constrained Delaunay insertion), and both halves recovered in turn: `segments`
// then lists the halves instead. With kSwap the edges crossing a missing segment are flipped away
// in the order of Fig. 16; no vertex is added. Throws Error(kInvalidDomain) when a segment runs
// exactly through a vertex or crosses another segment (which a validated domain never does). A
// segment that splitting has not recovered within `max_split_depth` halvings or `max_splits`
// nodes is swapped in. A monitor gets the progress in segments and enforces the time limit.
RecoveryStats recover_segments(Triangulation& mesh, std::vector<ConstraintSegment>& segments,
                               const CurvePointFunction& curve_point,
                               const RecoveryOptions& options, StageMonitor* monitor = nullptr);

}  // namespace planemesh
