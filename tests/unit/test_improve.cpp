// The improvement stage (paper §6): each method on small meshes built for it, and the whole
// stage on meshes of random interior points in constrained triangulations of domains, checked
// for validity (exact orientation, topology), untouched constraints, boundary and regions, and
// for the improvement itself.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "delaunay/locate.hpp"
#include "delaunay/point_inserter.hpp"
#include "improve/improve_internal.hpp"
#include "planemesh/discretize.hpp"
#include "planemesh/error.hpp"
#include "planemesh/improve.hpp"
#include "planemesh/quality.hpp"
#include "planemesh/refine.hpp"
#include "planemesh/regions.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

struct Scene {
  Domain domain;
  Subdivision faces;
  BoundaryTriangulation boundary;
  VertexId first_interior = 0;  // the vertices before it are the boundary triangulation's
};

// Inserts the points that fall strictly inside the meshed area (not on a constrained edge) as
// interior nodes, as the refinement would.
void insert_interior(Triangulation& mesh, const std::vector<Point>& points) {
  PointInserter inserter(mesh, Retriangulation::kEmptyCircumcircle);
  TriangleId hint = 0;
  while (!mesh.is_live(hint)) ++hint;
  std::uint64_t steps = 0;
  for (const Point& p : points) {
    const Location where = locate_by_walk(mesh, p, hint, steps);
    if (where.kind == LocationKind::kOutside || where.kind == LocationKind::kOnVertex) continue;
    if (where.kind == LocationKind::kOnEdge &&
        mesh.is_constrained(half_edge(where.triangle, where.local))) {
      continue;
    }
    (void)inserter.insert(mesh.add_vertex(p), where);
    hint = inserter.last_triangle();
  }
}

Scene make_scene(Domain domain, const std::vector<Point>& interior,
                 const DiscretizeOptions& discretize_options = {}) {
  Scene s;
  s.domain = std::move(domain);
  s.faces = compute_subdivision(s.domain);
  const Discretization nodes = discretize(s.domain, s.faces, discretize_options);
  s.boundary = triangulate_boundary(s.domain, nodes);
  (void)remove_obsolete_triangles(s.boundary, s.faces);
  s.first_interior = static_cast<VertexId>(s.boundary.mesh.vertex_count());
  insert_interior(s.boundary.mesh, interior);
  return s;
}

Domain unit_square() {
  Domain d;
  for (const Point& p : {Point{0, 0}, Point{1, 0}, Point{1, 1}, Point{0, 1}}) d.add_vertex(p);
  for (VertexId v = 0; v < 4; ++v) d.add_edge(v, (v + 1) % 4);
  return d;
}

// A 2 x 1 rectangle split into two sub-domains by a circular arc from (1, 0) to (1, 1), with a
// circular hole in the right one and an isolated (fixed) vertex in the left one. `graded`:
// heavier weights at the arc's ends, so that the boundary nodes crowd toward them.
Domain two_regions_with_hole(bool graded = false) {
  Domain d;
  for (const Point& p : {Point{0, 0}, Point{1, 0}, Point{2, 0}, Point{2, 1}, Point{1, 1},
                         Point{0, 1}, Point{1.7, 0.5}, Point{1.3, 0.5}, Point{0.5, 0.5}}) {
    d.add_vertex(p);
  }
  if (graded) d.vertices[1].weight = d.vertices[4].weight = 3.0;
  for (VertexId v = 0; v < 6; ++v) d.add_edge(v, (v + 1) % 6);
  d.add_edge(1, 4, CircularArcShape{0.3}, FilledSide::kBoth);
  d.add_edge(6, 7, CircularArcShape{-1.0});
  d.add_edge(7, 6, CircularArcShape{-1.0});
  return d;
}

Scene random_square(std::size_t points, std::uint64_t seed) {
  return make_scene(unit_square(), testing::random_points(points, seed));
}

Scene random_two_regions(std::size_t points, std::uint64_t seed, bool graded = false) {
  std::vector<Point> interior = testing::random_points(points, seed);
  for (Point& p : interior) p.x *= 2.0;
  return make_scene(two_regions_with_hole(graded), interior);
}

