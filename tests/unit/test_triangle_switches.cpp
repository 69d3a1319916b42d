// --triangle-switches: the parser of Triangle's switch strings, the mapping onto MeshOptions,
// and the conflicts with explicit options.
#include "triangle_switches.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

namespace planemesh::cli {
namespace {

// The UsageError's message, or "" when parsing succeeds.
std::string refusal(const std::string& text, SwitchCommand command = SwitchCommand::kMesh) {
  try {
    (void)parse_triangle_switches(text, command);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(TriangleSwitches, ParsesNumbersAfterQAAndS) {
  const auto s = parse_triangle_switches("pq32.5a0.01S100zenAQ", SwitchCommand::kMesh);
  EXPECT_TRUE(s.pslg);
  ASSERT_TRUE(s.min_angle);
  EXPECT_EQ(*s.min_angle, 32.5);
  ASSERT_TRUE(s.max_area);
  EXPECT_EQ(*s.max_area, 0.01);
  EXPECT_FALSE(s.region_areas);
  ASSERT_TRUE(s.max_steiner);
  EXPECT_EQ(*s.max_steiner, 100u);
  EXPECT_TRUE(s.zero_based && s.edges && s.neighbours && s.region_attributes && s.quiet);
  EXPECT_FALSE(s.verbose || s.second_order || s.split_segments || s.incremental);
}

TEST(TriangleSwitches, DefaultsOfBareSwitchesAreTriangles) {
  const auto s = parse_triangle_switches("pqaS", SwitchCommand::kMesh);
  EXPECT_EQ(*s.min_angle, 20.0);  // Triangle's q without a number
  EXPECT_TRUE(s.region_areas);    // a without a number: the file's regional bounds
  EXPECT_FALSE(s.max_area);
  EXPECT_EQ(*s.max_steiner, 0u);  // S without a number: no Steiner points
}

TEST(TriangleSwitches, AnExponentNeedsADigitSoABareEIsTheEdgesSwitch) {
  const auto with_exponent = parse_triangle_switches("pa1e-3", SwitchCommand::kMesh);
  EXPECT_EQ(*with_exponent.max_area, 1e-3);
  EXPECT_FALSE(with_exponent.edges);
  const auto with_edges = parse_triangle_switches("pa0.5e", SwitchCommand::kMesh);
  EXPECT_EQ(*with_edges.max_area, 0.5);
  EXPECT_TRUE(with_edges.edges);
}

TEST(TriangleSwitches, DashesAndBlanksSeparateGroups) {
  const auto s = parse_triangle_switches("-p -q30 -a -a2 -Yo2", SwitchCommand::kMesh);
  EXPECT_EQ(*s.min_angle, 30.0);
  EXPECT_EQ(*s.max_area, 2.0);
  EXPECT_TRUE(s.region_areas && s.no_steiner_on_segments && s.second_order);
}

TEST(TriangleSwitches, RefusalsNameTheSwitchAndWhy) {
  struct Case {
    const char* text;
    const char* expected;
  };
  for (const Case& c : std::vector<Case>{
           {"pr", "switch r (refine a previous mesh)"},
           {"pD", "switch D (conforming Delaunay) is not supported"},
           {"pj", "switch j (jettison"},
           {"pu", "switch u"},
           {"pv", "switch v (Voronoi"},
           {"pX", "exact"},
           {"pP", "-o"},
           {"pC", "planemesh stats"},
           {"pq41", "0 to 40 degrees"},
           {"pq20q30", "switch q is given twice"},
           {"pa0", "positive area"},
           {"pa1a2", "given twice"},
           {"po", "o2"},
           {"pw", "switch w is not one of Triangle's switches"},
           {"p7", "number that follows no switch"},
           {"q", "has no p"},
           {"pqV Q", "contradicts Q"},
       }) {
    const std::string message = refusal(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.text << ": " << message;
    EXPECT_NE(message.find(std::string("'") + c.text + "'"), std::string::npos) << message;
  }
}

TEST(TriangleSwitches, TriangulateTakesThePointSwitchesOnly) {
  const auto s = parse_triangle_switches("zencCiQ", SwitchCommand::kTriangulate);
  EXPECT_TRUE(s.zero_based && s.edges && s.neighbours && s.convex_hull && s.check &&
              s.incremental && s.quiet);
  for (const char* text : {"p", "q", "a1", "Y", "o2", "S5", "s", "A"}) {
    EXPECT_NE(refusal(text, SwitchCommand::kTriangulate).find("planemesh mesh"), std::string::npos)
        << text;
  }
}

MeshOptions planned(std::vector<std::string> command_line) {
  Arguments args(command_line);
  const auto plan = take_mesh_switches(args);
  EXPECT_TRUE(plan);
  MeshOptions options;
  if (plan) apply_mesh_switches(*plan, options);
  return options;
}

TEST(TriangleSwitches, MeshOptionsFollowTriangle) {
  const MeshOptions q = planned({"--triangle-switches", "pq25a0.5", "-o", "x.ele"});
  EXPECT_EQ(q.refine.mode, RefineMode::kGuaranteed);
  EXPECT_EQ(q.refine.min_angle_degrees, 25.0);
  EXPECT_EQ(*q.refine.max_area, 0.5);
  EXPECT_FALSE(q.refine.region_max_area);
  EXPECT_FALSE(q.refine.size_from_boundary);
  EXPECT_FALSE(q.discretize.boundary_nodes);
  EXPECT_EQ(q.discretize.size, std::numeric_limits<double>::max());
  EXPECT_EQ(q.improve.passes, 0);
  EXPECT_EQ(q.renumber, RenumberMethod::kNone);
  EXPECT_EQ(q.boundary.recovery.method, RecoveryMethod::kSwap);

  const MeshOptions p = planned({"--triangle-switches", "p"});
  EXPECT_EQ(p.refine.mode, RefineMode::kNone);

  const MeshOptions a = planned({"--triangle-switches", "pas"});
  EXPECT_EQ(a.refine.mode, RefineMode::kGuaranteed);
  EXPECT_EQ(a.refine.min_angle_degrees, 0.0);
  EXPECT_TRUE(a.refine.region_max_area);
  EXPECT_EQ(a.boundary.recovery.method, RecoveryMethod::kSplit);

  const MeshOptions rest = planned({"--triangle-switches", "pqYo2S7i"});
  EXPECT_FALSE(rest.refine.boundary_steiner);
  EXPECT_EQ(rest.order, 2);
  EXPECT_EQ(rest.refine.max_inner_nodes, 7u);
  EXPECT_EQ(rest.boundary.delaunay.retriangulation, Retriangulation::kInnerAngles);
}

TEST(TriangleSwitches, ImpliedSettingsYieldToExplicitOptions) {
  Arguments args({"--triangle-switches", "pq", "--improve", "2", "--renumber", "rcm", "--size",
                  "0.1", "--recovery", "split"});
  const auto plan = take_mesh_switches(args);
  ASSERT_TRUE(plan);
  EXPECT_FALSE(plan->set_improve || plan->set_renumber || plan->set_boundary || plan->set_recovery);
  EXPECT_TRUE(plan->set_refine_mode);
  // The explicit options are still on the command line for the command to parse.
  EXPECT_EQ(args.value({"--improve"}), "2");
  EXPECT_EQ(args.value({"--renumber"}), "rcm");
}

TEST(TriangleSwitches, AnOptionSettingWhatASwitchSetsIsRefused) {
  struct Case {
    std::vector<std::string> args;
    const char* option;
  };
  for (const Case& c : std::vector<Case>{
           {{"--triangle-switches", "pq30", "--min-angle", "30"}, "--min-angle"},
           {{"--triangle-switches", "pa1", "--max-area", "2"}, "--max-area"},
           {{"--triangle-switches", "pq", "--criterion", "alpha"}, "--refine/--criterion"},
           {{"--triangle-switches", "pa0.1", "--refine", "none"}, "--refine/--criterion"},
           {{"--triangle-switches", "pS5", "--max-inner-nodes", "9"}, "--max-inner-nodes"},
           {{"--triangle-switches", "ps", "--recovery", "swap"}, "--recovery swap"},
           {{"--triangle-switches", "pi", "--algorithm", "bowyer-watson"}, "--algorithm"},
           {{"--triangle-switches", "po2", "--order", "1"}, "--order 1"},
       }) {
    Arguments args(c.args);
    try {
      (void)take_mesh_switches(args);
      ADD_FAILURE() << c.option << ": no error";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(c.option), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("give one of them"), std::string::npos) << e.what();
    }
  }
}

TEST(TriangleSwitches, EdgesAndNeighboursNeedATriangleOutput) {
  Arguments svg_only({"--triangle-switches", "pe", "-o", "x.svg"});
  EXPECT_THROW((void)take_mesh_switches(svg_only), UsageError);
  Arguments with_ele({"--triangle-switches", "pn", "-o", "x.svg", "-o", "x.ele"});
  EXPECT_TRUE(take_mesh_switches(with_ele));
}

TEST(TriangleSwitches, ZeroBasedNumberingOnlyWithZ) {
  EXPECT_EQ(switch_first_index(parse_triangle_switches("pz", SwitchCommand::kMesh), 1), 0);
  EXPECT_EQ(switch_first_index(parse_triangle_switches("p", SwitchCommand::kMesh), 1), 1);
  EXPECT_EQ(switch_first_index(parse_triangle_switches("p", SwitchCommand::kMesh), 0), 0);
}

}  // namespace
}  // namespace planemesh::cli
