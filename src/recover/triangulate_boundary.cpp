// Delaunay triangulation of the boundary nodes inside the enclosing rectangle, then recovery of
// every boundary segment, as two steps that generate() reports apart. Split nodes are placed on the
// domain edge's curve at the mean parameter of the segment's ends.
#include <chrono>
#include <sstream>

#include "delaunay/enclosing_rectangle.hpp"
#include "delaunay/insert_vertices.hpp"
#include "planemesh/discretize.hpp"
#include "planemesh/recover.hpp"
#include "recover/recover_segments.hpp"

namespace planemesh {

BoundaryTriangulation triangulate_boundary_nodes(const Discretization& boundary,
                                                 const DelaunayOptions& options) {
  BoundaryTriangulation result;
  Triangulation& mesh = result.mesh;
  if (boundary.nodes.size() < 3) {
    throw Error(ErrorCode::kDegenerate, "the domain has fewer than three boundary nodes");
  }
  std::vector<Point> positions;
  positions.reserve(boundary.nodes.size());
  for (const BoundaryNode& node : boundary.nodes) positions.push_back(node.position);
  const BoundingBox box = bounding_box_of_finite(positions);

  const auto start = std::chrono::steady_clock::now();
  mesh.reserve(positions.size() + 4, 2 * positions.size() + 8);
  for (const BoundaryNode& node : boundary.nodes) {
    const auto flags = static_cast<std::uint8_t>(node.domain_vertex != kInvalid ? kVertexFixed : 0);
    mesh.add_vertex(node.position, node.weight, flags);
  }
  result.first_corner = add_enclosing_rectangle(mesh, box);
  const std::vector<VertexId> order = insertion_order(positions, options.order, options.seed);
  insert_vertices(mesh, order, result.first_corner, options, result.delaunay, result.merged);
  result.delaunay.insert_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const DuplicatePoint& d : result.merged) {
    std::ostringstream text;
    text.precision(17);
    text << "boundary node " << d.vertex << " at (" << positions[d.vertex].x << ", "
         << positions[d.vertex].y << ") coincides with node " << d.kept << ": merged";
    result.diagnostics.push_back({Diagnostic::Level::kWarning, text.str()});
  }

  // Segments between merged nodes refer to the node that was kept.
  std::vector<VertexId> kept(boundary.nodes.size());
  for (std::size_t v = 0; v < kept.size(); ++v) kept[v] = static_cast<VertexId>(v);
  for (const DuplicatePoint& d : result.merged) kept[d.vertex] = d.kept;
  result.segments.reserve(boundary.segments.size());
  for (const BoundarySegment& s : boundary.segments) {
    const VertexId a = kept[s.first];
    const VertexId b = kept[s.second];
    if (a == b) continue;
    result.segments.push_back({a, b, s.edge, s.s_first, s.s_second});
  }
  return result;
}

void recover_boundary(BoundaryTriangulation& result, const Domain& domain,
                      const RecoveryOptions& options, StageMonitor* monitor) {
  std::vector<Curve> curves;
  curves.reserve(domain.edges.size());
  for (EdgeId e = 0; e < domain.edges.size(); ++e) curves.push_back(domain.curve(e));
  auto curve_point = [&](const ConstraintSegment& s, double t) { return curves[s.edge].point(t); };
  result.recovery = recover_segments(result.mesh, result.segments, curve_point, options, monitor);
}

BoundaryTriangulation triangulate_boundary(const Domain& domain, const Discretization& boundary,
                                           const BoundaryOptions& options) {
  BoundaryTriangulation result = triangulate_boundary_nodes(boundary, options.delaunay);
  recover_boundary(result, domain, options.recovery);
  return result;
}

}  // namespace planemesh
