// Second-order (6-node) triangles: the exact Jacobian test, mid-side nodes on the true curves,
// the area gain over straight triangles, the repair of elements that a curve would fold, and the
// writers and readers of 6-node meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include "planemesh/curvilinear.hpp"
#include "planemesh/io/domain_json.hpp"
#include "planemesh/io/gmsh_format.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/io/vtk_format.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/predicates.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

constexpr double kPi = std::numbers::pi;

std::array<Point, 6> element(const Mesh& mesh, std::size_t t) {
  const auto& c = mesh.triangles[t];
  const auto& m = mesh.midside_nodes[t];
  return {mesh.points[c[0]], mesh.points[c[1]], mesh.points[c[2]],
          mesh.points[m[0]], mesh.points[m[1]], mesh.points[m[2]]};
}

double cross(Point a, Point b) {
  return a.x * b.y - a.y * b.x;
}

// The integral of the Jacobian over the reference triangle: every Bernstein polynomial of degree
// 2 integrates to 1/12 there, and the coefficients are those of the derivation in
// quadratic_jacobian.cpp, written out independently here.
double quadratic_area(const std::array<Point, 6>& n) {
  const auto combo = [&](std::initializer_list<std::pair<int, double>> terms) {
    Point v{};
    for (const auto& [node, factor] : terms) {
      v.x += factor * n[static_cast<std::size_t>(node)].x;
      v.y += factor * n[static_cast<std::size_t>(node)].y;
    }
    return v;
  };
  const std::array<Point, 3> u{combo({{5, 4}, {0, -3}, {1, -1}}), combo({{1, 3}, {0, 1}, {5, -4}}),
                               combo({{3, 4}, {4, -4}, {0, 1}, {1, -1}})};
  const std::array<Point, 3> v{combo({{4, 4}, {0, -3}, {2, -1}}),
                               combo({{3, 4}, {5, -4}, {0, 1}, {2, -1}}),
                               combo({{2, 3}, {0, 1}, {4, -4}})};
  double sum = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    sum += cross(u[a], v[a]);
    for (std::size_t b = a + 1; b < 3; ++b) sum += 0.5 * (cross(u[a], v[b]) + cross(u[b], v[a]));
  }
  return sum / 12.0;
}

double linear_area(const Mesh& mesh) {
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Point& a = mesh.points[t[0]];
    const Point& b = mesh.points[t[1]];
    const Point& c = mesh.points[t[2]];
    area += 0.5 * cross({b.x - a.x, b.y - a.y}, {c.x - a.x, c.y - a.y});
  }
  return area;
}

double quadratic_area(const Mesh& mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) area += quadratic_area(element(mesh, t));
  return area;
}

void expect_positive_jacobians(const Mesh& mesh) {
  ASSERT_EQ(mesh.order(), 2);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    ASSERT_EQ(quadratic_jacobian_sign(element(mesh, t)), Sign::kPositive) << "triangle " << t;
  }
}

// A circle of radius r about the origin as two half arcs, counter-clockwise (a hole when
// clockwise).
void add_circle(Domain& domain, double r, bool clockwise) {
  const VertexId a = domain.add_vertex({r, 0.0});
  const VertexId b = domain.add_vertex({-r, 0.0});
  const double bulge = clockwise ? -1.0 : 1.0;
  domain.add_edge(a, b, CircularArcShape{bulge});
  domain.add_edge(b, a, CircularArcShape{bulge});
}

Domain annulus(double outer, double inner) {
  Domain domain;
  add_circle(domain, outer, false);
  add_circle(domain, inner, true);
  return domain;
}

MeshOptions order2() {
  MeshOptions options;
  options.order = 2;
  return options;
}

// --- The predicate --------------------------------------------------------------------------

