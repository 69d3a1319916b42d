// Triangle's file formats (.node, .poly, .ele, .edge, .neigh) and plain "x y" point lists.
//
// The readers follow Triangle's definitions: '#' starts a comment that runs to the end of the
// line, blank lines may appear anywhere, the items of each section are numbered consecutively
// from 0 or 1 (the first item says which), and vertex references in .poly, .ele and .edge files
// use the numbering of the vertex list. Omitted trailing header fields take Triangle's
// defaults (dimension 2, no attributes, no markers, 3 nodes per triangle). Every other record
// must hold exactly the fields its header announces (only a region line may leave out its
// max-area column): a missing or an extra field is an error.
//
// Readers are strict and never trust the input: every failure is an Error(ErrorCode::kParse)
// whose message starts with "FILE:LINE:COLUMN: " and says what was expected and what was found
// (truncated file, wrong counts, vertex references out of range, duplicate or missing item
// numbers, non-numeric fields, NaN or infinite numbers, dimension other than 2, a count that the
// rest of the file could not possibly hold, which is refused before any allocation); so is a
// file that cannot be opened. Files that cannot be written raise Error(ErrorCode::kIo).
//
// Writers produce files in the same formats, numbers in the shortest form that reads back to the
// same double (so a write/read round trip keeps every bit), and replace the target only once the
// whole file is written: a failed write leaves no partial file behind.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "planemesh/geometry.hpp"
#include "planemesh/ids.hpp"
#include "planemesh/mesh.hpp"

namespace planemesh::io {

// A Triangle .node file, or a plain point list.
struct NodeFile {
  std::vector<Point> points;
  int attribute_count = 0;
  std::vector<double> attributes;  // row-major: attribute_count values per point
  bool has_markers = false;
  std::vector<int> markers;  // one boundary marker per point when has_markers
  int first_index = 1;       // 0 or 1: how the file numbers its vertices (kept for output)
};

// Parses the text of a .node file: "<#vertices> <dimension=2> <#attributes> <#markers (0 or 1)>",
// then "<vertex #> <x> <y> [attributes] [marker]" per vertex. `source_name` prefixes messages.
NodeFile parse_node(std::string_view text, std::string_view source_name);

// Parses a plain point list: one "x y" per line; '#' comments and blank lines are allowed.
// The points are numbered from 1 in messages and in `first_index`.
NodeFile parse_point_list(std::string_view text, std::string_view source_name);

// Reads a .node file.
NodeFile read_node(const std::filesystem::path& path);

// Reads points by extension: ".node" as a .node file, ".poly" as the vertices of a .poly file
// (see read_poly), anything else as a plain point list.
NodeFile read_points(const std::filesystem::path& path);

// A Triangle .poly file: a planar straight-line graph with holes and regions.
struct PolyFile {
  // The vertices. When the .poly lists 0 vertices they live in a separate .node file:
  // parse_poly leaves this empty and sets vertices_in_node_file; read_poly fills it.
  NodeFile nodes;
  bool vertices_in_node_file = false;

  struct Segment {
    VertexId a;  // 0-based vertex indices: the file's numbers minus the vertices' first_index
    VertexId b;
    int marker;  // 0 when the file has no segment markers
  };
  std::vector<Segment> segments;
  bool has_segment_markers = false;

  std::vector<Point> holes;

  struct Region {
    Point point;
    double attribute;
    // The region's area bound, or -1 when it has none: the column is optional, and Triangle's
    // convention that a negative bound means "none" extends to zero, a bound no triangle meets.
    double max_area;
    bool has_max_area;  // max_area > 0
  };
  std::vector<Region> regions;

