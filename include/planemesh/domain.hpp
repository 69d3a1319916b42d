// The domain to mesh: a planar graph of vertices and edges whose faces are the sub-domains.
//
// Vertices carry coordinates and a positive weight (a mesh density factor, 1 by default).
// Edges join two distinct vertices along a segment, circular arc, elliptic arc or B-spline
// fragment (curve.hpp) that runs from the edge's first vertex to its second. The faces of the
// graph -- the regions of the plane that the edges cut out, with the holes that nested parts of
// the graph make in them -- are the sub-domains. Which of them are meshed (filled) follows from
// the edges:
//
//   FilledSide::kLeft         the face on the left of the edge (seen from its first vertex
//                             towards its second) is filled, the face on its right is empty;
//                             a hole boundary therefore runs clockwise, an outer one
//                             counter-clockwise;
//   FilledSide::kBoth         bidirectional: both sides are filled -- an edge between two filled
//                             sub-domains, or a free edge inside one (both sides the same face);
//   FilledSide::kUnspecified  no say: the edge only constrains the mesh (a Triangle .poly
//                             segment). A face that no edge and no region speaks for is filled
//                             when bounded.
//
//          filled                          +-------<-------+
//     A ------------> B                   |  empty (hole) |   outer boundary counter-
//          empty                          +------->-------+   clockwise, holes clockwise
//
// Regions are seed points. A face that holds a seed takes its name, attribute and
// maximum triangle area; a seed with `hole` set makes its face empty. This is how a .poly file
// maps onto the model: segments become kUnspecified edges, each hole point a hole region, each
// regional attribute line a region {seed, attribute, max_area} (a negative or zero .poly area
// means no bound). The unbounded outer face is always empty. Isolated vertices inside a filled
// face are mesh nodes.
//
// Two edges may join the same two vertices when at least one of them is curved (a lens); the
// boundary discretisation must then place a node inside the curved one.
//
// The faces are computed by validate() (which also checks every rule the graph must obey, see
// ViolationKind) and by compute_subdivision(), which throws when the domain is invalid.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planemesh/curve.hpp"
#include "planemesh/geometry.hpp"
#include "planemesh/ids.hpp"

namespace planemesh {

using EdgeId = std::uint32_t;
using FaceId = std::uint32_t;

enum class FilledSide : std::uint8_t { kLeft, kBoth, kUnspecified };

struct DomainVertex {
  Point position{};
  double weight = 1.0;
  std::string name;  // optional; unique when present in the JSON format

  friend bool operator==(const DomainVertex&, const DomainVertex&) = default;
};

struct DomainEdge {
  VertexId first = kInvalid;
  VertexId second = kInvalid;
  EdgeShape shape = StraightShape{};
  FilledSide filled = FilledSide::kLeft;
  std::optional<int> marker;  // boundary id
  std::string name;

  friend bool operator==(const DomainEdge&, const DomainEdge&) = default;
};

struct Region {
  Point seed{};
  bool hole = false;
  std::string name;
  std::optional<double> attribute;  // Triangle's regional attributes are real numbers
  std::optional<double> max_area;   // > 0

  friend bool operator==(const Region&, const Region&) = default;
};

// Where a reader found each item: the 1-based line of the input file, 0 when unknown (items a
// program made, edges added by a repair or the convex hull, files without lines). Validation
// names these places in its messages ("box.poly:17: ..."). Empty vectors: nothing known.
struct SourcePositions {
  std::string file;  // as the reader was given it
  std::vector<std::size_t> vertex_lines;
  std::vector<std::size_t> edge_lines;
  std::vector<std::size_t> region_lines;

  [[nodiscard]] std::size_t vertex_line(VertexId v) const { return at(vertex_lines, v); }
  [[nodiscard]] std::size_t edge_line(EdgeId e) const { return at(edge_lines, e); }
  [[nodiscard]] std::size_t region_line(std::size_t r) const { return at(region_lines, r); }

  friend bool operator==(const SourcePositions&, const SourcePositions&) = default;

 private:
  static std::size_t at(const std::vector<std::size_t>& lines, std::size_t i) {
    return i < lines.size() ? lines[i] : 0;
  }
};

struct Domain {
  std::vector<DomainVertex> vertices;
  std::vector<DomainEdge> edges;
  std::vector<Region> regions;
  SourcePositions source;

  VertexId add_vertex(Point position, double weight = 1.0, std::string name = {});
  EdgeId add_edge(VertexId first, VertexId second, EdgeShape shape = StraightShape{},
                  FilledSide filled = FilledSide::kLeft);
  // The curve of an edge between its vertices. Throws Error(kInvalidInput) when the edge's
  // vertex ids are out of range or its shape is malformed.
  [[nodiscard]] Curve curve(EdgeId edge) const;

  // Where the items were read from is no part of the domain: a domain written and read back
  // equals the one written.
  friend bool operator==(const Domain& a, const Domain& b) {
    return a.vertices == b.vertices && a.edges == b.edges && a.regions == b.regions;
  }
};

// -- Faces ---------------------------------------------------------------------------------------

enum class Side : std::uint8_t { kLeft, kRight };

// One edge of a boundary loop. A loop runs with its face on its left: kLeft means the edge is
// traversed from its first vertex to its second (the face is on the edge's left), kRight the
// other way.
struct LoopEdge {
  EdgeId edge = 0;
  Side side = Side::kLeft;

