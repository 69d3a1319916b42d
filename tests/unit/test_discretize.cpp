// The boundary discretisation stage (paper §3): exact counts and positions on straight edges,
// the geometric grading of Fig. 3-4, independence of the edge order, nodes on arcs, ellipses and
// splines checked against closed forms, the turning minimum, chord deviations, and the limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <random>

#include "discretize/faithful.hpp"
#include "planemesh/discretize.hpp"
#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/predicates.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

constexpr double kPi = std::numbers::pi;

Domain unit_square(double w0 = 1, double w1 = 1, double w2 = 1, double w3 = 1) {
  Domain d;
  d.add_vertex({0, 0}, w0);
  d.add_vertex({1, 0}, w1);
  d.add_vertex({1, 1}, w2);
  d.add_vertex({0, 1}, w3);
  for (VertexId v = 0; v < 4; ++v) d.add_edge(v, (v + 1) % 4);
  return d;
}

// A circle of four counter-clockwise quarter arcs.
Domain circle(Point centre, double radius, std::array<double, 4> weights = {1, 1, 1, 1}) {
  Domain d;
  for (int i = 0; i < 4; ++i) {
    const double angle = kPi / 2 * i;
    d.add_vertex({centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle)},
                 weights[static_cast<std::size_t>(i)]);
  }
  for (VertexId v = 0; v < 4; ++v) d.add_edge(v, (v + 1) % 4, CircularArcShape{std::tan(kPi / 8)});
  return d;
}

// The parabola y = x (2 - x) over [0, 2] as a quadratic B-spline from (2, 0) to (0, 0), closed
// by the segment along the x axis.
Domain parabola_domain() {
  Domain d;
  d.add_vertex({0, 0});
  d.add_vertex({2, 0});
  d.add_edge(0, 1);
  BSplineShape spline;
  spline.degree = 2;
  spline.control_points = {{2, 0}, {1, 2}, {0, 0}};
  spline.knots = clamped_uniform_knots(2, 3);
  spline.t_start = spline.knots.front();
  spline.t_end = spline.knots.back();
  d.add_edge(1, 0, spline);
  return d;
}

// The upper half of the ellipse (x / 2)^2 + y^2 = 1, closed by the x axis.
Domain half_ellipse() {
  Domain d;
  d.add_vertex({-2, 0});
  d.add_vertex({2, 0});
  d.add_edge(0, 1);
  EllipticArcShape e;
  e.semi_axis_a = 2;
  e.semi_axis_b = 1;
  e.start_angle = 0;
  e.end_angle = kPi;
  d.add_edge(1, 0, e);
  return d;
}

// A star-shaped polygon (every angular gap below pi) with random radii and log-uniform random
// weights in [1/3, 3].
Domain random_star(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> corners(4, 14);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = corners(rng);
  Domain d;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * (i + 0.8 * unit(rng)) / n;
    const double r = 0.3 + 1.7 * unit(rng);
    d.add_vertex({r * std::cos(a), r * std::sin(a)}, std::exp(std::log(3.0) * (2 * unit(rng) - 1)));
  }
  for (VertexId v = 0; v < d.vertices.size(); ++v) {
    d.add_edge(v, static_cast<VertexId>((v + 1) % d.vertices.size()));
  }
  return d;
}

