// The whole mesh generation scheme in one call: the stages of Fig. 33 in order, each a function
// of its own header that can also be called alone.
//
//   repair_domain            tolerated slips of input files, as warnings       (repair.hpp)
//   validate                 the rules of a planar domain, all violations      (domain.hpp)
//   discretize               boundary nodes, weighted and graded (§3)           (discretize.hpp)
//   triangulate_boundary_nodes  Delaunay triangulation of the boundary (§4.1)   (recover.hpp)
//   recover_boundary         boundary recovery (§4.3)                           (recover.hpp)
//   refine                   inner nodes by a criterion, or guaranteed angles (§5) (refine.hpp)
//   remove_obsolete_triangles  holes and outside removed, sub-domain labels (§4.4) (regions.hpp)
//   improve_mesh             smoothing, swapping, topological clean-up (§6)     (improve.hpp)
//   renumber                 node order for a solver's matrix (§7)              (renumber.hpp)
//   make_quadratic           6-node triangles that follow curves (§9), order 2  (curvilinear.hpp)
//
// MeshOptions::observer hears the progress of the long stages and the end of every stage, with
// read access to what exists then; MeshOptions::limits bounds time and nodes. Neither changes
// the mesh: the output is the same bytes with and without them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "planemesh/curvilinear.hpp"
#include "planemesh/discretize.hpp"
#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/improve.hpp"
#include "planemesh/mesh.hpp"
#include "planemesh/monitor.hpp"
#include "planemesh/recover.hpp"
#include "planemesh/refine.hpp"
#include "planemesh/renumber.hpp"

namespace planemesh {

struct StageReport {
  std::string stage;
  double seconds = 0.0;  // wall clock
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  // Processor time of the process during the stage: on a shared machine the steadier figure.
  double cpu_seconds = 0.0;
  // The process's peak resident set at the end of the stage (0 where the system does not say):
  // its growth from one stage to the next is the memory that stage needed beyond the earlier ones.
  std::size_t peak_memory_bytes = 0;
};

// The stages in the order generate() runs them. Refinement runs before the obsolete triangles
// are removed (see refine.hpp), so its snapshot still holds the enclosing rectangle's triangles.
enum class StageId : std::uint8_t {
  kDomain,           // repaired and validated
  kBoundaryNodes,    // discretised
  kDelaunay,         // Delaunay triangulation of the boundary nodes, segments not yet edges
  kRecovery,         // every segment an edge, constrained
  kRefinement,       // not with RefineMode::kNone
  kObsoleteRemoved,  // holes and outside gone
  kImprovement,      // when enabled
  kRenumbering,
  kCurvilinear,  // order 2 only
};

// What exists at the end of a stage; the pointers are valid during the callback only.
struct StageSnapshot {
  StageId id;
  const StageReport& report;
  const Domain& domain;      // as repaired, the one the stages mesh
  const Subdivision& faces;  // its faces: the triangles' region labels are face ids
  const Discretization* boundary_nodes = nullptr;        // from kBoundaryNodes on
  const BoundaryTriangulation* triangulation = nullptr;  // kDelaunay to kImprovement
  const Mesh* mesh = nullptr;                            // kRenumbering and kCurvilinear
};

struct MeshObserver {
  // Refinement (nodes against the estimate), boundary recovery (segments) and improvement
  // (sweeps, pass of passes), every StageMonitor::kInterval iterations or sweep.
  std::function<void(const StageProgress&)> on_progress;
  std::function<void(const StageSnapshot&)> on_stage_end;
};

struct MeshOptions {
  // Triangle's -c: mesh the convex hull of the domain's vertices (enclose_in_convex_hull, before
  // repair), so that open linework, which bounds no filled face, is meshed as constraints.
  bool convex_hull = false;
  DiscretizeOptions discretize{};
  BoundaryOptions boundary{};
  RefineOptions refine{};  // its retriangulation follows boundary.delaunay's
  // Runs after refinement (not at all with RefineMode::kNone, nor with improve.passes = 0); in
  // the guaranteed mode it keeps the refinement's angle bound and area bounds.
  ImproveOptions improve;
  // The paper's last stage is on by default: a solver expects a numbering with a small matrix
  // band. kNone keeps the input's vertex numbering as Triangle does (input vertex v is output
  // vertex v; the added nodes follow them, along a Hilbert curve over their positions).
  RenumberMethod renumber = RenumberMethod::kBfs;
  // 1: 3-node triangles; 2: 6-node triangles whose mid-side nodes on curved edges lie on the
  // curves, made after renumbering (which numbers the corner nodes only).
  int order = 1;
  CurvilinearOptions curvilinear{};
  MeshObserver observer{};  // empty: nothing is called
  RunLimits limits{};       // none by default
};

struct MeshResult {
  Mesh mesh;
  Subdivision faces;  // of the repaired domain; mesh.triangle_regions are face ids
  std::vector<StageReport> stages;
  RefineStats refinement;
  ImproveStats improvement;
  RenumberStats renumbering;     // before == after when not renumbered
  CurvilinearStats curvilinear;  // all zero for order 1
  Diagnostics diagnostics;
};

// Runs every stage. The stages after validation run in the domain's own frame (its vertices'
// bounding box moved to the origin and divided by its extent), so that a domain translated or
// scaled exactly onto doubles gives the same mesh, mapped; see docs/robustness.md. Throws
// Error(kInvalidDomain) with every violation when the domain is invalid or has no filled face,
// Error(kDegenerate) when its extent spans fewer than 4096 doubles at its coordinates (too far
// from the origin for its size), Error(kInvalidInput) for an order other than 1 or 2,
// Error(kResourceLimit) when a limit of options.limits is reached (the message names the stage
// and what it had done), and the errors of the stages otherwise.
[[nodiscard]] MeshResult generate(const Domain& domain, const MeshOptions& options = {});

}  // namespace planemesh