// The mid-side node of edge (0, 1) of a straight right triangle at x: the Jacobian at corner 0
// is 4x - 1, so the node must stay in the middle half of its edge.
std::array<Point, 6> right_triangle_with_edge_node(double x, double shift = 0.0) {
  const auto at = [&](double px, double py) { return Point{px + shift, py + shift}; };
  return {at(0, 0), at(1, 0), at(0, 1), at(0.5, 0.5), at(0, 0.5), at(x, 0)};
}

TEST(QuadraticJacobian, StraightSidedElementsHaveTheSignOfTheirArea) {
  const std::array<Point, 6> ccw = right_triangle_with_edge_node(0.5);
  EXPECT_EQ(quadratic_jacobian_sign(ccw), Sign::kPositive);
  const std::array<Point, 6> cw{ccw[0], ccw[2], ccw[1], ccw[3], ccw[5], ccw[4]};
  EXPECT_EQ(quadratic_jacobian_sign(cw), Sign::kNegative);
}

TEST(QuadraticJacobian, DecidesTheQuarterPointExactly) {
  for (const double shift : {0.0, 1048576.0, -0x1p40}) {
    SCOPED_TRACE(shift);
    EXPECT_EQ(quadratic_jacobian_sign(right_triangle_with_edge_node(0.25, shift)), Sign::kZero);
    EXPECT_EQ(quadratic_jacobian_sign(right_triangle_with_edge_node(0.75, shift)), Sign::kZero);
    if (shift == 0.0) {
      EXPECT_EQ(quadratic_jacobian_sign(right_triangle_with_edge_node(std::nextafter(0.25, 0.0))),
                Sign::kNegative);
      EXPECT_EQ(quadratic_jacobian_sign(right_triangle_with_edge_node(std::nextafter(0.25, 1.0))),
                Sign::kPositive);
    }
  }
  EXPECT_EQ(quadratic_jacobian_sign(right_triangle_with_edge_node(0.2)), Sign::kNegative);
  EXPECT_EQ(quadratic_jacobian_sign(right_triangle_with_edge_node(0.3)), Sign::kPositive);
}

// The same element with its corners relabelled p1, p2, p0.
std::array<Point, 6> rotated(const std::array<Point, 6>& n) {
  return {n[1], n[2], n[0], n[4], n[5], n[3]};
}

TEST(QuadraticJacobian, QuarterPointsOfEveryEdgeAndEitherEnd) {
  for (int turns = 0; turns < 3; ++turns) {
    for (const bool mirrored : {false, true}) {
      SCOPED_TRACE(std::to_string(turns) + (mirrored ? " mirrored" : ""));
      const auto make = [&](double x) {
        std::array<Point, 6> n = right_triangle_with_edge_node(mirrored ? 1.0 - x : x);
        for (int i = 0; i < turns; ++i) n = rotated(n);
        return n;
      };
      EXPECT_EQ(quadratic_jacobian_sign(make(0.25)), Sign::kZero);
      EXPECT_EQ(quadratic_jacobian_sign(make(0.2)), Sign::kNegative);
      EXPECT_EQ(quadratic_jacobian_sign(make(0.3)), Sign::kPositive);
    }
  }
}

// The Jacobian of the Lagrange map from its shape functions, at barycentric (l0, l1, l2).
double lagrange_jacobian(const std::array<Point, 6>& n, double l1, double l2) {
  const double l0 = 1.0 - l1 - l2;
  const std::array<double, 6> d1{-(4 * l0 - 1), 4 * l1 - 1, 0.0, 4 * l2, -4 * l2, 4 * (l0 - l1)};
  const std::array<double, 6> d2{-(4 * l0 - 1), 0.0, 4 * l2 - 1, 4 * l1, 4 * (l0 - l2), -4 * l1};
  Point a{};
  Point b{};
  for (std::size_t i = 0; i < 6; ++i) {
    a = {a.x + d1[i] * n[i].x, a.y + d1[i] * n[i].y};
    b = {b.x + d2[i] * n[i].x, b.y + d2[i] * n[i].y};
  }
  return cross(a, b);
}

