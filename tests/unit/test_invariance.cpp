// How meshes depend on where a domain lies and on its unit of length: scaled by a power of two,
// generate() must give the scaled mesh bit for bit; translated far from the origin or scaled by
// powers of ten, an equivalent mesh (the same boundary nodes, a valid mesh of the same area,
// angle bound and size). And the command line writes the same bytes on every run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "planemesh/pipeline.hpp"
#include "planemesh/predicates.hpp"
#include "planemesh/quality.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

using testing::read_file;

// p -> scale * p + offset.
struct Similarity {
  std::string name;
  double scale = 1.0;
  Point offset{};

  [[nodiscard]] Point apply(Point p) const {
    return {scale * p.x + offset.x, scale * p.y + offset.y};
  }
  [[nodiscard]] Point invert(Point p) const {
    return {(p.x - offset.x) / scale, (p.y - offset.y) / scale};
  }
};

Domain transformed(const Domain& domain, const Similarity& f) {
  Domain out = domain;
  for (DomainVertex& v : out.vertices) v.position = f.apply(v.position);
  for (DomainEdge& e : out.edges) {
    // A bulge is the tangent of a quarter of the swept angle: a similarity keeps it.
    if (auto* ellipse = std::get_if<EllipticArcShape>(&e.shape)) {
      ellipse->center = f.apply(ellipse->center);
      ellipse->semi_axis_a *= f.scale;
      ellipse->semi_axis_b *= f.scale;
    } else if (auto* spline = std::get_if<BSplineShape>(&e.shape)) {
      for (Point& p : spline->control_points) p = f.apply(p);
    }
  }
  for (Region& r : out.regions) {
    r.seed = f.apply(r.seed);
    if (r.max_area) *r.max_area *= f.scale * f.scale;
  }
  return out;
}

// Adds the points as vertices and the straight edges that close them into a loop, the filled
// side on the left.
void add_loop(Domain& domain, const std::vector<Point>& points) {
  const auto first = static_cast<VertexId>(domain.vertices.size());
  for (const Point& p : points) domain.add_vertex(p);
  for (std::size_t i = 0; i < points.size(); ++i) {
    domain.add_edge(first + static_cast<VertexId>(i),
                    first + static_cast<VertexId>((i + 1) % points.size()), StraightShape{},
                    FilledSide::kLeft);
  }
}

// A 10 x 10 square with a hole of radius 1.5 bounded by two half circles (clockwise).
Domain square_with_round_hole() {
  Domain d;
  add_loop(d, {Point{0, 0}, Point{10, 0}, Point{10, 10}, Point{0, 10}});
  const VertexId right = d.add_vertex({6.5, 5});
  const VertexId left = d.add_vertex({3.5, 5});
  d.add_edge(right, left, CircularArcShape{-1.0});
  d.add_edge(left, right, CircularArcShape{-1.0});
  return d;
}

// Two sub-domains side by side that share the edge BF, the left one with a square hole, the
// right one with a region seed that bounds its triangle areas, and an isolated node in the left
// one: the parts of the paper's Fig. 1.
Domain two_subdomains_sharing_an_edge() {
  Domain d;
  const VertexId a = d.add_vertex({0, 0}), b = d.add_vertex({6, 0}), c = d.add_vertex({12, 0}),
                 dd = d.add_vertex({12, 7}), e = d.add_vertex({9, 9}), f = d.add_vertex({6, 7}),
                 g = d.add_vertex({3, 9}), h = d.add_vertex({0, 7});
  d.add_edge(a, b);
  d.add_edge(b, f, StraightShape{}, FilledSide::kBoth);
  for (const auto& [from, to] : {std::pair{f, g}, {g, h}, {h, a}, {b, c}, {c, dd}, {dd, e}, {e, f}})
    d.add_edge(from, to);
  add_loop(d, {Point{1, 2}, Point{1, 5}, Point{4, 5}, Point{4, 2}});
  d.add_vertex({2.5, 6.5}, 2.0);
  d.regions.push_back({.seed = {9, 3}, .name = "right", .attribute = 2.0, .max_area = 0.5});
  return d;
}

