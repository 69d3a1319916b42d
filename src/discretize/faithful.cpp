// The caps of the curved sub-edges and the chords of all segments are the leaves of two
// bounding-box trees in segment order: consecutive sub-edges of a curve lie next to each other,
// so the boxes of the inner nodes stay tight without any sorting. The trees are descended
// together to the pairs of a chord and a cap whose boxes meet, and each pair is tested, the
// chord's end nodes with it, by exact orientation tests. Nodes at the end of no segment join
// the chords as boxes of their own.
//
// A chord that shares an end v with a cap meets the cap's hull at v only when it leaves v
// outside the hull's corner at v. Two chords with both ends in common are the same chord.
//
// A straight edge's new nodes are its points rounded to doubles, up to an ulp or two off the
// edge. Where another edge runs within a few ulps of it (a vertex an ulp off an edge, two edges
// meeting at a tiny angle), the rounded nodes can land on the other edge's chords or across
// them. So the sub-edges of a straight edge with a node off its line get a cap too: the strip
// between the line and the chord over the chord's extent along the edge's main axis. Moving each
// point of the edge across the main axis onto the chords sweeps exactly these strips, so when
// none holds another edge's node or meets another chord, the chords keep the faces. The strip's
// box is the chord's widened by a bound on the rounding, and its hull is the chord alone: a chord
// that enters the strip without meeting the chord or ending inside crosses the edge itself,
// which its own edge's caps see.
//
// Boxes do not separate long slanted chords that lie close together: the sides of a star
// polygon converging on its centre each meet the boxes of a share of all the others, and the
// pairs grow with the square of the sides. So when there are strips the descent stops after a
// few pairs per item, and when it has found nothing by then, the strips are shown clear another
// way, which tests among others every pair the descent would find positive; if any is, the
// descent runs again to its end, so the answer is always the descent's own. The nodes of an
// edge with strips are checked to lie within twice its rounding bound of its line, so its
// strips lie within three bounds of their chords, and its chords within three of the edge:
//  - a node in a strip, an end of a chord on a strip's chord, or an end of a strip's chord on
//    another chord lies within that distance of a straight chord, and a tree of the nodes, split
//    at medians, finds it by a query along the chord that prunes what lies beyond;
//  - two straight chords that cross at a point inside both lie within three bounds of their
//    edges there. Edges of a valid domain without a common vertex are as far apart as the
//    nearest end of one is from the other, so a query of the vertices along each edge shows
//    them further apart than that. Points that close to two edges with a common vertex v lie
//    within (sum of the distances) / (sine of their angle) of v, and the chords that reach
//    that far from v are tested in pairs. The chords of one straight edge advance along its
//    main axis, so only consecutive ones meet, at their common node;
//  - the pairs with a curved edge's chord or cap are tested through boxes as in the descent.
// The filters run in floating point with bounds on their rounding above the true ones, so that
// they can only let too much through; the decisions stay with the exact tests.
#include "discretize/faithful.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <utility>

#include "domain/hull.hpp"
#include "planemesh/large_array.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh::detail {

namespace {

struct Cap {
  std::uint32_t segment = 0;
  std::uint32_t first_point = 0;  // its hull in CapSet::points
  std::uint32_t point_count = 0;
  bool straight = false;  // a strip of a straight edge: the hull is its chord
};

// The hulls of all caps in one array: a million arcs would otherwise spend their time in the
// allocator.
struct CapSet {
  LargeArray<Cap> caps;
  LargeArray<Point> points;
  LargeArray<BoundingBox> boxes;

