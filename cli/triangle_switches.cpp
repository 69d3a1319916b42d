#include "triangle_switches.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <span>

#include "planemesh/io/triangle_format.hpp"

namespace planemesh::cli {

namespace {

// Switches planemesh has no counterpart for, with the reason given to the user.
struct Refusal {
  char letter;
  const char* reason;
};

constexpr Refusal kRefusedEverywhere[] = {
    {'r', "(refine a previous mesh) is not supported: planemesh meshes a domain from scratch"},
    {'u', "(a compiled-in triunsuitable test) is not supported: use --criterion or --max-area"},
    {'D',
     "(conforming Delaunay) is not supported: planemesh makes constrained Delaunay meshes; "
     "with q its refinement splits every segment encroached from a meshed side, except those a "
     "small input angle protects, but it does not promise the unconstrained Delaunay property"},
    {'j',
     "(jettison unused vertices) is not supported: the output keeps the input's vertex list, so "
     "that input vertex v stays vertex v"},
    {'v', "(Voronoi diagram) is not supported: planemesh writes no Voronoi output"},
    {'g', "(.off output) is not supported: name the outputs with -o (.msh, .vtu, .svg, ...)"},
    {'B', "(no boundary markers) is not supported: planemesh's writers always write markers"},
    {'P', "(no .poly output) is not supported: planemesh writes exactly the files -o names"},
    {'N', "(no .node output) is not supported: planemesh writes exactly the files -o names"},
    {'E', "(no .ele output) is not supported: planemesh writes exactly the files -o names"},
    {'I', "(no iteration numbers) is not supported: planemesh writes exactly the files -o names"},
    {'O', "(ignore holes) is not supported: planemesh always honours the domain's holes"},
    {'X', "(no exact arithmetic) is not supported: planemesh's predicates are always exact"},
    {'F',
     "(Fortune's sweepline) is not supported: every algorithm gives the same Delaunay "
     "triangulation; leave it out, or give i"},
    {'l',
     "(vertical cuts only) is not supported: planemesh has no divide-and-conquer; leave it out"},
    {'h', "(help) is not a switch here: run planemesh COMMAND --help"},
};

constexpr Refusal kRefusedForMesh[] = {
    {'C', "(check the mesh) is not supported by planemesh mesh: run planemesh stats on the output"},
};

constexpr Refusal kRefusedForTriangulate[] = {
    {'p', "(a planar straight line graph) needs planemesh mesh: triangulate takes points only"},
    {'q', "(quality refinement) needs planemesh mesh with p"},
    {'a', "(area bounds) needs planemesh mesh with p"},
    {'Y', "(no Steiner points on segments) needs planemesh mesh with p"},
    {'o', "(second-order triangles) needs planemesh mesh with p"},
    {'S', "(Steiner point limit) needs planemesh mesh with p"},
    {'s', "(segment splitting) needs planemesh mesh with p"},
    {'A', "(regional attributes) needs planemesh mesh with p: a point set has no regions"},
};

[[noreturn]] void refuse(std::string_view text, char letter, const std::string& why) {
  throw UsageError("--triangle-switches '" + std::string(text) + "': switch " +
                   std::string(1, letter) + " " + why);
}

const char* find_refusal(std::span<const Refusal> table, char letter) {
  for (const Refusal& r : table) {
    if (r.letter == letter) return r.reason;
  }
  return nullptr;
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// The number right after a switch: digits and '.', then an exponent only where 'e' is followed
// by a digit or a signed digit (a bare 'e' is the edges switch, as in "a0.1e").
std::string_view take_number(std::string_view text, std::size_t& i) {
  const std::size_t start = i;
  while (i < text.size() && (is_digit(text[i]) || text[i] == '.')) ++i;
  if (i > start && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '-' || text[j] == '+')) ++j;
    if (j < text.size() && is_digit(text[j])) {
      i = j;
      while (i < text.size() && is_digit(text[i])) ++i;
    }
  }
  return text.substr(start, i - start);
}

double to_double(std::string_view text, char letter, std::string_view number) {
  double value = 0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (error != std::errc() || end != number.data() + number.size() || !std::isfinite(value)) {
    refuse(text, letter, "needs a number, not '" + std::string(number) + "'");
  }
  return value;
}

// Whether an explicit option is on the command line, without taking it off: the command parses
// it later. A copy is probed because Arguments only consumes.
bool given(const Arguments& args, std::initializer_list<std::string_view> names) {
  Arguments copy = args;
  return !copy.values(names).empty();
}

bool given_flag(const Arguments& args, std::string_view name) {
  Arguments copy = args;
  return copy.flag(name);
}

std::vector<std::string> given_values(const Arguments& args,
                                      std::initializer_list<std::string_view> names) {
  Arguments copy = args;
  return copy.values(names);
}

[[noreturn]] void conflict(const std::string& text, const std::string& what,
                           const std::string& option) {
  throw UsageError("--triangle-switches '" + text + "' and " + option + " both set " + what +
                   ": give one of them");
}

bool is_triangle_output(const std::string& name) {
  const auto ext = std::filesystem::path(name).extension();
  return ext == ".node" || ext == ".ele";
}

void check_edge_outputs(const Arguments& args, const TriangleSwitches& switches,
                        const std::string& text) {
  if (!switches.edges && !switches.neighbours) return;
  for (const auto& o : given_values(args, {"-o", "--output"})) {
    if (is_triangle_output(o)) return;
  }
  throw UsageError("--triangle-switches '" + text + "': switch " +
                   std::string(switches.edges ? "e" : "n") +
                   " writes NAME.edge / NAME.neigh beside Triangle files: give -o NAME.ele");
}

}  // namespace