// A quadrilateral whose tip between two long edges measures 5 degrees: the refinement's
// concentric shells and its exemption of input angles.
Domain polygon_with_sharp_corner() {
  Domain d;
  const double angle = 5.0 * std::numbers::pi / 180.0;
  const Point tip{1, 2};
  add_loop(d, {tip, Point{11, 2}, Point{12, 5},
               Point{tip.x + 10 * std::cos(angle), tip.y + 10 * std::sin(angle)}});
  return d;
}

double mesh_area(const Mesh& mesh) {
  double total = 0;
  for (const auto& t : mesh.triangles) {
    const Point a = mesh.points[t[0]], b = mesh.points[t[1]], c = mesh.points[t[2]];
    total += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  return total;
}

std::size_t not_counter_clockwise(const Mesh& mesh) {
  std::size_t bad = 0;
  for (const auto& t : mesh.triangles) {
    if (orient2d(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]) != Sign::kPositive) ++bad;
  }
  return bad;
}

// A heptagon of irregular radii and angles: no two sides parallel, so no four boundary nodes are
// cocircular, and its constrained triangulation has no ties for a rounding to break.
Domain irregular_heptagon() {
  Domain d;
  std::vector<Point> loop;
  for (int i = 0; i < 7; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 7 + 0.3 * std::sin(1.7 * i);
    const double r = 5.0 + 1.3 * std::cos(2.3 * i);
    loop.push_back({6.0 + r * std::cos(a), 6.0 + r * std::sin(a)});
  }
  add_loop(d, loop);
  return d;
}

struct Case {
  const char* name;
  Domain (*make)();
};

const Case kCases[] = {{"round_hole", square_with_round_hole},
                       {"two_subdomains", two_subdomains_sharing_an_edge},
                       {"sharp_corner", polygon_with_sharp_corner},
                       {"heptagon", irregular_heptagon}};

// Every domain above fits in [-3, 13]^2.
constexpr double kExtent = 16.0;

// How far an output point can be from its exact image, in the domain's own unit: a few units
// in the last place of the largest transformed coordinate (each node is computed in the
// transformed frame and rounded there).
double position_tolerance(const Similarity& f) {
  const double magnitude = std::max(std::abs(f.offset.x), std::abs(f.offset.y)) + f.scale * kExtent;
  const double ulp = magnitude * std::numeric_limits<double>::epsilon();
  return 64.0 * ulp / f.scale + 1e-12 * kExtent;
}

// Scaling by a power of two changes only the exponents: every sum, product, quotient and square
// root of coordinates is the exact image of the original one, and so is every exact predicate's
// decision. The mesh must come out bit for bit the same, scaled. A constant with a length unit
// anywhere in the pipeline (an absolute tolerance, a size bound not derived from the domain), or
// a function whose rounding depends on the exponent of its argument (a cube root of a length),
// makes this fail.
void expect_exact_image(const Case& c, double scale, const MeshOptions& options = {}) {
  const Similarity f{"", scale, {}};
  const Domain domain = c.make();
  const Mesh base = generate(domain, options).mesh;
  const Mesh moved = generate(transformed(domain, f), options).mesh;
  ASSERT_EQ(moved.points.size(), base.points.size()) << c.name << " x " << scale;
  ASSERT_EQ(moved.triangles.size(), base.triangles.size()) << c.name << " x " << scale;
  ASSERT_EQ(moved.segments.size(), base.segments.size()) << c.name << " x " << scale;
  EXPECT_EQ(moved.triangles, base.triangles) << c.name << " x " << scale;
  EXPECT_EQ(moved.triangle_regions, base.triangle_regions) << c.name << " x " << scale;
  std::size_t moved_points = 0;
  for (std::size_t v = 0; v < base.points.size(); ++v)
    moved_points += !(f.invert(moved.points[v]) == base.points[v]);
  EXPECT_EQ(moved_points, 0u) << c.name << " x " << scale;
  for (std::size_t s = 0; s < base.segments.size(); ++s) {
    EXPECT_EQ(moved.segments[s].a, base.segments[s].a) << c.name << " segment " << s;
    EXPECT_EQ(moved.segments[s].b, base.segments[s].b) << c.name << " segment " << s;
    EXPECT_EQ(moved.segments[s].marker, base.segments[s].marker) << c.name << " segment " << s;
  }
}

