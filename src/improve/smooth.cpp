// Smoothing of node positions (paper §6.1, Fig. 21) and the sliding of boundary nodes along
// their curves. A move is checked against every triangle around the node with the exact
// orient2d, so no accepted move inverts or flattens a triangle; quality values only rank moves.
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "improve/improve_internal.hpp"

namespace planemesh::improve {

namespace {

// Steepest-ascent steps of kOptimise per node, and halvings of each step's length.
constexpr int kAscentSteps = 4;
constexpr int kStepHalvings = 5;

using Pairs = std::span<const StarIndex::Pair>;

// The triangles (p, q, r) of a node placed at p, for the pairs (q, r) of its star: whether they
// are valid and their alphas.
struct Star {
  bool valid = false;  // every triangle strictly counter-clockwise
  double min_alpha = 0.0;
  double second_alpha = 0.0;  // the second smallest alpha (the smallest when there is one)
  std::size_t worst = 0;      // the pair of min_alpha
};

Star evaluate(const Triangulation& mesh, Pairs pairs, const Point& p) {
  Star star;
  star.min_alpha = star.second_alpha = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Point& q = mesh.point(pairs[i][0]);
    const Point& r = mesh.point(pairs[i][1]);
    if (orient2d(p, q, r) != Sign::kPositive) return star;
    const double alpha = alpha_of_ccw(p, q, r);
    if (alpha < star.min_alpha) {
      star.second_alpha = star.min_alpha;
      star.min_alpha = alpha;
      star.worst = i;
    } else if (alpha < star.second_alpha) {
      star.second_alpha = alpha;
    }
  }
  if (pairs.size() == 1) star.second_alpha = star.min_alpha;
  star.valid = true;
  return star;
}

// The gradient of alpha(p, q, r) = 2 sqrt(3) A / S with respect to p, where A is twice the
// signed area and S the sum of the squared edge lengths.
Point alpha_gradient(const Point& p, const Point& q, const Point& r) {
  const double area2 = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  auto squared = [](const Point& u, const Point& w) {
    return (u.x - w.x) * (u.x - w.x) + (u.y - w.y) * (u.y - w.y);
  };
  const double sum = squared(p, q) + squared(p, r) + squared(q, r);
  const double scale = 2.0 * std::numbers::sqrt3 / (sum * sum);
  return {scale * ((q.y - r.y) * sum - area2 * 2.0 * (2.0 * p.x - q.x - r.x)),
          scale * ((r.x - q.x) * sum - area2 * 2.0 * (2.0 * p.y - q.y - r.y))};
}

class Smoother {
 public:
  Smoother(Context& context, SmoothingMethod method)
      : context_(context),
        mesh_(context.mesh),
        method_(method),
        guarantee_(context.angle_guarantee),
        bounded_(guarantee_ > 0.0 ||
                 context.global_area_bound != std::numeric_limits<double>::infinity() ||
                 !context.region_area_bound.empty()) {}

