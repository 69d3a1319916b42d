// The renumbering stage: every method gives a permutation, the mesh is the same mesh up to that
// permutation (triangles, neighbours, markers, attributes, regions, segments), neighbour k stays
// opposite vertex k, and the band and envelope of a shuffled structured mesh come back close to
// those of its natural row-by-row numbering.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "planemesh/error.hpp"
#include "planemesh/io/domain_json.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/renumber.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

constexpr std::array<RenumberMethod, 4> kAllMethods{RenumberMethod::kNone, RenumberMethod::kBfs,
                                                    RenumberMethod::kBfsDistance,
                                                    RenumberMethod::kRcm};
constexpr std::array<RenumberMethod, 3> kReorderingMethods{
    RenumberMethod::kBfs, RenumberMethod::kBfsDistance, RenumberMethod::kRcm};

// Neighbours from the triangles alone: edge k of t runs from vertex k+1 to vertex k+2, and the
// triangle across it holds the same edge the other way.
void link_neighbors(Mesh& mesh) {
  std::map<std::pair<VertexId, VertexId>, TriangleId> edge_owner;
  for (TriangleId t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto& v = mesh.triangles[t];
      edge_owner[{v[(k + 1) % 3], v[(k + 2) % 3]}] = t;
    }
  }
  mesh.neighbors.assign(mesh.triangles.size(), {kInvalid, kInvalid, kInvalid});
  for (TriangleId t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto& v = mesh.triangles[t];
      const auto twin = edge_owner.find({v[(k + 2) % 3], v[(k + 1) % 3]});
      if (twin != edge_owner.end()) mesh.neighbors[t][k] = twin->second;
    }
  }
}

// A columns x rows grid numbered row by row from `origin`, each cell split into two
// counter-clockwise triangles. Points carry their grid position as two attributes and a marker
// (1 on the grid's border); the left and right halves are regions 1 and 2; the bottom row is a
// chain of segments with marker 7.
Mesh grid_mesh(int columns, int rows, Point origin = {}) {
  Mesh mesh;
  mesh.attribute_count = 2;
  auto id = [&](int c, int r) { return static_cast<VertexId>(r * columns + c); };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      mesh.points.push_back({origin.x + c, origin.y + r});
      mesh.point_attributes.push_back(c);
      mesh.point_attributes.push_back(r);
      const bool border = c == 0 || r == 0 || c == columns - 1 || r == rows - 1;
      mesh.point_markers.push_back(border ? 1 : 0);
    }
  }
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < columns; ++c) {
      const int region = c < columns / 2 ? 1 : 2;
      mesh.triangles.push_back({id(c, r), id(c + 1, r), id(c + 1, r + 1)});
      mesh.triangles.push_back({id(c, r), id(c + 1, r + 1), id(c, r + 1)});
      mesh.triangle_regions.push_back(region);
      mesh.triangle_regions.push_back(region);
    }
  }
  for (int c = 0; c + 1 < columns; ++c) mesh.segments.push_back({id(c, 0), id(c + 1, 0), 7});
  link_neighbors(mesh);
  return mesh;
}

// Appends `other`'s vertices, triangles and segments after `mesh`'s.
void append(Mesh& mesh, const Mesh& other) {
  const auto offset = static_cast<VertexId>(mesh.points.size());
  const auto triangle_offset = static_cast<TriangleId>(mesh.triangles.size());
  mesh.points.insert(mesh.points.end(), other.points.begin(), other.points.end());
  mesh.point_attributes.insert(mesh.point_attributes.end(), other.point_attributes.begin(),
                               other.point_attributes.end());
  mesh.point_markers.insert(mesh.point_markers.end(), other.point_markers.begin(),
                            other.point_markers.end());
  for (std::size_t t = 0; t < other.triangles.size(); ++t) {
    auto tri = other.triangles[t];
    auto around = other.neighbors[t];
    for (auto& v : tri) v += offset;
    for (auto& u : around) u = u == kInvalid ? kInvalid : u + triangle_offset;
    mesh.triangles.push_back(tri);
    mesh.neighbors.push_back(around);
    mesh.triangle_regions.push_back(other.triangle_regions[t]);
  }
  for (MeshSegment s : other.segments) {
    s.a += offset;
    s.b += offset;
    mesh.segments.push_back(s);
  }
}

// Vertices in no triangle, as a repair stage leaves merged duplicates behind.
void add_isolated_vertices(Mesh& mesh, int count, double y) {
  for (int i = 0; i < count; ++i) {
    mesh.points.push_back({-10.0 - i, y});
    mesh.point_attributes.push_back(-1);
    mesh.point_attributes.push_back(i);
    mesh.point_markers.push_back(5);
  }
}

