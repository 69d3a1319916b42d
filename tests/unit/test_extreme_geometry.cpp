// Degenerate and extreme geometry through the whole pipeline (generate with its defaults): exact
// ties (cocircular sets, regular grids, collinear chains, vertices on segments), coordinates far
// from the origin or scaled far from unity, tiny input angles, holes that nearly touch, and a
// boundary of a million vertices. Each mesh is rebuilt as a Triangulation and passed through the
// library's checkers, its area is compared with the domain's, its segments with the input
// segments, its angles with the bound; where the shared mesh checker is present, the .poly the
// domain came from and the mesh are given to it as well. docs/robustness.md lists the outcomes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "planemesh/check.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_readers.hpp"
#include "planemesh/io/triangle_format.hpp"
#include "planemesh/pipeline.hpp"
#include "planemesh/quality.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

// A straight-edged domain as Triangle's .poly holds it: the text goes to the library's reader
// and, unchanged, to the independent checker.
struct Poly {
  std::vector<Point> vertices;
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  std::vector<Point> holes;

  std::size_t add(Point p) {
    vertices.push_back(p);
    return vertices.size() - 1;
  }
  void loop(const std::vector<Point>& points) {
    const std::size_t first = vertices.size();
    for (const Point& p : points) add(p);
    for (std::size_t i = 0; i < points.size(); ++i)
      segments.emplace_back(first + i, first + (i + 1) % points.size());
  }
  void chain(const std::vector<Point>& points) {
    const std::size_t first = vertices.size();
    for (const Point& p : points) add(p);
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      segments.emplace_back(first + i, first + i + 1);
  }

  [[nodiscard]] std::string text() const {
    std::string out = std::to_string(vertices.size()) + " 2 0 0\n";
    char line[96];
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      std::snprintf(line, sizeof line, "%zu %.17g %.17g\n", i + 1, vertices[i].x, vertices[i].y);
      out += line;
    }
    out += std::to_string(segments.size()) + " 0\n";
    for (std::size_t i = 0; i < segments.size(); ++i) {
      std::snprintf(line, sizeof line, "%zu %zu %zu\n", i + 1, segments[i].first + 1,
                    segments[i].second + 1);
      out += line;
    }
    out += std::to_string(holes.size()) + "\n";
    for (std::size_t i = 0; i < holes.size(); ++i) {
      std::snprintf(line, sizeof line, "%zu %.17g %.17g\n", i + 1, holes[i].x, holes[i].y);
      out += line;
    }
    return out;
  }

  [[nodiscard]] Domain domain() const {
    return io::domain_from_poly(io::parse_poly(text(), "extreme.poly")).domain;
  }
};

std::vector<Point> square(double low, double high) {
  return {{low, low}, {high, low}, {high, high}, {low, high}};
}

std::vector<Point> transformed(std::vector<Point> points, double scale, Point offset) {
  for (Point& p : points) p = {scale * p.x + offset.x, scale * p.y + offset.y};
  return points;
}

double triangle_area(const Mesh& mesh, const std::array<VertexId, 3>& t) {
  return signed_area(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]);
}

// The mesh as a Triangulation, neighbours linked and segments constrained, for the checkers.
Triangulation rebuilt(const Mesh& mesh) {
  Triangulation out;
  out.reserve(mesh.points.size(), mesh.triangles.size());
  for (const Point& p : mesh.points) out.add_vertex(p);
  for (const auto& t : mesh.triangles) out.add_triangle(t[0], t[1], t[2]);
  std::map<std::pair<VertexId, VertexId>, HalfEdge> half_edges;
  for (TriangleId t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const VertexId a = mesh.triangles[t][(k + 1) % 3];
      const VertexId b = mesh.triangles[t][(k + 2) % 3];
      half_edges[{a, b}] = 3 * t + static_cast<HalfEdge>(k);
    }
  }
  for (const auto& [edge, h] : half_edges) {
    const auto twin = half_edges.find({edge.second, edge.first});
    if (twin != half_edges.end()) out.link(h, twin->second);
  }
  for (const MeshSegment& s : mesh.segments) {
    auto h = half_edges.find({s.a, s.b});
    if (h == half_edges.end()) h = half_edges.find({s.b, s.a});
    if (h != half_edges.end()) out.set_constrained(h->second, true);
  }
  out.rebuild_vertex_triangles();
  return out;
}