TEST(QuadraticJacobian, AgreesWithTheSampledJacobianOfRandomElements) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  int positive = 0;
  int folded = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double scale = 0.05 + 0.15 * (trial % 4);
    std::array<Point, 6> n{Point{0.1, 0.0}, Point{1.3, 0.2}, Point{0.4, 1.1}};
    for (std::size_t k = 0; k < 3; ++k) {
      const Point& a = n[(k + 1) % 3];
      const Point& b = n[(k + 2) % 3];
      n[3 + k] = {0.5 * (a.x + b.x) + scale * offset(random),
                  0.5 * (a.y + b.y) + scale * offset(random)};
    }
    const Sign sign = quadratic_jacobian_sign(n);
    ASSERT_EQ(quadratic_jacobian_sign(rotated(n)), sign) << trial;
    double smallest = INFINITY;
    for (int i = 0; i <= 20; ++i) {
      for (int j = 0; i + j <= 20; ++j) {
        smallest = std::min(smallest, lagrange_jacobian(n, i / 20.0, j / 20.0));
      }
    }
    if (smallest < -1e-9) {
      ASSERT_EQ(sign, Sign::kNegative) << trial;
      ++folded;
    }
    if (sign == Sign::kPositive) {
      EXPECT_GT(quadratic_area(n), 0.0);
      ++positive;
    }
  }
  EXPECT_GT(positive, 500);
  EXPECT_GT(folded, 500);
}

TEST(QuadraticJacobian, AreaFormulaIsExactForAStraightTriangle) {
  EXPECT_DOUBLE_EQ(quadratic_area(right_triangle_with_edge_node(0.5)), 0.5);
}

// --- Meshes ---------------------------------------------------------------------------------

TEST(Curvilinear, AnnulusNodesLieOnTheCirclesAndTheAreaImproves) {
  const double outer = 3.0;
  const double inner = 1.0;
  MeshOptions linear;
  linear.discretize.size = 0.4;
  MeshOptions quadratic = linear;
  quadratic.order = 2;
  const MeshResult p1 = generate(annulus(outer, inner), linear);
  const MeshResult p2 = generate(annulus(outer, inner), quadratic);
  const Mesh& mesh = p2.mesh;
  // The corners keep their order among the nodes: the k-th corner of p2 is vertex k of p1.
  std::vector<bool> is_corner(mesh.points.size(), false);
  for (const auto& t : mesh.triangles)
    for (const VertexId v : t) is_corner[v] = true;
  std::vector<VertexId> corner_of;
  for (VertexId v = 0; v < mesh.points.size(); ++v)
    if (is_corner[v]) corner_of.push_back(v);
  ASSERT_EQ(corner_of.size(), p1.mesh.points.size());
  std::vector<std::array<VertexId, 3>> renamed = p1.mesh.triangles;
  for (auto& t : renamed)
    for (VertexId& v : t) v = corner_of[v];
  ASSERT_EQ(renamed, mesh.triangles);
  expect_positive_jacobians(mesh);
  EXPECT_EQ(p2.curvilinear.moved_midside_nodes, 0u);
  EXPECT_EQ(p2.curvilinear.curved_midside_nodes, mesh.segments.size());
  // Every edge has one mid-side node, numbered right after the higher corner of its edge.
  const std::size_t corners = p1.mesh.points.size();
  std::set<std::pair<VertexId, VertexId>> edges;
  for (const auto& t : mesh.triangles) {
    for (std::size_t k = 0; k < 3; ++k) {
      edges.insert(std::minmax(t[(k + 1) % 3], t[(k + 2) % 3]));
    }
  }
  EXPECT_EQ(p2.curvilinear.midside_nodes, edges.size());
  ASSERT_EQ(mesh.points.size(), corners + p2.curvilinear.midside_nodes);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      const VertexId m = mesh.midside_nodes[t][k];
      const VertexId higher =
          std::max(mesh.triangles[t][(k + 1) % 3], mesh.triangles[t][(k + 2) % 3]);
      EXPECT_FALSE(is_corner[m]);
      EXPECT_GT(m, higher);
      for (VertexId v = higher + 1; v < m; ++v) EXPECT_FALSE(is_corner[v]) << m << " " << higher;
    }
  }
  for (const MeshSegment& s : mesh.segments) {
    const Point& p = mesh.points[s.midside];
    const double r = std::hypot(p.x, p.y);
    const double radius = r > 2.0 ? outer : inner;
    EXPECT_LT(std::abs(r - radius), 1e-12 * radius) << "node " << s.midside;
    EXPECT_EQ(mesh.point_markers[s.midside], s.marker);
  }
  const double exact = kPi * (outer * outer - inner * inner);
  const double linear_error = std::abs(linear_area(p1.mesh) - exact);
  const double quadratic_error = std::abs(quadratic_area(mesh) - exact);
  EXPECT_DOUBLE_EQ(linear_area(mesh), linear_area(p1.mesh));
  EXPECT_GT(linear_error, 1000.0 * quadratic_error)
      << "linear " << linear_error << ", quadratic " << quadratic_error;
}

