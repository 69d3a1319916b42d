// The refinement loop of Fig. 19 and its guaranteed-quality variant (see refine.hpp).
//
// Segment splits (both modes) do not insert the node into the constrained edge: the edge is
// released, the node (on the curve, or at the chord's midpoint rounded to doubles) is inserted as
// a free node, and the two halves become constrained edges again, each split further on its curve
// should it be missing. The triangulation stays exactly valid whatever the node's rounding or
// bulge; the triangles the split changed are then relabelled from the sides of the new halves.
#include "planemesh/refine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "delaunay/locate.hpp"
#include "delaunay/point_inserter.hpp"
#include "planemesh/error.hpp"
#include "planemesh/monitor.hpp"
#include "refine/bad_triangles.hpp"
#include "refine/placement.hpp"
#include "refine/triangle_heap.hpp"
#include "refine/walk.hpp"
#include "regions/face_labels.hpp"

namespace planemesh {

std::string_view placement_name(Placement placement) {
  switch (placement) {
    case Placement::kMidpoint:
      return "midpoint";
    case Placement::kCentroid:
      return "centroid";
    case Placement::kCircumcentre:
      return "circumcentre";
    case Placement::kOffcentre:
      return "offcentre";
  }
  return "?";
}

Placement parse_placement(std::string_view name) {
  for (const Placement p : {Placement::kMidpoint, Placement::kCentroid, Placement::kCircumcentre,
                            Placement::kOffcentre}) {
    if (name == placement_name(p)) return p;
  }
  throw Error(ErrorCode::kInvalidInput,
              "unknown placement '" + std::string(name) +
                  "' (accepted: midpoint, centroid, circumcentre, offcentre)");
}

double default_threshold(QualityCriterion criterion) {
  switch (criterion) {
    case QualityCriterion::kWeighted:
      return 2.0;  // §5.2.1: the optimum is about 2
    case QualityCriterion::kSize:
      return 1.0;  // the requested area itself
    default:
      return 0.8;  // §5.2.4: below 1 for the shape criteria
  }
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::uint64_t edge_key(VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

double squared_length(const Point& a, const Point& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  return dx * dx + dy * dy;
}

double equilateral_area(double squared_edge) {
  return std::sqrt(3.0) / 4.0 * squared_edge;
}

void check_options(const RefineOptions& o) {
  auto fail = [](const std::string& text) { throw Error(ErrorCode::kInvalidInput, text); };
  if (!(o.min_angle_degrees >= 0.0 && o.min_angle_degrees <= 40.0))
    fail("the minimum angle must lie in [0, 40] degrees");
  if (o.max_area && !(*o.max_area > 0.0 && std::isfinite(*o.max_area)))
    fail("the maximum area must be positive and finite");
  if (o.threshold && !(*o.threshold > 0.0 && std::isfinite(*o.threshold)))
    fail("the quality threshold must be positive and finite");
  if (!(o.centroid_factor > 0.0 && std::isfinite(o.centroid_factor)))
    fail("the centroid factor must be positive and finite");
  if (o.mode == RefineMode::kGuaranteed && o.placement &&
      (*o.placement == Placement::kMidpoint || *o.placement == Placement::kCentroid))
    fail("the guaranteed mode places nodes at circumcentres or off-centres only");
}

// Why a triangle that fails the criterion is not refined.
enum class Exemption : std::uint8_t { kNone, kSmallAngle, kMinArea };

struct Assessment {
  double key;  // below the threshold: refine
  Exemption exemption;
  bool skinny = false;  // guaranteed mode: fails the angle bound
};

// Concentric shells: a node that split a segment next to a domain vertex at a power-of-two
// distance from it remembers the vertex and the exponent.
struct ShellTag {
  VertexId apex = kInvalid;
  int exponent = 0;
};

class Refiner {
 public:
  Refiner(BoundaryTriangulation& boundary, const Domain& domain, const Subdivision& faces,
          const RefineOptions& options, StageMonitor* monitor)
      : boundary_(boundary),
        mesh_(boundary.mesh),
        domain_(domain),
        faces_(faces),
        options_(options),
        guaranteed_(options.mode == RefineMode::kGuaranteed),
        placement_(options.placement.value_or(guaranteed_ ? Placement::kOffcentre
                                                          : Placement::kCircumcentre)),
        threshold_(guaranteed_ ? 1.0
                               : options.threshold.value_or(default_threshold(options.criterion))),
        length_weights_(guaranteed_ ? options.size_from_boundary
                                    : options.criterion == QualityCriterion::kWeighted),
        inserter_(mesh_, options.retriangulation),
        monitor_(monitor),
        max_nodes_(monitor ? monitor->max_nodes() : std::numeric_limits<std::size_t>::max()),
        max_inner_nodes_(options.max_inner_nodes.value_or(RefineOptions::kDefaultMaxInnerNodes)) {
    if (guaranteed_ && options.min_angle_degrees == 0.0 && placement_ == Placement::kOffcentre)
      placement_ = Placement::kCircumcentre;
    const double angle = options.min_angle_degrees * std::numbers::pi / 180.0;
    small_input_angle_ = angle;
    // The smallest angle of a triangle is asin(shortest edge / (2 R)).
    min_ratio_ = 2.0 * std::sin(angle);
    shell_base_ratio2_ = std::pow(2.0 * std::sin(0.5 * angle), 2);
    offcentre_angle_ = options.min_angle_degrees > 0.0 ? options.min_angle_degrees : 30.0;
    nodes_in_face_.assign(faces.faces.size(), 0);
    splits_on_edge_.assign(domain.edges.size(), 0);
    curves_.reserve(domain.edges.size());
    for (EdgeId e = 0; e < domain.edges.size(); ++e) curves_.push_back(domain.curve(e));
  }

  RefineStats run() {
    const auto start = Clock::now();
    label_triangles();
    index_segments();
    set_weights();
    build_area_bounds();
    if (monitor_) {
      stats_.estimated_nodes = estimate_nodes();
      check_estimate();
    }
    for (TriangleId t = 0; t < mesh_.triangle_capacity(); ++t) {
      if (mesh_.is_live(t)) update(t);
    }
    if (ruppert()) {
      for (std::size_t i = 0; i < boundary_.segments.size(); ++i) {
        const ConstraintSegment& s = boundary_.segments[i];
        if (is_encroached(s.a, s.b)) queue_.emplace_back(s.a, s.b);
      }
    }
    first_nodes_ = nodes();
    loop();
    count_leftovers();
    stats_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return stats_;
  }

 private:
  [[nodiscard]] bool splitting_allowed() const { return options_.boundary_steiner; }
  // Segments are split when encroached (Ruppert) only in the guaranteed mode.
  [[nodiscard]] bool ruppert() const { return guaranteed_ && options_.boundary_steiner; }
  [[nodiscard]] bool filled(TriangleId t) const { return mesh_.region(t) >= 0; }
  [[nodiscard]] std::size_t added() const { return stats_.inserted_nodes + stats_.segment_splits; }
  // Nodes of the mesh, the enclosing rectangle's four corners aside.
  [[nodiscard]] std::size_t nodes() const { return mesh_.vertex_count() - 4; }

  // --- set-up -----------------------------------------------------------------------------
  void label_triangles() {
    const std::vector<int> label = flood_face_labels(mesh_, boundary_.segments, faces_);
    for (TriangleId t = 0; t < mesh_.triangle_capacity(); ++t) {
      if (mesh_.is_live(t)) mesh_.set_region(t, label[t] == kUnlabelled ? kEmptyFace : label[t]);
    }
  }

  void index_segments() {
    segment_of_.reserve(2 * boundary_.segments.size());
    for (std::size_t i = 0; i < boundary_.segments.size(); ++i) {
      const ConstraintSegment& s = boundary_.segments[i];
      segment_of_[edge_key(s.a, s.b)] = static_cast<std::uint32_t>(i);
    }
    edge_of_node_.assign(mesh_.vertex_count(), kInvalid);
    for (const ConstraintSegment& s : boundary_.segments) {
      for (const VertexId v : {s.a, s.b}) {
        if (!(mesh_.vertex_flags(v) & kVertexFixed)) edge_of_node_[v] = s.edge;
      }
    }
    find_small_input_angles();
  }

  // Pairs of domain edges that meet at a vertex at an angle below the bound, measured between
  // their first segments, where the angle lies inside a filled face (the small angle between two
  // spikes of a star lies outside it, and its vertex is an ordinary reflex corner). Nodes on one
  // of them do not encroach segments of the other: in a thin wedge each side's nodes lie in the
  // other side's diametral circles until the segments are as short as the wedge is wide, a
  // cascade of splits without end at a tiny angle; the triangles across such a wedge cannot be
  // mended and are left alone.
  void find_small_input_angles() {
    if (small_input_angle_ <= 0.0) return;
    // By vertex: a wedge stops where another one already holds its pair, so the order of the
    // apices decides how far each goes, and must not depend on hashing.
    struct Ray {
      Point toward;  // the node at the other end of the edge's first segment
      Point beyond;  // the edge's other vertex
      EdgeId edge;
      bool forward;  // the ray runs along its edge's direction, which has its left face on the left
    };
    std::map<VertexId, std::vector<Ray>> around;
    for (const ConstraintSegment& s : boundary_.segments) {
      for (const auto& [apex, other] : {std::pair{s.a, s.b}, {s.b, s.a}}) {
        if (!(mesh_.vertex_flags(apex) & kVertexFixed)) continue;
        const DomainEdge& edge = domain_.edges[s.edge];
        const VertexId far = edge.first == apex ? edge.second : edge.first;
        around[apex].push_back(
            {mesh_.point(other), domain_.vertices[far].position, s.edge, apex == s.a});
      }
    }
    for (auto& [apex, rays] : around) {
      if (rays.size() < 2) continue;
      const Point& p = mesh_.point(apex);
      // Counter-clockwise from the positive x axis, decided exactly: directions a hundred ulps
      // apart have one double for their atan2.
      const auto upper = [&](const Point& q) { return q.y > p.y || (q.y == p.y && q.x > p.x); };
      std::sort(rays.begin(), rays.end(), [&](const Ray& a, const Ray& b) {
        const bool ua = upper(a.toward);
        const bool ub = upper(b.toward);
        if (ua != ub) return ua;
        const Sign turn = orient2d(p, a.toward, b.toward);
        if (turn != Sign::kZero) return turn == Sign::kPositive;
        // First segments whose nodes rounded onto one line (two edges 1e-100 apart): the edges'
        // far vertices, which are input points, still tell them apart.
        const Sign far_turn = orient2d(p, a.beyond, b.beyond);
        if (far_turn != Sign::kZero) return far_turn == Sign::kPositive;
        return a.edge < b.edge;
      });
      for (std::size_t i = 0; i < rays.size(); ++i) {
        const Ray& from = rays[i];
        const Ray& to = rays[i + 1 == rays.size() ? 0 : i + 1];
        // The sector turns counter-clockwise from `from`, so it lies on that ray's left.
        const bool inside = faces_.filled(from.edge, from.forward ? Side::kLeft : Side::kRight);
        if (from.edge != to.edge && inside &&
            sector_angle(p, from.toward, to.toward) < small_input_angle_) {
          small_pairs_.insert(edge_key(from.edge, to.edge));
          apex_pairs_.insert(edge_key(from.edge, to.edge));
          extend_wedge(p, from.edge, to.edge, to.toward);
          extend_wedge(p, to.edge, from.edge, from.toward);
        }
      }
    }
  }

  // The angle from ray p-a counter-clockwise to ray p-b, in [0, 2 pi), from the vectors
  // themselves: a difference of two atan2 loses a tiny angle near pi.
  [[nodiscard]] static double sector_angle(const Point& p, const Point& a, const Point& b) {
    const double ax = a.x - p.x, ay = a.y - p.y;
    const double bx = b.x - p.x, by = b.y - p.y;
    const Sign turn = orient2d(p, a, b);
    const double angle = std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
    if (turn == Sign::kPositive) return angle;
    if (turn == Sign::kNegative) return 2.0 * std::numbers::pi - angle;
    return ax * bx + ay * by > 0.0 ? 0.0 : std::numbers::pi;
  }

  // The wedge of a small angle at `apex` between edges `side` and `other` (whose first segment
  // runs from the apex to `other_toward`) goes on past the far end of `side` while one straight
  // edge continues it and stays inside the angle as seen from the apex: the sliver that a convex
  // hull edge makes with a nearly collinear chain of the domain is such a wedge.
  void extend_wedge(const Point& apex, EdgeId side, EdgeId other, const Point& other_toward) {
    build_incident_edges();
    const auto far_end = [this, &apex](EdgeId e) {
      const DomainEdge& edge = domain_.edges[e];
      return domain_.vertices[edge.first].position == apex ? edge.second : edge.first;
    };
    EdgeId current = side;
    VertexId end = far_end(side);
    for (std::size_t steps = 0; steps < domain_.edges.size(); ++steps) {
      const std::vector<EdgeId>& at_end = incident_edges_[end];
      if (at_end.size() != 2) return;
      const EdgeId next = at_end[0] == current ? at_end[1] : at_end[0];
      const DomainEdge& edge = domain_.edges[next];
      if (next == other || !curves_[next].is_straight()) return;
      const VertexId beyond = edge.first == end ? edge.second : edge.first;
      const Point& q = domain_.vertices[beyond].position;
      const double turn = sector_angle(apex, q, other_toward);
      if (!(std::min(turn, 2.0 * std::numbers::pi - turn) < small_input_angle_)) return;
      if (!small_pairs_.insert(edge_key(next, other)).second) return;
      current = next;
      end = beyond;
    }
  }

  // Whether nodes u and w lie on two domain edges that meet at a small input angle.
  [[nodiscard]] bool across_small_input_angle(VertexId u, VertexId w) const {
    if (small_pairs_.empty() || u >= edge_of_node_.size() || w >= edge_of_node_.size())
      return false;
    const EdgeId e = edge_of_node_[u];
    const EdgeId f = edge_of_node_[w];
    return e != kInvalid && f != kInvalid && small_pairs_.contains(edge_key(e, f));
  }

  // Whether two corners of t lie on the two edges of a small input angle (a domain vertex lies
  // on each of its edges). Such a triangle spans the wedge of the angle, where the gap between
  // the sides can be far narrower than the nodes along them are apart: mending it would take
  // nodes as close as the gap is wide (a sliver 1e-20 wide, 8 long, took millions). These are
  // the triangles that the independent checker, like Triangle's users, counts as forced.
  [[nodiscard]] bool spans_small_input_angle(TriangleId t) const {
    if (apex_pairs_.empty()) return false;
    const auto v = mesh_.vertices(t);
    std::array<std::span<const EdgeId>, 3> edges;
    for (int i = 0; i < 3; ++i) edges[i] = edges_of_node(v[i]);
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) {
        for (const EdgeId e : edges[i]) {
          for (const EdgeId f : edges[j]) {
            if (e != f && apex_pairs_.contains(edge_key(e, f))) return true;
          }
        }
      }
    }
    return false;
  }

  // The domain edges node v lies on: a boundary node's one, a domain vertex's incident ones
  // (listed once a wedge or the estimate needs them).
  [[nodiscard]] std::span<const EdgeId> edges_of_node(VertexId v) const {
    if (v < incident_edges_.size() && (mesh_.vertex_flags(v) & kVertexFixed))
      return incident_edges_[v];
    if (v < edge_of_node_.size() && edge_of_node_[v] != kInvalid) return {&edge_of_node_[v], 1};
    return {};
  }

  void build_incident_edges() {
    if (!incident_edges_.empty()) return;
    incident_edges_.resize(domain_.vertices.size());
    for (EdgeId e = 0; e < domain_.edges.size(); ++e) {
      incident_edges_[domain_.edges[e].first].push_back(e);
      incident_edges_[domain_.edges[e].second].push_back(e);
    }
  }

  // Ruppert's test, a node p in the diametral circle of segment a-b, save a node on an edge that
  // meets the segment's edge at a small input angle.
  [[nodiscard]] bool encroaches(VertexId p, VertexId a, VertexId b) const {
    if (dot_sign(mesh_.point(a), mesh_.point(p), mesh_.point(b)) != Sign::kNegative) return false;
    if (small_pairs_.empty() || p >= edge_of_node_.size() || edge_of_node_[p] == kInvalid)
      return true;
    const auto it = segment_of_.find(edge_key(a, b));
    if (it == segment_of_.end()) return true;
    const EdgeId e = boundary_.segments[it->second].edge;
    return !small_pairs_.contains(edge_key(e, edge_of_node_[p]));
  }

  // §5.2.1: with length weights a boundary node weighs the mean length of its boundary edges;
  // otherwise every weight is 1.
  void set_weights() {
    const std::size_t n = mesh_.vertex_count();
    if (!length_weights_) {
      for (VertexId v = 0; v < n; ++v) mesh_.set_weight(v, 1.0);
      return;
    }
    std::vector<double> sum(n, 0.0);
    std::vector<std::uint32_t> count(n, 0);
    double total = 0.0;
    for (const ConstraintSegment& s : boundary_.segments) {
      const double length = std::sqrt(squared_length(mesh_.point(s.a), mesh_.point(s.b)));
      total += length;
      for (const VertexId v : {s.a, s.b}) {
        sum[v] += length;
        ++count[v];
      }
    }
    const double mean =
        boundary_.segments.empty() ? 1.0 : total / static_cast<double>(boundary_.segments.size());
    for (VertexId v = 0; v < n; ++v) mesh_.set_weight(v, count[v] > 0 ? sum[v] / count[v] : mean);
    // A mean that overflowed has no usable exponent: twice ilogb(infinity) overflows an int.
    weight_exponent_ = std::isfinite(mean) && mean > 0.0 ? std::ilogb(mean) : 0;
  }

  void build_area_bounds() {
    double smallest = kInfinity;
    std::vector<std::array<std::uint32_t, 2>> edges;
    edges.reserve(boundary_.segments.size());
    for (const ConstraintSegment& s : boundary_.segments) {
      smallest = std::min(smallest, squared_length(mesh_.point(s.a), mesh_.point(s.b)));
      edges.push_back({s.a, s.b});
    }
    if (!guaranteed_ && options_.minimum_area_rule && std::isfinite(smallest))
      min_area_ = equilateral_area(smallest);
    if (!guaranteed_ && options_.criterion == QualityCriterion::kSize && !edges.empty())
      grid_ = SpacingGrid(mesh_.points(), edges);
    region_bound_ = guaranteed_ && options_.region_max_area
                        ? region_area_bounds(domain_, faces_)
                        : std::vector<double>(faces_.faces.size(), kInfinity);
  }

  // --- assessment -------------------------------------------------------------------------
  [[nodiscard]] std::array<Point, 3> corners(TriangleId t) const {
    const auto v = mesh_.vertices(t);
    return {mesh_.point(v[0]), mesh_.point(v[1]), mesh_.point(v[2])};
  }

  [[nodiscard]] Assessment assess(TriangleId t) const {
    const auto p = corners(t);
    const double area =
        0.5 * ((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x));
    if (guaranteed_) return assess_guaranteed(t, p, area);
    if (area < min_area_) return {kInfinity, Exemption::kMinArea};
    switch (options_.criterion) {
      case QualityCriterion::kWeighted: {
        const auto v = mesh_.vertices(t);
        return {weighted_quality(p[0], p[1], p[2], mesh_.weight(v[0]), mesh_.weight(v[1]),
                                 mesh_.weight(v[2])),
                Exemption::kNone};
      }
      case QualityCriterion::kSize:
        return {area > 0.0 ? grid_.requested_area(p[0], p[1], p[2]) / area : kInfinity,
                Exemption::kNone};
      default:
        return {shape_quality(options_.criterion, p[0], p[1], p[2]), Exemption::kNone};
    }
  }

  // The guaranteed mode's area bound of t (infinite when only angles refine it).
  [[nodiscard]] double area_bound(TriangleId t) const {
    double bound = std::min(options_.max_area.value_or(kInfinity),
                            region_bound_[static_cast<std::size_t>(mesh_.region(t))]);
    if (length_weights_) {
      // The weighted criterion's threshold 2 (§5.2.1) as an area bound: S <= G^2 / 2.
      const auto v = mesh_.vertices(t);
      const double g = cube_root_weight(v[0]) * cube_root_weight(v[1]) * cube_root_weight(v[2]);
      bound = std::min(bound, std::ldexp(0.5 * g * g, 2 * weight_exponent_));
    }
    return bound;
  }

  // The node count the area bounds and the angle bound will produce. The area bounds: the area
  // of every filled triangle of the constrained triangulation over its bound, times
  // kTrianglesPerBound (refined triangles fall below their bound), and half as many nodes as
  // triangles. The size field grades from the boundary nodes' weights inward, so a triangle
  // between a tiny and a long boundary edge is cut into kSamples^2 parts, each bounded by the
  // weight interpolated at its centre; with the bound of the corners' weights alone graded
  // domains (airfoils) came out up to 20 times too high. The angle bound: see gap_triangles.
  // Each triangle counts the larger of the two; 0 when neither gives a figure.
  [[nodiscard]] std::size_t estimate_nodes() {
    if (!guaranteed_) return 0;
    if (min_ratio_ > 0.0) build_incident_edges();  // the gaps need the edges at domain vertices
    constexpr double kTrianglesPerBound = 1.6;
    constexpr int kSamples = 8;
    double triangles = 0.0;
    bool estimated = false;
    for (TriangleId t = 0; t < mesh_.triangle_capacity(); ++t) {
      if (!mesh_.is_live(t) || !filled(t)) continue;
      const double fixed_bound = std::min(options_.max_area.value_or(kInfinity),
                                          region_bound_[static_cast<std::size_t>(mesh_.region(t))]);
      const double gap = gap_triangles(t);
      if (!length_weights_ && !std::isfinite(fixed_bound)) {
        triangles += gap;
        continue;
      }
      estimated = true;
      const auto p = corners(t);
      const double area =
          0.5 * ((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x));
      const auto v = mesh_.vertices(t);
      const std::array<double, 3> w{mesh_.weight(v[0]), mesh_.weight(v[1]), mesh_.weight(v[2])};
      double parts = 0.0;
      // Centres of the sub-triangles of a barycentric grid: pointing up at (i + 1/3, j + 1/3),
      // down at (i + 2/3, j + 2/3), in units of 1 / kSamples.
      for (int i = 0; i < kSamples; ++i) {
        for (int j = 0; i + j < kSamples; ++j) {
          for (const double shift : {1.0 / 3.0, 2.0 / 3.0}) {
            if (shift > 0.5 && i + j + 1 >= kSamples) continue;
            const double a = (i + shift) / kSamples;
            const double b = (j + shift) / kSamples;
            const double weight = (1.0 - a - b) * w[0] + a * w[1] + b * w[2];
            const double bound =
                length_weights_ ? std::min(fixed_bound, 0.5 * weight * weight) : fixed_bound;
            parts += 1.0 / bound;
          }
        }
      }
      triangles += std::max({1.0, kTrianglesPerBound * area * parts / (kSamples * kSamples), gap});
    }
    if (!estimated && !(narrowest_gap_ < kInfinity)) return 0;
    const double estimate = static_cast<double>(nodes()) + 0.5 * triangles;
    return estimate < 1e18 ? static_cast<std::size_t>(estimate)
                           : std::numeric_limits<std::size_t>::max() / 2;
  }

  // A gap: corner u of a filled triangle and the constrained edge opposite it lie on domain
  // edges that neither meet nor form a small input angle, d apart. Every triangle of the final
  // mesh across that gap has all angles at the bound or above and fits in its width, so its
  // smallest altitude is at most d and its area at most sqrt(3) d^2 (the flattest triangle the
  // bound allows, 30-30-120 at 30 degrees); kGapArea d^2 rounds that up. The area of the strip
  // of width d along the edge (at most the triangle's) over it is a count the angle bound alone
  // forces, where the area bounds see nothing: a strip 1 long and 1e-12 wide needs about 1e12
  // triangles, and is refused before refinement starts. It is a low count: that strip meshes
  // in 4 to 8 times as many.
  [[nodiscard]] double gap_triangles(TriangleId t) {
    if (min_ratio_ <= 0.0) return 0.0;
    constexpr double kGapArea = 2.0;
    const auto p = corners(t);
    const double area =
        0.5 * ((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x));
    double most = 0.0;
    for (int k = 0; k < 3; ++k) {
      if (!mesh_.is_constrained(t, k)) continue;
      const VertexId a = mesh_.vertex(t, next_index(k));
      const VertexId b = mesh_.vertex(t, prev_index(k));
      const auto it = segment_of_.find(edge_key(a, b));
      if (it == segment_of_.end()) continue;
      const EdgeId across = boundary_.segments[it->second].edge;
      const std::span<const EdgeId> sides = edges_of_node(mesh_.vertex(t, k));
      if (sides.empty()) continue;
      bool apart = true;
      for (const EdgeId side : sides) apart = apart && edges_apart(side, across);
      if (!apart) continue;
      const Point& from = p[next_index(k)];
      const Point& to = p[prev_index(k)];
      const double d = distance_to_segment(p[k], from, to);
      if (!(d > 0.0)) continue;
      // Only the strip of width d along the edge is known to be that narrow.
      const double strip = std::min(area, d * std::hypot(to.x - from.x, to.y - from.y));
      most = std::max(most, strip / (kGapArea * d * d));
      if (d < narrowest_gap_) {
        narrowest_gap_ = d;
        gap_edges_ = {sides.front(), across};
      }
    }
    return most;
  }

  // Whether domain edges e and f share no vertex and form no small input angle.
  [[nodiscard]] bool edges_apart(EdgeId e, EdgeId f) const {
    if (e == f || small_pairs_.contains(edge_key(e, f))) return false;
    const DomainEdge& a = domain_.edges[e];
    const DomainEdge& b = domain_.edges[f];
    return a.first != b.first && a.first != b.second && a.second != b.first && a.second != b.second;
  }

  // How the estimate came about, for the message that refuses it. The stage may run in a frame
  // of its own, so the gap's width is given as a share of the domain's extent.
  [[nodiscard]] std::string estimate_source() const {
    std::string text = "the domain's area over the area bounds";
    if (narrowest_gap_ < kInfinity) {
      Point low = domain_.vertices.front().position;
      Point high = low;
      for (const DomainVertex& v : domain_.vertices) {
        low = {std::min(low.x, v.position.x), std::min(low.y, v.position.y)};
        high = {std::max(high.x, v.position.x), std::max(high.y, v.position.y)};
      }
      std::ostringstream gap;
      gap.precision(3);
      gap << narrowest_gap_ / std::max(high.x - low.x, high.y - low.y);
      text += ", and the gaps the angle bound must fill: the narrowest, " + gap.str() +
              " of the domain's extent wide, lies between " + describe_edge(gap_edges_[0]) +
              " and " + describe_edge(gap_edges_[1]);
    }
    return text;
  }

  [[nodiscard]] std::string describe_edge(EdgeId e) const {
    std::string text = "edge " + std::to_string(e);
    if (const std::size_t line = domain_.source.edge_line(e); line > 0)
      text += " (" + domain_.source.file + ":" + std::to_string(line) + ")";
    return text;
  }

  [[nodiscard]] Assessment assess_guaranteed(TriangleId t, const std::array<Point, 3>& p,
                                             double area) const {
    double key = kInfinity;
    const double bound = area_bound(t);
    if (std::isfinite(bound) && area > 0.0) key = bound / area;
    if (min_ratio_ > 0.0 && area > 0.0) {
      const double l0 = squared_length(p[1], p[2]);
      const double l1 = squared_length(p[2], p[0]);
      const double l2 = squared_length(p[0], p[1]);
      const double shortest = std::min({l0, l1, l2});
      // (shortest / R)^2 with R = l0 l1 l2 / (4 area), over the bound's square.
      const double ratio2 = shortest * 16.0 * area * area / (l0 * l1 * l2);
      const double angle_key = std::sqrt(ratio2) / min_ratio_;
      if (angle_key < 1.0) {
        const int k = shortest == l0 ? 0 : shortest == l1 ? 1 : 2;
        if (forced_by_input_angle(t, k) || spans_small_input_angle(t))
          return {key, key < 1.0 ? Exemption::kNone : Exemption::kSmallAngle};
        return {std::min(key, angle_key), Exemption::kNone, true};
      }
    }
    return {key, Exemption::kNone};
  }

  // Weights never change once a vertex exists, and every assessment needs their cube roots.
  // They are taken of the weight over 2^weight_exponent_, which moves with the domain's scale:
  // the cube root of 2^k w is no exact image of the cube root of w unless 3 divides k, and a
  // rounding that depends on the unit of length would change which triangles are too large.
  [[nodiscard]] double cube_root_weight(VertexId v) const {
    if (v >= cube_roots_.size()) cube_roots_.resize(mesh_.vertex_count() * 3 / 2 + 64, -1.0);
    if (cube_roots_[v] < 0.0)
      cube_roots_[v] = std::cbrt(std::ldexp(mesh_.weight(v), -weight_exponent_));
    return cube_roots_[v];
  }

  // The smallest angle of t is at vertex k (opposite the shortest edge). It cannot be mended
  // when it is an input angle (both edges at the vertex are constrained) or when the shortest
  // edge joins two nodes of the same concentric shell around a domain vertex.
  [[nodiscard]] bool forced_by_input_angle(TriangleId t, int k) const {
    if (mesh_.is_constrained(t, next_index(k)) && mesh_.is_constrained(t, prev_index(k)))
      return true;
    const VertexId u = mesh_.vertex(t, next_index(k));
    const VertexId w = mesh_.vertex(t, prev_index(k));
    if (across_small_input_angle(u, w)) return true;
    if (u >= shells_.size() || w >= shells_.size()) return false;
    if (shells_[u].apex == kInvalid || shells_[u].apex != shells_[w].apex ||
        shells_[u].exponent != shells_[w].exponent)
      return false;
    // u, w and their apex form an isosceles triangle whose apex angle is below the bound exactly
    // when its base is shorter than 2 sin(bound / 2) times its legs: only angles below the bound
    // are left alone, wider ones are mended.
    const Point& apex = mesh_.point(shells_[u].apex);
    return squared_length(mesh_.point(u), mesh_.point(w)) <
           shell_base_ratio2_ * squared_length(apex, mesh_.point(u));
  }

  void update(TriangleId t) {
    if (t < cancelled_.size()) cancelled_[t] = 0;
    if (!mesh_.is_live(t) || !filled(t)) {
      heap_.remove(t);
      return;
    }
    const Assessment a = assess(t);
    const bool bad = a.key < threshold_ && a.exemption == Exemption::kNone;
    if (guaranteed_) {
      if (bad) work_.push(t, a.skinny);
    } else if (bad) {
      heap_.set(t, a.key);
    } else {
      heap_.remove(t);
    }
  }

  // The next triangle to refine, or kInvalid when none is left.
  TriangleId next_bad() {
    if (!guaranteed_) {
      return heap_.empty() || !(heap_.top_key() < threshold_) ? kInvalid : heap_.top();
    }
    for (TriangleId t = work_.pop(); t != kInvalid; t = work_.pop()) {
      if (!mesh_.is_live(t) || !filled(t) || (t < cancelled_.size() && cancelled_[t])) continue;
      const Assessment a = assess(t);
      if (a.key < threshold_ && a.exemption == Exemption::kNone) {
        // Refining may leave t in place (a segment is split first): it stays listed.
        work_.push(t, a.skinny);
        return t;
      }
    }
    return kInvalid;
  }

  void cancel(TriangleId t) {
    ++stats_.cancelled;
    heap_.remove(t);
    if (t >= cancelled_.size()) cancelled_.resize(t + t / 2 + 64, 0);
    cancelled_[t] = 1;
  }

  // --- the loop ---------------------------------------------------------------------------
  // Every iteration adds a node, cancels a triangle until a neighbour changes, or marks a
  // segment unsplittable; so between two added nodes there are at most as many iterations as
  // triangles and segments, and more is a bug, not a slow input.
  void loop() {
    std::size_t last_added = added();
    std::size_t idle = 0;
    for (;;) {
      split_queued_segments();
      if (stats_.node_limit_reached) return;
      const TriangleId t = next_bad();
      if (t == kInvalid) return;
      if (added() >= max_inner_nodes_) {
        stats_.node_limit_reached = true;
        return;
      }
      make_room_for_a_node();
      refine_triangle(t);
      if (added() != last_added) {
        last_added = added();
        idle = 0;
      } else if (++idle > 2 * (mesh_.triangle_capacity() + boundary_.segments.size()) + 1024) {
        throw Error(ErrorCode::kInternal, "refinement made no progress in " + std::to_string(idle) +
                                              " iterations at " + std::to_string(added()) +
                                              " new nodes");
      }
      if (monitor_ && monitor_->due()) checkpoint();
    }
  }

  [[nodiscard]] StageProgress progress() const {
    const std::size_t start = stats_.estimated_nodes > 0 ? first_nodes_ : 0;
    return {.stage = "refinement",
            .done = added(),
            .total = stats_.estimated_nodes > start ? stats_.estimated_nodes - start : 0,
            .unit = "nodes",
            .nodes = nodes()};
  }

  // The estimate against the limits. A refinement that max_inner_nodes cuts short needs no more
  // than that many nodes; one that the default bound would cut short is refused (refine.hpp).
  void check_estimate() const {
    const std::size_t estimate = stats_.estimated_nodes;
    if (!options_.max_inner_nodes && estimate > nodes() + max_inner_nodes_) {
      throw Error(ErrorCode::kResourceLimit,
                  "refinement would make about " + std::to_string(estimate) + " nodes (" +
                      estimate_source() + "), more than the " + std::to_string(max_inner_nodes_) +
                      " it adds at most by default: lower the angle bound, coarsen the sizes, "
                      "or set a limit of inner nodes to accept a mesh cut short");
    }
    const std::size_t reachable = std::min(estimate, nodes() + max_inner_nodes_);
    const std::size_t most = std::numeric_limits<std::size_t>::max() / SizeEstimate::kBytesPerNode;
    monitor_->check_estimate({reachable, std::min(reachable, most) * SizeEstimate::kBytesPerNode},
                             estimate_source());
  }

  // --max-nodes caps the mesh: a node past it is an error, not a truncated mesh (that is
  // max_inner_nodes, the paper's limit, which the caller asks for by name).
  void make_room_for_a_node() const {
    if (nodes() >= max_nodes_)
      with_context([&] { monitor_->check_nodes(nodes() + 1, "refinement"); });
  }

  void checkpoint() const {
    with_context([&] { monitor_->checkpoint(progress()); });
  }

  // A limit reached during refinement says where the nodes went: the sub-domain that took the
  // most of them and the boundary edges split most, which is where the sizes or a feature
  // (a thin gap, a small angle) asked for them.
  template <typename Check>
  void with_context(const Check& check) const {
    try {
      check();
    } catch (const Error& error) {
      if (error.code() != ErrorCode::kResourceLimit) throw;
      throw Error(error.code(), std::string(error.what()) + "; " + where_the_nodes_went());
    }
  }

  [[nodiscard]] std::string where_the_nodes_went() const {
    const auto busiest = std::max_element(nodes_in_face_.begin(), nodes_in_face_.end());
    std::string text;
    if (busiest != nodes_in_face_.end() && *busiest > 0) {
      const auto face = static_cast<std::size_t>(busiest - nodes_in_face_.begin());
      text = std::to_string(*busiest) + " of the " + std::to_string(stats_.inserted_nodes) +
             " inner nodes went into face " + std::to_string(face);
      if (const auto region = faces_.faces[face].region) {
        text += " (region " + std::to_string(*region);
        const std::string& name = domain_.regions[*region].name;
        if (!name.empty()) text += " '" + name + "'";
        text += ")";
      }
    }
    std::vector<EdgeId> split_edges;
    for (EdgeId e = 0; e < splits_on_edge_.size(); ++e) {
      if (splits_on_edge_[e] > 0) split_edges.push_back(e);
    }
    const std::size_t shown = std::min<std::size_t>(3, split_edges.size());
    std::partial_sort(split_edges.begin(), split_edges.begin() + static_cast<std::ptrdiff_t>(shown),
                      split_edges.end(), [&](EdgeId a, EdgeId b) {
                        return splits_on_edge_[a] != splits_on_edge_[b]
                                   ? splits_on_edge_[a] > splits_on_edge_[b]
                                   : a < b;
                      });
    if (shown > 0) {
      text += text.empty() ? "" : ", and ";
      text += "the boundary edges split most are ";
      for (std::size_t i = 0; i < shown; ++i) {
        const EdgeId e = split_edges[i];
        if (i > 0) text += ", ";
        text += describe_edge(e) + " with " + std::to_string(splits_on_edge_[e]) + " splits";
      }
      if (!small_pairs_.empty()) text += "; the domain has input angles below the bound";
    }
    return text.empty() ? "no node was added yet" : text;
  }

  void refine_triangle(TriangleId t) {
    const auto v = mesh_.vertices(t);
    const auto face = static_cast<std::size_t>(mesh_.region(t));  // t may not outlive the insertion
    const PlacedNode node = place_node(placement_, corners(t),
                                       {mesh_.weight(v[0]), mesh_.weight(v[1]), mesh_.weight(v[2])},
                                       offcentre_angle_, options_.centroid_factor);
    if (!std::isfinite(node.position.x) || !std::isfinite(node.position.y)) {
      cancel(t);
      return;
    }
    if (node.edge >= 0 && mesh_.is_constrained(t, node.edge)) {
      // The midpoint of a boundary edge splits it (its rounding could put it a hair inside t).
      if (!(splitting_allowed() && queue_segment(half_edge(t, node.edge)))) cancel(t);
      return;
    }
    const WalkOutcome walk = walk_within_face(mesh_, t, node.position, steps_);
    if (walk.location.kind == LocationKind::kOutside) {
      // Behind a constraint (or exactly on one). Ruppert: such a segment is encroached, split
      // it; the paper's circumcentre rule cancels instead.
      const bool split = walk.blocking != kInvalid && splitting_allowed() && guaranteed_;
      if (split && queue_segment(walk.blocking)) return;
      cancel(t);
      return;
    }
    if (walk.location.kind == LocationKind::kOnVertex) {
      cancel(t);
      return;
    }
    if (ruppert()) {
      const auto cavity = inserter_.preview(walk.location, node.position);
      bool encroaches = false;
      for (const auto& e : cavity) {
        if (e.constrained &&
            dot_sign(mesh_.point(e.a), node.position, mesh_.point(e.b)) == Sign::kNegative) {
          encroaches = true;
          pending_.emplace_back(e.a, e.b);
        }
      }
      if (encroaches) {
        inserter_.cancel_preview();
        ++stats_.rejected_encroaching;
        bool queued = false;
        for (const auto& [a, b] : pending_) queued |= queue_pair(a, b);
        pending_.clear();
        if (!queued) cancel(t);
        return;
      }
      const VertexId added_vertex = mesh_.add_vertex(node.position, node.weight, 0);
      (void)inserter_.commit_preview(added_vertex);
    } else {
      const VertexId added_vertex = mesh_.add_vertex(node.position, node.weight, 0);
      (void)inserter_.insert(added_vertex, walk.location);
    }
    ++stats_.inserted_nodes;
    ++nodes_in_face_[face];
    after_insertion(inserter_.changed_triangles(), inserter_.removed_triangles());
  }

  // Heap and encroachment bookkeeping for triangles an insertion created, changed or deleted.
  void after_insertion(std::span<const TriangleId> changed, std::span<const TriangleId> removed) {
    for (const TriangleId t : removed) heap_.remove(t);
    for (const TriangleId t : changed) update(t);
    for (const TriangleId t : changed) {
      if (!mesh_.is_live(t)) continue;
      for (int k = 0; k < 3; ++k) {
        const HalfEdge h = half_edge(t, k);
        const TriangleId u = mesh_.neighbor(t, k);
        // §5.3.3: a cancelled triangle is tried again once a neighbour changes.
        if (u != kInvalid && u < cancelled_.size() && cancelled_[u]) update(u);
        if (ruppert() && mesh_.is_constrained(h) && filled(t) &&
            encroaches(mesh_.vertex(t, k), mesh_.origin(h), mesh_.destination(h))) {
          queue_.emplace_back(mesh_.origin(h), mesh_.destination(h));
        }
      }
    }
  }

  // --- segments ---------------------------------------------------------------------------
  [[nodiscard]] bool is_encroached(VertexId a, VertexId b) const {
    const HalfEdge h = find_half_edge(mesh_, a, b);
    if (h == kInvalid) return false;
    for (const HalfEdge side : {h, mesh_.twin(h)}) {
      if (side == kInvalid || !filled(triangle_of(side))) continue;
      if (encroaches(mesh_.apex(side), a, b)) return true;
    }
    return false;
  }

  bool queue_segment(HalfEdge h) { return queue_pair(mesh_.origin(h), mesh_.destination(h)); }

  // Queues the segment a-b unless it cannot be split; says whether it was queued.
  bool queue_pair(VertexId a, VertexId b) {
    const auto it = segment_of_.find(edge_key(a, b));
    if (it == segment_of_.end() || unsplittable_.contains(it->first)) return false;
    queue_.emplace_back(a, b);
    return true;
  }

  void split_queued_segments() {
    while (!queue_.empty()) {
      const auto [a, b] = queue_.back();
      queue_.pop_back();
      const auto it = segment_of_.find(edge_key(a, b));
      if (it == segment_of_.end() || unsplittable_.contains(it->first)) continue;
      if (added() >= max_inner_nodes_) {
        stats_.node_limit_reached = true;
        queue_.clear();
        return;
      }
      make_room_for_a_node();
      split_segment(it->second);
      if (monitor_ && monitor_->due()) checkpoint();
    }
  }

  [[nodiscard]] ShellTag shell_of(VertexId v) const {
    return v < shells_.size() ? shells_[v] : ShellTag{};
  }

  // Where segment s is split: its curve midpoint, or on a straight edge with exactly one domain
  // vertex end, the power of two nearest a third of its length from that vertex (so splits
  // around a small input angle fall on shared concentric circles).
  struct SplitPoint {
    Point position;
    double parameter;
    ShellTag shell;
  };

  [[nodiscard]] SplitPoint split_point(const ConstraintSegment& s) const {
    const Curve& curve = curves_[s.edge];
    const bool fixed_a = (mesh_.vertex_flags(s.a) & kVertexFixed) != 0;
    const bool fixed_b = (mesh_.vertex_flags(s.b) & kVertexFixed) != 0;
    if (curve.is_straight() && fixed_a != fixed_b) {
      const VertexId apex = fixed_a ? s.a : s.b;
      const Point& pa = mesh_.point(apex);
      const Point& pb = mesh_.point(fixed_a ? s.b : s.a);
      const double length = std::sqrt(squared_length(pa, pb));
      const int exponent = static_cast<int>(std::ceil(std::log2(length / 3.0)));
      const double distance = std::ldexp(1.0, exponent);
      if (distance > 0.0 && distance < length) {
        const double f = distance / length;
        const Point p{pa.x + f * (pb.x - pa.x), pa.y + f * (pb.y - pa.y)};
        const double parameter =
            fixed_a ? s.s_a + f * (s.s_b - s.s_a) : s.s_b - f * (s.s_b - s.s_a);
        return {p, parameter, {apex, exponent}};
      }
    }
    const double mid = 0.5 * (s.s_a + s.s_b);
    if (curve.is_straight()) {
      const Point& pa = mesh_.point(s.a);
      const Point& pb = mesh_.point(s.b);
      return {{0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y)}, mid, {}};
    }
    return {curve.point(mid), mid, {}};
  }

