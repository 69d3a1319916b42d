// Smoothing of node positions (paper §6.1, Fig. 21) and the sliding of boundary nodes along
// their curves. A move is checked against every triangle around the node with the exact
// orient2d, so no accepted move inverts or flattens a triangle; quality values only rank moves.
#include <cmath>
#include <limits>
#include <numbers>

#include "improve/improve_internal.hpp"

namespace planemesh::improve {

namespace {

// Steepest-ascent steps of kOptimise per node, and halvings of each step's length.
constexpr int kAscentSteps = 4;
constexpr int kStepHalvings = 5;

// The triangles (p, ring[i], ring[i + 1]) of a node placed at p.
struct Star {
  bool valid = false;  // every triangle strictly counter-clockwise
  double min_alpha = 0.0;
  double second_alpha = 0.0;  // the second smallest alpha (the smallest when there is one)
  std::size_t worst = 0;      // the triangle of min_alpha
  double min_angle = 0.0;     // only under an angle guarantee
};

Star evaluate(const Triangulation& mesh, const Ring& ring, const Point& p, bool angles) {
  Star star;
  star.min_alpha = star.second_alpha = std::numeric_limits<double>::infinity();
  star.min_angle = 180.0;
  for (std::size_t i = 0; i < ring.triangles.size(); ++i) {
    const Point& q = mesh.point(ring.vertices[i]);
    const Point& r = mesh.point(ring.after(i));
    if (orient2d(p, q, r) != Sign::kPositive) return star;
    const double alpha = alpha_quality(p, q, r);
    if (alpha < star.min_alpha) {
      star.second_alpha = star.min_alpha;
      star.min_alpha = alpha;
      star.worst = i;
    } else if (alpha < star.second_alpha) {
      star.second_alpha = alpha;
    }
    if (angles) star.min_angle = std::min(star.min_angle, min_angle_degrees(p, q, r));
  }
  if (ring.triangles.size() == 1) star.second_alpha = star.min_alpha;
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
        guarantee_(context.options.min_angle_degrees) {}

  bool smooth_interior(VertexId v) {
    collect_ring(mesh_, v, ring_);
    const Point p = mesh_.point(v);
    Point mean{0.0, 0.0};
    for (const VertexId w : ring_.vertices) {
      mean.x += mesh_.point(w).x;
      mean.y += mesh_.point(w).y;
    }
    const auto n = static_cast<double>(ring_.size());
    mean = {mean.x / n, mean.y / n};

    Star current = evaluate(mesh_, ring_, p, guarantee_ > 0.0);
    Point best = p;
    // The paper's move is the whole way; kSmart and kOptimise fall back to half of it: near a
    // bad triangle a shorter step often keeps the worst triangle where the full one would not.
    const int tries = method_ == SmoothingMethod::kLaplacian ? 1 : 2;
    double fraction = 1.0;
    for (int i = 0; i < tries; ++i, fraction *= 0.5) {
      const Point candidate{p.x + fraction * (mean.x - p.x), p.y + fraction * (mean.y - p.y)};
      if (candidate == p) break;
      const Star star = evaluate(mesh_, ring_, candidate, guarantee_ > 0.0);
      if (accepts(current, star)) {
        best = candidate;
        current = star;
        break;
      }
    }
    if (method_ == SmoothingMethod::kOptimise) ascend(best, current);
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
    const double s0 = before.s_a;
    const double s1 = after.s_b;
    const double s = curve.parameter_at_length(curve.length(0.0, s0) + 0.5 * curve.length(s0, s1));
    if (!(s > s0 && s < s1)) return false;
    const Point candidate = curve.point(s);
    const Point p = mesh_.point(v);
    if (candidate == p) return false;
    const bool angles = guarantee_ > 0.0;
    if (!accepts(evaluate(mesh_, ring_, p, angles), evaluate(mesh_, ring_, candidate, angles))) {
      return false;
    }
    mesh_.set_point(v, candidate);
    before.s_b = s;
    after.s_a = s;
    return true;
  }

 private:
  [[nodiscard]] bool accepts(const Star& before, const Star& after) const {
    if (!after.valid) return false;
    if (!keeps_angle_guarantee(guarantee_, before.min_angle, after.min_angle)) return false;
    return method_ == SmoothingMethod::kLaplacian || after.min_alpha >= before.min_alpha;
  }

  // Raises the worst triangle of the star along its own gradient. The first trial step would
  // lift it to the second worst if alpha were linear; halving copes with the curvature and with
  // the other triangles dropping meanwhile. A tie between the two worst ends the ascent: the
  // maximum of a minimum sits where several triangles are equally bad.
  void ascend(Point& p, Star& star) {
    for (int step = 0; step < kAscentSteps; ++step) {
      const Point& q = mesh_.point(ring_.vertices[star.worst]);
      const Point& r = mesh_.point(ring_.after(star.worst));
      const Point gradient = alpha_gradient(p, q, r);
      const double norm = std::hypot(gradient.x, gradient.y);
      const double gap = star.second_alpha - star.min_alpha;
      if (!(norm > 0.0) || !(gap > 0.0) || !std::isfinite(norm)) return;
      double length = gap / (norm * norm);
      bool improved = false;
      for (int h = 0; h < kStepHalvings && !improved; ++h, length *= 0.5) {
        const Point candidate{p.x + length * gradient.x, p.y + length * gradient.y};
        if (candidate == p) return;
        const Star trial = evaluate(mesh_, ring_, candidate, guarantee_ > 0.0);
        if (trial.valid && trial.min_alpha > star.min_alpha &&
            keeps_angle_guarantee(guarantee_, star.min_angle, trial.min_angle)) {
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
  Ring ring_;
};

}  // namespace

std::size_t smooth_nodes(Context& context, SmoothingMethod method) {
  Smoother smoother(context, method);
  const bool slide = context.options.slide_on_curves;
  std::size_t moved = 0;
  const auto count = static_cast<VertexId>(context.mesh.vertex_count());
  for (VertexId v = 0; v < count; ++v) {
    if (context.movable(v)) {
      moved += smoother.smooth_interior(v) ? 1 : 0;
    } else if (slide && context.boundary[v]) {
      moved += smoother.slide(v) ? 1 : 0;
    }
  }
  return moved;
}

}  // namespace planemesh::improve