  [[nodiscard]] std::span<const Point> hull(std::size_t c) const {
    return {points.data() + caps[c].first_point, caps[c].point_count};
  }
};

int turn(Point a, Point b, Point c) {
  return static_cast<int>(orient2d(a, b, c));
}

// The tests below run a few times per node; these stay inline and allocate nothing.
BoundingBox box_of_segment(Point a, Point b) {
  return {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
}

bool overlap(const BoundingBox& a, const BoundingBox& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

bool inside(const BoundingBox& box, Point p) {
  return p.x >= box.min.x && p.x <= box.max.x && p.y >= box.min.y && p.y <= box.max.y;
}

// A control hull spans one breakpoint interval; a sub-edge may span several. The hull of a
// conic piece is a triangle already, in one orientation or the other.
void add_cap(const Curve& curve, const BoundarySegment& s, std::uint32_t segment, CapSet& caps) {
  const std::vector<double>& breaks = curve.breakpoints();
  const auto first = std::upper_bound(breaks.begin(), breaks.end(), s.s_first) - 1;
  std::vector<Point> points = curve.control_hull(s.s_first, std::min(s.s_second, first[1]));
  for (auto b = first + 1; b + 1 != breaks.end() && *b < s.s_second; ++b) {
    const std::vector<Point> piece = curve.control_hull(*b, std::min(s.s_second, b[1]));
    points.insert(points.end(), piece.begin(), piece.end());
  }
  const int orientation = points.size() == 3 ? turn(points[0], points[1], points[2]) : 0;
  if (orientation < 0) std::swap(points[1], points[2]);
  if (orientation == 0) points = convex_hull(std::move(points));
  caps.caps.push_back({segment, static_cast<std::uint32_t>(caps.points.size()),
                       static_cast<std::uint32_t>(points.size())});
  caps.points.insert(caps.points.end(), points.begin(), points.end());
  caps.boxes.push_back(box_of(points));
}

// A bound on how far a straight edge's rounded nodes may leave its line: a few ulps of the
// edge's largest coordinate, or of the smallest subnormal.
double rounding_bound(Point start, Point end) {
  constexpr double kRoundingUlps = 16.0;
  const double magnitude =
      std::max({std::abs(start.x), std::abs(start.y), std::abs(end.x), std::abs(end.y)});
  return kRoundingUlps * std::numeric_limits<double>::epsilon() * magnitude +
         kRoundingUlps * std::numeric_limits<double>::denorm_min();
}

// The strip of a straight sub-edge: a box around its chord wide enough for the rounding of its
// ends off the edge.
void add_strip(const Discretization& result, std::uint32_t segment, double margin, CapSet& caps) {
  const BoundarySegment& s = result.segments[segment];
  const Point a = result.nodes[s.first].position;
  const Point b = result.nodes[s.second].position;
  const BoundingBox chord = box_of_segment(a, b);
  caps.caps.push_back(
      {segment, static_cast<std::uint32_t>(caps.points.size()), 2, /*straight=*/true});
  caps.points.push_back(a);
  caps.points.push_back(b);
  caps.boxes.push_back(
      {{chord.min.x - margin, chord.min.y - margin}, {chord.max.x + margin, chord.max.y + margin}});
}

// p lies in the closed strip between the line from `start` to `end` and the chord ab, over the
// chord's extent along the line's main axis.
bool strip_holds(Point start, Point end, Point a, Point b, Point p) {
  const bool along_x = std::abs(end.x - start.x) >= std::abs(end.y - start.y);
  const double u = along_x ? p.x : p.y;
  const double ua = along_x ? a.x : a.y;
  const double ub = along_x ? b.x : b.y;
  if (u < std::min(ua, ub) || u > std::max(ua, ub)) return false;
  return turn(start, end, p) * turn(a, b, p) <= 0;
}

// The closed convex polygon `hull` (counter-clockwise, as convex_hull returns it) holds p.
bool hull_holds(std::span<const Point> hull, Point p) {
  if (hull.size() < 3) {
    return turn(hull.front(), hull.back(), p) == 0 &&
           inside(box_of_segment(hull.front(), hull.back()), p);
  }
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (turn(hull[i], hull[(i + 1) % hull.size()], p) < 0) return false;
  }
  return true;
}

// The closed segments ab and cd have a point in common.
bool segments_meet(Point a, Point b, Point c, Point d) {
  const int c_side = turn(a, b, c);
  const int d_side = turn(a, b, d);
  const int a_side = turn(c, d, a);
  const int b_side = turn(c, d, b);
  if (c_side * d_side > 0 || a_side * b_side > 0) return false;
  if (c_side != 0 || d_side != 0 || a_side != 0 || b_side != 0) return true;
  return overlap(box_of_segment(a, b), box_of_segment(c, d));
}

// The closed segment ab meets the closed convex polygon `hull`.
bool segment_meets_hull(Point a, Point b, std::span<const Point> hull) {
  if (hull.size() < 3) return segments_meet(a, b, hull.front(), hull.back());
  if (hull_holds(hull, a)) return true;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (segments_meet(a, b, hull[i], hull[(i + 1) % hull.size()])) return true;
  }
  return false;
}

// The segment from v to w meets `hull` at v only. Within its corner at v a convex polygon holds
// the points next to v, so a segment leaving v inside the corner enters it; one leaving outside
// never does, since the polygon lies within the corner. When v is no corner of the hull (a
// control point beyond it) the answer is no, which only asks for shorter sub-edges.
bool leaves_hull_at(std::span<const Point> hull, Point v, Point w) {
  const auto at = std::find(hull.begin(), hull.end(), v);
  if (at == hull.end()) return false;
  if (hull.size() < 3) {
    const Point other = hull.front() == v ? hull.back() : hull.front();
    return !(turn(v, other, w) == 0 && dot_sign(other, v, w) == Sign::kPositive);
  }
  const auto k = static_cast<std::size_t>(at - hull.begin());
  const Point before = hull[(k + hull.size() - 1) % hull.size()];
  const Point after = hull[(k + 1) % hull.size()];
  return turn(v, after, w) < 0 || turn(before, v, w) < 0;
}

BoundingBox merged(const BoundingBox& a, const BoundingBox& b) {
  return {{std::min(a.min.x, b.min.x), std::min(a.min.y, b.min.y)},
          {std::max(a.max.x, b.max.x), std::max(a.max.y, b.max.y)}};
}

// A complete binary tree over boxes: node k has the children 2k and 2k + 1, and the nodes from
// `leaves` on are the boxes themselves, left where they are. Nodes past the last box hold an
// empty box that meets nothing.
class BoxTree {
 public:
  explicit BoxTree(const LargeArray<BoundingBox>& boxes)
      : boxes_(boxes), leaves_(std::bit_ceil(boxes.size())) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    inner_.assign(leaves_, BoundingBox{{kInf, kInf}, {-kInf, -kInf}});
    for (std::size_t k = leaves_ - 1; k > 0; --k) inner_[k] = merged(box(2 * k), box(2 * k + 1));
  }