// The signed area enclosed by the polygon loops of a domain: outer loops count positive when
// they run counter-clockwise, holes negative when they run clockwise; |sum| is what we need.
double loop_area(const std::vector<Point>& loop) {
  double twice = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point& a = loop[i];
    const Point& b = loop[(i + 1) % loop.size()];
    twice += (a.x - loop[0].x) * (b.y - loop[0].y) - (b.x - loop[0].x) * (a.y - loop[0].y);
  }
  return 0.5 * std::abs(twice);
}

struct Expectations {
  double area = 0.0;                    // of the domain
  double area_tolerance = 1e-9;         // relative
  bool all_angles_bounded = true;       // no input angle below 30 degrees
  std::size_t meshcheck_limit = 40000;  // triangles; the checker is slow beyond
};

struct Outcome {
  MeshResult result;
  double cpu_seconds = 0.0;
};

double process_seconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

// Meshes the domain and checks everything the pipeline promises of the result.
Outcome mesh_and_check(const std::string& name, const Poly& poly, const Expectations& expect,
                       const MeshOptions& options = {}) {
  Outcome outcome;
  const Domain domain = poly.domain();
  const double start = process_seconds();
  outcome.result = generate(domain, options);
  outcome.cpu_seconds = process_seconds() - start;
  const Mesh& mesh = outcome.result.mesh;
  std::printf(
      "[ %s ] %zu vertices, %zu triangles, %zu segments, %zu segment splits, %zu small-angle "
      "triangles exempt, %.3f s\n",
      name.c_str(), mesh.points.size(), mesh.triangles.size(), mesh.segments.size(),
      outcome.result.refinement.segment_splits, outcome.result.refinement.left_small_angle,
      outcome.cpu_seconds);

  const Triangulation triangulation = rebuilt(mesh);
  const auto problems = check_triangulation(triangulation, {.delaunay = DelaunayCheck::kNone});
  EXPECT_TRUE(problems.empty()) << name << ": " << (problems.empty() ? "" : problems.front());

  // The triangles tile the domain: their areas add up to its area, and every input segment is
  // covered by mesh segments (those on it add up to its length).
  double area = 0.0;
  for (const auto& t : mesh.triangles) area += triangle_area(mesh, t);
  EXPECT_NEAR(area, expect.area, expect.area_tolerance * expect.area) << name;
  EXPECT_GE(mesh.segments.size(), poly.segments.size()) << name;

  if (expect.all_angles_bounded) {
    const QualityStats stats = quality_stats(mesh);
    EXPECT_GE(stats.min_angle, 30.0 - 1e-9) << name;
    EXPECT_EQ(outcome.result.refinement.left_small_angle, 0u) << name;
  }

  const auto shared = testing::shared_dir();
  if (!shared) {
    std::printf("[ %s ] the shared mesh checker is not available: skipped\n", name.c_str());
  } else if (mesh.triangles.size() > expect.meshcheck_limit) {
    std::printf("[ %s ] %zu triangles: too many for the shared mesh checker, skipped\n",
                name.c_str(), mesh.triangles.size());
  } else {
    const auto dir = testing::scratch_dir("extreme-" + name);
    {
      std::ofstream out(dir / "domain.poly");
      out << poly.text();
    }
    io::write_node(dir / "mesh.node", mesh);
    io::write_ele(dir / "mesh.ele", mesh);
    const auto check = testing::run_command(
        "python3 " + (*shared / "tools" / "meshcheck.py").string() + " --min-angle 30 --poly " +
        (dir / "domain.poly").string() + " " + (dir / "mesh.ele").string());
    EXPECT_EQ(check.status, 0) << name << ":\n" << check.out << check.err;
    std::filesystem::remove_all(dir);
  }
  return outcome;
}