TEST(Invariance, ScalingByAPowerOfTwoGivesTheScaledMesh) {
  for (const Case& c : kCases) {
    for (const double scale : {0x1p20, 0x1p-20}) expect_exact_image(c, scale);
  }
}

// The size bound of the guaranteed mode, S <= G^2 / 2, takes cube roots of the vertex weights
// (lengths): cbrt(2^k w) is no exact image of cbrt(w) unless 3 divides k, and the round hole's
// meshes parted at every k = 1 mod 3 below zero (761 nodes and 13 segment splits against 766 and
// 16 at 2^-2, 2^-5, ..., 2^-20). Every exponent from -30 to 30 is checked, so all three residues
// meet the cube root; the weighted criterion of the paper's mode has the same cube roots.
TEST(Invariance, ScalingByEveryPowerOfTwoGivesTheScaledMesh) {
  for (int k = -30; k <= 30; ++k) expect_exact_image(kCases[0], std::ldexp(1.0, k));
  MeshOptions weighted;
  weighted.refine.mode = RefineMode::kCriterion;
  weighted.refine.criterion = QualityCriterion::kWeighted;
  for (int k = -30; k <= 30; k += 7) {
    for (const Case& c : kCases) expect_exact_image(c, std::ldexp(1.0, k), weighted);
  }
}

// The transforms a user meets: coordinates in a national grid far from the origin, and the same
// drawing in metres, micrometres or kilometres. They are not exact in binary: every node the
// pipeline computes (boundary nodes, curve points, circumcentres) is rounded in the transformed
// frame. Three of the domains here are full of exact ties that such rounding breaks: the nodes of
// opposite sides of a square, of the two sides of the 5 degree tip (at equal distances from it)
// and of a circle are cocircular in fours, so their Delaunay triangulation is not unique and the
// exact predicates decide on the rounded coordinates. Scaling by 1e6 or 1e-6 also moves the
// concentric shells that segments near a domain vertex are split at: they lie at powers of two
// of the unit of length. Their triangulations therefore differ already before refinement (in
// the triangles, not in the nodes), and the triangle triples cannot be compared; the heptagon's
// can, up to refinement. Refinement itself follows thresholds (the angle bound, the size bound,
// encroachment) that a rounding moves a node across, and then every later decision differs: the
// heptagon's refined meshes part by up to 3% in their counts. What stays:
//   - the boundary discretisation, which has no ties: the same nodes up to rounding;
//   - a valid mesh: every triangle strictly counter-clockwise by the exact test, covering the
//     same area up to rounding and to which circle segments were split, with the guaranteed
//     angle bound kept;
//   - about the same size: the refinement ends at the same density, so the counts agree within
//     10% (differences seen: up to 4%).
const Similarity kTransforms[] = {
    {"translated by (1e7, -1e7)", 1.0, {1e7, -1e7}},
    {"translated by (1e12, 1e12)", 1.0, {1e12, 1e12}},
    {"scaled by 1e-6", 1e-6, {}},
    {"scaled by 1e6", 1e6, {}},
};

