// The constrained triangulation of whole domains (paper §4.3-4.4): every stage in turn on the
// paper's Fig. 1 domain and on generated domains, with the invariants checked exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "delaunay/locate.hpp"
#include "planemesh/check.hpp"
#include "planemesh/discretize.hpp"
#include "planemesh/io/domain_json.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/regions.hpp"
#include "planemesh/repair.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

std::optional<HalfEdge> find_half_edge_for_test(const Triangulation& mesh, VertexId a, VertexId b) {
  const HalfEdge h = find_half_edge(mesh, a, b);
  if (h == kInvalid) return std::nullopt;
  return h;
}

double triangle_area(const Mesh& mesh, std::size_t t) {
  const auto& v = mesh.triangles[t];
  const Point a = mesh.points[v[0]], b = mesh.points[v[1]], c = mesh.points[v[2]];
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

Domain fig1() {
  return io::read_domain_json(testing::source_dir() / "examples" / "fig1_complex_domain.json");
}

// Runs the stages one by one and checks the invariants after each.
BoundaryTriangulation staged(const Domain& domain, RecoveryMethod method, Subdivision& faces) {
  faces = compute_subdivision(domain);
  const Discretization nodes = discretize(domain, faces, {});
  BoundaryOptions options;
  options.recovery.method = method;
  BoundaryTriangulation boundary = triangulate_boundary(domain, nodes, options);
  testing::expect_valid(boundary.mesh, DelaunayCheck::kConstrained);
  for (const auto& s : boundary.segments) {
    const auto h = find_half_edge_for_test(boundary.mesh, s.a, s.b);
    EXPECT_TRUE(h.has_value() && boundary.mesh.is_constrained(*h)) << s.a << "-" << s.b;
  }
  (void)remove_obsolete_triangles(boundary, faces);
  testing::expect_valid(boundary.mesh, DelaunayCheck::kConstrained);
  return boundary;
}

class Methods : public ::testing::TestWithParam<RecoveryMethod> {};

TEST_P(Methods, Fig1HasThreeSubdomainsTwoHolesAndTheFreeEdge) {
  const Domain domain = fig1();
  Subdivision faces;
  const BoundaryTriangulation boundary = staged(domain, GetParam(), faces);
  const Mesh mesh = to_mesh(boundary.mesh);

  // Areas per sub-domain: ABFGH less the hole IJKL, BCDEF less the hole MNO, and STUV.
  std::map<int, double> area;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    area[mesh.triangle_regions[t]] += triangle_area(mesh, t);
  ASSERT_EQ(area.size(), 3u);
  std::multiset<double> rounded;
  for (const auto& [region, a] : area) rounded.insert(std::round(a * 1e9) / 1e9);
  EXPECT_EQ(rounded, (std::multiset<double>{1.0, 39.0, 43.5}));

  // No triangle inside either hole.
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& v = mesh.triangles[t];
    const double cx = (mesh.points[v[0]].x + mesh.points[v[1]].x + mesh.points[v[2]].x) / 3;
    const double cy = (mesh.points[v[0]].y + mesh.points[v[1]].y + mesh.points[v[2]].y) / 3;
    const bool in_ijkl =
        cx > 1 && cx < 4 && cy > 2 && cy < 5 && !(cx > 2 && cx < 3 && cy > 3 && cy < 4);
    EXPECT_FALSE(in_ijkl) << "triangle " << t << " in hole IJKL";
    const bool in_mno = orient2d({8, 2}, {11, 2}, {cx, cy}) == Sign::kPositive &&
                        orient2d({11, 2}, {9, 5}, {cx, cy}) == Sign::kPositive &&
                        orient2d({9, 5}, {8, 2}, {cx, cy}) == Sign::kPositive;
    EXPECT_FALSE(in_mno) << "triangle " << t << " in hole MNO";
  }

  // The free edge PR (edge 16) is constrained and has the same sub-domain on both sides.
  std::size_t pr_pieces = 0;
  for (const auto& s : boundary.segments) {
    if (s.edge != 16) continue;
    ++pr_pieces;
    const auto h = find_half_edge_for_test(boundary.mesh, s.a, s.b);
    ASSERT_TRUE(h.has_value());
    const HalfEdge g = boundary.mesh.twin(*h);
    ASSERT_NE(g, kInvalid);
    EXPECT_EQ(boundary.mesh.region(triangle_of(*h)), boundary.mesh.region(triangle_of(g)));
  }
  EXPECT_GT(pr_pieces, 0u);
  // The isolated vertex Q (id 16) is a mesh node.
  EXPECT_NE(boundary.mesh.vertex_triangle(16), kInvalid);
}

