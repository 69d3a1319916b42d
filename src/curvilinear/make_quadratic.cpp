// The mid-side nodes are created in one pass over the triangles: the lower-numbered of the two
// triangles at an edge creates its node, the other finds it through the neighbour across the
// edge, so no edge map is needed. Only the few nodes on curved segments take part in the
// Jacobian repair, which keeps its own records of them.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/mesh_neighbors.hpp"
#include "planemesh/curvilinear.hpp"
#include "planemesh/predicates.hpp"
#include "planemesh/renumber.hpp"

namespace planemesh {

namespace {

[[noreturn]] void fail(const std::string& message) {
  throw Error(ErrorCode::kInvalidInput, "cannot make second-order triangles: " + message);
}

constexpr std::size_t next(std::size_t k) {
  return k == 2 ? 0 : k + 1;
}
constexpr std::size_t prev(std::size_t k) {
  return k == 0 ? 2 : k - 1;
}

std::uint64_t edge_key(VertexId a, VertexId b) {
  return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
}

Point chord_midpoint(const Point& a, const Point& b) {
  return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
}

void check_input(const Mesh& mesh, const Domain& domain, const CurvilinearOptions& options) {
  if (mesh.order() != 1) fail("the mesh has them already");
  if (options.bisection_steps < 1 || options.bisection_steps > 60) {
    fail("bisection steps must be 1 to 60, not " + std::to_string(options.bisection_steps));
  }
  const std::size_t n = mesh.points.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& c = mesh.triangles[t];
    if (c[0] >= n || c[1] >= n || c[2] >= n) {
      fail("triangle " + std::to_string(t) + " refers to a vertex beyond the " + std::to_string(n));
    }
    if (orient2d(mesh.points[c[0]], mesh.points[c[1]], mesh.points[c[2]]) != Sign::kPositive) {
      fail("triangle " + std::to_string(t) + " is not counter-clockwise");
    }
  }
  if (!mesh.neighbors.empty() && mesh.neighbors.size() != mesh.triangles.size()) {
    fail(std::to_string(mesh.neighbors.size()) + " neighbour triples for " +
         std::to_string(mesh.triangles.size()) + " triangles");
  }
  for (std::size_t i = 0; i < mesh.segments.size(); ++i) {
    const MeshSegment& s = mesh.segments[i];
    if (s.a >= n || s.b >= n) fail("segment " + std::to_string(i) + " refers to a missing vertex");
    if (s.edge == kInvalid) continue;
    if (s.edge >= domain.edges.size()) {
      fail("segment " + std::to_string(i) + " lies on edge " + std::to_string(s.edge) +
           " of a domain of " + std::to_string(domain.edges.size()) + " edges");
    }
    if (!(0.0 <= s.s_a && s.s_a < s.s_b && s.s_b <= 1.0)) {
      fail("segment " + std::to_string(i) + " has curve parameters " + std::to_string(s.s_a) +
           " to " + std::to_string(s.s_b) + ", not 0 <= s_a < s_b <= 1");
    }
  }
}

// A new node at the chord midpoint of a and b, with the mean of their attributes and marker 0.
VertexId add_chord_node(Mesh& mesh, VertexId a, VertexId b) {
  const auto id = static_cast<VertexId>(mesh.points.size());
  mesh.points.push_back(chord_midpoint(mesh.points[a], mesh.points[b]));
  if (!mesh.point_markers.empty()) mesh.point_markers.push_back(0);
  const auto width = static_cast<std::size_t>(mesh.attribute_count);
  for (std::size_t j = 0; j < width; ++j) {
    mesh.point_attributes.push_back(
        0.5 * (mesh.point_attributes[a * width + j] + mesh.point_attributes[b * width + j]));
  }
  return id;
}

// The mid-side nodes of every triangle, added to the mesh in the order the triangles reach the
// edges.
std::vector<std::array<VertexId, 3>> add_midside_nodes(
    Mesh& mesh, const std::vector<std::array<TriangleId, 3>>& neighbors) {
  const auto& triangles = mesh.triangles;
  std::vector<std::array<VertexId, 3>> midside(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const TriangleId u = neighbors[t][k];
      const VertexId a = triangles[t][next(k)];
      const VertexId b = triangles[t][prev(k)];
      if (u == kInvalid || u > t) {
        midside[t][k] = add_chord_node(mesh, a, b);
        continue;
      }
      std::size_t j = 0;
      while (j < 3 &&
             !(neighbors[u][j] == t && triangles[u][next(j)] == b && triangles[u][prev(j)] == a)) {
        ++j;
      }
      if (j == 3) {
        fail("triangle " + std::to_string(u) + " is neighbour " + std::to_string(k) +
             " of triangle " + std::to_string(t) + " but does not share that edge with it");
      }
      midside[t][k] = midside[u][j];
    }
  }
  return midside;
}

