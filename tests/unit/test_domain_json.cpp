// The JSON domain format: round trips, the alternative arc forms, defaults, the example files,
// and the messages for malformed files (JSON path for bad values, line and column for syntax).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "planemesh/domain.hpp"
#include "planemesh/error.hpp"
#include "planemesh/io/domain_json.hpp"
#include "support/test_support.hpp"

namespace planemesh {
namespace {

constexpr double kPi = std::numbers::pi;

// Every shape, attribute and option the format knows, with numbers that need all 17 digits.
Domain everything() {
  Domain d;
  d.add_vertex({0.1, -0.0});
  d.add_vertex({10.0 / 3.0, 1e-300}, 2.5, "B");
  d.add_vertex({4, 4});
  d.add_vertex({0, 4}, 1.0, "D");
  d.add_edge(0, 1);
  d.add_edge(1, 2, CircularArcShape{0.3}, FilledSide::kBoth);
  d.add_edge(2, 3, BSplineShape{2, {{4, 4}, {2, 5.5}, {0, 4}}, {0, 0, 0, 1, 1, 1}, 0, 1});
  d.add_edge(3, 0, EllipticArcShape{{0, 2}, 2.0, 1.0, kPi / 2, kPi / 2, -kPi / 2},
             FilledSide::kUnspecified);
  d.edges[0].marker = -7;
  d.edges[2].name = "top \"wavy\"";
  d.regions.push_back({{1, 1}, false, "steel", 3, 0.125});
  d.regions.push_back({{2, 2}, true, "", std::nullopt, std::nullopt});
  return d;
}

std::string parse_error(const std::string& text) {
  try {
    (void)io::parse_domain_json(text, "bad.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

TEST(DomainJson, RoundTripKeepsEveryBit) {
  const Domain d = everything();
  const std::string text = io::format_domain_json(d);
  const Domain back = io::parse_domain_json(text, "round-trip.json");
  EXPECT_EQ(back, d);
  EXPECT_TRUE(std::signbit(back.vertices[0].position.y));
  EXPECT_EQ(io::format_domain_json(back), text);
}

TEST(DomainJson, WritesTheCanonicalForm) {
  const std::string text = io::format_domain_json(everything());
  EXPECT_NE(text.find("\"vertices\": [\n    [0.1,-0.0],\n"), std::string::npos) << text;
  EXPECT_NE(text.find("{\"x\":3.3333333333333335,\"y\":1e-300,\"weight\":2.5,\"name\":\"B\"}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("{\"vertices\":[1,2],\"type\":\"arc\",\"bulge\":0.3,\"filled\":\"both\"}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"knots\":[0.0,0.0,0.0,1.0,1.0,1.0],\"interval\":[0.0,1.0]"),
            std::string::npos)
      << text;
}

TEST(DomainJson, FilesRoundTrip) {
  const auto folder = testing::scratch_dir("domain_json_files");
  const auto path = folder / "domain.json";
  io::write_domain_json(path, everything());
  EXPECT_EQ(io::read_domain_json(path), everything());
  try {
    (void)io::read_domain_json(folder / "missing.json");
    FAIL() << "a missing file was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kParse);
  }
}

TEST(DomainJson, NonFiniteNumbersCannotBeWritten) {
  Domain d = everything();
  d.vertices[2].position.x = NAN;
  try {
    (void)io::format_domain_json(d);
    FAIL() << "NaN was written";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
    EXPECT_NE(std::string(e.what()).find("vertices[2][0]"), std::string::npos) << e.what();
  }
}

TEST(DomainJson, ArcFormsGiveTheSameBulge) {
  const auto bulge_of = [](const std::string& arc) {
    const Domain d = io::parse_domain_json(
        R"({"vertices": [[1, 0], [0, 1]], "edges": [{"vertices": [0, 1], "type": "arc", )" + arc +
            "}]}",
        "arc.json");
    return std::get<CircularArcShape>(d.edges[0].shape).bulge;
  };
  const double quarter = std::tan(kPi / 8);
  EXPECT_NEAR(bulge_of(R"("center": [0, 0], "sense": "ccw")"), quarter, 1e-15);
  EXPECT_NEAR(bulge_of(R"("through": [0.6, 0.8])"), quarter, 1e-15);
  // Clockwise around the same centre: the long way round, three quarters of a turn.
  EXPECT_NEAR(bulge_of(R"("center": [0, 0], "sense": "cw")"), std::tan(-3 * kPi / 8), 1e-14);
  EXPECT_NEAR(bulge_of(R"("through": [0, -1])"), std::tan(-3 * kPi / 8), 1e-14);
  EXPECT_EQ(bulge_of(R"("bulge": 0.25)"), 0.25);
}

TEST(DomainJson, NamesDefaultsAndSplineDefaults) {
  const Domain d = io::parse_domain_json(R"({
    "vertices": [{"x": 0, "y": 0, "name": "start"}, [3, 0, 4.5]],
    "edges": [{"vertices": ["start", 1], "type": "bspline",
               "control_points": [[0, 0], [1, 1], [2, -1], [3, 0]]}]
  })",
                                         "defaults.json");
  ASSERT_EQ(d.vertices.size(), 2u);
  EXPECT_EQ(d.vertices[1].weight, 4.5);
  EXPECT_EQ(d.edges[0].first, 0u);
  EXPECT_EQ(d.edges[0].filled, FilledSide::kLeft);
  EXPECT_FALSE(d.edges[0].marker);
  const auto& spline = std::get<BSplineShape>(d.edges[0].shape);
  EXPECT_EQ(spline.degree, 3);
  EXPECT_EQ(spline.knots, (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(spline.t_start, 0.0);
  EXPECT_EQ(spline.t_end, 1.0);
  EXPECT_TRUE(d.regions.empty());
}

TEST(DomainJson, ExamplesAreValidAndRoundTrip) {
  for (const char* name : {"fig1_complex_domain.json", "curved_domain.json"}) {
    const Domain d = io::read_domain_json(testing::source_dir() / "examples" / name);
    const DomainReport report = validate(d);
    EXPECT_TRUE(report.violations.empty()) << name;
    EXPECT_EQ(io::parse_domain_json(io::format_domain_json(d), name), d) << name;
  }
}

TEST(DomainJson, SyntaxErrorsGiveLineAndColumn) {
  EXPECT_NE(parse_error("{\n  \"vertices\": [\n    [0, 0],\n    [1, x]\n  ]\n}")
                .find("bad.json:4:9: syntax error"),
            std::string::npos);
  EXPECT_NE(parse_error("{\"vertices\": [[0, 0]").find("bad.json:1:21: "), std::string::npos);
  EXPECT_NE(parse_error("").find("bad.json:1:1: "), std::string::npos);
  EXPECT_NE(parse_error("{\"vertices\": [[0, 0],\n [1e400, 0]]}")
                .find("bad.json:2:3: number overflow parsing '1e400'"),
            std::string::npos);
}

TEST(DomainJson, BadValuesNameTheirPath) {
  const std::string edges_prefix = R"({"vertices": [[0, 0], [1, 0], [1, 1]], "edges": [)";
  const auto edges = [&](const std::string& list) { return edges_prefix + list + "]}"; };
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 1]}, {"vertices": [1, 2], "type": "bspline",
      "control_points": [[1, 0], [1, 0.5], [2, 1], "oops"]})"))
                .find("bad.json:2:52: edges[1].control_points[3]: expected a point [x, y], got "
                      "a string"),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 1]}, {"vertices": [1, 7]})"))
                .find("edges[1].vertices[1]: vertex 7 does not exist (there are 3 vertices"),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, "Z"]})"))
                .find("edges[0].vertices[1]: no vertex is named \"Z\""),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 1], "markr": 3})"))
                .find("edges[0]: unknown key \"markr\" (expected one of: vertices, type, "
                      "filled, marker, name)"),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 1], "type": "circle"})"))
                .find("edges[0].type: unknown edge type \"circle\""),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 1], "filled": "right"})"))
                .find("edges[0].filled: expected \"left\", \"both\" or \"unspecified\""),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 1], "marker": 1.5})"))
                .find("edges[0].marker: expected an integer, got a number"),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 2], "type": "arc", "bulge": 1,
      "through": [0, 1]})"))
                .find("edges[0]: an arc needs exactly one of"),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 2], "type": "arc", "center": [5, 5],
      "sense": "ccw"})"))
                .find("edges[0].center: the centre is at distance"),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 2], "type": "arc", "through": [2, 2]})"))
                .find("edges[0].through: the point is in line with the end vertices"),
            std::string::npos);
  EXPECT_NE(parse_error(edges(R"({"vertices": [0, 2], "type": "bspline", "degree": 2,
      "control_points": [[0, 0], [1, 0], [1, 1]], "knots": [0, 0, 1, 1]})"))
                .find("edges[0].knots: expected 6 knots (control points + degree + 1), got 4"),
            std::string::npos);
}