  // Whether p lies on the open segment of half-edge h or strictly inside one of the two
  // triangles beside it: only then does inserting p make p an end of both halves without
  // touching any other edge.
  [[nodiscard]] bool within_segment_triangles(HalfEdge h, const Point& p) const {
    const Point& a = mesh_.point(mesh_.origin(h));
    const Point& b = mesh_.point(mesh_.destination(h));
    const auto strictly_inside_beside = [&](HalfEdge side, const Point& from, const Point& to) {
      if (side == kInvalid) return false;
      const Point& c = mesh_.point(mesh_.apex(side));
      return orient2d(to, c, p) == Sign::kPositive && orient2d(c, from, p) == Sign::kPositive;
    };
    const Sign side = orient2d(a, b, p);
    if (side == Sign::kPositive) return strictly_inside_beside(h, a, b);
    if (side == Sign::kNegative) return strictly_inside_beside(mesh_.twin(h), b, a);
    return dot_sign(a, p, b) == Sign::kNegative;
  }

  void split_segment(std::uint32_t index) {
    const ConstraintSegment s = boundary_.segments[index];
    const SplitPoint split = split_point(s);
    const std::uint64_t key = edge_key(s.a, s.b);
    if (split.position == mesh_.point(s.a) || split.position == mesh_.point(s.b) ||
        !(split.parameter > s.s_a && split.parameter < s.s_b)) {
      unsplittable_.insert(key);
      return;
    }
    const HalfEdge h = find_half_edge(mesh_, s.a, s.b);
    if (h == kInvalid) throw Error(ErrorCode::kInternal, "a constraint segment is missing");
    // A straight segment's midpoint rounded onto a node, onto another edge or beyond it: the
    // segment is as short, or its neighbours as close, as the doubles allow there. (A curve's
    // point may lie beyond the triangles beside its chord; its halves are recovered below.)
    if (curves_[s.edge].is_straight() && !within_segment_triangles(h, split.position)) {
      unsplittable_.insert(key);
      return;
    }
    mesh_.set_constrained(h, false);
    const Location where = locate_from_vertex(mesh_, s.a, split.position, steps_);
    if (on_vertex_or_constraint(mesh_, where)) {
      mesh_.set_constrained(h, true);
      unsplittable_.insert(key);
      return;
    }
    segment_of_.erase(key);
    changed_.clear();
    removed_.clear();

    const VertexId m = insert_on_segment(s, split.position, where);
    if (m >= shells_.size()) shells_.resize(m + m / 2 + 64);
    shells_[m] = split.shell;
    ++stats_.segment_splits;
    ++splits_on_edge_[s.edge];

    // The halves, each split again on its curve while it is not an edge.
    struct Piece {
      ConstraintSegment segment;
      int depth;
    };
    std::vector<Piece> work{{{m, s.b, s.edge, split.parameter, s.s_b}, 0},
                            {{s.a, m, s.edge, s.s_a, split.parameter}, 0}};
    bool first = true;
    new_segments_.clear();
    while (!work.empty()) {
      const Piece piece = work.back();
      work.pop_back();
      const ConstraintSegment& half = piece.segment;
      const HalfEdge e = find_half_edge(mesh_, half.a, half.b);
      if (e != kInvalid) {
        mesh_.set_constrained(e, true);
        const std::uint32_t id =
            first ? index : static_cast<std::uint32_t>(boundary_.segments.size());
        if (first) {
          boundary_.segments[index] = half;
        } else {
          boundary_.segments.push_back(half);
        }
        first = false;
        segment_of_[edge_key(half.a, half.b)] = id;
        new_segments_.push_back(half);
        continue;
      }
      if (piece.depth >= 40) {
        throw Error(ErrorCode::kLimitReached,
                    "a split boundary segment could not be recovered after 40 further splits");
      }
      const double mid = 0.5 * (half.s_a + half.s_b);
      const Point p = curves_[half.edge].point(mid);
      const VertexId extra =
          insert_on_segment(half, p, locate_from_vertex(mesh_, half.a, p, steps_));
      ++stats_.segment_splits;
      work.push_back({{extra, half.b, half.edge, mid, half.s_b}, piece.depth + 1});
      work.push_back({{half.a, extra, half.edge, half.s_a, mid}, piece.depth + 1});
    }
    relabel_around_new_segments();
    after_insertion(changed_, removed_);
  }