// A mid-side node on a curved segment and where it may go: from its chord midpoint (blend 0) to
// its curve point (blend 1).
struct CurvedNode {
  VertexId node = kInvalid;
  Point chord{};
  Point curve{};
  double blend = 1.0;
  std::array<TriangleId, 2> triangles{kInvalid, kInvalid};
};

Point blended(const CurvedNode& c, double blend) {
  if (blend == 1.0) return c.curve;
  if (blend == 0.0) return c.chord;
  return {c.chord.x + blend * (c.curve.x - c.chord.x), c.chord.y + blend * (c.curve.y - c.chord.y)};
}

// The parameter of the point halfway along the curve between s_a and s_b.
double arc_length_midpoint(const Curve& curve, double s_a, double s_b) {
  const double s = curve.parameter_at_length(curve.length(0.0, s_a) + 0.5 * curve.length(s_a, s_b));
  return s > s_a && s < s_b ? s : 0.5 * (s_a + s_b);
}

class Repair {
 public:
  Repair(Mesh& mesh, std::vector<CurvedNode>& curved, const std::vector<std::uint32_t>& curved_of,
         VertexId first_midside, int steps)
      : mesh_(mesh),
        curved_(curved),
        curved_of_(curved_of),
        first_midside_(first_midside),
        steps_(steps) {}

  // Tests every triangle and repairs those that fail; returns how many failed at least once.
  std::size_t run() {
    std::vector<TriangleId> work;
    for (TriangleId t = 0; t < mesh_.triangles.size(); ++t) {
      if (!passes(t)) work.push_back(t);
    }
    std::unordered_map<TriangleId, int> repairs;
    while (!work.empty()) {
      const TriangleId t = work.back();
      work.pop_back();
      if (passes(t)) continue;
      int& count = repairs[t];
      // A triangle failing again and again as its neighbours move goes straight at once: the
      // moves only ever lower blend factors, so this ends.
      constexpr int kMaxRepairs = 8;
      repair(t, ++count > kMaxRepairs, work);
    }
    return repairs.size();
  }

 private:
  [[nodiscard]] std::array<Point, 6> nodes_of(TriangleId t) const {
    const auto& c = mesh_.triangles[t];
    const auto& m = mesh_.midside_nodes[t];
    return {mesh_.points[c[0]], mesh_.points[c[1]], mesh_.points[c[2]],
            mesh_.points[m[0]], mesh_.points[m[1]], mesh_.points[m[2]]};
  }

  [[nodiscard]] bool passes(TriangleId t) const {
    return quadratic_jacobian_sign(nodes_of(t)) == Sign::kPositive;
  }

  [[nodiscard]] std::uint32_t curved_index(VertexId node) const {
    return curved_of_[node - first_midside_];
  }

  void place(std::uint32_t c, double blend) {
    curved_[c].blend = blend;
    mesh_.points[curved_[c].node] = blended(curved_[c], blend);
  }

