// The same pixel box, number format and stroke widths as svg_format.cpp, so that the pictures of
// one run look alike; lines go into one <path>, dots into one <g> of <circle>s.
#include "planemesh/io/svg_outline.hpp"

#include <algorithm>
#include <charconv>
#include <span>
#include <vector>

namespace planemesh::io {

namespace {

using Polyline = std::vector<Point>;

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 2);
  out.append(buffer, result.ptr);
}

std::string format_lines_and_dots(std::span<const Polyline> lines, std::span<const Point> dots,
                                  const SvgOptions& options) {
  BoundingBox box{{0, 0}, {1, 1}};
  bool first = true;
  auto extend = [&](const Point& p) {
    box = first ? BoundingBox{p, p}
                : BoundingBox{{std::min(box.min.x, p.x), std::min(box.min.y, p.y)},
                              {std::max(box.max.x, p.x), std::max(box.max.y, p.y)}};
    first = false;
  };
  for (const Polyline& line : lines) std::for_each(line.begin(), line.end(), extend);
  std::for_each(dots.begin(), dots.end(), extend);
  const double margin = 10;
  const double extent = std::max({box.width(), box.height(), 1e-300});
  const double scale = (options.width_pixels - 2 * margin) / std::max(box.width(), extent * 1e-3);
  const double height = box.height() * scale + 2 * margin;
  auto append_point = [&](std::string& out, const Point& p) {
    append_number(out, margin + (p.x - box.min.x) * scale);
    out += ',';
    append_number(out, height - margin - (p.y - box.min.y) * scale);
  };

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  append_number(svg, options.width_pixels);
  svg += "\" height=\"";
  append_number(svg, height);
  svg += "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!lines.empty()) {
    svg += "<path fill=\"none\" stroke=\"#000\" stroke-width=\"1.6\" stroke-linecap=\"round\" d=\"";
    for (const Polyline& line : lines) {
      for (std::size_t i = 0; i < line.size(); ++i) {
        svg += i == 0 ? 'M' : 'L';
        append_point(svg, line[i]);
      }
    }
    svg += "\"/>\n";
  }
  if (!dots.empty()) {
    svg += "<g fill=\"#c00\">\n";
    for (const Point& p : dots) {
      svg += "<circle cx=\"";
      std::string xy;
      append_point(xy, p);
      const std::size_t comma = xy.find(',');
      svg.append(xy, 0, comma);
      svg += "\" cy=\"";
      svg.append(xy, comma + 1);
      svg += "\" r=\"2\"/>\n";
    }
    svg += "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace

std::string format_svg_domain(const Domain& domain, const SvgOptions& options) {
  constexpr int kChordsPerCurve = 64;
  std::vector<Polyline> lines;
  lines.reserve(domain.edges.size());
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    const Curve curve = domain.curve(e);
    Polyline& line = lines.emplace_back();
    const int chords = curve.is_straight() ? 1 : kChordsPerCurve;
    for (int i = 0; i <= chords; ++i) line.push_back(curve.point(static_cast<double>(i) / chords));
  }
  std::vector<Point> dots;
  dots.reserve(domain.vertices.size());
  for (const auto& v : domain.vertices) dots.push_back(v.position);
  return format_lines_and_dots(lines, dots, options);
}

std::string format_svg_boundary_nodes(const Discretization& nodes, const SvgOptions& options) {
  std::vector<Polyline> lines;
  lines.reserve(nodes.segments.size());
  for (const BoundarySegment& s : nodes.segments) {
    lines.push_back({nodes.nodes[s.first].position, nodes.nodes[s.second].position});
  }
  std::vector<Point> dots;
  dots.reserve(nodes.nodes.size());
  for (const BoundaryNode& n : nodes.nodes) dots.push_back(n.position);
  return format_lines_and_dots(lines, dots, options);
}

}  // namespace planemesh::io