double distance(Point a, Point b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

DiscretizeOptions count(std::size_t n) {
  DiscretizeOptions options;
  options.boundary_nodes = n;
  return options;
}

ErrorCode error_of(const Domain& d, const DiscretizeOptions& options) {
  try {
    (void)discretize(d, options);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;
}

// Sub-edge chord lengths of one domain edge, in order.
std::vector<double> chords(const Discretization& result, EdgeId edge) {
  const EdgeDiscretization& record = result.edges[edge];
  std::vector<double> lengths;
  for (std::uint32_t j = 0; j <= record.new_nodes; ++j) {
    const BoundarySegment& s = result.segments[record.first_segment + j];
    lengths.push_back(distance(result.nodes[s.first].position, result.nodes[s.second].position));
  }
  return lengths;
}

// Structural promises every result keeps: vertices first, then each edge's new nodes in order
// along its curve, chained by segments from its first vertex to its second.
void expect_consistent(const Domain& domain, const Discretization& result) {
  ASSERT_GE(result.nodes.size(), domain.vertices.size());
  for (VertexId v = 0; v < domain.vertices.size(); ++v) {
    EXPECT_EQ(result.nodes[v].position, domain.vertices[v].position);
    EXPECT_EQ(result.nodes[v].weight, domain.vertices[v].weight);
    EXPECT_EQ(result.nodes[v].domain_vertex, v);
  }
  std::size_t nodes = domain.vertices.size();
  std::size_t segments = 0;
  for (EdgeId e = 0; e < domain.edges.size(); ++e) {
    const EdgeDiscretization& record = result.edges[e];
    if (!record.discretized) continue;
    EXPECT_EQ(record.first_node, nodes);
    EXPECT_EQ(record.first_segment, segments);
    const Curve curve = domain.curve(e);
    std::uint32_t previous = domain.edges[e].first;
    double previous_s = 0.0;
    for (std::uint32_t j = 0; j <= record.new_nodes; ++j) {
      const BoundarySegment& s = result.segments[segments + j];
      EXPECT_EQ(s.edge, e);
      EXPECT_EQ(s.first, previous);
      EXPECT_EQ(s.s_first, previous_s);
      EXPECT_LT(s.s_first, s.s_second);
      if (j < record.new_nodes) {
        const BoundaryNode& n = result.nodes[s.second];
        EXPECT_EQ(s.second, nodes + j);
        EXPECT_EQ(n.domain_vertex, kInvalid);
        EXPECT_EQ(n.edge, e);
        EXPECT_EQ(n.parameter, s.s_second);
        EXPECT_GT(n.parameter, 0.0);
        EXPECT_LT(n.parameter, 1.0);
        EXPECT_EQ(n.position, curve.point(n.parameter));
      } else {
        EXPECT_EQ(s.second, domain.edges[e].second);
        EXPECT_EQ(s.s_second, 1.0);
      }
      previous = s.second;
      previous_s = s.s_second;
    }
    nodes += record.new_nodes;
    segments += record.new_nodes + 1;
  }
  EXPECT_EQ(result.nodes.size(), nodes);
  EXPECT_EQ(result.segments.size(), segments);
}

// -- Counts and positions on straight edges -----------------------------------------------------

TEST(Discretize, UnitSquareWith96NodesHas24PerSideAndEdgesOfLength004) {
  const Domain square = unit_square();
  const Discretization result = discretize(square, count(96));
  expect_consistent(square, result);
  EXPECT_EQ(result.mode, DiscretizeMode::kCount);
  ASSERT_EQ(result.nodes.size(), 100u);
  ASSERT_EQ(result.segments.size(), 100u);
  for (const EdgeDiscretization& record : result.edges) EXPECT_EQ(record.new_nodes, 24u);
  for (const BoundarySegment& s : result.segments) {
    EXPECT_NEAR(distance(result.nodes[s.first].position, result.nodes[s.second].position), 0.04,
                1e-15);
  }
  // Side 0 runs from (0, 0) to (1, 0): node k of it is at (0.04 k, 0).
  for (std::uint32_t k = 1; k <= 24; ++k) {
    const Point p = result.nodes[result.edges[0].first_node + k - 1].position;
    EXPECT_NEAR(p.x, 0.04 * k, 1e-15);
    EXPECT_EQ(p.y, 0.0);
  }
  EXPECT_NEAR(result.size, 0.04, 1e-16);
  EXPECT_EQ(result.max_chord_deviation, 0.0);
  EXPECT_TRUE(result.diagnostics.empty());
}

TEST(Discretize, RectangleSplitsTheLongSidesAtTheirMidpoints) {
  Domain d;
  d.add_vertex({0, 0});
  d.add_vertex({2, 0});
  d.add_vertex({2, 1});
  d.add_vertex({0, 1});
  for (VertexId v = 0; v < 4; ++v) d.add_edge(v, (v + 1) % 4);
  const Discretization result = discretize(d, count(2));
  expect_consistent(d, result);
  ASSERT_EQ(result.nodes.size(), 6u);
  EXPECT_EQ(result.nodes[4].position, (Point{1, 0}));
  EXPECT_EQ(result.nodes[5].position, (Point{1, 1}));
  EXPECT_EQ(result.edges[1].new_nodes, 0u);
  EXPECT_EQ(result.edges[3].new_nodes, 0u);
}

TEST(Discretize, ZeroNodesGivesTheVerticesAndTheDomainEdges) {
  for (const Domain& d : {unit_square(2, 1, 3, 1), circle({0, 0}, 1)}) {
    const Discretization result = discretize(d, count(0));
    expect_consistent(d, result);
    ASSERT_EQ(result.nodes.size(), d.vertices.size());
    ASSERT_EQ(result.segments.size(), d.edges.size());
    for (EdgeId e = 0; e < d.edges.size(); ++e) {
      EXPECT_EQ(result.segments[e].first, d.edges[e].first);
      EXPECT_EQ(result.segments[e].second, d.edges[e].second);
    }
  }
  // Unless the chords would lose a face: the parabola's chord is the straight edge.
  EXPECT_EQ(error_of(parabola_domain(), count(0)), ErrorCode::kInvalidInput);
}

TEST(Discretize, ShortEdgeGetsNoNodeAndTheRestAreShared) {
  // A unit square with one corner cut by an edge of length ~1.4e-6.
  Domain d;
  d.add_vertex({0, 0});
  d.add_vertex({1, 0});
  d.add_vertex({1, 1 - 1e-6});
  d.add_vertex({1 - 1e-6, 1});
  d.add_vertex({0, 1});
  for (VertexId v = 0; v < 5; ++v) d.add_edge(v, (v + 1) % 5);
  for (const std::size_t n : {1u, 3u, 4u, 7u, 96u}) {
    const Discretization result = discretize(d, count(n));
    expect_consistent(d, result);
    EXPECT_EQ(result.nodes.size(), 5 + n);
    EXPECT_EQ(result.edges[2].new_nodes, 0u);
  }
  const Discretization result = discretize(d, count(96));
  EXPECT_EQ(result.edges[0].new_nodes, 24u);
  EXPECT_EQ(result.edges[4].new_nodes, 24u);
}

// -- Weights: Fig. 3 and 4 ----------------------------------------------------------------------

TEST(Discretize, GradingHasConstantRatioAndEndRatioW0OverW1) {
  const Domain d = unit_square(1, 4, 1, 0.5);
  DiscretizeOptions options;
  options.size = 0.02;
  const Discretization result = discretize(d, options);
  expect_consistent(d, result);
  for (EdgeId e = 0; e < 4; ++e) {
    SCOPED_TRACE(e);
    const double w0 = d.vertices[d.edges[e].first].weight;
    const double w1 = d.vertices[d.edges[e].second].weight;
    const std::vector<double> lengths = chords(result, e);
    const auto n = static_cast<double>(lengths.size() - 1);
    ASSERT_GE(n, 10);
    const double q = std::pow(w0 / w1, 1.0 / n);
    for (std::size_t j = 1; j < lengths.size(); ++j) {
      EXPECT_NEAR(lengths[j] / lengths[j - 1], q, 1e-11);
    }
    EXPECT_NEAR(lengths.back() / lengths.front(), w0 / w1, 1e-10);
    EXPECT_NEAR(std::accumulate(lengths.begin(), lengths.end(), 0.0), 1.0, 1e-14);
  }
}

TEST(Discretize, NewNodeWeightsFollowTheGrading) {
  const Domain d = unit_square(1, 4, 1, 1);
  const Discretization result = discretize(d, count(40));
  const EdgeDiscretization& edge = result.edges[0];
  ASSERT_GE(edge.new_nodes, 3u);
  const std::vector<double> lengths = chords(result, 0);
  const auto n = static_cast<double>(edge.new_nodes);
  for (std::uint32_t k = 1; k <= edge.new_nodes; ++k) {
    const BoundaryNode& node = result.nodes[edge.first_node + k - 1];
    EXPECT_NEAR(node.weight, std::pow(4.0, (k - 0.5) / n), 1e-12);
    if (k > 1) {
      // Fig. 3: the lengths of the edges next to two nodes are inversely proportional to their
      // weights.
      const double before = lengths[k - 2] + lengths[k - 1];
      const double after = lengths[k - 1] + lengths[k];
      const BoundaryNode& prior = result.nodes[edge.first_node + k - 2];
      EXPECT_NEAR(before / after, node.weight / prior.weight, 1e-11);
    }
  }
  // Equal end weights: every new node on edge 2 carries that weight.
  for (std::uint32_t k = 0; k < result.edges[2].new_nodes; ++k) {
    EXPECT_EQ(result.nodes[result.edges[2].first_node + k].weight, 1.0);
  }
}

TEST(Discretize, HigherWeightDensifiesTheBoundaryNearTheVertex) {
  const Domain d = unit_square(3, 1, 1, 1);
  const Discretization result = discretize(d, count(60));
  // The two sides at vertex 0 have weighted length sqrt(3): more nodes than the other two.
  EXPECT_GT(result.edges[0].new_nodes, result.edges[1].new_nodes);
  EXPECT_GT(result.edges[3].new_nodes, result.edges[2].new_nodes);
  EXPECT_EQ(result.edges[0].new_nodes, result.edges[3].new_nodes);
  const std::vector<double> side = chords(result, 0);
  EXPECT_NEAR(side.back() / side.front(), 3.0, 1e-10);  // short sub-edges near vertex 0
}

TEST(Discretize, ExtremeWeightRatioIsReportedAsDegenerate) {
  const Domain d = unit_square(1e-150, 1e150, 1e-150, 1e150);
  try {
    (void)discretize(d, count(1000));
    FAIL() << "expected Error(kDegenerate)";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kDegenerate);
    EXPECT_NE(std::string(e.what()).find("edge 0"), std::string::npos) << e.what();
  }
  // A large but representable ratio works.
  const Domain steep = unit_square(1, 1e6, 1, 1e6);
  const Discretization result = discretize(steep, count(400));
  expect_consistent(steep, result);
}

// -- The exact total and the independence of the edge order -------------------------------------

Domain permuted(const Domain& d, const std::vector<EdgeId>& order) {
  Domain p = d;
  for (std::size_t i = 0; i < order.size(); ++i) p.edges[i] = d.edges[order[i]];
  return p;
}

void expect_same_per_edge(const Discretization& a, const Discretization& b,
                          const std::vector<EdgeId>& order) {
  for (std::size_t i = 0; i < order.size(); ++i) {
    const EdgeDiscretization& x = a.edges[order[i]];
    const EdgeDiscretization& y = b.edges[i];
    ASSERT_EQ(x.new_nodes, y.new_nodes) << "edge " << order[i];
    for (std::uint32_t k = 0; k < x.new_nodes; ++k) {
      EXPECT_EQ(a.nodes[x.first_node + k].position, b.nodes[y.first_node + k].position);
      EXPECT_EQ(a.nodes[x.first_node + k].weight, b.nodes[y.first_node + k].weight);
    }
  }
}

TEST(Discretize, TiesAreBrokenIndependentlyOfTheEdgeOrder) {
  const Domain square = unit_square();
  for (const std::size_t n : {1u, 2u, 3u, 97u, 98u, 99u}) {
    const Discretization reference = discretize(square, count(n));
    std::vector<EdgeId> order{0, 1, 2, 3};
    do {
      const Domain p = permuted(square, order);
      const Discretization result = discretize(p, count(n));
      expect_same_per_edge(reference, result, order);
    } while (std::next_permutation(order.begin(), order.end()));
  }
}

TEST(Discretize, RandomDomainsMeetTheTotalExactlyInAnyEdgeOrder) {
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<std::size_t> requests(0, 400);
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE(trial);
    const Domain d = random_star(rng);
    const std::size_t n = trial % 10 == 0 ? trial / 10 : requests(rng);
    const Discretization result = discretize(d, count(n));
    expect_consistent(d, result);
    ASSERT_EQ(result.nodes.size(), d.vertices.size() + n);
    ASSERT_EQ(result.segments.size(), d.edges.size() + n);
    std::vector<EdgeId> order(d.edges.size());
    std::iota(order.begin(), order.end(), EdgeId{0});
    std::shuffle(order.begin(), order.end(), rng);
    expect_same_per_edge(result, discretize(permuted(d, order), count(n)), order);
  }
}

