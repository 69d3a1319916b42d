// The boundary discretisation stage: checks the options, surveys the edges that bound a filled
// face (length, weighted length, turning, the minimum sub-edge count of the turning and chord
// bounds, a geometric tie key), decides each edge's sub-edge count by the requested mode, and
// then places the nodes edge by edge (grading.cpp) into the flat node and segment arrays, again
// with more sub-edges on the curved edges whose chords would not keep the faces (faithful.cpp).
// Every count is checked against the node limit before the arrays are allocated.
#include "planemesh/discretize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "discretize/allocation.hpp"
#include "discretize/faithful.hpp"
#include "discretize/grading.hpp"
#include "domain/format.hpp"
#include "domain/report.hpp"

namespace planemesh {

namespace {

using detail::format_number;

// Node and segment indices are 32-bit, with kInvalid reserved.
constexpr std::uint64_t kIndexLimit = kInvalid - 1;
// A chord bound below this fraction of a curved edge's length asks for a precision that the
// curve evaluation does not have.
constexpr double kSmallestRelativeChordBound = 1e-10;
constexpr double kDefaultCoarse = 1.0 / 20.0;
constexpr double kDefaultFine = 1.0 / 200.0;

struct EdgeSurvey {
  EdgeId edge = 0;
  detail::WeightedEdge geometry;
  double weighted_length = 0.0;
  double turning = 0.0;
  std::uint64_t minimum = 1;  // sub-edges
  detail::TieKey key;
  // Sub-edges the chords need to keep the faces (faithful.hpp); unlike `minimum`, no request
  // overrides it.
  std::uint64_t faces_minimum = 1;
  // On a straight edge whose rounded nodes stray onto or across another edge: the most
  // sub-edges that may keep the faces, halved until they do (one sub-edge is the edge itself).
  std::optional<std::uint64_t> faces_maximum;
};

void check_options(const DiscretizeOptions& options) {
  const auto invalid = [](const std::string& message) {
    throw Error(ErrorCode::kInvalidInput, message);
  };
  if (options.boundary_nodes && options.size) {
    invalid("give either boundary_nodes or size, not both");
  }
  if (options.size && !(std::isfinite(*options.size) && *options.size > 0.0)) {
    invalid("size must be a positive finite number, got " + format_number(*options.size));
  }
  if (!(options.max_turn_degrees >= 0.0 && options.max_turn_degrees <= 180.0)) {
    invalid("max_turn_degrees must lie in [0, 180] (0 disables it), got " +
            format_number(options.max_turn_degrees));
  }
  if (options.max_chord_deviation &&
      !(std::isfinite(*options.max_chord_deviation) && *options.max_chord_deviation > 0.0)) {
    invalid("max_chord_deviation must be a positive finite number, got " +
            format_number(*options.max_chord_deviation));
  }
  if (options.max_nodes > kIndexLimit) {
    invalid("max_nodes must be at most " + std::to_string(kIndexLimit) + ", got " +
            std::to_string(options.max_nodes));
  }
}

[[noreturn]] void limit_reached(const std::string& what, std::uint64_t limit) {
  throw Error(ErrorCode::kLimitReached,
              what + " would exceed the limit max_nodes = " + std::to_string(limit));
}

void check_inputs(const Domain& domain, const Subdivision& subdivision,
                  const DiscretizeOptions& options) {
  if (subdivision.edge_faces.size() != domain.edges.size()) {
    throw Error(ErrorCode::kInvalidInput,
                "the subdivision has faces for " + std::to_string(subdivision.edge_faces.size()) +
                    " edges but the domain has " + std::to_string(domain.edges.size()));
  }
  for (const auto& faces : subdivision.edge_faces) {
    if (faces[0] >= subdivision.faces.size() || faces[1] >= subdivision.faces.size()) {
      throw Error(ErrorCode::kInvalidInput, "the subdivision names a face that it does not have");
    }
  }
  for (VertexId v = 0; v < domain.vertices.size(); ++v) {
    const double w = domain.vertices[v].weight;
    if (!(std::isfinite(w) && w > 0.0)) {
      throw Error(ErrorCode::kInvalidInput, detail::vertex_label(domain, v) + " has weight " +
                                                format_number(w) +
                                                "; weights must be positive finite numbers");
    }
  }
  const std::uint64_t vertices = domain.vertices.size();
  if (vertices > options.max_nodes) {
    limit_reached("the domain's " + std::to_string(vertices) + " vertices", options.max_nodes);
  }
  if (options.boundary_nodes && *options.boundary_nodes > options.max_nodes - vertices) {
    limit_reached("boundary_nodes = " + std::to_string(*options.boundary_nodes) + " with the " +
                      std::to_string(vertices) + " domain vertices",
                  options.max_nodes);
  }
}

// The smallest sub-edge count the turning and chord bounds allow on one edge.
std::uint64_t edge_minimum(const Domain& domain, const EdgeSurvey& survey,
                           const DiscretizeOptions& options, std::uint64_t new_node_room) {
  const std::uint64_t limit = new_node_room + 1;
  std::uint64_t minimum = 1;
  if (options.max_turn_degrees > 0.0 && survey.turning > 0.0) {
    const double max_turn = options.max_turn_degrees * std::numbers::pi / 180.0;
    minimum = detail::turning_minimum(survey.turning, max_turn, survey.geometry.w0,
                                      survey.geometry.w1, minimum, limit);
  }
  const std::optional<double> bound = options.max_chord_deviation;
  if (bound && minimum <= limit && survey.geometry.kind != detail::CurveClass::kStraight) {
    if (*bound < kSmallestRelativeChordBound * survey.geometry.length) {
      throw Error(ErrorCode::kInvalidInput,
                  "max_chord_deviation " + format_number(*bound) + " is below " +
                      format_number(kSmallestRelativeChordBound) + " of the length " +
                      format_number(survey.geometry.length) + " of " +
                      detail::edge_label(domain, survey.edge) + ", finer than doubles resolve");
    }
    minimum = detail::chord_minimum(survey.geometry, *bound, minimum, limit);
  }
  if (minimum > limit) {
    throw Error(
        ErrorCode::kLimitReached,
        "the turning and chord-deviation bounds on " + detail::edge_label(domain, survey.edge) +
            " need more than " + std::to_string(new_node_room) +
            " new nodes, the room left by max_nodes = " + std::to_string(options.max_nodes));
  }
  return minimum;
}

std::vector<EdgeSurvey> survey_edges(const Domain& domain, const Subdivision& subdivision,
                                     const DiscretizeOptions& options) {
  const std::uint64_t room = options.max_nodes - domain.vertices.size();
  std::vector<EdgeSurvey> surveys;
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    if (!subdivision.filled(e, Side::kLeft) && !subdivision.filled(e, Side::kRight)) continue;
    detail::WeightedEdge geometry = detail::weighted_edge(domain, e);
    const double weighted_length = std::sqrt(geometry.w0 * geometry.w1) * geometry.length;
    const double turning = detail::total_turning(geometry, domain.edges[e].shape);
    const Curve& c = geometry.curve;
    const detail::TieKey key = detail::tie_key(c.start(), c.end(), c.point(0.5));
    EdgeSurvey s{e, std::move(geometry), weighted_length, turning, 1, key, 1, std::nullopt};
    s.minimum = edge_minimum(domain, s, options, room);
    surveys.push_back(std::move(s));
  }
  return surveys;
}

// Count mode: the minimums first when they fit in the request, the plain distribution otherwise;
// the faces' minimums in any case. The straight edges held at a maximum keep it, and the others
// share the rest.
std::vector<std::uint64_t> counts_for_total(const Domain& domain,
                                            const std::vector<EdgeSurvey>& surveys,
                                            std::uint64_t requested, Discretization& result) {
  if (surveys.empty()) {
    if (requested > 0) {
      throw Error(ErrorCode::kInvalidInput,
                  std::to_string(requested) +
                      " boundary nodes requested, but no edge bounds a filled face");
    }
    return {};
  }
  std::uint64_t held_nodes = 0;
  std::vector<std::size_t> shared;
  for (std::size_t i = 0; i < surveys.size(); ++i) {
    if (surveys[i].faces_maximum) {
      held_nodes += *surveys[i].faces_maximum - 1;
    } else {
      shared.push_back(i);
    }
  }
  if (shared.empty() && held_nodes < requested) {
    const EdgeSurvey& s = surveys.front();
    throw Error(ErrorCode::kDegenerate,
                "boundary_nodes = " + std::to_string(requested) +
                    " cannot be placed: " + detail::edge_label(domain, s.edge) +
                    " and every other edge run within rounding of another edge, so that nodes "
                    "rounded to doubles on them would land on or across it; request at most " +
                    std::to_string(held_nodes) + " boundary nodes or give a size");
  }
  // Halving the held edges never adds nodes, so the rest fits in what is left.
  requested -= std::min(requested, held_nodes);
  std::uint64_t needed = 0;
  std::uint64_t kept = 0;
  std::size_t largest = shared.front();
  std::size_t widest = shared.front();
  for (const std::size_t i : shared) {
    needed += std::max(surveys[i].minimum, surveys[i].faces_minimum) - 1;
    kept += surveys[i].faces_minimum - 1;
    if (surveys[i].minimum > surveys[largest].minimum) largest = i;
    if (surveys[i].faces_minimum > surveys[widest].faces_minimum) widest = i;
  }
  if (kept > requested) {
    throw Error(ErrorCode::kInvalidInput,
                "boundary_nodes = " + std::to_string(requested + held_nodes) +
                    " is too few to keep the faces of the domain: " +
                    detail::edge_label(domain, surveys[widest].edge) +
                    " needs more new nodes, or its chords cut across other edges or pass on the "
                    "wrong side of nodes; request more boundary nodes");
  }
  const bool fits = needed <= requested;
  if (!fits) {
    result.diagnostics.push_back(
        {Diagnostic::Level::kWarning,
         "the turning and chord-deviation bounds need " + std::to_string(needed) +
             " new boundary nodes (" + std::to_string(surveys[largest].minimum - 1) + " on " +
             detail::edge_label(domain, surveys[largest].edge) + "), more than the " +
             std::to_string(requested) + " requested: they are not applied; request at least " +
             std::to_string(needed) +
             " nodes, or relax max_turn_degrees (0 disables it) or max_chord_deviation"});
  }
  std::vector<detail::AllocationItem> items;
  items.reserve(shared.size());
  for (const std::size_t i : shared) {
    const EdgeSurvey& s = surveys[i];
    items.push_back(
        {s.weighted_length, fits ? std::max(s.minimum, s.faces_minimum) : s.faces_minimum, s.key});
  }
  detail::Allocation allocation = detail::allocate_sub_edges(items, requested);
  result.size = allocation.average;
  std::vector<std::uint64_t> counts(surveys.size(), 0);
  for (std::size_t k = 0; k < shared.size(); ++k) counts[shared[k]] = allocation.sub_edges[k];
  for (std::size_t i = 0; i < surveys.size(); ++i) {
    if (surveys[i].faces_maximum) counts[i] = *surveys[i].faces_maximum;
  }
  return counts;
}

double default_size(const std::vector<EdgeSurvey>& surveys, Discretization& result) {
  BoundingBox box{surveys.front().geometry.curve.start(), surveys.front().geometry.curve.start()};
  double shortest = std::numeric_limits<double>::infinity();
  for (const EdgeSurvey& s : surveys) {
    const Curve& c = s.geometry.curve;
    const BoundingBox b =
        s.geometry.kind == detail::CurveClass::kStraight
            ? BoundingBox{{std::min(c.start().x, c.end().x), std::min(c.start().y, c.end().y)},
                          {std::max(c.start().x, c.end().x), std::max(c.start().y, c.end().y)}}
            : c.bounding_box();
    box = {{std::min(box.min.x, b.min.x), std::min(box.min.y, b.min.y)},
           {std::max(box.max.x, b.max.x), std::max(box.max.y, b.max.y)}};
    shortest = std::min(shortest, s.weighted_length);
  }
  const double extent = std::max(box.width(), box.height());
  const double size = std::min(kDefaultCoarse * extent, std::max(shortest, kDefaultFine * extent));
  result.diagnostics.push_back(
      {Diagnostic::Level::kNote, "neither boundary_nodes nor size given: using size " +
                                     format_number(size) + " (extent " + format_number(extent) +
                                     ", shortest weighted edge " + format_number(shortest) + ")"});
  return size;
}

// Size and default modes: max(minimum, ceil(l' / H)) sub-edges per edge, within the limit.
std::vector<std::uint64_t> counts_for_size(const std::vector<EdgeSurvey>& surveys, double size,
                                           std::uint64_t room, std::uint64_t max_nodes) {
  std::vector<std::uint64_t> counts;
  counts.reserve(surveys.size());
  double new_nodes = 0.0;
  for (const EdgeSurvey& s : surveys) {
    const double ideal = std::ceil(s.weighted_length / size * (1.0 - detail::kCountSlack));
    const double count =
        s.faces_maximum
            ? static_cast<double>(*s.faces_maximum)
            : std::max({static_cast<double>(std::max(s.minimum, s.faces_minimum)), ideal, 1.0});
    new_nodes += count - 1.0;
    if (new_nodes > static_cast<double>(room)) {
      limit_reached(
          "size " + format_number(size) + " (more than " + std::to_string(room) + " new nodes)",
          max_nodes);
    }
    counts.push_back(static_cast<std::uint64_t>(count));
  }
  return counts;
}

[[noreturn]] void too_close(const Domain& domain, const EdgeSurvey& survey, std::uint64_t nodes) {
  throw Error(ErrorCode::kDegenerate, detail::edge_label(domain, survey.edge) + " (length " +
                                          format_number(survey.geometry.length) + ", weights " +
                                          format_number(survey.geometry.w0) + " and " +
                                          format_number(survey.geometry.w1) + ") cannot hold " +
                                          std::to_string(nodes) +
                                          " new nodes at distinct positions in double precision");
}

// Appends the edge's new nodes and its segments; returns its largest chord deviation.
double place_edge(const Domain& domain, const EdgeSurvey& survey, std::uint64_t sub_edges,
                  LargeArray<double>& parameters, Discretization& result) {
  const detail::Grading grading(sub_edges, survey.geometry.w0, survey.geometry.w1);
  detail::node_parameters(survey.geometry, grading, parameters);
  const DomainEdge& edge = domain.edges[survey.edge];
  const Curve& curve = survey.geometry.curve;
  auto previous = static_cast<std::uint32_t>(edge.first);
  Point previous_point = curve.start();
  // The rounded points of a straight edge need not follow their parameters: on an edge a few
  // ulps long they can come out of order or on its first vertex. Its nodes must advance along
  // its main axis, from the first vertex to the second.
  const Point from = curve.start();
  const Point to = curve.end();
  const bool along_x = std::abs(to.x - from.x) >= std::abs(to.y - from.y);
  const bool increasing = along_x ? to.x > from.x : to.y > from.y;
  const auto advances = [&](Point before, Point after) {
    const double u = along_x ? before.x : before.y;
    const double v = along_x ? after.x : after.y;
    return increasing ? v > u : v < u;
  };
  const bool straight = curve.is_straight();
  for (std::uint64_t k = 1; k <= sub_edges; ++k) {
    const double s = parameters[k];
    const bool last = k == sub_edges;
    const Point p = last ? curve.end() : curve.point(s);
    // A node rounded onto the edge's far vertex is as bad as one onto the previous node.
    if (!(s > parameters[k - 1]) || p == previous_point || (!last && p == curve.end()) ||
        (straight && !advances(previous_point, p)))
      too_close(domain, survey, sub_edges - 1);
    const auto node = last ? static_cast<std::uint32_t>(edge.second)
                           : static_cast<std::uint32_t>(result.nodes.size());
    if (!last) result.nodes.push_back({p, grading.node_weight(k), kInvalid, survey.edge, s});
    result.segments.push_back({previous, node, survey.edge, parameters[k - 1], s});
    previous = node;
    previous_point = p;
  }
  return detail::max_chord_deviation(survey.geometry, grading, parameters);
}

void place_nodes(const Domain& domain, const std::vector<EdgeSurvey>& surveys,
                 const std::vector<std::uint64_t>& counts, Discretization& result) {
  std::uint64_t new_nodes = 0;
  std::uint64_t segments = 0;
  for (const std::uint64_t c : counts) {
    new_nodes += c - 1;
    segments += c;
  }
  if (segments > kIndexLimit) {
    throw Error(ErrorCode::kLimitReached,
                std::to_string(segments) + " boundary segments exceed 32-bit indices");
  }
  result.nodes.reserve(domain.vertices.size() + new_nodes);
  result.segments.reserve(segments);
  for (VertexId v = 0; v < domain.vertices.size(); ++v) {
    result.nodes.push_back(
        {domain.vertices[v].position, domain.vertices[v].weight, v, kInvalid, 0.0});
  }
  LargeArray<double> parameters;
  for (std::size_t i = 0; i < surveys.size(); ++i) {
    const EdgeSurvey& s = surveys[i];
    EdgeDiscretization& record = result.edges[s.edge];
    record.discretized = true;
    record.length = s.geometry.length;
    record.weighted_length = s.weighted_length;
    record.turning = s.turning;
    record.minimum_nodes = static_cast<std::uint32_t>(s.minimum - 1);
    record.new_nodes = static_cast<std::uint32_t>(counts[i] - 1);
    record.first_node = static_cast<std::uint32_t>(result.nodes.size());
    record.first_segment = static_cast<std::uint32_t>(result.segments.size());
    record.chord_deviation = place_edge(domain, s, counts[i], parameters, result);
    if (record.chord_deviation > result.max_chord_deviation ||
        result.max_chord_deviation_edge == kInvalid) {
      result.max_chord_deviation = record.chord_deviation;
      result.max_chord_deviation_edge = s.edge;
    }
  }
}

void report(const Domain& domain, const DiscretizeOptions& options,
            const std::vector<EdgeSurvey>& surveys, Discretization& result) {
  constexpr std::size_t kNamed = 3;
  std::vector<EdgeId> skipped;
  for (EdgeId e = 0; e < result.edges.size(); ++e) {
    if (!result.edges[e].discretized) skipped.push_back(e);
  }
  if (!skipped.empty()) {
    std::string message = std::to_string(skipped.size()) +
                          (skipped.size() == 1 ? " edge borders no filled face and is"
                                               : " edges border no filled face and are") +
                          " not discretised: ";
    for (std::size_t i = 0; i < std::min(skipped.size(), kNamed); ++i) {
      message += (i > 0 ? ", " : "") + detail::edge_label(domain, skipped[i]);
    }
    if (skipped.size() > kNamed) message += ", ...";
    result.diagnostics.push_back({Diagnostic::Level::kNote, message});
  }
  std::vector<const EdgeSurvey*> raised;
  for (const EdgeSurvey& s : surveys) {
    if (s.faces_minimum > 1) raised.push_back(&s);
  }
  if (!raised.empty()) {
    std::string message = std::to_string(raised.size()) +
                          (raised.size() == 1 ? " curved edge gets" : " curved edges get") +
                          " more sub-edges than asked for, so that the chords neither cut "
                          "across other edges nor pass on the wrong side of nodes: ";
    for (std::size_t i = 0; i < std::min(raised.size(), kNamed); ++i) {
      message += (i > 0 ? ", " : "") + detail::edge_label(domain, raised[i]->edge) + " at least " +
                 std::to_string(raised[i]->faces_minimum);
    }
    if (raised.size() > kNamed) message += ", ...";
    result.diagnostics.push_back({Diagnostic::Level::kNote, message});
  }
  std::vector<const EdgeSurvey*> lowered;
  for (const EdgeSurvey& s : surveys) {
    if (s.faces_maximum) lowered.push_back(&s);
  }
  if (!lowered.empty()) {
    std::string message =
        std::to_string(lowered.size()) +
        (lowered.size() == 1 ? " straight edge gets" : " straight edges get") +
        " fewer sub-edges than asked for, because it runs within rounding of another edge and "
        "nodes rounded to doubles on it would land on or across that edge: ";
    for (std::size_t i = 0; i < std::min(lowered.size(), kNamed); ++i) {
      message += (i > 0 ? ", " : "") + detail::edge_label(domain, lowered[i]->edge) + " at most " +
                 std::to_string(*lowered[i]->faces_maximum);
    }
    if (lowered.size() > kNamed) message += ", ...";
    result.diagnostics.push_back({Diagnostic::Level::kNote, message});
  }
  if (options.max_chord_deviation && result.max_chord_deviation > *options.max_chord_deviation) {
    result.diagnostics.push_back(
        {Diagnostic::Level::kWarning,
         "the chord deviation " + format_number(result.max_chord_deviation) + " on " +
             detail::edge_label(domain, result.max_chord_deviation_edge) +
             " exceeds max_chord_deviation = " + format_number(*options.max_chord_deviation)});
  }
}

}  // namespace