  [[nodiscard]] std::size_t leaves() const { return leaves_; }

  [[nodiscard]] const BoundingBox& box(std::size_t k) const {
    if (k < leaves_) return inner_[k];
    return k - leaves_ < boxes_.size() ? boxes_[k - leaves_] : inner_[0];
  }

 private:
  const LargeArray<BoundingBox>& boxes_;
  std::size_t leaves_;
  LargeArray<BoundingBox> inner_;  // inner_[0] is unused and stays empty
};

// Calls visit(i, j) for every box i of `a` and j of `b` that meet, descending both trees at
// once: consecutive boxes of either tree lie close together, so the pairs of tree nodes that
// meet are a few times as many as the pairs of boxes, with no logarithm per box. Stops, and
// returns false, when visit does or after `budget` pairs of tree nodes.
template <class Visit>
bool for_each_meeting_pair(const BoxTree& a, const BoxTree& b, std::size_t budget, Visit&& visit) {
  // Depth-first, with at most one pending pair per level of either tree.
  std::array<std::pair<std::size_t, std::size_t>, 4 * std::numeric_limits<std::size_t>::digits>
      stack{};
  std::size_t size = 0;
  stack[size++] = {1, 1};
  while (size > 0) {
    if (budget == 0) return false;
    --budget;
    const auto [k, m] = stack[--size];
    if (!overlap(a.box(k), b.box(m))) continue;
    const bool a_leaf = k >= a.leaves();
    const bool b_leaf = m >= b.leaves();
    if (a_leaf && b_leaf) {
      if (!visit(k - a.leaves(), m - b.leaves())) return false;
    } else if (b_leaf || (!a_leaf && std::bit_width(k) <= std::bit_width(m))) {
      stack[size++] = {2 * k + 1, m};
      stack[size++] = {2 * k, m};
    } else {
      stack[size++] = {k, 2 * m + 1};
      stack[size++] = {k, 2 * m};
    }
  }
  return true;
}

constexpr std::size_t kUnlimited = std::numeric_limits<std::size_t>::max();

// The filters below compute orientations of coordinate differences in floating point and
// accept anything within this share of the magnitudes of their products (over twice the bound
// on the rounding that orient2d's fast path uses), plus a floor for results that underflow.
constexpr double kFilterSlack = 4 * std::numeric_limits<double>::epsilon();
constexpr double kFilterFloor = 1e-300;

// The closed box may hold a point within `width` of the segment ab. Errs only towards yes: no
// box within the distance is ever refused.
bool may_come_near(const BoundingBox& box, Point a, Point b, double width) {
  if (box.max.x < std::min(a.x, b.x) - width || box.min.x > std::max(a.x, b.x) + width ||
      box.max.y < std::min(a.y, b.y) - width || box.min.y > std::max(a.y, b.y) + width) {
    return false;
  }
  // A box wholly beyond the line's reach on one side holds no point near the segment. The
  // distance times the length stays below `width` times the length's 1-norm.
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double reach = width * (std::abs(dx) + std::abs(dy));
  int beyond_left = 0;
  int beyond_right = 0;
  for (const Point q :
       {box.min, Point{box.max.x, box.min.y}, box.max, Point{box.min.x, box.max.y}}) {
    const double u = dx * (q.y - a.y);
    const double v = dy * (q.x - a.x);
    const double slack = reach + kFilterSlack * (reach + std::abs(u) + std::abs(v)) + kFilterFloor;
    beyond_left += u - v > slack ? 1 : 0;
    beyond_right += u - v < -slack ? 1 : 0;
  }
  return beyond_left < 4 && beyond_right < 4;
}

// A tree of nodes for queries along thin segments: each branch splits its nodes at the median
// of its box's longer side, so that a query prunes every branch beyond the segment's reach.
class PointTree {
 public:
  PointTree(const Discretization& result, const std::vector<std::uint32_t>& nodes) {
    if (nodes.empty()) return;
    entries_.reserve(nodes.size());
    for (const std::uint32_t id : nodes) entries_.push_back({result.nodes[id].position, id});
    branches_.reserve(4 * (nodes.size() / kLeafSize + 1));
    build(0, static_cast<std::uint32_t>(entries_.size()));
  }