// A closed fan: the polygon `ring` (counter-clockwise, constrained, fixed) around one interior
// node at `centre`, as a hand-made BoundaryTriangulation whose segments are the polygon's edges.
BoundaryTriangulation fan(const std::vector<Point>& ring, Point centre) {
  BoundaryTriangulation b;
  Triangulation& mesh = b.mesh;
  const auto n = static_cast<VertexId>(ring.size());
  for (const Point& p : ring) mesh.add_vertex(p, 1.0, kVertexFixed | kVertexBoundary);
  const VertexId c = mesh.add_vertex(centre);
  std::vector<TriangleId> t(n);
  for (VertexId i = 0; i < n; ++i) t[i] = mesh.add_triangle(c, i, (i + 1) % n);
  for (VertexId i = 0; i < n; ++i) {
    // (c, i, i + 1): edge 1 runs from i + 1 to c, edge 2 from c to i.
    mesh.link(half_edge(t[i], 1), half_edge(t[(i + 1) % n], 2));
    mesh.set_constrained(half_edge(t[i], 0), true);
    b.segments.push_back({i, (i + 1) % n, i, 0.0, 1.0});
  }
  return b;
}

double regular_angle(std::size_t i, std::size_t n) {
  return 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
}

std::vector<Point> regular_polygon(std::size_t n) {
  std::vector<Point> ring;
  for (std::size_t i = 0; i < n; ++i) {
    ring.push_back({std::cos(regular_angle(i, n)), std::sin(regular_angle(i, n))});
  }
  return ring;
}

ImproveOptions cleanup_only() {
  ImproveOptions o;
  o.passes = 1;
  o.smooth = false;
  o.swap = false;
  return o;
}

double area(const Triangulation& mesh, TriangleId t) {
  const auto v = mesh.vertices(t);
  return signed_area(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]));
}

std::map<int, double> area_by_region(const Triangulation& mesh) {
  std::map<int, double> result;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (mesh.is_live(t)) result[mesh.region(t)] += area(mesh, t);
  }
  return result;
}

std::size_t triangles_around(const Triangulation& mesh, VertexId v) {
  std::size_t count = 0;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (mesh.is_live(t) && mesh.index_of(t, v) >= 0) ++count;
  }
  return count;
}

double smallest_angle(const Triangulation& mesh) {
  double worst = 180.0;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    const auto v = mesh.vertices(t);
    worst =
        std::min(worst, min_angle_degrees(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])));
  }
  return worst;
}

// The half-edge from a to b, or kInvalid, by a scan of all triangles: find_half_edge misses an
// edge that lies clockwise of vertex_triangle(a) when a is on the border of the mesh and
// vertex_triangle(a) is its last triangle counter-clockwise.
HalfEdge edge_between(const Triangulation& mesh, VertexId a, VertexId b) {
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      if (mesh.origin(h) == a && mesh.destination(h) == b) return h;
    }
  }
  return kInvalid;
}

// Interior vertices by degree, counted from scratch, binned as PassReport::degree_histogram.
std::array<std::size_t, 12> interior_degrees(const Triangulation& mesh) {
  std::vector<std::set<VertexId>> neighbours(mesh.vertex_count());
  std::vector<bool> boundary(mesh.vertex_count(), false);
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      neighbours[mesh.origin(h)].insert(mesh.destination(h));
      neighbours[mesh.destination(h)].insert(mesh.origin(h));
      if (mesh.is_constrained(h) || mesh.twin(h) == kInvalid) {
        boundary[mesh.origin(h)] = boundary[mesh.destination(h)] = true;
      }
    }
  }
  std::array<std::size_t, 12> histogram{};
  for (VertexId v = 0; v < mesh.vertex_count(); ++v) {
    if (!boundary[v] && !neighbours[v].empty())
      ++histogram[std::min<std::size_t>(neighbours[v].size(), 11)];
  }
  return histogram;
}

// Every vertex is in a triangle: the deleted nodes' ids were compacted away.
void expect_no_unused_vertex(const Triangulation& mesh) {
  for (VertexId v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NE(mesh.vertex_triangle(v), kInvalid) << "vertex " << v << " is unused";
  }
}