TEST(Curvilinear, CurvedDomainFollowsEveryCurveKind) {
  const Domain domain =
      io::read_domain_json(testing::source_dir() / "examples" / "curved_domain.json");
  const MeshResult p1 = generate(domain);
  const MeshResult p2 = generate(domain, order2());
  const Mesh& mesh = p2.mesh;
  expect_positive_jacobians(mesh);
  std::size_t checked = 0;
  for (const MeshSegment& s : mesh.segments) {
    ASSERT_NE(s.edge, kInvalid);
    const Curve curve = domain.curve(s.edge);
    const Point& p = mesh.points[s.midside];
    if (curve.is_straight()) {
      const Point& a = mesh.points[s.a];
      const Point& b = mesh.points[s.b];
      EXPECT_EQ(p.x, 0.5 * (a.x + b.x));
      EXPECT_EQ(p.y, 0.5 * (a.y + b.y));
      continue;
    }
    // Halfway along the piece of curve, in arc length, and on the curve.
    const double before = curve.length(0.0, s.s_a);
    const double s_mid = curve.parameter_at_length(before + 0.5 * curve.length(s.s_a, s.s_b));
    const Point q = curve.point(s_mid);
    EXPECT_LT(std::hypot(p.x - q.x, p.y - q.y), 1e-12 * curve.length());
    EXPECT_NEAR(curve.length(s.s_a, s_mid), curve.length(s_mid, s.s_b),
                1e-10 * curve.length(s.s_a, s.s_b));
    const std::string& name = domain.edges[s.edge].name;
    if (name == "right half circle") {
      EXPECT_LT(std::abs(std::hypot(p.x - 10.0, p.y - 2.0) - 2.0), 2e-12);
    } else if (name.starts_with("hole")) {
      EXPECT_LT(std::abs(std::hypot(p.x - 5.0, p.y - 2.0) - 1.0), 1e-12);
    } else if (name == "left half ellipse") {
      EXPECT_NEAR(std::pow(p.x / 1.5, 2) + std::pow((p.y - 2.0) / 2.0, 2), 1.0, 1e-12);
    }
    ++checked;
  }
  EXPECT_EQ(checked, p2.curvilinear.curved_midside_nodes);
  EXPECT_GT(checked, 50u);

  double exact = 0.0;
  for (const Face& f : p2.faces.faces) {
    if (f.filled) exact += f.area;
  }
  const double linear_error = std::abs(linear_area(p1.mesh) - exact);
  const double quadratic_error = std::abs(quadratic_area(mesh) - exact);
  EXPECT_GT(linear_error, 100.0 * quadratic_error)
      << "linear " << linear_error << ", quadratic " << quadratic_error;
}

