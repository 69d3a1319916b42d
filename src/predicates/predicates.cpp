// Slow paths of the predicates: rescaling into the exponent window, a compensated evaluation
// with an error bound of order eps^2 (which settles all but the exactly or almost exactly
// degenerate inputs), and exact expansion arithmetic for the rest.
//
// Error bounds use eps = 2^-53 and gamma_n = n eps / (1 - n eps): a value obtained from exact terms
// by any sequence of roundings in which each term takes part in at most n of them differs from the
// exact sum by at most gamma_n times the sum of the absolute values of the terms. Inside the
// exponent windows no operation overflows or underflows, so every rounding is relative.

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstddef>
#include <initializer_list>

#include "predicates/expansion.hpp"
#include "predicates/stages.hpp"

namespace planemesh::detail {
namespace {

constexpr double kEpsilonSquared = kEpsilon * kEpsilon;

// orient2d and dot_sign refinement. Split each exact coordinate difference as X + x' (X rounded,
// |x'| <= eps |X|). A product of two differences is X Y + (X y' + x' Y) + x' y', and X Y = P + p'
// exactly (two_product). The determinant is P -+ Q, split exactly as S + s' (two_sum), plus the
// rest s' + p' -+ q' + cross terms, plus the dropped x' y' terms. The terms of the rest add up to
// at most (4 + O(eps)) eps W, W = |P| + |Q|, and each takes part in at most four roundings, so
// the rest is evaluated within gamma_4 (4 + O(eps)) eps W; the dropped terms are at most eps^2 W.
// In all 17 eps^2 W + O(eps^3 W). The estimate S + rest is rounded once more, which keeps its
// sign; allowing for that and for the roundings of W and of the bound, 32 eps^2 fl(W) suffices.
constexpr double kProductPairRefinedFactor = 32.0 * kEpsilonSquared;

// incircle refinement. For each of a, b, c (relative to d), the lift and the minor are each an
// exact head plus a rest: the head is the rounded sum of the exact products of rounded
// differences, and the rest collects that rounding, the roundoffs of the products and, to first
// order, the tails of the differences. Let A be the lift and M the sum of the two absolute
// products of the minor, both over the rounded differences. The lift rest is at most 4 eps A and
// is evaluated within 13 eps^2 A (three roundings per term, plus the dropped squares of tails);
// the minor rest is at most 4 eps M, evaluated within 17 eps^2 M (four roundings, plus dropped
// products of tails). The term lift * minor is head * head, split exactly by two_product, plus
// head * rest + rest * head + rest * rest; the errors of the rests times the heads add
// 30 eps^2 A M. The heads of the three terms are summed exactly; all remaining parts add up to at
// most 11 eps P, P = sum of A M, with at most seven roundings each: 77 eps^2 P. Altogether
// 107 eps^2 P + O(eps^3 P). The permanent as computed is at least P (1 - eps)^7, and 256 eps^2
// covers that, the rounding of the bound, and the final rounding of the estimate.
constexpr double kIncircleRefinedFactor = 256.0 * kEpsilonSquared;

// An exact difference, split into the rounded value and the roundoff.
struct Difference {
  double head;
  double tail;
};

Difference difference(double a, double b) {
  const TwoTerm d = two_diff(a, b);
  return {d.high, d.low};
}

// The exact sign of a product, from the exact signs of its factors: the rounded difference of two
// doubles is zero exactly when they are equal and otherwise keeps the sign.
int product_sign(double factor1, double factor2) {
  return static_cast<int>(sign_of(factor1)) * static_cast<int>(sign_of(factor2));
}

Expansion<2> exact_product(double a, double b) {
  Expansion<2> product;
  assign(two_product(a, b), product);
  return product;
}

Expansion<2> exact_square(double a) {
  Expansion<2> square;
  assign(two_square(a), square);
  return square;
}

// p.x q.y - p.y q.x.
Expansion<4> cross_minor(const Point& p, const Point& q) {
  Expansion<2> negated = exact_product(p.y, q.x);
  negate(negated);
  Expansion<4> minor;
  add(exact_product(p.x, q.y), negated, minor);
  return minor;
}

// The orientation determinant of p, q, r as the sum of three minors, shortened for the products
// that follow.
Expansion<12> orientation(const Expansion<4>& pq, const Expansion<4>& qr, const Expansion<4>& rp) {
  Expansion<8> partial;
  add(pq, qr, partial);
  Expansion<12> total;
  add(partial, rp, total);
  compress(total);
  return total;
}

Expansion<4> negated(Expansion<4> e) {
  negate(e);
  return e;
}

Expansion<4> lift(const Point& p) {
  Expansion<4> sum;
  add(exact_square(p.x), exact_square(p.y), sum);
  compress(sum);
  return sum;
}

// First-order compensated evaluation of one lifted coordinate (x^2 + y^2) and one minor
// (x_j y_k - x_k y_j) of the incircle determinant, see kIncircleRefinedFactor.
struct RefinedLift {
  double head;
  double rest;
  double roundoff;  // sum of the magnitudes of every low part and tail: zero when exact
};

RefinedLift refined_lift(const Difference& x, const Difference& y) {
  const TwoTerm xx = two_square(x.head);
  const TwoTerm yy = two_square(y.head);
  const TwoTerm sum = two_sum(xx.high, yy.high);
  const double rest = (sum.low + (xx.low + yy.low)) + 2.0 * (x.head * x.tail + y.head * y.tail);
  const double roundoff =
      std::abs(sum.low) + std::abs(xx.low) + std::abs(yy.low) + std::abs(x.tail) + std::abs(y.tail);
  return {sum.high, rest, roundoff};
}

struct RefinedMinor {
  double head;
  double rest;
  double magnitude;  // |first product| + |second product| as rounded, for the permanent
  double roundoff;
};

RefinedMinor refined_minor(const Difference& xj, const Difference& yk, const Difference& xk,
                           const Difference& yj) {
  const TwoTerm first = two_product(xj.head, yk.head);
  const TwoTerm second = two_product(xk.head, yj.head);
  const TwoTerm head = two_diff(first.high, second.high);
  const double rest =
      (head.low + (first.low - second.low)) +
      ((xj.head * yk.tail + xj.tail * yk.head) - (xk.head * yj.tail + xk.tail * yj.head));
  const double roundoff = std::abs(head.low) + std::abs(first.low) + std::abs(second.low) +
                          std::abs(xj.tail) + std::abs(yk.tail) + std::abs(xk.tail) +
                          std::abs(yj.tail);
  return {head.high, rest, std::abs(first.high) + std::abs(second.high), roundoff};
}

struct RefinedTerm {
  double head;
  double rest;
  double magnitude;
  double roundoff;
};

RefinedTerm refined_term(const RefinedLift& lift, const RefinedMinor& minor) {
  const TwoTerm head = two_product(lift.head, minor.head);
  const double rest =
      head.low + ((lift.head * minor.rest + lift.rest * minor.head) + lift.rest * minor.rest);
  return {head.high, rest, lift.head * minor.magnitude,
          std::abs(head.low) + lift.roundoff + minor.roundoff};
}

// The 3x3 determinant of the offsets of a, b, c from d when all of them are exact doubles, as in
// integer and most grid inputs: every factor is then a single double and the expansions stay
// short.
Sign incircle_of_exact_offsets(const Point& a, const Point& b, const Point& c) {
  const auto term = [](const Point& p, const Point& q, const Point& r, Expansion<32>& product) {
    Expansion<4> minor = cross_minor(q, r);
    compress(minor);
    multiply(minor, lift(p), product);
  };
  Expansion<32> a_term;
  Expansion<32> b_term;
  Expansion<32> c_term;
  term(a, b, c, a_term);
  term(b, c, a, b_term);
  term(c, a, b, c_term);
  Expansion<64> ab_terms;
  add(a_term, b_term, ab_terms);
  Expansion<96> total;
  add(ab_terms, c_term, total);
  return sign_of(total);
}

// The 4x4 determinant |x y x^2+y^2 1| of a, b, c, d (equal to the 3x3 determinant of differences
// from d) expanded along the lifted column:
// lift(a) O(b,c,d) - lift(b) O(a,c,d) + lift(c) O(a,b,d) - lift(d) O(a,b,c),
// with O the orientation determinant. Working with the coordinates keeps every factor a single
// double, and compressing the orientations and lifts keeps the products short.
Sign incircle_of_coordinates(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Expansion<4> ab = cross_minor(a, b);
  const Expansion<4> bc = cross_minor(b, c);
  const Expansion<4> cd = cross_minor(c, d);
  const Expansion<4> da = cross_minor(d, a);
  const Expansion<4> ac = cross_minor(a, c);
  const Expansion<4> bd = cross_minor(b, d);

  Expansion<96> a_term;
  multiply(orientation(bc, cd, negated(bd)), lift(a), a_term);
  Expansion<96> b_term;
  multiply(orientation(ac, cd, da), lift(b), b_term);
  negate(b_term);
  Expansion<96> c_term;
  multiply(orientation(ab, bd, da), lift(c), c_term);
  Expansion<96> d_term;
  multiply(orientation(ab, bc, negated(ac)), lift(d), d_term);
  negate(d_term);

  Expansion<192> ab_terms;
  add(a_term, b_term, ab_terms);
  Expansion<192> cd_terms;
  add(c_term, d_term, cd_terms);
  Expansion<384> total;
  add(ab_terms, cd_terms, total);
  return sign_of(total);
}

}  // namespace

template <std::size_t Count>
void fit_into_window(std::array<Point, Count>& points, const ExponentWindow& window) {
  const auto outside = [&window](double coordinate) {
    const double magnitude = std::abs(coordinate);
    return magnitude >= window.magnitude_limit ||
           (magnitude < window.smallest_magnitude && magnitude != 0.0);
  };
  if (std::none_of(points.begin(), points.end(),
                   [&](const Point& p) { return outside(p.x) || outside(p.y); })) {
    return;
  }
  int largest_exponent = INT_MIN;
  for (const Point& p : points) {
    for (const double coordinate : {p.x, p.y}) {
      if (coordinate != 0.0 && std::isfinite(coordinate)) {
        largest_exponent = std::max(largest_exponent, std::ilogb(coordinate));
      }
    }
  }
  if (largest_exponent == INT_MIN) return;
  const int shift = window.highest_exponent - largest_exponent;
  for (Point& p : points) {
    p.x = std::ldexp(p.x, shift);
    p.y = std::ldexp(p.y, shift);
  }
}

template void fit_into_window(std::array<Point, 3>&, const ExponentWindow&);
template void fit_into_window(std::array<Point, 4>&, const ExponentWindow&);
template void fit_into_window(std::array<Point, 6>&, const ExponentWindow&);

Refinement orient2d_refinement(const Point& a, const Point& b, const Point& c) {
  const Difference acx = difference(a.x, c.x);
  const Difference bcy = difference(b.y, c.y);
  const Difference acy = difference(a.y, c.y);
  const Difference bcx = difference(b.x, c.x);
  const TwoTerm left = two_product(acx.head, bcy.head);
  const TwoTerm right = two_product(acy.head, bcx.head);
  const TwoTerm head = two_diff(left.high, right.high);
  const double rest =
      (head.low + (left.low - right.low)) +
      ((acx.head * bcy.tail + acx.tail * bcy.head) - (acy.head * bcx.tail + acy.tail * bcx.head));
  const double roundoff = std::abs(head.low) + std::abs(left.low) + std::abs(right.low) +
                          std::abs(acx.tail) + std::abs(bcy.tail) + std::abs(acy.tail) +
                          std::abs(bcx.tail);
  return {head.high + rest,
          kProductPairRefinedFactor * (std::abs(left.high) + std::abs(right.high)),
          roundoff == 0.0};
}

Refinement dot_refinement(const Point& a, const Point& apex, const Point& b) {
  const Difference ax = difference(a.x, apex.x);
  const Difference bx = difference(b.x, apex.x);
  const Difference ay = difference(a.y, apex.y);
  const Difference by = difference(b.y, apex.y);
  const TwoTerm along_x = two_product(ax.head, bx.head);
  const TwoTerm along_y = two_product(ay.head, by.head);
  const TwoTerm head = two_sum(along_x.high, along_y.high);
  const double rest =
      (head.low + (along_x.low + along_y.low)) +
      ((ax.head * bx.tail + ax.tail * bx.head) + (ay.head * by.tail + ay.tail * by.head));
  const double roundoff = std::abs(head.low) + std::abs(along_x.low) + std::abs(along_y.low) +
                          std::abs(ax.tail) + std::abs(bx.tail) + std::abs(ay.tail) +
                          std::abs(by.tail);
  return {head.high + rest,
          kProductPairRefinedFactor * (std::abs(along_x.high) + std::abs(along_y.high)),
          roundoff == 0.0};
}

Refinement incircle_refinement(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Difference adx = difference(a.x, d.x);
  const Difference ady = difference(a.y, d.y);
  const Difference bdx = difference(b.x, d.x);
  const Difference bdy = difference(b.y, d.y);
  const Difference cdx = difference(c.x, d.x);
  const Difference cdy = difference(c.y, d.y);

  const RefinedTerm a_term =
      refined_term(refined_lift(adx, ady), refined_minor(bdx, cdy, cdx, bdy));
  const RefinedTerm b_term =
      refined_term(refined_lift(bdx, bdy), refined_minor(cdx, ady, adx, cdy));
  const RefinedTerm c_term =
      refined_term(refined_lift(cdx, cdy), refined_minor(adx, bdy, bdx, ady));

  const TwoTerm partial = two_sum(a_term.head, b_term.head);
  const TwoTerm total = two_sum(partial.high, c_term.head);
  const double rest = (partial.low + total.low) + ((a_term.rest + b_term.rest) + c_term.rest);
  const double permanent = (a_term.magnitude + b_term.magnitude) + c_term.magnitude;
  const double roundoff = std::abs(partial.low) + std::abs(total.low) + a_term.roundoff +
                          b_term.roundoff + c_term.roundoff;
  return {total.high + rest, kIncircleRefinedFactor * permanent, roundoff == 0.0};
}

// a.x b.y - a.y b.x + b.x c.y - b.y c.x + c.x a.y - c.y a.x: the orientation determinant expanded
// in the coordinates themselves, which needs no exact differences.
Sign orient2d_exact(const Point& a, const Point& b, const Point& c) {
  Expansion<8> partial;
  add(cross_minor(a, b), cross_minor(b, c), partial);
  Expansion<12> total;
  add(partial, cross_minor(c, a), total);
  return sign_of(total);
}

// (a.x - p.x)(b.x - p.x) = a.x b.x - a.x p.x - b.x p.x + p.x^2 on each axis.
Sign dot_exact(const Point& a, const Point& apex, const Point& b) {
  const auto axis = [](double from_a, double from_b, double at_apex, Expansion<8>& sum) {
    Expansion<2> cross_a = exact_product(from_a, at_apex);
    Expansion<2> cross_b = exact_product(from_b, at_apex);
    negate(cross_a);
    negate(cross_b);
    Expansion<4> positive;
    add(exact_product(from_a, from_b), exact_square(at_apex), positive);
    Expansion<4> negative;
    add(cross_a, cross_b, negative);
    add(positive, negative, sum);
  };
  Expansion<8> along_x;
  Expansion<8> along_y;
  axis(a.x, b.x, apex.x, along_x);
  axis(a.y, b.y, apex.y, along_y);
  Expansion<16> total;
  add(along_x, along_y, total);
  return sign_of(total);
}

Sign incircle_exact(const Point& a, const Point& b, const Point& c, const Point& d) {
  const auto offset = [&d](const Point& p, bool& exact) {
    const TwoTerm dx = two_diff(p.x, d.x);
    const TwoTerm dy = two_diff(p.y, d.y);
    exact = exact && dx.low == 0.0 && dy.low == 0.0;
    return Point{dx.high, dy.high};
  };
  bool exact = true;
  const Point ad = offset(a, exact);
  const Point bd = offset(b, exact);
  const Point cd = offset(c, exact);
  return exact ? incircle_of_exact_offsets(ad, bd, cd) : incircle_of_coordinates(a, b, c, d);
}

Sign orient2d_slow(const Point& a, const Point& b, const Point& c) noexcept {
  // When one product is exactly zero or the two have opposite signs, the signs alone decide; this
  // settles axis-parallel collinear points without arithmetic.
  const int left = product_sign(a.x - c.x, b.y - c.y);
  const int right = product_sign(a.y - c.y, b.x - c.x);
  if (left != right || left == 0) return sign_of(static_cast<double>(left - right));

  std::array<Point, 3> points{a, b, c};
  fit_into_window(points, kQuadraticWindow);
  const Refinement refined = orient2d_refinement(points[0], points[1], points[2]);
  if (refined.exact || std::abs(refined.estimate) > refined.error_bound) {
    return sign_of(refined.estimate);
  }
  return orient2d_exact(points[0], points[1], points[2]);
}

Sign dot_sign_slow(const Point& a, const Point& apex, const Point& b) noexcept {
  const int along_x = product_sign(a.x - apex.x, b.x - apex.x);
  const int along_y = product_sign(a.y - apex.y, b.y - apex.y);
  if (along_x != -along_y || along_x == 0) return sign_of(static_cast<double>(along_x + along_y));

  std::array<Point, 3> points{a, apex, b};
  fit_into_window(points, kQuadraticWindow);
  const Refinement refined = dot_refinement(points[0], points[1], points[2]);
  if (refined.exact || std::abs(refined.estimate) > refined.error_bound) {
    return sign_of(refined.estimate);
  }
  return dot_exact(points[0], points[1], points[2]);
}

Sign incircle_slow(const Point& a, const Point& b, const Point& c, const Point& d) noexcept {
  std::array<Point, 4> points{a, b, c, d};
  fit_into_window(points, kQuarticWindow);
  const Refinement refined = incircle_refinement(points[0], points[1], points[2], points[3]);
  if (refined.exact || std::abs(refined.estimate) > refined.error_bound) {
    return sign_of(refined.estimate);
  }
  return incircle_exact(points[0], points[1], points[2], points[3]);
}

}  // namespace planemesh::detail