  // v is movable, so its star is a closed ring: every neighbour is the first of one pair.
  bool smooth_interior(VertexId v) {
    if (context_.star_changed[v]) {
      collect_ring(mesh_, v, ring_);
      ring_pairs_.clear();
      for (std::size_t i = 0; i < ring_.triangles.size(); ++i) {
        ring_pairs_.push_back({ring_.vertices[i], ring_.after(i)});
      }
      pairs_ = ring_pairs_;
    } else {
      pairs_ = context_.stars.of(v);
    }
    bound_ = context_.area_bound_of(mesh_.vertex_triangle(v));
    const Point p = mesh_.point(v);
    Point mean{0.0, 0.0};
    for (const StarIndex::Pair& pair : pairs_) {
      mean.x += mesh_.point(pair[0]).x;
      mean.y += mesh_.point(pair[0]).y;
    }
    const auto n = static_cast<double>(pairs_.size());
    mean = {mean.x / n, mean.y / n};

    // Half the way is the fallback: near a bad triangle or a bound a shorter step often
    // succeeds where the full one does not.
    Point best = p;
    if (method_ == SmoothingMethod::kSmart) {
      const Star current = evaluate(mesh_, pairs_, p);
      for (const double fraction : {1.0, 0.5}) {
        const Point candidate = towards(p, mean, fraction);
        if (candidate == p) break;
        if (accepts_smart(p, current, candidate, evaluate(mesh_, pairs_, candidate))) {
          best = candidate;
          break;
        }
      }
    } else {
      const double cut =
          method_ == SmoothingMethod::kOptimise ? context_.options.optimise_below : 0.0;
      bool below_cut = false;
      for (const double fraction : {1.0, 0.5}) {
        const Point candidate = towards(p, mean, fraction);
        if (candidate == p) break;
        if (accepts_laplacian(p, candidate, cut, below_cut)) {
          best = candidate;
          break;
        }
      }
      if (best == p && cut > 0.0) below_cut = fit(p, cut).below_cut;
      if (below_cut) {
        Star star = evaluate(mesh_, pairs_, best);
        ascend(best, star);
      }
    }
    if (best == p) return false;
    mesh_.set_point(v, best);
    return true;
  }

  // See ImproveOptions::slide_on_curves.
  bool slide(VertexId v) {
    if ((mesh_.vertex_flags(v) & kVertexFixed) || mesh_.vertex_triangle(v) == kInvalid) {
      return false;
    }
    auto& segments = context_.segments;
    const std::uint32_t in = context_.segment_to[v];
    const std::uint32_t out = context_.segment_from[v];
    if (in >= segments.size() || out >= segments.size()) return false;
    ConstraintSegment& before = segments[in];
    ConstraintSegment& after = segments[out];
    if (before.edge != after.edge) return false;
    const Curve& curve = context_.curve(before.edge);
    collect_ring(mesh_, v, ring_);
    if (!ring_.closed && !curve.is_straight()) return false;
    ring_pairs_.clear();
    for (std::size_t i = 0; i < ring_.triangles.size(); ++i) {
      ring_pairs_.push_back({ring_.vertices[i], ring_.after(i)});
    }
    pairs_ = ring_pairs_;
    // A node on an interface between sub-domains has triangles of two regions: the tighter
    // bound holds for all of them.
    bound_ = std::numeric_limits<double>::infinity();
    for (const TriangleId t : ring_.triangles) bound_ = std::min(bound_, context_.area_bound_of(t));
    const double s0 = before.s_a;
    const double s1 = after.s_b;
    const double s = curve.parameter_at_length(curve.length(0.0, s0) + 0.5 * curve.length(s0, s1));
    if (!(s > s0 && s < s1)) return false;
    const Point candidate = curve.point(s);
    const Point p = mesh_.point(v);
    if (candidate == p) return false;
    bool below_cut = false;
    const bool accepted = method_ == SmoothingMethod::kSmart
                              ? accepts_smart(p, evaluate(mesh_, pairs_, p), candidate,
                                              evaluate(mesh_, pairs_, candidate))
                              : accepts_laplacian(p, candidate, 0.0, below_cut);
    if (!accepted) return false;
    mesh_.set_point(v, candidate);
    before.s_b = s;
    after.s_a = s;
    return true;
  }

 private:
  // Moving the node from p to `to` keeps every triangle of its star within the bounds or no
  // worse than it was. The triangles keep their corners, so the test is one triangle at a time:
  // a triangle that a small input angle keeps below the angle bound may improve, and none that
  // meets the bound may sink below it (with the star's worst triangle as the yardstick, a good
  // triangle could sink to the angle of a forced one beside it).
  [[nodiscard]] bool keeps_bounds(const Point& p, const Point& to) const {
    if (!bounded_) return true;
    for (const StarIndex::Pair& pair : pairs_) {
      const Point& q = mesh_.point(pair[0]);
      const Point& r = mesh_.point(pair[1]);
      if (!keeps_angle_guarantee(guarantee_, min_angle_measure(p, q, r),
                                 min_angle_measure(to, q, r)) ||
          !keeps_area_bound(bound_, area_of(p, q, r), area_of(to, q, r)))
        return false;
    }
    return true;
  }

