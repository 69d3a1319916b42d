// The exact predicates against an independent rational reference (GMP mpq_class) on millions of
// inputs: random, nearly and exactly degenerate, extreme and mixed magnitudes, large offsets and
// the classroom grids of Kettner et al.; the stages of the slow paths on their own, including the
// error bounds of both floating-point stages; and the symmetries of the determinants.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "planemesh/predicates.hpp"
#include "predicates/stages.hpp"

namespace planemesh {
namespace {

// AddressSanitizer makes the rational reference several times slower; the inputs are the same
// kinds, only fewer of each.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kCountDivisor = 8;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kCountDivisor = 8;
#else
constexpr int kCountDivisor = 1;
#endif
#else
constexpr int kCountDivisor = 1;
#endif

int scaled_count(int count) {
  return std::max(1, count / kCountDivisor);
}

// ---- Rational reference -------------------------------------------------------------------

mpq_class orient2d_value(const Point& a, const Point& b, const Point& c) {
  const mpq_class acx = mpq_class(a.x) - mpq_class(c.x);
  const mpq_class acy = mpq_class(a.y) - mpq_class(c.y);
  const mpq_class bcx = mpq_class(b.x) - mpq_class(c.x);
  const mpq_class bcy = mpq_class(b.y) - mpq_class(c.y);
  return acx * bcy - acy * bcx;
}

mpq_class dot_value(const Point& a, const Point& apex, const Point& b) {
  const mpq_class px(apex.x);
  const mpq_class py(apex.y);
  return (mpq_class(a.x) - px) * (mpq_class(b.x) - px) +
         (mpq_class(a.y) - py) * (mpq_class(b.y) - py);
}

mpq_class incircle_value(const Point& a, const Point& b, const Point& c, const Point& d) {
  const mpq_class dx(d.x);
  const mpq_class dy(d.y);
  const mpq_class adx = mpq_class(a.x) - dx;
  const mpq_class ady = mpq_class(a.y) - dy;
  const mpq_class bdx = mpq_class(b.x) - dx;
  const mpq_class bdy = mpq_class(b.y) - dy;
  const mpq_class cdx = mpq_class(c.x) - dx;
  const mpq_class cdy = mpq_class(c.y) - dy;
  const mpq_class alift = adx * adx + ady * ady;
  const mpq_class blift = bdx * bdx + bdy * bdy;
  const mpq_class clift = cdx * cdx + cdy * cdy;
  return alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
         clift * (adx * bdy - bdx * ady);
}

Sign sign_of(const mpq_class& value) {
  return static_cast<Sign>(sgn(value));
}

std::string describe(const Point& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%a, %a)", p.x, p.y);
  return text;
}

// ---- Tallies ----------------------------------------------------------------------------------

// Counts inputs and mismatches and reports the first few mismatches in full (hexadecimal
// coordinates reproduce them exactly).
class Tally {
 public:
  explicit Tally(std::string name) : name_(std::move(name)) {}
  Tally(const Tally&) = delete;
  Tally& operator=(const Tally&) = delete;
  ~Tally() {
    std::printf("[ counts   ] %s: %ld inputs, %ld mismatches\n", name_.c_str(), inputs_,
                mismatches_);
    EXPECT_EQ(mismatches_, 0) << name_;
    EXPECT_GT(inputs_, 0) << name_;
  }

  template <typename Details>
  void record(bool matches, const Details& details) {
    ++inputs_;
    if (matches) return;
    if (++mismatches_ <= 5) ADD_FAILURE() << name_ << ": " << details();
  }

 private:
  std::string name_;
  long inputs_ = 0;
  long mismatches_ = 0;
};

void check_orient2d(Tally& tally, const Point& a, const Point& b, const Point& c) {
  const Sign expected = sign_of(orient2d_value(a, b, c));
  const Sign actual = orient2d(a, b, c);
  tally.record(actual == expected, [&] {
    return "orient2d" + describe(a) + describe(b) + describe(c) + " gave " +
           std::to_string(static_cast<int>(actual)) + ", exact " +
           std::to_string(static_cast<int>(expected));
  });
}

void check_dot_sign(Tally& tally, const Point& a, const Point& apex, const Point& b) {
  const Sign expected = sign_of(dot_value(a, apex, b));
  const Sign actual = dot_sign(a, apex, b);
  tally.record(actual == expected, [&] {
    return "dot_sign" + describe(a) + describe(apex) + describe(b) + " gave " +
           std::to_string(static_cast<int>(actual)) + ", exact " +
           std::to_string(static_cast<int>(expected));
  });
}

void check_incircle(Tally& tally, const Point& a, const Point& b, const Point& c, const Point& d) {
  const Sign expected = sign_of(incircle_value(a, b, c, d));
  const Sign actual = incircle(a, b, c, d);
  tally.record(actual == expected, [&] {
    return "incircle" + describe(a) + describe(b) + describe(c) + describe(d) + " gave " +
           std::to_string(static_cast<int>(actual)) + ", exact " +
           std::to_string(static_cast<int>(expected));
  });
}

// ---- Generators ---------------------------------------------------------------------------

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : engine_(seed) {}

