// The pipeline's observer and run limits: stage callbacks in the order generate() runs them,
// monotone progress, the same mesh with and without an observer, the node-count estimate and
// cap, and the time limit.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>
#include <vector>

#include "planemesh/io/domain_json.hpp"
#include "planemesh/pipeline.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

Domain example(const std::string& name) {
  return io::read_domain_json(testing::source_dir() / "examples" / name);
}

Domain fig1() {
  return example("fig1_complex_domain.json");
}

// A unit square: its area bound alone sets the node count.
Domain square() {
  Domain domain;
  const auto a = domain.add_vertex({0, 0});
  const auto b = domain.add_vertex({1, 0});
  const auto c = domain.add_vertex({1, 1});
  const auto d = domain.add_vertex({0, 1});
  domain.add_edge(a, b);
  domain.add_edge(b, c);
  domain.add_edge(c, d);
  domain.add_edge(d, a);
  return domain;
}

ErrorCode code_of(const Domain& domain, const MeshOptions& options, std::string& message) {
  try {
    (void)generate(domain, options);
  } catch (const Error& e) {
    message = e.what();
    return e.code();
  }
  return ErrorCode::kInternal;
}

TEST(Observer, StagesEndInPipelineOrderWithWhatExists) {
  MeshOptions options;
  std::vector<StageId> ids;
  std::vector<std::string> names;
  std::size_t delaunay_triangles = 0;
  options.observer.on_stage_end = [&](const StageSnapshot& s) {
    ids.push_back(s.id);
    names.push_back(s.report.stage);
    EXPECT_EQ(s.boundary_nodes != nullptr, s.id != StageId::kDomain);
    const bool triangulated = s.id >= StageId::kDelaunay && s.id <= StageId::kImprovement;
    EXPECT_EQ(s.triangulation != nullptr, triangulated) << s.report.stage;
    EXPECT_EQ(s.mesh != nullptr, s.id >= StageId::kRenumbering) << s.report.stage;
    if (s.triangulation) {
      EXPECT_EQ(s.triangulation->mesh.live_triangle_count(), s.report.triangles);
    }
    if (s.id == StageId::kDelaunay) delaunay_triangles = s.report.triangles;
    if (s.id == StageId::kBoundaryNodes) {
      EXPECT_EQ(s.boundary_nodes->nodes.size(), s.report.vertices);
    }
  };
  const MeshResult result = generate(fig1(), options);
  EXPECT_EQ(ids, (std::vector<StageId>{StageId::kDomain, StageId::kBoundaryNodes,
                                       StageId::kDelaunay, StageId::kRecovery, StageId::kRefinement,
                                       StageId::kObsoleteRemoved, StageId::kImprovement,
                                       StageId::kRenumbering}));
  ASSERT_EQ(names.size(), result.stages.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], result.stages[i].stage);
  EXPECT_GT(delaunay_triangles, 0u);

  ids.clear();
  options.refine.mode = RefineMode::kNone;
  options.order = 2;
  (void)generate(fig1(), options);
  EXPECT_EQ(ids,
            (std::vector<StageId>{StageId::kDomain, StageId::kBoundaryNodes, StageId::kDelaunay,
                                  StageId::kRecovery, StageId::kObsoleteRemoved,
                                  StageId::kRenumbering, StageId::kCurvilinear}));
}