  struct Fit {
    bool valid = false;      // every triangle strictly counter-clockwise
    bool within = false;     // and none beyond the bounds
    bool below_cut = false;  // and one with alpha below the cut
  };

  // The common case of the Laplacian rule in one loop without a division: whether the star of
  // the node placed at p is valid and within the bounds themselves, and whether a triangle has
  // alpha below `cut` (0: not asked). Each test is the product form of its ratio.
  [[nodiscard]] Fit fit(const Point& p, double cut) const {
    Fit result;
    const double twice_bound = 2.0 * bound_;
    const double alpha_factor = 2.0 * std::numbers::sqrt3;
    bool within = true;
    for (const StarIndex::Pair& pair : pairs_) {
      const Point& q = mesh_.point(pair[0]);
      const Point& r = mesh_.point(pair[1]);
      if (orient2d(p, q, r) != Sign::kPositive) return result;
      if (!bounded_ && cut <= 0.0) continue;
      const double pqx = q.x - p.x, pqy = q.y - p.y;
      const double prx = r.x - p.x, pry = r.y - p.y;
      const double qrx = r.x - q.x, qry = r.y - q.y;
      const double area2 = pqx * pry - pqy * prx;
      const double pq = pqx * pqx + pqy * pqy;
      const double pr = prx * prx + pry * pry;
      const double qr = qrx * qrx + qry * qry;
      within = within && area2 <= twice_bound &&
               area2 * area2 * std::min({pq, pr, qr}) >= guarantee_ * pq * pr * qr;
      result.below_cut = result.below_cut || alpha_factor * area2 < cut * (pq + pr + qr);
    }
    result.valid = true;
    result.within = within;
    return result;
  }

  // The Laplacian rule for moving the node from p to the candidate: valid triangles within the
  // bounds, or else no worse than the old ones. The old star is measured only when the new one
  // misses a bound, which it seldom does. Sets below_cut as fit does for the candidate.
  [[nodiscard]] bool accepts_laplacian(const Point& p, const Point& candidate, double cut,
                                       bool& below_cut) const {
    const Fit moved = fit(candidate, cut);
    if (!moved.valid) return false;
    below_cut = moved.below_cut;
    return moved.within || keeps_bounds(p, candidate);
  }

  [[nodiscard]] static Point towards(const Point& p, const Point& target, double fraction) {
    return {p.x + fraction * (target.x - p.x), p.y + fraction * (target.y - p.y)};
  }

  // The smart rule: besides, the worst alpha of the star does not drop.
  [[nodiscard]] bool accepts_smart(const Point& p, const Star& current, const Point& candidate,
                                   const Star& moved) const {
    return moved.valid && moved.min_alpha >= current.min_alpha && keeps_bounds(p, candidate);
  }

  // Raises the worst triangle of the star along its own gradient. The first trial step would
  // lift it to the second worst if alpha were linear; halving copes with the curvature and with
  // the other triangles dropping meanwhile. A tie between the two worst ends the ascent: the
  // maximum of a minimum sits where several triangles are equally bad.
  void ascend(Point& p, Star& star) {
    for (int step = 0; step < kAscentSteps; ++step) {
      const Point& q = mesh_.point(pairs_[star.worst][0]);
      const Point& r = mesh_.point(pairs_[star.worst][1]);
      const Point gradient = alpha_gradient(p, q, r);
      const double norm = std::hypot(gradient.x, gradient.y);
      const double gap = star.second_alpha - star.min_alpha;
      if (!(norm > 0.0) || !(gap > 0.0) || !std::isfinite(norm)) return;
      double length = gap / (norm * norm);
      bool improved = false;
      for (int h = 0; h < kStepHalvings && !improved; ++h, length *= 0.5) {
        const Point candidate{p.x + length * gradient.x, p.y + length * gradient.y};
        if (candidate == p) return;
        const Star trial = evaluate(mesh_, pairs_, candidate);
        if (trial.valid && trial.min_alpha > star.min_alpha && keeps_bounds(p, candidate)) {
          p = candidate;
          star = trial;
          improved = true;
        }
      }
      if (!improved) return;
    }
  }

