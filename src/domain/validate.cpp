// validate(): every rule of a domain, all violations at once.
//
// The rules run in three tiers, each on what the tier before left usable:
//  1. structural: finite coordinates, positive weights, vertex ids in range, no self-loops,
//     coincident vertices or zero-length edges, no two straight edges on the same vertex pair,
//     well-formed curves that meet their vertices. An edge that fails here gets no geometry;
//  2. geometric, on the edges that have geometry: crossings, touches, zero angles at common
//     vertices, vertices on edges (intersections.cpp);
//  3. faces, only when tiers 1 and 2 found no error (faces of a graph that is not planar mean
//     nothing): inconsistent fill, dangling directed edges, seeds on the boundary or in
//     conflict, isolated vertices that no mesh will hold (faces.cpp, classify.cpp).
// Region numbers are checked last; they never block the faces.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "domain/faces.hpp"
#include "domain/format.hpp"
#include "domain/hull.hpp"
#include "domain/intersections.hpp"
#include "domain/report.hpp"
#include "planemesh/domain.hpp"

namespace planemesh {

namespace {

using detail::edge_label;
using detail::format_point;
using detail::make_violation;
using detail::vertex_label;

bool finite(Point p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

void check_vertices(const Domain& domain, std::vector<Violation>& out) {
  for (VertexId v = 0; v < domain.vertices.size(); ++v) {
    const DomainVertex& vertex = domain.vertices[v];
    if (!finite(vertex.position)) {
      Violation violation =
          make_violation(ViolationKind::kNonFiniteCoordinate,
                         vertex_label(domain, v) + " has a non-finite coordinate");
      violation.vertices = {v};
      out.push_back(std::move(violation));
    }
    if (!(std::isfinite(vertex.weight) && vertex.weight > 0.0)) {
      Violation violation = make_violation(ViolationKind::kInvalidWeight,
                                           vertex_label(domain, v) + " has weight " +
                                               detail::format_number(vertex.weight) +
                                               "; weights must be positive finite numbers");
      violation.vertices = {v};
      out.push_back(std::move(violation));
    }
  }
}

// Sorting the coordinates with the ids, rather than ids by their coordinates, keeps the sort on
// one flat array; equal coordinates (with -0 equal to +0) keep the ids in increasing order.
void check_coincident_vertices(const Domain& domain, std::vector<Violation>& out) {
  struct Entry {
    Point at;
    VertexId vertex;
  };
  std::vector<Entry> order;
  order.reserve(domain.vertices.size());
  for (VertexId v = 0; v < domain.vertices.size(); ++v) {
    if (finite(domain.vertices[v].position)) order.push_back({domain.vertices[v].position, v});
  }
  std::sort(order.begin(), order.end(), [](const Entry& a, const Entry& b) {
    if (a.at.x != b.at.x) return a.at.x < b.at.x;
    if (a.at.y != b.at.y) return a.at.y < b.at.y;
    return a.vertex < b.vertex;
  });
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && order[j].at == order[i].at) ++j;
    if (j - i > 1) {
      std::vector<VertexId> group;
      for (std::size_t k = i; k < j; ++k) group.push_back(order[k].vertex);
      const Point at = domain.vertices[group.front()].position;
      Violation violation =
          make_violation(ViolationKind::kCoincidentVertices,
                         "vertices " + detail::format_list({group.begin(), group.end()}) +
                             " are all at " + format_point(at) + ": merge them into one vertex");
      violation.vertices = group;
      violation.location = at;
      out.push_back(std::move(violation));
    }
    i = j;
  }
}

// The structural rules of one edge; true when the edge can have geometry.
bool check_edge(const Domain& domain, EdgeId e, std::vector<Violation>& out) {
  const DomainEdge& edge = domain.edges[e];
  const auto add = [&](ViolationKind kind, const std::string& text) {
    Violation violation = make_violation(kind, text);
    violation.edges = {e};
    if (kind != ViolationKind::kVertexOutOfRange) violation.vertices = {edge.first, edge.second};
    out.push_back(std::move(violation));
    return false;
  };
  const std::size_t n = domain.vertices.size();
  if (edge.first >= n || edge.second >= n) {
    return add(ViolationKind::kVertexOutOfRange,
               "edge " + std::to_string(e) + " joins vertices " + std::to_string(edge.first) +
                   " and " + std::to_string(edge.second) + ", but there are only " +
                   std::to_string(n) + " vertices (ids 0 to " + std::to_string(n == 0 ? 0 : n - 1) +
                   ")");
  }
  if (edge.first == edge.second) {
    return add(ViolationKind::kSelfLoop, edge_label(domain, e) +
                                             " starts and ends at the same vertex: a closed "
                                             "curve needs at least two edges");
  }
  const Point a = domain.vertices[edge.first].position;
  const Point b = domain.vertices[edge.second].position;
  if (!finite(a) || !finite(b)) return false;
  if (a == b) {
    return add(ViolationKind::kZeroLengthEdge,
               edge_label(domain, e) + " has zero length: both vertices are at " + format_point(a));
  }
  if (const auto problem = check_curve(a, b, edge.shape)) {
    const bool mismatch = problem->kind == CurveProblem::Kind::kEndpointMismatch;
    return add(mismatch ? ViolationKind::kCurveEndpointMismatch : ViolationKind::kMalformedCurve,
               edge_label(domain, e) + ": " + problem->message);
  }
  return true;
}

// Each straight edge after the first on its pair of vertices is reported, in edge order, with
// that first edge; one sort of the pairs finds them all.
void check_duplicate_edges(const Domain& domain, const std::vector<bool>& usable,
                           std::vector<Violation>& out) {
  struct Entry {
    std::uint64_t pair;  // lower vertex id in the high half
    EdgeId edge;
  };
  std::vector<Entry> entries;
  entries.reserve(domain.edges.size());
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    const DomainEdge& edge = domain.edges[e];
    if (!usable[e] || !std::holds_alternative<StraightShape>(edge.shape)) continue;
    const auto [lo, hi] = std::minmax(edge.first, edge.second);
    entries.push_back({(std::uint64_t{lo} << 32) | hi, e});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.pair != b.pair ? a.pair < b.pair : a.edge < b.edge;
  });
  std::vector<std::pair<EdgeId, EdgeId>> repeats;  // (edge, first edge on its pair)
  for (std::size_t i = 1; i < entries.size(); ++i) {
    std::size_t first = i - 1;
    while (i < entries.size() && entries[i].pair == entries[first].pair) {
      repeats.emplace_back(entries[i].edge, entries[first].edge);
      ++i;
    }
  }
  std::sort(repeats.begin(), repeats.end());
  for (const auto& [e, first] : repeats) {
    const DomainEdge& edge = domain.edges[e];
    Violation violation =
        make_violation(ViolationKind::kDuplicateEdge,
                       edge_label(domain, e) + " and " + edge_label(domain, first) +
                           " are both straight and join the same two vertices: remove one of them");
    violation.edges = {first, e};
    violation.vertices = {edge.first, edge.second};
    out.push_back(std::move(violation));
  }
}