// Gives the vertices a random numbering: a Fisher-Yates shuffle on std::mt19937, whose output
// (unlike the std distributions) is the same on every platform. The triangle order is kept.
std::vector<VertexId> shuffle_vertices(Mesh& mesh, std::uint32_t seed) {
  const std::size_t n = mesh.points.size();
  std::vector<VertexId> new_id(n);
  for (std::size_t v = 0; v < n; ++v) new_id[v] = static_cast<VertexId>(v);
  std::mt19937 random(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(new_id[i - 1], new_id[random() % i]);
  const Mesh old = mesh;
  const auto width = static_cast<std::size_t>(mesh.attribute_count);
  for (std::size_t v = 0; v < n; ++v) {
    mesh.points[new_id[v]] = old.points[v];
    mesh.point_markers[new_id[v]] = old.point_markers[v];
    for (std::size_t a = 0; a < width; ++a) {
      mesh.point_attributes[new_id[v] * width + a] = old.point_attributes[v * width + a];
    }
  }
  for (auto& t : mesh.triangles) {
    for (auto& v : t) v = new_id[v];
  }
  for (auto& s : mesh.segments) {
    s.a = new_id[s.a];
    s.b = new_id[s.b];
  }
  return new_id;
}

void expect_permutation(const std::vector<VertexId>& new_id, std::size_t n) {
  ASSERT_EQ(new_id.size(), n);
  std::vector<bool> taken(n, false);
  for (const VertexId v : new_id) {
    ASSERT_LT(v, n);
    EXPECT_FALSE(taken[v]) << "new id " << v << " given twice";
    taken[v] = true;
  }
}

using PointKey = std::pair<double, double>;
PointKey key_of(const Point& p) {
  return {p.x, p.y};
}

// A triangle as its corner points, rotated so the smallest comes first (orientation kept).
std::array<PointKey, 3> point_triangle(const Mesh& mesh, TriangleId t) {
  std::array<PointKey, 3> corners{};
  for (int k = 0; k < 3; ++k) corners[k] = key_of(mesh.points[mesh.triangles[t][k]]);
  std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
  return corners;
}

// Everything of a mesh that a renumbering must keep, in terms of points instead of ids.
struct GeometricMesh {
  std::map<PointKey, std::tuple<int, double, double>> vertices;  // marker, attributes
  std::set<PointKey> isolated;
  std::map<std::array<PointKey, 3>, int> triangles;  // region
  std::set<std::pair<std::array<PointKey, 3>, std::array<PointKey, 3>>> adjacency;
  std::size_t boundary_edges = 0;
  std::multiset<std::tuple<PointKey, PointKey, int>> segments;

  friend bool operator==(const GeometricMesh&, const GeometricMesh&) = default;
};

GeometricMesh geometric(const Mesh& mesh) {
  GeometricMesh g;
  std::vector<bool> used(mesh.points.size(), false);
  for (const auto& t : mesh.triangles) {
    for (const VertexId v : t) used[v] = true;
  }
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const PointKey p = key_of(mesh.points[v]);
    g.vertices[p] = {mesh.point_markers[v], mesh.point_attributes[2 * v],
                     mesh.point_attributes[2 * v + 1]};
    if (!used[v]) g.isolated.insert(p);
  }
  for (TriangleId t = 0; t < mesh.triangles.size(); ++t) {
    g.triangles[point_triangle(mesh, t)] = mesh.triangle_regions[t];
    for (const TriangleId u : mesh.neighbors[t]) {
      if (u == kInvalid) {
        ++g.boundary_edges;
      } else {
        g.adjacency.insert({point_triangle(mesh, t), point_triangle(mesh, u)});
      }
    }
  }
  for (const MeshSegment& s : mesh.segments) {
    g.segments.insert({key_of(mesh.points[s.a]), key_of(mesh.points[s.b]), s.marker});
  }
  return g;
}

// Neighbour k of t holds the edge opposite vertex k of t, the other way round, and names t back.
void expect_neighbour_convention(const Mesh& mesh) {
  for (TriangleId t = 0; t < mesh.triangles.size(); ++t) {
    const auto& v = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const TriangleId u = mesh.neighbors[t][k];
      if (u == kInvalid) continue;
      const auto& w = mesh.triangles[u];
      const VertexId from = v[(k + 1) % 3];
      const VertexId to = v[(k + 2) % 3];
      bool found = false;
      for (int j = 0; j < 3; ++j) {
        if (w[(j + 1) % 3] == to && w[(j + 2) % 3] == from) {
          found = true;
          EXPECT_EQ(mesh.neighbors[u][j], t);
        }
      }
      EXPECT_TRUE(found) << "triangle " << t << " edge " << k << " is not an edge of " << u;
    }
  }
}