// A rectangle whose top is an arc bulging deep into it, meshed by its four vertices alone: the
// two triangles cannot follow the arc without folding.
Domain dented_rectangle(double bulge) {
  Domain domain;
  const VertexId a = domain.add_vertex({0.0, 0.0});
  const VertexId b = domain.add_vertex({2.0, 0.0});
  const VertexId c = domain.add_vertex({2.0, 1.0});
  const VertexId d = domain.add_vertex({0.0, 1.0});
  domain.add_edge(a, b);
  domain.add_edge(b, c);
  domain.add_edge(c, d, CircularArcShape{bulge});
  domain.add_edge(d, a);
  return domain;
}

MeshOptions coarse_order2() {
  MeshOptions options = order2();
  options.discretize.boundary_nodes = 0;
  options.discretize.max_turn_degrees = 0.0;
  options.refine.mode = RefineMode::kNone;
  return options;
}

TEST(Curvilinear, RepairsElementsTheCurveWouldFold) {
  const MeshResult result = generate(dented_rectangle(-0.6), coarse_order2());
  const Mesh& mesh = result.mesh;
  ASSERT_EQ(mesh.triangles.size(), 2u);
  expect_positive_jacobians(mesh);
  const CurvilinearStats& stats = result.curvilinear;
  EXPECT_EQ(stats.curved_midside_nodes, 1u);
  EXPECT_EQ(stats.moved_midside_nodes, 1u);
  EXPECT_EQ(stats.repaired_triangles, 1u);
  EXPECT_GT(stats.smallest_blend, 0.0);
  EXPECT_LT(stats.smallest_blend, 1.0);
  EXPECT_NEAR(stats.max_curve_offset, 0.6, 1e-12);
  bool warned = false;
  for (const Diagnostic& d : result.diagnostics) {
    warned |= d.message.find("1 of 1 mid-side nodes") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  // The node moved down from the chord toward the curve as far as the bisection allows.
  const MeshSegment* top = nullptr;
  for (const MeshSegment& s : mesh.segments) {
    if (s.edge == 2) top = &s;
  }
  ASSERT_NE(top, nullptr);
  const Point& p = mesh.points[top->midside];
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0 - 0.6 * stats.smallest_blend, 1e-12);
  // One bisection step further toward the curve folds the element.
  Mesh further = mesh;
  further.points[top->midside].y = 1.0 - 0.6 * (stats.smallest_blend + 0x1p-20);
  bool folds = false;
  for (std::size_t t = 0; t < further.triangles.size(); ++t) {
    folds |= quadratic_jacobian_sign(element(further, t)) != Sign::kPositive;
  }
  EXPECT_TRUE(folds);
}

// Two squares side by side whose common side is an arc bulging deep into the right one: its
// mid-side node belongs to a triangle of each sub-domain.
TEST(Curvilinear, RepairsAroundACurvedEdgeBetweenTwoSubdomains) {
  Domain domain;
  const VertexId a = domain.add_vertex({0.0, 0.0});
  const VertexId b = domain.add_vertex({1.0, 0.0});
  const VertexId c = domain.add_vertex({2.0, 0.0});
  const VertexId d = domain.add_vertex({2.0, 1.0});
  const VertexId e = domain.add_vertex({1.0, 1.0});
  const VertexId f = domain.add_vertex({0.0, 1.0});
  domain.add_edge(a, b);
  domain.add_edge(b, c);
  domain.add_edge(c, d);
  domain.add_edge(d, e);
  domain.add_edge(e, f);
  domain.add_edge(f, a);
  domain.add_edge(b, e, CircularArcShape{-0.8}, FilledSide::kBoth);
  const MeshResult result = generate(domain, coarse_order2());
  expect_positive_jacobians(result.mesh);
  const CurvilinearStats& stats = result.curvilinear;
  EXPECT_EQ(stats.curved_midside_nodes, 1u);
  EXPECT_EQ(stats.moved_midside_nodes, 1u);
  EXPECT_GE(stats.repaired_triangles, 1u);
  EXPECT_GT(stats.smallest_blend, 0.0);
  std::size_t sharing = 0;
  for (const MeshSegment& s : result.mesh.segments) {
    if (s.edge != 6) continue;
    for (const auto& m : result.mesh.midside_nodes) {
      sharing += std::count(m.begin(), m.end(), s.midside);
    }
  }
  EXPECT_EQ(sharing, 2u);
}