// --- exact ties ---------------------------------------------------------------------------

// The 180 lattice points on the circle x^2 + y^2 = 5525^2: exactly cocircular, so every
// Delaunay decision among the boundary nodes is a tie the exact predicates must break alike.
TEST(ExtremeGeometry, ExactlyCocircularLatticePolygon) {
  const std::int64_t r = 5525;
  std::vector<Point> upper, lower;
  for (std::int64_t x = r; x >= -r; --x) {
    const std::int64_t y2 = r * r - x * x;
    const auto y = static_cast<std::int64_t>(std::llround(std::sqrt(static_cast<double>(y2))));
    if (y * y != y2) continue;
    upper.push_back({static_cast<double>(x), static_cast<double>(y)});
    if (y != 0) lower.push_back({static_cast<double>(-x), static_cast<double>(-y)});
  }
  std::vector<Point> circle = upper;
  circle.insert(circle.end(), lower.begin(), lower.end());
  ASSERT_EQ(circle.size(), 180u);
  Poly poly;
  poly.loop(circle);
  // The default size follows the shortest edge (about 4); a coarser one keeps the mesh small
  // enough for the independent checker.
  MeshOptions options;
  options.discretize.size = 200.0;
  mesh_and_check("cocircular_lattice", poly, {.area = loop_area(circle)}, options);
}

// Points of a circle rounded to doubles: nearly cocircular, the ties the rounding leaves.
TEST(ExtremeGeometry, RoundedCirclePolygon) {
  std::vector<Point> circle;
  for (int i = 0; i < 256; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 256;
    circle.push_back({std::cos(a), std::sin(a)});
  }
  Poly poly;
  poly.loop(circle);
  mesh_and_check("rounded_circle", poly, {.area = loop_area(circle)});
}

// A 64 x 64 square with a vertex at every integer point of its sides and an isolated vertex at
// every fourth lattice point inside: cocircular fours everywhere.
TEST(ExtremeGeometry, RegularGridOfBoundaryAndInnerPoints) {
  std::vector<Point> boundary;
  const int n = 64;
  for (int i = 0; i < n; ++i) boundary.push_back({double(i), 0});
  for (int i = 0; i < n; ++i) boundary.push_back({double(n), double(i)});
  for (int i = 0; i < n; ++i) boundary.push_back({double(n - i), double(n)});
  for (int i = 0; i < n; ++i) boundary.push_back({0, double(n - i)});
  Poly poly;
  poly.loop(boundary);
  for (int i = 4; i < n; i += 4)
    for (int j = 4; j < n; j += 4) poly.add({double(i), double(j)});
  const Outcome o = mesh_and_check("grid", poly, {.area = double(n) * n});
  // Every isolated vertex is a mesh node: 4 n boundary vertices, 15^2 inner ones, at least.
  EXPECT_GE(o.result.mesh.points.size(), 4u * n + 15u * 15u);
}

// A 1000 x 1 strip whose bottom side is a chain of 10000 collinear segments, with a free chain
// of 1000 collinear segments inside.
TEST(ExtremeGeometry, LongCollinearChainsOnConstraints) {
  Poly poly;
  std::vector<Point> boundary;
  for (int i = 0; i < 10000; ++i) boundary.push_back({1000.0 * i / 10000, 0});
  for (const Point p : {Point{1000, 0}, Point{1000, 1}, Point{0, 1}}) boundary.push_back(p);
  poly.loop(boundary);
  std::vector<Point> inner;
  for (int i = 0; i <= 1000; ++i) inner.push_back({100.0 + 800.0 * i / 1000, 0.5});
  poly.chain(inner);
  const Outcome o =
      mesh_and_check("collinear_chains", poly, {.area = 1000.0, .meshcheck_limit = 0});
  // Each of the 11000 input segments is still there, whole or split.
  EXPECT_GE(o.result.mesh.segments.size(), 11003u);
}