TEST(Invariance, BoundaryNodesAreTheTransformedOnes) {
  MeshOptions options;
  options.refine.mode = RefineMode::kNone;
  for (const Case& c : kCases) {
    const Domain domain = c.make();
    const Mesh base = generate(domain, options).mesh;
    for (const Similarity& f : kTransforms) {
      const Mesh moved = generate(transformed(domain, f), options).mesh;
      ASSERT_EQ(moved.points.size(), base.points.size()) << c.name << " " << f.name;
      ASSERT_EQ(moved.triangles.size(), base.triangles.size()) << c.name << " " << f.name;
      ASSERT_EQ(moved.segments.size(), base.segments.size()) << c.name << " " << f.name;
      EXPECT_EQ(not_counter_clockwise(moved), 0u) << c.name << " " << f.name;
      // The added nodes are numbered breadth-first over the triangles, which the ties reorder:
      // match each node to the nearest original one instead of by number.
      const double tolerance = position_tolerance(f);
      double worst = 0.0;
      std::vector<bool> taken(base.points.size(), false);
      for (const Point& q : moved.points) {
        const Point p = f.invert(q);
        std::size_t nearest = 0;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t v = 0; v < base.points.size(); ++v) {
          const double d = std::hypot(p.x - base.points[v].x, p.y - base.points[v].y);
          if (d < best) best = d, nearest = v;
        }
        EXPECT_FALSE(taken[nearest]) << c.name << " " << f.name << ": two nodes near one";
        taken[nearest] = true;
        worst = std::max(worst, best);
      }
      EXPECT_LE(worst, tolerance) << c.name << " " << f.name;
    }
  }
}

// Without ties the rounding has nothing to decide: the constrained triangulation of the
// heptagon is the same, triangle for triangle, in every frame. (Far from the origin, at 1e12, an
// ulp is 1.2e-4 of the unit: near-ties, not just exact ones, would be at its mercy.)
TEST(Invariance, TieFreeBoundaryGivesTheSameTriangulationInEveryFrame) {
  MeshOptions options;
  options.refine.mode = RefineMode::kNone;
  options.renumber = RenumberMethod::kNone;
  const Domain domain = irregular_heptagon();
  const Mesh base = generate(domain, options).mesh;
  const auto canonical = [](std::array<VertexId, 3> t) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    return t;
  };
  std::set<std::array<VertexId, 3>> base_triangles;
  for (const auto& t : base.triangles) base_triangles.insert(canonical(t));
  for (const Similarity& f : kTransforms) {
    const Mesh moved = generate(transformed(domain, f), options).mesh;
    ASSERT_EQ(moved.points.size(), base.points.size()) << f.name;
    ASSERT_EQ(moved.triangles.size(), base.triangles.size()) << f.name;
    // Input vertices keep their numbers; the boundary nodes are matched to the nearest original.
    std::vector<VertexId> original(moved.points.size());
    for (std::size_t v = 0; v < moved.points.size(); ++v) {
      const Point p = f.invert(moved.points[v]);
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t w = 0; w < base.points.size(); ++w) {
        const double d = std::hypot(p.x - base.points[w].x, p.y - base.points[w].y);
        if (d < best) best = d, original[v] = static_cast<VertexId>(w);
      }
    }
    std::set<std::array<VertexId, 3>> moved_triangles;
    for (const auto& t : moved.triangles)
      moved_triangles.insert(canonical({original[t[0]], original[t[1]], original[t[2]]}));
    EXPECT_EQ(moved_triangles, base_triangles) << f.name;
  }
}

TEST(Invariance, TranslatedAndScaledDomainsGiveEquivalentMeshes) {
  for (const Case& c : kCases) {
    const Domain domain = c.make();
    const MeshResult base_result = generate(domain);
    const Mesh& base = base_result.mesh;
    const QualityStats base_quality = quality_stats(base);
    const double base_area = mesh_area(base);
    // Splitting a segment of the circle moves the mesh boundary towards the curve, and the
    // refinements split different segments: the areas may differ by up to the area between the
    // circle and its first chords (nothing for straight boundaries).
    MeshOptions chords_only;
    chords_only.refine.mode = RefineMode::kNone;
    double curve_area = 0.0;
    for (const Face& face : base_result.faces.faces)
      if (face.filled) curve_area += face.area;
    const double chord_gap = std::abs(mesh_area(generate(domain, chords_only).mesh) - curve_area);
    for (const Similarity& f : kTransforms) {
      const Mesh moved = generate(transformed(domain, f)).mesh;
      const auto near = [](std::size_t a, std::size_t b) {
        return 10 * std::max(a, b) <= 11 * std::min(a, b);
      };
      EXPECT_PRED2(near, moved.points.size(), base.points.size()) << c.name << " " << f.name;
      EXPECT_PRED2(near, moved.triangles.size(), base.triangles.size()) << c.name << " " << f.name;
      EXPECT_PRED2(near, moved.segments.size(), base.segments.size()) << c.name << " " << f.name;
      EXPECT_EQ(not_counter_clockwise(moved), 0u) << c.name << " " << f.name;
      // Each boundary node is off by up to the position tolerance, along a boundary shorter
      // than 8 extents.
      const double area_tolerance = chord_gap + 8 * kExtent * position_tolerance(f);
      EXPECT_NEAR(mesh_area(moved) / (f.scale * f.scale), base_area, area_tolerance)
          << c.name << " " << f.name;
      // The angle bound holds wherever no small input angle forces less; the 5 degree tip's
      // exempt triangles vary with the ties, so only the bound itself is compared there.
      const double bound = std::min(30.0, base_quality.min_angle);
      EXPECT_GE(quality_stats(moved).min_angle, bound - 1e-6 * (1 + bound))
          << c.name << " " << f.name;
    }
  }
}

