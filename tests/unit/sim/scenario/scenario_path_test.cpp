// Operator "path" segments (a hand spring reference through absolute base-frame points, for
// sweeps along a virtual surface) and [expect.tool] (free numeric keys for the tool's own checker):
// what the parser accepts, and one file:line:col line for each kind of bad input.
#include <gtest/gtest.h>

#include <string>

#include "haptos/scenario/parse.hpp"

namespace haptos::scenario {
namespace {

const char* const kHead = R"([scenario]
name = "p"
duration_s = 4.0
[tool]
name = "gravity"
)";

std::string error_of(const std::string& body) {
  try {
    static_cast<void>(parse_scenario(std::string(kHead) + body, "bad.toml"));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioPath, PointsAndOptionalWrenchAreRead) {
  const Scenario s = parse_scenario(std::string(kHead) + R"([[operator.segment]]
t0_s = 1.0
t1_s = 3.0
kind = "path"
points = [[1.0, 0.3, -0.1, 1.0], [2.0, 0.31, -0.1, 1.0], [3.0, 0.32, -0.12, 0.99]]
force_N = [0.0, 0.0, -5.0]
)", "ok.toml");
  ASSERT_EQ(s.op.segments.size(), 1U);
  const OperatorSegment& seg = s.op.segments[0];
  EXPECT_EQ(seg.kind, SegmentKind::kPath);
  ASSERT_EQ(seg.points.size(), 3U);
  EXPECT_DOUBLE_EQ(seg.points[2].t_s, 3.0);
  EXPECT_DOUBLE_EQ(seg.points[2].p_base_m[1], -0.12);
  EXPECT_DOUBLE_EQ(seg.force_N[2], -5.0);
  EXPECT_DOUBLE_EQ(seg.torque_Nm[0], 0.0);
}

// `error` contains `part` (the assertion prints the whole line when it does not).
::testing::AssertionResult contains(const std::string& error, const std::string& part) {
  if (error.find(part) != std::string::npos) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "'" << error << "' lacks '" << part << "'";
}

TEST(ScenarioPath, EachBadPathNamesItsPoint) {
  const std::string seg = "[[operator.segment]]\nt0_s = 1.0\nt1_s = 3.0\nkind = \"path\"\n";
  EXPECT_EQ(error_of(seg), "bad.toml:6:1: operator.segment[0].points: a path needs points = "
                           "[[t_s, x_m, y_m, z_m], ...] (at least two)");
  EXPECT_TRUE(contains(error_of(seg + "points = [[1.0, 0, 0, 1]]\n"), ":10:10: operator.segment[0].points: has 1 points"));
  EXPECT_TRUE(contains(error_of(seg + "points = [[1.0, 0, 0, 1], [2.0, 0, 0]]\n"), ":10:27: operator.segment[0].points: each point is [t_s, x_m, y_m, z_m]"));
  EXPECT_TRUE(contains(error_of(seg + "points = [[1.0, 0, 0, 1], [0.5, 0, 0, 1]]\n"), "time 0.5 s lies outside the segment [1, 3] s"));
  EXPECT_TRUE(contains(error_of(seg + "points = [[2.0, 0, 0, 1], [1.5, 0, 0, 1]]\n"), "times must increase (1.5 s after 2 s)"));
  EXPECT_TRUE(contains(error_of(seg + "points = [[1.0, 0, 0, 1], [2.0, 0, 9, 1]]\n"), "coordinate 9 m is outside [-3, 3] m"));
  EXPECT_TRUE(contains(error_of(seg + "points = [[1.0, 0, 0, 1], [2.0, 0, \"a\", 1]]\n"), "expected a number in each point"));
  EXPECT_TRUE(contains(error_of("[[operator.segment]]\nt0_s = 1.0\nt1_s = 3.0\nkind = \"spline\"\n"), "'spline' is not a segment kind (off, pull, force, path)"));
}

TEST(ScenarioToolExpect, NumbersAndBooleansAreKeptWithTheirPlace) {
  const Scenario s = parse_scenario(std::string(kHead) + R"([expect]
no_fault = true
[expect.tool]
distance_rms_mm = 1.0
gear_sequence_ok = true
samples = 3
)", "ok.toml");
  ASSERT_EQ(s.expect.tool.size(), 3U);
  EXPECT_EQ(tool_expect(s, "distance_rms_mm"), 1.0);
  EXPECT_EQ(tool_expect(s, "gear_sequence_ok"), 1.0);
  EXPECT_EQ(tool_expect(s, "samples"), 3.0);
  EXPECT_FALSE(tool_expect(s, "absent").has_value());
  EXPECT_EQ(s.expect.tool[0].line, 9);
  EXPECT_EQ(s.expect.tool[0].column, 19);
}

TEST(ScenarioToolExpect, ANonNumberIsRejected) {
  EXPECT_EQ(error_of("[expect.tool]\nmode = \"tight\"\n"),
            "bad.toml:7:8: expect.tool.mode: expected a number or true/false, got a string");
}

}  // namespace
}  // namespace haptos::scenario
