// The sweep visits the positions of the points in lexicographic order (x, then y), which is a
// vertical line turned by an infinitesimal angle: every segment, vertical ones included, starts
// at its lexicographically smaller end. The segments that the line crosses are kept in a
// balanced tree, ordered from below to above. Two segments are compared at the later of their
// two left ends, by the side of the other segment's line that it lies on (or, when it lies on
// that line, that the segment's right end lies on): while no two segments cross or overlap, this
// order does not change as the line moves, and segments that touch at an end or where one end
// lies inside the other segment keep it too.
//
// At each position the segments ending there leave the tree, the segments through it are the
// run that compares equal to the position, and then the segments starting there enter it. Two
// segments that cross are neighbours in the tree just before the leftmost crossing, so checking
// each pair that becomes adjacent finds it (Shamos and Hoey); an overlap along a line is found
// the same way, as two collinear neighbours, or as a tie when a segment enters.
#include "domain/segment_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>
#include <utility>

#include "planemesh/predicates.hpp"

namespace planemesh::detail {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

bool lexicographically_less(Point a, Point b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

int side(Point a, Point b, Point p) {
  return static_cast<int>(orient2d(a, b, p));
}

struct PointKey {
  Point at;
};

class Sweep {
 public:
  Sweep(std::span<const Point> points, std::span<const SweepSegment> segments)
      : points_(points), status_(Below{this}) {
    order_positions();
    orient_segments(segments);
  }

  SweepResult run() {
    SweepResult result;
    for (std::uint32_t position = 0; position + 1 < position_begin_.size(); ++position) {
      for (std::uint32_t at = end_begin_[position]; at < end_begin_[position + 1]; ++at) {
        if (!leave(ending_[at])) return stopped(std::move(result));
      }
      report_points_on_segments(position, result);
      for (std::uint32_t at = start_begin_[position]; at < start_begin_[position + 1]; ++at) {
        if (!enter(starting_[at])) return stopped(std::move(result));
      }
    }
    std::sort(result.points_on_segments.begin(), result.points_on_segments.end());
    result.complete = true;
    return result;
  }

 private:
  struct Oriented {
    Point left;
    Point right;
  };

  // Strict weak order of the segments in the tree, from below to above, and of a position
  // against them; a tie between two segments (collinear and overlapping) is recorded.
  struct Below {
    using is_transparent = void;
    Sweep* sweep;

    bool operator()(std::uint32_t a, std::uint32_t b) const { return sweep->below(a, b); }
    bool operator()(std::uint32_t s, PointKey p) const { return sweep->side_of(s, p.at) > 0; }
    bool operator()(PointKey p, std::uint32_t s) const { return sweep->side_of(s, p.at) < 0; }
  };

  using Status = std::set<std::uint32_t, Below>;

  void order_positions() {
    std::vector<std::uint32_t> order;
    order.reserve(points_.size());
    for (std::uint32_t i = 0; i < points_.size(); ++i) {
      if (std::isfinite(points_[i].x) && std::isfinite(points_[i].y)) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [this](std::uint32_t a, std::uint32_t b) {
      if (points_[a] == points_[b]) return a < b;
      return lexicographically_less(points_[a], points_[b]);
    });
    position_of_.assign(points_.size(), kNone);
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (k == 0 || !(points_[order[k]] == points_[order[k - 1]]))
        position_begin_.push_back(static_cast<std::uint32_t>(k));
      position_of_[order[k]] = static_cast<std::uint32_t>(position_begin_.size() - 1);
    }
    position_begin_.push_back(static_cast<std::uint32_t>(order.size()));
    points_by_position_ = std::move(order);
  }

  // Each segment's ends in sweep order, and the segments starting and ending at each position
  // as runs of two flat arrays.
  void orient_segments(std::span<const SweepSegment> segments) {
    const std::size_t positions = position_begin_.size() - 1;
    oriented_.resize(segments.size());
    start_begin_.assign(positions + 1, 0);
    end_begin_.assign(positions + 1, 0);
    std::vector<std::array<std::uint32_t, 2>> ends(segments.size(), {kNone, kNone});
    for (std::uint32_t s = 0; s < segments.size(); ++s) {
      const auto [a, b] = segments[s];
      if (a >= points_.size() || b >= points_.size()) continue;
      const std::uint32_t pa = position_of_[a];
      const std::uint32_t pb = position_of_[b];
      if (pa == kNone || pb == kNone || pa == pb) continue;
      ends[s] = {std::min(pa, pb), std::max(pa, pb)};
      oriented_[s] = {points_[pa < pb ? a : b], points_[pa < pb ? b : a]};
      ++start_begin_[ends[s][0] + 1];
      ++end_begin_[ends[s][1] + 1];
    }
    for (std::size_t p = 0; p < positions; ++p) {
      start_begin_[p + 1] += start_begin_[p];
      end_begin_[p + 1] += end_begin_[p];
    }
    starting_.resize(start_begin_.back());
    ending_.resize(end_begin_.back());
    std::vector<std::uint32_t> next_start(start_begin_.begin(), start_begin_.end() - 1);
    std::vector<std::uint32_t> next_end(end_begin_.begin(), end_begin_.end() - 1);
    for (std::uint32_t s = 0; s < segments.size(); ++s) {
      if (ends[s][0] == kNone) continue;
      starting_[next_start[ends[s][0]]++] = s;
      ending_[next_end[ends[s][1]]++] = s;
    }
    in_status_.resize(segments.size());
  }

  [[nodiscard]] int side_of(std::uint32_t s, Point p) const {
    return side(oriented_[s].left, oriented_[s].right, p);
  }

  // The side of b's line that a lies on just after the later of their left ends.
  [[nodiscard]] int side_against(std::uint32_t a, std::uint32_t b) const {
    const Oriented& sa = oriented_[a];
    const int at_left = side_of(b, sa.left);
    return at_left != 0 ? at_left : side_of(b, sa.right);
  }

  bool below(std::uint32_t a, std::uint32_t b) {
    if (a == b) return false;
    const bool a_starts_later = !lexicographically_less(oriented_[a].left, oriented_[b].left);
    const int a_side = a_starts_later ? side_against(a, b) : -side_against(b, a);
    if (a_side == 0) {
      if (!tie_) conflict_ = {std::min(a, b), std::max(a, b)};
      tie_ = true;
      return a < b;
    }
    return a_side < 0;
  }

  [[nodiscard]] SweepResult stopped(SweepResult result) const {
    result.conflict = conflict_;
    return result;
  }

  // Crossing at a point inside both, or overlapping along a line; remembered when they do.
  [[nodiscard]] bool conflict(std::uint32_t a, std::uint32_t b) {
    const Oriented& sa = oriented_[a];
    const Oriented& sb = oriented_[b];
    const int b_left = side_of(a, sb.left);
    const int b_right = side_of(a, sb.right);
    const bool found = (b_left == 0 && b_right == 0) ||
                       (b_left * b_right < 0 && side_of(b, sa.left) * side_of(b, sa.right) < 0);
    if (found) conflict_ = {std::min(a, b), std::max(a, b)};
    return found;
  }

  bool leave(std::uint32_t s) {
    const Status::iterator at = in_status_[s];
    const Status::iterator after = std::next(at);
    const bool between = at != status_.begin() && after != status_.end();
    const std::uint32_t lower = between ? *std::prev(at) : kNone;
    status_.erase(at);
    return !between || !conflict(lower, *after);
  }

  bool enter(std::uint32_t s) {
    const auto [at, inserted] = status_.insert(s);
    if (!inserted || tie_) return false;
    in_status_[s] = at;
    if (at != status_.begin() && conflict(*std::prev(at), s)) return false;
    const Status::iterator after = std::next(at);
    return after == status_.end() || !conflict(s, *after);
  }

  void report_points_on_segments(std::uint32_t position, SweepResult& result) const {
    const auto [first, last] = status_.equal_range(PointKey{points_[position_point(position)]});
    for (auto s = first; s != last; ++s) {
      for (std::uint32_t k = position_begin_[position]; k < position_begin_[position + 1]; ++k)
        result.points_on_segments.emplace_back(points_by_position_[k], *s);
    }
  }

  [[nodiscard]] std::uint32_t position_point(std::uint32_t position) const {
    return points_by_position_[position_begin_[position]];
  }

  std::span<const Point> points_;
  std::vector<std::uint32_t> points_by_position_;  // finite points, in sweep order
  std::vector<std::uint32_t> position_begin_;      // per distinct position, its run of them
  std::vector<std::uint32_t> position_of_;         // per point, its position, or kNone
  std::vector<Oriented> oriented_;
  std::vector<std::uint32_t> start_begin_;
  std::vector<std::uint32_t> starting_;
  std::vector<std::uint32_t> end_begin_;
  std::vector<std::uint32_t> ending_;
  Status status_;
  std::vector<Status::iterator> in_status_;
  bool tie_ = false;
  std::array<std::uint32_t, 2> conflict_{};
};

}  // namespace

SweepResult sweep_segments(std::span<const Point> points, std::span<const SweepSegment> segments) {
  return Sweep(points, segments).run();
}

SweepResult sweep_edges(const Domain& domain, std::span<const EdgeId> edges) {
  std::vector<Point> points;
  points.reserve(domain.vertices.size());
  for (const DomainVertex& v : domain.vertices) points.push_back(v.position);
  std::vector<SweepSegment> segments;
  segments.reserve(edges.size());
  for (const EdgeId e : edges) segments.push_back({domain.edges[e].first, domain.edges[e].second});
  SweepResult result = sweep_segments(points, segments);
  for (auto& found : result.points_on_segments) found.second = edges[found.second];
  if (!result.complete) {
    for (std::uint32_t& s : result.conflict) s = edges[s];
  }
  return result;
}

}  // namespace planemesh::detail
