// The sweep line over straight segments against a test of every pair, on small grids where
// collinear, touching and crossing segments are the rule, and on long close segments.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include "domain/segment_sweep.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh::detail {
namespace {

using PointOnSegment = std::pair<std::uint32_t, std::uint32_t>;

int side(Point a, Point b, Point p) {
  return static_cast<int>(orient2d(a, b, p));
}

// Inside the closed box of a collinear segment ab, for points on its line.
bool in_box(Point a, Point b, Point p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool strictly_inside(Point a, Point b, Point p) {
  return !(p == a) && !(p == b) && side(a, b, p) == 0 && in_box(a, b, p);
}

// A proper crossing, or an overlap of positive length along one line.
bool conflict(Point a, Point b, Point c, Point d) {
  if (side(a, b, c) == 0 && side(a, b, d) == 0) {
    return strictly_inside(a, b, c) || strictly_inside(a, b, d) || strictly_inside(c, d, a) ||
           strictly_inside(c, d, b) || ((a == c && b == d) || (a == d && b == c));
  }
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

struct Expected {
  bool any_conflict = false;
  std::vector<PointOnSegment> points_on_segments;
};

Expected every_pair(const std::vector<Point>& points, const std::vector<SweepSegment>& segments) {
  Expected expected;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Point a = points[segments[i][0]];
    const Point b = points[segments[i][1]];
    if (a == b) continue;
    for (std::size_t j = i + 1; j < segments.size(); ++j) {
      const Point c = points[segments[j][0]];
      const Point d = points[segments[j][1]];
      if (!(c == d) && conflict(a, b, c, d)) expected.any_conflict = true;
    }
    for (std::uint32_t p = 0; p < points.size(); ++p) {
      if (strictly_inside(a, b, points[p]))
        expected.points_on_segments.emplace_back(p, static_cast<std::uint32_t>(i));
    }
  }
  std::sort(expected.points_on_segments.begin(), expected.points_on_segments.end());
  return expected;
}

TEST(SegmentSweep, AgreesWithEveryPairOnSmallGrids) {
  std::mt19937 random(20261223);
  int complete_runs = 0;
  int runs_with_points_on_segments = 0;
  for (int trial = 0; trial < 40000; ++trial) {
    const int side_length = 2 + trial % 5;
    std::uniform_int_distribution<int> coordinate(0, side_length);
    std::vector<Point> points(3 + trial % 13);
    for (Point& p : points)
      p = {static_cast<double>(coordinate(random)), static_cast<double>(coordinate(random))};
    std::uniform_int_distribution<std::uint32_t> pick(
        0, static_cast<std::uint32_t>(points.size() - 1));
    std::vector<SweepSegment> segments(1 + trial % 11);
    for (SweepSegment& s : segments) s = {pick(random), pick(random)};

    const SweepResult result = sweep_segments(points, segments);
    const Expected expected = every_pair(points, segments);
    ASSERT_EQ(result.complete, !expected.any_conflict) << "trial " << trial;
    if (result.complete) {
      ++complete_runs;
      if (!expected.points_on_segments.empty()) ++runs_with_points_on_segments;
      EXPECT_EQ(result.points_on_segments, expected.points_on_segments) << "trial " << trial;
    } else {
      const auto [a, b] = result.conflict;
      ASSERT_LT(a, b) << "trial " << trial;
      ASSERT_LT(b, segments.size()) << "trial " << trial;
      EXPECT_TRUE(conflict(points[segments[a][0]], points[segments[a][1]], points[segments[b][0]],
                           points[segments[b][1]]))
          << "trial " << trial;
      for (const PointOnSegment& found : result.points_on_segments) {
        EXPECT_TRUE(std::binary_search(expected.points_on_segments.begin(),
                                       expected.points_on_segments.end(), found))
            << "trial " << trial;
      }
    }
  }
  // Both outcomes and points on segments occur often enough for the comparison to mean something.
  EXPECT_GT(complete_runs, 10000);
  EXPECT_LT(complete_runs, 35000);
  EXPECT_GT(runs_with_points_on_segments, 2000);
}

// The teeth of a comb: unit-long vertical segments 1e-6 apart, joined at alternate ends.
struct Comb {
  std::vector<Point> points;
  std::vector<SweepSegment> segments;
};

Comb comb(std::uint32_t teeth) {
  Comb c;
  for (std::uint32_t k = 0; k < teeth; ++k) {
    const double x = 1e-6 * static_cast<double>(k);
    c.points.push_back({x, k % 2 == 0 ? 0.0 : 1.0});
    c.points.push_back({x, k % 2 == 0 ? 1.0 : 0.0});
    c.segments.push_back({2 * k, 2 * k + 1});
    if (k > 0) c.segments.push_back({2 * k - 1, 2 * k});
  }
  return c;
}

TEST(SegmentSweep, CombOfLongCloseTeethIsClear) {
  const Comb c = comb(20000);
  const SweepResult result = sweep_segments(c.points, c.segments);
  EXPECT_TRUE(result.complete);
  EXPECT_TRUE(result.points_on_segments.empty());
}

TEST(SegmentSweep, FindsAPointInsideOneToothOfAComb) {
  Comb c = comb(1000);
  c.points.push_back({1e-6 * 500, 0.25});
  const SweepResult result = sweep_segments(c.points, c.segments);
  ASSERT_TRUE(result.complete);
  ASSERT_EQ(result.points_on_segments.size(), 1U);
  EXPECT_EQ(result.points_on_segments[0].first, c.points.size() - 1);
  const SweepSegment tooth = c.segments[result.points_on_segments[0].second];
  EXPECT_EQ(c.points[tooth[0]].x, 1e-6 * 500);
  EXPECT_EQ(c.points[tooth[1]].x, 1e-6 * 500);
}

TEST(SegmentSweep, FindsTwoTeethThatCross) {
  Comb c = comb(1000);
  // A slanted segment from the foot of tooth 300 to the head of tooth 302 crosses tooth 301.
  c.segments.push_back({600, 605});
  const SweepResult result = sweep_segments(c.points, c.segments);
  EXPECT_FALSE(result.complete);
  EXPECT_EQ(result.conflict[1], c.segments.size() - 1);
}

TEST(SegmentSweep, ToleratesPointsThatShareAPositionAndNonFiniteOnes) {
  const std::vector<Point> points{{0, 0}, {2, 0}, {1, 0}, {1, 0}, {1, 1}, {1e300 * 1e300, 0}};
  const std::vector<SweepSegment> segments{{0, 1}, {2, 4}, {4, 3}, {5, 0}, {2, 3}};
  const SweepResult result = sweep_segments(points, segments);
  // Segments 1 and 2 join (1,0) to (1,1) twice over, under two names of (1,0).
  EXPECT_FALSE(result.complete);
  const SweepResult without_repeat =
      sweep_segments(points, std::vector<SweepSegment>{{0, 1}, {2, 4}, {5, 0}, {2, 3}});
  ASSERT_TRUE(without_repeat.complete);
  EXPECT_EQ(without_repeat.points_on_segments, (std::vector<PointOnSegment>{{2, 0}, {3, 0}}));
}

}  // namespace
}  // namespace planemesh::detail