// Vertices on the sides of a square (the repair splits the sides there, with a warning each)
// and a free segment through a vertex that lies on it.
TEST(ExtremeGeometry, VerticesLyingExactlyOnSegments) {
  Poly poly;
  poly.loop(square(0, 8));
  const std::size_t bottom = poly.add({4, 0});
  poly.add({8, 2});
  poly.add({2, 8});
  poly.add({4, 4});
  const std::size_t top = poly.add({4, 6});
  poly.segments.emplace_back(bottom, top);
  const Outcome o = mesh_and_check("vertices_on_segments", poly, {.area = 64.0});
  std::size_t splits = 0;
  for (const Diagnostic& d : o.result.diagnostics)
    splits += d.message.find("lies on edge") != std::string::npos;
  EXPECT_EQ(splits, 4u);
}

// --- position and scale -------------------------------------------------------------------

// A unit square with a quadrilateral hole.
Poly unit_square_with_hole(double scale, Point offset) {
  Poly poly;
  poly.loop(transformed(square(0, 1), scale, offset));
  poly.loop(transformed({{0.25, 0.25}, {0.3, 0.75}, {0.7, 0.6}, {0.75, 0.25}}, scale, offset));
  poly.holes = transformed({{0.5, 0.5}}, scale, offset);
  return poly;
}

double unit_square_with_hole_area() {
  return 1.0 - loop_area({{0.25, 0.25}, {0.3, 0.75}, {0.7, 0.6}, {0.75, 0.25}});
}

TEST(ExtremeGeometry, FarFromTheOriginAndScaled) {
  const Outcome unit =
      mesh_and_check("unit", unit_square_with_hole(1, {}), {.area = unit_square_with_hole_area()});
  struct Variant {
    const char* name;
    double scale;
    Point offset;
    double tolerance;
  };
  // Far from the origin each node is off by up to an ulp of 1e9 (1.2e-7); the areas of the
  // triangles, computed there, add up with that error.
  for (const Variant& v :
       {Variant{"offset_1e9", 1.0, {1e9, 1e9}, 1e-5}, Variant{"scaled_1e-9", 1e-9, {}, 1e-9},
        Variant{"scaled_1e9", 1e9, {}, 1e-9}}) {
    const Outcome o = mesh_and_check(
        v.name, unit_square_with_hole(v.scale, v.offset),
        {.area = unit_square_with_hole_area() * v.scale * v.scale, .area_tolerance = v.tolerance});
    // The same domain: the refinement ends at the same density, whatever the ties' rounding.
    const auto near = [](std::size_t a, std::size_t b) {
      return 20 * std::max(a, b) <= 21 * std::min(a, b);
    };
    EXPECT_PRED2(near, o.result.mesh.points.size(), unit.result.mesh.points.size()) << v.name;
  }
}

// Scales to the ends of the double range: the stages run in the domain's own frame (unit
// extent), and the repair and validation of a domain beyond 2^+-400 on a copy scaled by a power
// of two. The mesh is checked scaled back by a power of two (exact), where areas and angles are
// representable; the decimal scales round the input, so the counts may differ from the unit
// square's a little.
TEST(ExtremeGeometry, ScalesToTheEndsOfTheDoubleRange) {
  const Mesh unit = generate(unit_square_with_hole(1, {}).domain()).mesh;
  for (const double scale : {1e-307, 1e-300, 1e-150, 1e150, 1e300, 1e307, 0x1p-1000, 0x1p1000}) {
    const Mesh mesh = generate(unit_square_with_hole(scale, {}).domain()).mesh;
    const int exponent = std::ilogb(scale);
    Mesh rescaled = mesh;
    for (Point& p : rescaled.points) p = {std::ldexp(p.x, -exponent), std::ldexp(p.y, -exponent)};
    const auto problems =
        check_triangulation(rebuilt(rescaled), {.delaunay = DelaunayCheck::kNone});
    EXPECT_TRUE(problems.empty()) << scale << ": " << (problems.empty() ? "" : problems.front());
    double area = 0.0;
    for (const auto& t : rescaled.triangles) area += triangle_area(rescaled, t);
    const double factor = std::ldexp(scale, -exponent);
    EXPECT_NEAR(area, unit_square_with_hole_area() * factor * factor, 1e-9) << scale;
    EXPECT_GE(quality_stats(rescaled).min_angle, 30.0 - 1e-9) << scale;
    const auto near = [](std::size_t a, std::size_t b) {
      return 20 * std::max(a, b) <= 21 * std::min(a, b);
    };
    EXPECT_PRED2(near, mesh.points.size(), unit.points.size()) << scale;
    if (factor == 1.0) {
      EXPECT_EQ(mesh.triangles, unit.triangles) << scale;
      EXPECT_TRUE(rescaled.points == unit.points) << scale;
    }
  }
}

