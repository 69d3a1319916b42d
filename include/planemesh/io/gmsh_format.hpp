// Gmsh's MSH mesh format, versions 4.1 and 2.2, ASCII and binary: a writer and a reader.
//
// What a mesh becomes in a file:
//
//   nodes        every vertex, node tag = vertex id + 1, z = 0. In 4.1 each node is classified
//                on the curve of the first segment through it, else on the surface of the first
//                triangle at it, else on the first surface.
//   triangles    elements of type 2, element tags 1 .. T in the mesh's order. A second-order
//                mesh (mesh.hpp) writes type 9 in Gmsh's node order: the corners, then the
//                nodes on edges (0, 1), (1, 2), (2, 0).
//   segments     the mesh's segments (boundary and inner constraint edges) as line elements of
//                type 1 from a to b, element tags T + 1 .. T + S in the mesh's order; type 8
//                (a, b, then the mid-side node) in a second-order mesh.
//   sub-domains  one surface entity and one physical surface per distinct region id (a mesh
//                without regions is region 0), named "region_<id>".
//   markers      one curve entity and one physical curve per distinct segment marker, named
//                "marker_<marker>".
//
// Physical tags must be positive: they are the ids themselves when all ids of a kind are
// positive (sub-domain ids of generated meshes start at 1), and otherwise the ids shifted so that
// the smallest becomes 1; the names always carry the ids. The 4.1 $Entities section lists the
// curves and surfaces with their bounding boxes and physical tags and without boundary
// topology (Gmsh treats them as discrete entities). Point markers, point attributes and
// neighbours are not written. Coordinates are written in the shortest form that reads back to the
// same double, or as raw doubles in binary files, so a write/read round trip keeps every bit of
// them, and the triangles, regions and segments come back equal.
//
// The reader takes files of any writer: ASCII or binary (either byte order) 4.1 files, and 2.x
// files (2.0, 2.1, 2.2). Nodes must lie in the plane z = 0. Triangles (type 2) become triangles,
// lines (type 1) segments, points (type 15) are skipped; every other element type is refused.
// 6-node triangles (type 9) make a second-order mesh, whose lines must then be 3-node lines
// (type 8); a file that mixes 3-node and 6-node triangles is refused.
// Vertices are the nodes in increasing tag order, triangles and segments follow increasing
// element tags. A triangle's region is its physical surface: the id in its name when that reads
// "region_<id>", otherwise the physical tag; a triangle in no physical surface takes its surface
// entity's tag (as the .geo reader does for surfaces in no physical group). Segment markers
// come from physical curves the same way ("marker_<marker>", the tag, else the curve's tag). An
// entity in several physical groups counts by the first. Clockwise triangles (Gmsh orients them
// by their surface, which may face down) are turned counter-clockwise. Neighbours are computed;
// an edge in more than two triangles is an Error(kInvalidInput). Partitioned meshes are refused;
// other sections ($Comments, $NodeData, $Periodic, ...) are skipped.
//
// Failures are Error(kParse) whose message names the file and the place: "FILE:LINE:COLUMN: "
// in text, "FILE: byte offset N: " inside binary data; a file that cannot be opened is an
// Error(kParse) too. Files that cannot be written raise Error(kIo).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "planemesh/mesh.hpp"

namespace planemesh::io {

enum class GmshVersion { k41, k22 };

struct GmshOptions {
  GmshVersion version = GmshVersion::k41;
  bool binary = false;
};

// Parses the bytes of a .msh file; `source_name` prefixes messages.
Mesh parse_gmsh(std::string_view bytes, std::string_view source_name);

// Reads a .msh file.
Mesh read_gmsh(const std::filesystem::path& path);

// The bytes of a .msh file for `mesh`. A mesh that does not fit its own invariants (sizes of the
// arrays, references out of range, non-finite coordinates), or whose items do not fit the
// format's 32-bit tags, is an Error(kInvalidInput).
std::string format_gmsh(const Mesh& mesh, const GmshOptions& options = {});

// Writes format_gmsh(mesh, options) to `path` atomically. Throws Error(kIo) on failure.
void write_gmsh(const std::filesystem::path& path, const Mesh& mesh,
                const GmshOptions& options = {});

}  // namespace planemesh::io
