// The output mesh: plain arrays that a solver, a writer or a binding reads directly.
// Triangles are counter-clockwise; neighbour k of a triangle lies across the edge opposite its
// vertex k (the same convention as the working Triangulation, see triangulation.hpp).
//
// 6-node (second-order) triangles, made by make_quadratic (curvilinear.hpp), keep their three
// corners in `triangles` and add `midside_nodes`: mid-side node k lies on edge k, the edge
// opposite corner k (from corner k + 1 to corner k + 2), like neighbour k and like the 4th to
// 6th nodes of Triangle's -o2 .ele files. Mid-side nodes are ordinary points, numbered among
// the corners: each right after the higher-numbered corner of its edge, the corners keeping
// their order, so that a renumbered mesh keeps its band for 6-node elements too. Each segment
// then carries the mid-side node of its edge. Writers reorder the nodes into each format's own
// convention. A second-order mesh is final: renumber() and the other stages work on 3-node
// meshes only, and apply_renumbering() moves its nodes, mid-side ones included.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "planemesh/geometry.hpp"
#include "planemesh/ids.hpp"

namespace planemesh {

struct MeshSegment {
  VertexId a = kInvalid;
  VertexId b = kInvalid;
  int marker = 0;  // boundary marker (Triangle .poly segment marker, Gmsh physical curve)
  // Where the segment lies on the domain it was generated from: the piece of domain edge `edge`
  // (an EdgeId of domain.hpp, of the domain after repair_domain) from curve parameter s_a at a to
  // s_b at b. kInvalid when unknown, as in a mesh read from a file: it then counts as straight.
  std::uint32_t edge = kInvalid;
  double s_a = 0.0;
  double s_b = 1.0;
  VertexId midside = kInvalid;  // of a second-order mesh; kInvalid otherwise
};

struct Mesh {
  std::vector<Point> points;
  // Per-vertex data carried from the input: `attribute_count` values per vertex (row-major) and
  // one boundary marker per vertex (empty when the input had none).
  int attribute_count = 0;
  std::vector<double> point_attributes;
  std::vector<int> point_markers;

  std::vector<std::array<VertexId, 3>> triangles;
  std::vector<std::array<TriangleId, 3>> neighbors;
  std::vector<int> triangle_regions;  // sub-domain id of each triangle (0 when there is none)
  // Per sub-domain id: the regional attribute (Triangle's .poly), written as the triangle
  // attribute of .ele files. Empty: the sub-domain id itself is written.
  std::vector<double> region_attributes;

  std::vector<MeshSegment> segments;  // constrained edges of the mesh, with their markers

  // Per triangle of a second-order mesh, the mid-side node of each edge (see above); empty for
  // 3-node triangles.
  std::vector<std::array<VertexId, 3>> midside_nodes;

  [[nodiscard]] std::size_t vertex_count() const { return points.size(); }
  [[nodiscard]] std::size_t triangle_count() const { return triangles.size(); }
  [[nodiscard]] int order() const { return midside_nodes.empty() ? 1 : 2; }
};

}  // namespace planemesh