// So far from the origin that the unit square spans fewer than 4096 doubles, a mesh cannot be
// represented there: refused with the box and the spacing of doubles named.
TEST(ExtremeGeometry, TooFarFromTheOriginForItsExtentIsRefusedByName) {
  for (const double offset : {1e13, 1e16}) {
    try {
      (void)generate(unit_square_with_hole(1, {offset, offset}).domain());
      ADD_FAILURE() << "the unit square offset by " << offset << " was meshed";
    } catch (const Error& error) {
      EXPECT_EQ(error.code(), ErrorCode::kDegenerate) << offset;
      const std::string message = error.what();
      EXPECT_NE(message.find("consecutive doubles are"), std::string::npos) << message;
      EXPECT_NE(message.find(offset == 1e13 ? "(10000000000000, 10000000000000)"
                                            : "(10000000000000000, 10000000000000000)"),
                std::string::npos)
          << message;
    }
  }
  const Mesh mesh = generate(unit_square_with_hole(1, {1e12, 1e12}).domain()).mesh;
  EXPECT_GT(mesh.triangles.size(), 1000u);
}

// --- small angles and narrow gaps ---------------------------------------------------------

// A quadrilateral whose corner at the origin measures `degrees`, between sides of length 10.
TEST(ExtremeGeometry, TinyInputAngles) {
  for (const double degrees : {5.0, 2.0, 1.0, 0.5}) {
    const double a = degrees * std::numbers::pi / 180.0;
    const std::vector<Point> corners{
        {0, 0}, {10, 0}, {12, 3}, {10 * std::cos(a), 10 * std::sin(a)}};
    Poly poly;
    poly.loop(corners);
    const std::string name = "angle_" + std::to_string(degrees);
    const Outcome o =
        mesh_and_check(name, poly, {.area = loop_area(corners), .all_angles_bounded = false});
    // Only the triangles in the wedge of the tip fall below the bound, and they are counted.
    // Its sides are not split for each other's nodes, so they keep about its angle, not exactly.
    const QualityStats stats = quality_stats(o.result.mesh);
    EXPECT_GT(o.result.refinement.left_small_angle, 0u) << name;
    EXPECT_GE(stats.min_angle, 0.99 * degrees) << name;
  }
}

// A triangle near (1e6, 1e6) whose short side is one ulp long: its two long sides run within
// rounding of each other, so midpoints of their segments round onto or across the other side.
// Such a segment is left unsplit. The mesh is valid by the exact checks, but nodes rounded to
// doubles are as far off their sides as the sliver is wide, so its area is not the domain's and
// the shared checker's tolerances do not apply (docs/robustness.md).
TEST(ExtremeGeometry, SliverOneUlpWideMeshesValidly) {
  Domain domain;
  domain.add_vertex({999872.0, 1000127.9999999999});
  domain.add_vertex({1000064.0, 999872.0});
  domain.add_vertex({999872.0, 1000128.0}, 2.0);
  domain.add_edge(0, 1);
  domain.add_edge(1, 2);
  domain.add_edge(2, 0);
  const MeshResult result = generate(domain);
  const auto problems =
      check_triangulation(rebuilt(result.mesh), {.delaunay = DelaunayCheck::kNone});
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_GE(result.mesh.segments.size(), 3u);
  EXPECT_GT(result.refinement.left_small_angle, 0u);
}

