// Quality of triangles (paper §5.2) and of whole meshes: the coefficients the refinement and the
// improvement stages rank triangles by, the background spacing grid of the size criterion, and
// the statistics reported to users.
//
// Every coefficient grows as a triangle gets better. The shape coefficients are normalised to 1
// for the equilateral triangle and tend to 0 as a triangle degenerates; a degenerate or inverted
// triangle gets 0. These are measurements in floating point, used to rank and report; no
// topological decision rests on them.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "planemesh/geometry.hpp"
#include "planemesh/large_array.hpp"
#include "planemesh/mesh.hpp"

namespace planemesh {

enum class QualityCriterion : std::uint8_t {
  kWeighted,               // Q = G^2 / S, G the geometric mean of the vertex weights (§5.2.1)
  kAlpha,                  // 2 sqrt(3) |CA x CB| / (|CA|^2 + |AB|^2 + |BC|^2)   (formula 2)
  kRadiusRatio,            // 2 r / R
  kInradiusSemiperimeter,  // 3 sqrt(3) r / p
  kIncircleArea,           // (3 sqrt(3) / pi) pi r^2 / S
  kSemiperimeterProduct,   // 27 (p - a)(p - b)(p - c) / p^3
  kInradiusLongestEdge,    // 2 sqrt(3) r / d
  kSize,                   // requested area / area, the request from the spacing grid (§5.2.3)
};

// The command-line names: weighted, alpha, radius-ratio, inradius-semiperimeter, incircle-area,
// semiperimeter-product, inradius-longest-edge, size.
[[nodiscard]] std::string_view criterion_name(QualityCriterion criterion);
// Throws Error(kInvalidInput) naming the accepted names for an unknown one.
[[nodiscard]] QualityCriterion parse_criterion(std::string_view name);

// The shape coefficients of a triangle a, b, c (counter-clockwise), in (0, 1]; 0 when degenerate
// or clockwise. kWeighted and kSize are not shape coefficients: asking for them throws
// Error(kInternal).
[[nodiscard]] double shape_quality(QualityCriterion criterion, const Point& a, const Point& b,
                                   const Point& c);
// Formula (2), the coefficient every report and the improvement stage use.
[[nodiscard]] double alpha_quality(const Point& a, const Point& b, const Point& c);
// Formula (1): G^2 / S with G = cbrt(wa wb wc); +infinity for a degenerate triangle.
[[nodiscard]] double weighted_quality(const Point& a, const Point& b, const Point& c, double wa,
                                      double wb, double wc);

// Signed area (positive counter-clockwise), in floating point.
[[nodiscard]] double signed_area(const Point& a, const Point& b, const Point& c);
// The smallest inner angle, in degrees (0 for a degenerate triangle). Angles are geometric: a
// clockwise triangle has the same angles as its counter-clockwise twin.
[[nodiscard]] double min_angle_degrees(const Point& a, const Point& b, const Point& c);
[[nodiscard]] double max_angle_degrees(const Point& a, const Point& b, const Point& c);
// Circumcentre, in floating point; the caller checks that the triangle is not degenerate.
[[nodiscard]] Point circumcentre(const Point& a, const Point& b, const Point& c);

// The background spacing grid of §5.2.3 (Fig. 20): a regular square grid over the domain whose
// node values are requested triangle areas. Along the boundary the request is the area of the
// equilateral triangle on the local boundary edge; inside it is interpolated smoothly (harmonic
// interpolation of the requested edge length between the boundary values), and within a cell
// bilinearly from its four nodes. The cell size follows the shortest boundary edge relative to
// the bounding box, within a cap on the number of cells.
class SpacingGrid {
 public:
  struct Options {
    // Caps the grid nodes, columns() * rows() (and so the cells); at least 9, a 3 x 3 grid.
    std::size_t max_cells = 1u << 20;
  };

  SpacingGrid() = default;
  // `points` are the mesh vertices, `boundary_edges` the boundary edges as vertex pairs.
  // Throws Error(kInvalidInput) when there is no boundary edge of positive length, when an edge
  // names a missing or non-finite point, or when max_cells is below 9.
  SpacingGrid(std::span<const Point> points,
              std::span<const std::array<std::uint32_t, 2>> boundary_edges, const Options& options);
  SpacingGrid(std::span<const Point> points,
              std::span<const std::array<std::uint32_t, 2>> boundary_edges)
      : SpacingGrid(points, boundary_edges, Options{}) {}

  // The requested area at p (points outside the grid take the nearest cell's values).
  [[nodiscard]] double requested_area(const Point& p) const;
  // The requested area of a triangle: at its centroid.
  [[nodiscard]] double requested_area(const Point& a, const Point& b, const Point& c) const;

  [[nodiscard]] std::size_t columns() const { return columns_; }
  [[nodiscard]] std::size_t rows() const { return rows_; }
  [[nodiscard]] double cell_size() const { return cell_; }
  [[nodiscard]] bool empty() const { return values_.empty(); }

 private:
  Point origin_{};
  double cell_ = 0.0;
  std::size_t columns_ = 0;  // grid nodes per row
  std::size_t rows_ = 0;
  LargeArray<double> values_;  // requested area per grid node, row-major
};

// Quality figures of a mesh, as reports, benchmarks and tests print them.
struct QualityStats {
  std::size_t triangles = 0;
  double min_alpha = 0.0;
  double mean_alpha = 0.0;
  double min_angle = 0.0;  // degrees
  double max_angle = 0.0;  // degrees
  double min_area = 0.0;   // signed: negative when a triangle is inverted
  double max_area = 0.0;
  // Triangles by smallest angle, in bins of 10 degrees: [0, 10), [10, 20), ... [50, 60].
  std::array<std::size_t, 6> min_angle_histogram{};
  // Vertices by degree (number of incident edges): index d counts degree d, the last bin
  // collects degree >= 11.
  std::array<std::size_t, 12> degree_histogram{};
};

[[nodiscard]] QualityStats quality_stats(const Mesh& mesh);

}  // namespace planemesh