TEST(Discretize, RandomCurvedDomainsMeetTheTotalExactlyInAnyEdgeOrder) {
  // Star polygons whose edges bulge outwards as circular arcs: the turning minimums are served
  // first whenever they fit in the request.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> bulge(0.02, 0.3);
  std::uniform_int_distribution<std::size_t> requests(0, 300);
  int tried = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Domain d = random_star(rng);
    for (DomainEdge& e : d.edges) e.shape = CircularArcShape{bulge(rng)};
    if (!validate(d).ok()) continue;
    ++tried;
    SCOPED_TRACE(trial);
    const std::size_t n = requests(rng);
    const Discretization result = discretize(d, count(n));
    expect_consistent(d, result);
    ASSERT_EQ(result.nodes.size(), d.vertices.size() + n);
    std::size_t minimums = 0;
    for (const EdgeDiscretization& e : result.edges) minimums += e.minimum_nodes;
    if (minimums <= n) {
      for (const EdgeDiscretization& e : result.edges) EXPECT_GE(e.new_nodes, e.minimum_nodes);
    }
    std::vector<EdgeId> order(d.edges.size());
    std::iota(order.begin(), order.end(), EdgeId{0});
    std::shuffle(order.begin(), order.end(), rng);
    expect_same_per_edge(result, discretize(permuted(d, order), count(n)), order);
  }
  EXPECT_GT(tried, 100);
}

TEST(Discretize, DistributionIsProportionalToWeightedLength) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Domain d = random_star(rng);
    const std::size_t n = 2000;
    const Discretization result = discretize(d, count(n));
    // Every edge that got nodes has sub-edges within one sub-edge of the common average.
    for (const EdgeDiscretization& e : result.edges) {
      const double ideal = e.weighted_length / result.size;
      EXPECT_LE(std::abs(e.new_nodes + 1.0 - ideal), 1.0 + 1e-9) << ideal;
    }
  }
}

// -- Curves -------------------------------------------------------------------------------------

TEST(Discretize, NodesLieOnArcsEvenlySpacedInArcLength) {
  const Point centre{1, 2};
  const double radius = 3;
  const Domain d = circle(centre, radius);
  const Discretization result = discretize(d, count(400));
  expect_consistent(d, result);
  for (const BoundaryNode& node : result.nodes) {
    EXPECT_NEAR(distance(node.position, centre), radius, 1e-12 * radius);
  }
  for (EdgeId e = 0; e < 4; ++e) {
    EXPECT_EQ(result.edges[e].new_nodes, 100u);
    const Curve curve = d.curve(e);
    const double expected = curve.length() / 101;
    EXPECT_NEAR(curve.length(), kPi / 2 * radius, 1e-13);
    for (std::uint32_t j = result.edges[e].first_segment; j <= result.edges[e].first_segment + 100;
         ++j) {
      const BoundarySegment& s = result.segments[j];
      EXPECT_NEAR(curve.length(s.s_first, s.s_second), expected, 1e-12 * expected);
    }
  }
}

// Arc length of y = x (2 - x) from x to 2, in closed form (substituting v = 2 - 2t).
double parabola_length_to_end(double x) {
  const auto primitive = [](double v) { return 0.5 * (v * std::sqrt(1 + v * v) + std::asinh(v)); };
  return 0.5 * (primitive(2.0 - 2.0 * x) - primitive(-2.0));
}

TEST(Discretize, NodesLieOnASplineEvenlySpacedInArcLength) {
  const Domain d = parabola_domain();
  DiscretizeOptions options = count(300);
  options.max_turn_degrees = 0;
  const Discretization result = discretize(d, options);
  expect_consistent(d, result);
  const EdgeDiscretization& spline = result.edges[1];
  ASSERT_GT(spline.new_nodes, 100u);
  const double total = parabola_length_to_end(0.0);
  EXPECT_NEAR(spline.length, total, 1e-13 * total);
  const double step = total / (spline.new_nodes + 1);
  for (std::uint32_t k = 0; k < spline.new_nodes; ++k) {
    const Point p = result.nodes[spline.first_node + k].position;
    EXPECT_NEAR(p.y, p.x * (2 - p.x), 1e-14);
    // The spline runs from (2, 0) to (0, 0): node k is (k + 1) steps from (2, 0).
    EXPECT_NEAR(parabola_length_to_end(p.x), (k + 1) * step, 1e-12 * total);
  }
}