// The checks every improved mesh must pass.
void expect_sound(const Scene& s, const std::vector<Point>& boundary_positions) {
  const Triangulation& mesh = s.boundary.mesh;
  testing::expect_valid(mesh, DelaunayCheck::kNone);
  std::size_t constrained_half_edges = 0;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t)) continue;
    for (int k = 0; k < 3; ++k) {
      const HalfEdge h = half_edge(t, k);
      if (mesh.is_constrained(h)) ++constrained_half_edges;
      // Regions change only across constrained edges.
      const HalfEdge g = mesh.twin(h);
      if (g != kInvalid && !mesh.is_constrained(h)) {
        EXPECT_EQ(mesh.region(t), mesh.region(triangle_of(g))) << "triangle " << t;
      }
    }
  }
  std::size_t expected_half_edges = 0;
  for (const ConstraintSegment& seg : s.boundary.segments) {
    const HalfEdge h = edge_between(mesh, seg.a, seg.b);
    ASSERT_NE(h, kInvalid) << "segment " << seg.a << "-" << seg.b << " is gone";
    EXPECT_TRUE(mesh.is_constrained(h));
    // The segment's sides keep their sub-domains.
    EXPECT_EQ(mesh.region(triangle_of(h)), static_cast<int>(s.faces.face(seg.edge, Side::kLeft)));
    const HalfEdge g = mesh.twin(h);
    expected_half_edges += g == kInvalid ? 1 : 2;
    if (g != kInvalid) {
      EXPECT_EQ(mesh.region(triangle_of(g)),
                static_cast<int>(s.faces.face(seg.edge, Side::kRight)));
    }
  }
  EXPECT_EQ(constrained_half_edges, expected_half_edges) << "no edge became constrained";
  ASSERT_GE(mesh.vertex_count(), boundary_positions.size());
  for (VertexId v = 0; v < boundary_positions.size(); ++v) {
    EXPECT_EQ(mesh.point(v), boundary_positions[v]) << "boundary vertex " << v << " moved";
  }
  expect_no_unused_vertex(mesh);
}

std::vector<Point> boundary_positions(const Scene& s) {
  const auto points = s.boundary.mesh.points();
  return {points.begin(), points.begin() + s.first_interior};
}

bool same_mesh(const Triangulation& a, const Triangulation& b) {
  if (a.vertex_count() != b.vertex_count() || a.triangle_capacity() != b.triangle_capacity()) {
    return false;
  }
  for (VertexId v = 0; v < a.vertex_count(); ++v) {
    if (!(a.point(v) == b.point(v))) return false;
  }
  for (TriangleId t = 0; t < a.triangle_capacity(); ++t) {
    if (a.vertices(t) != b.vertices(t) || a.region(t) != b.region(t)) return false;
  }
  return true;
}

TEST(Improve, RandomPointsInASquareGetBetterTrianglesAndDegrees) {
  Scene s = random_square(3000, 7);
  const std::vector<Point> fixed = boundary_positions(s);
  const ImproveStats stats = improve_mesh(s.boundary, s.domain, {});
  expect_sound(s, fixed);
  ASSERT_EQ(stats.passes.size(), 3u);
  const PassReport& before = stats.initial;
  const PassReport& after = stats.passes.back();
  EXPECT_GT(after.mean_alpha, before.mean_alpha + 0.2) << before.mean_alpha;
  EXPECT_GT(after.min_alpha, before.min_alpha);
  EXPECT_GT(after.min_angle, before.min_angle);
  EXPECT_LT(after.low_degree, before.low_degree / 20);
  EXPECT_LT(after.high_degree, before.high_degree / 20);
  // The histogram tightens around 6.
  auto share_5_to_7 = [](const PassReport& r) {
    std::size_t all = 0;
    for (const std::size_t n : r.degree_histogram) all += n;
    return static_cast<double>(r.degree_histogram[5] + r.degree_histogram[6] +
                               r.degree_histogram[7]) /
           static_cast<double>(all);
  };
  EXPECT_GT(share_5_to_7(after), 0.99);
  EXPECT_LT(share_5_to_7(before), 0.8);
  // The report describes the mesh it leaves.
  EXPECT_EQ(after.degree_histogram, interior_degrees(s.boundary.mesh));
  EXPECT_EQ(after.triangles, s.boundary.mesh.live_triangle_count());
  EXPECT_EQ(after.vertices, s.boundary.mesh.vertex_count());
  const QualityStats quality = quality_stats(to_mesh(s.boundary.mesh));
  EXPECT_DOUBLE_EQ(quality.min_alpha, after.min_alpha);
  EXPECT_NEAR(quality.mean_alpha, after.mean_alpha, 1e-12);
}

TEST(Improve, EveryPassKeepsTheMeshValid) {
  Scene s = random_square(1500, 3);
  const std::vector<Point> fixed = boundary_positions(s);
  ImproveOptions options;
  options.passes = 1;
  double mean = 0.0;
  for (int pass = 0; pass < 4; ++pass) {
    options.final_smoothing = pass == 3 ? SmoothingMethod::kOptimise : SmoothingMethod::kSmart;
    const ImproveStats stats = improve_mesh(s.boundary, s.domain, options);
    expect_sound(s, fixed);
    EXPECT_GE(stats.passes[0].mean_alpha, mean - 0.005) << "pass " << pass;
    mean = stats.passes[0].mean_alpha;
  }
}

