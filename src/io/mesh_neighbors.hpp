// Neighbours of a triangle list, for the readers of whole meshes (Triangle's .ele, Gmsh's .msh).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "planemesh/ids.hpp"

namespace planemesh::io::detail {

// How messages name the items: the file, and vertices and triangles by the numbers the file
// gives them (a 1-based position, a Gmsh tag, ...).
struct MeshItemNames {
  std::string source;
  std::function<std::string(VertexId)> vertex;
  std::function<std::string(TriangleId)> triangle;
};

// Neighbour k of each triangle, across the edge opposite its corner k; kInvalid on the
// boundary. Throws Error(kInvalidInput) naming the edge and the triangles when an edge is shared
// by more than two triangles, or by two that run along it in the same direction.
std::vector<std::array<TriangleId, 3>> compute_neighbors(
    const std::vector<std::array<VertexId, 3>>& triangles, std::size_t vertex_count,
    const MeshItemNames& names);

}  // namespace planemesh::io::detail