TEST(Discretize, NodesLieOnAnEllipseAndGradeByArcLength) {
  Domain d = half_ellipse();
  d.vertices[1].weight = 2.0;  // the ellipse edge runs from weight 2 to weight 1
  DiscretizeOptions options = count(80);
  const Discretization result = discretize(d, options);
  expect_consistent(d, result);
  const EdgeDiscretization& arc = result.edges[1];
  const Curve curve = d.curve(1);
  std::vector<double> lengths;
  for (std::uint32_t j = 0; j <= arc.new_nodes; ++j) {
    const BoundarySegment& s = result.segments[arc.first_segment + j];
    lengths.push_back(curve.length(s.s_first, s.s_second));
    const Point p = result.nodes[s.second].position;
    EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y, 1.0, 1e-13);
  }
  const double q = std::pow(2.0, 1.0 / arc.new_nodes);
  for (std::size_t j = 1; j < lengths.size(); ++j) {
    EXPECT_NEAR(lengths[j] / lengths[j - 1], q, 1e-11);
  }
  EXPECT_NEAR(std::accumulate(lengths.begin(), lengths.end(), 0.0), arc.length, 1e-12);
}

// -- Curvature minimum --------------------------------------------------------------------------

double turn_of(const Discretization& result, const BoundarySegment& s, Point centre) {
  const Point a = result.nodes[s.first].position;
  const Point b = result.nodes[s.second].position;
  const double cross = (a.x - centre.x) * (b.y - centre.y) - (a.y - centre.y) * (b.x - centre.x);
  const double dot = (a.x - centre.x) * (b.x - centre.x) + (a.y - centre.y) * (b.y - centre.y);
  return std::atan2(cross, dot) * 180 / kPi;
}

TEST(Discretize, CircleIsNotATriangle) {
  const Domain d = circle({0, 0}, 1);
  DiscretizeOptions coarse;
  coarse.size = 100.0;  // the size alone would keep every arc whole
  const Discretization result = discretize(d, coarse);
  EXPECT_EQ(result.segments.size(), 24u);  // 90 / 15 sub-edges per quarter
  for (const BoundarySegment& s : result.segments) {
    EXPECT_NEAR(turn_of(result, s, {0, 0}), 15.0, 1e-12);
  }
  EXPECT_NEAR(result.edges[0].turning, kPi / 2, 1e-15);
  EXPECT_EQ(result.edges[0].minimum_nodes, 5u);
  coarse.max_turn_degrees = 10.0;
  EXPECT_EQ(discretize(d, coarse).segments.size(), 36u);
  coarse.max_turn_degrees = 0.0;
  EXPECT_EQ(discretize(d, coarse).segments.size(), 4u);
}

TEST(Discretize, TurningMinimumHoldsOnGradedArcs) {
  const Domain d = circle({0, 0}, 1, {1, 5, 1, 5});
  DiscretizeOptions coarse;
  coarse.size = 100.0;
  const Discretization result = discretize(d, coarse);
  double largest = 0;
  for (const BoundarySegment& s : result.segments) {
    largest = std::max(largest, std::abs(turn_of(result, s, {0, 0})));
  }
  EXPECT_LE(largest, 15.0 + 1e-9);
  EXPECT_GT(largest, 12.0);  // and the count is not wasteful
}

TEST(Discretize, CountModeServesTheMinimumFirst) {
  // A 10 x 10 square with one corner rounded by a quarter circle of radius 0.1: by length the
  // arc would get no node, by the turning minimum it gets 5.
  Domain d;
  d.add_vertex({0, 0});
  d.add_vertex({10, 0});
  d.add_vertex({10, 9.9});
  d.add_vertex({9.9, 10});
  d.add_vertex({0, 10});
  for (VertexId v = 0; v < 5; ++v) {
    d.add_edge(v, (v + 1) % 5,
               v == 2 ? EdgeShape{CircularArcShape{std::tan(kPi / 8)}} : StraightShape{});
  }
  const Discretization result = discretize(d, count(100));
  expect_consistent(d, result);
  EXPECT_EQ(result.nodes.size(), 105u);
  EXPECT_EQ(result.edges[2].minimum_nodes, 5u);
  EXPECT_EQ(result.edges[2].new_nodes, 5u);
  EXPECT_EQ(result.edges[0].new_nodes, result.edges[4].new_nodes);
  EXPECT_TRUE(result.diagnostics.empty());
  // Fewer nodes than the minimums need: the count wins, with a warning.
  const Discretization few = discretize(circle({0, 0}, 1), count(10));
  EXPECT_EQ(few.nodes.size(), 14u);
  ASSERT_EQ(few.diagnostics.size(), 1u);
  EXPECT_EQ(few.diagnostics[0].level, Diagnostic::Level::kWarning);
  EXPECT_NE(few.diagnostics[0].message.find("need 20"), std::string::npos)
      << few.diagnostics[0].message;
}

TEST(Discretize, SplineTurningIsMeasured) {
  const Domain d = parabola_domain();
  DiscretizeOptions options;
  options.size = 100.0;
  const Discretization result = discretize(d, options);
  // The tangent of y = x (2 - x) turns from slope 2 to slope -2.
  EXPECT_NEAR(result.edges[1].turning, 2 * std::atan(2.0), 1e-9);
  EXPECT_EQ(result.edges[1].new_nodes, 8u);  // ceil(126.87 / 15) - 1
}

// -- Chord deviation ----------------------------------------------------------------------------

TEST(Discretize, ChordDeviationOfArcsMatchesTheClosedForm) {
  const double radius = 2;
  const Domain d = circle({0, 0}, radius);
  const Discretization result = discretize(d, count(36));
  const double sweep = kPi / 2 / 10;
  EXPECT_NEAR(result.max_chord_deviation, radius * (1 - std::cos(sweep / 2)), 1e-12);
  EXPECT_EQ(discretize(unit_square(), count(7)).max_chord_deviation, 0.0);
}

TEST(Discretize, ChordDeviationOfASplineMatchesDenseSampling) {
  const Domain d = parabola_domain();
  const Discretization result = discretize(d, count(10));
  const Curve curve = d.curve(1);
  double sampled = 0;
  for (std::uint32_t j = 0; j <= result.edges[1].new_nodes; ++j) {
    const BoundarySegment& s = result.segments[result.edges[1].first_segment + j];
    const Point a = curve.point(s.s_first);
    const Point b = curve.point(s.s_second);
    for (int i = 1; i < 2000; ++i) {
      const Point p = curve.point(s.s_first + (s.s_second - s.s_first) * i / 2000.0);
      const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      sampled = std::max(sampled, std::abs(cross) / distance(a, b));
    }
  }
  EXPECT_GE(result.max_chord_deviation, sampled * (1 - 1e-12));
  EXPECT_LE(result.max_chord_deviation, sampled * (1 + 1e-5));
  EXPECT_EQ(result.max_chord_deviation_edge, 1u);
  EXPECT_EQ(result.edges[0].chord_deviation, 0.0);
}