Discretization discretize(const Domain& domain, const Subdivision& subdivision,
                          const DiscretizeOptions& options) {
  check_options(options);
  check_inputs(domain, subdivision, options);
  std::vector<EdgeSurvey> surveys = survey_edges(domain, subdivision, options);
  // Shorter sub-edges have tighter caps, so raising the counts of the curved edges whose chords
  // lose the faces ends once the caps are clear of everything else; doubling keeps the rounds
  // few. A straight edge's strips vanish at one sub-edge, so its count is halved instead. Each
  // round ends here, raises a count, which the node limit or the request bounds, or halves one.
  for (;;) {
    Discretization result;
    result.edges.resize(domain.edges.size());
    std::vector<std::uint64_t> counts;
    if (options.boundary_nodes) {
      result.mode = DiscretizeMode::kCount;
      counts = counts_for_total(domain, surveys, *options.boundary_nodes, result);
    } else {
      result.mode = options.size ? DiscretizeMode::kSize : DiscretizeMode::kDefaultSize;
      result.size = options.size.value_or(0.0);
      if (!surveys.empty()) {
        if (!options.size) result.size = default_size(surveys, result);
        counts = counts_for_size(surveys, result.size, options.max_nodes - domain.vertices.size(),
                                 options.max_nodes);
      }
    }
    place_nodes(domain, surveys, counts, result);
    const std::vector<EdgeId> unfaithful = detail::edges_with_unfaithful_chords(domain, result);
    if (unfaithful.empty()) {
      report(domain, options, surveys, result);
      return result;
    }
    for (std::size_t i = 0; i < surveys.size(); ++i) {
      EdgeSurvey& s = surveys[i];
      if (!std::binary_search(unfaithful.begin(), unfaithful.end(), s.edge)) continue;
      if (s.geometry.curve.is_straight()) {
        s.faces_maximum = std::max<std::uint64_t>(1, counts[i] / 2);
      } else {
        s.faces_minimum = 2 * counts[i];
      }
    }
  }
}

Discretization discretize(const Domain& domain, const DiscretizeOptions& options) {
  return discretize(domain, compute_subdivision(domain), options);
}

}  // namespace planemesh