TEST(Improve, SubdomainsCurvesAndHolesAreKept) {
  Scene s = random_two_regions(4000, 11);
  const std::vector<Point> fixed = boundary_positions(s);
  const std::map<int, double> areas = area_by_region(s.boundary.mesh);
  ASSERT_EQ(areas.size(), 2u);
  const ImproveStats stats = improve_mesh(s.boundary, s.domain, {});
  expect_sound(s, fixed);
  const std::map<int, double> after = area_by_region(s.boundary.mesh);
  ASSERT_EQ(after.size(), 2u);
  for (const auto& [region, a] : areas) EXPECT_NEAR(after.at(region), a, 1e-12 * a) << region;
  EXPECT_GT(stats.passes.back().mean_alpha, stats.initial.mean_alpha + 0.2);
}

TEST(Improve, EachMethodAloneKeepsTheMeshValid) {
  for (int method = 0; method < 5; ++method) {
    Scene s = random_two_regions(1500, 5);
    const std::vector<Point> fixed = boundary_positions(s);
    ImproveOptions options;
    options.smooth = method <= 2;
    options.swap = method == 3;
    options.cleanup = method == 4;
    options.smoothing = options.final_smoothing = static_cast<SmoothingMethod>(method % 3);
    const ImproveStats stats = improve_mesh(s.boundary, s.domain, options);
    expect_sound(s, fixed);
    if (options.swap) {
      // The input is constrained Delaunay: every edge already passes the inner-angle test.
      EXPECT_EQ(stats.passes[0].swapped, 0u);
    } else {
      EXPECT_GT(stats.passes.back().mean_alpha, stats.initial.mean_alpha) << "method " << method;
    }
  }
}

TEST(Improve, SmartSmoothingNeverLowersTheWorstTriangle) {
  Scene s = random_square(2000, 9);
  ImproveOptions options;
  options.cleanup = false;
  options.swap = false;
  options.smoothing = options.final_smoothing = SmoothingMethod::kSmart;
  const ImproveStats stats = improve_mesh(s.boundary, s.domain, options);
  double worst = stats.initial.min_alpha;
  for (const PassReport& r : stats.passes) {
    EXPECT_GE(r.min_alpha, worst);
    worst = r.min_alpha;
  }
  EXPECT_EQ(stats.passes.back().removed_nodes + stats.passes.back().inserted_nodes, 0u);
}

TEST(Improve, LaplacianSmoothingRestoresAMoveThatWouldInvertATriangle) {
  // Fig. 22: the average of the neighbours lies in the notch at (0.5, -0.1), outside the polygon
  // the node can see.
  const std::vector<Point> ring{{-1, -1}, {4, -1}, {0.5, -0.1}, {4, 1}, {-1, 1}};
  for (const SmoothingMethod method :
       {SmoothingMethod::kLaplacian, SmoothingMethod::kSmart, SmoothingMethod::kOptimise}) {
    BoundaryTriangulation b = fan(ring, {0, 0});
    ImproveOptions options;
    options.cleanup = false;
    options.swap = false;
    options.passes = 1;
    options.final_smoothing = method;
    (void)improve_mesh(b, Domain{}, options);
    testing::expect_valid(b.mesh, DelaunayCheck::kNone);
    if (method == SmoothingMethod::kLaplacian) {
      EXPECT_EQ(b.mesh.point(5), (Point{0, 0}));
    }
  }
}

TEST(Improve, NodesOfDegreeThreeAreMergedAway) {
  BoundaryTriangulation b = fan({{0, 0}, {1, 0}, {0.4, 1}}, {0.45, 0.3});
  const ImproveStats stats = improve_mesh(b, Domain{}, cleanup_only());
  testing::expect_valid(b.mesh, DelaunayCheck::kNone);
  EXPECT_EQ(stats.passes[0].removed_nodes, 1u);
  EXPECT_EQ(b.mesh.vertex_count(), 3u);
  EXPECT_EQ(b.mesh.live_triangle_count(), 1u);
  for (const ConstraintSegment& seg : b.segments) {
    const HalfEdge h = edge_between(b.mesh, seg.a, seg.b);
    ASSERT_NE(h, kInvalid);
    EXPECT_TRUE(b.mesh.is_constrained(h));
  }
}

