// Applies a node order to a Mesh: the per-vertex arrays move, the references are rewritten, and
// the triangles are reordered to follow the nodes so that a solver walking the elements in order
// touches the nodes (and the matrix rows) in order too. The triangle order is a counting sort by
// lowest vertex followed by an insertion sort of each bucket, whose size is at most the degree
// of that vertex: linear in the mesh size.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <span>
#include <string>

#include "planemesh/error.hpp"
#include "planemesh/renumber.hpp"

namespace planemesh {

namespace {

struct NamedMethod {
  RenumberMethod method;
  std::string_view name;
};

constexpr std::array<NamedMethod, 4> kMethods{{
    {RenumberMethod::kNone, "none"},
    {RenumberMethod::kBfs, "bfs"},
    {RenumberMethod::kBfsDistance, "bfs-distance"},
    {RenumberMethod::kRcm, "rcm"},
}};

[[noreturn]] void fail(const std::string& message) {
  throw Error(ErrorCode::kInvalidInput, "cannot renumber the mesh: " + message);
}

// Everything but the triangles' vertex references, which renumbering_order checks. Computing an
// order needs a 3-node mesh (mid-side nodes are numbered from their corners, curvilinear.hpp);
// applying one does not.
void check_arrays(const Mesh& mesh, bool second_order_allowed) {
  const std::size_t n = mesh.points.size();
  const std::size_t t = mesh.triangles.size();
  if (mesh.attribute_count < 0) fail("negative attribute count");
  if (mesh.point_attributes.size() != n * static_cast<std::size_t>(mesh.attribute_count)) {
    fail(std::to_string(mesh.point_attributes.size()) + " point attributes for " +
         std::to_string(n) + " vertices of " + std::to_string(mesh.attribute_count) +
         " attributes");
  }
  if (!mesh.point_markers.empty() && mesh.point_markers.size() != n) {
    fail(std::to_string(mesh.point_markers.size()) + " point markers for " + std::to_string(n) +
         " vertices");
  }
  if (!mesh.neighbors.empty() && mesh.neighbors.size() != t) {
    fail(std::to_string(mesh.neighbors.size()) + " neighbour triples for " + std::to_string(t) +
         " triangles");
  }
  if (!mesh.midside_nodes.empty()) {
    if (!second_order_allowed) {
      fail("it has 6-node triangles; renumber the 3-node mesh before making it quadratic");
    }
    if (mesh.midside_nodes.size() != t) {
      fail(std::to_string(mesh.midside_nodes.size()) + " mid-side node triples for " +
           std::to_string(t) + " triangles");
    }
    for (std::size_t i = 0; i < t; ++i) {
      for (const VertexId m : mesh.midside_nodes[i]) {
        if (m >= n) {
          fail("triangle " + std::to_string(i) + " has mid-side node " + std::to_string(m) +
               " beyond the " + std::to_string(n) + " vertices");
        }
      }
    }
  }
  if (!mesh.triangle_regions.empty() && mesh.triangle_regions.size() != t) {
    fail(std::to_string(mesh.triangle_regions.size()) + " triangle regions for " +
         std::to_string(t) + " triangles");
  }
  for (std::size_t i = 0; i < mesh.neighbors.size(); ++i) {
    for (const TriangleId u : mesh.neighbors[i]) {
      if (u != kInvalid && u >= t) {
        fail("triangle " + std::to_string(i) + " has neighbour " + std::to_string(u) + " of " +
             std::to_string(t) + " triangles");
      }
    }
  }
  for (std::size_t i = 0; i < mesh.segments.size(); ++i) {
    const MeshSegment& s = mesh.segments[i];
    if (s.a >= n || s.b >= n || (mesh.order() == 2 && s.midside >= n)) {
      fail("segment " + std::to_string(i) + " (" + std::to_string(s.a) + ", " +
           std::to_string(s.b) + ") refers to a vertex beyond the " + std::to_string(n) +
           " vertices");
    }
  }
}

void move_vertices(Mesh& mesh, std::span<const VertexId> new_id) {
  const std::size_t n = mesh.points.size();
  std::vector<Point> points(n);
  for (std::size_t v = 0; v < n; ++v) points[new_id[v]] = mesh.points[v];
  mesh.points.swap(points);
  if (mesh.attribute_count > 0) {
    const auto width = static_cast<std::size_t>(mesh.attribute_count);
    std::vector<double> attributes(mesh.point_attributes.size());
    for (std::size_t v = 0; v < n; ++v) {
      std::copy_n(mesh.point_attributes.begin() + static_cast<std::ptrdiff_t>(v * width), width,
                  attributes.begin() + static_cast<std::ptrdiff_t>(new_id[v] * width));
    }
    mesh.point_attributes.swap(attributes);
  }
  if (!mesh.point_markers.empty()) {
    std::vector<int> markers(n);
    for (std::size_t v = 0; v < n; ++v) markers[new_id[v]] = mesh.point_markers[v];
    mesh.point_markers.swap(markers);
  }
  for (auto& t : mesh.triangles) {
    for (VertexId& v : t) v = new_id[v];
  }
  for (auto& nodes : mesh.midside_nodes) {
    for (VertexId& v : nodes) v = new_id[v];
  }
  for (MeshSegment& s : mesh.segments) {
    s.a = new_id[s.a];
    s.b = new_id[s.b];
    if (mesh.order() == 2) s.midside = new_id[s.midside];
  }
}

std::array<VertexId, 3> sorted_corners(const std::array<VertexId, 3>& t) {
  std::array<VertexId, 3> s = t;
  if (s[0] > s[1]) std::swap(s[0], s[1]);
  if (s[1] > s[2]) std::swap(s[1], s[2]);
  if (s[0] > s[1]) std::swap(s[0], s[1]);
  return s;
}

// The old triangle ids in their new order. The sort keys are recomputed where they are
// compared rather than stored: three comparisons of ids cost less than writing and reading back
// twelve bytes per triangle.
std::vector<TriangleId> triangle_order(const Mesh& mesh) {
  const std::size_t n = mesh.points.size();
  const auto count = static_cast<TriangleId>(mesh.triangles.size());
  auto lowest = [&](TriangleId t) {
    const auto& c = mesh.triangles[t];
    return std::min({c[0], c[1], c[2]});
  };
  std::vector<TriangleId> bucket(n + 1, 0);
  for (TriangleId t = 0; t < count; ++t) ++bucket[lowest(t) + 1];
  for (std::size_t v = 0; v < n; ++v) bucket[v + 1] += bucket[v];
  std::vector<TriangleId> order(count);
  // The bucket starts serve as fill cursors: afterwards bucket[v] is where bucket v ends.
  for (TriangleId t = 0; t < count; ++t) order[bucket[lowest(t)]++] = t;
  // Within a bucket by the other two corners; the strict comparison keeps equal keys in their
  // old order.
  std::size_t begin = 0;
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t j = begin + 1; j < bucket[v]; ++j) {
      const TriangleId t = order[j];
      const auto key = sorted_corners(mesh.triangles[t]);
      std::size_t p = j;
      for (; p > begin && key < sorted_corners(mesh.triangles[order[p - 1]]); --p) {
        order[p] = order[p - 1];
      }
      order[p] = t;
    }
    begin = bucket[v];
  }
  return order;
}

