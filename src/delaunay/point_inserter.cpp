// Both retriangulation criteria share one shape: a set of triangles around the new vertex p (the
// "cavity") is removed and its boundary is joined to p by a fan of new triangles. They differ in
// the cavity:
//   * empty circumcircle: every triangle reachable from the seed across unconstrained edges whose
//     circumcircle strictly contains p (exact incircle), so the fan is Delaunay at once;
//   * inner angles: just the seed (the triangle containing p, or the two sharing the edge p lies
//     on), after which edges opposite p are flipped while they fail the criterion. The paper's
//     test "the two angles opposite the edge sum to more than pi" is exactly "the opposite vertex
//     lies inside the circumcircle", which the exact incircle decides without computing angles.
// Cavity triangles are reused for the fan, so an insertion allocates at most two triangles.
#include "delaunay/point_inserter.hpp"

#include <sstream>

namespace planemesh {

PointInserter::PointInserter(Triangulation& mesh, Retriangulation method,
                             PreferredTriangleQuadtree* tree)
    : mesh_(mesh), method_(method), tree_(tree) {}

InsertOutcome PointInserter::insert(VertexId v, const Location& where) {
  InsertOutcome outcome;
  if (where.kind == LocationKind::kOnVertex) {
    outcome.duplicate_of = mesh_.vertex(where.triangle, where.local);
    return outcome;
  }
  if (where.kind == LocationKind::kOutside) {
    std::ostringstream text;
    text.precision(17);
    text << "vertex " << v << " at (" << mesh_.point(v).x << ", " << mesh_.point(v).y
         << ") lies outside the triangulated area";
    throw Error(ErrorCode::kInvalidInput, text.str());
  }
  seed_cavity(where, outcome);
  if (method_ == Retriangulation::kEmptyCircumcircle) {
    grow_cavity(mesh_.point(v));
  } else {
    collect_boundary_of_seed();
  }
  fill_cavity_with_fan(v, outcome);
  if (method_ == Retriangulation::kInnerAngles) legalize_around();
  outcome.inserted = true;
  return outcome;
}

std::span<const PointInserter::CavityEdge> PointInserter::preview(const Location& where,
                                                                  const Point& p) {
  InsertOutcome ignored;
  seed_cavity(where, ignored);
  grow_cavity(p);
  previewed_ = where;
  return boundary_;
}

void PointInserter::cancel_preview() {
  for (const TriangleId t : cavity_) mesh_.set_mark(t, false);
}

InsertOutcome PointInserter::commit_preview(VertexId v) {
  if (method_ == Retriangulation::kInnerAngles) {
    cancel_preview();
    return insert(v, previewed_);
  }
  InsertOutcome outcome;
  if (previewed_.kind == LocationKind::kOnEdge) {
    const HalfEdge h = half_edge(previewed_.triangle, previewed_.local);
    if (mesh_.is_constrained(h)) {
      outcome.split_a = mesh_.origin(h);
      outcome.split_b = mesh_.destination(h);
    }
  }
  fill_cavity_with_fan(v, outcome);
  outcome.inserted = true;
  return outcome;
}

void PointInserter::seed_cavity(const Location& where, InsertOutcome& outcome) {
  cavity_.clear();
  skipped_.clear();
  boundary_.clear();
  changed_.clear();
  removed_.clear();
  const TriangleId t0 = where.triangle;
  cavity_.push_back(t0);
  mesh_.set_mark(t0, true);
  if (where.kind != LocationKind::kOnEdge) return;
  // p splits this edge: it must not bound the cavity, and the triangle across joins the seed.
  const HalfEdge h = half_edge(t0, where.local);
  const HalfEdge g = mesh_.twin(h);
  if (mesh_.is_constrained(h)) {
    outcome.split_a = mesh_.origin(h);
    outcome.split_b = mesh_.destination(h);
  }
  skipped_.push_back(h);
  if (g != kInvalid) {
    skipped_.push_back(g);
    cavity_.push_back(triangle_of(g));
    mesh_.set_mark(triangle_of(g), true);
  }
}

void PointInserter::grow_cavity(const Point& p) {
  for (std::size_t i = 0; i < cavity_.size(); ++i) {
    const TriangleId t = cavity_[i];
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      if (!skipped_.empty() && (h == skipped_[0] || (skipped_.size() > 1 && h == skipped_[1]))) {
        continue;
      }
      const HalfEdge g = mesh_.twin(h);
      if (g != kInvalid && !mesh_.is_constrained(h)) {
        const TriangleId u = triangle_of(g);
        if (mesh_.is_marked(u)) continue;
        if (mesh_.in_circumcircle(u, p) == Sign::kPositive) {
          mesh_.set_mark(u, true);
          cavity_.push_back(u);
          continue;
        }
      }
      boundary_.push_back(
          {mesh_.origin(h), mesh_.destination(h), g, mesh_.is_constrained(h), mesh_.region(t)});
    }
  }
}

void PointInserter::collect_boundary_of_seed() {
  for (const TriangleId t : cavity_) {
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      if (!skipped_.empty() && (h == skipped_[0] || (skipped_.size() > 1 && h == skipped_[1]))) {
        continue;
      }
      boundary_.push_back({mesh_.origin(h), mesh_.destination(h), mesh_.twin(h),
                           mesh_.is_constrained(h), mesh_.region(t)});
    }
  }
}

