// Stage: refinement by inner nodes (paper §5), with a guaranteed-quality mode beyond the paper.
//
// Runs on the constrained triangulation of the boundary, before the obsolete triangles are
// removed: the triangles of filled sub-domains are labelled first, and only they are refined, but
// the whole enclosing rectangle stays triangulated, so a node placed on a curved boundary edge
// that bulges outward still lands inside the mesh.
//
// Every triangle of a filled sub-domain is ranked by the chosen criterion in an indexed heap,
// worst on top; the loop takes the worst, stops when it meets the threshold or the node limit is
// reached, and otherwise inserts a node by constrained Delaunay insertion (either criterion of the
// core), updating the heap for every triangle created, changed and deleted (Fig. 19).
//
// Criterion mode (the paper): one of the criteria of quality.hpp with its threshold, one of the
// placements below, the minimum-area rule of §5.1 and the weights of §5.2.1 / §5.3.
//
// Guaranteed mode (Ruppert, Shewchuk): a triangle is bad when its smallest angle is below
// `min_angle_degrees` or its area exceeds the area bound (global, per sub-domain, and from the
// sizes of the boundary edges). Constraint segments whose diametral circle holds a vertex are
// split first (on the curve for curved edges; at powers of two from a domain vertex, the
// concentric shells that make small input angles terminate); a new node that would encroach a
// segment is not inserted and the segment is split instead. Triangles whose small angle is forced
// by a small input angle are exempt and counted.
#pragma once

#include <cstdint>
#include <optional>

#include "planemesh/domain.hpp"
#include "planemesh/monitor.hpp"
#include "planemesh/quality.hpp"
#include "planemesh/recover.hpp"

namespace planemesh {

enum class RefineMode : std::uint8_t {
  kNone,        // stop after the constrained triangulation
  kCriterion,   // the paper's loop with `criterion` and `threshold`
  kGuaranteed,  // Delaunay refinement with an angle bound and area bounds
};

enum class Placement : std::uint8_t {
  kMidpoint,      // midpoint of the longest edge (§5.3.1)
  kCentroid,      // weighted centroid, formula (4) (§5.3.2)
  kCircumcentre,  // circumcentre, cancelled when outside or behind a constraint (§5.3.3)
  kOffcentre,     // Ungor's off-centre: on the shortest edge's bisector, no farther than needed
};

// Command-line names: midpoint, centroid, circumcentre, offcentre.
[[nodiscard]] std::string_view placement_name(Placement placement);
[[nodiscard]] Placement parse_placement(std::string_view name);  // Error(kInvalidInput)

struct RefineOptions {
  RefineMode mode = RefineMode::kGuaranteed;
  // Criterion mode.
  QualityCriterion criterion = QualityCriterion::kAlpha;
  std::optional<double> threshold;  // default per criterion: default_threshold()
  bool minimum_area_rule = true;    // §5.1: triangles smaller than the smallest boundary
                                    // equilateral area are never split
  // Guaranteed mode.
  double min_angle_degrees = 30.0;  // in [0, 40]; 0: area bounds only
  std::optional<double> max_area;   // global bound, > 0
  bool region_max_area = true;      // honour the per-sub-domain bounds of the domain
  // Bound areas by the sizes of the boundary: the weighted criterion's S <= G^2 / 2 (§5.2.1),
  // with boundary nodes weighing their mean boundary edge length and new nodes per formula (5).
  bool size_from_boundary = true;
  bool boundary_steiner = true;  // false: never split a segment (Triangle's -Y)
  // Both modes.
  std::optional<Placement> placement;  // default: circumcentre (criterion), offcentre (guaranteed)
  double centroid_factor = 1.0;        // alpha_w of formula (5), in [1, 1.3] recommended
  // The paper's limit on new nodes: refinement stops there and leaves a mesh that may miss the
  // criterion (RefineStats::node_limit_reached). Unset, kDefaultMaxInnerNodes bounds it all the
  // same, but a refinement whose estimate (refine() with a monitor) lies beyond it is refused
  // before it starts, rather than cut short after a long run: a gap 1e-12 wide cannot be meshed
  // at the angle bound in any number of nodes a machine holds.
  std::optional<std::size_t> max_inner_nodes;
  static constexpr std::size_t kDefaultMaxInnerNodes = 20'000'000;
  Retriangulation retriangulation = Retriangulation::kEmptyCircumcircle;
};

[[nodiscard]] double default_threshold(QualityCriterion criterion);

struct RefineStats {
  std::size_t inserted_nodes = 0;        // inside sub-domains
  std::size_t segment_splits = 0;        // nodes inserted on constraint segments
  std::size_t cancelled = 0;             // placements outside, behind a constraint or on a node
  std::size_t rejected_encroaching = 0;  // placements that would have encroached a segment
  // Triangles of filled sub-domains that still fail the criterion at the end, by why they were
  // left: a small input angle forces them, the minimum-area rule protects them, their placement
  // was cancelled, or the node limit stopped the loop.
  std::size_t left_small_angle = 0;
  std::size_t left_min_area = 0;
  std::size_t left_cancelled = 0;
  std::size_t left_by_limit = 0;
  bool node_limit_reached = false;
  // Guaranteed mode with a monitor: the node count expected before the loop (0: none, when
  // only angles refine). See refine() and monitor.hpp.
  std::size_t estimated_nodes = 0;
  double seconds = 0.0;
};

// Per face id of `faces` (the triangles' region labels), the max_area of its sub-domain in
// `domain`; infinity where it has none. The bounds the guaranteed mode honours with
// region_max_area, and those the improvement keeps after it.
[[nodiscard]] std::vector<double> region_area_bounds(const Domain& domain,
                                                     const Subdivision& faces);

// Refines the filled sub-domains of `boundary` (as triangulate_boundary returned it, enclosing
// rectangle included). Segments split on the way replace the originals in boundary.segments.
// Throws Error(kInvalidInput) for options out of range. With a monitor: progress in nodes added
// against an estimate, the time limit, and the node limit, which is checked against the
// estimate before the loop (the domain's area over the area bounds, see estimated_nodes) and
// before every new node (Error(kResourceLimit)).
RefineStats refine(BoundaryTriangulation& boundary, const Domain& domain, const Subdivision& faces,
                   const RefineOptions& options = {}, StageMonitor* monitor = nullptr);

}  // namespace planemesh