  // Calls visit(node) for the nodes that may lie within `width` of the segment ab (at least all
  // that do), until visit returns false; returns false then.
  template <class Visit>
  bool near_segment(Point a, Point b, double width, Visit&& visit) const {
    if (branches_.empty()) return true;
    // Only the entries below `size` are read, each after it is written.
    std::array<std::uint32_t, 2 * std::numeric_limits<std::uint32_t>::digits> stack;
    std::size_t size = 0;
    stack[size++] = 0;
    while (size > 0) {
      const std::uint32_t index = stack[--size];
      const Branch& branch = branches_[index];
      if (!may_come_near(branch.box, a, b, width)) continue;
      if (branch.right == 0) {
        for (std::uint32_t i = branch.begin; i < branch.end; ++i) {
          const Point p = entries_[i].position;
          if (may_come_near({p, p}, a, b, width) && !visit(entries_[i].id)) return false;
        }
        continue;
      }
      stack[size++] = branch.right;
      stack[size++] = index + 1;
    }
    return true;
  }

 private:
  static constexpr std::uint32_t kLeafSize = 8;

  struct Entry {
    Point position;
    std::uint32_t id = 0;
  };

  // The nodes entries_[begin, end); the left branch follows its parent, `right` is 0 at a leaf.
  struct Branch {
    BoundingBox box;
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
    std::uint32_t right = 0;
  };

  std::uint32_t build(std::uint32_t begin, std::uint32_t end) {
    const auto index = static_cast<std::uint32_t>(branches_.size());
    BoundingBox box{entries_[begin].position, entries_[begin].position};
    for (std::uint32_t i = begin + 1; i < end; ++i) {
      box = merged(box, {entries_[i].position, entries_[i].position});
    }
    branches_.push_back({box, begin, end, 0});
    if (end - begin <= kLeafSize) return index;
    const bool along_x = box.width() >= box.height();
    const std::uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(entries_.begin() + begin, entries_.begin() + middle, entries_.begin() + end,
                     [&](const Entry& p, const Entry& q) {
                       const double u = along_x ? p.position.x : p.position.y;
                       const double v = along_x ? q.position.x : q.position.y;
                       return u < v || (u == v && p.id < q.id);
                     });
    build(begin, middle);
    const std::uint32_t right = build(middle, end);
    branches_[index].right = right;
    return index;
  }

  LargeArray<Entry> entries_;
  LargeArray<Branch> branches_;
};

// Lists of segments or edges by node or vertex, in one array.
struct Incidence {
  std::vector<std::uint32_t> start;  // the items of node k are items[start[k], start[k + 1])
  std::vector<std::uint32_t> items;

  [[nodiscard]] std::span<const std::uint32_t> of(std::size_t k) const {
    return {items.data() + start[k], start[k + 1] - start[k]};
  }
};

// Builds the lists from (key, item) pairs given twice: once to count, once to fill.
template <class ForEachPair>
Incidence incidence(std::size_t keys, ForEachPair&& for_each_pair) {
  Incidence lists;
  lists.start.assign(keys + 1, 0);
  for_each_pair([&](std::size_t key, std::uint32_t) { ++lists.start[key + 1]; });
  for (std::size_t k = 0; k < keys; ++k) lists.start[k + 1] += lists.start[k];
  lists.items.resize(lists.start[keys]);
  std::vector<std::uint32_t> next(lists.start.begin(), lists.start.end() - 1);
  for_each_pair([&](std::size_t key, std::uint32_t item) { lists.items[next[key]++] = item; });
  return lists;
}

// The new nodes of an edge with strips are shown to lie within kOffsetBounds of its rounding
// bounds of its line. Its strips then lie within 2^(1/2) times that of their chords (the ends
// of a chord are at most 2^(1/2) times as far from the line along the minor axis as across it),
// and its chords within as much of the edge: within kStripReach bounds.
constexpr double kOffsetBounds = 2.0;
constexpr double kStripReach = 3.0;