  // Scales the blend factors of t's curved nodes by the largest factor in [0, 1] that the
  // bisection finds passing (0, all on their chords, when `straight`).
  void repair(TriangleId t, bool straight, std::vector<TriangleId>& work) {
    std::array<std::uint32_t, 3> nodes{};
    std::array<double, 3> blends{};
    std::size_t count = 0;
    for (const VertexId m : mesh_.midside_nodes[t]) {
      const std::uint32_t c = curved_index(m);
      if (c == kInvalid) continue;
      nodes[count] = c;
      blends[count++] = curved_[c].blend;
    }
    const auto scale_all = [&](double scale) {
      for (std::size_t i = 0; i < count; ++i) place(nodes[i], blends[i] * scale);
    };
    scale_all(0.0);
    if (count == 0 || !passes(t)) {
      throw Error(ErrorCode::kDegenerate,
                  "cannot make second-order triangles: triangle " + std::to_string(t) +
                      " has no positive Jacobian even with straight sides (it is degenerate at "
                      "the rounding of its edge midpoints)");
    }
    double low = 0.0;
    double high = 1.0;
    for (int step = 0; step < steps_ && !straight; ++step) {
      const double middle = 0.5 * (low + high);
      scale_all(middle);
      (passes(t) ? low : high) = middle;
    }
    scale_all(low);
    for (std::size_t i = 0; i < count; ++i) {
      for (const TriangleId u : curved_[nodes[i]].triangles) {
        if (u != kInvalid && u != t) work.push_back(u);
      }
    }
  }

  Mesh& mesh_;
  std::vector<CurvedNode>& curved_;
  const std::vector<std::uint32_t>& curved_of_;
  VertexId first_midside_;
  int steps_;
};

// Numbers every mid-side node right after the higher corner of its edge, the corners keeping
// their order: an element's nodes then span about the numbers its corners spanned, scaled by
// the ratio of all nodes to corners, so the renumbering's band and profile carry over to the
// matrix of the 6-node elements. (Numbered after all corners, a mid-side node would sit a whole
// corner count away from its corners.) Nodes with the same corner keep the order the triangles
// reached them in.
void interleave_midside_nodes(Mesh& mesh, VertexId first_midside) {
  const std::size_t n = mesh.points.size();
  std::vector<VertexId> anchor(n);
  for (VertexId v = 0; v < first_midside; ++v) anchor[v] = v;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      anchor[mesh.midside_nodes[t][k]] =
          std::max(mesh.triangles[t][next(k)], mesh.triangles[t][prev(k)]);
    }
  }
  for (const MeshSegment& s : mesh.segments) anchor[s.midside] = std::max(s.a, s.b);
  // A counting sort by anchor; a corner comes first among the nodes anchored to it.
  std::vector<std::size_t> slot(std::size_t{first_midside} + 1, 0);
  for (VertexId v = 0; v < n; ++v) ++slot[anchor[v] + 1];
  for (std::size_t v = 0; v < first_midside; ++v) slot[v + 1] += slot[v];
  std::vector<VertexId> new_id(n);
  for (VertexId v = 0; v < n; ++v) new_id[v] = static_cast<VertexId>(slot[anchor[v]]++);

  apply_renumbering(mesh, new_id);
}

}  // namespace