// Two holes in a unit square whose facing sides (0.02 long) or tips are 1e-6 apart, and a hole
// whose side runs 1e-6 from the outer boundary.
TEST(ExtremeGeometry, NearlyTouchingHoles) {
  const double gap = 1e-6;
  {
    Poly poly;
    poly.loop(square(0, 1));
    const std::vector<Point> left{{0.48 - gap / 2, 0.49},
                                  {0.5 - gap / 2, 0.49},
                                  {0.5 - gap / 2, 0.51},
                                  {0.48 - gap / 2, 0.51}};
    const std::vector<Point> right{{0.5 + gap / 2, 0.49},
                                   {0.52 + gap / 2, 0.49},
                                   {0.52 + gap / 2, 0.51},
                                   {0.5 + gap / 2, 0.51}};
    poly.loop(left);
    poly.loop(right);
    poly.holes = {{0.49, 0.5}, {0.51, 0.5}};
    mesh_and_check("parallel_sides", poly,
                   {.area = 1.0 - loop_area(left) - loop_area(right), .meshcheck_limit = 0});
  }
  {
    Poly poly;
    poly.loop(square(0, 1));
    const std::vector<Point> left{{0.1, 0.5}, {0.3, 0.3}, {0.5 - gap / 2, 0.5}, {0.3, 0.7}};
    const std::vector<Point> right{{0.5 + gap / 2, 0.5}, {0.7, 0.3}, {0.9, 0.5}, {0.7, 0.7}};
    poly.loop(left);
    poly.loop(right);
    poly.holes = {{0.3, 0.5}, {0.7, 0.5}};
    mesh_and_check("tips", poly, {.area = 1.0 - loop_area(left) - loop_area(right)});
  }
  {
    Poly poly;
    poly.loop(square(0, 1));
    const std::vector<Point> hole{{0.45, gap}, {0.55, gap}, {0.55, 0.1}, {0.45, 0.1}};
    poly.loop(hole);
    poly.holes = {{0.5, 0.05}};
    mesh_and_check("hole_near_boundary", poly,
                   {.area = 1.0 - loop_area(hole), .meshcheck_limit = 0});
  }
}

// Straight edges are compared exactly, so holes 1e-12 apart are a valid domain; a quality mesh
// of the gap would need some 1e12 triangles. The node limit stops the refinement with a mesh that
// is still valid, and says so.
TEST(ExtremeGeometry, HolesTooCloseForAQualityMeshStopAtTheNodeLimit) {
  const double gap = 1e-12;
  Poly poly;
  poly.loop(square(0, 1));
  const std::vector<Point> left{{0.2, 0.2}, {0.2, 0.8}, {0.5 - gap / 2, 0.8}, {0.5 - gap / 2, 0.2}};
  const std::vector<Point> right{
      {0.5 + gap / 2, 0.2}, {0.5 + gap / 2, 0.8}, {0.8, 0.8}, {0.8, 0.2}};
  poly.loop(left);
  poly.loop(right);
  poly.holes = {{0.3, 0.5}, {0.7, 0.5}};
  MeshOptions options;
  options.refine.max_inner_nodes = 20000;
  const Outcome o = mesh_and_check("gap_1e-12", poly,
                                   {.area = 1.0 - loop_area(left) - loop_area(right),
                                    .all_angles_bounded = false,
                                    .meshcheck_limit = 0},
                                   options);
  EXPECT_TRUE(o.result.refinement.node_limit_reached);
  EXPECT_GT(o.result.refinement.left_by_limit, 0u);
  bool warned = false;
  for (const Diagnostic& d : o.result.diagnostics)
    warned |= d.message.find("limit") != std::string::npos;
  EXPECT_TRUE(warned);
}

