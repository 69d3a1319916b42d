// The SVG writer: colour classes (by region, by alpha), path data that decodes back to the
// triangles' corners within the tenth-of-a-pixel grid, the legend, and the size per triangle.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/io/svg_format.hpp"
#include "planemesh/quality.hpp"

namespace planemesh::io {
namespace {

struct DecodedPath {
  std::string fill;
  std::vector<std::array<Point, 3>> triangles;  // in user units
};

// Decodes the triangle paths written as "m dx dy l dx dy dx dy z" chains.
std::vector<DecodedPath> decode_triangle_paths(const std::string& svg) {
  std::vector<DecodedPath> paths;
  // Triangle paths are those with a fill colour; the segments' path has fill="none".
  for (std::size_t at = svg.find("<path fill=\"#"); at != std::string::npos;
       at = svg.find("<path fill=\"#", at + 1)) {
    DecodedPath path{svg.substr(at + 12, 7), {}};
    const std::size_t d_start = svg.find(" d=\"", at) + 4;
    const std::string d = svg.substr(d_start, svg.find('"', d_start) - d_start);
    std::size_t i = 0;
    std::vector<double> numbers;
    char command = 0;
    Point pen{0, 0};
    auto flush = [&] {
      if (command == 'm') {
        EXPECT_EQ(numbers.size(), 2u);
        pen = {pen.x + numbers[0], pen.y + numbers[1]};
      } else if (command == 'l') {
        EXPECT_EQ(numbers.size(), 4u);
        const Point b{pen.x + numbers[0], pen.y + numbers[1]};
        const Point c{b.x + numbers[2], b.y + numbers[3]};
        path.triangles.push_back({pen, b, c});
      }
      numbers.clear();
    };
    while (i < d.size()) {
      const char ch = d[i];
      if (std::isalpha(static_cast<unsigned char>(ch))) {
        flush();
        command = ch;
        ++i;
      } else if (ch == ' ') {
        ++i;
      } else {
        double value = 0;
        const auto result = std::from_chars(d.data() + i, d.data() + d.size(), value);
        if (result.ec != std::errc()) {
          ADD_FAILURE() << "not a number: " << d.substr(i, 20);
          break;
        }
        numbers.push_back(value);
        i = static_cast<std::size_t>(result.ptr - d.data());
      }
    }
    flush();
    paths.push_back(std::move(path));
  }
  return paths;
}

// Two triangles of different quality in region 1 and one in region 2.
Mesh sample_mesh() {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}, {2, 0.05}, {0.3, -1.0}};
  mesh.triangles = {{0, 1, 2}, {0, 4, 1}, {1, 3, 2}};
  mesh.triangle_regions = {1, 1, 2};
  mesh.segments = {{.a = 0, .b = 1}};
  return mesh;
}

TEST(SvgFormat, RegionColouringGivesOnePathPerRegionAndNoLegend) {
  const std::string svg = format_svg(sample_mesh());
  const auto paths = decode_triangle_paths(svg);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].triangles.size(), 2u);
  EXPECT_EQ(paths[1].triangles.size(), 1u);
  EXPECT_NE(paths[0].fill, paths[1].fill);
  EXPECT_EQ(svg.find("alpha"), std::string::npos);
}

