// Runs generate() on small domains decoded from the fuzzer's bytes and checks the mesh it
// returns against invariants rebuilt here from the Mesh arrays alone, so that a bug in the
// library's own checkers cannot hide a bug in the stages. An Error is an accepted outcome for any
// domain; an invalid mesh traps like a crash.
//
// The coordinates come mostly from a small integer grid, because collinear and cocircular points,
// vertices on edges and touching edges are where the exact predicates and the recovery matter,
// and a grid makes them likely. Some are nudged by a few ulps off the grid (near-degenerate
// configurations), a few are arbitrary doubles. Their magnitudes stay within 2^-60..2^60 (times
// a common scale): predicates.hpp documents wrong signs only for magnitude ratios beyond 2^425,
// and those would be findings about the input range rather than bugs.
#include <fuzzer/FuzzedDataProvider.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>
#include <variant>
#include <vector>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/mesh.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/predicates.hpp"
#include "planemesh/repair.hpp"

namespace {

using planemesh::Domain;
using planemesh::FilledSide;
using planemesh::kInvalid;
using planemesh::Mesh;
using planemesh::MeshResult;
using planemesh::Point;
using planemesh::TriangleId;
using planemesh::VertexId;

constexpr std::size_t kMaxVertices = 12;
constexpr std::size_t kMaxExtraEdges = 6;
constexpr std::size_t kMaxRegions = 3;
// Keeps every input in the milliseconds: discretize refuses more nodes before allocating them,
// and the refinement stops at its limit (a sliver of a domain can ask for any number).
constexpr std::size_t kMaxNodes = 400;
constexpr std::size_t kMaxInnerNodes = 1000;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "invalid mesh: %s\n", what);
  __builtin_trap();
}

void require(bool condition, const char* what) {
  if (!condition) fail(what);
}

double arbitrary_double(FuzzedDataProvider& in) {
  const int exponent = in.ConsumeIntegralInRange(-60, 60);
  const double mantissa = in.ConsumeFloatingPointInRange(1.0, 2.0);
  return (in.ConsumeBool() ? -1.0 : 1.0) * std::ldexp(mantissa, exponent);
}

double coordinate(FuzzedDataProvider& in, double scale, double offset) {
  const int mode = in.ConsumeIntegralInRange(0, 15);
  const double grid = offset + scale * in.ConsumeIntegralInRange(-4, 4);
  if (mode < 11) return grid;
  if (mode < 14) {
    const int ulps = in.ConsumeIntegralInRange(-3, 3);
    // Ulps of zero are subnormal: far outside the predicates' range next to the grid's values.
    if (grid == 0.0) return ulps * std::ldexp(scale, -52);
    double nudged = grid;
    for (int i = 0; i < std::abs(ulps); ++i) {
      nudged = std::nextafter(nudged, ulps > 0 ? std::numeric_limits<double>::infinity()
                                               : -std::numeric_limits<double>::infinity());
    }
    return nudged;
  }
  if (mode == 14) return arbitrary_double(in);
  // validate() must refuse these; no stage may see them.
  constexpr std::array kNonFinite{std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity()};
  return kNonFinite[in.ConsumeIntegralInRange<std::size_t>(0, kNonFinite.size() - 1)];
}

planemesh::EdgeShape shape(FuzzedDataProvider& in) {
  const int mode = in.ConsumeIntegralInRange(0, 7);
  if (mode < 6) return planemesh::StraightShape{};
  constexpr std::array kBulges{0.25, 0.5, 1.0, 1.5, -0.25, -0.5, -1.0, -3.0};
  if (mode == 6) {
    return planemesh::CircularArcShape{
        kBulges[in.ConsumeIntegralInRange<std::size_t>(0, kBulges.size() - 1)]};
  }
  return planemesh::CircularArcShape{in.ConsumeFloatingPointInRange(-4.0, 4.0)};
}

FilledSide filled_side(FuzzedDataProvider& in) {
  constexpr std::array kSides{FilledSide::kLeft, FilledSide::kBoth, FilledSide::kUnspecified};
  return kSides[in.ConsumeIntegralInRange<std::size_t>(0, kSides.size() - 1)];
}