  // Inserts a node of segment s (whose constrained edge is released) as a free node at `where`;
  // collects the triangles changed and removed.
  VertexId insert_on_segment(const ConstraintSegment& s, const Point& p, const Location& where) {
    const double weight = 0.5 * (mesh_.weight(s.a) + mesh_.weight(s.b));
    const VertexId v = mesh_.add_vertex(p, weight, kVertexBoundary);
    if (v >= edge_of_node_.size()) edge_of_node_.resize(v + v / 2 + 64, kInvalid);
    edge_of_node_[v] = s.edge;
    const InsertOutcome outcome = inserter_.insert(v, where);
    if (!outcome.inserted || outcome.split_a != kInvalid) {
      std::ostringstream text;
      text.precision(17);
      text << "a node splitting the boundary of edge " << s.edge << " at (" << p.x << ", " << p.y
           << ") " << (outcome.inserted ? "falls on another constrained edge" : "hits a node");
      throw Error(ErrorCode::kInvalidDomain, text.str());
    }
    const auto changed = inserter_.changed_triangles();
    changed_.insert(changed_.end(), changed.begin(), changed.end());
    const auto removed = inserter_.removed_triangles();
    removed_.insert(removed_.end(), removed.begin(), removed.end());
    return v;
  }

  // A split mixes the triangles of the segment's two sides; the ones it changed take the label
  // of the side of a new half they can reach without crossing a constrained edge.
  void relabel_around_new_segments() {
    ++stamp_;
    if (stamps_.size() < mesh_.triangle_capacity()) stamps_.resize(mesh_.triangle_capacity(), 0);
    for (const TriangleId t : changed_) {
      if (mesh_.is_live(t)) stamps_[t] = stamp_;
    }
    const std::uint32_t done = stamp_ + 1;
    ++stamp_;
    std::vector<TriangleId> stack;
    for (const ConstraintSegment& half : new_segments_) {
      const HalfEdge h = find_half_edge(mesh_, half.a, half.b);
      for (const auto& [side, which] : {std::pair{h, Side::kLeft}, {mesh_.twin(h), Side::kRight}}) {
        if (side == kInvalid) continue;
        const FaceId face = faces_.face(half.edge, which);
        const int label = faces_.faces[face].filled ? static_cast<int>(face) : kEmptyFace;
        const TriangleId t = triangle_of(side);
        if (stamps_[t] != done - 1) continue;
        stamps_[t] = done;
        mesh_.set_region(t, label);
        stack.push_back(t);
        while (!stack.empty()) {
          const TriangleId u = stack.back();
          stack.pop_back();
          for (int k = 0; k < 3; ++k) {
            const HalfEdge g = mesh_.twin(half_edge(u, k));
            if (g == kInvalid || mesh_.is_constrained(half_edge(u, k))) continue;
            const TriangleId w = triangle_of(g);
            if (stamps_[w] != done - 1) continue;
            stamps_[w] = done;
            mesh_.set_region(w, label);
            stack.push_back(w);
          }
        }
      }
    }
  }