TEST_P(Methods, GearWithHolesOfManyVertices) {
  // A gear outline of 20000 vertices with 12 circular holes: long runs of missing segments.
  Domain domain;
  const int teeth = 200;
  const int per_tooth = 100;
  std::vector<VertexId> outline;
  for (int i = 0; i < teeth * per_tooth; ++i) {
    const double angle = 2 * M_PI * i / (teeth * per_tooth);
    const double phase = static_cast<double>(i % per_tooth) / per_tooth;
    const double radius = phase < 0.5 ? 1.0 : 1.05;
    outline.push_back(domain.add_vertex({radius * std::cos(angle), radius * std::sin(angle)}));
  }
  for (std::size_t i = 0; i < outline.size(); ++i)
    domain.add_edge(outline[i], outline[(i + 1) % outline.size()]);
  for (int h = 0; h < 12; ++h) {
    const double cx = 0.6 * std::cos(2 * M_PI * h / 12), cy = 0.6 * std::sin(2 * M_PI * h / 12);
    std::vector<VertexId> ring;
    for (int i = 0; i < 64; ++i) {
      const double angle = -2 * M_PI * i / 64;  // clockwise: a hole
      ring.push_back(domain.add_vertex({cx + 0.1 * std::cos(angle), cy + 0.1 * std::sin(angle)}));
    }
    for (int i = 0; i < 64; ++i) domain.add_edge(ring[i], ring[(i + 1) % 64]);
  }
  Subdivision faces;
  const BoundaryTriangulation boundary = staged(domain, GetParam(), faces);
  const Mesh mesh = to_mesh(boundary.mesh);
  double total = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) total += triangle_area(mesh, t);
  double expected = 0;
  for (const Face& f : faces.faces) {
    if (f.filled) expected += f.area;
  }
  EXPECT_NEAR(total, expected, 1e-9 * expected);
}

INSTANTIATE_TEST_SUITE_P(Pipeline, Methods,
                         ::testing::Values(RecoveryMethod::kSplit, RecoveryMethod::kSwap),
                         [](const auto& info) {
                           return std::string(info.param == RecoveryMethod::kSplit ? "Split"
                                                                                   : "Swap");
                         });

TEST(Pipeline, BoundaryNodeCountIsExact) {
  MeshOptions options;
  options.discretize.boundary_nodes = 96;
  options.refine.mode = RefineMode::kNone;  // refinement would split encroached segments
  Domain square;
  for (const Point p : {Point{0, 0}, Point{1, 0}, Point{1, 1}, Point{0, 1}}) square.add_vertex(p);
  for (VertexId v = 0; v < 4; ++v) square.add_edge(v, (v + 1) % 4);
  const MeshResult result = generate(square, options);
  EXPECT_EQ(result.mesh.points.size(), 100u);
  EXPECT_EQ(result.mesh.segments.size(), 100u);
  for (const auto& s : result.mesh.segments) {
    const Point a = result.mesh.points[s.a], b = result.mesh.points[s.b];
    EXPECT_NEAR(std::hypot(a.x - b.x, a.y - b.y), 0.04, 1e-12);
  }
}

TEST(Pipeline, ToleratedSlipsGiveWarningsAndAValidMesh) {
  // A square whose corner 2 appears twice (vertex 4 repeats it) and whose bottom edge runs
  // through vertex 5 (it lies exactly on it).
  Domain domain;
  for (const Point p :
       {Point{0, 0}, Point{4, 0}, Point{4, 4}, Point{0, 4}, Point{4, 4}, Point{2, 0}})
    domain.add_vertex(p);
  domain.add_edge(0, 1);
  domain.add_edge(1, 2);
  domain.add_edge(4, 3);
  domain.add_edge(3, 0);
  MeshOptions options;
  options.renumber = RenumberMethod::kNone;  // the input numbering names vertex 5 below
  const MeshResult result = generate(domain, options);
  std::string warnings;
  for (const auto& d : result.diagnostics) warnings += d.message + "\n";
  EXPECT_NE(warnings.find("vertex 4 at (4, 4) has the coordinates of vertex 2"), std::string::npos)
      << warnings;
  EXPECT_NE(warnings.find("vertex 5 at (2, 0) lies on edge 0"), std::string::npos) << warnings;
  double total = 0;
  for (std::size_t t = 0; t < result.mesh.triangles.size(); ++t)
    total += triangle_area(result.mesh, t);
  EXPECT_NEAR(total, 16.0, 1e-12);
  bool uses_5 = false;
  for (const auto& s : result.mesh.segments) uses_5 |= s.a == 5 || s.b == 5;
  EXPECT_TRUE(uses_5) << "the split vertex is on the boundary";
}