TEST(Curvilinear, ShallowCurvesNeedNoRepair) {
  const MeshResult result = generate(dented_rectangle(-0.1), coarse_order2());
  expect_positive_jacobians(result.mesh);
  EXPECT_EQ(result.curvilinear.moved_midside_nodes, 0u);
  EXPECT_EQ(result.curvilinear.smallest_blend, 1.0);
}

TEST(Curvilinear, RefusesBadInput) {
  MeshOptions options;
  options.order = 3;
  EXPECT_THROW((void)generate(annulus(2, 1), options), Error);
  MeshResult result = generate(annulus(2, 1), order2());
  const Domain domain = annulus(2, 1);
  EXPECT_THROW((void)make_quadratic(result.mesh, domain), Error);
  Mesh reversed;
  reversed.points = {{0, 0}, {1, 0}, {0, 1}};
  reversed.triangles = {{0, 2, 1}};
  EXPECT_THROW((void)make_quadratic(reversed, domain), Error);
  Mesh off_domain;
  off_domain.points = {{0, 0}, {1, 0}, {0, 1}};
  off_domain.triangles = {{0, 1, 2}};
  off_domain.segments = {{0, 1, 1, 17, 0.0, 1.0}};
  EXPECT_THROW((void)make_quadratic(off_domain, domain), Error);
}

TEST(Curvilinear, WorksWithoutNeighboursAndAttributes) {
  Mesh mesh;
  mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.attribute_count = 1;
  mesh.point_attributes = {0, 2, 4, 6};
  mesh.segments = {{0, 1, 7}};
  const CurvilinearResult result = make_quadratic(mesh, Domain{});
  EXPECT_EQ(result.stats.midside_nodes, 5u);
  ASSERT_EQ(mesh.points.size(), 9u);
  // The diagonal is shared: triangle 0 numbers it, triangle 1 finds it.
  EXPECT_EQ(mesh.midside_nodes[0][1], mesh.midside_nodes[1][2]);
  EXPECT_EQ(mesh.segments[0].midside, mesh.midside_nodes[0][2]);
  EXPECT_EQ(mesh.points[mesh.midside_nodes[0][1]], (Point{0.5, 0.5}));
  EXPECT_EQ(mesh.point_attributes[mesh.midside_nodes[0][1]], 2.0);
  expect_positive_jacobians(mesh);
}

// --- Writers and readers --------------------------------------------------------------------

void expect_same_quadratic_mesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.midside_nodes, b.midside_nodes);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    EXPECT_EQ(a.segments[s].a, b.segments[s].a);
    EXPECT_EQ(a.segments[s].b, b.segments[s].b);
    EXPECT_EQ(a.segments[s].midside, b.segments[s].midside);
    EXPECT_EQ(a.segments[s].marker, b.segments[s].marker);
  }
}

class CurvilinearFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Domain domain =
        io::read_domain_json(testing::source_dir() / "examples" / "curved_domain.json");
    mesh_ = new Mesh(generate(domain, order2()).mesh);
  }
  static void TearDownTestSuite() { delete mesh_; }
  static const Mesh& mesh() { return *mesh_; }

 private:
  static inline Mesh* mesh_ = nullptr;
};

