// --triangle-switches STRING: the command-line switches of Shewchuk's Triangle (e.g.
// "pq30a0.1zen"), for users who come with scripts for it. Each switch maps onto planemesh's own
// options or is refused with a UsageError that names it and says why; the table is in README.md.
//
// Where the string and an explicit option both set one thing (q and --min-angle, a0.1 and
// --max-area, s and --recovery, ...), the command line is refused: neither silently wins.
// Where Triangle behaves differently from planemesh's defaults without being asked (no quality
// refinement without q or a, no boundary nodes but the input vertices, no improvement, input
// vertex numbers kept, segments recovered without new nodes, no size field), the string gives
// Triangle's behaviour, and an explicit planemesh option for it still applies.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arguments.hpp"
#include "planemesh/io/output_files.hpp"
#include "planemesh/mesh.hpp"
#include "planemesh/pipeline.hpp"

namespace planemesh::cli {

enum class SwitchCommand { kMesh, kTriangulate };

struct TriangleSwitches {
  bool pslg = false;                       // p
  std::optional<double> min_angle;         // q (20 degrees) or q<angle>
  std::optional<double> max_area;          // a<area>
  bool region_areas = false;               // a: the per-region bounds of the file
  bool no_steiner_on_segments = false;     // Y, YY
  bool second_order = false;               // o2
  bool quiet = false;                      // Q
  bool verbose = false;                    // V
  bool zero_based = false;                 // z
  bool edges = false;                      // e
  bool neighbours = false;                 // n
  bool region_attributes = false;          // A
  bool convex_hull = false;                // c
  std::optional<std::size_t> max_steiner;  // S, S<n>
  bool split_segments = false;             // s
  bool incremental = false;                // i
  bool check = false;                      // C (triangulate only)
};

// Parses a switch string as Triangle does: letters in any order, numbers right after q, a and
// S, an optional leading '-', and blanks between groups ("-p -q30"). Throws UsageError naming
// the switch for one that is unknown, refused for `command`, out of range or given twice.
[[nodiscard]] TriangleSwitches parse_triangle_switches(std::string_view text,
                                                       SwitchCommand command);

// Settings the switch string decides for planemesh mesh, and whether it decides each of
// Triangle's implied behaviours (false where an explicit option of the command line does).
struct MeshSwitchPlan {
  TriangleSwitches switches;
  bool set_refine_mode = false;  // none without q and a, guaranteed with either
  bool set_boundary = false;     // no boundary nodes but the domain's vertices
  bool set_improve = false;      // no improvement passes
  bool set_renumber = false;     // input vertex numbers kept
  bool set_recovery = false;     // swap recovery, unless s
};

// Takes --triangle-switches off `args` (nullopt when absent) and checks it against the explicit
// options still on `args`, which it leaves for the command to parse.
[[nodiscard]] std::optional<MeshSwitchPlan> take_mesh_switches(Arguments& args);
[[nodiscard]] std::optional<TriangleSwitches> take_triangulate_switches(Arguments& args);

// Applies the plan to options parsed from the rest of the command line.
void apply_mesh_switches(const MeshSwitchPlan& plan, MeshOptions& options);

// The numbering of Triangle files: from 0 with z, otherwise as the input numbers.
[[nodiscard]] int switch_first_index(const TriangleSwitches& switches, int input_first_index);

// e and n: NAME.edge and NAME.neigh beside every NAME.node / NAME.ele output.
void queue_switch_outputs(io::OutputFiles& files, const TriangleSwitches& switches,
                          const std::vector<std::string>& outputs, const Mesh& mesh,
                          int first_index);

}  // namespace planemesh::cli
