// The scenario parser: values land in the struct with their defaults, and every kind of bad input
// gives one line `file:line:col: key: reason` pointing at the offending value (issue 4: "validated
// with file:line and field in every error").
#include <gtest/gtest.h>

#include <string>

#include "haptos/scenario/parse.hpp"
#include "parse_error.hpp"

namespace haptos::scenario {
namespace {

const char* const kMinimal = R"(
[scenario]
name = "t"
duration_s = 2.0
[tool]
name = "gravity"
)";

TEST(ScenarioParse, MinimalFileGetsTheDocumentedDefaults) {
  const Scenario s = parse_scenario(kMinimal, "min.toml");
  EXPECT_EQ(s.run.name, "t");
  EXPECT_EQ(s.run.robot, "puma560");
  EXPECT_EQ(s.run.rate_Hz, 1000U);
  EXPECT_EQ(s.run.mode, ClockMode::kLockstep);
  EXPECT_EQ(s.run.seed, 1U);
  // >= 10 kHz plant rate at 1 kHz servo rate (issue 4).
  EXPECT_EQ(s.plant.substeps, 10U);
  EXPECT_DOUBLE_EQ(s.op.stiffness_N_per_m, 300.0);
  EXPECT_TRUE(s.deadman.empty());
  EXPECT_TRUE(s.faults.empty());
  EXPECT_TRUE(s.output.dir.empty());
}

TEST(ScenarioParse, FullTimelineIsRead) {
  const std::string text = std::string(kMinimal) + R"(
[tool.params]
gravity_scale_permille = 900
[plant]
rate_check = 1
)";
  EXPECT_EQ(error_of(text), "bad.toml:11:14: plant.rate_check: unknown key");

  const Scenario s = parse_scenario(std::string(kMinimal) + R"(
[tool.params]
gravity_scale_permille = 900
[operator]
stiffness_N_per_m = 400
[[operator.segment]]
t0_s = 0.5
t1_s = 1.5
kind = "pull"
from_offset_m = [0, 0, 0]
offset_m = [0.05, 0, 0]
[[deadman]]
t0_s = 0.1
t1_s = 1.9
[[control]]
t_s = 0.2
command = "arm"
[[fault]]
t_s = 1.0
kind = "encoder_glitch"
joint = 2
counts = 5000
[[control]]
t_s = 1.95
command = "reset"
[expect]
fault = "encoder_jump"
torque_zero_in_fault_cycle = true
reset_requires_deadman_released = true
)", "full.toml");
  ASSERT_EQ(s.tool.params.size(), 1U);
  EXPECT_EQ(s.tool.params[0].name, "gravity_scale_permille");
  EXPECT_EQ(s.tool.params[0].value, 900);
  ASSERT_EQ(s.op.segments.size(), 1U);
  EXPECT_EQ(s.op.segments[0].kind, SegmentKind::kPull);
  EXPECT_DOUBLE_EQ(s.op.segments[0].offset_m[0], 0.05);
  ASSERT_EQ(s.controls.size(), 2U);
  EXPECT_EQ(s.controls[1].command, ControlKind::kReset);
  EXPECT_EQ(s.controls[1].fault_mask, 0xFFFFFFFFU);
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kEncoderGlitch);
  EXPECT_EQ(s.faults[0].joint, 2U);
  EXPECT_EQ(s.faults[0].counts, 5000);
  EXPECT_EQ(s.faults[0].count, 1U);
  // FaultCode::kEncoderJump = 13 in firmware/safety fault_codes.hpp.
  EXPECT_EQ(s.expect.fault_code, std::uint16_t{13});
}

TEST(ScenarioParse, UnknownKeyWithAnotherUnitSuggestsTheKnownOne) {
  EXPECT_EQ(error_of("[scenario]\nname = \"t\"\nduration_ms = 2\n"),
            "bad.toml:1:1: scenario.duration_s: missing (required)");
  EXPECT_EQ(error_of("[scenario]\nname = \"t\"\nduration_s = 2\nduration_ms = 2\n[tool]\nname = \"idle\"\n"),
            "bad.toml:4:15: scenario.duration_ms: unknown key (did you mean 'duration_s'?)");
}