TEST(DomainJson, BadDocumentsNameTheirPath) {
  EXPECT_NE(parse_error("[]").find("bad.json:1:1: the document: expected an object, got an array"),
            std::string::npos);
  EXPECT_NE(parse_error("{}").find("the document: missing key \"vertices\""), std::string::npos);
  EXPECT_NE(parse_error(R"({"version": 2, "vertices": []})").find("version: this reader knows"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"vertices": [{"x": 0, "y": 0, "weigth": 2}]})")
                .find("vertices[0]: unknown key \"weigth\""),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"vertices": [[0, 0, 1, 2]]})")
                .find("vertices[0]: expected [x, y] or [x, y, weight], got an array of 4"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"vertices": [{"x": 0, "y": 0, "name": "A"}, {"x": 1, "y": 0,
      "name": "A"}]})")
                .find("vertices[1].name: the name \"A\" is already used by vertex 0"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"vertices": [[0, 0]], "regions": [{"seed": [0, "1"]}]})")
                .find("regions[0].seed[1]: expected a number, got a string"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"vertices": [[0, 0]], "regions": [{"hole": 1, "seed": [0, 1]}]})")
                .find("regions[0].hole: expected true or false"),
            std::string::npos);
}

TEST(DomainJson, RuleViolationsAreValidatesBusiness) {
  // Crossing edges are a valid file: validate() names them by their place in the arrays.
  const Domain d = io::parse_domain_json(R"({
    "vertices": [[0, 0], [2, 2], [0, 2], [2, 0]],
    "edges": [{"vertices": [0, 1], "filled": "both"}, {"vertices": [2, 3], "filled": "both"}]
  })",
                                         "cross.json");
  const DomainReport report = validate(d);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.violations.front().kind, ViolationKind::kEdgeCrossing);
  EXPECT_NE(report.violations.front().message.find("edge 0 (vertices 0 -> 1) and edge 1"),
            std::string::npos);
}

}  // namespace
}  // namespace planemesh