TEST(Discretize, ChordBoundAddsNodesWhereNeeded) {
  const double radius = 1;
  const Domain d = circle({0, 0}, radius);
  DiscretizeOptions options;
  options.size = 100.0;
  options.max_chord_deviation = 1e-4;
  const Discretization result = discretize(d, options);
  EXPECT_LE(result.max_chord_deviation, 1e-4);
  const double widest = 2 * std::acos(1 - 1e-4 / radius);
  const double smallest = std::ceil(kPi / 2 / widest);
  for (const EdgeDiscretization& e : result.edges) {
    EXPECT_GE(e.new_nodes + 1.0, smallest);
    EXPECT_LE(e.new_nodes + 1.0, smallest * 1.05 + 1);
  }
  const Discretization spline = discretize(parabola_domain(), options);
  EXPECT_LE(spline.max_chord_deviation, 1e-4);
  EXPECT_TRUE(spline.diagnostics.empty());
  // An exact count too small for the bound: the count wins and both facts are reported.
  options.size.reset();
  options.boundary_nodes = 30;
  const Discretization few = discretize(d, options);
  EXPECT_EQ(few.nodes.size(), 34u);
  EXPECT_GT(few.max_chord_deviation, 1e-4);
  ASSERT_EQ(few.diagnostics.size(), 2u);
  EXPECT_NE(few.diagnostics[1].message.find("exceeds max_chord_deviation"), std::string::npos);
}

// -- Size and default modes ---------------------------------------------------------------------

TEST(Discretize, SizeModeUsesWeightedLength) {
  DiscretizeOptions options;
  options.size = 0.04;
  const Discretization plain = discretize(unit_square(), options);
  EXPECT_EQ(plain.mode, DiscretizeMode::kSize);
  EXPECT_EQ(plain.nodes.size(), 100u);
  const Discretization heavy = discretize(unit_square(2, 2, 2, 2), options);
  EXPECT_EQ(heavy.nodes.size(), 200u);
  options.size = 0.3;  // ceil(1 / 0.3) = 4 sub-edges per side
  EXPECT_EQ(discretize(unit_square(), options).nodes.size(), 16u);
}

TEST(Discretize, DefaultSizeFollowsExtentAndShortestEdge) {
  const Discretization square = discretize(unit_square());
  EXPECT_EQ(square.mode, DiscretizeMode::kDefaultSize);
  EXPECT_DOUBLE_EQ(square.size, 0.05);
  EXPECT_EQ(square.nodes.size(), 80u);
  ASSERT_EQ(square.diagnostics.size(), 1u);
  EXPECT_EQ(square.diagnostics[0].level, Diagnostic::Level::kNote);
  // A 10 x 0.2 strip: its short sides set the size.
  Domain strip;
  strip.add_vertex({0, 0});
  strip.add_vertex({10, 0});
  strip.add_vertex({10, 0.2});
  strip.add_vertex({0, 0.2});
  for (VertexId v = 0; v < 4; ++v) strip.add_edge(v, (v + 1) % 4);
  const Discretization thin = discretize(strip);
  EXPECT_DOUBLE_EQ(thin.size, 0.2);
  EXPECT_EQ(thin.edges[0].new_nodes, 49u);
  EXPECT_EQ(thin.edges[1].new_nodes, 0u);
  // A tiny feature does not refine the whole boundary below a 200th of the extent.
  strip.vertices[2].position = {10, 1e-6};
  strip.vertices[3].position = {0, 1e-6};
  EXPECT_DOUBLE_EQ(discretize(strip).size, 10.0 / 200);
}

// -- Faces, isolated vertices -------------------------------------------------------------------

TEST(Discretize, EdgesInsideAHoleAreNotDiscretisedAndIsolatedVerticesAreNodes) {
  Domain d;
  for (const Point p : {Point{0, 0}, Point{4, 0}, Point{4, 4}, Point{0, 4}}) d.add_vertex(p);
  for (const Point p : {Point{1, 1}, Point{1, 3}, Point{3, 3}, Point{3, 1}}) d.add_vertex(p);
  for (VertexId v = 0; v < 4; ++v) d.add_edge(v, (v + 1) % 4);
  for (VertexId v = 0; v < 4; ++v) d.add_edge(4 + v, 4 + (v + 1) % 4);  // clockwise: a hole
  const VertexId a = d.add_vertex({1.5, 2});
  const VertexId b = d.add_vertex({2.5, 2});
  const EdgeId inside = d.add_edge(a, b, StraightShape{}, FilledSide::kUnspecified);
  const VertexId lonely = d.add_vertex({0.5, 0.5}, 2.0);
  const Discretization result = discretize(d, count(30));
  expect_consistent(d, result);
  EXPECT_EQ(result.nodes.size(), d.vertices.size() + 30);
  EXPECT_FALSE(result.edges[inside].discretized);
  EXPECT_EQ(result.segments.size(), 8u + 30u);
  EXPECT_EQ(result.nodes[lonely].position, (Point{0.5, 0.5}));
  EXPECT_EQ(result.nodes[lonely].weight, 2.0);
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].level, Diagnostic::Level::kNote);
}

// -- Chords that keep the faces ------------------------------------------------------------------

// Twice the signed area enclosed by the chords of every segment.
double doubled_chord_area(const Discretization& result) {
  double total = 0.0;
  for (const BoundarySegment& s : result.segments) {
    const Point a = result.nodes[s.first].position;
    const Point b = result.nodes[s.second].position;
    total += a.x * b.y - a.y * b.x;
  }
  return total;
}

TEST(Discretize, ArcAroundOtherVerticesGetsNodesUntilItsChordsKeepTheFace) {
  // A half circle from (3, -3) back to (0, 0) around the vertices (1, 0) and (2, 0) of the
  // other edges: the face is counter-clockwise, but the single chord that the size and the
  // turning bound allow would leave both vertices outside it and run the loop clockwise.
  Domain d;
  for (const Point p : {Point{0, 0}, Point{1, 0}, Point{2, 0}, Point{3, -3}}) d.add_vertex(p);
  for (VertexId v = 0; v < 3; ++v) d.add_edge(v, v + 1);
  const EdgeId arc = d.add_edge(3, 0, CircularArcShape{1.0});
  DiscretizeOptions coarse;
  coarse.size = 100.0;
  coarse.max_turn_degrees = 180.0;
  const Discretization result = discretize(d, coarse);
  expect_consistent(d, result);
  EXPECT_GE(result.edges[arc].new_nodes, 1u);
  EXPECT_GT(doubled_chord_area(result), 0.0);
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_NE(result.diagnostics[0].message.find("edge 3"), std::string::npos)
      << result.diagnostics[0].message;
}

// The closed chords of two segments have a point in common other than a shared end node, or a
// node lies on a chord it does not end: the chords then bound other faces than the edges.
bool chords_touch(const Discretization& result, const BoundarySegment& s,
                  const BoundarySegment& t) {
  const auto position = [&](std::uint32_t node) { return result.nodes[node].position; };
  const auto on = [&](std::uint32_t node, const BoundarySegment& chord) {
    const Point p = position(node);
    const Point a = position(chord.first);
    const Point b = position(chord.second);
    return node != chord.first && node != chord.second && orient2d(a, b, p) == Sign::kZero &&
           std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
           p.y <= std::max(a.y, b.y);
  };
  if (on(t.first, s) || on(t.second, s) || on(s.first, t) || on(s.second, t)) return true;
  const bool shared =
      s.first == t.first || s.first == t.second || s.second == t.first || s.second == t.second;
  if (shared) return false;
  const auto side = [&](const BoundarySegment& chord, std::uint32_t node) {
    return static_cast<int>(
        orient2d(position(chord.first), position(chord.second), position(node)));
  };
  return side(s, t.first) * side(s, t.second) < 0 && side(t, s.first) * side(t, s.second) < 0;
}

