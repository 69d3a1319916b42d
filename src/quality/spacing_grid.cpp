// The background spacing grid of §5.2.3 (Fig. 20).
//
// Construction:
// 1. The cell size is the shortest boundary edge, or the smallest larger size whose grid keeps
//    within the node cap (found by bisection: the node count only falls as the cell grows).
// 2. Every boundary edge is walked through the cells it crosses; the four nodes of each such
//    cell are fixed at the edge's length (the smallest one where several edges meet), so the
//    cost is the boundary length in cells, not edges times cells.
// 3. The free nodes take the harmonic interpolation of the fixed lengths: Laplace's equation on
//    the grid, with zero normal derivative on the grid's border. Gauss-Seidel alone needs a
//    number of sweeps that grows with the square of the grid's width, so the equation is solved
//    by full multigrid on a pyramid of grids, each twice as coarse as the one above: the
//    coarsest is solved by sweeps, and each finer level starts from the bilinear interpolation
//    of the coarser solution and takes one W-cycle. A fixed number of cycles of fixed cost per
//    level makes the work a fixed multiple of the node count. The grid is only as accurate as
//    its boundary bands, which fix nodes up to a cell away from the boundary; on the
//    concentric circles of the tests the result is within a fraction of a percent of the
//    converged grid solution at 1M nodes.
// Edge lengths are interpolated rather than areas because a length varies linearly across a
// graded mesh where an area varies quadratically; the areas are formed per node at the end.
#include "planemesh/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "domain/format.hpp"
#include "planemesh/error.hpp"

