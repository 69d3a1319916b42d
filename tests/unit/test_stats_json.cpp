// The statistics report: the numbers of a mesh whose answers are known by hand, the JSON keys in
// their documented order, numbers that read back to the same doubles, and the stage reports of a
// generated mesh.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planemesh/io/stats_json.hpp"
#include "planemesh/pipeline.hpp"

namespace planemesh::io {
namespace {

using Json = nlohmann::json;

// The unit square as two right isosceles triangles in two regions, one boundary segment, and a
// vertex in no triangle.
Mesh unit_square() {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {5, 5}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.triangle_regions = {1, 2};
  mesh.segments = {{0, 1, 1}};
  return mesh;
}

std::vector<std::string> keys_of(const std::string& text) {
  const nlohmann::ordered_json json = nlohmann::ordered_json::parse(text);
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.push_back(key);
  return keys;
}

TEST(StatsJson, StatisticsOfAKnownMesh) {
  const MeshStatistics s = mesh_statistics(unit_square());
  EXPECT_EQ(s.vertices, 5u);
  EXPECT_EQ(s.triangle_vertices, 4u);
  EXPECT_EQ(s.triangles, 2u);
  EXPECT_EQ(s.segments, 1u);
  EXPECT_EQ(s.regions, 2u);
  EXPECT_NEAR(s.quality.min_angle, 45.0, 1e-12);
  EXPECT_NEAR(s.quality.max_angle, 90.0, 1e-12);
  // alpha = 2 sqrt(3) |cross| / sum of squared edges = 2 sqrt(3) / 4; 2r/R = 2 (sqrt(2) - 1).
  EXPECT_NEAR(s.quality.min_alpha, std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NEAR(s.min_radius_ratio, 2 * (std::sqrt(2.0) - 1), 1e-12);
  EXPECT_NEAR(s.mean_radius_ratio, 2 * (std::sqrt(2.0) - 1), 1e-12);
  EXPECT_EQ(s.profile.bandwidth, 3u);
  EXPECT_EQ(s.profile.profile, 6u);
}

TEST(StatsJson, JsonHoldsTheStatisticsInTheDocumentedOrder) {
  const Mesh mesh = unit_square();
  const std::string text = format_stats_json(mesh);
  EXPECT_EQ(keys_of(text),
            (std::vector<std::string>{"vertices", "triangle_vertices", "triangles", "segments",
                                      "regions", "angle_degrees", "alpha", "radius_ratio", "area",
                                      "min_angle_histogram", "degree_histogram", "matrix"}));
  const Json json = Json::parse(text);
  const MeshStatistics s = mesh_statistics(mesh);
  EXPECT_EQ(json["vertices"], 5);
  EXPECT_EQ(json["angle_degrees"]["min"].get<double>(), s.quality.min_angle);
  EXPECT_EQ(json["alpha"]["mean"].get<double>(), s.quality.mean_alpha);
  EXPECT_EQ(json["radius_ratio"]["min"].get<double>(), s.min_radius_ratio);
  EXPECT_EQ(json["area"]["max"].get<double>(), 0.5);
  EXPECT_EQ(json["min_angle_histogram"]["bin_degrees"], 10);
  EXPECT_EQ(json["min_angle_histogram"]["counts"], Json({0, 0, 0, 0, 2, 0}));
  // Corners 0 and 2 touch three edges, corners 1 and 3 two.
  EXPECT_EQ(json["degree_histogram"]["counts"], Json({0, 0, 2, 2, 0, 0, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(json["degree_histogram"]["last_bin_min_degree"], 11);
  EXPECT_EQ(json["matrix"], Json({{"bandwidth", 3}, {"profile", 6}}));
  EXPECT_FALSE(json.contains("stages"));
}

TEST(StatsJson, MeshWithoutTrianglesReportsZeros) {
  Mesh mesh;
  mesh.points = {{0, 0}};
  const Json json = Json::parse(format_stats_json(mesh));
  EXPECT_EQ(json["triangles"], 0);
  EXPECT_EQ(json["alpha"]["min"], 0.0);
  EXPECT_EQ(json["regions"], 0);
}

TEST(StatsJson, GeneratedMeshAddsStagesRefinementAndRenumbering) {
  Domain domain;
  for (const Point p : {Point{0, 0}, Point{2, 0}, Point{2, 1}, Point{0, 1}}) domain.add_vertex(p);
  for (VertexId v = 0; v < 4; ++v) domain.add_edge(v, (v + 1) % 4);
  MeshOptions options;
  options.renumber = RenumberMethod::kRcm;
  const MeshResult result = generate(domain, options);
  const std::string text = format_stats_json(result);
  const std::vector<std::string> keys = keys_of(text);
  ASSERT_EQ(keys.size(), 16u);
  EXPECT_EQ(std::vector<std::string>(keys.end() - 4, keys.end()),
            (std::vector<std::string>{"stages", "refinement", "improvement", "renumbering"}));
  const Json json = Json::parse(text);
  EXPECT_EQ(json["triangles"], result.mesh.triangles.size());
  ASSERT_EQ(json["stages"].size(), result.stages.size());
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    EXPECT_EQ(json["stages"][i]["stage"], result.stages[i].stage);
    EXPECT_EQ(json["stages"][i]["seconds"].get<double>(), result.stages[i].seconds);
    EXPECT_EQ(json["stages"][i]["cpu_seconds"].get<double>(), result.stages[i].cpu_seconds);
    EXPECT_EQ(json["stages"][i]["peak_memory_bytes"], result.stages[i].peak_memory_bytes);
    // A high-water mark: it never falls, and a process that meshed something used memory.
    EXPECT_GT(result.stages[i].peak_memory_bytes, 0u);
    if (i > 0) {
      EXPECT_GE(result.stages[i].peak_memory_bytes, result.stages[i - 1].peak_memory_bytes);
    }
    EXPECT_EQ(json["stages"][i]["triangles"], result.stages[i].triangles);
  }
  EXPECT_EQ(json["refinement"]["inserted_nodes"], result.refinement.inserted_nodes);
  EXPECT_EQ(json["refinement"]["node_limit_reached"], false);
  ASSERT_EQ(json["improvement"]["passes"].size(), result.improvement.passes.size());
  ASSERT_FALSE(result.improvement.passes.empty());
  EXPECT_EQ(json["improvement"]["passes"].back()["mean_alpha"].get<double>(),
            result.improvement.passes.back().mean_alpha);
  EXPECT_EQ(json["improvement"]["initial"]["low_degree_nodes"],
            result.improvement.initial.low_degree);
  EXPECT_EQ(json["renumbering"]["after"]["profile"], result.renumbering.after.profile);
  EXPECT_EQ(json["matrix"]["profile"], result.renumbering.after.profile);
}

}  // namespace
}  // namespace planemesh::io