// A quadrilateral whose vertex (x + 1 ulp, 0) lies just right of the vertical edge from (x, 1)
// down to (x, -2), x = offset - 1.5: the face holds a sliver an ulp wide between that edge and
// the edge from the vertex up to (x, 1). Nodes on the slanted edge, rounded to doubles,
// land on the vertical line, on the vertical edge's nodes and chords.
Domain near_overlapping_edges(double offset) {
  const double x = offset - 1.5;
  const double off = std::nextafter(x, 1e300);
  Domain d;
  const VertexId low = d.add_vertex({x, -2});
  const VertexId right = d.add_vertex({offset + 1, -2});
  const VertexId sliver = d.add_vertex({off, 0});
  const VertexId high = d.add_vertex({x, 1});
  d.add_edge(low, right);
  d.add_edge(right, sliver);
  d.add_edge(sliver, high);
  d.add_edge(high, low);
  return d;
}

TEST(Discretize, StraightEdgesWithinUlpsOfEachOtherKeepTheirChordsApart) {
  for (const double offset : {0.0, 1e6}) {
    const Domain d = near_overlapping_edges(offset);
    for (const bool by_count : {false, true}) {
      DiscretizeOptions options;
      if (by_count) {
        options.boundary_nodes = 40;
      } else {
        options.size = 0.2;
      }
      const Discretization result = discretize(d, options);
      expect_consistent(d, result);
      if (by_count) {
        EXPECT_EQ(result.nodes.size(), d.vertices.size() + 40);
      }
      // At 0 the vertical edge's nodes are exact and it keeps them: only the slanted one is
      // thinned. At 1e6 the interpolation rounds them too.
      if (offset == 0.0) {
        EXPECT_GE(result.edges[3].new_nodes, 10u);
        EXPECT_LT(result.edges[2].new_nodes, 3u);
      }
      for (std::size_t i = 0; i < result.segments.size(); ++i) {
        for (std::size_t j = i + 1; j < result.segments.size(); ++j) {
          EXPECT_FALSE(chords_touch(result, result.segments[i], result.segments[j]))
              << "offset " << offset << ", segments " << i << " and " << j;
        }
      }
    }
  }
}

// A star polygon of `corners` vertices, alternately on the circle of radius 1 and of radius
// `inner` around `centre`: its sides converge on the centre, so the boxes of their sub-edges
// there each meet those of most other sides.
Domain star_polygon(std::size_t corners, double inner, Point centre = {0, 0}) {
  Domain d;
  for (std::size_t i = 0; i < corners; ++i) {
    const double a = 2 * kPi * static_cast<double>(i) / static_cast<double>(corners);
    const double r = i % 2 == 0 ? 1.0 : inner;
    d.add_vertex({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
  }
  const auto first = static_cast<VertexId>(d.vertices.size() - corners);
  for (std::size_t i = 0; i < corners; ++i) {
    d.add_edge(first + static_cast<VertexId>(i), first + static_cast<VertexId>((i + 1) % corners));
  }
  return d;
}

// Every straight edge of `d` split into `sub_edges` at its rounded points, each coordinate of a
// new node then moved by up to `ulps` ulps at random where it still advances along the edge's
// main axis: chords that stray onto their neighbours' where edges run within ulps of each
// other. A curved edge keeps its single chord.
Discretization nudged_discretization(const Domain& d, std::uint32_t sub_edges, int ulps,
                                     std::mt19937_64& rng) {
  Discretization result;
  for (VertexId v = 0; v < d.vertices.size(); ++v) {
    result.nodes.push_back({d.vertices[v].position, d.vertices[v].weight, v, kInvalid, 0.0});
  }
  result.edges.resize(d.edges.size());
  std::uniform_int_distribution<int> step(-ulps, ulps);
  const auto nudge = [&](double x) {
    const int k = step(rng);
    for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, k > 0 ? 1e300 : -1e300);
    return x;
  };
  for (EdgeId e = 0; e < d.edges.size(); ++e) {
    const Curve curve = d.curve(e);
    const Point from = curve.start();
    const Point to = curve.end();
    const bool along_x = std::abs(to.x - from.x) >= std::abs(to.y - from.y);
    const double direction = (along_x ? to.x - from.x : to.y - from.y) > 0 ? 1.0 : -1.0;
    const auto ahead = [&](Point p, Point q) {
      return direction * ((along_x ? q.x : q.y) - (along_x ? p.x : p.y)) > 0;
    };
    const std::uint32_t count = curve.is_straight() ? sub_edges : 1;
    EdgeDiscretization& record = result.edges[e];
    record.discretized = true;
    record.new_nodes = count - 1;
    record.first_node = static_cast<std::uint32_t>(result.nodes.size());
    record.first_segment = static_cast<std::uint32_t>(result.segments.size());
    std::uint32_t previous = d.edges[e].first;
    double previous_s = 0.0;
    for (std::uint32_t k = 1; k <= count; ++k) {
      const double s = static_cast<double>(k) / count;
      std::uint32_t node = d.edges[e].second;
      if (k < count) {
        const Point exact = curve.point(s);
        const Point next = curve.point(static_cast<double>(k + 1) / count);
        const Point moved{nudge(exact.x), nudge(exact.y)};
        const Point before = result.nodes[previous].position;
        const Point p = ahead(before, moved) && ahead(moved, next) ? moved : exact;
        EXPECT_TRUE(ahead(before, p) && ahead(p, next)) << "edge " << e << " node " << k;
        node = static_cast<std::uint32_t>(result.nodes.size());
        result.nodes.push_back({p, 1.0, kInvalid, e, s});
      }
      result.segments.push_back({previous, node, e, previous_s, s});
      previous = node;
      previous_s = s;
    }
  }
  return result;
}

// A triangle with a corner of `angle` radians at `apex`, its sides 1 and 0.75 long. With the
// apex at (1, 1), the two sides there lie within an ulp of each other up to about 2e-16 / angle
// from it, and for an angle well above 1e-14 apart by far more than an ulp elsewhere.
Domain needle(Point apex, double angle) {
  Domain d;
  d.add_vertex(apex);
  d.add_vertex({apex.x + 1, apex.y});
  d.add_vertex({apex.x + 0.75, apex.y + 0.75 * angle});
  for (VertexId v = 0; v < 3; ++v) d.add_edge(v, (v + 1) % 3);
  return d;
}

// A triangle with slanted sides and an isolated vertex an ulp above the midpoint of its first
// side.
Domain triangle_with_a_vertex_off_a_side() {
  Domain d;
  d.add_vertex({0, 0});
  d.add_vertex({3, 1});
  d.add_vertex({1, 3});
  for (VertexId v = 0; v < 3; ++v) d.add_edge(v, (v + 1) % 3);
  d.add_vertex({1.5, std::nextafter(0.5, 1.0)});
  return d;
}

// A triangle with slanted sides and an arc beside its first side between the same vertices:
// with one sub-edge, the arc's chord lies on that side.
Domain triangle_with_a_lens() {
  Domain d;
  d.add_vertex({0, 0});
  d.add_vertex({3, 1});
  d.add_vertex({1, 3});
  for (VertexId v = 0; v < 3; ++v) d.add_edge(v, (v + 1) % 3);
  d.add_edge(1, 0, CircularArcShape{0.2});
  return d;
}

TEST(Discretize, StripsShownClearWithoutTheDescentNameTheSameEdges) {
  // The descent of the box trees stops at once with no pair to spare, so the strips are shown
  // clear by the queries along the chords, or the descent runs after all: either way the edges
  // named must be those of the full descent, on nudged nodes that cross and touch chords of
  // other edges (a vertex an ulp off an edge, or of a needle that close to the other side) and
  // of an adjacent edge only (a needle whose far corners lie well apart), or meet a node that
  // ends no segment or an arc's chord, and on clean discretisations of a star.
  struct Case {
    Domain domain;
    std::uint32_t most_sub_edges;
    bool clean;
  };
  const std::vector<Case> cases = {{near_overlapping_edges(0.0), 12, false},
                                   {near_overlapping_edges(1e6), 12, false},
                                   {needle({1, 1}, 1e-15), 12, false},
                                   {needle({1, 1}, 1e-12), 20000, false},
                                   {triangle_with_a_vertex_off_a_side(), 12, false},
                                   {triangle_with_a_lens(), 12, false},
                                   {star_polygon(40, 1e-3), 12, true}};
  std::mt19937_64 rng(20251223);
  for (const Case& c : cases) {
    std::size_t named = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const auto sub_edges = static_cast<std::uint32_t>(
          std::uniform_int_distribution<std::uint32_t>(1, c.most_sub_edges)(rng));
      const Discretization result = nudged_discretization(c.domain, sub_edges, trial % 4, rng);
      const std::vector<EdgeId> full = detail::edges_with_unfaithful_chords(
          c.domain, result, std::numeric_limits<std::size_t>::max());
      EXPECT_EQ(detail::edges_with_unfaithful_chords(c.domain, result, 0), full)
          << c.domain.vertices[0].position.x << ", trial " << trial;
      if (!full.empty()) ++named;
    }
    if (c.clean) {
      EXPECT_EQ(named, 0u);
    } else {
      EXPECT_GT(named, 0u) << c.domain.vertices[0].position.x;
    }
  }
}

