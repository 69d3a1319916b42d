// SVG pictures without triangles, in the style of format_svg: a domain's edges and vertices, and
// a boundary discretisation's chords and nodes (the first two pictures of the paper's Fig. 33).
#pragma once

#include <string>

#include "planemesh/discretize.hpp"
#include "planemesh/domain.hpp"
#include "planemesh/io/svg_format.hpp"

namespace planemesh::io {

// Every edge along its curve (curved edges as 64 chords) and every vertex as a dot.
[[nodiscard]] std::string format_svg_domain(const Domain& domain, const SvgOptions& options = {});

// The chord of every boundary segment and every node as a dot.
[[nodiscard]] std::string format_svg_boundary_nodes(const Discretization& nodes,
                                                    const SvgOptions& options = {});

}  // namespace planemesh::io