void check_regions(const Domain& domain, std::vector<Violation>& out) {
  for (std::size_t r = 0; r < domain.regions.size(); ++r) {
    const Region& region = domain.regions[r];
    if (!finite(region.seed)) {
      Violation violation =
          make_violation(ViolationKind::kNonFiniteCoordinate,
                         detail::region_label(domain, r) + " has a non-finite seed coordinate");
      violation.regions = {r};
      out.push_back(std::move(violation));
    }
    if (region.max_area && !(std::isfinite(*region.max_area) && *region.max_area > 0.0)) {
      Violation violation =
          make_violation(ViolationKind::kInvalidRegion,
                         detail::region_label(domain, r) + " has maximum area " +
                             detail::format_number(*region.max_area) +
                             "; it must be a positive finite number (leave it out for no bound)");
      violation.regions = {r};
      out.push_back(std::move(violation));
    }
  }
}

// Curves closer than this count as touching: 1e-10 of the domain's extent, and never less than
// the rounding of its coordinates.
double resolution_of(const Domain& domain,
                     const std::vector<std::optional<detail::EdgeGeometry>>& geometry) {
  std::optional<BoundingBox> box;
  double magnitude = 0.0;
  const auto add = [&](Point p) {
    if (box) {
      detail::extend_box(*box, p);
    } else {
      box = BoundingBox{p, p};
    }
    magnitude = std::max({magnitude, std::abs(p.x), std::abs(p.y)});
  };
  for (const DomainVertex& v : domain.vertices) {
    if (finite(v.position)) add(v.position);
  }
  for (const auto& g : geometry) {
    if (!g) continue;
    add(g->box.min);
    add(g->box.max);
  }
  if (!box) return std::numeric_limits<double>::min();
  return std::max({1e-10 * std::hypot(box->width(), box->height()), 1e-14 * magnitude,
                   std::numeric_limits<double>::min()});
}