// Triangles come in the order of their sorted corners.
void expect_triangles_follow_nodes(const Mesh& mesh) {
  auto sorted = [&](TriangleId t) {
    auto c = mesh.triangles[t];
    std::sort(c.begin(), c.end());
    return c;
  };
  for (TriangleId t = 1; t < mesh.triangles.size(); ++t) {
    EXPECT_LE(sorted(t - 1), sorted(t)) << "triangles " << t - 1 << " and " << t;
  }
}

Mesh shuffled_grid(int columns, int rows, std::uint32_t seed) {
  Mesh mesh = grid_mesh(columns, rows);
  shuffle_vertices(mesh, seed);
  return mesh;
}

// Two grids of different shapes, apart, with vertices in no triangle, all shuffled together.
// A hub joined to every vertex of a ring of `rim` vertices, shuffled: the hub's new neighbours in
// a scan are far more than the handful that an insertion sort orders.
Mesh shuffled_fan(int rim, std::uint32_t seed) {
  Mesh mesh;
  mesh.attribute_count = 2;  // its ring position and 1 on the ring
  for (int i = 0; i < rim; ++i) {
    const double a = 2 * M_PI * i / rim;
    mesh.points.push_back({std::cos(a), std::sin(a)});
    mesh.point_attributes.insert(mesh.point_attributes.end(), {static_cast<double>(i), 1.0});
    mesh.point_markers.push_back(1);
  }
  const auto hub = static_cast<VertexId>(rim);
  mesh.points.push_back({0, 0});
  mesh.point_attributes.insert(mesh.point_attributes.end(), {0.0, 0.0});
  mesh.point_markers.push_back(0);
  for (int i = 0; i < rim; ++i) {
    mesh.triangles.push_back({hub, static_cast<VertexId>(i), static_cast<VertexId>((i + 1) % rim)});
    mesh.triangle_regions.push_back(0);
  }
  link_neighbors(mesh);
  shuffle_vertices(mesh, seed);
  link_neighbors(mesh);
  return mesh;
}

Mesh three_parts() {
  Mesh mesh = grid_mesh(12, 9);
  append(mesh, grid_mesh(5, 17, {100.0, 0.0}));
  add_isolated_vertices(mesh, 3, -10.0);
  append(mesh, grid_mesh(2, 2, {0.0, 100.0}));
  add_isolated_vertices(mesh, 2, -20.0);
  shuffle_vertices(mesh, 99);
  return mesh;
}

TEST(RenumberNames, RoundTripAndUnknown) {
  for (const RenumberMethod method : kAllMethods) {
    EXPECT_EQ(parse_renumber_method(renumber_method_name(method)), method);
  }
  EXPECT_EQ(renumber_method_name(RenumberMethod::kBfsDistance), "bfs-distance");
  try {
    (void)parse_renumber_method("cuthill");
    FAIL() << "no error for an unknown method";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
    const std::string text = e.what();
    EXPECT_NE(text.find("'cuthill'"), std::string::npos) << text;
    EXPECT_NE(text.find("none, bfs, bfs-distance, rcm"), std::string::npos) << text;
  }
}

TEST(MatrixProfile, SmallMeshByHand) {
  // 0 --- 1      edges 0-1, 1-2, 2-0, 1-3, 3-2
  //  \  / |      rows: 1 reaches 0, 2 reaches 0, 3 reaches 1
  //   2 - 3      bandwidth 2 (0-2, 1-3), profile 1 + 2 + 2
  Mesh mesh;
  mesh.points = {{0, 1}, {1, 1}, {0.5, 0}, {1, 0}};
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}};
  const MatrixProfile p = matrix_profile(mesh);
  EXPECT_EQ(p.bandwidth, 2u);
  EXPECT_EQ(p.profile, 5u);
}

TEST(MatrixProfile, SixNodeElementsCoupleAllTheirNodes) {
  // The two triangles above with mid-side nodes 4-8: every node of an element reaches the
  // element's lowest node.
  Mesh mesh;
  mesh.points = {{0, 1},   {1, 1},      {0.5, 0},  {1, 0},  {0.25, 0.5},
                 {0.5, 1}, {0.75, 0.5}, {0.75, 0}, {1, 0.5}};
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}};
  mesh.midside_nodes = {{6, 5, 4}, {7, 8, 6}};
  const MatrixProfile p = matrix_profile(mesh);
  EXPECT_EQ(p.bandwidth, 7u);  // 1-8
  // Rows 1, 2, 4, 5, 6 reach 0; rows 3, 7, 8 reach 1.
  EXPECT_EQ(p.profile, 1u + 2 + 2 + 4 + 5 + 6 + 6 + 7);
  mesh.midside_nodes[1][0] = 9;
  EXPECT_THROW((void)matrix_profile(mesh), Error);
}