void add_edge(Domain& domain, FuzzedDataProvider& in, VertexId a, VertexId b, FilledSide side) {
  const planemesh::EdgeId e = domain.add_edge(a, b, shape(in), side);
  if (in.ConsumeIntegralInRange(0, 3) == 0)
    domain.edges[e].marker = in.ConsumeIntegralInRange(-2, 5);
}

Domain decode_domain(FuzzedDataProvider& in) {
  Domain domain;
  const double scale = std::ldexp(1.0, in.ConsumeIntegralInRange(-20, 20));
  constexpr std::array kOffsets{0.0, 0.0, 0.0, 1e3, -7.5, 1e6};
  const double offset = kOffsets[in.ConsumeIntegralInRange<std::size_t>(0, kOffsets.size() - 1)];

  const std::size_t vertex_count = in.ConsumeIntegralInRange<std::size_t>(3, kMaxVertices);
  for (std::size_t i = 0; i < vertex_count; ++i) {
    const double x = coordinate(in, scale, offset);
    const double y = coordinate(in, scale, offset);
    constexpr std::array kWeights{1.0, 1.0, 1.0, 1.0, 0.25, 0.5, 2.0, 4.0};
    domain.add_vertex({x, y}, kWeights[in.ConsumeIntegralInRange<std::size_t>(0, 7)]);
  }

  // Most edges form a closed loop through the first vertices, so that a fair share of the
  // domains is valid and reaches the meshing stages; the extra edges then cut, cross or dangle.
  const std::size_t loop_size = in.ConsumeIntegralInRange<std::size_t>(0, vertex_count);
  if (loop_size >= 2) {
    const FilledSide loop_side = filled_side(in);
    const bool reversed = in.ConsumeBool();
    for (std::size_t i = 0; i < loop_size; ++i) {
      auto a = static_cast<VertexId>(i);
      auto b = static_cast<VertexId>((i + 1) % loop_size);
      if (reversed) std::swap(a, b);
      const FilledSide side = in.ConsumeIntegralInRange(0, 7) == 0 ? filled_side(in) : loop_side;
      add_edge(domain, in, a, b, side);
    }
  }
  const std::size_t extra_edges = in.ConsumeIntegralInRange<std::size_t>(0, kMaxExtraEdges);
  for (std::size_t i = 0; i < extra_edges; ++i) {
    const auto a = in.ConsumeIntegralInRange<VertexId>(0, static_cast<VertexId>(vertex_count - 1));
    const auto b = in.ConsumeIntegralInRange<VertexId>(0, static_cast<VertexId>(vertex_count - 1));
    add_edge(domain, in, a, b, filled_side(in));
  }

  const std::size_t region_count = in.ConsumeIntegralInRange<std::size_t>(0, kMaxRegions);
  for (std::size_t i = 0; i < region_count; ++i) {
    planemesh::Region region;
    // Half a grid step off the grid: inside a face rather than on an edge, most of the time.
    region.seed = {coordinate(in, scale, offset) + 0.5 * scale,
                   coordinate(in, scale, offset) + 0.5 * scale};
    region.hole = in.ConsumeBool();
    if (in.ConsumeBool()) region.attribute = in.ConsumeIntegralInRange(-3, 3);
    if (in.ConsumeIntegralInRange(0, 3) == 0) region.max_area = scale * scale;
    domain.regions.push_back(region);
  }
  return domain;
}

