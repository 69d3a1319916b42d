// Size: a 100k-triangle picture must stay small enough to open and to commit. Coordinates are
// rounded to a grid of a tenth of a pixel (finer than any screen shows at the picture's size)
// and written as integers in a viewBox of that unit; each triangle is a relative move from the
// previous one plus two relative lines, with no separator where a minus sign already separates.
// Deltas are taken between rounded points, so rounding never accumulates. Triangles of one
// colour share one <path>, which also renders far faster than one element per triangle.
#include "planemesh/io/svg_format.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/quality.hpp"

namespace planemesh::io {

namespace {

constexpr double kUnitsPerPixel = 10;
constexpr double kMarginPixels = 10;
constexpr double kLegendPixels = 34;

const char* const kRegionColours[] = {"#dce9f5", "#f6e3c8", "#dff0d8", "#f2dede",
                                      "#e8e0f3", "#fcf8e3", "#d9f2f2", "#f0e0ea"};
// ColorBrewer's RdYlGn with 8 classes: tells bad from good at a glance, also to most
// colour-blind readers (red-to-green runs dark-light-dark in lightness as well).
const char* const kAlphaColours[] = {"#d73027", "#f46d43", "#fdae61", "#fee08b",
                                     "#d9ef8b", "#a6d96a", "#66bd63", "#1a9850"};
static_assert(std::size(kAlphaColours) == std::size(kSvgAlphaClassEnds) + 1);

using GridPoint = std::array<std::int64_t, 2>;

void append_integer(std::string& out, std::int64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// A number of the picture's header or legend, in user units, with at most one decimal.
void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, std::round(value * 10) / 10,
                                    std::chars_format::general);
  out.append(buffer, result.ptr);
}

// Appends the pair "dx dy" of path data, with a space only where the sign does not separate.
void append_pair(std::string& out, std::int64_t dx, std::int64_t dy, bool after_letter) {
  if (!after_letter && dx >= 0) out += ' ';
  append_integer(out, dx);
  if (dy >= 0) out += ' ';
  append_integer(out, dy);
}

// Path data of one colour: relative moves chain from the start of the previous triangle.
struct PathData {
  std::string d;
  GridPoint pen{0, 0};
  std::size_t triangles = 0;

  void add_triangle(const GridPoint& a, const GridPoint& b, const GridPoint& c) {
    d += 'm';
    append_pair(d, a[0] - pen[0], a[1] - pen[1], true);
    d += 'l';
    append_pair(d, b[0] - a[0], b[1] - a[1], true);
    append_pair(d, c[0] - b[0], c[1] - b[1], false);
    d += 'z';
    pen = a;
    ++triangles;
  }
};

std::size_t alpha_class(double alpha) {
  std::size_t k = 0;
  for (; k < std::size(kSvgAlphaClassEnds); ++k) {
    if (alpha < kSvgAlphaClassEnds[k]) return k;
  }
  return k;
}

}  // namespace

std::string_view svg_colouring_name(SvgColouring colouring) {
  return colouring == SvgColouring::kQuality ? "quality" : "region";
}

SvgColouring parse_svg_colouring(std::string_view name) {
  if (name == "region") return SvgColouring::kRegion;
  if (name == "quality") return SvgColouring::kQuality;
  throw Error(ErrorCode::kInvalidInput,
              "unknown SVG colouring '" + std::string(name) + "' (choose one of: region, quality)");
}