TEST(Pipeline, NonFiniteVertexIsLeftToValidation) {
  // Repair looks for vertices on the straight edges; an edge to a NaN vertex has no line to
  // look along, and validate() is the one to name the vertex.
  Domain domain;
  for (const Point p : {Point{0, 0}, Point{std::nan(""), 0}, Point{0, 1}, Point{0.5, 0}})
    domain.add_vertex(p);
  for (VertexId v = 0; v < 3; ++v) domain.add_edge(v, (v + 1) % 3);
  const RepairResult repaired = repair_domain(domain);
  EXPECT_EQ(repaired.domain.edges.size(), 3u);
  try {
    (void)generate(domain, {});
    FAIL() << "expected an invalid-domain error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidDomain);
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, VertexOnAnEdgeIsFoundAcrossTheWholeDoubleRange) {
  // The vertex grid's box is wider than the largest double, and so are the products that
  // would order the two vertices along the bottom edge.
  Domain domain;
  for (const Point p : {Point{-1e308, -1e308}, Point{1e308, -1e308}, Point{1e308, 1e308},
                        Point{-1e308, 1e308}, Point{5e307, -1e308}, Point{-5e307, -1e308}})
    domain.add_vertex(p);
  for (VertexId v = 0; v < 4; ++v) domain.add_edge(v, (v + 1) % 4);
  const RepairResult repaired = repair_domain(domain);
  ASSERT_EQ(repaired.domain.edges.size(), 6u);
  EXPECT_EQ(repaired.domain.edges[0].second, 5u);
  EXPECT_EQ(repaired.domain.edges[1].first, 5u);
  EXPECT_EQ(repaired.domain.edges[1].second, 4u);
  EXPECT_EQ(repaired.domain.edges[2].first, 4u);
}

// A vertex lies on a tooth of a comb, whose long sides run close together: it must split the
// tooth, whether the other edges are clear of each other or two of them cross (before the vertex
// in the sweep's order, so that the grid finds it).
TEST(Pipeline, RepairSplitsATeethSideOfACombAtAVertex) {
  constexpr int kTeeth = 500;
  const double w = 0.5 / kTeeth;
  Domain domain = testing::comb_domain(kTeeth);
  const auto on_tooth = static_cast<VertexId>(domain.vertices.size());
  domain.add_vertex({domain.vertices[4 * 450 + 1].position.x, -0.25});  // on tooth 450

  // The tooth's foot, the vertex, the tooth's head: two edges where there was one.
  const auto expect_split = [on_tooth](const Domain& input) {
    const RepairResult repaired = repair_domain(input);
    for (const Diagnostic& d : repaired.diagnostics)
      EXPECT_EQ(d.message.find("cross or overlap"), std::string::npos) << d.message;
    EXPECT_EQ(repaired.domain.edges.size(), input.edges.size() + 1);
    const std::vector<DomainEdge>& edges = repaired.domain.edges;
    const auto from_foot = std::find_if(edges.begin(), edges.end(),
                                        [](const DomainEdge& e) { return e.first == 4 * 450 + 1; });
    ASSERT_NE(from_foot, edges.end());
    EXPECT_EQ(from_foot->second, on_tooth);
    ASSERT_NE(from_foot + 1, edges.end());
    EXPECT_EQ((from_foot + 1)->first, on_tooth);
    EXPECT_EQ((from_foot + 1)->second, 4 * 450 + 2);
  };
  expect_split(domain);

  Domain crossing = domain;
  const VertexId from = crossing.add_vertex({2 * w * 100 + 0.5 * w, -0.5});
  const VertexId to = crossing.add_vertex({2 * w * 101 + 0.5 * w, -0.5});
  crossing.add_edge(from, to, StraightShape{}, FilledSide::kBoth);
  expect_split(crossing);
}

// Two edges cross among 200,000 that run close together: refused at once, naming them, where
// comparing every pair would take minutes.
TEST(Pipeline, ACrossingInADenseCombIsRefusedQuickly) {
  constexpr int kTeeth = 50000;
  const double w = 0.5 / kTeeth;
  Domain domain = testing::comb_domain(kTeeth);
  const VertexId from = domain.add_vertex({2 * w * 700 + 0.5 * w, -0.5});
  const VertexId to = domain.add_vertex({2 * w * 701 + 0.5 * w, -0.5});
  const EdgeId across = domain.add_edge(from, to, StraightShape{}, FilledSide::kBoth);
  domain.add_vertex({domain.vertices[4 * 9000 + 1].position.x, -0.25});  // beyond the crossing

  const RepairResult repaired = repair_domain(domain);
  EXPECT_EQ(repaired.domain.edges.size(), domain.edges.size());
  ASSERT_FALSE(repaired.diagnostics.empty());
  EXPECT_NE(repaired.diagnostics.back().message.find("edges 2801 and " + std::to_string(across) +
                                                     " cross or overlap"),
            std::string::npos)
      << repaired.diagnostics.back().message;
  try {
    (void)generate(domain, {});
    FAIL() << "expected an invalid-domain error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidDomain);
    EXPECT_NE(std::string(e.what()).find("edge 2801 (vertices 2801 -> 2802) and edge " +
                                         std::to_string(across)),
              std::string::npos)
        << e.what();
  }
}

TEST(Pipeline, CrossingEdgesAreRefusedWithTheirIds) {
  Domain domain;
  for (const Point p :
       {Point{0, 0}, Point{4, 0}, Point{4, 4}, Point{0, 4}, Point{-1, 2}, Point{5, 2}})
    domain.add_vertex(p);
  for (VertexId v = 0; v < 4; ++v) domain.add_edge(v, (v + 1) % 4);
  domain.add_edge(4, 5, StraightShape{}, FilledSide::kBoth);
  try {
    (void)generate(domain, {});
    FAIL() << "expected an invalid-domain error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidDomain);
    EXPECT_NE(std::string(e.what()).find("edge 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace planemesh
