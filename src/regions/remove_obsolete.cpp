#include <chrono>
#include <sstream>

#include "delaunay/locate.hpp"
#include "planemesh/regions.hpp"
#include "regions/face_labels.hpp"

namespace planemesh {

std::vector<int> flood_face_labels(const Triangulation& mesh,
                                   const std::vector<ConstraintSegment>& segments,
                                   const Subdivision& faces) {
  std::vector<int> label(mesh.triangle_capacity(), kUnlabelled);
  std::vector<TriangleId> stack;
  auto seed = [&](HalfEdge h, FaceId face) {
    if (h == kInvalid) return;
    const TriangleId t = triangle_of(h);
    const int wanted = faces.faces[face].filled ? static_cast<int>(face) : kEmptyFace;
    if (label[t] == kUnlabelled) {
      label[t] = wanted;
      stack.push_back(t);
    } else if (label[t] != wanted) {
      std::ostringstream text;
      text << "triangle " << t << " lies in both face " << label[t] << " and face " << face;
      throw Error(ErrorCode::kInternal, text.str());
    }
  };
  for (const ConstraintSegment& s : segments) {
    const HalfEdge h = find_half_edge(mesh, s.a, s.b);
    if (h == kInvalid)
      throw Error(ErrorCode::kInternal, "a recovered segment is missing before the flood fill");
    // h runs a -> b in the direction of the domain edge: its triangle is on the edge's left.
    seed(h, faces.face(s.edge, Side::kLeft));
    seed(mesh.twin(h), faces.face(s.edge, Side::kRight));
  }
  while (!stack.empty()) {
    const TriangleId t = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      const HalfEdge g = mesh.twin(h);
      if (g == kInvalid || mesh.is_constrained(h)) continue;
      const TriangleId u = triangle_of(g);
      if (label[u] == label[t]) continue;
      if (label[u] != kUnlabelled) {
        std::ostringstream text;
        text << "faces " << label[t] << " and " << label[u]
             << " meet across an unconstrained edge (" << mesh.origin(h) << ", "
             << mesh.destination(h) << ")";
        throw Error(ErrorCode::kInternal, text.str());
      }
      label[u] = label[t];
      stack.push_back(u);
    }
  }
  return label;
}

namespace {

// Drops the four corners: ids below them stay, ids above move down by four.
void drop_corners(BoundaryTriangulation& boundary) {
  Triangulation& mesh = boundary.mesh;
  const VertexId first = boundary.first_corner;
  const auto count = static_cast<VertexId>(mesh.vertex_count());
  std::vector<VertexId> new_id(count);
  for (VertexId v = 0; v < count; ++v) {
    if (v < first) {
      new_id[v] = v;
    } else if (v < first + 4) {
      new_id[v] = count - 4 + (v - first);
    } else {
      new_id[v] = v - 4;
    }
  }
  mesh.renumber_vertices(new_id);
  mesh.truncate_vertices(count - 4);
  for (ConstraintSegment& s : boundary.segments) {
    s.a = new_id[s.a];
    s.b = new_id[s.b];
  }
  boundary.first_corner = kInvalid;
}

}  // namespace

RegionStats remove_obsolete_triangles(BoundaryTriangulation& boundary, const Subdivision& faces) {
  const auto start = std::chrono::steady_clock::now();
  RegionStats stats;
  Triangulation& mesh = boundary.mesh;
  const std::vector<int> label = flood_face_labels(mesh, boundary.segments, faces);
  std::vector<bool> used_face(faces.faces.size(), false);
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    const bool keep = label[t] >= 0;
    if (keep) {
      mesh.set_region(t, label[t]);
      used_face[static_cast<std::size_t>(label[t])] = true;
      ++stats.kept_triangles;
    } else {
      mesh.remove_triangle(t);
      ++stats.removed_triangles;
    }
  }
  mesh.rebuild_vertex_triangles();
  drop_corners(boundary);
  for (const bool used : used_face) stats.subdomains += used ? 1 : 0;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace planemesh
