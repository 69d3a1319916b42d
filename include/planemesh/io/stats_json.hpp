// The statistics of a mesh in one place, so that every report -- `planemesh stats` as text or
// JSON, `-o FILE.json`, benchmarks comparing planemesh with other generators -- gives the same
// numbers for the same triangles, whoever made them.
//
// The JSON document, keys in this order:
//   vertices, triangle_vertices, triangles, segments, regions     counts (see MeshStatistics)
//   angle_degrees {min, max}                  smallest and largest inner angle
//   alpha {min, mean}, radius_ratio {min, mean}   shape coefficients of quality.hpp
//   area {min, max}                           signed: negative for an inverted triangle
//   min_angle_histogram {bin_degrees, counts} triangles by smallest angle, bins of 10 degrees
//   degree_histogram {counts, last_bin_min_degree}   vertices by number of incident edges
//   matrix {bandwidth, profile}               of the elements' matrix in the mesh's numbering
// and, from a MeshResult:
//   stages [{stage, seconds, cpu_seconds, peak_memory_bytes, vertices, triangles}]
//                                   time, the process's peak memory and the size after each stage
//   refinement {inserted_nodes, segment_splits, ..., node_limit_reached, seconds}
//   improvement {initial {min_alpha, mean_alpha, min_angle, low_degree_nodes, ...},
//                passes [{... the same after each pass, moved, swapped, ..., seconds}], seconds}
//   renumbering {before {bandwidth, profile}, after {...}, seconds}
// Numbers are written in the shortest form that reads back to the same double; a mesh without
// triangles has 0 for its angles and coefficients.
#pragma once

#include <cstddef>
#include <string>

#include "planemesh/mesh.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/quality.hpp"
#include "planemesh/renumber.hpp"

namespace planemesh::io {

struct MeshStatistics {
  std::size_t vertices = 0;           // every point of the mesh
  std::size_t triangle_vertices = 0;  // the distinct nodes of its elements (corners, mid-sides)
  std::size_t triangles = 0;
  std::size_t segments = 0;
  std::size_t regions = 0;  // distinct sub-domain ids, 0 when the mesh has none
  QualityStats quality;
  double min_radius_ratio = 0.0;
  double mean_radius_ratio = 0.0;
  MatrixProfile profile;
};

// Throws Error(kInvalidInput) when a triangle refers to a vertex that does not exist.
[[nodiscard]] MeshStatistics mesh_statistics(const Mesh& mesh);

// The JSON text of the statistics of a mesh, or of a generated mesh with its stage reports.
[[nodiscard]] std::string format_stats_json(const Mesh& mesh);
[[nodiscard]] std::string format_stats_json(const MeshResult& result);

}  // namespace planemesh::io