// Mid-side nodes are numbered among the corners: the band of a renumbered 6-node mesh is about
// the corners' band times the ratio of nodes to corners, not the corner count.
TEST(MatrixProfile, SecondOrderMeshKeepsTheRenumberedBand) {
  const auto domain = testing::source_dir() / "examples" / "curved_domain.json";
  MeshOptions options;
  const Mesh linear = generate(io::read_domain_json(domain), options).mesh;
  options.order = 2;
  const Mesh quadratic = generate(io::read_domain_json(domain), options).mesh;
  const MatrixProfile p1 = matrix_profile(linear);
  const MatrixProfile p2 = matrix_profile(quadratic);
  const double ratio =
      static_cast<double>(quadratic.points.size()) / static_cast<double>(linear.points.size());
  EXPECT_GE(static_cast<double>(p2.bandwidth), static_cast<double>(p1.bandwidth));
  EXPECT_LE(static_cast<double>(p2.bandwidth), 1.5 * ratio * static_cast<double>(p1.bandwidth));
  EXPECT_LE(static_cast<double>(p2.profile), 1.5 * ratio * ratio * static_cast<double>(p1.profile));
}

// A given order renumbers a second-order mesh as well: every element keeps its six points and
// every segment its mid-side point.
TEST(ApplyRenumbering, SecondOrderMeshesMoveTheirMidsideNodes) {
  MeshOptions options;
  options.order = 2;
  const Mesh before =
      generate(io::read_domain_json(testing::source_dir() / "examples" / "curved_domain.json"),
               options)
          .mesh;
  Mesh after = before;
  std::vector<VertexId> new_id(before.points.size());
  for (std::size_t v = 0; v < new_id.size(); ++v)
    new_id[v] = static_cast<VertexId>(new_id.size() - 1 - v);
  apply_renumbering(after, new_id);
  const auto element_points = [](const Mesh& mesh) {
    std::multiset<std::vector<std::pair<double, double>>> elements;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      std::vector<std::pair<double, double>> nodes;
      for (const VertexId v : mesh.triangles[t])
        nodes.emplace_back(mesh.points[v].x, mesh.points[v].y);
      for (const VertexId v : mesh.midside_nodes[t])
        nodes.emplace_back(mesh.points[v].x, mesh.points[v].y);
      elements.insert(nodes);
    }
    return elements;
  };
  EXPECT_EQ(element_points(after), element_points(before));
  ASSERT_EQ(after.segments.size(), before.segments.size());
  for (std::size_t s = 0; s < before.segments.size(); ++s) {
    EXPECT_EQ(after.points[after.segments[s].midside], before.points[before.segments[s].midside]);
  }
  after.midside_nodes.pop_back();
  EXPECT_THROW(apply_renumbering(after, new_id), Error);
}

TEST(MatrixProfile, NaturalGridNumbering) {
  // Row by row, the lowest neighbour of a node above the first row is the one below-left of it.
  const int columns = 60;
  const int rows = 40;
  const MatrixProfile p = matrix_profile(grid_mesh(columns, rows));
  EXPECT_EQ(p.bandwidth, static_cast<std::uint64_t>(columns + 1));
  const std::uint64_t expected =
      static_cast<std::uint64_t>(columns - 1) +  // first row
      static_cast<std::uint64_t>(rows - 1) * (columns + (columns - 1) * (columns + 1));
  EXPECT_EQ(p.profile, expected);
}

TEST(Renumber, EveryMethodGivesAPermutation) {
  for (const RenumberMethod method : kAllMethods) {
    SCOPED_TRACE(renumber_method_name(method));
    const Mesh grid = shuffled_grid(23, 17, 5);
    expect_permutation(renumbering_order(grid, method), grid.points.size());
    const Mesh parts = three_parts();
    expect_permutation(renumbering_order(parts, method), parts.points.size());
  }
}