class FaithfulnessTest {
 public:
  FaithfulnessTest(const Domain& domain, const Discretization& result)
      : domain_(domain),
        result_(result),
        curved_(result.edges.size(), false),
        off_line_(result.edges.size(), false),
        rounding_(result.edges.size(), 0.0) {
    // An edge whose chords may stray from it: a curve, or a straight edge with a node off its
    // line. Only these get caps, and only these are raised or lowered.
    std::vector<Curve> curves;
    std::size_t cap_count = 0;
    for (EdgeId e = 0; e < result.edges.size(); ++e) {
      const EdgeDiscretization& record = result.edges[e];
      if (!record.discretized) continue;
      Curve curve = domain.curve(e);
      if (curve.is_straight()) {
        const Point start = domain.vertices[domain.edges[e].first].position;
        const Point end = domain.vertices[domain.edges[e].second].position;
        for (std::uint32_t k = 0; k < record.new_nodes && !off_line_[e]; ++k) {
          off_line_[e] = turn(start, end, result.nodes[record.first_node + k].position) != 0;
        }
        if (off_line_[e]) {
          cap_count += record.new_nodes + 1;
          rounding_[e] = rounding_bound(start, end);
        }
        continue;
      }
      curved_[e] = true;
      cap_count += record.new_nodes + 1;
      curves.push_back(std::move(curve));
    }
    if (cap_count == 0) return;
    caps_.caps.reserve(cap_count);
    caps_.boxes.reserve(cap_count);
    caps_.points.reserve(3 * cap_count);
    cap_of_segment_.assign(result.segments.size(), kNoCap);
    auto curve = curves.begin();
    for (EdgeId e = 0; e < result.edges.size(); ++e) {
      if (!curved_[e] && !off_line_[e]) continue;
      const EdgeDiscretization& record = result.edges[e];
      const std::uint32_t last = record.first_segment + record.new_nodes;
      for (std::uint32_t k = record.first_segment; k <= last; ++k) {
        cap_of_segment_[k] = static_cast<std::uint32_t>(caps_.caps.size());
        if (off_line_[e]) {
          add_strip(result, k, rounding_[e], caps_);
        } else {
          add_cap(*curve, result.segments[k], k, caps_);
        }
      }
      if (curved_[e]) ++curve;
    }
    // The chords, then the nodes at the end of no segment (isolated vertices, vertices of edges
    // that are not discretised), which no chord's box brings to the caps.
    probes_.reserve(result.segments.size());
    std::vector<bool> on_segment(result.nodes.size(), false);
    for (const BoundarySegment& chord : result.segments) {
      on_segment[chord.first] = true;
      on_segment[chord.second] = true;
      probes_.push_back(
          box_of_segment(result.nodes[chord.first].position, result.nodes[chord.second].position));
    }
    for (std::uint32_t i = 0; i < result.nodes.size(); ++i) {
      if (on_segment[i]) continue;
      lonely_.push_back(i);
      probes_.push_back({result.nodes[i].position, result.nodes[i].position});
    }
    unfaithful_.assign(result.edges.size(), false);
  }

  [[nodiscard]] bool has_caps() const { return !caps_.caps.empty(); }

  // Pairs of tree nodes for the descent: all of them without strips, where nothing else would
  // test the caps.
  [[nodiscard]] std::size_t budget(std::size_t pairs_per_item) const {
    const bool strips = std::any_of(off_line_.begin(), off_line_.end(), [](bool b) { return b; });
    const std::size_t items = probes_.size() + caps_.caps.size();
    if (!strips || pairs_per_item > kUnlimited / items) return kUnlimited;
    return pairs_per_item * items;
  }

  // Runs the descent; returns false when it stopped at the budget.
  bool test_all(std::size_t budget) {
    const std::size_t chords = result_.segments.size();
    const BoxTree probe_tree(probes_);
    const BoxTree cap_tree(caps_.boxes);
    return for_each_meeting_pair(probe_tree, cap_tree, budget, [&](std::size_t i, std::size_t c) {
      if (i < chords) {
        test_chord(static_cast<std::uint32_t>(i), c);
      } else {
        test_node(lonely_[i - chords], c);
      }
      return true;
    });
  }

  [[nodiscard]] bool any_unfaithful() const {
    return std::find(unfaithful_.begin(), unfaithful_.end(), true) != unfaithful_.end();
  }

  void forget() { unfaithful_.assign(unfaithful_.size(), false); }

  [[nodiscard]] std::vector<EdgeId> unfaithful_edges() const {
    std::vector<EdgeId> edges;
    for (EdgeId e = 0; e < unfaithful_.size(); ++e) {
      if (unfaithful_[e]) edges.push_back(e);
    }
    return edges;
  }

  // No pair of a probe and a cap that the descent visits would name an edge (see the file's
  // comment). False may also mean that a bound could not be shown.
  [[nodiscard]] bool clear_without_descent() const {
    return curved_pairs_clear() && nodes_within_rounding() && strips_clear_of_nodes() &&
           separate_edges_apart() && chords_apart_at_vertices();
  }

 private:
  static constexpr std::uint32_t kNoCap = std::numeric_limits<std::uint32_t>::max();

  [[nodiscard]] bool may_stray(EdgeId e) const {
    return e != kInvalid && (curved_[e] || off_line_[e]);
  }

  // The node lies in cap c and is no end of it (nor, for a strip, on the strip's own edge).
  [[nodiscard]] bool node_in_cap(std::uint32_t node, std::size_t c) const {
    const BoundarySegment& s = result_.segments[caps_.caps[c].segment];
    if (node == s.first || node == s.second) return false;
    const Point p = result_.nodes[node].position;
    if (!inside(caps_.boxes[c], p)) return false;
    if (!caps_.caps[c].straight) return hull_holds(caps_.hull(c), p);
    // The edge's own nodes and end vertices lie on its strips by construction.
    const DomainEdge& edge = domain_.edges[s.edge];
    if (result_.nodes[node].edge == s.edge || node == edge.first || node == edge.second) {
      return false;
    }
    const std::span<const Point> chord = caps_.hull(c);
    return strip_holds(domain_.vertices[edge.first].position,
                       domain_.vertices[edge.second].position, chord[0], chord[1], p);
  }