TEST_F(CurvilinearFiles, GmshRoundTripsInEveryVariant) {
  for (const io::GmshVersion version : {io::GmshVersion::k41, io::GmshVersion::k22}) {
    for (const bool binary : {false, true}) {
      SCOPED_TRACE(std::to_string(static_cast<int>(version)) + (binary ? " binary" : " ascii"));
      const std::string bytes = io::format_gmsh(mesh(), {version, binary});
      const Mesh back = io::parse_gmsh(bytes, "m.msh");
      expect_same_quadratic_mesh(back, mesh());
    }
  }
  const std::string text = io::format_gmsh(mesh(), {io::GmshVersion::k22, false});
  // Element 1 of type 9 with its two tags, then the corners and the nodes on edges 01, 12, 20.
  const auto& c = mesh().triangles[0];
  const auto& m = mesh().midside_nodes[0];
  std::string first = "\n1 9 2 ";
  EXPECT_NE(text.find(first), std::string::npos);
  const std::size_t at = text.find(first);
  const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  std::string nodes;
  for (const VertexId v : {c[0], c[1], c[2], m[2], m[0], m[1]}) {
    nodes += ' ';
    nodes += std::to_string(v + 1);
  }
  EXPECT_TRUE(line.ends_with(nodes)) << line << " vs" << nodes;
}

TEST_F(CurvilinearFiles, GmshRefusesMixedOrders) {
  Mesh broken = mesh();
  std::string text = io::format_gmsh(broken, {io::GmshVersion::k22, false});
  const std::size_t at = text.find("\n1 9 2 ");
  ASSERT_NE(at, std::string::npos);
  // Triangle 1 as a 3-node triangle: cut its three mid-side nodes.
  const std::size_t end = text.find('\n', at + 1);
  std::string line = text.substr(at + 1, end - at - 1);
  for (int i = 0; i < 3; ++i) line.erase(line.rfind(' '));
  line.replace(2, 1, "2");
  text.replace(at + 1, end - at - 1, line);
  EXPECT_THROW((void)io::parse_gmsh(text, "mixed.msh"), Error);
}

TEST_F(CurvilinearFiles, TriangleFilesRoundTripWithSixNodes) {
  const auto dir = testing::scratch_dir("curvilinear-triangle");
  io::write_node(dir / "m.node", mesh());
  io::write_ele(dir / "m.ele", mesh());
  io::write_poly(dir / "m.poly", mesh());
  const Mesh back = io::read_triangle_mesh(dir / "m");
  expect_same_quadratic_mesh(back, mesh());
  const io::EleFile ele = io::read_ele(dir / "m.ele", mesh().points.size(), 1);
  EXPECT_EQ(ele.nodes_per_triangle, 6);
  EXPECT_EQ(ele.midpoints, mesh().midside_nodes);
  std::filesystem::remove_all(dir);
}

TEST_F(CurvilinearFiles, VtuHasQuadraticTrianglesInVtkOrder) {
  const std::string text = io::format_vtu(mesh());
  const std::size_t types = text.find("Name=\"types\"");
  ASSERT_NE(types, std::string::npos);
  EXPECT_EQ(text.find(" 5", types), std::string::npos);
  EXPECT_NE(text.find("22 22 22", types), std::string::npos);
  const auto& c = mesh().triangles[0];
  const auto& m = mesh().midside_nodes[0];
  std::string first_cell;
  for (const VertexId v : {c[0], c[1], c[2], m[2], m[0], m[1]}) {
    if (!first_cell.empty()) first_cell += ' ';
    first_cell += std::to_string(v);
  }
  const std::size_t connectivity = text.find("Name=\"connectivity\"");
  EXPECT_NE(text.find(first_cell + "\n", connectivity), std::string::npos) << first_cell;
  EXPECT_NE(
      text.find(std::to_string(6 * mesh().triangles.size()) + "\n", text.find("Name=\"offsets\"")),
      std::string::npos);
}

TEST_F(CurvilinearFiles, WritersRefuseInconsistentMidsideNodes) {
  Mesh broken = mesh();
  broken.midside_nodes.pop_back();
  EXPECT_THROW((void)io::format_gmsh(broken), Error);
  EXPECT_THROW((void)io::format_vtu(broken), Error);
  EXPECT_THROW((void)io::format_ele(broken), Error);
  broken = mesh();
  broken.segments[0].midside = kInvalid;
  EXPECT_THROW((void)io::format_gmsh(broken), Error);
}

}  // namespace
}  // namespace planemesh