planemesh::MeshOptions decode_options(FuzzedDataProvider& in, const Domain& domain) {
  planemesh::MeshOptions options;
  options.discretize.max_nodes = kMaxNodes;
  options.refine.max_inner_nodes = kMaxInnerNodes;
  switch (in.ConsumeIntegralInRange(0, 2)) {
    case 0:
      options.discretize.boundary_nodes = in.ConsumeIntegralInRange<std::size_t>(0, 40);
      break;
    case 1: {
      double extent = 0.0;
      for (const planemesh::DomainVertex& v : domain.vertices) {
        if (std::isfinite(v.position.x) && std::isfinite(v.position.y)) {
          extent = std::max({extent, std::abs(v.position.x), std::abs(v.position.y)});
        }
      }
      if (extent > 0.0) options.discretize.size = extent / in.ConsumeIntegralInRange(1, 16);
      break;
    }
    default:
      break;
  }
  constexpr std::array kTurns{15.0, 15.0, 0.0, 5.0, 45.0, 90.0, 180.0};
  options.discretize.max_turn_degrees =
      kTurns[in.ConsumeIntegralInRange<std::size_t>(0, kTurns.size() - 1)];

  planemesh::DelaunayOptions& delaunay = options.boundary.delaunay;
  delaunay.retriangulation = in.ConsumeBool() ? planemesh::Retriangulation::kEmptyCircumcircle
                                              : planemesh::Retriangulation::kInnerAngles;
  constexpr std::array kOrders{planemesh::InsertionOrder::kHilbert,
                               planemesh::InsertionOrder::kRandom,
                               planemesh::InsertionOrder::kBrio};
  delaunay.order = kOrders[in.ConsumeIntegralInRange<std::size_t>(0, kOrders.size() - 1)];
  constexpr std::array kLocations{planemesh::PointLocation::kAutomatic,
                                  planemesh::PointLocation::kLastTriangle,
                                  planemesh::PointLocation::kQuadtree};
  delaunay.location = kLocations[in.ConsumeIntegralInRange<std::size_t>(0, kLocations.size() - 1)];
  delaunay.seed = in.ConsumeIntegral<std::uint8_t>();
  options.boundary.recovery.method =
      in.ConsumeBool() ? planemesh::RecoveryMethod::kSplit : planemesh::RecoveryMethod::kSwap;
  return options;
}

using Edge = std::pair<VertexId, VertexId>;

Edge undirected(VertexId a, VertexId b) {
  return a < b ? Edge{a, b} : Edge{b, a};
}

// Edge k of a triangle is opposite corner k and runs from corner k + 1 to corner k + 2.
Edge directed_edge(const std::array<VertexId, 3>& t, int k) {
  return {t[static_cast<std::size_t>((k + 1) % 3)], t[static_cast<std::size_t>((k + 2) % 3)]};
}

struct EdgeUse {
  std::vector<std::pair<TriangleId, int>> sides;  // (triangle, local edge)
  bool segment = false;
};