  // Chord j, another sub-edge's, meets cap c other than at their common ends.
  [[nodiscard]] bool chord_meets_cap(std::uint32_t j, std::size_t c) const {
    if (caps_.caps[c].segment == j) return false;
    const BoundarySegment& chord = result_.segments[j];
    const BoundarySegment& s = result_.segments[caps_.caps[c].segment];
    const Point a = result_.nodes[chord.first].position;
    const Point b = result_.nodes[chord.second].position;
    const std::span<const Point> hull = caps_.hull(c);
    const bool shares_a = chord.first == s.first || chord.first == s.second;
    const bool shares_b = chord.second == s.first || chord.second == s.second;
    if (shares_a && shares_b) return true;
    if (shares_a) return !leaves_hull_at(hull, a, b);
    if (shares_b) return !leaves_hull_at(hull, b, a);
    return segment_meets_hull(a, b, hull);
  }

  // What test_chord would find with no edge named yet.
  [[nodiscard]] bool chord_hits_cap(std::uint32_t j, std::size_t c) const {
    const BoundarySegment& chord = result_.segments[j];
    return node_in_cap(chord.first, c) || node_in_cap(chord.second, c) || chord_meets_cap(j, c);
  }

  void test_node(std::uint32_t node, std::size_t c) {
    const BoundarySegment& s = result_.segments[caps_.caps[c].segment];
    if (unfaithful_[s.edge] || !node_in_cap(node, c)) return;
    unfaithful_[s.edge] = true;
    if (caps_.caps[c].straight && may_stray(result_.nodes[node].edge)) {
      unfaithful_[result_.nodes[node].edge] = true;
    }
  }

  void test_chord(std::uint32_t j, std::size_t c) {
    const BoundarySegment& chord = result_.segments[j];
    test_node(chord.first, c);
    test_node(chord.second, c);
    if (!chord_meets_cap(j, c)) return;
    // Either chord may be the one that cuts across the other's curve or line.
    unfaithful_[result_.segments[caps_.caps[c].segment].edge] = true;
    if (may_stray(chord.edge)) unfaithful_[chord.edge] = true;
  }

  [[nodiscard]] bool straight_chord(std::uint32_t j) const {
    return !curved_[result_.segments[j].edge];
  }

  // The pairs with a curved cap, and those of a curved edge's chord with a strip, through the
  // boxes as the descent tests them.
  [[nodiscard]] bool curved_pairs_clear() const {
    const std::size_t chords = result_.segments.size();
    LargeArray<BoundingBox> curved_boxes;
    LargeArray<BoundingBox> strip_boxes;
    std::vector<std::uint32_t> curved_caps;
    std::vector<std::uint32_t> strips;
    for (std::uint32_t c = 0; c < caps_.caps.size(); ++c) {
      (caps_.caps[c].straight ? strips : curved_caps).push_back(c);
      (caps_.caps[c].straight ? strip_boxes : curved_boxes).push_back(caps_.boxes[c]);
    }
    if (!curved_caps.empty()) {
      const BoxTree probe_tree(probes_);
      const BoxTree cap_tree(curved_boxes);
      const bool clear = for_each_meeting_pair(
          probe_tree, cap_tree, kUnlimited, [&](std::size_t i, std::size_t k) {
            const std::size_t c = curved_caps[k];
            return i < chords ? !chord_hits_cap(static_cast<std::uint32_t>(i), c)
                              : !node_in_cap(lonely_[i - chords], c);
          });
      if (!clear) return false;
    }
    LargeArray<BoundingBox> curved_chord_boxes;
    std::vector<std::uint32_t> curved_chords;
    for (std::uint32_t j = 0; j < chords; ++j) {
      if (straight_chord(j)) continue;
      curved_chords.push_back(j);
      curved_chord_boxes.push_back(probes_[j]);
    }
    if (curved_chords.empty() || strips.empty()) return true;
    const BoxTree chord_tree(curved_chord_boxes);
    const BoxTree strip_tree(strip_boxes);
    return for_each_meeting_pair(
        chord_tree, strip_tree, kUnlimited,
        [&](std::size_t i, std::size_t k) { return !chord_hits_cap(curved_chords[i], strips[k]); });
  }