namespace planemesh {

namespace {

using detail::format_point;

// The area of the equilateral triangle with unit edge.
constexpr double kEquilateralArea = std::numbers::sqrt3 / 4.0;
// The grid has at least three nodes along each axis: the bounding box plus a margin of at least
// half a cell on each side.
constexpr std::size_t kMinimumNodes = 9;
// Halving the bracket of the cell size this often narrows it to the resolution of a double.
constexpr int kCellBisectionSteps = 64;
// Grids up to this many nodes along both axes are solved by sweeps alone: many for the first
// solution of full multigrid, a few for each correction (a W-cycle visits the coarsest level
// often, and the corrections need not be exact).
constexpr std::size_t kCoarsestWidth = 16;
constexpr int kCoarsestSweeps = 200;
constexpr int kCoarsestCorrectionSweeps = 10;
// Smoothing sweeps before and after each coarse correction, and cycles per coarse correction
// (2: a W-cycle, see cycle()).
constexpr int kPreSweeps = 2;
constexpr int kPostSweeps = 2;
constexpr int kCoarseCycles = 2;

// Per-axis cell count for cell size c: the extent plus a margin of half a cell to one cell on
// each side, so that no boundary point lies on the grid's border.
double cells_along(double extent, double cell) {
  return std::floor(extent / cell) + 2.0;
}

double node_count(double width, double height, double cell) {
  return (cells_along(width, cell) + 1.0) * (cells_along(height, cell) + 1.0);
}

// One grid of the multigrid pyramid, viewing arrays owned elsewhere. The finest level is the
// true problem: free nodes and nodes fixed at their boundary value. On the coarser levels no
// node is fixed; the boundary acts through a spring to zero per node instead (see coarsen()),
// and f is the right-hand side.
struct Level {
  std::size_t nx = 0;
  std::size_t ny = 0;
  double* u = nullptr;
  const std::uint8_t* fixed = nullptr;  // finest level only
  double* spring = nullptr;             // coarse levels only
  double* f = nullptr;                  // coarse levels only
};

// The operator is the graph Laplacian of the grid, (L u)_k = deg_k u_k - (sum of the neighbours
// of k), where deg_k counts the neighbours that exist (border nodes miss some: the zero normal
// derivative), plus the spring on coarse levels. A Gauss-Seidel step sets u_k = (f_k + sum) /
// (deg_k + spring_k).
//
// The nodes are visited in red-black order, the better smoother for this stencil: the nodes of
// one colour only have neighbours of the other, so their updates are independent (no chain of
// dependent operations along a row). The black nodes of row j - 1 are updated right after the
// red nodes of row j, the last red row they depend on, which gives the same result as two
// separate passes with one sweep through memory.
void relax_row(const Level& level, std::size_t j, std::size_t colour) {
  const std::size_t nx = level.nx;
  const std::size_t ny = level.ny;
  double* u = level.u;
  const bool finest = level.fixed != nullptr;
  const auto border = [&](std::size_t i) {
    const std::size_t k = j * nx + i;
    if (finest && level.fixed[k]) return;
    double sum = finest ? 0.0 : level.f[k];
    double degree = finest ? 0.0 : level.spring[k];
    if (i > 0) sum += u[k - 1], ++degree;
    if (i + 1 < nx) sum += u[k + 1], ++degree;
    if (j > 0) sum += u[k - nx], ++degree;
    if (j + 1 < ny) sum += u[k + nx], ++degree;
    u[k] = sum / degree;
  };
  const std::size_t start = (j + colour) % 2;
  if (j == 0 || j + 1 == ny || nx < 3) {
    for (std::size_t i = start; i < nx; i += 2) border(i);
    return;
  }
  if (start == 0) border(0);
  const std::size_t row = j * nx;
  const std::size_t first = row + (start == 0 ? 2 : 1);
  const std::size_t last = row + nx - 1;
  if (finest) {
    const std::uint8_t* fixed = level.fixed;
    for (std::size_t k = first; k < last; k += 2) {
      const double mean = 0.25 * ((u[k - 1] + u[k + 1]) + (u[k - nx] + u[k + nx]));
      u[k] = fixed[k] ? u[k] : mean;
    }
  } else {
    const double* f = level.f;
    const double* spring = level.spring;
    for (std::size_t k = first; k < last; k += 2) {
      u[k] = (f[k] + (u[k - 1] + u[k + 1]) + (u[k - nx] + u[k + nx])) / (4.0 + spring[k]);
    }
  }
  if ((nx - 1 + start) % 2 == 0) border(nx - 1);
}

void relax(const Level& level) {
  for (std::size_t j = 0; j < level.ny; ++j) {
    relax_row(level, j, 0);
    if (j > 0) relax_row(level, j - 1, 1);
  }
  relax_row(level, level.ny - 1, 1);
}

// The residual f - L u at nodes first .. first + count - 1 of row j (0 on fixed nodes).
void residual_row(const Level& level, std::size_t j, std::size_t first, std::size_t count,
                  double* out) {
  const std::size_t nx = level.nx;
  const std::size_t ny = level.ny;
  const double* u = level.u;
  const bool finest = level.fixed != nullptr;
  for (std::size_t i = first; i < first + count; ++i) {
    const std::size_t k = j * nx + i;
    if (finest && level.fixed[k]) {
      out[i - first] = 0.0;
      continue;
    }
    double sum = finest ? 0.0 : level.f[k];
    double degree = finest ? 0.0 : level.spring[k];
    if (i > 0) sum += u[k - 1], ++degree;
    if (i + 1 < nx) sum += u[k + 1], ++degree;
    if (j > 0) sum += u[k - nx], ++degree;
    if (j + 1 < ny) sum += u[k + nx], ++degree;
    out[i - first] = sum - degree * u[k];
  }
}

// out[c] = P^T g_c for fine-grid quantities g_c, P the bilinear interpolation: coarse node
// (I, J), on fine node (2I, 2J), gathers the value there with weight 1, at its four neighbours
// with 1/2 and at its diagonal neighbours with 1/4. fill_rows(j, i, count, rows) delivers fine
// nodes i .. i + count - 1 of row j. The coarse grid is restricted in blocks of columns, so that
// the fine rows held at a time stay short on long, thin grids.
template <std::size_t kChannels, typename FillRows>
void restrict_rows(const Level& fine, std::size_t coarse_nx, std::size_t coarse_ny,
                   FillRows fill_rows, const std::array<double*, kChannels>& out) {
  using Rows = std::array<double*, kChannels>;
  constexpr std::size_t kBlock = 512;  // coarse columns per block
  constexpr std::size_t kWidth = 2 * kBlock + 1;
  std::vector<double> scratch(3 * kChannels * kWidth);
  for (std::size_t ic0 = 0; ic0 < coarse_nx; ic0 += kBlock) {
    const std::size_t ic1 = std::min(ic0 + kBlock, coarse_nx);
    // Fine columns first .. first + width - 1 feed coarse columns ic0 .. ic1 - 1.
    const std::size_t first = ic0 == 0 ? 0 : 2 * ic0 - 1;
    const std::size_t width = std::min(2 * ic1, fine.nx) - first;
    // Fine rows 2J - 1, 2J and 2J + 1; the last becomes the first of the next coarse row.
    Rows above;
    Rows centre;
    Rows below;
    for (std::size_t c = 0; c < kChannels; ++c) {
      above[c] = scratch.data() + 3 * c * kWidth;
      centre[c] = above[c] + kWidth;
      below[c] = centre[c] + kWidth;
      std::fill_n(above[c], kWidth, 0.0);
    }
    const auto fill = [&](std::size_t j, const Rows& rows) {
      if (j < fine.ny) {
        fill_rows(j, first, width, rows);
      } else {
        for (double* row : rows) std::fill_n(row, width, 0.0);
      }
    };
    for (std::size_t jc = 0; jc < coarse_ny; ++jc) {
      fill(2 * jc, centre);
      fill(2 * jc + 1, below);
      for (std::size_t ic = ic0; ic < ic1; ++ic) {
        const std::size_t i = 2 * ic;  // fine column
        const auto along = [&](const double* r) {
          double sum = i < fine.nx ? r[i - first] : 0.0;
          if (i >= 1 && i - 1 < fine.nx) sum += 0.5 * r[i - 1 - first];
          if (i + 1 < fine.nx) sum += 0.5 * r[i + 1 - first];
          return sum;
        };
        for (std::size_t c = 0; c < kChannels; ++c) {
          out[c][jc * coarse_nx + ic] =
              along(centre[c]) + 0.5 * (along(above[c]) + along(below[c]));
        }
      }
      std::swap(above, below);
    }
  }
}

// The coarse correction problem is the Galerkin one, P^T L P e = P^T r, with two
// simplifications that keep each coarse level a 5-point stencil: P^T L P is replaced by the
// graph Laplacian of the coarse grid (their smooth parts agree in two dimensions), and the
// fixed nodes enter through a diagonal term. On the finest level a free node next to m fixed
// nodes has L_kk = deg_k, of which m couple to no unknown: a spring of stiffness m pulling it to
// zero (to the fixed values in the full problem). Lumped onto the coarse nodes the springs
// become P^T m, and the pull towards the fixed values P^T b, b_k the sum of the fixed neighbours
// of k. Fixing the coarse nodes near a boundary instead would make the boundary as thick as a
// coarse cell, so that a small hole looks much larger than it is and the coarse corrections
// are poor around it; the springs keep a boundary's weight where it is on every level, and no
// coarse problem can become singular.
void coarsen(const Level& fine, Level& coarse) {
  const std::array<double*, 2> out{coarse.spring, coarse.f};
  if (fine.fixed == nullptr) {
    const auto copy_rows = [&fine](std::size_t j, std::size_t first, std::size_t count,
                                   const std::array<double*, 2>& rows) {
      std::copy_n(fine.spring + j * fine.nx + first, count, rows[0]);
      std::copy_n(fine.f + j * fine.nx + first, count, rows[1]);
    };
    restrict_rows<2>(fine, coarse.nx, coarse.ny, copy_rows, out);
    return;
  }
  const auto boundary_rows = [&fine](std::size_t j, std::size_t first, std::size_t count,
                                     const std::array<double*, 2>& rows) {
    for (std::size_t i = first; i < first + count; ++i) {
      const std::size_t k = j * fine.nx + i;
      double stiffness = 0.0;
      double pull = 0.0;
      if (!fine.fixed[k]) {
        const auto add = [&](std::size_t m) {
          if (fine.fixed[m]) stiffness += 1.0, pull += fine.u[m];
        };
        if (i > 0) add(k - 1);
        if (i + 1 < fine.nx) add(k + 1);
        if (j > 0) add(k - fine.nx);
        if (j + 1 < fine.ny) add(k + fine.nx);
      }
      rows[0][i - first] = stiffness;
      rows[1][i - first] = pull;
    }
  };
  restrict_rows<2>(fine, coarse.nx, coarse.ny, boundary_rows, out);
}

// The bilinear interpolation of the coarse values at the free fine nodes, added to them or
// replacing them.
template <bool kAdd>
void prolong(const Level& coarse, const Level& fine) {
  const std::size_t cx = coarse.nx;
  const double* c = coarse.u;
  const bool finest = fine.fixed != nullptr;
  for (std::size_t j = 0; j < fine.ny; ++j) {
    const std::size_t j0 = j / 2 * cx;
    const std::size_t j1 = (j + 1) / 2 * cx;
    for (std::size_t i = 0; i < fine.nx; ++i) {
      const std::size_t k = j * fine.nx + i;
      if (finest && fine.fixed[k]) continue;
      const std::size_t i0 = i / 2;
      const std::size_t i1 = (i + 1) / 2;
      const double value = 0.25 * ((c[j0 + i0] + c[j0 + i1]) + (c[j1 + i0] + c[j1 + i1]));
      fine.u[k] = kAdd ? fine.u[k] + value : value;
    }
  }
}

// One multigrid cycle on `level`. The correction is solved for by two cycles on the coarser
// level (a W-cycle): with the simplified coarse operators a single one (a V-cycle) leaves
// several times the error around small holes, at two thirds of the cost. The work of a W-cycle
// is a bounded multiple of the finest level's only while each level has about a quarter of the
// nodes of the one above; on a grid only a few nodes high, where coarsening halves one axis
// alone, the problem is one-dimensional and a V-cycle serves.
void cycle(const std::vector<Level>& pyramid, std::size_t level) {
  const Level& here = pyramid[level];
  if (level + 1 == pyramid.size()) {
    for (int s = 0; s < kCoarsestCorrectionSweeps; ++s) relax(here);
    return;
  }
  for (int s = 0; s < kPreSweeps; ++s) relax(here);
  const Level& below = pyramid[level + 1];
  const auto residual = [&here](std::size_t j, std::size_t first, std::size_t count,
                                const std::array<double*, 1>& rows) {
    residual_row(here, j, first, count, rows[0]);
  };
  restrict_rows<1>(here, below.nx, below.ny, residual, {below.f});
  std::fill_n(below.u, below.nx * below.ny, 0.0);
  const bool both_axes = 3 * below.nx * below.ny <= here.nx * here.ny;
  const int coarse_cycles = both_axes ? kCoarseCycles : 1;
  for (int c = 0; c < coarse_cycles; ++c) cycle(pyramid, level + 1);
  prolong<true>(below, here);
  for (int s = 0; s < kPostSweeps; ++s) relax(here);
}

// Fills the free nodes of `u` (nx by ny nodes) with the harmonic interpolation of its fixed nodes
// by full multigrid: from the coarsest level up, each level starts from the interpolated
// solution of the level below and improves it by one cycle.
void solve_harmonic(std::size_t nx, std::size_t ny, double* u, const std::uint8_t* fixed,
                    double start_value) {
  std::vector<Level> pyramid{Level{nx, ny, u, fixed}};
  std::size_t coarse_nodes = 0;
  while (pyramid.back().nx > kCoarsestWidth || pyramid.back().ny > kCoarsestWidth) {
    Level coarse;
    coarse.nx = pyramid.back().nx / 2 + 1;
    coarse.ny = pyramid.back().ny / 2 + 1;
    coarse_nodes += coarse.nx * coarse.ny;
    pyramid.push_back(coarse);
  }
  // One allocation for every coarse array: large enough for huge pages, whose first touch costs
  // far less than that of the same memory in 4 KiB pages.
  LargeArray<double> storage(3 * coarse_nodes, 0.0);
  double* next = storage.data();
  for (std::size_t level = 1; level < pyramid.size(); ++level) {
    Level& coarse = pyramid[level];
    const std::size_t size = coarse.nx * coarse.ny;
    coarse.u = next;
    coarse.spring = next + size;
    coarse.f = next + 2 * size;
    next += 3 * size;
    coarsen(pyramid[level - 1], coarse);
  }

  const Level& coarsest = pyramid.back();
  for (std::size_t k = 0; k < coarsest.nx * coarsest.ny; ++k) {
    if (coarsest.fixed == nullptr || !coarsest.fixed[k]) coarsest.u[k] = start_value;
  }
  for (int s = 0; s < kCoarsestSweeps; ++s) relax(pyramid.back());
  for (std::size_t level = pyramid.size() - 1; level-- > 0;) {
    prolong<false>(pyramid[level + 1], pyramid[level]);
    cycle(pyramid, level);
  }
}

// Calls visit(i, j) for every cell (i, j) that the segment from (u0, v0) to (u1, v1), in cell
// units, passes through, from the first point's cell to the last point's (Amanatides-Woo). The
// step count is fixed by the two end cells, and an axis whose end is reached is never stepped
// again, so rounding in the crossing parameters can shift the path by a cell but never lose its
// end or run away.
template <typename Visit>
void walk_cells(double u0, double v0, double u1, double v1, std::size_t cells_x,
                std::size_t cells_y, Visit visit) {
  const auto cell_of = [](double u, std::size_t cells) {
    return static_cast<std::ptrdiff_t>(
        std::clamp(std::floor(u), 0.0, static_cast<double>(cells - 1)));
  };
  std::ptrdiff_t i = cell_of(u0, cells_x);
  std::ptrdiff_t j = cell_of(v0, cells_y);
  const std::ptrdiff_t i_end = cell_of(u1, cells_x);
  const std::ptrdiff_t j_end = cell_of(v1, cells_y);
  const std::ptrdiff_t di = i_end >= i ? 1 : -1;
  const std::ptrdiff_t dj = j_end >= j ? 1 : -1;
  const double du = u1 - u0;
  const double dv = v1 - v0;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  // Parameter along the segment (0 at the first point, 1 at the last) of the next crossing of a
  // vertical and of a horizontal grid line, and the parameter step between crossings.
  double next_u = i == i_end ? kNever : (static_cast<double>(di > 0 ? i + 1 : i) - u0) / du;
  double next_v = j == j_end ? kNever : (static_cast<double>(dj > 0 ? j + 1 : j) - v0) / dv;
  const double step_u = i == i_end ? kNever : static_cast<double>(di) / du;
  const double step_v = j == j_end ? kNever : static_cast<double>(dj) / dv;
  const std::ptrdiff_t steps = (i_end - i) * di + (j_end - j) * dj;
  visit(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
  for (std::ptrdiff_t s = 0; s < steps; ++s) {
    const bool along_u = j == j_end || (i != i_end && next_u < next_v);
    if (along_u) {
      i += di;
      next_u += step_u;
    } else {
      j += dj;
      next_v += step_v;
    }
    visit(static_cast<std::size_t>(i), static_cast<std::size_t>(j));
  }
}

using Edge = std::array<std::uint32_t, 2>;

double edge_length(std::span<const Point> points, const Edge& edge) {
  const Point& a = points[edge[0]];
  const Point& b = points[edge[1]];
  return std::hypot(b.x - a.x, b.y - a.y);
}

// What the grid's extent and cell depend on: the edges of positive length (edges of zero
// length request nothing).
struct BoundarySurvey {
  BoundingBox box{
      {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
      {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
  double shortest = std::numeric_limits<double>::infinity();
  double length_sum = 0.0;
  std::size_t edges = 0;
};

BoundarySurvey survey_boundary(std::span<const Point> points, std::span<const Edge> edges) {
  BoundarySurvey survey;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (const std::uint32_t v : edges[e]) {
      if (v >= points.size()) {
        throw Error(ErrorCode::kInvalidInput, "spacing grid: boundary edge " + std::to_string(e) +
                                                  " names vertex " + std::to_string(v) +
                                                  ", but there are " +
                                                  std::to_string(points.size()) + " points");
      }
      const Point& p = points[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        throw Error(ErrorCode::kInvalidInput, "spacing grid: boundary edge " + std::to_string(e) +
                                                  " has a non-finite vertex " + std::to_string(v) +
                                                  " " + format_point(p));
      }
    }
    const double length = edge_length(points, edges[e]);
    if (!(length > 0.0)) continue;
    for (const std::uint32_t v : edges[e]) {
      const Point& p = points[v];
      survey.box.min = {std::min(survey.box.min.x, p.x), std::min(survey.box.min.y, p.y)};
      survey.box.max = {std::max(survey.box.max.x, p.x), std::max(survey.box.max.y, p.y)};
    }
    survey.shortest = std::min(survey.shortest, length);
    survey.length_sum += length;
    ++survey.edges;
  }
  if (survey.edges == 0) {
    throw Error(ErrorCode::kInvalidInput, "spacing grid: none of the " +
                                              std::to_string(edges.size()) +
                                              " boundary edges has positive length");
  }
  return survey;
}

}  // namespace

SpacingGrid::SpacingGrid(std::span<const Point> points,
                         std::span<const std::array<std::uint32_t, 2>> boundary_edges,
                         const Options& options) {
  if (options.max_cells < kMinimumNodes) {
    throw Error(ErrorCode::kInvalidInput, "spacing grid: max_cells must be at least " +
                                              std::to_string(kMinimumNodes) + ", got " +
                                              std::to_string(options.max_cells));
  }
  const BoundarySurvey survey = survey_boundary(points, boundary_edges);
  const double width = survey.box.width();
  const double height = survey.box.height();

  const auto cap = static_cast<double>(options.max_cells);
  cell_ = survey.shortest;
  if (node_count(width, height, cell_) > cap) {
    // At twice the larger extent the grid has the minimum 3 x 3 nodes, within any valid cap.
    double low = survey.shortest;
    double high = 2.0 * std::max(width, height);
    for (int step = 0; step < kCellBisectionSteps; ++step) {
      const double middle = 0.5 * (low + high);
      if (node_count(width, height, middle) > cap) {
        low = middle;
      } else {
        high = middle;
      }
    }
    cell_ = high;
  }
  const double cells_x = cells_along(width, cell_);
  const double cells_y = cells_along(height, cell_);
  columns_ = static_cast<std::size_t>(cells_x) + 1;
  rows_ = static_cast<std::size_t>(cells_y) + 1;
  origin_ = {survey.box.min.x - 0.5 * (cells_x * cell_ - width),
             survey.box.min.y - 0.5 * (cells_y * cell_ - height)};

  // The requested edge length per node, turned into the requested area at the end.
  values_.assign(columns_ * rows_, std::numeric_limits<double>::infinity());
  LargeArray<std::uint8_t> fixed(columns_ * rows_, 0);
  for (const Edge& edge : boundary_edges) {
    const double length = edge_length(points, edge);
    if (!(length > 0.0)) continue;
    const auto fix = [&](std::size_t i, std::size_t j) {
      for (const std::size_t k : {j * columns_ + i, j * columns_ + i + 1, (j + 1) * columns_ + i,
                                  (j + 1) * columns_ + i + 1}) {
        values_[k] = std::min(values_[k], length);
        fixed[k] = 1;
      }
    };
    const Point& a = points[edge[0]];
    const Point& b = points[edge[1]];
    walk_cells((a.x - origin_.x) / cell_, (a.y - origin_.y) / cell_, (b.x - origin_.x) / cell_,
               (b.y - origin_.y) / cell_, columns_ - 1, rows_ - 1, fix);
  }

  // Only the coarsest level starts from this value, so that no node is ever left without one.
  solve_harmonic(columns_, rows_, values_.data(), fixed.data(),
                 survey.length_sum / static_cast<double>(survey.edges));
  for (double& value : values_) value *= kEquilateralArea * value;
}

double SpacingGrid::requested_area(const Point& p) const {
  if (values_.empty()) {
    throw Error(ErrorCode::kInternal,
                "requested_area of an empty spacing grid at " + format_point(p));
  }
  // Clamped into the grid; `!(u > 0)` also sends a NaN coordinate to the first cell instead of
  // into an undefined conversion.
  const auto locate = [this](double coordinate, double origin, std::size_t nodes, std::size_t& cell,
                             double& fraction) {
    const auto cells = static_cast<double>(nodes - 1);
    double u = (coordinate - origin) / cell_;
    if (!(u > 0.0)) u = 0.0;
    if (u > cells) u = cells;
    const double base = std::min(std::floor(u), cells - 1.0);
    cell = static_cast<std::size_t>(base);
    fraction = u - base;
  };
  std::size_t i = 0;
  std::size_t j = 0;
  double fu = 0.0;
  double fv = 0.0;
  locate(p.x, origin_.x, columns_, i, fu);
  locate(p.y, origin_.y, rows_, j, fv);
  const std::size_t k = j * columns_ + i;
  const double lower = values_[k] + fu * (values_[k + 1] - values_[k]);
  const double upper =
      values_[k + columns_] + fu * (values_[k + columns_ + 1] - values_[k + columns_]);
  return lower + fv * (upper - lower);
}

double SpacingGrid::requested_area(const Point& a, const Point& b, const Point& c) const {
  return requested_area(Point{(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0});
}

}  // namespace planemesh