TEST(Renumber, MeshIsUnchangedUpToThePermutation) {
  for (const RenumberMethod method : kAllMethods) {
    SCOPED_TRACE(renumber_method_name(method));
    for (Mesh mesh : {shuffled_grid(23, 17, 5), three_parts(), shuffled_fan(500, 3)}) {
      const GeometricMesh before = geometric(mesh);
      const Mesh original = mesh;
      const std::vector<VertexId> new_id = renumbering_order(mesh, method);
      renumber(mesh, method);
      EXPECT_TRUE(geometric(mesh) == before);
      expect_neighbour_convention(mesh);
      for (std::size_t v = 0; v < original.points.size(); ++v) {
        EXPECT_EQ(mesh.points[new_id[v]], original.points[v]);
      }
      // Each triangle keeps its own rotation: its first corner is still its first corner.
      std::set<std::array<VertexId, 3>> renamed;
      for (auto t : original.triangles) {
        for (auto& v : t) v = new_id[v];
        renamed.insert(t);
      }
      const std::set<std::array<VertexId, 3>> kept(mesh.triangles.begin(), mesh.triangles.end());
      EXPECT_EQ(renamed, kept);
      if (method != RenumberMethod::kNone) expect_triangles_follow_nodes(mesh);
    }
  }
}

TEST(Renumber, NoneIsTheIdentity) {
  const Mesh original = three_parts();
  const std::vector<VertexId> new_id = renumbering_order(original, RenumberMethod::kNone);
  for (std::size_t v = 0; v < new_id.size(); ++v) EXPECT_EQ(new_id[v], v);
  Mesh mesh = original;
  const RenumberStats stats = renumber(mesh, RenumberMethod::kNone);
  EXPECT_EQ(mesh.points, original.points);
  EXPECT_EQ(mesh.point_attributes, original.point_attributes);
  EXPECT_EQ(mesh.point_markers, original.point_markers);
  EXPECT_EQ(mesh.triangles, original.triangles);
  EXPECT_EQ(mesh.neighbors, original.neighbors);
  EXPECT_EQ(mesh.triangle_regions, original.triangle_regions);
  EXPECT_EQ(stats.before.bandwidth, stats.after.bandwidth);
  EXPECT_EQ(stats.before.profile, stats.after.profile);
}

TEST(Renumber, ShuffledGridComesBackCloseToTheNaturalOrder) {
  const int columns = 60;
  const int rows = 40;
  // The better of the natural orders numbers along the short side: the transposed grid, row by
  // row, is the same graph.
  const MatrixProfile natural = matrix_profile(grid_mesh(rows, columns));
  ASSERT_EQ(natural.bandwidth, static_cast<std::uint64_t>(rows + 1));
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const Mesh shuffled = shuffled_grid(columns, rows, seed);
    const MatrixProfile random = matrix_profile(shuffled);
    EXPECT_GT(random.bandwidth, 20 * natural.bandwidth);
    EXPECT_GT(random.profile, 10 * natural.profile);
    std::map<RenumberMethod, MatrixProfile> after;
    for (const RenumberMethod method : kReorderingMethods) {
      SCOPED_TRACE(renumber_method_name(method));
      Mesh mesh = shuffled;
      const RenumberStats stats = renumber(mesh, method);
      EXPECT_EQ(stats.before.bandwidth, random.bandwidth);
      EXPECT_EQ(stats.before.profile, random.profile);
      EXPECT_EQ(stats.after.bandwidth, matrix_profile(mesh).bandwidth);
      EXPECT_EQ(stats.after.profile, matrix_profile(mesh).profile);
      EXPECT_LE(stats.after.profile, natural.profile);
      after[method] = stats.after;
    }
    EXPECT_LE(after[RenumberMethod::kRcm].bandwidth, natural.bandwidth);
    EXPECT_LE(after[RenumberMethod::kBfs].bandwidth, natural.bandwidth);
    EXPECT_LE(after[RenumberMethod::kBfs].profile, after[RenumberMethod::kRcm].profile * 21 / 20);
    // Circles around a corner cross the grid on longer lines than breadth-first fronts do.
    EXPECT_LE(after[RenumberMethod::kBfsDistance].bandwidth, 2 * natural.bandwidth);
  }
}

TEST(Renumber, NarrowStripGetsItsMinimalBand) {
  // A strip two nodes wide: every numbering of it has band >= 2, and a breadth-first scan from
  // one end reaches it when it takes each front in the order of the previous one. Ordering a
  // front by distance may put the far side first, one more.
  for (const RenumberMethod method : kReorderingMethods) {
    SCOPED_TRACE(renumber_method_name(method));
    Mesh mesh = shuffled_grid(2, 200, 17);
    renumber(mesh, method);
    EXPECT_LE(matrix_profile(mesh).bandwidth, method == RenumberMethod::kBfsDistance ? 3u : 2u);
  }
}

