// Stage: improvement of the mesh (paper §6). Smoothing moves nodes, clean-up changes the
// connectivity; the paper advises alternating them, so one pass runs, as enabled:
//
//   1. topological clean-up (§6.3):
//      - sparse nodes (Fig. 25-26): an interior node of degree 3 is deleted and its three
//        triangles merged into one; one of degree 4 is deleted and its quadrilateral split by the
//        diagonal whose worse triangle (by alpha) is better, or by the only valid diagonal when
//        the quadrilateral is not convex. The candidates are the sparse nodes at the start of
//        the sweep, so deletions do not cascade through a whole area in one pass;
//      - dense nodes (Fig. 27-29): an interior node of degree 8 moves 1/3 of the way towards
//        its neighbour of highest degree (ties: the smallest id) and a node is inserted at the
//        midpoint of the opposite edge; of degree >= 9, nodes are inserted at the midpoints of
//        the two edges that split its edges into three even groups, one after the other. Each
//        insertion splits the triangle containing the point and swaps the edges opposite the new
//        node while they fail the inner-angle criterion (constraints respected). A move that
//        would invert a triangle is skipped, the insertions still happen. New nodes are interior
//        nodes with the geometric mean of the edge ends' weights;
//      - degree balancing (Fig. 30-31): one sweep over the triangles, each edge seen from both
//        sides; an edge 2-4 whose quadrilateral 1-2-3-4 is strictly convex and has no boundary
//        vertex is swapped into 1-3 when n2 + n4 - n1 - n3 > 2 (n the current degrees);
//   2. smoothing of the interior nodes (§6.1, Fig. 21) by the pass's SmoothingMethod, one sweep
//      along a Hilbert curve over the nodes' positions at the start of the stage, the nodes the
//      clean-up inserted last in id order (each node sees the new positions of the nodes before
//      it; neighbours come close together in the sweep, so their coordinates stay in cache);
//   3. edge swapping by the inner-angle criterion (§6.2, Fig. 23-24): an unconstrained edge is
//      swapped when the two angles opposite it sum to more than pi -- exactly the incircle test,
//      decided exactly, which also implies that its quadrilateral is strictly convex (Fig. 24b
//      never passes). The neighbouring edges are queued again (Lawson), so the pass leaves a
//      constrained Delaunay triangulation wherever the bounds below allow the swaps;
//   4. smoothing again (when both 2 and 3 are enabled), which settles the nodes on the
//      connectivity the swaps produced.
//
// What never changes: constrained edges (never swapped, never crossed; every segment of
// `segments` stays an edge of the mesh, constrained), boundary vertices (the endpoints of
// constrained edges, those on the border of the mesh, and those flagged kVertexBoundary) and
// vertices flagged kVertexFixed (neither moved nor deleted), and the region of every part of
// the domain (all triangles around an interior node share one region, and every operation
// happens around interior nodes or across unconstrained edges). With `slide_on_curves` some
// boundary nodes may move along their curves (see there). Every move, swap, deletion and
// insertion is checked with the exact orient2d: no triangle is ever inverted or degenerate; and
// against the angle guarantee and the area bounds of the options, so that the improvement keeps
// what the refinement guaranteed.
//
// Vertex ids. Deleted nodes leave unused ids behind during the passes; at the end the vertices
// are compacted: the kept ones keep their relative order, so ids below the first deleted node
// do not change (the domain's and the boundary nodes among them, since those come first and are
// never deleted), later ids move down, and the nodes inserted by the clean-up follow all the
// others. `segments` and `merged` are remapped. Without deletions no id changes.
//
// Quality figures are the alpha coefficient (formula 2) and the smallest angle, from
// quality.hpp. Degree figures count interior nodes only: boundary nodes have fewer triangles by
// nature.
//
// Cost: every method is one sweep over the nodes or edges (the inner-angle swaps queue the
// neighbours of each swap again, work proportional to the swaps made), so a pass is O(n). The
// defaults (three passes, Laplacian smoothing, the last pass optimising the bad stars) raise the
// mean alpha of a 30-degree refined mesh from about 0.92 to 0.98.
// Everything is deterministic: the same input gives the same output on every platform.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "planemesh/domain.hpp"
#include "planemesh/monitor.hpp"
#include "planemesh/recover.hpp"

