// Seeded random star-shaped polygons with many small input angles and a circular hole, the
// family of the small-angle benchmark (bench/run_small_angles.sh, through make_star_polygons)
// and of the test suite (tests/unit/test_thin_features.cpp, with fixed seeds). Header-only and
// free of the library, so that both can use it as it is.
//
// The outer boundary is star-shaped about the origin: n vertices (200 to 600) at increasing
// polar angles, each jittered within its share of the turn, at radii that wander between 0.45
// and 0.8. Some vertices stick out as spikes: a sharp corner whose angle is about twice the
// angular step over the spike's height, so that with 200 to 600 vertices a spike of height 0.1
// to 0.6 gives 2 to 30 degrees; a few spikes are far taller (up to radius 1.6) and narrower, a
// few degrees and less. The spikes' neighbours form the small angles too when two spikes stand
// side by side. The hole is a regular polygon of 64 to 160 vertices of radius 0.12 to 0.25
// around the origin, well inside the smallest radius, with a hole point at the origin.
//
// The polygon depends only on the seed: the random numbers come from splitmix64 (no standard
// distribution is used); the coordinates go through std::cos and std::sin, whose last bit may
// differ between C libraries.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace planemesh::bench {

struct StarXy {
  double x = 0.0;
  double y = 0.0;
};

struct StarPolygon {
  std::uint64_t seed = 0;
  std::vector<StarXy> outer;  // counter-clockwise
  std::vector<StarXy> hole;   // counter-clockwise, around the origin
};

// splitmix64 (Steele, Lea and Flood): a fixed sequence on every platform.
class StarRandom {
 public:
  explicit StarRandom(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  bool chance(double p) { return uniform() < p; }

 private:
  std::uint64_t state_;
};

[[nodiscard]] inline StarPolygon star_polygon(std::uint64_t seed) {
  StarRandom random(seed ^ 0x5eed5eed5eed5eedULL);
  StarPolygon polygon;
  polygon.seed = seed;
  const int n = 200 + static_cast<int>(random.next() % 401);
  const double step = 2.0 * std::numbers::pi / n;
  double radius = random.uniform(0.5, 0.75);
  bool after_spike = false;
  for (int i = 0; i < n; ++i) {
    // The angle stays inside its own share of the turn, so the angles increase.
    const double angle = step * (i + random.uniform(-0.35, 0.35));
    radius = std::clamp(radius + random.uniform(-0.04, 0.04), 0.45, 0.8);
    double r = radius;
    if (!after_spike && random.chance(0.25)) {
      // A spike k times as high as the spacing of the vertices: its angle is about
      // 2 atan(1 / k), 53 to 10 degrees; one in twenty is 25 to 60 times as high, 5 to 2 degrees.
      const double k = random.chance(0.05) ? random.uniform(25.0, 60.0) : random.uniform(2.0, 12.0);
      r += k * radius * step;
      after_spike = !random.chance(0.3);  // now and then two spikes side by side
    } else {
      after_spike = false;
    }
    polygon.outer.push_back({r * std::cos(angle), r * std::sin(angle)});
  }
  const int hole_vertices = 64 + static_cast<int>(random.next() % 97);
  const double hole_radius = random.uniform(0.12, 0.25);
  const double turn = random.uniform(0.0, 1.0);
  for (int i = 0; i < hole_vertices; ++i) {
    const double angle = 2.0 * std::numbers::pi * (i + turn) / hole_vertices;
    polygon.hole.push_back({hole_radius * std::cos(angle), hole_radius * std::sin(angle)});
  }
  return polygon;
}

// The interior angles of the outer boundary in degrees, vertex by vertex (the domain lies on
// the left of the counter-clockwise loop).
[[nodiscard]] inline std::vector<double> star_angles(const StarPolygon& polygon) {
  const auto& p = polygon.outer;
  const std::size_t n = p.size();
  std::vector<double> angles(n);
  for (std::size_t i = 0; i < n; ++i) {
    const StarXy prev = p[(i + n - 1) % n];
    const StarXy next = p[(i + 1) % n];
    const double to_next = std::atan2(next.y - p[i].y, next.x - p[i].x);
    const double to_prev = std::atan2(prev.y - p[i].y, prev.x - p[i].x);
    double a = to_prev - to_next;
    while (a < 0) a += 2.0 * std::numbers::pi;
    while (a >= 2.0 * std::numbers::pi) a -= 2.0 * std::numbers::pi;
    angles[i] = a * 180.0 / std::numbers::pi;
  }
  return angles;
}

// Triangle's .poly: the outer loop's vertices first, then the hole's, one loop of segments each,
// and a hole point at the origin. Coordinates are written with 17 significant digits, so that
// they read back as the same doubles.
[[nodiscard]] inline std::string star_poly_text(const StarPolygon& polygon) {
  const std::size_t n = polygon.outer.size();
  const std::size_t m = polygon.hole.size();
  std::string out = "# star polygon, seed " + std::to_string(polygon.seed) + "\n";
  out += std::to_string(n + m) + " 2 0 0\n";
  char line[128];
  std::size_t id = 1;
  for (const auto* loop : {&polygon.outer, &polygon.hole}) {
    for (const StarXy& q : *loop) {
      std::snprintf(line, sizeof line, "%zu %.17g %.17g\n", id++, q.x, q.y);
      out += line;
    }
  }
  out += std::to_string(n + m) + " 0\n";
  id = 1;
  for (const auto& [first, count] : {std::pair{std::size_t{1}, n}, std::pair{n + 1, m}}) {
    for (std::size_t i = 0; i < count; ++i) {
      std::snprintf(line, sizeof line, "%zu %zu %zu\n", id++, first + i, first + (i + 1) % count);
      out += line;
    }
  }
  out += "1\n1 0 0\n";
  return out;
}

}  // namespace planemesh::bench