TEST(ScenarioParse, OutOfRangeAndWrongTypeNameTheValue) {
  EXPECT_EQ(error_of("[scenario]\nname = \"t\"\nduration_s = 2\nrate_Hz = 8000\n"),
            "bad.toml:4:11: scenario.rate_Hz: 8000 is outside [1000, 4000]");
  EXPECT_EQ(error_of("[scenario]\nname = \"t\"\nduration_s = \"2\"\n"),
            "bad.toml:3:14: scenario.duration_s: expected a number, got a string");
  EXPECT_EQ(error_of(std::string(kMinimal) + "[plant]\nq0_rad = [0, 0, 0]\n"),
            "bad.toml:8:10: plant.q0_rad: expected 6 numbers, got 3");
  EXPECT_EQ(error_of(std::string(kMinimal) + "[plant]\nsubsteps = 5\n"),
            "bad.toml:8:12: plant.substeps: 5 x 1000 Hz is below the 10 kHz the plant "
            "integrates at (need >= 10)");
}

TEST(ScenarioParse, UnknownNamesListTheChoices) {
  EXPECT_EQ(error_of("[scenario]\nname = \"t\"\nduration_s = 2\n[tool]\nname = \"torus9\"\n"),
            "bad.toml:5:8: tool.name: 'torus9' is not a tool (idle, gravity, wall, torus, shift, "
            "dumbbell, coupling, phantom-free, phantom-contact, phantom-guidance)");
  EXPECT_EQ(error_of(std::string(kMinimal) + "[[fault]]\nt_s = 1\nkind = \"meteor\"\n"),
            "bad.toml:9:8: fault[0].kind: 'meteor' is not a fault kind (lost_frames, late_frame, "
            "corrupt_frame, encoder_glitch, ft_spike, ft_overload, deadman_release, "
            "firmware_stall, amp_fault)");
}

TEST(ScenarioParse, TimelineMustBeOrderedAndInsideTheRun) {
  EXPECT_EQ(error_of(std::string(kMinimal) + "[[deadman]]\nt0_s = 0.5\nt1_s = 3.0\n"),
            "bad.toml:9:8: deadman[0].t1_s: 3 is outside [0, 2]");
  EXPECT_EQ(error_of(std::string(kMinimal) +
                     "[[deadman]]\nt0_s = 0.5\nt1_s = 1.0\n[[deadman]]\nt0_s = 0.8\nt1_s = 1.5\n"),
            "bad.toml:11:8: deadman[1].t0_s: overlaps or touches the previous interval (ends at 1 s)");
  EXPECT_EQ(error_of(std::string(kMinimal) +
                     "[[control]]\nt_s = 1.0\ncommand = \"arm\"\n[[control]]\nt_s = 0.5\n"
                     "command = \"disarm\"\n"),
            "bad.toml:11:7: control[1].t_s: is earlier than the previous control (1 s); list "
            "them in time order");
  EXPECT_EQ(error_of(std::string(kMinimal) + "[[operator.segment]]\nt0_s = 1\nt1_s = 0.5\nkind = \"off\"\n"),
            "bad.toml:9:8: operator.segment[0].t1_s: must be later than t0_s (1 s)");
}

TEST(ScenarioParse, KeysOfAnotherKindAreRejected) {
  EXPECT_EQ(error_of(std::string(kMinimal) +
                     "[[fault]]\nt_s = 1\nkind = \"lost_frames\"\njoint = 2\n"),
            "bad.toml:10:9: fault[0].joint: unknown key");
  EXPECT_EQ(error_of(std::string(kMinimal) +
                     "[[operator.segment]]\nt0_s = 0\nt1_s = 1\nkind = \"pull\"\nforce_N = [1, 0, 0]\n"),
            "bad.toml:7:1: operator.segment[0].offset_m: missing (required)");
}

TEST(ScenarioParse, ExpectationsMustBeCheckable) {
  EXPECT_EQ(error_of(std::string(kMinimal) + "[expect]\nfault = \"encoder_jump\"\n"),
            "bad.toml:7:1: expect: fault checks need at least one [[fault]] to detect");
  EXPECT_EQ(error_of(std::string(kMinimal) + "[[fault]]\nt_s = 1\nkind = \"ft_spike\"\n"
                     "force_N = [0, 0, 400]\n[expect]\nfault = \"ft_overload\"\n"),
            "bad.toml:12:9: expect.fault: 'ft_overload' is not a supervisor fault code "
            "(fault_codes.hpp, snake_case)");
}

TEST(ScenarioParse, SyntaxErrorsKeepTheirPosition) {
  const std::string error = error_of("[scenario]\nname = \n");
  EXPECT_EQ(error.rfind("bad.toml:2:", 0), 0U) << error;
}

TEST(ScenarioParse, UnknownSectionIsRejected) {
  EXPECT_EQ(error_of(std::string(kMinimal) + "[plan]\nsubsteps = 10\n"),
            "bad.toml:7:1: plan: unknown key (did you mean 'plant'?)");
}

}  // namespace
}  // namespace haptos::scenario
