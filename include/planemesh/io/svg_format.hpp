// An SVG picture of a mesh: triangles filled by region or by quality, constrained edges drawn
// thicker.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "planemesh/mesh.hpp"

namespace planemesh::io {

enum class SvgColouring : std::uint8_t {
  kRegion,   // one pastel colour per sub-domain
  kQuality,  // a red-to-green ramp by the alpha coefficient (quality.hpp), with a legend
};

// The command-line names: region, quality.
[[nodiscard]] std::string_view svg_colouring_name(SvgColouring colouring);
// Throws Error(kInvalidInput) naming the accepted names for an unknown one.
[[nodiscard]] SvgColouring parse_svg_colouring(std::string_view name);

// The upper ends of the alpha classes of the quality ramp; the last class runs to 1 inclusive.
inline constexpr double kSvgAlphaClassEnds[] = {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};

struct SvgOptions {
  double width_pixels = 800;  // the height follows the mesh's aspect ratio
  bool show_vertices = false;
  SvgColouring colouring = SvgColouring::kRegion;
  // The part of the plane to draw (a zoom); the whole mesh when empty. Triangles and segments
  // that reach into it are drawn, clipped at its edges.
  std::optional<BoundingBox> window{};
};

// Triangles of one colour share one <path> (per region, or per alpha class). Throws
// Error(kInvalidInput) for a width that is not a positive finite number, or a window without a
// positive finite width and height.
[[nodiscard]] std::string format_svg(const Mesh& mesh, const SvgOptions& options = {});

}  // namespace planemesh::io