  // --- the end ----------------------------------------------------------------------------
  void count_leftovers() {
    for (TriangleId t = 0; t < mesh_.triangle_capacity(); ++t) {
      if (!mesh_.is_live(t) || !filled(t)) continue;
      const Assessment a = assess(t);
      if (a.exemption == Exemption::kSmallAngle) {
        ++stats_.left_small_angle;
      } else if (a.exemption == Exemption::kMinArea) {
        if (raw_fails(t)) ++stats_.left_min_area;
      } else if (a.key < threshold_) {
        if (t < cancelled_.size() && cancelled_[t]) {
          ++stats_.left_cancelled;
        } else {
          ++stats_.left_by_limit;
        }
      }
    }
  }

  // Whether t fails the criterion itself, minimum-area rule aside.
  [[nodiscard]] bool raw_fails(TriangleId t) {
    const double saved = min_area_;
    min_area_ = 0.0;
    const bool fails = assess(t).key < threshold_;
    min_area_ = saved;
    return fails;
  }

  BoundaryTriangulation& boundary_;
  Triangulation& mesh_;
  const Domain& domain_;
  const Subdivision& faces_;
  const RefineOptions& options_;
  const bool guaranteed_;
  Placement placement_;
  const double threshold_;
  // Weights are lengths (§5.2.1) for the weighted criterion and the guaranteed mode's sizes.
  const bool length_weights_;
  PointInserter inserter_;
  StageMonitor* monitor_;
  const std::size_t max_nodes_;
  const std::size_t max_inner_nodes_;
  std::size_t first_nodes_ = 0;
  std::vector<Curve> curves_;

