// The stages behind the slow paths of the predicates, exposed separately so that tests can check
// each one on its own. The refinement and exact stages require their points to lie in the
// exponent window of their degree (see fit_into_window); the slow paths rescale them first.
#pragma once

#include <array>
#include <cstddef>

#include "planemesh/geometry.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh::detail {

// The exponents (as std::ilogb returns them) that nonzero coordinates may have for a determinant
// of one degree to be evaluated without overflow or harmful underflow.
//
// All coordinates in the window are integer multiples of 2^(lowest_exponent - 52), so every value
// of degree k computed from them, exact or rounded, is a multiple of 2^(k (lowest_exponent - 52));
// the windows keep that grid above 2^-910, so nonzero values stay normal and even the smallest
// error bounds (2^-101 times such a value) do not underflow. At the top, the largest
// intermediate values (below 2^(4 (highest_exponent + 1) + 9) for incircle and
// 2^(2 (highest_exponent + 1) + 4) for the others), and the factors multiplied by the splitting
// constant 2^27 + 1, stay well below the overflow threshold.
struct ExponentWindow {
  int lowest_exponent;
  int highest_exponent;
  double smallest_magnitude;  // 2^lowest_exponent
  double magnitude_limit;     // 2^(highest_exponent + 1)
};

inline constexpr ExponentWindow kQuadraticWindow{-400, 500, 0x1p-400, 0x1p501};
inline constexpr ExponentWindow kQuarticWindow{-175, 250, 0x1p-175, 0x1p251};

// Multiplies every coordinate by one power of two so that the largest nonzero magnitude has the
// highest exponent of the window, when some coordinate lies outside the window. Signs of the
// predicates do not change; the points end up inside the window unless their magnitudes spread
// over more than highest_exponent - lowest_exponent binades.
template <std::size_t Count>
void fit_into_window(std::array<Point, Count>& points, const ExponentWindow& window);

// An estimate of a determinant and a bound on its error: when |estimate| > error_bound, the sign
// of the estimate is the sign of the exact determinant. Accurate to about 2^-100 relative to the
// sum of the absolute values of the determinant's terms.
//
// `exact` says that no step rounded: the differences had no tails and every error-free
// transformation left a zero low part, so the estimate is the determinant itself, zero included.
// Inputs on a binary grid with few bits (the cocircular and collinear cases of grids) end here
// instead of in the expansion arithmetic.
struct Refinement {
  double estimate;
  double error_bound;
  bool exact;
};

[[nodiscard]] Refinement orient2d_refinement(const Point& a, const Point& b, const Point& c);
[[nodiscard]] Refinement dot_refinement(const Point& a, const Point& apex, const Point& b);
[[nodiscard]] Refinement incircle_refinement(const Point& a, const Point& b, const Point& c,
                                             const Point& d);

// Signs from the exact value of the determinant as an expansion. incircle_exact works on the
// offsets from d when they are all exact and on the coordinates otherwise.
[[nodiscard]] Sign orient2d_exact(const Point& a, const Point& b, const Point& c);
[[nodiscard]] Sign dot_exact(const Point& a, const Point& apex, const Point& b);
[[nodiscard]] Sign incircle_exact(const Point& a, const Point& b, const Point& c, const Point& d);

}  // namespace planemesh::detail