TEST(Observer, ProgressIsMonotoneAndRefinementHasAnEstimate) {
  MeshOptions options;
  options.refine.max_area = 5e-6;  // about 120k nodes
  std::map<std::string, std::vector<StageProgress>> seen;
  std::vector<std::string> order;
  options.observer.on_progress = [&](const StageProgress& p) {
    const std::string stage(p.stage);
    if (order.empty() || order.back() != stage) order.push_back(stage);
    seen[stage].push_back(p);
  };
  const MeshResult result = generate(square(), options);
  EXPECT_EQ(order, (std::vector<std::string>{"refinement", "improvement"}));
  const auto& refinement = seen["refinement"];
  ASSERT_GT(refinement.size(), 10u);
  for (std::size_t i = 1; i < refinement.size(); ++i) {
    EXPECT_GT(refinement[i].done, refinement[i - 1].done);
    EXPECT_GE(refinement[i].nodes, refinement[i - 1].nodes);
    EXPECT_EQ(refinement[i].total, refinement[0].total);
  }
  EXPECT_EQ(refinement[0].unit, "nodes");
  // The estimate is the area over the bounds; the refinement makes about as many nodes.
  const double made =
      static_cast<double>(result.refinement.inserted_nodes + result.refinement.segment_splits);
  EXPECT_GT(static_cast<double>(refinement[0].total), 0.5 * made);
  EXPECT_LT(static_cast<double>(refinement[0].total), 2.0 * made);
  EXPECT_LE(refinement.back().done, static_cast<std::size_t>(made));

  const auto& improvement = seen["improvement"];
  // One report per sweep: 6 sweeps in each of the 3 default passes.
  ASSERT_EQ(improvement.size(), 18u);
  for (std::size_t i = 0; i < improvement.size(); ++i) {
    EXPECT_EQ(improvement[i].done, i + 1);
    EXPECT_EQ(improvement[i].total, 18u);
    EXPECT_EQ(improvement[i].pass, static_cast<int>(i / 6 + 1));
    EXPECT_EQ(improvement[i].passes, 3);
  }
}

TEST(Observer, MeshIsTheSameWithAndWithoutObserverAndLimits) {
  const MeshResult plain = generate(fig1());
  MeshOptions options;
  std::size_t calls = 0;
  options.observer.on_progress = [&](const StageProgress&) { ++calls; };
  options.observer.on_stage_end = [&](const StageSnapshot&) { ++calls; };
  options.limits.time_limit_seconds = 3600;
  options.limits.max_nodes = 1'000'000;
  const MeshResult observed = generate(fig1(), options);
  EXPECT_GT(calls, 0u);
  EXPECT_EQ(plain.mesh.points.size(), observed.mesh.points.size());
  EXPECT_TRUE(plain.mesh.points == observed.mesh.points);
  EXPECT_TRUE(plain.mesh.triangles == observed.mesh.triangles);
  EXPECT_TRUE(plain.mesh.triangle_regions == observed.mesh.triangle_regions);
}

TEST(Limits, EstimateAboveMaxNodesFailsBeforeRefining) {
  MeshOptions options;
  options.refine.max_area = 2e-6;
  options.limits.max_nodes = 20'000;
  bool refined = false;
  options.observer.on_stage_end = [&](const StageSnapshot& s) {
    refined |= s.id == StageId::kRefinement;
  };
  std::string message;
  EXPECT_EQ(code_of(square(), options, message), ErrorCode::kResourceLimit);
  EXPECT_NE(message.find("refinement would make about "), std::string::npos) << message;
  EXPECT_NE(message.find("limit of 20000 nodes"), std::string::npos) << message;
  EXPECT_FALSE(refined);
}

TEST(Limits, MaxNodesCapsRefinementWithAnError) {
  // Angles alone refine: no area bound, so no estimate, and the cap is what stops it.
  MeshOptions options;
  options.refine.size_from_boundary = false;
  const MeshResult full = generate(fig1(), options);
  const std::size_t cap = full.mesh.points.size() - 50;
  options.limits.max_nodes = cap;
  std::size_t most = 0;
  options.observer.on_progress = [&](const StageProgress& p) { most = std::max(most, p.nodes); };
  std::string message;
  EXPECT_EQ(code_of(fig1(), options, message), ErrorCode::kResourceLimit);
  EXPECT_NE(message.find("refinement reached the limit of " + std::to_string(cap) + " nodes"),
            std::string::npos)
      << message;
  // Where the nodes went: the face that took most of them.
  EXPECT_NE(message.find(" inner nodes went into face "), std::string::npos) << message;
  EXPECT_LE(most, cap);

  // max_inner_nodes is the paper's limit: it truncates with a warning instead.
  options.limits.max_nodes = std::numeric_limits<std::size_t>::max();
  options.refine.max_inner_nodes = 10;
  const MeshResult truncated = generate(fig1(), options);
  EXPECT_TRUE(truncated.refinement.node_limit_reached);
}