TEST(Renumber, PartsTakeBlocksAndLooseVerticesComeLast) {
  const Mesh mesh = three_parts();
  std::vector<bool> used(mesh.points.size(), false);
  for (const auto& t : mesh.triangles) {
    for (const VertexId v : t) used[v] = true;
  }
  for (const RenumberMethod method : kReorderingMethods) {
    SCOPED_TRACE(renumber_method_name(method));
    const std::vector<VertexId> new_id = renumbering_order(mesh, method);
    // Loose vertices take the top ids in their old order.
    std::vector<VertexId> loose;
    for (VertexId v = 0; v < mesh.points.size(); ++v) {
      if (!used[v]) loose.push_back(v);
    }
    ASSERT_EQ(loose.size(), 5u);
    for (std::size_t i = 0; i < loose.size(); ++i) {
      EXPECT_EQ(new_id[loose[i]], mesh.points.size() - loose.size() + i);
    }
    // Each part occupies a contiguous block: its ids span exactly its size.
    std::map<double, std::vector<VertexId>> part_ids;  // the parts lie apart in x + y
    for (VertexId v = 0; v < mesh.points.size(); ++v) {
      if (!used[v]) continue;
      const Point& p = mesh.points[v];
      part_ids[p.x >= 100 ? 1.0 : p.y >= 100 ? 2.0 : 0.0].push_back(new_id[v]);
    }
    ASSERT_EQ(part_ids.size(), 3u);
    for (const auto& [part, ids] : part_ids) {
      const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
      EXPECT_EQ(*hi - *lo + 1, ids.size()) << "part " << part;
    }
  }
}

TEST(Renumber, BfsDistanceKeepsTheLevelStructure) {
  // The correction for distances reorders only within breadth-first levels: within each part's
  // block the highest id is the start, and the number of edges from it never grows with the id.
  Mesh mesh = three_parts();
  renumber(mesh, RenumberMethod::kBfsDistance);
  std::vector<std::vector<VertexId>> adjacent(mesh.points.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      adjacent[t[static_cast<std::size_t>(k)]].push_back(t[static_cast<std::size_t>((k + 1) % 3)]);
      adjacent[t[static_cast<std::size_t>((k + 1) % 3)]].push_back(t[static_cast<std::size_t>(k)]);
    }
  }
  std::size_t checked = 0;
  for (VertexId top = static_cast<VertexId>(mesh.points.size()); top-- > 0;) {
    if (adjacent[top].empty()) continue;
    // The block below `top`: its breadth-first levels from `top`.
    std::map<VertexId, std::size_t> level{{top, 0}};
    std::vector<VertexId> queue{top};
    for (std::size_t i = 0; i < queue.size(); ++i) {
      for (const VertexId w : adjacent[queue[i]]) {
        if (level.emplace(w, level[queue[i]] + 1).second) queue.push_back(w);
      }
    }
    const VertexId bottom = level.begin()->first;
    ASSERT_EQ(top - bottom + 1, level.size()) << "the part of " << top << " is one block";
    for (auto it = level.begin(); std::next(it) != level.end(); ++it) {
      EXPECT_GE(it->second, std::next(it)->second)
          << "ids " << it->first << " and " << it->first + 1;
    }
    checked += level.size();
    top = bottom;
  }
  EXPECT_EQ(checked, mesh.points.size() - 5);
}

TEST(Renumber, Deterministic) {
  for (const RenumberMethod method : kAllMethods) {
    SCOPED_TRACE(renumber_method_name(method));
    const Mesh original = three_parts();
    Mesh first = original;
    Mesh second = original;
    renumber(first, method);
    renumber(second, method);
    EXPECT_EQ(first.points, second.points);
    EXPECT_EQ(first.triangles, second.triangles);
    EXPECT_EQ(first.neighbors, second.neighbors);
    EXPECT_EQ(renumbering_order(original, method), renumbering_order(original, method));
  }
}

TEST(Renumber, EmptyAndSingleTriangleMeshes) {
  for (const RenumberMethod method : kAllMethods) {
    SCOPED_TRACE(renumber_method_name(method));
    Mesh empty;
    const RenumberStats stats = renumber(empty, method);
    EXPECT_EQ(stats.after.bandwidth, 0u);
    EXPECT_EQ(stats.after.profile, 0u);
    EXPECT_TRUE(renumbering_order(empty, method).empty());

    Mesh single;
    single.points = {{0, 0}, {5, 0}, {1, 1}, {0, 4}};  // vertex 1 is in no triangle
    single.point_markers = {1, 2, 3, 4};
    single.triangles = {{3, 0, 2}};
    single.neighbors = {{kInvalid, kInvalid, kInvalid}};
    single.triangle_regions = {6};
    single.attribute_count = 2;
    single.point_attributes = {0, 0, 1, 1, 2, 2, 3, 3};
    const GeometricMesh before = geometric(single);
    expect_permutation(renumbering_order(single, method), 4);
    renumber(single, method);
    EXPECT_TRUE(geometric(single) == before);
    if (method != RenumberMethod::kNone) {
      EXPECT_EQ(single.points[3], (Point{5, 0})) << "the loose vertex goes last";
      EXPECT_EQ(matrix_profile(single).bandwidth, 2u);
    }
  }
}

