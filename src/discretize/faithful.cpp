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
#include "discretize/faithful.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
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

// The strip of a straight sub-edge: a box around its chord wide enough for the rounding of its
// ends off the edge (a few ulps of the edge's largest coordinate, or of the smallest subnormal).
void add_strip(const Discretization& result, std::uint32_t segment, double magnitude,
               CapSet& caps) {
  const BoundarySegment& s = result.segments[segment];
  const Point a = result.nodes[s.first].position;
  const Point b = result.nodes[s.second].position;
  constexpr double kRoundingUlps = 16.0;
  const double margin = kRoundingUlps * std::numeric_limits<double>::epsilon() * magnitude +
                        kRoundingUlps * std::numeric_limits<double>::denorm_min();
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
// meet are a few times as many as the pairs of boxes, with no logarithm per box.
template <class Visit>
void for_each_meeting_pair(const BoxTree& a, const BoxTree& b, Visit&& visit) {
  // Depth-first, with at most one pending pair per level of either tree.
  std::array<std::pair<std::size_t, std::size_t>, 4 * std::numeric_limits<std::size_t>::digits>
      stack{};
  std::size_t size = 0;
  stack[size++] = {1, 1};
  while (size > 0) {
    const auto [k, m] = stack[--size];
    if (!overlap(a.box(k), b.box(m))) continue;
    const bool a_leaf = k >= a.leaves();
    const bool b_leaf = m >= b.leaves();
    if (a_leaf && b_leaf) {
      visit(k - a.leaves(), m - b.leaves());
    } else if (b_leaf || (!a_leaf && std::bit_width(k) <= std::bit_width(m))) {
      stack[size++] = {2 * k + 1, m};
      stack[size++] = {2 * k, m};
    } else {
      stack[size++] = {k, 2 * m + 1};
      stack[size++] = {k, 2 * m};
    }
  }
}

}  // namespace