CurvilinearResult make_quadratic(Mesh& mesh, const Domain& domain,
                                 const CurvilinearOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_input(mesh, domain, options);
  CurvilinearResult result;
  CurvilinearStats& stats = result.stats;

  std::vector<std::array<TriangleId, 3>> computed;
  if (mesh.neighbors.empty()) {
    computed = io::detail::compute_neighbors(
        mesh.triangles, mesh.points.size(),
        {"the mesh", [](VertexId v) { return "vertex " + std::to_string(v); },
         [](TriangleId t) { return "triangle " + std::to_string(t); }});
  }
  const auto& neighbors = mesh.neighbors.empty() ? computed : mesh.neighbors;
  const auto first = static_cast<VertexId>(mesh.points.size());
  // By Euler's formula a mesh has about as many edges as corners and triangles together.
  const std::size_t expected = std::size_t{first} * 2 + mesh.triangles.size();
  mesh.points.reserve(expected);
  if (!mesh.point_markers.empty()) mesh.point_markers.reserve(expected);
  mesh.point_attributes.reserve(expected * static_cast<std::size_t>(mesh.attribute_count));
  mesh.midside_nodes = add_midside_nodes(mesh, neighbors);

  // The segments' nodes, found through the edges of the triangles; a segment in no triangle gets
  // a node of its own after the others.
  std::vector<bool> segment_end(first, false);
  for (const MeshSegment& s : mesh.segments) segment_end[s.a] = segment_end[s.b] = true;
  std::unordered_map<std::uint64_t, VertexId> node_of_edge;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const VertexId a = mesh.triangles[t][next(k)];
      const VertexId b = mesh.triangles[t][prev(k)];
      if (segment_end[a] && segment_end[b])
        node_of_edge.emplace(edge_key(a, b), mesh.midside_nodes[t][k]);
    }
  }
  for (MeshSegment& s : mesh.segments) {
    const auto found = node_of_edge.find(edge_key(s.a, s.b));
    s.midside = found != node_of_edge.end() ? found->second : add_chord_node(mesh, s.a, s.b);
    if (!mesh.point_markers.empty()) mesh.point_markers[s.midside] = s.marker;
  }
  stats.midside_nodes = mesh.points.size() - first;

  // Curved segments move their nodes onto the curve.
  std::vector<std::optional<Curve>> curves(domain.edges.size());
  std::vector<CurvedNode> curved;
  std::vector<std::uint32_t> curved_of(stats.midside_nodes, kInvalid);
  for (const MeshSegment& s : mesh.segments) {
    if (s.edge == kInvalid || curved_of[s.midside - first] != kInvalid) continue;
    std::optional<Curve>& curve = curves[s.edge];
    if (!curve) curve = domain.curve(s.edge);
    if (curve->is_straight()) continue;
    CurvedNode c;
    c.node = s.midside;
    c.chord = mesh.points[s.midside];
    c.curve = curve->point(arc_length_midpoint(*curve, s.s_a, s.s_b));
    stats.max_curve_offset =
        std::max(stats.max_curve_offset, std::hypot(c.curve.x - c.chord.x, c.curve.y - c.chord.y));
    curved_of[s.midside - first] = static_cast<std::uint32_t>(curved.size());
    mesh.points[s.midside] = c.curve;
    curved.push_back(c);
  }
  for (TriangleId t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexId m : mesh.midside_nodes[t]) {
      const std::uint32_t c = curved_of[m - first];
      if (c == kInvalid) continue;
      auto& at = curved[c].triangles;
      (at[0] == kInvalid ? at[0] : at[1]) = t;
    }
  }
  stats.curved_midside_nodes = curved.size();

  stats.repaired_triangles = Repair(mesh, curved, curved_of, first, options.bisection_steps).run();
  for (const CurvedNode& c : curved) {
    if (c.blend < 1.0) ++stats.moved_midside_nodes;
    stats.smallest_blend = std::min(stats.smallest_blend, c.blend);
  }
  if (stats.moved_midside_nodes > 0) {
    result.diagnostics.push_back(
        {Diagnostic::Level::kWarning,
         std::to_string(stats.moved_midside_nodes) + " of " +
             std::to_string(stats.curved_midside_nodes) +
             " mid-side nodes on curved boundary edges were moved toward their chords (blend "
             "factor down to " +
             std::to_string(stats.smallest_blend) + ") so that " +
             std::to_string(stats.repaired_triangles) +
             " triangles keep a positive Jacobian: refine the boundary where the curve bends "
             "sharply within one element"});
  }
  interleave_midside_nodes(mesh, first);
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace planemesh