TEST(Renumber, InconsistentMeshIsRefusedAndLeftAlone) {
  Mesh bad_vertex = grid_mesh(4, 3);
  bad_vertex.triangles[2][1] = 99;
  Mesh bad_neighbour = grid_mesh(4, 3);
  bad_neighbour.neighbors[0][0] = 1000;
  Mesh bad_markers = grid_mesh(4, 3);
  bad_markers.point_markers.pop_back();
  Mesh bad_segment = grid_mesh(4, 3);
  bad_segment.segments[0].b = 12;
  for (Mesh mesh : {bad_vertex, bad_neighbour, bad_markers, bad_segment}) {
    const Mesh original = mesh;
    try {
      renumber(mesh, RenumberMethod::kRcm);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidInput) << e.what();
    }
    EXPECT_EQ(mesh.points, original.points);
    EXPECT_EQ(mesh.triangles, original.triangles);
  }
  EXPECT_THROW((void)matrix_profile(bad_vertex), Error);
}

TEST(Renumber, ApplyRenumberingTakesAGivenOrderAndRefusesOthers) {
  const Mesh original = three_parts();
  const std::vector<VertexId> new_id = renumbering_order(original, RenumberMethod::kRcm);
  Mesh given = original;
  apply_renumbering(given, new_id);
  Mesh own = original;
  renumber(own, RenumberMethod::kRcm);
  EXPECT_EQ(given.points, own.points);
  EXPECT_EQ(given.triangles, own.triangles);
  EXPECT_EQ(given.neighbors, own.neighbors);
  EXPECT_EQ(given.point_markers, own.point_markers);
  std::vector<VertexId> twice = new_id;
  twice[1] = twice[0];
  std::vector<VertexId> short_of_one = new_id;
  short_of_one.pop_back();
  for (const auto& bad : {twice, short_of_one}) {
    Mesh mesh = original;
    EXPECT_THROW(apply_renumbering(mesh, bad), Error);
    EXPECT_EQ(mesh.points, original.points);
    EXPECT_EQ(mesh.triangles, original.triangles);
  }
}

// A square with a square hole (its edges run clockwise, so the filled side is outside it).
Domain square_with_hole() {
  Domain domain;
  for (const Point p : {Point{0, 0}, Point{10, 0}, Point{10, 10}, Point{0, 10}, Point{4, 4},
                        Point{6, 4}, Point{6, 6}, Point{4, 6}}) {
    domain.add_vertex(p);
  }
  for (VertexId v = 0; v < 4; ++v) {
    domain.add_edge(v, (v + 1) % 4);
    domain.add_edge(4 + (v + 1) % 4, 4 + v);
  }
  return domain;
}

TEST(Renumber, PipelineNumbersForTheMatrixByDefault) {
  const Domain domain = square_with_hole();
  const MeshResult result = generate(domain);
  EXPECT_EQ(matrix_profile(result.mesh).bandwidth, result.renumbering.after.bandwidth);
  EXPECT_LT(result.renumbering.after.bandwidth * 4, result.renumbering.before.bandwidth);
  Mesh again = result.mesh;
  EXPECT_EQ(renumbering_order(again, RenumberMethod::kBfs).size(), again.points.size());
}

// The added nodes follow a Hilbert curve, which keeps the nodes of an element close in memory
// (the envelope small) but not the band: the curve's halves meet along a line across the whole
// domain. Against the same mesh with its added nodes shuffled, the envelope must be several
// times smaller; against the bfs renumbering, not far above.
TEST(Renumber, NoneKeepsInputVerticesAndOrdersTheAddedNodesAlongACurve) {
  const Domain domain = square_with_hole();
  MeshOptions options;
  options.renumber = RenumberMethod::kNone;
  const MeshResult result = generate(domain, options);
  const Mesh& mesh = result.mesh;
  ASSERT_GT(mesh.points.size(), 200u);
  for (VertexId v = 0; v < domain.vertices.size(); ++v) {
    EXPECT_EQ(mesh.points[v], domain.vertices[v].position) << "input vertex " << v;
  }
  expect_triangles_follow_nodes(mesh);
  EXPECT_EQ(result.renumbering.before.profile, result.renumbering.after.profile);

  const std::size_t inputs = domain.vertices.size();
  std::vector<VertexId> shuffle(mesh.points.size());
  for (VertexId v = 0; v < shuffle.size(); ++v) shuffle[v] = v;
  std::mt19937 random(3);
  std::shuffle(shuffle.begin() + static_cast<std::ptrdiff_t>(inputs), shuffle.end(), random);
  Mesh shuffled = mesh;
  apply_renumbering(shuffled, shuffle);
  Mesh renumbered = mesh;
  const MatrixProfile bfs = renumber(renumbered, RenumberMethod::kBfs).after;
  const std::uint64_t profile = result.renumbering.after.profile;
  EXPECT_LT(profile * 4, matrix_profile(shuffled).profile);
  EXPECT_LT(profile, bfs.profile * 4);
}