TEST(Discretize, NearOverlappingEdgesBesideAStarAreStillThinned) {
  // The star's sides come first and use up the descent's pairs before it reaches the
  // near-overlapping edges, which must still lose the nodes that would land on the vertical
  // edge's chords.
  Domain d = star_polygon(2000, 0.01, {10, 0});
  const std::size_t star_edges = d.edges.size();
  const Domain sliver = near_overlapping_edges(0.0);
  const auto offset = static_cast<VertexId>(d.vertices.size());
  for (const DomainVertex& v : sliver.vertices) d.add_vertex(v.position);
  for (const DomainEdge& e : sliver.edges) d.add_edge(offset + e.first, offset + e.second);
  DiscretizeOptions options;
  options.size = 0.2;
  const Discretization result = discretize(d, options);
  expect_consistent(d, result);
  for (EdgeId e = 0; e < star_edges; ++e) EXPECT_EQ(result.edges[e].new_nodes, 4u) << e;
  EXPECT_GE(result.edges[star_edges + 3].new_nodes, 10u);
  EXPECT_LT(result.edges[star_edges + 2].new_nodes, 3u);
  const std::uint32_t first = result.edges[star_edges].first_segment;
  for (std::uint32_t i = first; i < result.segments.size(); ++i) {
    for (std::uint32_t j = i + 1; j < result.segments.size(); ++j) {
      EXPECT_FALSE(chords_touch(result, result.segments[i], result.segments[j]))
          << "segments " << i << " and " << j;
    }
  }
}

TEST(Discretize, NodesRoundedOntoTheFarVertexAreRefused) {
  // Near 1e6 the two slanted sides are within rounding of the vertices an ulp apart at the top
  // left, so they keep no new node; the two requested nodes go to the side an ulp long, where
  // they would round onto its end vertices (the weight only makes the allocation reach it).
  const double top = 1000128.0;
  Domain d;
  const VertexId below = d.add_vertex({999872.0, std::nextafter(top, 0.0)});
  const VertexId right = d.add_vertex({1000064.0, 999872.0});
  const VertexId above = d.add_vertex({999872.0, top}, 2.0);
  d.add_edge(below, right, StraightShape{}, FilledSide::kUnspecified);
  d.add_edge(right, above, StraightShape{}, FilledSide::kUnspecified);
  d.add_edge(above, below, StraightShape{}, FilledSide::kUnspecified);
  EXPECT_EQ(error_of(d, count(2)), ErrorCode::kDegenerate);
  const Discretization result = discretize(d, count(0));
  expect_consistent(d, result);
}

TEST(Discretize, NodesOfAnEdgeAFewUlpsLongMustAdvanceAlongIt) {
  // A sliver near (-7.5, -7.5): its first side is three ulps long, and the other two run within
  // rounding of each other, so the four requested nodes all go to the short side. There,
  // rounded, they came out out of order, one on the side's first vertex and two on one point.
  Domain d;
  const VertexId a = d.add_vertex({-7.5, -7.5});
  const VertexId b = d.add_vertex({-7.5, -7.499999999999997}, 0.5);
  const VertexId c = d.add_vertex({-7.500000000000003, -7.4999847412109375}, 2.0);
  d.add_edge(a, b, StraightShape{}, FilledSide::kUnspecified);
  d.add_edge(b, c, StraightShape{}, FilledSide::kUnspecified);
  d.add_edge(c, a, StraightShape{}, FilledSide::kUnspecified);
  EXPECT_EQ(error_of(d, count(4)), ErrorCode::kDegenerate);
  for (std::size_t nodes = 0; nodes <= 4; ++nodes) {
    try {
      expect_consistent(d, discretize(d, count(nodes)));
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kDegenerate) << nodes << " nodes: " << e.what();
    }
  }
}