namespace planemesh {

enum class SmoothingMethod : std::uint8_t {
  // The paper's Laplacian smoothing: a node moves to the average of its neighbours; the old
  // position is restored if an incident triangle would be inverted or degenerate (or the move
  // breaks the angle guarantee or an area bound). It gives the best mean quality.
  kLaplacian,
  // Laplacian smoothing that accepts the average, or else the point halfway to it, only if the
  // worst alpha among the node's triangles does not drop. Safer for the worst triangles, but it
  // rejects many moves that would raise the mean.
  kSmart,
  // kLaplacian's move, then, for a node whose worst triangle still has alpha below
  // `optimise_below`, up to four steps that raise it: along the gradient of the worst
  // triangle's alpha, a step aimed at lifting it to the second worst and halved until the worst
  // of the star strictly improves. Maximising the minimum costs a little of the mean, so it is
  // spent only where the triangles are bad.
  kOptimise,
};

struct ImproveOptions {
  int passes = 3;  // >= 0, when until_stable is false
  // Run passes until one raises the mean alpha by less than min_gain (or makes no change); then
  // one closing pass with final_smoothing. At most max_passes_until_stable passes in all.
  bool until_stable = false;
  double min_gain = 1e-3;
  int max_passes_until_stable = 50;  // >= 1
  bool smooth = true;
  bool swap = true;
  bool cleanup = true;
  SmoothingMethod smoothing = SmoothingMethod::kLaplacian;
  // The smoothing of the last pass (of the only pass when passes = 1).
  SmoothingMethod final_smoothing = SmoothingMethod::kOptimise;
  // kOptimise works on the nodes whose worst triangle has alpha below this, in (0, 1]; 1 makes
  // it work on every node.
  double optimise_below = 0.8;
  // Lets a boundary node that lies inside the discretisation of one domain edge (two segments of
  // that edge meet there, the node is not fixed) slide along the edge's curve to the midpoint,
  // in arc length, between its two neighbours on the edge, under the acceptance rule of the
  // smoothing method. The curve parameters of its two segments follow. Nodes on the border of
  // the mesh slide only on straight edges: there the triangles around the node cover the same
  // area before and after (up to the rounding of the new point onto the edge), whereas on a
  // curved border the new triangles would reach outside the old ones, where no local test can
  // rule out another part of the mesh. Nodes of curves inside the mesh (free edges, interfaces
  // between sub-domains) slide on any curve: the exact orientation test of their triangles on
  // both sides is enough there. Sliding evens out the spacing, grading included.
  bool slide_on_curves = false;
  // A guarantee in degrees, in [0, 60): an operation (move, swap, deletion, insertion) is
  // rejected when its new triangles have a smallest angle below min(min_angle_degrees, the
  // smallest angle of the triangles it replaces). So a mesh whose angles all reach the bound
  // keeps it, and no operation makes a triangle below the bound worse. An insertion is
  // measured after its swaps and undone if it fails. Angles are measured as in the reports
  // (min_angle_degrees of quality.hpp). 0 disables the check.
  double min_angle_degrees = 0.0;
  // Area bounds, as the refinement's: an operation is rejected when a new triangle's area
  // exceeds the bound of its region and the largest of the triangles it replaces. `max_area`
  // bounds every triangle; `max_area_by_region[r]` the triangles of region label r (labels past
  // its end have none; infinity is no bound). generate() passes the refinement's bounds.
  std::optional<double> max_area{};
  std::vector<double> max_area_by_region{};
};

struct PassReport {
  // Quality after the pass (for ImproveStats::initial: before any pass).
  double min_alpha = 0.0;
  double mean_alpha = 0.0;
  double min_angle = 0.0;       // degrees
  std::size_t low_degree = 0;   // interior nodes of degree <= 4
  std::size_t high_degree = 0;  // interior nodes of degree >= 8
  // Interior nodes by degree: index d counts degree d, the last bin collects degree >= 11.
  std::array<std::size_t, 12> degree_histogram{};
  std::size_t vertices = 0;   // in use
  std::size_t triangles = 0;  // live
  // What the pass did.
  std::size_t moved = 0;     // node moves (a node moved by both smoothings counts twice)
  std::size_t swapped = 0;   // inner-angle swaps
  std::size_t balanced = 0;  // degree-balancing swaps
  std::size_t removed_nodes = 0;
  std::size_t inserted_nodes = 0;
  double seconds = 0.0;  // the methods of the pass, without the measurement of the figures
};

struct ImproveStats {
  std::vector<PassReport> passes;
  PassReport initial;
  double seconds = 0.0;  // the whole call, measurements and compaction included
};

// Improves `boundary` in place (see the header comment); `domain` gives the curves for
// slide_on_curves (segment edge ids refer to it). Throws Error(kInvalidInput) for options out
// of range, or when sliding is asked for and a segment names an edge the domain lacks. A monitor
// (monitor.hpp) hears after every sweep, enforces the time limit there and the node limit after
// every pass.
ImproveStats improve_mesh(BoundaryTriangulation& boundary, const Domain& domain,
                          const ImproveOptions& options = {}, StageMonitor* monitor = nullptr);

}  // namespace planemesh