// -- The same mesh in every frame -----------------------------------------------------------

// generate() meshes in a frame of the domain's own (its vertices' lower left corner moved to the
// origin, divided by their extent): a domain whose transformed coordinates are exact lands on the
// same local domain and gives the same mesh, node for node and triangle for triangle. The
// domains below lie on multiples of an eighth of u = 5^6 / 2^10: their coordinates are multiples
// of 2^-13 (exact at 1e12, where doubles are 2^-13 apart), their multiples of 1e6 need few
// bits, and divided by 1e6 they are multiples of 2^-19.
constexpr double kGrid = 15625.0 / 1024.0;

Point on_grid(double x, double y) {
  return {x * kGrid, y * kGrid};
}

// Straight edges and circular arcs: a square with a round hole.
Domain grid_square_with_round_hole() {
  Domain d;
  add_loop(d, {on_grid(0, 0), on_grid(10, 0), on_grid(10, 10), on_grid(0, 10)});
  const VertexId right = d.add_vertex(on_grid(6.5, 5));
  const VertexId left = d.add_vertex(on_grid(3.5, 5));
  d.add_edge(right, left, CircularArcShape{-1.0});
  d.add_edge(left, right, CircularArcShape{-1.0});
  return d;
}

// Two sub-domains sharing an edge, a square hole, an isolated node and a region with an area
// bound.
Domain grid_two_subdomains() {
  Domain d;
  const VertexId a = d.add_vertex(on_grid(0, 0)), b = d.add_vertex(on_grid(6, 0)),
                 c = d.add_vertex(on_grid(12, 0)), dd = d.add_vertex(on_grid(12, 7)),
                 e = d.add_vertex(on_grid(9, 9)), f = d.add_vertex(on_grid(6, 7)),
                 g = d.add_vertex(on_grid(3, 9)), h = d.add_vertex(on_grid(0, 7));
  d.add_edge(a, b);
  d.add_edge(b, f, StraightShape{}, FilledSide::kBoth);
  for (const auto& [from, to] : {std::pair{f, g}, {g, h}, {h, a}, {b, c}, {c, dd}, {dd, e}, {e, f}})
    d.add_edge(from, to);
  add_loop(d, {on_grid(1, 2), on_grid(1, 5), on_grid(4, 5), on_grid(4, 2)});
  d.add_vertex(on_grid(2.5, 6.5), 2.0);
  d.regions.push_back(
      {.seed = on_grid(9, 3), .name = "right", .attribute = 2.0, .max_area = 0.5 * kGrid * kGrid});
  return d;
}

// A tip of atan(0.875 / 10), 5 degrees, between two long edges.
Domain grid_sharp_corner() {
  Domain d;
  add_loop(d, {on_grid(1, 2), on_grid(11, 2), on_grid(12, 5), on_grid(11, 2.875)});
  return d;
}

