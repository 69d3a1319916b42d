// Triangle's -c: open linework (segments that bound no region) is meshed inside the convex hull
// of its vertices. The hull is found by the monotone chain with exact orientation tests; vertices
// exactly on a hull side join the chain, so the added edges end at them instead of passing
// through them (which the domain rules would reject as a vertex on an edge).
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "planemesh/domain.hpp"
#include "planemesh/predicates.hpp"

namespace planemesh {

namespace {

bool lexicographic_less(Point a, Point b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// One vertex per distinct position, the lowest id among coincident ones, in lexicographic order
// of the positions. Vertices with a coordinate that is not finite are left to validation.
std::vector<VertexId> distinct_vertices(const Domain& domain) {
  std::vector<VertexId> ids;
  for (VertexId v = 0; v < domain.vertices.size(); ++v) {
    const Point p = domain.vertices[v].position;
    if (std::isfinite(p.x) && std::isfinite(p.y)) ids.push_back(v);
  }
  const auto at = [&](VertexId v) { return domain.vertices[v].position; };
  std::stable_sort(ids.begin(), ids.end(),
                   [&](VertexId a, VertexId b) { return lexicographic_less(at(a), at(b)); });
  ids.erase(
      std::unique(ids.begin(), ids.end(), [&](VertexId a, VertexId b) { return at(a) == at(b); }),
      ids.end());
  return ids;
}

// One half of the hull over vertices given in lexicographic order (the lower half) or in the
// reverse order (the upper half): the strict monotone chain, then the vertices that lie on its
// sides. A vertex between two chain vertices in the order lies on their side exactly when it is
// collinear with them, since collinear points are ordered along their line lexicographically.
std::vector<VertexId> half_hull(const Domain& domain, const std::vector<VertexId>& ordered) {
  const auto at = [&](VertexId v) { return domain.vertices[v].position; };
  std::vector<std::size_t> strict;  // positions in `ordered`
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    while (strict.size() >= 2 &&
           orient2d(at(ordered[strict[strict.size() - 2]]), at(ordered[strict.back()]),
                    at(ordered[i])) != Sign::kPositive) {
      strict.pop_back();
    }
    strict.push_back(i);
  }
  std::vector<VertexId> chain;
  for (std::size_t k = 0; k + 1 < strict.size(); ++k) {
    const VertexId a = ordered[strict[k]];
    const VertexId b = ordered[strict[k + 1]];
    chain.push_back(a);
    for (std::size_t i = strict[k] + 1; i < strict[k + 1]; ++i) {
      if (orient2d(at(a), at(b), at(ordered[i])) == Sign::kZero) chain.push_back(ordered[i]);
    }
  }
  return chain;  // without its last vertex, which starts the other half
}

// The boundary of the convex hull, counter-clockwise, through every vertex on it; empty when all
// vertices lie on one line (there is no area to enclose).
std::vector<VertexId> hull_chain(const Domain& domain, const std::vector<VertexId>& sorted) {
  const auto at = [&](VertexId v) { return domain.vertices[v].position; };
  const bool has_area = std::any_of(sorted.begin(), sorted.end(), [&](VertexId v) {
    return orient2d(at(sorted.front()), at(sorted.back()), at(v)) != Sign::kZero;
  });
  if (sorted.size() < 3 || !has_area) return {};
  std::vector<VertexId> chain = half_hull(domain, sorted);
  const std::vector<VertexId> reversed(sorted.rbegin(), sorted.rend());
  const std::vector<VertexId> upper = half_hull(domain, reversed);
  chain.insert(chain.end(), upper.begin(), upper.end());
  return chain;
}

}  // namespace

Domain enclose_in_convex_hull(const Domain& domain) {
  Domain result = domain;
  const std::vector<VertexId> chain = hull_chain(domain, distinct_vertices(domain));
  if (chain.empty()) return result;
  std::set<std::pair<VertexId, VertexId>> straight;
  for (const DomainEdge& edge : domain.edges) {
    if (std::holds_alternative<StraightShape>(edge.shape)) {
      straight.insert(std::minmax(edge.first, edge.second));
    }
  }
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const VertexId a = chain[i];
    const VertexId b = chain[(i + 1) % chain.size()];
    if (straight.count(std::minmax(a, b)) != 0) continue;
    result.add_edge(a, b, StraightShape{}, FilledSide::kUnspecified);
  }
  return result;
}

}  // namespace planemesh