  // Every new node of a straight edge with strips lies within kOffsetBounds of its rounding
  // bounds of the line.
  [[nodiscard]] bool nodes_within_rounding() const {
    for (EdgeId e = 0; e < result_.edges.size(); ++e) {
      if (!off_line_[e]) continue;
      const Point start = domain_.vertices[domain_.edges[e].first].position;
      const Point end = domain_.vertices[domain_.edges[e].second].position;
      const double dx = end.x - start.x;
      const double dy = end.y - start.y;
      // The distance times the length, against the bound times the length's largest component.
      const double allowed =
          kOffsetBounds * rounding_[e] * std::max(std::abs(dx), std::abs(dy)) * (1 - kFilterSlack);
      const EdgeDiscretization& record = result_.edges[e];
      for (std::uint32_t k = 0; k < record.new_nodes; ++k) {
        const Point p = result_.nodes[record.first_node + k].position;
        const double u = dx * (p.y - start.y);
        const double v = dy * (p.x - start.x);
        const double error = kFilterSlack * (std::abs(u) + std::abs(v)) + kFilterFloor;
        if (!(std::abs(u - v) + error <= allowed)) return false;
      }
    }
    return true;
  }

  // Along each straight chord: the nodes in its strip, the chords with an end in the strip or
  // on its chord, and the strips with an end on it.
  [[nodiscard]] bool strips_clear_of_nodes() const {
    std::vector<std::uint32_t> all(result_.nodes.size());
    std::iota(all.begin(), all.end(), 0u);
    const PointTree nodes(result_, all);
    const Incidence segments_at = incidence(result_.nodes.size(), [&](auto&& add) {
      for (std::uint32_t j = 0; j < result_.segments.size(); ++j) {
        add(result_.segments[j].first, j);
        add(result_.segments[j].second, j);
      }
    });
    for (std::uint32_t j = 0; j < result_.segments.size(); ++j) {
      if (!straight_chord(j)) continue;
      const BoundarySegment& chord = result_.segments[j];
      const std::uint32_t strip = cap_of_segment_[j];
      const double width = strip == kNoCap ? 0.0 : kStripReach * rounding_[chord.edge];
      const bool clear = nodes.near_segment(
          result_.nodes[chord.first].position, result_.nodes[chord.second].position, width,
          [&](std::uint32_t node) {
            if (strip != kNoCap) {
              if (node_in_cap(node, strip)) return false;
              for (const std::uint32_t other : segments_at.of(node)) {
                if (chord_hits_cap(other, strip)) return false;
              }
            }
            for (const std::uint32_t other : segments_at.of(node)) {
              const std::uint32_t other_strip = cap_of_segment_[other];
              if (other_strip != kNoCap && other_strip != strip &&
                  caps_.caps[other_strip].straight && chord_hits_cap(j, other_strip)) {
                return false;
              }
            }
            return true;
          });
      if (!clear) return false;
    }
    return true;
  }

  [[nodiscard]] bool straight_and_discretized(EdgeId e) const {
    return result_.edges[e].discretized && !curved_[e];
  }

  // Two straight edges without a common vertex, one of them with strips, are further apart
  // than their chords can reach: no vertex of the one comes that close to the other.
  [[nodiscard]] bool separate_edges_apart() const {
    double widest = 0.0;
    for (const double bound : rounding_) widest = std::max(widest, bound);
    const Incidence edges_at = straight_edges_at_vertices();
    std::vector<std::uint32_t> vertices;
    for (VertexId v = 0; v < domain_.vertices.size(); ++v) {
      if (!edges_at.of(v).empty()) vertices.push_back(static_cast<std::uint32_t>(v));
    }
    const PointTree tree(result_, vertices);
    for (EdgeId e = 0; e < domain_.edges.size(); ++e) {
      if (!straight_and_discretized(e)) continue;
      const DomainEdge& edge = domain_.edges[e];
      const Point start = domain_.vertices[edge.first].position;
      const Point end = domain_.vertices[edge.second].position;
      const bool apart = tree.near_segment(
          start, end, kStripReach * (rounding_[e] + widest), [&](std::uint32_t v) {
            if (v == edge.first || v == edge.second) return true;
            const Point p = domain_.vertices[v].position;
            for (const std::uint32_t other : edges_at.of(v)) {
              const double reach = kStripReach * (rounding_[e] + rounding_[other]);
              if (reach > 0.0 && may_come_near({p, p}, start, end, reach)) return false;
            }
            return true;
          });
      if (!apart) return false;
    }
    return true;
  }

  [[nodiscard]] Incidence straight_edges_at_vertices() const {
    return incidence(domain_.vertices.size(), [&](auto&& add) {
      for (EdgeId e = 0; e < domain_.edges.size(); ++e) {
        if (!straight_and_discretized(e)) continue;
        add(domain_.edges[e].first, static_cast<std::uint32_t>(e));
        if (domain_.edges[e].second != domain_.edges[e].first) {
          add(domain_.edges[e].second, static_cast<std::uint32_t>(e));
        }
      }
    });
  }