void PointInserter::fill_cavity_with_fan(VertexId p, const InsertOutcome& outcome) {
  for (const TriangleId t : cavity_) {
    mesh_.set_mark(t, false);
    if (tree_) tree_->remove(mesh_, t);
  }
  // The fan triangle on boundary edge (a, b) is (p, a, b): its edge 0 is the cavity edge.
  for (std::size_t i = 0; i < boundary_.size(); ++i) {
    const CavityEdge& e = boundary_[i];
    TriangleId t;
    // Each fan triangle lies where the cavity triangle inside its edge was: a vertex on a
    // constrained edge between two regions gets a fan in each.
    if (i < cavity_.size()) {
      t = cavity_[i];
      mesh_.reset_triangle(t, p, e.a, e.b);
      mesh_.set_region(t, e.region);
    } else {
      t = mesh_.add_triangle(p, e.a, e.b, e.region);
    }
    mesh_.link(half_edge(t, 0), e.outer);
    if (e.constrained) mesh_.set_constrained(half_edge(t, 0), true);
    changed_.push_back(t);
  }
  for (std::size_t i = boundary_.size(); i < cavity_.size(); ++i) {
    mesh_.remove_triangle(cavity_[i]);
    removed_.push_back(cavity_[i]);
  }

  // Neighbouring fan triangles share the edge p-b: edge 1 (b -> p) of (p, a, b) and edge 2
  // (p -> b) of (p, b, c). Where p lies on the boundary of the mesh the fan is open at its ends.
  // A typical fan has six triangles: a search among them stays in cache, where the per-vertex
  // table would cost a cache miss per triangle; large fans use the table.
  constexpr std::size_t kSmallFan = 24;
  const std::size_t fan_size = changed_.size();
  if (fan_size <= kSmallFan) {
    for (std::size_t i = 0; i < fan_size; ++i) {
      const VertexId b = boundary_[i].b;
      for (std::size_t j = 0; j < fan_size; ++j) {
        if (boundary_[j].a == b) {
          mesh_.link(half_edge(changed_[i], 1), half_edge(changed_[j], 2));
          break;
        }
      }
    }
  } else {
    if (fan_by_first_vertex_.size() < mesh_.vertex_count()) {
      fan_by_first_vertex_.resize(mesh_.vertex_count() + mesh_.vertex_count() / 2 + 16, kInvalid);
    }
    for (std::size_t i = 0; i < fan_size; ++i) fan_by_first_vertex_[boundary_[i].a] = changed_[i];
    const auto capacity = mesh_.triangle_capacity();
    for (const TriangleId t : changed_) {
      const VertexId b = mesh_.vertex(t, 2);
      const TriangleId u = fan_by_first_vertex_[b];
      if (u < capacity && mesh_.vertex(u, 0) == p && mesh_.vertex(u, 1) == b) {
        mesh_.link(half_edge(t, 1), half_edge(u, 2));
      }
    }
  }
  if (outcome.split_a != kInvalid) {
    // The halves p-a and p-b of the split constraint: edge 2 (p -> a) of a fan triangle
    // (p, a, .), or edge 1 (a -> p) of (p, ., a) at the end of an open fan.
    auto is_split_end = [&](VertexId v) { return v == outcome.split_a || v == outcome.split_b; };
    for (std::size_t i = 0; i < fan_size; ++i) {
      if (is_split_end(boundary_[i].a)) mesh_.set_constrained(half_edge(changed_[i], 2), true);
      if (is_split_end(boundary_[i].b)) mesh_.set_constrained(half_edge(changed_[i], 1), true);
    }
  }
  if (tree_) {
    for (const TriangleId t : changed_) tree_->insert(mesh_, t);
  }
  last_ = changed_.front();
}

void PointInserter::legalize_around() {
  stack_.clear();
  for (const TriangleId t : changed_) stack_.push_back(half_edge(t, 0));
  while (!stack_.empty()) {
    const HalfEdge h = stack_.back();
    stack_.pop_back();
    const HalfEdge g = mesh_.twin(h);
    if (g == kInvalid || mesh_.is_constrained(h)) continue;
    const TriangleId t = triangle_of(h);
    if (mesh_.in_circumcircle(t, mesh_.point(mesh_.apex(g))) != Sign::kPositive) continue;
    const TriangleId u = triangle_of(g);
    const int k = local_of(h);
    const int ku = local_of(g);
    if (tree_) {
      tree_->remove(mesh_, t);
      tree_->remove(mesh_, u);
    }
    mesh_.flip(h);
    ++flips_;
    if (tree_) {
      tree_->insert(mesh_, t);
      tree_->insert(mesh_, u);
    }
    // p stays at index k of t and moves to index prev(ku) of u; the edges opposite it are next.
    stack_.push_back(half_edge(t, k));
    stack_.push_back(half_edge(u, prev_index(ku)));
    changed_.push_back(u);
  }
  last_ = changed_.front();
}

}  // namespace planemesh
