// Fault scheduling in servo steps: a fault starts in the step its time rounds to and lasts
// exactly `count` steps or duration / T steps (lockstep determinism, issue 4).
#include <gtest/gtest.h>

#include "fault_injector.hpp"
#include "haptos/scenario/parse.hpp"

namespace haptos::simboard {
namespace {

scenario::Scenario with_faults(const std::string& faults) {
  return scenario::parse_scenario(
      "[scenario]\nname = \"f\"\nduration_s = 2.0\n[tool]\nname = \"idle\"\n" + faults, "f.toml");
}

TEST(FaultInjector, CountedFaultCoversExactlyItsSteps) {
  const FaultSchedule s = make_fault_schedule(
      with_faults("[[fault]]\nt_s = 1.0\nkind = \"lost_frames\"\ncount = 3\n"));
  EXPECT_FALSE(injection_at(s, 999).drop);
  EXPECT_TRUE(injection_at(s, 1000).drop);
  EXPECT_TRUE(injection_at(s, 1002).drop);
  EXPECT_FALSE(injection_at(s, 1003).drop);
  EXPECT_FALSE(injection_at(s, 1000).corrupt);
}

TEST(FaultInjector, TimedFaultLastsDurationOverPeriodSteps) {
  const FaultSchedule s = make_fault_schedule(
      with_faults("[[fault]]\nt_s = 0.5\nkind = \"firmware_stall\"\nduration_s = 0.05\n"));
  std::uint64_t stalled = 0;
  for (std::uint64_t k = 0; k < 2000; ++k) {
    stalled += injection_at(s, k).stall ? 1U : 0U;
  }
  // 50 ms at 1 kHz.
  EXPECT_EQ(stalled, 50U);
  EXPECT_TRUE(injection_at(s, 500).stall);
  EXPECT_FALSE(injection_at(s, 550).stall);
}

TEST(FaultInjector, GlitchAndLateFrameCarryTheirValues) {
  const FaultSchedule s = make_fault_schedule(with_faults(
      "[[fault]]\nt_s = 0.2\nkind = \"encoder_glitch\"\njoint = 3\ncounts = -700\n"
      "[[fault]]\nt_s = 0.2\nkind = \"late_frame\"\ndelay_us = 400\n"));
  const StepInjection in = injection_at(s, 200);
  EXPECT_EQ(in.glitch_counts[2], -700);
  EXPECT_EQ(in.glitch_counts[1], 0);
  EXPECT_EQ(in.late_ns, 400'000U);
  EXPECT_TRUE(in.any());
  EXPECT_FALSE(injection_at(s, 201).any());
}

}  // namespace
}  // namespace haptos::simboard