  double uniform(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(engine_);
  }
  int integer(int low, int high) { return std::uniform_int_distribution<int>(low, high)(engine_); }
  bool coin() { return integer(0, 1) == 1; }

  Point point(double centre_x, double centre_y, double half_extent) {
    return {centre_x + uniform(-half_extent, half_extent),
            centre_y + uniform(-half_extent, half_extent)};
  }

  // x moved by a few units in the last place.
  double nudge(double x, int max_steps) {
    const int steps = integer(-max_steps, max_steps);
    const double toward = steps > 0 ? std::numeric_limits<double>::infinity()
                                    : -std::numeric_limits<double>::infinity();
    for (int i = 0; i < std::abs(steps); ++i) x = std::nextafter(x, toward);
    return x;
  }
  Point nudge(const Point& p, int max_steps) {
    return {nudge(p.x, max_steps), nudge(p.y, max_steps)};
  }

  // A mantissa in [1, 10) times 10^exponent with a random sign and exponent in [-spread, spread].
  double mixed_magnitude(int spread) {
    const double value = uniform(1.0, 10.0) * std::pow(10.0, integer(-spread, spread));
    return coin() ? value : -value;
  }

 private:
  std::mt19937_64 engine_;
};

// c on the line through a and b, rounded, then nudged by a few ulps.
std::array<Point, 3> nearly_collinear(Generator& g, double centre, double extent) {
  const Point a = g.point(centre, centre, extent);
  const Point b = g.point(centre, centre, extent);
  const double t = g.uniform(-0.5, 1.5);
  const Point on_line{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  return {a, b, g.nudge(on_line, 3)};
}

// b on the line through the apex perpendicular to apex-a, rounded, then nudged.
std::array<Point, 3> nearly_right(Generator& g, double centre, double extent) {
  const Point apex = g.point(centre, centre, extent);
  const Point a = g.point(centre, centre, extent);
  const double t = g.uniform(-1.0, 1.0);
  const Point b{apex.x - t * (a.y - apex.y), apex.y + t * (a.x - apex.x)};
  return {a, apex, g.nudge(b, 3)};
}

// Four points on a circle rounded to doubles, the last one nudged (or not) by a few ulps.
std::array<Point, 4> nearly_cocircular(Generator& g, double centre, double extent) {
  const Point middle = g.point(centre, centre, extent);
  const double radius = extent * g.uniform(0.05, 1.0);
  std::array<Point, 4> points;
  for (Point& p : points) {
    const double angle = g.uniform(0.0, 6.283185307179586);
    p = {middle.x + radius * std::cos(angle), middle.y + radius * std::sin(angle)};
  }
  points[3] = g.nudge(points[3], 2);
  return points;
}

// ---- Random inputs ------------------------------------------------------------------------

TEST(Predicates, RandomUniformInputs) {
  Generator g(1);
  Tally orient_tally("orient2d uniform");
  Tally dot_tally("dot_sign uniform");
  Tally incircle_tally("incircle uniform");
  for (int i = 0; i < scaled_count(200000); ++i) {
    const Point a = g.point(0, 0, 1), b = g.point(0, 0, 1), c = g.point(0, 0, 1);
    const Point d = g.point(0, 0, 1);
    check_orient2d(orient_tally, a, b, c);
    check_dot_sign(dot_tally, a, b, c);
    check_incircle(incircle_tally, a, b, c, d);
  }
}

// ---- Nearly degenerate inputs -------------------------------------------------------------

TEST(Predicates, NearlyCollinearPoints) {
  Generator g(2);
  Tally tally("orient2d nearly collinear");
  for (const double extent : {1.0, 1e-3, 1e5}) {
    for (int i = 0; i < scaled_count(250000); ++i) {
      const auto [a, b, c] = nearly_collinear(g, 0.0, extent);
      check_orient2d(tally, a, b, c);
      check_orient2d(tally, c, a, b);
    }
  }
}

TEST(Predicates, NearlyRightAngles) {
  Generator g(3);
  Tally tally("dot_sign nearly right");
  for (const double extent : {1.0, 1e-3, 1e5}) {
    for (int i = 0; i < scaled_count(200000); ++i) {
      const auto [a, apex, b] = nearly_right(g, 0.0, extent);
      check_dot_sign(tally, a, apex, b);
    }
  }
}

TEST(Predicates, NearlyCocircularPoints) {
  Generator g(4);
  Tally tally("incircle nearly cocircular");
  for (const double extent : {1.0, 1e-3, 1e5}) {
    for (int i = 0; i < scaled_count(70000); ++i) {
      const auto [a, b, c, d] = nearly_cocircular(g, 0.0, extent);
      check_incircle(tally, a, b, c, d);
      check_incircle(tally, d, a, b, c);
    }
  }
}

// ---- Exactly degenerate inputs ------------------------------------------------------------

TEST(Predicates, IntegerGridsAreExactlyDegenerateOften) {
  Generator g(5);
  Tally orient_tally("orient2d integer grid");
  Tally dot_tally("dot_sign integer grid");
  Tally incircle_tally("incircle integer grid");
  long zeros = 0;
  for (int i = 0; i < scaled_count(100000); ++i) {
    std::array<Point, 4> p;
    for (Point& q : p) {
      q = {static_cast<double>(g.integer(-6, 6)), static_cast<double>(g.integer(-6, 6))};
    }
    check_orient2d(orient_tally, p[0], p[1], p[2]);
    check_dot_sign(dot_tally, p[0], p[1], p[2]);
    check_incircle(incircle_tally, p[0], p[1], p[2], p[3]);
    zeros += incircle(p[0], p[1], p[2], p[3]) == Sign::kZero;
  }
  EXPECT_GT(zeros, scaled_count(100000) / 50);
}

// Points on integer circles (x - cx)^2 + (y - cy)^2 = 25 k^2 and on integer lines.
TEST(Predicates, IntegerCirclesAndLinesGiveZero) {
  Generator g(6);
  Tally tally("exactly degenerate integer circles and lines");
  // The twelve integer points of the circle of radius 5 about the origin.
  constexpr std::array<int, 12> kFiveX{5, 4, 3, 0, -3, -4, -5, -4, -3, 0, 3, 4};
  constexpr std::array<int, 12> kFiveY{0, 3, 4, 5, 4, 3, 0, -3, -4, -5, -4, -3};
  for (int i = 0; i < scaled_count(60000); ++i) {
    const double k = g.integer(1, 1000);
    const double cx = g.integer(-1000000, 1000000);
    const double cy = g.integer(-1000000, 1000000);
    std::array<Point, 4> p;
    for (Point& q : p) {
      const int index = g.integer(0, 11);
      q = {cx + k * kFiveX[index], cy + k * kFiveY[index]};
    }
    check_incircle(tally, p[0], p[1], p[2], p[3]);
    const double dx = g.integer(-1000, 1000), dy = g.integer(-1000, 1000);
    const int s = g.integer(-50, 50), t = g.integer(-50, 50), r = g.integer(-50, 50);
    const Point on1{cx + s * dx, cy + s * dy};
    const Point on2{cx + t * dx, cy + t * dy};
    check_orient2d(tally, Point{cx, cy}, on1, on2);
    check_orient2d(tally, Point{cx + s * dx, cy}, Point{cx + t * dx, cy}, Point{cx + r * dx, cy});
    check_dot_sign(tally, on1, Point{cx, cy}, Point{cx - s * dy, cy + s * dx});
  }
}

// Exact degeneracies whose coordinate differences are not representable, so the slow path has to
// go all the way: rectangle corners (always cocircular), points on y = 2^k x.
TEST(Predicates, DegenerateWithInexactDifferences) {
  Generator g(7);
  Tally tally("exactly degenerate, inexact differences");
  for (int i = 0; i < scaled_count(80000); ++i) {
    const double x1 = g.uniform(-1, 1), x2 = g.uniform(-1, 1) * 1e3;
    const double y1 = g.uniform(-1, 1) * 1e-2, y2 = g.uniform(-1, 1);
    std::array<Point, 4> corners{Point{x1, y1}, Point{x2, y1}, Point{x2, y2}, Point{x1, y2}};
    std::shuffle(corners.begin(), corners.end(), std::mt19937(static_cast<unsigned>(i)));
    check_incircle(tally, corners[0], corners[1], corners[2], corners[3]);
    const double slope = std::ldexp(1.0, g.integer(-3, 3));
    const double t1 = g.uniform(-1, 1), t2 = g.uniform(-1, 1) * 1e7, t3 = g.uniform(-1, 1) * 1e-7;
    check_orient2d(tally, Point{t1, slope * t1}, Point{t2, slope * t2}, Point{t3, slope * t3});
    check_dot_sign(tally, Point{t1, slope * t1}, Point{0, 0}, Point{-slope * t2, t2});
  }
}

// Kettner, Mehlhorn, Pion, Schirra, Yap, "Classroom examples of robustness problems in geometric
// computations": p on a 256 x 256 grid of ulp steps from a base point, against two fixed points
// nearly (or exactly) on a line through it. Also a circle and a right angle through the grid.
TEST(Predicates, ClassroomGrids) {
  struct Setting {
    Point base, q, r;
  };
  const std::array<Setting, 3> settings{{
      {{0.5, 0.5}, {12, 12}, {24, 24}},
      {{0.50000000000002531, 0.5000000000000171},
       {17.300000000000001, 17.300000000000001},
       {24.000000000000005, 24.0000000000000053}},
      {{0.5, 0.5}, {8.8000000000000007, 7.8000000000000007}, {12.1, 12.1}},
  }};
  Tally orient_tally("orient2d classroom grids");
  Tally incircle_tally("incircle classroom grids");
  Tally dot_tally("dot_sign classroom grids");
  const int steps = kCountDivisor == 1 ? 256 : 96;
  for (const Setting& s : settings) {
    for (int i = 0; i < steps; ++i) {
      for (int j = 0; j < steps; ++j) {
        const Point p{s.base.x + i * 0x1p-53, s.base.y + j * 0x1p-53};
        check_orient2d(orient_tally, p, s.q, s.r);
        check_orient2d(orient_tally, s.q, s.r, p);
        // The rectangle spanned by the base point and its reflection through q is exactly
        // cocircular, and p scans the neighbourhood of its base corner (a quarter of the grid
        // is enough; these references cost more).
        if (i >= steps / 2 || j >= steps / 2) continue;
        const Point far{2 * s.q.x - s.base.x, 2 * s.q.y - s.base.y};
        const Point beside{far.x, s.base.y}, above{s.base.x, far.y};
        check_incircle(incircle_tally, beside, far, above, p);
        check_dot_sign(dot_tally, beside, p, above);
        const Point turned{s.base.x - (s.q.y - s.base.y), s.base.y + (s.q.x - s.base.x)};
        check_dot_sign(dot_tally, s.q, p, turned);
      }
    }
  }
}

// ---- Magnitudes and offsets ---------------------------------------------------------------

// Nearly degenerate configurations multiplied by a factor (rounding again), at magnitudes where
// the degree-4 incircle terms overflow or underflow in plain double arithmetic.
TEST(Predicates, HugeAndTinyMagnitudes) {
  Generator g(8);
  Tally tally("huge and tiny magnitudes");
  for (const double factor : {1e150, 1e-150, 1e300, 1e-300, 0x1p-1040, 0x1p900}) {
    const auto scale = [factor](Point p) { return Point{p.x * factor, p.y * factor}; };
    for (int i = 0; i < scaled_count(8000); ++i) {
      const auto [a, b, c] = nearly_collinear(g, 0.0, 1.0);
      check_orient2d(tally, scale(a), scale(b), scale(c));
      const auto [u, apex, v] = nearly_right(g, 0.0, 1.0);
      check_dot_sign(tally, scale(u), scale(apex), scale(v));
      const auto [p, q, r, s] = nearly_cocircular(g, 0.0, 1.0);
      check_incircle(tally, scale(p), scale(q), scale(r), scale(s));
      check_orient2d(tally, g.nudge(scale(a), 2), g.nudge(scale(b), 2), g.nudge(scale(c), 2));
      check_incircle(tally, g.point(0, 0, factor), g.point(0, 0, factor), g.point(0, 0, factor),
                     g.point(0, 0, factor));
      // Exact degeneracies survive the scaling: rectangles stay rectangles, and y = 2x stays
      // exact because doubling commutes with rounding.
      const double x1 = g.uniform(-1, 1) * factor, x2 = g.uniform(-1, 1) * factor;
      const double y1 = g.uniform(-1, 1) * factor, y2 = g.uniform(-1, 1) * factor;
      check_incircle(tally, Point{x1, y1}, Point{x2, y1}, Point{x2, y2}, Point{x1, y2});
      check_orient2d(tally, Point{x1, 2 * x1}, Point{x2, 2 * x2}, Point{y1, 2 * y1});
    }
  }
}

// Coordinates whose magnitudes spread over the documented range: up to 10^260 for orient2d and
// dot_sign (below 2^900), 10^120 for incircle (below 2^425).
TEST(Predicates, MixedMagnitudes) {
  Generator g(9);
  Tally tally("mixed magnitudes");
  const auto mixed = [&g](int spread) {
    return Point{g.mixed_magnitude(spread), g.mixed_magnitude(spread)};
  };
  for (int i = 0; i < scaled_count(30000); ++i) {
    check_orient2d(tally, mixed(130), mixed(130), mixed(130));
    check_dot_sign(tally, mixed(130), mixed(130), mixed(130));
    check_incircle(tally, mixed(60), mixed(60), mixed(60), mixed(60));
    // Nearly collinear through a point and its multiple by 2^-400; nearly the centre of a circle
    // 10^50 times larger than the point.
    const Point a = mixed(20);
    const Point b{a.x * 0x1p-400, a.y * 0x1p-400};
    const double t = g.uniform(-2, 2);
    const Point c = g.nudge(Point{b.x + t * (a.x - b.x), b.y + t * (a.y - b.y)}, 2);
    check_orient2d(tally, a, b, c);
    const Point big{a.x * 1e-70, a.y * 1e-70};
    const Point tiny{big.x * 1e-50, big.y * 1e-50};
    check_incircle(tally, big, Point{-big.y, big.x}, Point{-big.x, -big.y}, g.nudge(tiny, 3));
  }
}

TEST(Predicates, LargeOffsetUnitExtent) {
  Generator g(10);
  Tally tally("offset 1e9, unit extent");
  for (int i = 0; i < scaled_count(100000); ++i) {
    const auto [a, b, c] = nearly_collinear(g, 1e9, 1.0);
    check_orient2d(tally, a, b, c);
    const auto [u, apex, v] = nearly_right(g, 1e9, 1.0);
    check_dot_sign(tally, u, apex, v);
    const auto [p, q, r, s] = nearly_cocircular(g, 1e9, 1.0);
    check_incircle(tally, p, q, r, s);
    check_incircle(tally, g.point(1e9, 1e9, 1), g.point(1e9, 1e9, 1), g.point(1e9, 1e9, 1),
                   g.point(1e9, 1e9, 1));
  }
}

// ---- Symmetries ---------------------------------------------------------------------------

TEST(Predicates, PermutationsAndReflections) {
  Generator g(11);
  long inputs = 0;
  for (int i = 0; i < scaled_count(20000); ++i) {
    const auto [a, b, c] = nearly_collinear(g, 0.0, 1.0);
    const Sign s = orient2d(a, b, c);
    EXPECT_EQ(orient2d(b, c, a), s);
    EXPECT_EQ(orient2d(c, a, b), s);
    const Sign flipped = static_cast<Sign>(-static_cast<int>(s));
    EXPECT_EQ(orient2d(b, a, c), flipped);
    EXPECT_EQ(orient2d(a, c, b), flipped);
    EXPECT_EQ(orient2d(Point{a.y, a.x}, Point{b.y, b.x}, Point{c.y, c.x}), flipped);
    EXPECT_EQ(orient2d(Point{-a.x, -a.y}, Point{-b.x, -b.y}, Point{-c.x, -c.y}), s);
    const auto scaled = [](const Point& p, int e) {
      return Point{std::ldexp(p.x, e), std::ldexp(p.y, e)};
    };
    EXPECT_EQ(orient2d(scaled(a, 700), scaled(b, 700), scaled(c, 700)), s);
    EXPECT_EQ(orient2d(scaled(a, -700), scaled(b, -700), scaled(c, -700)), s);

    const auto [u, apex, v] = nearly_right(g, 0.0, 1.0);
    EXPECT_EQ(dot_sign(v, apex, u), dot_sign(u, apex, v));
    EXPECT_EQ(dot_sign(Point{u.y, u.x}, Point{apex.y, apex.x}, Point{v.y, v.x}),
              dot_sign(u, apex, v));

    std::array<Point, 4> p = nearly_cocircular(g, 0.0, 1.0);
    const Sign reference = incircle(p[0], p[1], p[2], p[3]);
    std::array<int, 4> order{0, 1, 2, 3};
    do {
      int inversions = 0;
      for (int x = 0; x < 4; ++x) {
        for (int y = x + 1; y < 4; ++y) inversions += order[x] > order[y];
      }
      const int parity = inversions % 2 == 0 ? 1 : -1;
      EXPECT_EQ(static_cast<int>(incircle(p[order[0]], p[order[1]], p[order[2]], p[order[3]])),
                parity * static_cast<int>(reference));
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_EQ(incircle(scaled(p[0], 600), scaled(p[1], 600), scaled(p[2], 600), scaled(p[3], 600)),
              reference);
    EXPECT_EQ(
        incircle(scaled(p[0], -900), scaled(p[1], -900), scaled(p[2], -900), scaled(p[3], -900)),
        reference);
    ++inputs;
  }
  std::printf("[ counts   ] symmetries: %ld inputs\n", inputs);
}

// ---- Stages on their own ------------------------------------------------------------------

// |exact - approximation| <= bound + 2^-52 |approximation|, the claim behind each floating-point
// stage (its bound covers everything but the final rounding, which keeps the sign). Returns the
// observed error as a fraction of that allowance.
double error_fraction(const mpq_class& exact, double approximation, double bound) {
  const mpq_class allowance = mpq_class(bound) + mpq_class(std::abs(approximation) * 0x1p-52);
  const mpq_class error = abs(exact - mpq_class(approximation));
  return allowance > 0 ? mpq_class(error / allowance).get_d() : (error == 0 ? 0.0 : 2.0);
}

TEST(Predicates, StagesAgainstReference) {
  Generator g(12);
  Tally exact_tally("exact stage signs");
  Tally bound_tally("filter and refinement error bounds");
  double worst_filter = 0, worst_refinement = 0;
  const auto check_bounds = [&](const mpq_class& exact, const detail::FilteredDeterminant& f,
                                const detail::Refinement& r) {
    const double filter_fraction = error_fraction(exact, f.value, f.error_bound);
    const double refinement_fraction = error_fraction(exact, r.estimate, r.error_bound);
    worst_filter = std::max(worst_filter, filter_fraction);
    worst_refinement = std::max(worst_refinement, refinement_fraction);
    bound_tally.record(filter_fraction <= 1 && refinement_fraction <= 1, [&] {
      return "bound violated for exact " + exact.get_str() + ", filter " + std::to_string(f.value) +
             ", refinement " + std::to_string(r.estimate);
    });
    // A refinement that claims to be exact must be the determinant itself.
    bound_tally.record(!r.exact || mpq_class(r.estimate) == exact, [&] {
      return "refinement claimed exact " + std::to_string(r.estimate) + " for " + exact.get_str();
    });
  };
  Tally grid_tally("refinements on small-integer grids are exact");
  for (int i = 0; i < scaled_count(30000); ++i) {
    const double extent = g.coin() ? 1.0 : 1e-4;
    const double centre = g.coin() ? 0.0 : 1e6;
    // Named references, not structured bindings: some compilers cannot capture those yet.
    const std::array<Point, 3> triple =
        g.coin()
            ? nearly_collinear(g, centre, extent)
            : std::array<Point, 3>{g.point(centre, centre, extent), g.point(centre, centre, extent),
                                   g.point(centre, centre, extent)};
    const Point &a = triple[0], &b = triple[1], &c = triple[2];
    const mpq_class orientation = orient2d_value(a, b, c);
    exact_tally.record(detail::orient2d_exact(a, b, c) == sign_of(orientation),
                       [&] { return "orient2d_exact" + describe(a) + describe(b) + describe(c); });
    check_bounds(orientation, detail::orient2d_filter(a, b, c),
                 detail::orient2d_refinement(a, b, c));

    const std::array<Point, 3> angle = nearly_right(g, centre, extent);
    const Point &u = angle[0], &apex = angle[1], &v = angle[2];
    const mpq_class dot = dot_value(u, apex, v);
    exact_tally.record(detail::dot_exact(u, apex, v) == sign_of(dot),
                       [&] { return "dot_exact" + describe(u) + describe(apex) + describe(v); });
    check_bounds(dot, detail::dot_filter(u, apex, v), detail::dot_refinement(u, apex, v));

    const std::array<Point, 4> quadruple = nearly_cocircular(g, centre, extent);
    const Point &p = quadruple[0], &q = quadruple[1], &r = quadruple[2], &s = quadruple[3];
    const mpq_class circle = incircle_value(p, q, r, s);
    exact_tally.record(detail::incircle_exact(p, q, r, s) == sign_of(circle), [&] {
      return "incircle_exact" + describe(p) + describe(q) + describe(r) + describe(s);
    });
    check_bounds(circle, detail::incircle_filter(p, q, r, s),
                 detail::incircle_refinement(p, q, r, s));
    std::array<Point, 4> grid;
    for (Point& point : grid) {
      point = {static_cast<double>(g.integer(-9, 9)), static_cast<double>(g.integer(-9, 9))};
    }
    const mpq_class grid_circle = incircle_value(grid[0], grid[1], grid[2], grid[3]);
    // Nine-bit lifts times ten-bit minors: nothing rounds, so the refinement alone decides.
    const detail::Refinement grid_refined =
        detail::incircle_refinement(grid[0], grid[1], grid[2], grid[3]);
    grid_tally.record(grid_refined.exact && mpq_class(grid_refined.estimate) == grid_circle, [&] {
      return "incircle_refinement" + describe(grid[0]) + describe(grid[1]) + describe(grid[2]) +
             describe(grid[3]);
    });
    const detail::Refinement grid_orientation =
        detail::orient2d_refinement(grid[0], grid[1], grid[2]);
    grid_tally.record(
        grid_orientation.exact &&
            mpq_class(grid_orientation.estimate) == orient2d_value(grid[0], grid[1], grid[2]),
        [&] { return "orient2d_refinement" + describe(grid[0]) + describe(grid[1]); });
    exact_tally.record(
        detail::incircle_exact(grid[0], grid[1], grid[2], grid[3]) == sign_of(grid_circle), [&] {
          return "incircle_exact" + describe(grid[0]) + describe(grid[1]) + describe(grid[2]) +
                 describe(grid[3]);
        });
    const Point w = g.point(centre, centre, extent);
    const mpq_class random_circle = incircle_value(p, q, w, s);
    exact_tally.record(detail::incircle_exact(p, q, w, s) == sign_of(random_circle), [&] {
      return "incircle_exact" + describe(p) + describe(q) + describe(w) + describe(s);
    });
  }
  std::printf("[ counts   ] largest error / allowed error: filter %.3g, refinement %.3g\n",
              worst_filter, worst_refinement);
}

TEST(Predicates, FitIntoWindowBringsCoordinatesIntoTheWindow) {
  std::array<Point, 3> huge{Point{1e300, -1e299}, Point{3e300, 0.0}, Point{-2e300, 5e299}};
  detail::fit_into_window(huge, detail::kQuadraticWindow);
  for (const Point& p : huge) {
    EXPECT_LT(std::abs(p.x), detail::kQuadraticWindow.magnitude_limit);
    EXPECT_LT(std::abs(p.y), detail::kQuadraticWindow.magnitude_limit);
  }
  std::array<Point, 4> tiny{Point{1e-310, 0}, Point{0, 2e-310}, Point{-3e-310, 1e-311},
                            Point{4e-300, 0}};
  detail::fit_into_window(tiny, detail::kQuarticWindow);
  for (const Point& p : tiny) {
    for (const double coordinate : {p.x, p.y}) {
      EXPECT_TRUE(coordinate == 0 ||
                  std::abs(coordinate) >= detail::kQuarticWindow.smallest_magnitude);
      EXPECT_LT(std::abs(coordinate), detail::kQuarticWindow.magnitude_limit);
    }
  }
}

}  // namespace
}  // namespace planemesh