// An elliptic arc over a B-spline, with a free edge inside.
Domain grid_curved() {
  Domain d;
  const VertexId a = d.add_vertex(on_grid(0, 4)), b = d.add_vertex(on_grid(12, 4));
  BSplineShape spline;
  spline.control_points = {on_grid(0, 4), on_grid(3, 0), on_grid(9, 0), on_grid(12, 4)};
  spline.knots = clamped_uniform_knots(3, 4);
  spline.t_end = spline.knots.back();
  d.add_edge(a, b, spline);
  d.add_edge(b, a,
             EllipticArcShape{.center = on_grid(6, 4),
                              .semi_axis_a = 6 * kGrid,
                              .semi_axis_b = 3 * kGrid,
                              .rotation = 0.0,
                              .start_angle = 0.0,
                              .end_angle = std::numbers::pi});
  d.add_edge(d.add_vertex(on_grid(4, 4)), d.add_vertex(on_grid(8, 4)), StraightShape{},
             FilledSide::kBoth);
  return d;
}

const Case kGridCases[] = {{"round_hole", grid_square_with_round_hole},
                           {"two_subdomains", grid_two_subdomains},
                           {"sharp_corner", grid_sharp_corner},
                           {"curved", grid_curved}};

// p -> p * multiplier / divisor + offset, each operation rounded once: exact on the grid.
struct ExactTransform {
  std::string name;
  double multiplier = 1.0;
  double divisor = 1.0;
  Point offset{};

  [[nodiscard]] double length(double l) const { return l * multiplier / divisor; }
  [[nodiscard]] Point apply(Point p) const {
    return {length(p.x) + offset.x, length(p.y) + offset.y};
  }
};

Domain transformed(const Domain& domain, const ExactTransform& f) {
  Domain out = domain;
  for (DomainVertex& v : out.vertices) v.position = f.apply(v.position);
  for (DomainEdge& e : out.edges) {
    if (auto* ellipse = std::get_if<EllipticArcShape>(&e.shape)) {
      ellipse->center = f.apply(ellipse->center);
      ellipse->semi_axis_a = f.length(ellipse->semi_axis_a);
      ellipse->semi_axis_b = f.length(ellipse->semi_axis_b);
    } else if (auto* spline = std::get_if<BSplineShape>(&e.shape)) {
      for (Point& p : spline->control_points) p = f.apply(p);
    }
  }
  for (Region& r : out.regions) {
    r.seed = f.apply(r.seed);
    if (r.max_area) *r.max_area = f.length(f.length(*r.max_area));
  }
  return out;
}

const ExactTransform kExactTransforms[] = {
    {"translated by (1e7, -1e7)", 1.0, 1.0, {1e7, -1e7}},
    {"translated by (1e12, 1e12)", 1.0, 1.0, {1e12, 1e12}},
    {"scaled by 1e-6", 1.0, 1e6, {}},
    {"scaled by 1e6", 1e6, 1.0, {}},
};

void expect_same_mesh(const Mesh& base, const Mesh& moved, const ExactTransform& f,
                      const std::string& label) {
  ASSERT_EQ(moved.points.size(), base.points.size()) << label;
  ASSERT_EQ(moved.triangles.size(), base.triangles.size()) << label;
  ASSERT_EQ(moved.segments.size(), base.segments.size()) << label;
  EXPECT_EQ(moved.triangles, base.triangles) << label;
  EXPECT_EQ(moved.triangle_regions, base.triangle_regions) << label;
  EXPECT_EQ(moved.point_markers, base.point_markers) << label;
  for (std::size_t s = 0; s < base.segments.size(); ++s) {
    EXPECT_EQ(moved.segments[s].a, base.segments[s].a) << label << " segment " << s;
    EXPECT_EQ(moved.segments[s].b, base.segments[s].b) << label << " segment " << s;
  }
  EXPECT_EQ(not_counter_clockwise(moved), 0u) << label;
  // Both meshes are the local mesh mapped back, each rounded once more in its own frame.
  const double magnitude =
      std::max(std::abs(f.offset.x), std::abs(f.offset.y)) + f.length(kExtent * kGrid);
  const double tolerance = 4 * magnitude * std::numeric_limits<double>::epsilon();
  double worst = 0.0;
  for (std::size_t v = 0; v < base.points.size(); ++v) {
    const Point expected = f.apply(base.points[v]);
    worst = std::max({worst, std::abs(moved.points[v].x - expected.x),
                      std::abs(moved.points[v].y - expected.y)});
  }
  EXPECT_LE(worst, tolerance) << label;
}