// "box.poly:17: " before the message, from its first item whose line is known, and the lines
// of all its items after it (of its edges, or of its vertices when it names no edge), so that
// the user finds every item in the file.
void name_source_lines(const SourcePositions& source, Violation& violation) {
  std::vector<std::size_t> lines;
  const auto add = [&lines](std::size_t line) {
    if (line != 0 && std::find(lines.begin(), lines.end(), line) == lines.end())
      lines.push_back(line);
  };
  for (const EdgeId e : violation.edges) add(source.edge_line(e));
  // The vertices of an edge are found through the edge.
  if (lines.empty()) {
    for (const VertexId v : violation.vertices) add(source.vertex_line(v));
  }
  for (const std::size_t r : violation.regions) add(source.region_line(r));
  if (lines.empty()) return;
  std::string place = source.file.empty() ? "line " + std::to_string(lines.front())
                                          : source.file + ":" + std::to_string(lines.front());
  std::string message = place + ": " + violation.message;
  if (lines.size() > 1) {
    message += " (lines";
    const std::size_t listed = std::min(lines.size(), detail::kMaxListed);
    for (std::size_t i = 0; i < listed; ++i)
      message += (i == 0 ? " " : ", ") + std::to_string(lines[i]);
    if (listed < lines.size()) message += " and " + std::to_string(lines.size() - listed) + " more";
    message += ")";
  }
  violation.message = std::move(message);
}

bool blocks_faces(const Violation& v) {
  return v.severity == Severity::kError && v.kind != ViolationKind::kInvalidRegion;
}

}  // namespace

DomainReport validate(const Domain& domain) {
  DomainReport report;
  std::vector<Violation>& out = report.violations;
  check_vertices(domain, out);
  check_coincident_vertices(domain, out);
  std::vector<bool> usable(domain.edges.size());
  std::vector<std::optional<detail::EdgeGeometry>> geometry(domain.edges.size());
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    usable[e] = check_edge(domain, e, out);
    if (usable[e]) geometry[e] = detail::make_edge_geometry(domain.curve(e), e);
  }
  check_duplicate_edges(domain, usable, out);
  const double resolution = resolution_of(domain, geometry);
  detail::find_geometric_violations(domain, geometry, resolution, out);
  if (std::none_of(out.begin(), out.end(), blocks_faces)) {
    Subdivision subdivision = detail::build_faces(domain, geometry, resolution, out);
    detail::classify_faces(domain, subdivision, out);
    report.subdivision = std::move(subdivision);
  }
  check_regions(domain, out);
  for (Violation& violation : out) name_source_lines(domain.source, violation);
  std::stable_sort(out.begin(), out.end(), [](const Violation& a, const Violation& b) {
    if (a.severity != b.severity) return a.severity == Severity::kError;
    return a.kind < b.kind;
  });
  return report;
}

}  // namespace planemesh