TEST(Improve, NodesOfDegreeFourGoAndTheBetterDiagonalStays) {
  // A flat rhombus: its short diagonal 0-2 makes two fair triangles, the long one two needles.
  BoundaryTriangulation rhombus = fan({{0, -0.3}, {2, 0}, {0, 0.3}, {-2, 0}}, {0.1, 0.05});
  (void)improve_mesh(rhombus, Domain{}, cleanup_only());
  testing::expect_valid(rhombus.mesh, DelaunayCheck::kNone);
  ASSERT_EQ(rhombus.mesh.live_triangle_count(), 2u);
  EXPECT_NE(edge_between(rhombus.mesh, 0, 2), kInvalid);

  // A dart whose reflex vertex 2 leaves only the diagonal 0-2.
  BoundaryTriangulation dart = fan({{0, 1}, {-1, -1}, {0, -0.2}, {1, -1}}, {0, 0});
  const ImproveStats stats = improve_mesh(dart, Domain{}, cleanup_only());
  testing::expect_valid(dart.mesh, DelaunayCheck::kNone);
  EXPECT_EQ(stats.passes[0].removed_nodes, 1u);
  EXPECT_NE(edge_between(dart.mesh, 0, 2), kInvalid);
}

TEST(Improve, DenseNodesMoveTowardTheirBusiestNeighbourAndGetNewNeighbours) {
  for (const std::size_t degree : {8u, 9u, 12u}) {
    BoundaryTriangulation b = fan(regular_polygon(degree), {0, 0});
    const auto centre = static_cast<VertexId>(degree);
    const ImproveStats stats = improve_mesh(b, Domain{}, cleanup_only());
    testing::expect_valid(b.mesh, DelaunayCheck::kNone);
    const std::size_t expected = degree == 8 ? 1 : 2;
    EXPECT_EQ(stats.passes[0].inserted_nodes, expected) << degree;
    EXPECT_EQ(b.mesh.vertex_count(), degree + 1 + expected);
    // All neighbours have degree 3; the tie goes to the smallest id, vertex 0 at (1, 0).
    EXPECT_NEAR(b.mesh.point(centre).x, 1.0 / 3.0, 1e-15) << degree;
    EXPECT_EQ(b.mesh.point(centre).y, 0.0);
    EXPECT_LT(triangles_around(b.mesh, centre), degree) << degree;
  }
}

TEST(Improve, DegreeBalancingSwapsOnlyAwayFromTheBoundary) {
  Scene s = random_square(2000, 13);
  const std::vector<Point> fixed = boundary_positions(s);
  ImproveOptions options = cleanup_only();
  options.passes = 2;
  const ImproveStats stats = improve_mesh(s.boundary, s.domain, options);
  expect_sound(s, fixed);
  EXPECT_GT(stats.passes[0].balanced, 0u);
  EXPECT_LT(stats.passes.back().low_degree + stats.passes.back().high_degree,
            (stats.initial.low_degree + stats.initial.high_degree) / 4);
}

TEST(Improve, TheMinimumAngleGuaranteeIsKept) {
  // A jittered grid: every angle is well above zero from the start.
  std::vector<Point> points;
  std::vector<Point> noise = testing::random_points(40 * 40, 17, -0.2, 0.2);
  for (int j = 1; j < 40; ++j) {
    for (int i = 1; i < 40; ++i) {
      const Point& e = noise[static_cast<std::size_t>(40 * j + i)];
      points.push_back({(i + e.x) / 40.0, (j + e.y) / 40.0});
    }
  }
  DiscretizeOptions discretize;
  discretize.size = 1.0 / 40.0;
  Scene s = make_scene(unit_square(), points, discretize);
  const std::vector<Point> fixed = boundary_positions(s);
  const double initial = smallest_angle(s.boundary.mesh);
  ASSERT_GT(initial, 10.0);

  ImproveOptions options;
  options.min_angle_degrees = initial;
  const ImproveStats stats = improve_mesh(s.boundary, s.domain, options);
  expect_sound(s, fixed);
  for (const PassReport& r : stats.passes) EXPECT_GE(r.min_angle, initial);
  EXPECT_GT(stats.passes.back().mean_alpha, stats.initial.mean_alpha);

  // The clean-up alone makes smaller angles unless the guarantee stops it.
  Scene guarded = make_scene(unit_square(), points, discretize);
  ImproveOptions cleanup = cleanup_only();
  cleanup.min_angle_degrees = initial;
  EXPECT_GE(improve_mesh(guarded.boundary, guarded.domain, cleanup).passes[0].min_angle, initial);
  Scene free = make_scene(unit_square(), points, discretize);
  EXPECT_LT(improve_mesh(free.boundary, free.domain, cleanup_only()).passes[0].min_angle, initial);
}