std::string format_svg(const Mesh& mesh, const SvgOptions& options) {
  if (!std::isfinite(options.width_pixels) || !(options.width_pixels > 2 * kMarginPixels)) {
    throw Error(ErrorCode::kInvalidInput, "SVG width must be a finite number of pixels above " +
                                              std::to_string(2 * kMarginPixels));
  }
  const auto& window = options.window;
  if (window && !(std::isfinite(window->min.x) && std::isfinite(window->min.y) &&
                  std::isfinite(window->max.x) && std::isfinite(window->max.y) &&
                  window->width() > 0 && window->height() > 0)) {
    throw Error(ErrorCode::kInvalidInput,
                "SVG window must have a positive finite width and height");
  }
  BoundingBox box{{0, 0}, {1, 1}};
  if (window) {
    box = *window;
  } else if (!mesh.points.empty()) {
    box = {mesh.points[0], mesh.points[0]};
    for (const Point& p : mesh.points) {
      box.min = {std::min(box.min.x, p.x), std::min(box.min.y, p.y)};
      box.max = {std::max(box.max.x, p.x), std::max(box.max.y, p.y)};
    }
  }
  const double extent = std::max({box.width(), box.height(), 1e-300});
  const double scale =
      (options.width_pixels - 2 * kMarginPixels) / std::max(box.width(), extent * 1e-3);
  const double mesh_height = box.height() * scale + 2 * kMarginPixels;
  const bool quality = options.colouring == SvgColouring::kQuality;
  const double height = mesh_height + (quality ? kLegendPixels : 0);
  // y points down in SVG, so it is flipped. Points far outside a window are clamped so that
  // they stay integers; their triangles are clipped anyway.
  auto grid = [&](const Point& p) {
    const auto unit = [](double pixels) {
      return std::llround(std::clamp(pixels * kUnitsPerPixel, -1e15, 1e15));
    };
    return GridPoint{unit(kMarginPixels + (p.x - box.min.x) * scale),
                     unit(mesh_height - kMarginPixels - (p.y - box.min.y) * scale)};
  };
  std::vector<GridPoint> points(mesh.points.size());
  std::transform(mesh.points.begin(), mesh.points.end(), points.begin(), grid);
  // Whether the bounding box of some points reaches into the window.
  auto visible = [&](std::initializer_list<VertexId> ids) {
    if (!window) return true;
    BoundingBox b{mesh.points[*ids.begin()], mesh.points[*ids.begin()]};
    for (const VertexId v : ids) {
      const Point& p = mesh.points[v];
      b = {{std::min(b.min.x, p.x), std::min(b.min.y, p.y)},
           {std::max(b.max.x, p.x), std::max(b.max.y, p.y)}};
    }
    return b.max.x >= box.min.x && b.min.x <= box.max.x && b.max.y >= box.min.y &&
           b.min.y <= box.max.y;
  };
  std::vector<std::size_t> drawn;
  drawn.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (visible({tri[0], tri[1], tri[2]})) drawn.push_back(t);
  }

  // Edges thinner than a tenth of the typical edge would vanish, thicker ones would hide the
  // fill of a dense mesh: the stroke follows the mean triangle size, up to 0.4 pixel.
  const double pixel_area = box.width() * box.height() * scale * scale;
  const double typical_edge =
      drawn.empty() ? 0.0 : std::sqrt(2 * pixel_area / static_cast<double>(drawn.size()));
  const double stroke = std::clamp(0.08 * typical_edge, 0.05, 0.4) * kUnitsPerPixel;

  std::map<int, PathData> paths;  // by region id, or by alpha class
  double min_alpha = 1;
  double sum_alpha = 0;
  for (const std::size_t t : drawn) {
    const auto& tri = mesh.triangles[t];
    int key = 0;
    if (quality) {
      const double alpha =
          alpha_quality(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
      min_alpha = std::min(min_alpha, alpha);
      sum_alpha += alpha;
      key = static_cast<int>(alpha_class(alpha));
    } else if (!mesh.triangle_regions.empty()) {
      key = mesh.triangle_regions[t];
    }
    paths[key].add_triangle(points[tri[0]], points[tri[1]], points[tri[2]]);
  }

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  append_number(svg, options.width_pixels);
  svg += "\" height=\"";
  append_number(svg, height);
  svg += "\" viewBox=\"0 0 ";
  append_number(svg, options.width_pixels * kUnitsPerPixel);
  svg += ' ';
  append_number(svg, height * kUnitsPerPixel);
  svg += "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (window) {
    svg += "<clipPath id=\"window\"><rect x=\"";
    append_number(svg, kMarginPixels * kUnitsPerPixel);
    svg += "\" y=\"";
    append_number(svg, kMarginPixels * kUnitsPerPixel);
    svg += "\" width=\"";
    append_number(svg, (options.width_pixels - 2 * kMarginPixels) * kUnitsPerPixel);
    svg += "\" height=\"";
    append_number(svg, (mesh_height - 2 * kMarginPixels) * kUnitsPerPixel);
    svg += "\"/></clipPath>\n<g clip-path=\"url(#window)\">\n";
  }
  for (const auto& [key, path] : paths) {
    const auto colour =
        quality
            ? kAlphaColours[key]
            : kRegionColours[static_cast<std::size_t>(std::abs(key)) % std::size(kRegionColours)];
    svg += "<path fill=\"";
    svg += colour;
    svg += "\" stroke=\"#333\" stroke-width=\"";
    append_number(svg, stroke);
    svg += "\" stroke-linejoin=\"round\" d=\"";
    svg += path.d;
    svg += "\"/>\n";
  }
  std::string segments;
  for (const auto& s : mesh.segments) {
    if (!visible({s.a, s.b})) continue;
    const GridPoint& a = points[s.a];
    const GridPoint& b = points[s.b];
    segments += 'M';
    append_pair(segments, a[0], a[1], true);
    segments += 'l';
    append_pair(segments, b[0] - a[0], b[1] - a[1], true);
  }
  if (!segments.empty()) {
    svg += "<path fill=\"none\" stroke=\"#000\" stroke-width=\"";
    append_number(svg, std::max(stroke * 4, 0.8 * kUnitsPerPixel));
    svg += "\" stroke-linecap=\"round\" d=\"";
    svg += segments;
    svg += "\"/>\n";
  }
  if (options.show_vertices) {
    svg += "<g fill=\"#c00\">\n";
    for (VertexId v = 0; v < points.size(); ++v) {
      if (!visible({v})) continue;
      const GridPoint& q = points[v];
      svg += "<circle cx=\"";
      append_integer(svg, q[0]);
      svg += "\" cy=\"";
      append_integer(svg, q[1]);
      svg += "\" r=\"15\"/>\n";
    }
    svg += "</g>\n";
  }
  if (window) svg += "</g>\n";
  if (quality) {
    // A row of swatches under the mesh, labelled at the class boundaries, then the figures.
    const double u = kUnitsPerPixel;
    const double swatch = (options.width_pixels - 2 * kMarginPixels) * 0.5 /
                          static_cast<double>(std::size(kAlphaColours)) * u;
    const double top = (mesh_height + 2) * u;
    const double left = kMarginPixels * u + 40 * u;
    svg += "<g font-family=\"sans-serif\" font-size=\"";
    append_number(svg, 11 * u);
    svg += "\">\n<text x=\"";
    append_number(svg, kMarginPixels * u);
    svg += "\" y=\"";
    append_number(svg, top + 11 * u);
    svg += "\">alpha</text>\n";
    for (std::size_t k = 0; k < std::size(kAlphaColours); ++k) {
      const double x = left + static_cast<double>(k) * swatch;
      svg += "<rect x=\"";
      append_number(svg, x);
      svg += "\" y=\"";
      append_number(svg, top);
      svg += "\" width=\"";
      append_number(svg, swatch);
      svg += "\" height=\"";
      append_number(svg, 14 * u);
      svg += "\" fill=\"";
      svg += kAlphaColours[k];
      svg += "\"/>\n";
    }
    svg += "<g text-anchor=\"middle\">\n";
    for (std::size_t k = 0; k <= std::size(kSvgAlphaClassEnds) + 1; ++k) {
      const double value = k == 0                               ? 0.0
                           : k <= std::size(kSvgAlphaClassEnds) ? kSvgAlphaClassEnds[k - 1]
                                                                : 1.0;
      svg += "<text x=\"";
      append_number(svg, left + static_cast<double>(k) * swatch);
      svg += "\" y=\"";
      append_number(svg, top + 27 * u);
      svg += "\">";
      char label[16];
      std::snprintf(label, sizeof label, "%g", value);
      svg += label;
      svg += "</text>\n";
    }
    svg += "</g>\n";
    if (!drawn.empty()) {
      char figures[96];
      std::snprintf(figures, sizeof figures, "min %.3f, mean %.3f, %zu triangles", min_alpha,
                    sum_alpha / static_cast<double>(drawn.size()), drawn.size());
      svg += "<text x=\"";
      append_number(svg, left + static_cast<double>(std::size(kAlphaColours)) * swatch + 12 * u);
      svg += "\" y=\"";
      append_number(svg, top + 11 * u);
      svg += "\">";
      svg += figures;
      svg += "</text>\n";
    }
    svg += "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace planemesh::io