  double min_ratio_ = 0.0;
  double shell_base_ratio2_ = 0.0;
  double offcentre_angle_ = 30.0;
  double min_area_ = 0.0;
  SpacingGrid grid_;
  std::vector<double> region_bound_;
  int weight_exponent_ = 0;                 // of the mean boundary edge length
  mutable std::vector<double> cube_roots_;  // per vertex, -1 until computed

  TriangleHeap heap_;  // criterion mode: the paper's worst-first order
  BadTriangles work_;  // guaranteed mode
  std::vector<std::uint8_t> cancelled_;
  std::unordered_map<std::uint64_t, std::uint32_t> segment_of_;
  std::unordered_set<std::uint64_t> unsplittable_;
  std::vector<std::pair<VertexId, VertexId>> queue_;
  std::vector<std::pair<VertexId, VertexId>> pending_;
  std::vector<ShellTag> shells_;
  double small_input_angle_ = 0.0;    // radians: wedges below it are left alone
  std::vector<EdgeId> edge_of_node_;  // the domain edge a segment node lies on, or kInvalid
  std::unordered_set<std::uint64_t> small_pairs_;    // edge_key of edge pairs at small angles
  std::unordered_set<std::uint64_t> apex_pairs_;     // of them, the two edges at the apex
  std::vector<std::vector<EdgeId>> incident_edges_;  // per domain vertex, once a wedge needs it