void move_triangles(Mesh& mesh, const std::vector<TriangleId>& order) {
  const std::size_t count = order.size();
  std::vector<std::array<VertexId, 3>> triangles(count);
  for (std::size_t i = 0; i < count; ++i) triangles[i] = mesh.triangles[order[i]];
  mesh.triangles.swap(triangles);
  if (!mesh.midside_nodes.empty()) {
    std::vector<std::array<VertexId, 3>> midside(count);
    for (std::size_t i = 0; i < count; ++i) midside[i] = mesh.midside_nodes[order[i]];
    mesh.midside_nodes.swap(midside);
  }
  if (!mesh.neighbors.empty()) {
    std::vector<TriangleId> new_index(count);
    for (std::size_t i = 0; i < count; ++i) new_index[order[i]] = static_cast<TriangleId>(i);
    std::vector<std::array<TriangleId, 3>> neighbors(count);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        const TriangleId u = mesh.neighbors[order[i]][k];
        neighbors[i][k] = u == kInvalid ? kInvalid : new_index[u];
      }
    }
    mesh.neighbors.swap(neighbors);
  }
  if (!mesh.triangle_regions.empty()) {
    std::vector<int> regions(count);
    for (std::size_t i = 0; i < count; ++i) regions[i] = mesh.triangle_regions[order[i]];
    mesh.triangle_regions.swap(regions);
  }
}

}  // namespace

std::string_view renumber_method_name(RenumberMethod method) {
  for (const NamedMethod& entry : kMethods) {
    if (entry.method == method) return entry.name;
  }
  throw Error(ErrorCode::kInternal, "renumber_method_name: invalid RenumberMethod value " +
                                        std::to_string(static_cast<int>(method)));
}

RenumberMethod parse_renumber_method(std::string_view name) {
  std::string accepted;
  for (const NamedMethod& entry : kMethods) {
    if (entry.name == name) return entry.method;
    if (!accepted.empty()) accepted += ", ";
    accepted += entry.name;
  }
  throw Error(ErrorCode::kInvalidInput, "unknown renumbering method '" + std::string(name) +
                                            "' (expected one of: " + accepted + ")");
}

void apply_renumbering(Mesh& mesh, std::span<const VertexId> new_id) {
  check_arrays(mesh, true);
  const std::size_t n = mesh.points.size();
  if (new_id.size() != n) {
    fail(std::to_string(new_id.size()) + " new ids for " + std::to_string(n) + " vertices");
  }
  std::vector<bool> taken(n, false);
  for (std::size_t v = 0; v < n; ++v) {
    if (new_id[v] >= n || taken[new_id[v]]) {
      fail("new id " + std::to_string(new_id[v]) + " of vertex " + std::to_string(v) +
           " is out of range or given twice");
    }
    taken[new_id[v]] = true;
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexId v : mesh.triangles[t]) {
      if (v >= n) {
        fail("triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) + " of " +
             std::to_string(n) + " vertices");
      }
    }
  }
  move_vertices(mesh, new_id);
  move_triangles(mesh, triangle_order(mesh));
}

RenumberStats renumber(Mesh& mesh, RenumberMethod method) {
  check_arrays(mesh, false);
  RenumberStats stats;
  stats.before = matrix_profile(mesh);
  const auto begin = std::chrono::steady_clock::now();
  if (method != RenumberMethod::kNone) {
    const std::vector<VertexId> new_id = renumbering_order(mesh, method);
    move_vertices(mesh, new_id);
    move_triangles(mesh, triangle_order(mesh));
  }
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  stats.after = method == RenumberMethod::kNone ? stats.before : matrix_profile(mesh);
  return stats;
}

}  // namespace planemesh