  Context& context_;
  Triangulation& mesh_;
  SmoothingMethod method_;
  double guarantee_;
  bool bounded_;  // an angle guarantee or an area bound applies
  double bound_ = std::numeric_limits<double>::infinity();  // the area bound of the star
  Pairs pairs_;                                             // the star of the node at hand
  Ring ring_;                                               // scratch for sliding
  std::vector<StarIndex::Pair> ring_pairs_;
};

}  // namespace

void StarIndex::build(const Triangulation& mesh) {
  const std::size_t n = mesh.vertex_count();
  offset.assign(n + 1, 0);
  const auto capacity = static_cast<TriangleId>(mesh.triangle_capacity());
  for (TriangleId t = 0; t < capacity; ++t) {
    prefetch_corners(mesh, t + kPrefetchAhead, [&](VertexId v) { return &offset[v + 1]; });
    if (!mesh.is_live(t)) continue;
    for (const VertexId v : mesh.vertices(t)) ++offset[v + 1];
  }
  for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
  pairs.resize(offset[n]);
  LargeArray<std::uint32_t>& next = cursor;
  next.assign(offset.begin(), offset.end() - 1);
  for (TriangleId t = 0; t < capacity; ++t) {
    prefetch_corners(mesh, t + kPrefetchAhead, [&](VertexId u) { return &next[u]; });
    if (!mesh.is_live(t)) continue;
    const auto v = mesh.vertices(t);
    pairs[next[v[0]]++] = {v[1], v[2]};
    pairs[next[v[1]]++] = {v[2], v[0]};
    pairs[next[v[2]]++] = {v[0], v[1]};
  }
}

std::size_t smooth_nodes(Context& context, SmoothingMethod method) {
  // A walk around a node costs a few times what reading its stretch of the index does: past one
  // changed star in kStarRebuildShare, the rebuild is the cheaper.
  constexpr std::size_t kStarRebuildShare = 8;
  if (!context.stars_current ||
      context.changed_stars.size() > context.mesh.vertex_count() / kStarRebuildShare) {
    context.stars.build(context.mesh);
    for (const VertexId v : context.changed_stars) context.star_changed[v] = 0;
    context.changed_stars.clear();
    context.star_changed.resize(context.mesh.vertex_count(), 0);
    context.stars_current = true;
  }
  Smoother smoother(context, method);
  const bool slide = context.options.slide_on_curves;
  std::size_t moved = 0;
  const auto count = static_cast<VertexId>(context.mesh.vertex_count());
  // The neighbours of a node lie close to it in memory, yet the sweep still waited for their
  // coordinates often: it asks for those of the node kStarsAhead ids on.
  constexpr VertexId kStarsAhead = 8;
  for (VertexId v = 0; v < count; ++v) {
    const VertexId ahead = v + kStarsAhead;
    if (ahead < count && !context.star_changed[ahead]) {
      for (const StarIndex::Pair& pair : context.stars.of(ahead)) {
        __builtin_prefetch(&context.mesh.point(pair[0]));
      }
    }
    if (context.movable(v)) {
      moved += smoother.smooth_interior(v) ? 1 : 0;
    } else if (slide && context.boundary[v]) {
      moved += smoother.slide(v) ? 1 : 0;
    }
  }
  return moved;
}

}  // namespace planemesh::improve
