#include "planemesh/io/stats_json.hpp"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <vector>

namespace planemesh::io {

namespace {

using Json = nlohmann::ordered_json;

Json profile_json(const MatrixProfile& profile) {
  return {{"bandwidth", profile.bandwidth}, {"profile", profile.profile}};
}

Json statistics_json(const Mesh& mesh) {
  const MeshStatistics s = mesh_statistics(mesh);
  const QualityStats& q = s.quality;
  Json json;
  json["vertices"] = s.vertices;
  json["triangle_vertices"] = s.triangle_vertices;
  json["triangles"] = s.triangles;
  json["segments"] = s.segments;
  json["regions"] = s.regions;
  json["angle_degrees"] = {{"min", q.min_angle}, {"max", q.max_angle}};
  json["alpha"] = {{"min", q.min_alpha}, {"mean", q.mean_alpha}};
  json["radius_ratio"] = {{"min", s.min_radius_ratio}, {"mean", s.mean_radius_ratio}};
  json["area"] = {{"min", q.min_area}, {"max", q.max_area}};
  json["min_angle_histogram"] = {{"bin_degrees", 10}, {"counts", q.min_angle_histogram}};
  json["degree_histogram"] = {{"counts", q.degree_histogram},
                              {"last_bin_min_degree", q.degree_histogram.size() - 1}};
  json["matrix"] = profile_json(s.profile);
  return json;
}

// Quality and degrees after an improvement pass (before any, for the initial report), and what
// the pass did.
Json pass_json(const PassReport& r) {
  return {{"min_alpha", r.min_alpha},
          {"mean_alpha", r.mean_alpha},
          {"min_angle", r.min_angle},
          {"low_degree_nodes", r.low_degree},
          {"high_degree_nodes", r.high_degree},
          {"vertices", r.vertices},
          {"triangles", r.triangles},
          {"moved", r.moved},
          {"swapped", r.swapped},
          {"balanced", r.balanced},
          {"removed_nodes", r.removed_nodes},
          {"inserted_nodes", r.inserted_nodes},
          {"seconds", r.seconds}};
}

}  // namespace

MeshStatistics mesh_statistics(const Mesh& mesh) {
  MeshStatistics s;
  s.quality = quality_stats(mesh);
  s.profile = matrix_profile(mesh);  // also checks the node ids used below
  s.vertices = mesh.points.size();
  s.triangles = mesh.triangles.size();
  s.segments = mesh.segments.size();
  s.regions = std::set<int>(mesh.triangle_regions.begin(), mesh.triangle_regions.end()).size();
  std::vector<bool> used(mesh.points.size(), false);
  double ratio_sum = 0.0;
  double ratio_min = std::numeric_limits<double>::infinity();
  for (const auto& triangle : mesh.triangles) {
    for (const VertexId v : triangle) used[v] = true;
    const double ratio = shape_quality(QualityCriterion::kRadiusRatio, mesh.points[triangle[0]],
                                       mesh.points[triangle[1]], mesh.points[triangle[2]]);
    ratio_sum += ratio;
    ratio_min = std::min(ratio_min, ratio);
  }
  for (const auto& midside : mesh.midside_nodes)
    for (const VertexId v : midside) used[v] = true;
  s.triangle_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), true));
  if (!mesh.triangles.empty()) {
    s.min_radius_ratio = ratio_min;
    s.mean_radius_ratio = ratio_sum / static_cast<double>(mesh.triangles.size());
  }
  return s;
}

std::string format_stats_json(const Mesh& mesh) {
  return statistics_json(mesh).dump(2) + "\n";
}

std::string format_stats_json(const MeshResult& result) {
  Json json = statistics_json(result.mesh);
  Json stages = Json::array();
  for (const StageReport& stage : result.stages) {
    stages.push_back({{"stage", stage.stage},
                      {"seconds", stage.seconds},
                      {"cpu_seconds", stage.cpu_seconds},
                      {"peak_memory_bytes", stage.peak_memory_bytes},
                      {"vertices", stage.vertices},
                      {"triangles", stage.triangles}});
  }
  json["stages"] = std::move(stages);
  const RefineStats& r = result.refinement;
  json["refinement"] = {{"inserted_nodes", r.inserted_nodes},
                        {"segment_splits", r.segment_splits},
                        {"cancelled", r.cancelled},
                        {"rejected_encroaching", r.rejected_encroaching},
                        {"left_small_angle", r.left_small_angle},
                        {"left_min_area", r.left_min_area},
                        {"left_cancelled", r.left_cancelled},
                        {"left_by_limit", r.left_by_limit},
                        {"node_limit_reached", r.node_limit_reached},
                        {"seconds", r.seconds}};
  Json passes = Json::array();
  for (const PassReport& pass : result.improvement.passes) passes.push_back(pass_json(pass));
  json["improvement"] = {{"initial", pass_json(result.improvement.initial)},
                         {"passes", std::move(passes)},
                         {"seconds", result.improvement.seconds}};
  json["renumbering"] = {{"before", profile_json(result.renumbering.before)},
                         {"after", profile_json(result.renumbering.after)},
                         {"seconds", result.renumbering.seconds}};
  return json.dump(2) + "\n";
}

}  // namespace planemesh::io