  // How far from their common vertex v two straight edges' chords may meet: points within
  // `reach_e` of the one line and `reach_f` of the other lie within (reach_e + reach_f) / sin of
  // the angle of v, and when the edges leave v at more than a right angle, within
  // 2 (reach_e + reach_f) of v. Infinite when the angle is too small to bound.
  [[nodiscard]] double meeting_radius(VertexId v, EdgeId e, EdgeId f) const {
    const auto away = [&](EdgeId g) {
      const DomainEdge& edge = domain_.edges[g];
      const Point far = domain_.vertices[edge.first == v ? edge.second : edge.first].position;
      const Point at = domain_.vertices[v].position;
      return Point{far.x - at.x, far.y - at.y};
    };
    const Point de = away(e);
    const Point df = away(f);
    const double reach = kStripReach * (rounding_[e] + rounding_[f]);
    const double cross_error =
        kFilterSlack * (std::abs(de.x * df.y) + std::abs(de.y * df.x)) + kFilterFloor;
    const double sine = (std::abs(de.x * df.y - de.y * df.x) - cross_error) /
                        (std::hypot(de.x, de.y) * std::hypot(df.x, df.y) * (1 + kFilterSlack));
    double radius = sine > 0.0 ? reach / sine : std::numeric_limits<double>::infinity();
    const double dot_error =
        kFilterSlack * (std::abs(de.x * df.x) + std::abs(de.y * df.y)) + kFilterFloor;
    if (de.x * df.x + de.y * df.y < -dot_error) radius = std::min(radius, 2 * reach);
    return radius * (1 + kFilterSlack);
  }

  // Calls visit(j) for the chords j of straight edge e from its vertex v on while they come
  // within `radius` of v along the edge's main axis (the later ones lie further), until visit
  // returns false; returns false then.
  template <class Visit>
  bool for_each_chord_near(VertexId v, EdgeId e, double radius, Visit&& visit) const {
    const DomainEdge& edge = domain_.edges[e];
    const EdgeDiscretization& record = result_.edges[e];
    const Point start = domain_.vertices[edge.first].position;
    const Point end = domain_.vertices[edge.second].position;
    const bool along_x = std::abs(end.x - start.x) >= std::abs(end.y - start.y);
    const double at = along_x ? domain_.vertices[v].position.x : domain_.vertices[v].position.y;
    const auto distance = [&](std::uint32_t node) {
      const Point p = result_.nodes[node].position;
      return std::abs((along_x ? p.x : p.y) - at);
    };
    for (std::uint32_t k = 0; k <= record.new_nodes; ++k) {
      const std::uint32_t j =
          edge.first == v ? record.first_segment + k : record.first_segment + record.new_nodes - k;
      const BoundarySegment& chord = result_.segments[j];
      if (std::min(distance(chord.first), distance(chord.second)) > radius) return true;
      if (!visit(j)) return false;
    }
    return true;
  }

  // Two straight edges with a common vertex, one of them with strips: the pairs of their chords
  // near the vertex. One edge's chords meet only where they share a node.
  [[nodiscard]] bool chords_apart_at_vertices() const {
    const Incidence edges_at = straight_edges_at_vertices();
    for (VertexId v = 0; v < domain_.vertices.size(); ++v) {
      const std::span<const std::uint32_t> edges = edges_at.of(v);
      for (std::size_t i = 0; i < edges.size(); ++i) {
        const EdgeId e = edges[i];
        if (domain_.edges[e].first == domain_.edges[e].second) return false;
        for (std::size_t k = i + 1; k < edges.size(); ++k) {
          const EdgeId f = edges[k];
          if (!off_line_[e] && !off_line_[f]) continue;
          const double radius = meeting_radius(v, e, f);
          const bool apart = for_each_chord_near(v, e, radius, [&](std::uint32_t j) {
            return for_each_chord_near(v, f, radius, [&](std::uint32_t m) {
              return !(off_line_[e] && chord_hits_cap(m, cap_of_segment_[j])) &&
                     !(off_line_[f] && chord_hits_cap(j, cap_of_segment_[m]));
            });
          });
          if (!apart) return false;
        }
      }
    }
    return true;
  }

  const Domain& domain_;
  const Discretization& result_;
  std::vector<bool> curved_;
  std::vector<bool> off_line_;
  std::vector<double> rounding_;  // the rounding bound of an edge with strips, else 0
  CapSet caps_;
  LargeArray<std::uint32_t> cap_of_segment_;  // kNoCap for a straight edge without strips
  LargeArray<BoundingBox> probes_;
  std::vector<std::uint32_t> lonely_;
  std::vector<bool> unfaithful_;
};

}  // namespace

std::vector<EdgeId> edges_with_unfaithful_chords(const Domain& domain, const Discretization& result,
                                                 std::size_t descent_pairs_per_item) {
  FaithfulnessTest test(domain, result);
  if (!test.has_caps()) return {};
  if (!test.test_all(test.budget(descent_pairs_per_item))) {
    if (!test.any_unfaithful() && test.clear_without_descent()) return {};
    test.forget();
    test.test_all(kUnlimited);
  }
  return test.unfaithful_edges();
}

}  // namespace planemesh::detail