double doubled_area(const Mesh& mesh, const std::array<VertexId, 3>& t) {
  const Point& a = mesh.points[t[0]];
  const Point& b = mesh.points[t[1]];
  const Point& c = mesh.points[t[2]];
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool straight_face(const Domain& domain, const planemesh::Face& face) {
  for (const planemesh::Loop& loop : face.loops) {
    for (const planemesh::LoopEdge& e : loop) {
      if (e.edge >= domain.edges.size() ||
          !std::holds_alternative<planemesh::StraightShape>(domain.edges[e.edge].shape)) {
        return false;
      }
    }
  }
  return true;
}

// `domain` is the input of generate(); the faces belong to its repaired form.
void check_mesh(const Domain& domain, const MeshResult& result) {
  const Mesh& mesh = result.mesh;
  const std::size_t n = mesh.points.size();
  const std::size_t triangle_count = mesh.triangles.size();
  require(mesh.neighbors.size() == triangle_count, "one neighbour triple per triangle");
  require(mesh.triangle_regions.size() == triangle_count, "one region per triangle");
  for (const Point& p : mesh.points) {
    require(std::isfinite(p.x) && std::isfinite(p.y), "finite coordinates");
  }

  std::map<Edge, EdgeUse> edges;
  for (TriangleId t = 0; t < triangle_count; ++t) {
    const std::array<VertexId, 3>& v = mesh.triangles[t];
    for (const VertexId id : v) require(id < n, "triangle corner in range");
    require(v[0] != v[1] && v[1] != v[2] && v[0] != v[2], "three distinct corners");
    require(planemesh::orient2d(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]]) ==
                planemesh::Sign::kPositive,
            "triangle strictly counter-clockwise");
    for (int k = 0; k < 3; ++k) {
      const Edge e = directed_edge(v, k);
      edges[undirected(e.first, e.second)].sides.emplace_back(t, k);
    }
  }

  for (const planemesh::MeshSegment& s : mesh.segments) {
    require(s.a < n && s.b < n && s.a != s.b, "segment endpoints in range and distinct");
    const auto found = edges.find(undirected(s.a, s.b));
    require(found != edges.end(), "every segment is an edge of the mesh");
    found->second.segment = true;
  }

  for (const auto& [edge, use] : edges) {
    require(use.sides.size() <= 2, "no edge in more than two triangles");
    const auto [t, k] = use.sides[0];
    const TriangleId across = mesh.neighbors[t][static_cast<std::size_t>(k)];
    if (use.sides.size() == 1) {
      require(across == kInvalid, "a boundary edge has no neighbour");
      require(use.segment, "the mesh boundary runs along segments");
      continue;
    }
    const auto [u, j] = use.sides[1];
    require(
        directed_edge(mesh.triangles[t], k) == std::pair(directed_edge(mesh.triangles[u], j).second,
                                                         directed_edge(mesh.triangles[u], j).first),
        "two triangles run along a shared edge in opposite directions");
    require(across == u && mesh.neighbors[u][static_cast<std::size_t>(j)] == t,
            "neighbours across a shared edge are symmetric");
    require(use.segment || mesh.triangle_regions[t] == mesh.triangle_regions[u],
            "sub-domains meet only along segments");
  }

  // The triangles of a sub-domain cover it: per filled face with straight edges, their area is
  // the face's. Curved faces are skipped (the mesh is a polygon inscribed in the curves). Nodes
  // placed on an edge are rounded to doubles, up to an ulp of the coordinates off the line, which
  // changes the area by up to that much times the boundary's length.
  const std::vector<planemesh::Face>& faces = result.faces.faces;
  std::vector<double> face_area(faces.size(), 0.0);
  for (TriangleId t = 0; t < triangle_count; ++t) {
    const int region = mesh.triangle_regions[t];
    require(region >= 0 && static_cast<std::size_t>(region) < faces.size(), "region is a face id");
    require(faces[static_cast<std::size_t>(region)].filled, "triangles only in filled faces");
    face_area[static_cast<std::size_t>(region)] += 0.5 * doubled_area(mesh, mesh.triangles[t]);
  }
  if (mesh.points.empty()) return;
  Point low = mesh.points[0];
  Point high = low;
  for (const Point& p : mesh.points) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y)};
  }
  const double extent = std::max(high.x - low.x, high.y - low.y);
  const double magnitude =
      std::max({std::abs(low.x), std::abs(low.y), std::abs(high.x), std::abs(high.y)});
  double boundary_length = 0.0;
  for (const planemesh::MeshSegment& s : mesh.segments) {
    boundary_length += std::hypot(mesh.points[s.b].x - mesh.points[s.a].x,
                                  mesh.points[s.b].y - mesh.points[s.a].y);
  }
  const double tolerance = 1e-9 * extent * extent + 4.0 * std::numeric_limits<double>::epsilon() *
                                                        magnitude * boundary_length;
  const Domain repaired = planemesh::repair_domain(domain).domain;
  for (const planemesh::Face& face : faces) {
    if (!face.bounded || !face.filled || !straight_face(repaired, face)) continue;
    require(std::abs(face_area[face.id] - face.area) <= tolerance,
            "the triangles of a filled face cover it");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const Domain domain = decode_domain(in);
  const planemesh::MeshOptions options = decode_options(in, domain);
  try {
    check_mesh(domain, planemesh::generate(domain, options));
  } catch (const planemesh::Error& error) {
    // kInternal is a failed invariant, a bug whatever the input: it escapes like a crash.
    if (error.code() == planemesh::ErrorCode::kInternal) throw;
    // Refusing a domain or reaching the node limit is an answer, not a bug.
  }
  return 0;
}