// Every corpus domain meshed as the tool meshes it by default (angles of at least 30 degrees)
// and as the bare constrained triangulation, in the input numbering: bfs must come within 5% of
// reverse Cuthill-McKee in both band and envelope, and in fact never exceed it. It prints every
// method's band and envelope.
TEST(RenumberCorpus, BfsIsWithinFivePercentOfRcmOnEveryMesh) {
  const auto shared = testing::shared_dir();
  if (!shared) GTEST_SKIP() << "the shared corpus is not beside the checkout";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(*shared / "corpus")) {
    if (entry.path().extension() == ".poly") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::printf("%-30s %-10s %8s  %9s %11s  %7s %10s  %7s %10s  %7s %10s  %5s %5s\n", "file", "mesh",
              "vertices", "none bw", "profile", "bfs bw", "profile", "dist bw", "profile", "rcm bw",
              "profile", "bw", "prof");
  int meshes = 0;
  for (const auto& file : files) {
    for (const RefineMode mode : {RefineMode::kGuaranteed, RefineMode::kNone}) {
      MeshOptions options;
      options.refine.mode = mode;
      options.renumber = RenumberMethod::kNone;
      MeshResult result;
      try {
        result = generate(io::read_poly_domain(file).domain, options);
      } catch (const Error& e) {
        // One corpus outline crosses itself; the mesh corpus test checks that it is refused.
        ASSERT_EQ(e.code(), ErrorCode::kInvalidDomain) << file << ": " << e.what();
        continue;
      }
      ++meshes;
      std::map<RenumberMethod, MatrixProfile> after;
      for (const RenumberMethod method : kAllMethods) {
        Mesh mesh = result.mesh;
        after[method] = renumber(mesh, method).after;
      }
      const MatrixProfile& bfs = after[RenumberMethod::kBfs];
      const MatrixProfile& rcm = after[RenumberMethod::kRcm];
      const double band_ratio = static_cast<double>(bfs.bandwidth) /
                                static_cast<double>(std::max<std::uint64_t>(rcm.bandwidth, 1));
      const double profile_ratio = static_cast<double>(bfs.profile) /
                                   static_cast<double>(std::max<std::uint64_t>(rcm.profile, 1));
      const std::string name = file.stem().string();
      const char* kind = mode == RefineMode::kNone ? "cdt" : "angle30";
      std::printf(
          "%-30s %-10s %8zu  %9llu %11llu  %7llu %10llu  %7llu %10llu  %7llu %10llu  %5.3f %5.3f\n",
          name.c_str(), kind, result.mesh.points.size(),
          static_cast<unsigned long long>(after[RenumberMethod::kNone].bandwidth),
          static_cast<unsigned long long>(after[RenumberMethod::kNone].profile),
          static_cast<unsigned long long>(bfs.bandwidth),
          static_cast<unsigned long long>(bfs.profile),
          static_cast<unsigned long long>(after[RenumberMethod::kBfsDistance].bandwidth),
          static_cast<unsigned long long>(after[RenumberMethod::kBfsDistance].profile),
          static_cast<unsigned long long>(rcm.bandwidth),
          static_cast<unsigned long long>(rcm.profile), band_ratio, profile_ratio);
      EXPECT_LE(bfs.bandwidth * 20, rcm.bandwidth * 21) << name << " (" << kind << ")";
      EXPECT_LE(bfs.profile * 20, rcm.profile * 21) << name << " (" << kind << ")";
      // rcm's numbering is one of bfs's candidates and its yardstick, so neither exceeds it.
      EXPECT_LE(bfs.bandwidth, rcm.bandwidth) << name << " (" << kind << ")";
      EXPECT_LE(bfs.profile, rcm.profile) << name << " (" << kind << ")";
    }
  }
  // Refused: the self-intersecting outline, and the open linework that bounds no region.
  EXPECT_GE(meshes, 2 * (static_cast<int>(files.size()) - 2)) << "only two domains may be refused";
}

}  // namespace
}  // namespace planemesh