TriangleSwitches parse_triangle_switches(std::string_view text, SwitchCommand command) {
  TriangleSwitches s;
  const auto command_refusals = command == SwitchCommand::kMesh
                                    ? std::span<const Refusal>(kRefusedForMesh)
                                    : std::span<const Refusal>(kRefusedForTriangulate);
  bool fixed_area = false;
  std::size_t i = 0;
  while (i < text.size()) {
    const char letter = text[i];
    if (letter == ' ' || letter == '\t' ||
        (letter == '-' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t'))) {
      ++i;
      continue;
    }
    ++i;
    if (const char* why = find_refusal(command_refusals, letter)) refuse(text, letter, why);
    if (const char* why = find_refusal(kRefusedEverywhere, letter)) refuse(text, letter, why);
    switch (letter) {
      case 'p':
        s.pslg = true;
        break;
      case 'q': {
        if (s.min_angle) refuse(text, letter, "is given twice");
        const auto number = take_number(text, i);
        s.min_angle = number.empty() ? 20.0 : to_double(text, letter, number);
        if (!(*s.min_angle >= 0 && *s.min_angle <= 40)) {
          refuse(text, letter,
                 "asks for " + std::string(number) +
                     " degrees: planemesh guarantees smallest angles of 0 to 40 degrees");
        }
        break;
      }
      case 'a': {
        const auto number = take_number(text, i);
        if (number.empty()) {
          s.region_areas = true;
          break;
        }
        if (fixed_area) refuse(text, letter, "is given twice with an area");
        fixed_area = true;
        s.max_area = to_double(text, letter, number);
        if (!(*s.max_area > 0))
          refuse(text, letter, "needs a positive area, not " + std::string(number));
        break;
      }
      case 'Y':
        s.no_steiner_on_segments = true;
        break;
      case 'o':
        if (i >= text.size() || text[i] != '2') {
          refuse(text, letter, "must be o2 (second-order triangles): planemesh has orders 1 and 2");
        }
        ++i;
        s.second_order = true;
        break;
      case 'Q':
        s.quiet = true;
        break;
      case 'V':
        s.verbose = true;
        break;
      case 'z':
        s.zero_based = true;
        break;
      case 'e':
        s.edges = true;
        break;
      case 'n':
        s.neighbours = true;
        break;
      case 'A':
        s.region_attributes = true;
        break;
      case 'c':
        s.convex_hull = true;
        break;
      case 'S': {
        if (s.max_steiner) refuse(text, letter, "is given twice");
        const std::size_t start = i;
        while (i < text.size() && is_digit(text[i])) ++i;
        std::size_t count = 0;
        const auto digits = text.substr(start, i - start);
        if (!digits.empty()) {
          const auto [end, error] =
              std::from_chars(digits.data(), digits.data() + digits.size(), count);
          if (error != std::errc() || end != digits.data() + digits.size()) {
            refuse(text, letter, "has a count out of range: " + std::string(digits));
          }
        }
        s.max_steiner = count;
        break;
      }
      case 's':
        s.split_segments = true;
        break;
      case 'i':
        s.incremental = true;
        break;
      case 'C':
        s.check = true;
        break;
      default:
        if (is_digit(letter) || letter == '.') {
          refuse(text, letter, "is a number that follows no switch (numbers follow q, a and S)");
        }
        refuse(text, letter, "is not one of Triangle's switches");
    }
  }
  if (s.quiet && s.verbose) refuse(text, 'V', "contradicts Q (quiet)");
  if (command == SwitchCommand::kMesh && !s.pslg) {
    throw UsageError("--triangle-switches '" + std::string(text) +
                     "' has no p: without p Triangle triangulates the vertices only, while "
                     "planemesh mesh meshes the domain; add p, or run planemesh triangulate");
  }
  return s;
}

std::optional<MeshSwitchPlan> take_mesh_switches(Arguments& args) {
  const auto value = args.value({"--triangle-switches"});
  if (!value) return std::nullopt;
  const std::string& text = *value;
  MeshSwitchPlan plan{parse_triangle_switches(text, SwitchCommand::kMesh)};
  const TriangleSwitches& s = plan.switches;

  const bool explicit_mode = given(args, {"--refine"}) || given(args, {"--criterion"});
  if ((s.min_angle || s.max_area) && explicit_mode) {
    conflict(text, "the refinement (q, a)", "--refine/--criterion");
  }
  if (s.min_angle && given(args, {"--min-angle"}))
    conflict(text, "the smallest angle (q)", "--min-angle");
  if (s.max_area && given(args, {"--max-area"})) conflict(text, "the area bound (a)", "--max-area");
  if (s.max_steiner && given(args, {"--max-inner-nodes"}))
    conflict(text, "the node limit (S)", "--max-inner-nodes");
  if (s.incremental) {
    for (const auto& v : given_values(args, {"--algorithm"})) {
      if (v != "flip") conflict(text, "the triangulation algorithm (i)", "--algorithm " + v);
    }
  }
  if (s.split_segments) {
    for (const auto& v : given_values(args, {"--recovery"})) {
      if (v != "split") conflict(text, "the boundary recovery (s)", "--recovery " + v);
    }
  }
  if (s.second_order) {
    for (const auto& v : given_values(args, {"--order"})) {
      if (v == "1") conflict(text, "the element order (o2)", "--order 1");
    }
  }
  check_edge_outputs(args, s, text);

  plan.set_refine_mode = !explicit_mode;
  plan.set_boundary = !given(args, {"--boundary-nodes"}) && !given(args, {"--size"}) &&
                      !given(args, {"--max-chord-deviation"});
  plan.set_improve = !given(args, {"--improve"}) && !given(args, {"--smoothing"}) &&
                     !given_flag(args, "--improve-until-stable") &&
                     !given_flag(args, "--slide-on-curves");
  plan.set_renumber = !given(args, {"--renumber"});
  plan.set_recovery = !given(args, {"--recovery"});
  return plan;
}

std::optional<TriangleSwitches> take_triangulate_switches(Arguments& args) {
  const auto value = args.value({"--triangle-switches"});
  if (!value) return std::nullopt;
  TriangleSwitches s = parse_triangle_switches(*value, SwitchCommand::kTriangulate);
  if (s.incremental) {
    for (const auto& v : given_values(args, {"--algorithm"})) {
      if (v != "flip") conflict(*value, "the triangulation algorithm (i)", "--algorithm " + v);
    }
  }
  check_edge_outputs(args, s, *value);
  return s;
}

void apply_mesh_switches(const MeshSwitchPlan& plan, MeshOptions& options) {
  const TriangleSwitches& s = plan.switches;
  RefineOptions& refine = options.refine;
  const bool refines = s.min_angle || s.max_area || s.region_areas;
  if (plan.set_refine_mode) refine.mode = refines ? RefineMode::kGuaranteed : RefineMode::kNone;
  if (s.min_angle) {
    refine.min_angle_degrees = *s.min_angle;
  } else if (plan.set_refine_mode && refines) {
    refine.min_angle_degrees = 0;  // a without q: area bounds only, as Triangle
  }
  if (s.max_area) refine.max_area = *s.max_area;
  refine.region_max_area = s.region_areas;
  refine.size_from_boundary = false;
  if (s.no_steiner_on_segments) refine.boundary_steiner = false;
  if (s.max_steiner) refine.max_inner_nodes = *s.max_steiner;
  if (s.second_order) options.order = 2;
  if (s.convex_hull) options.convex_hull = true;
  if (s.incremental) options.boundary.delaunay.retriangulation = Retriangulation::kInnerAngles;
  if (plan.set_recovery) {
    options.boundary.recovery.method =
        s.split_segments ? RecoveryMethod::kSplit : RecoveryMethod::kSwap;
  }
  // The largest size gives each edge one sub-edge: only curves get the nodes their turning and
  // the faithfulness of their chords need (a count of 0 new nodes would forbid those).
  if (plan.set_boundary) options.discretize.size = std::numeric_limits<double>::max();
  if (plan.set_improve) options.improve.passes = 0;
  if (plan.set_renumber) options.renumber = RenumberMethod::kNone;
}

int switch_first_index(const TriangleSwitches& switches, int input_first_index) {
  return switches.zero_based ? 0 : input_first_index;
}

void queue_switch_outputs(io::OutputFiles& files, const TriangleSwitches& switches,
                          const std::vector<std::string>& outputs, const Mesh& mesh,
                          int first_index) {
  for (const auto& o : outputs) {
    if (!is_triangle_output(o)) continue;
    std::filesystem::path base(o);
    if (switches.edges)
      files.add(base.replace_extension(".edge"), io::format_edge(mesh, first_index));
    if (switches.neighbours) {
      files.add(base.replace_extension(".neigh"), io::format_neigh(mesh, first_index));
    }
  }
}

}  // namespace planemesh::cli