TEST(SvgFormat, QualityColouringClassesTrianglesByAlphaWithALegend) {
  const Mesh mesh = sample_mesh();
  const std::string svg = format_svg(mesh, {.colouring = SvgColouring::kQuality});
  std::map<std::size_t, std::size_t> per_class;
  for (const auto& tri : mesh.triangles) {
    const double alpha =
        alpha_quality(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
    std::size_t k = 0;
    while (k < std::size(kSvgAlphaClassEnds) && alpha >= kSvgAlphaClassEnds[k]) ++k;
    ++per_class[k];
  }
  ASSERT_GE(per_class.size(), 2u);  // the sample must span several classes to test anything
  const auto paths = decode_triangle_paths(svg);
  ASSERT_EQ(paths.size(), per_class.size());
  std::size_t i = 0;
  for (const auto& [k, count] : per_class) EXPECT_EQ(paths[i++].triangles.size(), count) << k;
  // The equilateral triangle is in the best class, drawn in its dark green.
  EXPECT_EQ(per_class.rbegin()->first, std::size(kSvgAlphaClassEnds));
  EXPECT_EQ(paths.back().fill, "#1a9850");
  EXPECT_NE(svg.find(">alpha</text>"), std::string::npos);
  EXPECT_NE(svg.find("3 triangles</text>"), std::string::npos);
}

TEST(SvgFormat, PathDataDecodesToTheCornersWithinATenthOfAPixel) {
  const Mesh mesh = sample_mesh();
  const SvgOptions options{.width_pixels = 500};
  const auto paths = decode_triangle_paths(format_svg(mesh, options));
  ASSERT_EQ(paths.size(), 2u);
  // The picture maps x in [0, 2] onto [10, 490] pixels, 10 user units a pixel, y flipped.
  const double scale = 480.0 / 2.0;
  const double top = 1.0 + std::sqrt(3.0) / 2;  // the mesh's y extent
  // Region 1's path holds triangles 0 and 1, region 2's triangle 2: mesh order.
  const auto& order = mesh.triangles;
  std::size_t t = 0;
  for (const auto& path : paths) {
    for (const auto& tri : path.triangles) {
      for (int k = 0; k < 3; ++k) {
        const Point& p = mesh.points[order[t][k]];
        const double x = (10 + p.x * scale) * 10;
        const double y = (10 + (top - (p.y + 1.0)) * scale) * 10;
        EXPECT_LE(std::abs(tri[k].x - x), 0.5) << t << " " << k;
        EXPECT_LE(std::abs(tri[k].y - y), 0.5) << t << " " << k;
      }
      ++t;
    }
  }
  EXPECT_EQ(t, 3u);
}

TEST(SvgFormat, SameMeshSameBytes) {
  const Mesh mesh = sample_mesh();
  EXPECT_EQ(format_svg(mesh, {.colouring = SvgColouring::kQuality}),
            format_svg(mesh, {.colouring = SvgColouring::kQuality}));
}

TEST(SvgFormat, ALargeMeshTakesFewBytesPerTriangle) {
  // A 200 x 250 grid split into 100k triangles.
  Mesh mesh;
  const int columns = 200;
  const int rows = 250;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= columns; ++i) mesh.points.push_back({i * 0.01, j * 0.01});
  auto id = [&](int i, int j) { return static_cast<VertexId>(j * (columns + 1) + i); };
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  ASSERT_EQ(mesh.triangles.size(), 100'000u);
  for (const SvgColouring colouring : {SvgColouring::kRegion, SvgColouring::kQuality}) {
    const std::string svg = format_svg(mesh, {.colouring = colouring});
    EXPECT_LT(svg.size(), 20u * mesh.triangles.size()) << svg_colouring_name(colouring);
    // One region, and one alpha class: every right isosceles triangle has alpha sqrt(3) / 2.
    const auto paths = decode_triangle_paths(svg);
    ASSERT_EQ(paths.size(), 1u);
    EXPECT_EQ(paths[0].triangles.size(), 100'000u);
  }
}

TEST(SvgFormat, AWindowDrawsTheTrianglesReachingIntoItClipped) {
  // x in [1.6, 2.1] reaches only triangle 2 (corners at x 1, 2, 0.5) -- and no other.
  const SvgOptions options{.window = BoundingBox{{1.6, -0.5}, {2.1, 0.5}}};
  const std::string svg = format_svg(sample_mesh(), options);
  const auto paths = decode_triangle_paths(svg);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(paths[0].triangles.size(), 1u);
  EXPECT_NE(svg.find("<g clip-path=\"url(#window)\">"), std::string::npos);
  // The segment 0-1 (x in [0, 1]) lies outside: no segment path.
  EXPECT_EQ(svg.find("fill=\"none\""), std::string::npos);
  EXPECT_THROW((void)format_svg(sample_mesh(), {.window = BoundingBox{{0, 0}, {0, 1}}}), Error);
}

TEST(SvgFormat, RejectsBadWidthsAndColouringNames) {
  EXPECT_THROW((void)format_svg(sample_mesh(), {.width_pixels = 0}), Error);
  EXPECT_THROW((void)format_svg(sample_mesh(), {.width_pixels = std::nan("")}), Error);
  EXPECT_EQ(parse_svg_colouring("quality"), SvgColouring::kQuality);
  EXPECT_EQ(parse_svg_colouring("region"), SvgColouring::kRegion);
  try {
    (void)parse_svg_colouring("rainbow");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("rainbow"), std::string::npos);
  }
}

}  // namespace
}  // namespace planemesh::io