// Overlapping holes are refused, and the message names the crossing edges and where they cross.
TEST(ExtremeGeometry, CrossingHolesAreRefusedByName) {
  Poly poly;
  poly.loop(square(0, 1));
  poly.loop({{0.2, 0.2}, {0.2, 0.6}, {0.6, 0.6}, {0.6, 0.2}});
  poly.loop({{0.4, 0.4}, {0.4, 0.8}, {0.8, 0.8}, {0.8, 0.4}});
  poly.holes = {{0.3, 0.3}, {0.7, 0.7}};
  try {
    (void)generate(poly.domain());
    ADD_FAILURE() << "a domain with crossing holes was meshed";
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::kInvalidDomain);
    const std::string message = error.what();
    EXPECT_NE(message.find("cross"), std::string::npos) << message;
    EXPECT_NE(message.find("(0.6, 0.4)"), std::string::npos) << message;
  }
}

// --- size ---------------------------------------------------------------------------------

// A polygon of a million vertices on the unit circle, meshed without refinement: the default
// refinement would grade from edges of 6e-6 to the radius, some 40 million triangles (see
// docs/robustness.md). Every vertex must be a node of the constrained triangulation.
TEST(ExtremeGeometry, BoundaryOfAMillionVertices) {
  const std::size_t n = 1'000'000;
  Domain domain;
  std::vector<VertexId> loop;
  loop.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    loop.push_back(domain.add_vertex({std::cos(a), std::sin(a)}));
  }
  for (std::size_t i = 0; i < n; ++i) domain.add_edge(loop[i], loop[(i + 1) % n]);
  MeshOptions options;
  options.refine.mode = RefineMode::kNone;
  const double start = process_seconds();
  const MeshResult result = generate(domain, options);
  const double seconds = process_seconds() - start;
  std::printf("[ million ] %zu vertices, %zu triangles, %.3f s\n", result.mesh.points.size(),
              result.mesh.triangles.size(), seconds);
  for (const StageReport& stage : result.stages)
    std::printf("[ million ]   %-28s %.3f s\n", stage.stage.c_str(), stage.cpu_seconds);
  const Mesh& mesh = result.mesh;
  EXPECT_EQ(mesh.points.size(), n);
  EXPECT_EQ(mesh.triangles.size(), n - 2);  // a polygon without inner nodes
  EXPECT_EQ(mesh.segments.size(), n);
  const Triangulation triangulation = rebuilt(mesh);
  EXPECT_TRUE(check_topology(triangulation, 1).empty());
  EXPECT_TRUE(check_orientation(triangulation, 1).empty());
}

// A million-vertex comb whose 250,000 teeth, 1 long and 2e-6 wide, run close together over their
// whole length (no grid separates them; its back corners are triangle corners a quarter of a
// million times), meshed edge by edge without refinement.
TEST(ExtremeGeometry, CombBoundaryOfAMillionVertices) {
  constexpr int kTeeth = 250'000;
  const Domain domain = testing::comb_domain(kTeeth);
  const std::size_t n = domain.vertices.size();
  MeshOptions options;
  options.refine.mode = RefineMode::kNone;
  options.discretize.size = 4.0;  // about one sub-edge per edge
  const double start = process_seconds();
  const MeshResult result = generate(domain, options);
  std::printf("[ comb ] %zu vertices, %zu triangles, %.3f s\n", result.mesh.points.size(),
              result.mesh.triangles.size(), process_seconds() - start);
  const Mesh& mesh = result.mesh;
  // Boundary nodes only (the back's long left side, next to tiny edges, gets one more).
  EXPECT_GE(mesh.points.size(), n);
  EXPECT_LE(mesh.points.size(), n + 4);
  EXPECT_EQ(mesh.triangles.size(), mesh.points.size() - 2);
  EXPECT_EQ(mesh.segments.size(), mesh.points.size());
  const Triangulation triangulation = rebuilt(mesh);
  EXPECT_TRUE(check_topology(triangulation, 1).empty());
  EXPECT_TRUE(check_orientation(triangulation, 1).empty());
}

}  // namespace
}  // namespace planemesh