TEST(Improve, TheGuaranteeNeverLetsTheWorstAngleDropOnRandomMeshes) {
  Scene s = random_two_regions(2000, 19);
  const std::vector<Point> fixed = boundary_positions(s);
  ImproveOptions options;
  options.min_angle_degrees = 25.0;
  const ImproveStats stats = improve_mesh(s.boundary, s.domain, options);
  expect_sound(s, fixed);
  double worst = std::min(25.0, stats.initial.min_angle);
  for (const PassReport& r : stats.passes) EXPECT_GE(r.min_angle, worst);
}

double largest_area(const Triangulation& mesh, int region = -1) {
  double largest = 0.0;
  for (TriangleId t = 0; t < mesh.triangle_capacity(); ++t) {
    if (!mesh.is_live(t) || (region >= 0 && mesh.region(t) != region)) continue;
    const auto v = mesh.vertices(t);
    largest = std::max(largest, signed_area(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])));
  }
  return largest;
}

TEST(Improve, TheAreaBoundsOfTheRefinementAreKept) {
  const Domain domain = two_regions_with_hole();
  const Subdivision faces = compute_subdivision(domain);
  constexpr double kBound = 2e-3;
  auto refined = [&] {
    DiscretizeOptions discretize_options;
    discretize_options.size = 0.1;
    BoundaryTriangulation b =
        triangulate_boundary(domain, discretize(domain, faces, discretize_options));
    RefineOptions refine_options;
    refine_options.max_area = kBound;
    refine_options.size_from_boundary = false;
    (void)refine(b, domain, faces, refine_options);
    (void)remove_obsolete_triangles(b, faces);
    return b;
  };
  ImproveOptions options;
  options.min_angle_degrees = 30.0;

  // Without the bound the improvement grows triangles past it (node removals merge triangles,
  // smoothing evens out sizes), so the test below can fail.
  BoundaryTriangulation free = refined();
  ASSERT_LE(largest_area(free.mesh), kBound);
  (void)improve_mesh(free, domain, options);
  EXPECT_GT(largest_area(free.mesh), kBound);

  BoundaryTriangulation global = refined();
  options.max_area = kBound;
  const ImproveStats stats = improve_mesh(global, domain, options);
  testing::expect_valid(global.mesh, DelaunayCheck::kNone);
  EXPECT_LE(largest_area(global.mesh), kBound);
  EXPECT_GT(stats.passes.back().mean_alpha, stats.initial.mean_alpha + 0.03);
  for (const PassReport& r : stats.passes) EXPECT_GE(r.min_angle, 30.0);

  // The same bound given per region label, for one of the two sub-domains only.
  BoundaryTriangulation by_region = refined();
  const int label = by_region.mesh.region(by_region.mesh.vertex_triangle(0));
  options.max_area.reset();
  options.max_area_by_region.assign(faces.faces.size(), std::numeric_limits<double>::infinity());
  options.max_area_by_region[static_cast<std::size_t>(label)] = kBound;
  (void)improve_mesh(by_region, domain, options);
  EXPECT_LE(largest_area(by_region.mesh, label), kBound);
  EXPECT_GT(largest_area(by_region.mesh), kBound);
}

TEST(Improve, TheLastPassLiftsTheWorstTrianglesAtLittleCostToTheMean) {
  Scene laplacian = random_square(3000, 29);
  Scene optimised = random_square(3000, 29);
  ImproveOptions options;
  options.final_smoothing = SmoothingMethod::kLaplacian;
  const PassReport plain =
      improve_mesh(laplacian.boundary, laplacian.domain, options).passes.back();
  options.final_smoothing = SmoothingMethod::kOptimise;
  const PassReport lifted =
      improve_mesh(optimised.boundary, optimised.domain, options).passes.back();
  testing::expect_valid(optimised.boundary.mesh, DelaunayCheck::kNone);
  EXPECT_GT(lifted.min_alpha, plain.min_alpha + 0.02);
  EXPECT_NEAR(lifted.mean_alpha, plain.mean_alpha, 0.005);
}