TEST(Invariance, ExactlyTransformedDomainsGiveTheSameMesh) {
  for (const Case& c : kGridCases) {
    const Domain domain = c.make();
    const MeshResult base = generate(domain);
    EXPECT_GT(base.refinement.inserted_nodes, 0u) << c.name;
    for (const ExactTransform& f : kExactTransforms) {
      const MeshResult moved = generate(transformed(domain, f));
      expect_same_mesh(base.mesh, moved.mesh, f, std::string(c.name) + " " + f.name);
      EXPECT_EQ(moved.refinement.inserted_nodes, base.refinement.inserted_nodes) << c.name;
      EXPECT_EQ(moved.refinement.segment_splits, base.refinement.segment_splits) << c.name;
    }
  }
}

// The same through the other modes: the paper's weighted criterion, no renumbering (input
// numbers and a Hilbert curve over the added nodes), a global area bound, a requested size.
TEST(Invariance, ExactlyTransformedDomainsGiveTheSameMeshInEveryMode) {
  MeshOptions weighted;
  weighted.refine.mode = RefineMode::kCriterion;
  weighted.refine.criterion = QualityCriterion::kWeighted;
  MeshOptions unnumbered;
  unnumbered.renumber = RenumberMethod::kNone;
  MeshOptions bounded;
  bounded.refine.max_area = 0.25 * kGrid * kGrid;
  bounded.discretize.size = 0.5 * kGrid;
  for (const Case& c : kGridCases) {
    const Domain domain = c.make();
    for (const MeshOptions* options : {&weighted, &unnumbered, &bounded}) {
      const Mesh base = generate(domain, *options).mesh;
      for (const ExactTransform& f : kExactTransforms) {
        MeshOptions moved_options = *options;
        if (moved_options.refine.max_area)
          moved_options.refine.max_area = f.length(f.length(*moved_options.refine.max_area));
        if (moved_options.discretize.size)
          moved_options.discretize.size = f.length(*moved_options.discretize.size);
        expect_same_mesh(base, generate(transformed(domain, f), moved_options).mesh, f,
                         std::string(c.name) + " " + f.name);
      }
    }
  }
}

// -- Byte-identical output of the command line -----------------------------------------------

// Any dependence on addresses (pointer-keyed containers, hashing of pointers), on uninitialised
// memory, on the clock or on the output's own path makes two runs differ. The statistics JSON
// holds the stage times and is left out.
TEST(Invariance, CommandLineOutputIsByteIdenticalAcrossRuns) {
  const auto dir = testing::scratch_dir("invariance-cli");
  const char* extensions[] = {".msh", ".ele", ".node", ".vtu", ".svg", ".poly"};
  for (const char* example : {"fig1_complex_domain.json", "curved_domain.json"}) {
    for (const char* run : {"first", "second"}) {
      const auto out = dir / run;
      std::filesystem::create_directories(out);
      std::string command = testing::cli_path().string() + " mesh " +
                            (testing::source_dir() / "examples" / example).string() + " --quiet";
      for (const char* ext : {".msh", ".ele", ".vtu", ".svg", ".poly"})
        command += " -o " + (out / (std::string("m") + ext)).string();
      const auto result = testing::run_command(command);
      ASSERT_EQ(result.status, 0) << example << ": " << result.err;
    }
    for (const char* ext : extensions) {
      const std::string name = std::string("m") + ext;
      const std::string first = read_file(dir / "first" / name);
      EXPECT_FALSE(first.empty()) << example << " " << name;
      EXPECT_TRUE(first == read_file(dir / "second" / name)) << example << " " << name;
    }
    std::filesystem::remove_all(dir / "first");
    std::filesystem::remove_all(dir / "second");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace planemesh