  friend bool operator==(const LoopEdge&, const LoopEdge&) = default;
};

using Loop = std::vector<LoopEdge>;

inline constexpr FaceId kUnboundedFace = 0;

struct Face {
  FaceId id = 0;
  bool bounded = false;
  bool filled = false;
  // For a bounded face loops[0] is its outer boundary (counter-clockwise) and the others are the
  // outer boundaries of the parts of the graph nested inside it (clockwise). The unbounded face
  // has only the latter. A free edge inside the face appears in a loop on both sides.
  std::vector<Loop> loops;
  std::vector<VertexId> isolated_vertices;
  std::vector<std::size_t> seeds;     // indices into Domain::regions of the seeds inside
  std::optional<std::size_t> region;  // the non-hole seed that names the face, if any
  double area = 0.0;                  // enclosed area minus nested parts; infinite if unbounded
};

// The faces of a valid domain's graph. Face ids are stable: 0 is the unbounded face, the bounded
// faces follow in the order of the smallest edge on their boundary (the face on the left of an
// edge before the face on its right).
struct Subdivision {
  std::vector<Face> faces;                        // faces[id].id == id
  std::vector<std::array<FaceId, 2>> edge_faces;  // per edge: {face on its left, on its right}

  [[nodiscard]] FaceId face(EdgeId edge, Side side) const;
  [[nodiscard]] bool filled(EdgeId edge, Side side) const;
  // The filled faces: the sub-domains to mesh.
  [[nodiscard]] std::vector<FaceId> subdomains() const;
};

// -- Validation ----------------------------------------------------------------------------------

enum class ViolationKind : std::uint8_t {
  kNonFiniteCoordinate,        // a vertex or region seed with NaN or infinite coordinates
  kInvalidWeight,              // a vertex weight that is not a positive finite number
  kVertexOutOfRange,           // an edge names a vertex id that does not exist
  kSelfLoop,                   // an edge from a vertex to itself
  kCoincidentVertices,         // two vertices at the same coordinates
  kZeroLengthEdge,             // an edge between two distinct vertices at the same coordinates
  kDuplicateEdge,              // two straight edges join the same two vertices
  kMalformedCurve,             // bad curve numbers (check_curve)
  kCurveEndpointMismatch,      // an elliptic arc or spline that does not meet its vertices
  kEdgeCrossing,               // two edges cross or touch away from a common vertex
  kSelfIntersection,           // an edge crosses or touches itself
  kTangentEdges,               // two edges leave a common vertex in the same direction
  kVertexOnEdge,               // a vertex lies on an edge it does not belong to
  kInconsistentFace,           // a face is filled according to some edges/regions, empty by others
  kDanglingDirectedEdge,       // a directed edge with the same face on both sides (an open chain)
  kSeedOnBoundary,             // a region seed on an edge or vertex: it names no face
  kConflictingRegions,         // two region seeds in one face with different data
  kInvalidRegion,              // a region's maximum area is not a positive finite number
  kIsolatedVertexInEmptyFace,  // warning: the vertex is not meshed
};

// Machine-readable name: "edge-crossing", "vertex-on-edge", ...
[[nodiscard]] const char* to_string(ViolationKind kind);

enum class Severity : std::uint8_t { kError, kWarning };

struct Violation {
  ViolationKind kind{};
  Severity severity = Severity::kError;
  std::vector<EdgeId> edges;
  std::vector<VertexId> vertices;
  std::vector<std::size_t> regions;
  std::optional<FaceId> face;
  std::optional<Point> location;
  std::string message;  // "[kind] ..." naming the items, coordinates and a way out
};

struct DomainReport {
  std::vector<Violation> violations;
  // Present when the graph is sound enough to have faces: no errors among the structural and
  // geometric rules (everything up to kVertexOnEdge); the face rules are then checked too.
  std::optional<Subdivision> subdivision;

  [[nodiscard]] bool ok() const;  // no errors (warnings allowed)
  [[nodiscard]] std::size_t error_count() const;
};

// Checks every rule and reports all violations at once, errors first in the order of the rules,
// each naming its items. Straight edges are checked exactly. The checks of curves are
// conservative: they never miss a contact, and report as touching curves (or a curve and a
// vertex or seed) that come closer than 1e-10 of the domain's size, and as tangent curves that
// leave a vertex less than 1e-10 radians apart.
[[nodiscard]] DomainReport validate(const Domain& domain);

// Throws Error(ErrorCode::kInvalidDomain, summary, one detail per error) unless report.ok().
void throw_if_invalid(const DomainReport& report);

// The faces of a valid domain. Throws as throw_if_invalid when the domain is invalid.
[[nodiscard]] Subdivision compute_subdivision(const Domain& domain);

// Triangle's -c: the domain with the boundary of the convex hull of its vertices added, as
// straight kUnspecified edges through every vertex on it (where a straight edge already joins two
// consecutive hull vertices, none is added). Open linework then bounds a filled face: the hull's
// inside, less the faces that hole seeds or directed edges make empty. The hull is that of the
// vertices: a curved edge that bulges beyond it crosses an added edge, which validate() reports.
// A domain whose vertices all lie on one line is returned unchanged.
[[nodiscard]] Domain enclose_in_convex_hull(const Domain& domain);

}  // namespace planemesh