TEST(Improve, SlidingKeepsBoundaryNodesOnTheirCurves) {
  Scene s = random_two_regions(3000, 23, true);
  const std::vector<Point> before = boundary_positions(s);
  ImproveOptions options;
  options.slide_on_curves = true;
  (void)improve_mesh(s.boundary, s.domain, options);
  testing::expect_valid(s.boundary.mesh, DelaunayCheck::kNone);
  const Triangulation& mesh = s.boundary.mesh;
  std::size_t slid = 0;
  for (VertexId v = 0; v < before.size(); ++v) {
    if (mesh.vertex_flags(v) & kVertexFixed) {
      EXPECT_EQ(mesh.point(v), before[v]) << "fixed vertex " << v << " moved";
    } else if (!(mesh.point(v) == before[v])) {
      ++slid;
    }
  }
  EXPECT_GT(slid, 10u);
  for (const ConstraintSegment& seg : s.boundary.segments) {
    ASSERT_NE(edge_between(mesh, seg.a, seg.b), kInvalid);
    EXPECT_LT(seg.s_a, seg.s_b);
    const Curve curve = s.domain.curve(seg.edge);
    for (const auto& [v, t] : {std::pair{seg.a, seg.s_a}, std::pair{seg.b, seg.s_b}}) {
      const Point on = curve.point(t);
      EXPECT_NEAR(mesh.point(v).x, on.x, 1e-14) << "vertex " << v << " left edge " << seg.edge;
      EXPECT_NEAR(mesh.point(v).y, on.y, 1e-14) << "vertex " << v << " left edge " << seg.edge;
    }
  }
  // Nodes on the hole's border (curved, the mesh on one side only) never slide.
  for (const ConstraintSegment& seg : s.boundary.segments) {
    if (seg.edge >= 7) {
      EXPECT_EQ(mesh.point(seg.a), before[seg.a]);
    }
  }
}

TEST(Improve, TheSameInputGivesTheSameMesh) {
  Scene a = random_two_regions(2000, 29);
  Scene b = random_two_regions(2000, 29);
  ASSERT_TRUE(same_mesh(a.boundary.mesh, b.boundary.mesh));
  ImproveOptions options;
  options.slide_on_curves = true;
  (void)improve_mesh(a.boundary, a.domain, options);
  (void)improve_mesh(b.boundary, b.domain, options);
  EXPECT_TRUE(same_mesh(a.boundary.mesh, b.boundary.mesh));
  ASSERT_EQ(a.boundary.segments.size(), b.boundary.segments.size());
  for (std::size_t i = 0; i < a.boundary.segments.size(); ++i) {
    EXPECT_EQ(a.boundary.segments[i].a, b.boundary.segments[i].a);
    EXPECT_EQ(a.boundary.segments[i].s_a, b.boundary.segments[i].s_a);
  }
}

TEST(Improve, UntilStableStopsWhenThePassesStopPayingOff) {
  Scene s = random_square(2000, 31);
  ImproveOptions options;
  options.until_stable = true;
  const ImproveStats stats = improve_mesh(s.boundary, s.domain, options);
  ASSERT_GE(stats.passes.size(), 2u);
  EXPECT_LT(stats.passes.size(), 20u);
  // The last pass closes with kOptimise after the one whose gain fell below min_gain.
  const std::size_t n = stats.passes.size();
  const double previous = n >= 3 ? stats.passes[n - 3].mean_alpha : stats.initial.mean_alpha;
  EXPECT_LT(stats.passes[n - 2].mean_alpha - previous, options.min_gain);
  for (std::size_t p = 0; p + 2 < n; ++p) {
    const double before = p == 0 ? stats.initial.mean_alpha : stats.passes[p - 1].mean_alpha;
    EXPECT_GE(stats.passes[p].mean_alpha - before, options.min_gain) << "pass " << p;
  }

  Scene capped = random_square(2000, 31);
  options.min_gain = 0.0;
  options.max_passes_until_stable = 4;
  EXPECT_LE(improve_mesh(capped.boundary, capped.domain, options).passes.size(), 4u);
}

// The stage numbers the vertices along a Hilbert curve while it runs (for random points a
// thorough shuffle): every vertex gets its id back, so with swaps alone, which move no node,
// each id still names the same point.
TEST(Improve, EveryVertexGetsItsIdBack) {
  Scene s = random_square(2000, 41);
  const auto points = s.boundary.mesh.points();
  const std::vector<Point> before(points.begin(), points.end());
  ImproveOptions options;
  options.smooth = false;
  options.cleanup = false;
  (void)improve_mesh(s.boundary, s.domain, options);
  ASSERT_EQ(s.boundary.mesh.vertex_count(), before.size());
  for (VertexId v = 0; v < before.size(); ++v) {
    ASSERT_EQ(s.boundary.mesh.point(v), before[v]) << "vertex " << v;
  }
  expect_sound(s, boundary_positions(s));
}