std::vector<EdgeId> edges_with_unfaithful_chords(const Domain& domain,
                                                 const Discretization& result) {
  // An edge whose chords may stray from it: a curve, or a straight edge with a node off its
  // line. Only these get caps, and only these are raised or lowered.
  std::vector<bool> curved(result.edges.size(), false);
  std::vector<bool> off_line(result.edges.size(), false);
  std::vector<Curve> curves;
  std::size_t cap_count = 0;
  for (EdgeId e = 0; e < result.edges.size(); ++e) {
    const EdgeDiscretization& record = result.edges[e];
    if (!record.discretized) continue;
    Curve curve = domain.curve(e);
    if (curve.is_straight()) {
      const Point start = domain.vertices[domain.edges[e].first].position;
      const Point end = domain.vertices[domain.edges[e].second].position;
      for (std::uint32_t k = 0; k < record.new_nodes && !off_line[e]; ++k) {
        off_line[e] = turn(start, end, result.nodes[record.first_node + k].position) != 0;
      }
      if (off_line[e]) cap_count += record.new_nodes + 1;
      continue;
    }
    curved[e] = true;
    cap_count += record.new_nodes + 1;
    curves.push_back(std::move(curve));
  }
  if (cap_count == 0) return {};
  CapSet caps;
  caps.caps.reserve(cap_count);
  caps.boxes.reserve(cap_count);
  caps.points.reserve(3 * cap_count);
  auto curve = curves.begin();
  for (EdgeId e = 0; e < result.edges.size(); ++e) {
    if (!curved[e] && !off_line[e]) continue;
    const EdgeDiscretization& record = result.edges[e];
    const std::uint32_t last = record.first_segment + record.new_nodes;
    if (off_line[e]) {
      const Point start = domain.vertices[domain.edges[e].first].position;
      const Point end = domain.vertices[domain.edges[e].second].position;
      const double magnitude =
          std::max({std::abs(start.x), std::abs(start.y), std::abs(end.x), std::abs(end.y)});
      for (std::uint32_t k = record.first_segment; k <= last; ++k) {
        add_strip(result, k, magnitude, caps);
      }
      continue;
    }
    for (std::uint32_t k = record.first_segment; k <= last; ++k) {
      add_cap(*curve, result.segments[k], k, caps);
    }
    ++curve;
  }
  // The chords, then the nodes at the end of no segment (isolated vertices, vertices of edges
  // that are not discretised), which no chord's box brings to the caps.
  LargeArray<BoundingBox> probes;
  probes.reserve(result.segments.size());
  std::vector<bool> on_segment(result.nodes.size(), false);
  for (const BoundarySegment& chord : result.segments) {
    on_segment[chord.first] = true;
    on_segment[chord.second] = true;
    probes.push_back(
        box_of_segment(result.nodes[chord.first].position, result.nodes[chord.second].position));
  }
  std::vector<std::uint32_t> lonely;
  for (std::uint32_t i = 0; i < result.nodes.size(); ++i) {
    if (on_segment[i]) continue;
    lonely.push_back(i);
    probes.push_back({result.nodes[i].position, result.nodes[i].position});
  }

  std::vector<bool> unfaithful(result.edges.size(), false);
  const auto may_stray = [&](EdgeId e) { return e != kInvalid && (curved[e] || off_line[e]); };
  const auto test_node = [&](std::uint32_t node, std::size_t c) {
    const BoundarySegment& s = result.segments[caps.caps[c].segment];
    if (node == s.first || node == s.second || unfaithful[s.edge]) return;
    const Point p = result.nodes[node].position;
    if (!inside(caps.boxes[c], p)) return;
    if (!caps.caps[c].straight) {
      if (hull_holds(caps.hull(c), p)) unfaithful[s.edge] = true;
      return;
    }
    // The edge's own nodes and end vertices lie on its strips by construction.
    const DomainEdge& edge = domain.edges[s.edge];
    if (result.nodes[node].edge == s.edge || node == edge.first || node == edge.second) return;
    const std::span<const Point> chord = caps.hull(c);
    if (!strip_holds(domain.vertices[edge.first].position, domain.vertices[edge.second].position,
                     chord[0], chord[1], p)) {
      return;
    }
    unfaithful[s.edge] = true;
    if (may_stray(result.nodes[node].edge)) unfaithful[result.nodes[node].edge] = true;
  };
  const auto test_chord = [&](std::uint32_t j, std::size_t c) {
    const BoundarySegment& chord = result.segments[j];
    test_node(chord.first, c);
    test_node(chord.second, c);
    const BoundarySegment& s = result.segments[caps.caps[c].segment];
    if (caps.caps[c].segment == j) return;
    const Point a = result.nodes[chord.first].position;
    const Point b = result.nodes[chord.second].position;
    const std::span<const Point> hull = caps.hull(c);
    const bool shares_a = chord.first == s.first || chord.first == s.second;
    const bool shares_b = chord.second == s.first || chord.second == s.second;
    bool meets = false;
    if (shares_a && shares_b) {
      meets = true;
    } else if (shares_a) {
      meets = !leaves_hull_at(hull, a, b);
    } else if (shares_b) {
      meets = !leaves_hull_at(hull, b, a);
    } else {
      meets = segment_meets_hull(a, b, hull);
    }
    if (!meets) return;
    // Either chord may be the one that cuts across the other's curve or line.
    unfaithful[s.edge] = true;
    if (may_stray(chord.edge)) unfaithful[chord.edge] = true;
  };
  const std::size_t chords = result.segments.size();
  const BoxTree probe_tree(probes);
  const BoxTree cap_tree(caps.boxes);
  for_each_meeting_pair(probe_tree, cap_tree, [&](std::size_t i, std::size_t c) {
    if (i < chords) {
      test_chord(static_cast<std::uint32_t>(i), c);
    } else {
      test_node(lonely[i - chords], c);
    }
  });
  std::vector<EdgeId> edges;
  for (EdgeId e = 0; e < unfaithful.size(); ++e) {
    if (unfaithful[e]) edges.push_back(e);
  }
  return edges;
}

}  // namespace planemesh::detail