  // The 1-based line of each vertex (empty when they are in a separate .node file), segment,
  // hole and region, for messages about them after parsing.
  struct Lines {
    std::vector<std::size_t> vertices;
    std::vector<std::size_t> segments;
    std::vector<std::size_t> holes;
    std::vector<std::size_t> regions;
  };
  Lines lines;
};

// Parses the text of a .poly file: the vertex section (as in a .node file), then
// "<#segments> <#markers (0 or 1)>" and "<segment #> <endpoint> <endpoint> [marker]" lines,
// then "<#holes>" and "<hole #> <x> <y>" lines, then optionally "<#regions>" and
// "<region #> <x> <y> <attribute> [max area]" lines.
// When the file lists 0 vertices, segment endpoints refer to `separate_nodes` (the .node file
// that holds them); without it such a file may have no segments.
PolyFile parse_poly(std::string_view text, std::string_view source_name,
                    const NodeFile* separate_nodes = nullptr);

// Reads a .poly file; when it lists 0 vertices, also the .node file of the same name
// ("a.poly" -> "a.node"), which then provides `nodes`.
PolyFile read_poly(const std::filesystem::path& path);

// A Triangle .ele file.
struct EleFile {
  std::vector<std::array<VertexId, 3>> triangles;  // 0-based corners, counter-clockwise
  int nodes_per_triangle = 3;                      // 3, or 6 for quadratic elements
  // For 6-node triangles: entry k is the node on the edge opposite corner k (Triangle's order
  // of the 4th to 6th nodes). Empty for 3-node triangles.
  std::vector<std::array<VertexId, 3>> midpoints;
  int attribute_count = 0;
  std::vector<double> attributes;  // row-major: attribute_count values per triangle
  int first_index = 1;             // 0 or 1: how the file numbers its triangles
};

// Parses the text of a .ele file: "<#triangles> <nodes per triangle (3 or 6)> <#attributes>",
// then "<triangle #> <node> <node> <node> [3 more nodes] [attributes]" per triangle. Node
// numbers refer to a vertex list of `vertex_count` vertices numbered from `vertex_first_index`
// (the .node file's); a reference out of range, or a triangle repeating a corner, is an error.
EleFile parse_ele(std::string_view text, std::string_view source_name, std::size_t vertex_count,
                  int vertex_first_index);

// Reads a .ele file; the vertex list is described as for parse_ele.
EleFile read_ele(const std::filesystem::path& path, std::size_t vertex_count,
                 int vertex_first_index);

// A Triangle .edge file.
struct EdgeFile {
  std::vector<std::array<VertexId, 2>> edges;  // 0-based endpoints
  bool has_markers = false;
  std::vector<int> markers;  // one boundary marker per edge when has_markers
  int first_index = 1;       // 0 or 1: how the file numbers its edges
};

// Parses the text of a .edge file: "<#edges> <#markers (0 or 1)>", then
// "<edge #> <endpoint> <endpoint> [marker]" per edge; endpoints as in parse_ele. Voronoi rays
// (second endpoint -1) are refused: they are not edges of a mesh.
EdgeFile parse_edge(std::string_view text, std::string_view source_name, std::size_t vertex_count,
                    int vertex_first_index);

// Reads a mesh written as Triangle files. `path` is "NAME.node", "NAME.ele", another file of
// the set, or NAME itself (e.g. "box.1" as Triangle names its output): NAME.node and NAME.ele
// must exist. The mesh's segments come from NAME.poly when it describes this mesh (it lists 0
// vertices, or exactly the vertices of NAME.node; a .poly with other vertices is an input
// domain and is not used), otherwise from the edges of NAME.edge with a nonzero marker, and are
// empty when neither exists. The first attribute of the .ele file becomes the triangle regions
// when every value of it is an integer (the Mesh has no place for real-valued triangle
// attributes). Clockwise triangles (exact orientation test) are turned counter-clockwise, as
// the .msh reader does. Neighbours are computed; an edge shared by more than two triangles, or by
// two triangles that run along it in the same direction, is an Error(kInvalidInput). 6-node
// triangles, whose six nodes must be distinct, make a second-order mesh (mesh.hpp) when every
// segment is an edge of them, and otherwise their midpoint nodes stay vertices of the mesh in no
// triangle.
Mesh read_triangle_mesh(const std::filesystem::path& path);

// The text of Triangle files for `mesh`, items numbered from `first_index` (0 or 1). A mesh
// that does not fit its own invariants (sizes of the per-vertex and per-triangle arrays,
// references out of range, non-finite numbers) is an Error(kInvalidInput).
//
// .node: every vertex with its attributes and, when the mesh has point markers, its marker.
std::string format_node(const Mesh& mesh, int first_index = 1);
// .ele: 3-node triangles, or 6-node ones for a second-order mesh (corners, then the mid-side
// nodes opposite corners 1, 2, 3, as Triangle's -o2 writes them); the region id as the one
// triangle attribute when the mesh has regions.
std::string format_ele(const Mesh& mesh, int first_index = 1);
// .poly: the vertices (as in format_node), the segments with their markers, and, when every
// boundary edge of the mesh is a segment, a point inside each hole and one region line per part
// of the mesh that the segments bound (its point inside a triangle of the part, its attribute
// the one the .ele file gives those triangles, no area bound): Triangle, or planemesh, meshing
// the file covers the same domain with the same regions. A mesh with no triangles has none.
std::string format_poly(const Mesh& mesh, int first_index = 1);
// .edge: every edge of the mesh once, with a marker chosen as Triangle does: the marker of the
// segment on it when that is nonzero, otherwise 1 on the boundary and 0 inside.
std::string format_edge(const Mesh& mesh, int first_index = 1);
// .neigh: "<#triangles> 3", then the three neighbours of each triangle (neighbour k across the
// edge opposite corner k), -1 for none.
std::string format_neigh(const Mesh& mesh, int first_index = 1);

// Write the text of the format_* functions to `path`, atomically: the file appears complete or
// not at all. Throws Error(kIo) when it cannot be written.
void write_node(const std::filesystem::path& path, const Mesh& mesh, int first_index = 1);
void write_ele(const std::filesystem::path& path, const Mesh& mesh, int first_index = 1);
void write_poly(const std::filesystem::path& path, const Mesh& mesh, int first_index = 1);
void write_edge(const std::filesystem::path& path, const Mesh& mesh, int first_index = 1);
void write_neigh(const std::filesystem::path& path, const Mesh& mesh, int first_index = 1);

}  // namespace planemesh::io