// A stage that fails after the renaming (here: sliding without the domain's curves) leaves the
// mesh as it found it, ids included.
TEST(Improve, AFailureGivesTheVerticesTheirIdsBack) {
  Scene s = random_square(500, 43);
  Scene copy = random_square(500, 43);
  ImproveOptions options;
  options.slide_on_curves = true;
  EXPECT_THROW((void)improve_mesh(s.boundary, Domain{}, options), Error);
  EXPECT_TRUE(same_mesh(s.boundary.mesh, copy.boundary.mesh));
  ASSERT_EQ(s.boundary.segments.size(), copy.boundary.segments.size());
  for (std::size_t i = 0; i < s.boundary.segments.size(); ++i) {
    EXPECT_EQ(s.boundary.segments[i].a, copy.boundary.segments[i].a) << "segment " << i;
    EXPECT_EQ(s.boundary.segments[i].b, copy.boundary.segments[i].b) << "segment " << i;
  }
}

TEST(Improve, TrianglesOnVerticesThatAreGoneAreRefused) {
  BoundaryTriangulation b = fan(regular_polygon(6), {0, 0});
  b.mesh.truncate_vertices(6);  // drops the centre, which every triangle uses
  try {
    (void)improve_mesh(b, Domain{}, {});
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("triangle 0 refers to vertex 6, but the mesh has 6"),
              std::string::npos)
        << e.what();
  }
  BoundaryTriangulation one_sided = fan(regular_polygon(6), {0, 0});
  one_sided.mesh.link(half_edge(0, 1), kInvalid);  // triangle 1 still names triangle 0 its twin
  EXPECT_THROW((void)improve_mesh(one_sided, Domain{}, {}), Error);
}

TEST(Improve, NoPassesLeaveTheMeshAlone) {
  Scene s = random_square(500, 37);
  Scene copy = random_square(500, 37);
  ImproveOptions options;
  options.passes = 0;
  const ImproveStats stats = improve_mesh(s.boundary, s.domain, options);
  EXPECT_TRUE(stats.passes.empty());
  EXPECT_TRUE(same_mesh(s.boundary.mesh, copy.boundary.mesh));
  EXPECT_GT(stats.initial.triangles, 0u);
}

TEST(Improve, OptionsOutOfRangeAreRejected) {
  Scene s = random_square(100, 41);
  auto rejects = [&](ImproveOptions options) {
    try {
      (void)improve_mesh(s.boundary, s.domain, options);
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidInput) << e.what();
    }
  };
  ImproveOptions o;
  o.passes = -1;
  rejects(o);
  o = {};
  o.max_passes_until_stable = 0;
  rejects(o);
  o = {};
  o.min_gain = std::nan("");
  rejects(o);
  o = {};
  o.min_angle_degrees = 60.0;
  rejects(o);
  o = {};
  o.min_angle_degrees = -1.0;
  rejects(o);
  o = {};
  o.optimise_below = 0.0;
  rejects(o);
  o = {};
  o.max_area = 0.0;
  rejects(o);
  o = {};
  o.max_area_by_region = {1.0, -1.0};
  rejects(o);
  // Sliding needs the curves of the segments' edges.
  BoundaryTriangulation b = fan(regular_polygon(6), {0, 0});
  o = {};
  o.slide_on_curves = true;
  try {
    (void)improve_mesh(b, Domain{}, o);
    ADD_FAILURE() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput) << e.what();
  }
}

// Broken neighbour links can send the walk around a vertex into a circle that misses its start:
// the walk stops at the mesh's triangle count with an error naming the vertex instead of growing
// the ring without end.
TEST(Improve, ARingThatNeverClosesIsAnError) {
  Triangulation mesh;
  const VertexId v = mesh.add_vertex({0, 0});
  const VertexId a = mesh.add_vertex({1, 0});
  const VertexId b = mesh.add_vertex({0, 1});
  const VertexId c = mesh.add_vertex({-1, 0});
  const VertexId d = mesh.add_vertex({0, -1});
  const TriangleId t0 = mesh.add_triangle(v, a, b);
  const TriangleId t1 = mesh.add_triangle(v, b, c);
  const TriangleId t2 = mesh.add_triangle(v, c, d);
  // The walk leaves each triangle across its edge 1: t0 -> t1 -> t2 -> t1 -> ...
  mesh.link(half_edge(t0, 1), half_edge(t1, 0));
  mesh.link(half_edge(t1, 1), half_edge(t2, 0));
  mesh.link(half_edge(t2, 1), half_edge(t1, 2));
  mesh.set_vertex_triangle(v, t0);
  improve::Ring ring;
  try {
    improve::collect_ring(mesh, v, ring);
    FAIL() << "a ring of " << ring.size() << " vertices was collected";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInternal);
    EXPECT_NE(std::string(e.what()).find("vertex 0 at (0"), std::string::npos) << e.what();
  }
  EXPECT_LE(ring.triangles.size(), mesh.live_triangle_count());
}

}  // namespace
}  // namespace planemesh