TEST(Discretize, LensArcGetsANodeEvenWhenTheCountGivesItNone) {
  // A 10 x 10 square with a lens-shaped hole: a straight edge and an arc between the same two
  // vertices. One node would go to a long side of the square, leaving the arc's chord on top of
  // the straight edge; the count is met by putting it on the arc instead.
  Domain d;
  for (const Point p : {Point{0, 0}, Point{10, 0}, Point{10, 10}, Point{0, 10}}) d.add_vertex(p);
  for (VertexId v = 0; v < 4; ++v) d.add_edge(v, (v + 1) % 4);
  const VertexId left = d.add_vertex({4, 5});
  const VertexId right = d.add_vertex({6, 5});
  const EdgeId arc = d.add_edge(left, right, CircularArcShape{-0.5});
  d.add_edge(right, left);
  DiscretizeOptions one = count(1);
  one.max_turn_degrees = 0.0;
  const Discretization result = discretize(d, one);
  expect_consistent(d, result);
  EXPECT_EQ(result.nodes.size(), d.vertices.size() + 1);
  EXPECT_EQ(result.edges[arc].new_nodes, 1u);
  // With no node to give, the lens cannot be kept.
  DiscretizeOptions none = count(0);
  none.max_turn_degrees = 0.0;
  try {
    (void)discretize(d, none);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("edge 4"), std::string::npos) << e.what();
  }
}

// -- Options and limits -------------------------------------------------------------------------

TEST(Discretize, RejectsBadOptions) {
  const Domain d = unit_square();
  for (const double size : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    DiscretizeOptions options;
    options.size = size;
    EXPECT_EQ(error_of(d, options), ErrorCode::kInvalidInput) << size;
  }
  DiscretizeOptions both = count(3);
  both.size = 0.1;
  EXPECT_EQ(error_of(d, both), ErrorCode::kInvalidInput);
  for (const double turn : {-1.0, 181.0, std::nan("")}) {
    DiscretizeOptions options;
    options.max_turn_degrees = turn;
    EXPECT_EQ(error_of(d, options), ErrorCode::kInvalidInput) << turn;
  }
  DiscretizeOptions chord;
  chord.max_chord_deviation = 0.0;
  EXPECT_EQ(error_of(d, chord), ErrorCode::kInvalidInput);
  chord.max_chord_deviation = 1e-14;  // below what doubles resolve on a curve of length ~1.6
  EXPECT_EQ(error_of(circle({0, 0}, 1), chord), ErrorCode::kInvalidInput);
  DiscretizeOptions huge_limit;
  huge_limit.max_nodes = std::size_t{1} << 40;
  EXPECT_EQ(error_of(d, huge_limit), ErrorCode::kInvalidInput);
}

TEST(Discretize, RejectsBadInputs) {
  Domain d = unit_square();
  const Subdivision faces = compute_subdivision(d);
  d.vertices[2].weight = 0.0;
  EXPECT_THROW((void)discretize(d, faces, count(4)), Error);
  d.vertices[2].weight = 1.0;
  d.add_vertex({5, 5});
  d.add_vertex({6, 5});
  d.add_edge(4, 5);
  try {
    (void)discretize(d, faces, count(4));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
  }
  Domain lonely;
  lonely.add_vertex({0, 0});
  EXPECT_EQ(error_of(lonely, count(3)), ErrorCode::kInvalidInput);
  EXPECT_EQ(discretize(lonely, count(0)).nodes.size(), 1u);
}

TEST(Discretize, RefusesHugeRequestsBeforeAllocating) {
  const Domain d = unit_square();
  const double start = testing::thread_cpu_seconds();
  try {
    (void)discretize(d, count(1'000'000'000));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kLimitReached);
    EXPECT_NE(std::string(e.what()).find("1000000000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("50000000"), std::string::npos) << e.what();
  }
  DiscretizeOptions tiny;
  tiny.size = 1e-12;
  EXPECT_EQ(error_of(d, tiny), ErrorCode::kLimitReached);
  DiscretizeOptions limited = count(100);
  limited.max_nodes = 103;
  EXPECT_EQ(error_of(d, limited), ErrorCode::kLimitReached);
  limited.max_nodes = 104;
  EXPECT_EQ(discretize(d, limited).nodes.size(), 104u);
  DiscretizeOptions fine_circle;
  fine_circle.max_turn_degrees = 1e-6;
  fine_circle.max_nodes = 1000;
  EXPECT_EQ(error_of(circle({0, 0}, 1), fine_circle), ErrorCode::kLimitReached);
  EXPECT_LT(testing::thread_cpu_seconds() - start, 0.5);
}

// -- Speed --------------------------------------------------------------------------------------

// Timings are asserted in optimised builds without AddressSanitizer only.
constexpr bool kSanitized = testing::kAddressSanitizer;
#ifdef __OPTIMIZE__
constexpr bool kOptimized = true;
#else
constexpr bool kOptimized = false;
#endif

double seconds_for(const Domain& d, const DiscretizeOptions& options, std::size_t expected) {
  const Subdivision faces = compute_subdivision(d);
  const double start = testing::thread_cpu_seconds();
  const Discretization result = discretize(d, faces, options);
  const double seconds = testing::thread_cpu_seconds() - start;
  EXPECT_EQ(result.nodes.size(), expected);
  return seconds;
}

TEST(Discretize, AMillionBoundaryNodesTakeWellUnderASecond) {
  const double square = seconds_for(unit_square(1, 2, 1, 3), count(1'000'000), 1'000'004);
  const double arcs = seconds_for(circle({0, 0}, 1), count(1'000'000), 1'000'004);
  Domain polygon;  // a 100000-gon with 10 new nodes per side
  for (int i = 0; i < 100000; ++i) {
    const double a = 2 * kPi * i / 100000;
    polygon.add_vertex({std::cos(a), std::sin(a)});
  }
  for (VertexId v = 0; v < 100000; ++v) polygon.add_edge(v, (v + 1) % 100000);
  const double many = seconds_for(polygon, count(1'000'000), 1'100'000);
  DiscretizeOptions spline_options = count(100'000);
  const double spline = seconds_for(parabola_domain(), spline_options, 100'002);
  std::printf(
      "1M nodes: square %.3f s, circle of arcs %.3f s, 100000-gon %.3f s; "
      "100k nodes on a spline %.3f s\n",
      square, arcs, many, spline);
  // Typically 0.15-0.25 s each (the first, which faults in fresh pages, up to twice that), the
  // arcs 0.4-0.5 s with the check that their chords keep the faces (a control hull per
  // sub-edge, and arrays of fresh pages that slow down most when another test runs beside), the
  // 100000-gon 0.3-0.5 s with the same check of its slanted sides (a strip per sub-edge whose
  // rounded nodes leave the line); the bounds leave room for a loaded machine.
  if (kOptimized && !kSanitized) {
    EXPECT_LT(square, 1.0);
    EXPECT_LT(arcs, 3.0);
    EXPECT_LT(many, 1.0);
  }
}

TEST(Discretize, StarOfTenThousandSidesTakesWellUnderASecond) {
  // Ten sub-edges on each side, all with strips (their rounded nodes leave the lines): 2.6 s
  // when every pair of boxes that meet was tested, typically 0.15 s now.
  const double seconds = seconds_for(star_polygon(10000, 0.01), {}, 100000);
  std::printf("star of 10000 sides, 90000 new nodes: %.3f s\n", seconds);
  if (kOptimized && !kSanitized) {
    EXPECT_LT(seconds, 1.0);
  }
}

}  // namespace
}  // namespace planemesh
