// Domains from other programs' files: Triangle's .poly and .node, and a practical subset of
// Gmsh's .geo scripting language.
//
// Triangle (.poly / .node). Every vertex keeps the file's numbering, shifted to start at 0, as
// its domain vertex id, with weight 1. Segments become straight edges with FilledSide::
// kUnspecified (a .poly says nothing about which side is meshed: holes and Triangle's
// convex-hull rules do) carrying the segment marker when the file has markers. Hole points
// become hole regions, then each regional attribute line a region {seed, attribute, max_area}
// (a missing, zero or negative area means no bound). The domain has no place for vertex markers
// and vertex attributes: they are returned beside it.
//
// Gmsh (.geo). The reader runs the script -- constant expressions, variables and lists (a[] =
// {..}, a[i], a[{i:j}], a[] += .., #a[]), For loops, If/ElseIf/Else, Function/Call, the
// newp/newl/newc/newll/newcl/news/newreg counters, GetValue("..", default) and DefineConstant[
// a = value or a = {value, options..} ] (a constant already set keeps its value), Translate/
// Rotate/Dilate of points, curves and surfaces and of Duplicata copies of points and curves (a
// copied curve takes the tag newreg and copies of its points), Coherence (points within 1e-8 of
// the model's size merged into the smallest tag, then curves through the same points) -- and
// builds the domain from the entities it defines:
//
//   Point            a domain vertex when it ends a curve or is embedded in a surface
//                    (`Point{..} In Surface{..}`); points that only serve as arc centres, axis
//                    points or spline control points are not vertices. The weight is 1/lc (a
//                    smaller size means a denser mesh); a point without a positive lc gets the
//                    weight of the coarsest size any vertex gives, or 1 when none gives one.
//                    `Characteristic Length {..} = lc;` and `MeshSize {..} = lc;` set lc.
//   Line             a straight edge.
//   Circle           {start, centre, end}: the arc of less than a half turn from start to end
//                    (a half turn runs counter-clockwise), stored as its bulge. The end may be
//                    off the start's circle by up to 10% as in Gmsh; the arc then runs through
//                    both end points with the sweep seen from the centre (a warning says so
//                    beyond 1e-6).
//   Ellipse          {start, centre, axis point, end}: the ellipse centred at the centre with
//                    one axis through the axis point that passes through start and end, from
//                    start to end the short way round -- Gmsh's definition (Gmsh calls the third
//                    point a point on the major axis, but its semi-axis may be the shorter one).
//   BSpline          the clamped uniform B-spline of degree min(3, n - 1) with the n listed
//                    points as control points (what Gmsh 4 builds).
//   Spline           Gmsh's interpolating Catmull-Rom spline through the points (uniform
//   (CatmullRom)     parameter, end tangents from reflected end points), represented exactly as
//                    a cubic B-spline with triple interior knots.
//   Curve Loop       (or Line Loop) a closed chain of curves, -tag meaning the curve reversed; a
//                    loop given out of order is chained up with a warning.
//   Plane Surface    {outer loop, hole loops...}: each boundary curve becomes an edge directed
//                    so that the surface lies on its LEFT (FilledSide::kLeft), whichever way the
//                    loops run; a curve with surfaces on both sides (shared by two surfaces, or
//                    used both ways by one) is FilledSide::kBoth. Each surface gets a region
//                    seed strictly inside it.
//   Curve{..} In Surface{..}   an embedded curve: a kBoth edge inside the surface.
//   Physical Curve / Line     edge marker = the physical group's tag, edge name = its name; a
//                    curve in no physical group is marked with its own tag.
//   Physical Surface region attribute = the physical group's tag, name = its name; a surface in
//                    no physical group carries its own tag.
//   Physical Point   returned as vertex markers (0 for none).
//
// A curve that bounds no surface and is embedded in none is still an edge, with FilledSide::
// kUnspecified (it constrains the mesh without a say on filling; Gmsh would mesh it only as a
// line), and a warning lists such curves. Entity tags, vertex ids, edge ids and region order
// follow increasing tags. Coordinates must lie in the plane z = 0 once the script has run.
//
// Ignored with a warning, because they concern only Gmsh's own mesher or display: option
// assignments (Mesh.*, Geometry.*, General.*, Print.*, Solver.*, PostProcessing.*, View[..].*;
// a size factor would scale every lc alike, and weights are relative), mesh size fields
// (Field[..], Background Field, BoundaryLayer Field), Recombine, Color blocks, View "..." { }
// annotation blocks and Printf. SetFactory("Built-in") is accepted. Every other statement
// (Extrude, Transfinite, Include, Coherence Mesh, Duplicata of surfaces, lists written a(),
// string constants, OpenCASCADE shapes, ...) is refused with Error(kParse) naming
// FILE:LINE:COLUMN and the statement, as are syntax errors, unknown variables or entities,
// list indices out of range, and curves that cannot be built; a script that runs more than 50
// million statements stops with Error(kLimitReached). Whether the resulting domain obeys the
// rules of a domain is validate()'s business, not the reader's.
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/triangle_format.hpp"

namespace planemesh::io {

// A domain read from a .poly or .node file, with the per-item data the Domain has no place for.
struct PolyDomain {
  Domain domain;
  int first_index = 1;  // how the file numbered its vertices (vertex id = file number - this)
  bool has_vertex_markers = false;
  std::vector<int> vertex_markers;  // one per vertex when has_vertex_markers
  int vertex_attribute_count = 0;
  std::vector<double> vertex_attributes;  // row-major: vertex_attribute_count per vertex
  // Findings of the mapping. Every .poly and .node file that parses maps faithfully, so this is
  // empty today; it is here so that every domain reader hands back its findings the same way.
  Diagnostics diagnostics;
};

// Maps a parsed .poly file onto a domain, as described above.
PolyDomain domain_from_poly(const PolyFile& poly);
// A .node file's vertices as a domain without edges (isolated vertices).
PolyDomain domain_from_node(const NodeFile& nodes);

// Read a .poly file (and its .node file when the .poly lists no vertices) or a .node file.
// Errors are read_poly's and read_node's.
PolyDomain read_poly_domain(const std::filesystem::path& path);
PolyDomain read_node_domain(const std::filesystem::path& path);

// A domain built from a .geo script, with the Gmsh tags of its items.
struct GeoDomain {
  Domain domain;
  std::vector<int> vertex_tags;          // per domain vertex: its Point tag
  std::vector<int> vertex_markers;       // per domain vertex: its Physical Point tag, or 0
  std::vector<int> edge_tags;            // per domain edge: its curve tag
  std::vector<bool> edge_reversed;       // per domain edge: runs against its curve's direction
  std::vector<int> region_surface_tags;  // per domain region: its Plane Surface tag
  Diagnostics diagnostics;               // statements ignored, loops reordered, ...
};

// Runs the text of a .geo script; `source_name` prefixes messages.
GeoDomain parse_geo(std::string_view text, std::string_view source_name);

// Reads and runs a .geo file. Throws Error(kParse) when it cannot be opened or read.
GeoDomain read_geo(const std::filesystem::path& path);

}  // namespace planemesh::io