  std::vector<TriangleId> changed_;
  std::vector<TriangleId> removed_;
  std::vector<ConstraintSegment> new_segments_;
  std::vector<std::uint32_t> stamps_;
  std::uint32_t stamp_ = 0;
  std::uint64_t steps_ = 0;
  RefineStats stats_;
  double narrowest_gap_ = kInfinity;  // of estimate_nodes, in the local frame
  std::array<EdgeId, 2> gap_edges_{kInvalid, kInvalid};
  std::vector<std::size_t> nodes_in_face_;   // inner nodes inserted, per face
  std::vector<std::size_t> splits_on_edge_;  // segment splits, per domain edge
};

}  // namespace

std::vector<double> region_area_bounds(const Domain& domain, const Subdivision& faces) {
  std::vector<double> bounds(faces.faces.size(), kInfinity);
  for (const Face& f : faces.faces) {
    if (f.region && domain.regions[*f.region].max_area)
      bounds[f.id] = *domain.regions[*f.region].max_area;
  }
  return bounds;
}

RefineStats refine(BoundaryTriangulation& boundary, const Domain& domain, const Subdivision& faces,
                   const RefineOptions& options, StageMonitor* monitor) {
  check_options(options);
  if (options.mode == RefineMode::kNone) return {};
  Refiner refiner(boundary, domain, faces, options, monitor);
  return refiner.run();
}

}  // namespace planemesh