// A strip 1 long and 1e-5 wide: the estimate counts about 25,000 nodes for the gap between
// its long sides (edges 0 and 2), which mesh in about 200,000, so only the check while
// refinement runs stops it.
Domain strip() {
  Domain domain;
  const auto a = domain.add_vertex({0, 0});
  const auto b = domain.add_vertex({1, 0});
  const auto c = domain.add_vertex({1, 1e-5});
  const auto d = domain.add_vertex({0, 1e-5});
  domain.add_edge(a, b);
  domain.add_edge(b, c);
  domain.add_edge(c, d);
  domain.add_edge(d, a);
  return domain;
}

TEST(Limits, MemoryBudgetStopsRefinementWhileItRuns) {
  // The budget is a few times this process's resident set; AddressSanitizer's shadow memory
  // could exceed it before refinement starts.
  if (testing::kAddressSanitizer)
    GTEST_SKIP() << "AddressSanitizer's shadow memory counts in the resident set";
  MeshOptions options;
  options.limits.max_memory_bytes = std::size_t{24} << 20;
  bool refined = false;
  std::size_t estimate = 0;
  options.observer.on_progress = [&](const StageProgress& p) {
    if (p.stage == "refinement") estimate = p.total;
  };
  options.observer.on_stage_end = [&](const StageSnapshot& s) {
    refined |= s.id == StageId::kRefinement;
  };
  std::string message;
  EXPECT_EQ(code_of(strip(), options, message), ErrorCode::kResourceLimit);
  EXPECT_FALSE(refined);
  EXPECT_GT(estimate, 0u);
  EXPECT_LT(estimate * SizeEstimate::kBytesPerNode, options.limits.max_memory_bytes);
  EXPECT_NE(message.find("refinement stopped: "), std::string::npos) << message;
  EXPECT_NE(message.find("more than the 24 MiB memory limit"), std::string::npos) << message;
  // The long sides are the edges it names first.
  EXPECT_TRUE(std::regex_search(
      message, std::regex("split most are edge (0|2) with [0-9]+ splits, edge (0|2) with")))
      << message;

  // Without a budget of its own the run is bounded by the machine's memory, which this domain
  // does not reach: it meshes.
  options.limits.max_memory_bytes = 0;
  EXPECT_NO_THROW((void)generate(strip(), options));
}

TEST(Limits, GapBeyondTheDefaultNodeBoundIsRefusedBeforeRefining) {
  // 1e-12 wide: the angle bound asks for about 10^11 nodes.
  Domain domain = strip();
  domain.vertices[2].position.y = domain.vertices[3].position.y = 1e-12;
  MeshOptions options;
  std::string message;
  EXPECT_EQ(code_of(domain, options, message), ErrorCode::kResourceLimit);
  EXPECT_NE(message.find("refinement would make about "), std::string::npos) << message;
  EXPECT_NE(message.find("the narrowest, 1e-12 of the domain's extent wide, lies between edge "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("more than the 20000000 it adds at most by default"), std::string::npos)
      << message;
  // Asking for a mesh cut short gets one, with the limit reached.
  options.refine.max_inner_nodes = 1000;
  const MeshResult cut = generate(domain, options);
  EXPECT_TRUE(cut.refinement.node_limit_reached);
}

TEST(Limits, TimeLimitStopsInsideRefinementNamingWhatWasDone) {
  MeshOptions options;
  options.refine.max_area = 2e-7;  // millions of nodes: far more than the limit allows
  options.limits.max_nodes = 10'000'000;
  options.limits.check_memory = false;
  // The clock started a minute ago: the limit has passed before the first stage.
  options.limits.time_origin = std::chrono::steady_clock::now() - std::chrono::seconds(60);
  options.limits.time_limit_seconds = 59.9;
  std::string message;
  EXPECT_EQ(code_of(square(), options, message), ErrorCode::kResourceLimit);
  EXPECT_NE(message.find("time limit of 59.9 s reached"), std::string::npos) << message;

  // A limit that passes during refinement: the message names the stage and its nodes.
  options.limits.time_origin.reset();
  options.limits.time_limit_seconds = 0.3;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(code_of(square(), options, message), ErrorCode::kResourceLimit);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(message.find("reached in refinement: "), std::string::npos) << message;
  EXPECT_NE(message.find(" nodes done; the mesh has "), std::string::npos) << message;
  EXPECT_LT(seconds, 3.0);
}

}  // namespace
}  // namespace planemesh
