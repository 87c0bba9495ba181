// The [expect] checks on synthetic traces whose answer is known by construction: a check must
// fail when its property is violated by more than its bound and pass otherwise.
#include <gtest/gtest.h>

#include "expectations.hpp"
#include "haptos/scenario/parse.hpp"

namespace haptos::simboard {
namespace {

const std::string kHead = "[scenario]\nname = \"e\"\nduration_s = 1.0\n[tool]\nname = \"gravity\"\n";

RunTrace still_trace(std::size_t n, double z_drift_per_step_m) {
  RunTrace t;
  for (std::size_t k = 0; k < n; ++k) {
    StepSample s;
    s.step = k;
    s.t_s = static_cast<double>(k) / 1000.0;
    s.p_handle_m = {0.3, -0.15, 1.0 + z_drift_per_step_m * static_cast<double>(k)};
    s.power_on = true;
    s.deadman_held = true;
    s.served = true;
    t.steps.push_back(s);
    t.served_steps.push_back(k);
    TelemetrySample tel;
    tel.cycle = 10 + k;  // the firmware's counter need not start at 0
    t.telemetry.push_back(tel);
  }
  match_telemetry_to_steps(t);
  return t;
}

const CheckResult& find(const std::vector<CheckResult>& r, const std::string& name) {
  for (const CheckResult& c : r) {
    if (c.name == name) return c;
  }
  static const CheckResult missing{"missing", false, 0, 0, "", ""};
  return missing;
}

TEST(Expectations, DriftBoundPassesBelowAndFailsAbove) {
  const scenario::Scenario s =
      scenario::parse_scenario(kHead + "[expect]\nmax_handle_drift_mm = 1.0\n", "e.toml");
  // 0.9 µm per step over 1000 steps: 0.899 mm < 1 mm.
  EXPECT_TRUE(find(evaluate_expectations(s, still_trace(1000, 0.9e-6)), "max_handle_drift_mm").pass);
  // 1.1 µm per step: 1.099 mm > 1 mm.
  const CheckResult over = find(evaluate_expectations(s, still_trace(1000, 1.1e-6)), "max_handle_drift_mm");
  EXPECT_FALSE(over.pass);
  EXPECT_NEAR(over.measured, 1.0989, 1e-3);
}

TEST(Expectations, TelemetryIsMatchedToServedStepsInOrder) {
  RunTrace t = still_trace(5, 0.0);
  EXPECT_EQ(t.telemetry[0].step, 0);
  EXPECT_EQ(t.telemetry[4].step, 4);
  const scenario::Scenario s = scenario::parse_scenario(kHead, "e.toml");
  EXPECT_TRUE(find(evaluate_expectations(s, t), "telemetry_complete").pass);
  t.telemetry.resize(2);  // 3 of 5 cycles unanswered: more than the one in flight at the end
  EXPECT_FALSE(find(evaluate_expectations(s, t), "telemetry_complete").pass);
}

TEST(Expectations, FaultMustLatchWithZeroTorqueAndAmpsOffInTheSameCycle) {
  const scenario::Scenario s = scenario::parse_scenario(
      kHead +
          "[[deadman]]\nt0_s = 0.0\nt1_s = 0.6\n"
          "[[control]]\nt_s = 0.5\ncommand = \"reset\"\n[[control]]\nt_s = 0.8\ncommand = \"reset\"\n"
          "[[fault]]\nt_s = 0.3\nkind = \"encoder_glitch\"\njoint = 2\ncounts = 5000\n"
          "[expect]\nfault = \"encoder_jump\"\ndetect_within_cycles = 1\n"
          "torque_zero_in_fault_cycle = true\namps_off_in_fault_cycle = true\n"
          "reset_requires_deadman_released = true\n",
      "e.toml");
  RunTrace t = still_trace(1000, 0.0);
  constexpr std::uint32_t kEncoderJumpBit = 1U << 12U;  // FaultCode 13 → bit 12
  for (std::size_t k = 0; k < t.steps.size(); ++k) {
    t.steps[k].deadman_held = k < 600;
    const bool latched = k >= 300 && k < 805;
    t.telemetry[k].fault_latched = latched ? kEncoderJumpBit : 0U;
    t.telemetry[k].tau_zero = latched;
    t.steps[k].power_on = !latched;
  }
  std::vector<CheckResult> r = evaluate_expectations(s, t);
  EXPECT_TRUE(find(r, "armed_before_fault").pass);
  EXPECT_TRUE(find(r, "fault_latched").pass);
  EXPECT_TRUE(find(r, "detect_within_cycles").pass);
  EXPECT_TRUE(find(r, "torque_zero_in_fault_cycle").pass);
  EXPECT_TRUE(find(r, "amps_off_in_fault_cycle").pass);
  EXPECT_TRUE(find(r, "reset_requires_deadman_released").pass) << find(r, "reset_requires_deadman_released").detail;

  // Detected one cycle late, with torque still on: both checks must fail.
  t.telemetry[300].fault_latched = 0;
  t.telemetry[301].tau_zero = false;
  r = evaluate_expectations(s, t);
  EXPECT_FALSE(find(r, "detect_within_cycles").pass);
  EXPECT_FALSE(find(r, "torque_zero_in_fault_cycle").pass);

  // Already faulted before the injection: the test proves nothing and must say so.
  t.telemetry[299].fault_latched = kEncoderJumpBit;
  EXPECT_FALSE(find(evaluate_expectations(s, t), "armed_before_fault").pass);

  // A reset accepted while the switch is held breaks the reset rule.
  t = still_trace(1000, 0.0);
  for (std::size_t k = 0; k < t.steps.size(); ++k) {
    t.steps[k].deadman_held = k < 600;
    t.telemetry[k].fault_latched = (k >= 300 && k < 505) ? kEncoderJumpBit : 0U;
  }
  EXPECT_FALSE(find(evaluate_expectations(s, t), "reset_requires_deadman_released").pass);
}

// A firmware stall (steps 300..349 unserved): detection counts from the firmware's first cycle
// after it (step 350), and the card's watchdog must zero the DACs and drop power within its
// 10 ms timeout + one step of the last write (step 299): cut at step 310 passes (11 ms), at 311
// fails (12 ms), never fails.
TEST(Expectations, StallIsDetectedAfterItAndTheCardWatchdogActsDuringIt) {
  const scenario::Scenario s = scenario::parse_scenario(
      kHead +
          "[[fault]]\nt_s = 0.3\nkind = \"firmware_stall\"\nduration_s = 0.05\n"
          "[expect]\nfault = \"board_watchdog\"\ndetect_within_cycles = 1\n"
          "card_watchdog_within_ms = 10.0\n",
      "e.toml");
  constexpr std::uint32_t kBoardWatchdogBit = 1U << 15U;  // FaultCode 16 → bit 15
  const auto trace_cut_at = [&](std::size_t cut) {
    RunTrace t;
    std::uint64_t cycle = 0;
    for (std::size_t k = 0; k < 1000; ++k) {
      StepSample st;
      st.step = k;
      st.t_s = static_cast<double>(k) / 1000.0;
      st.served = k < 300 || k >= 350;
      st.power_on = k < cut;
      st.tau_dac_Nm[1] = k < cut ? 30.0 : 0.0;
      t.steps.push_back(st);
      if (st.served) {
        t.served_steps.push_back(k);
        TelemetrySample tel;
        tel.cycle = cycle++;
        tel.fault_latched = k >= 350 ? kBoardWatchdogBit : 0U;
        t.telemetry.push_back(tel);
      }
    }
    match_telemetry_to_steps(t);
    return t;
  };
  std::vector<CheckResult> r = evaluate_expectations(s, trace_cut_at(310));
  EXPECT_TRUE(find(r, "detect_within_cycles").pass) << find(r, "detect_within_cycles").detail;
  EXPECT_TRUE(find(r, "card_watchdog").pass) << find(r, "card_watchdog").detail;
  EXPECT_DOUBLE_EQ(find(r, "card_watchdog").measured, 11.0);
  r = evaluate_expectations(s, trace_cut_at(311));
  EXPECT_FALSE(find(r, "card_watchdog").pass);
  r = evaluate_expectations(s, trace_cut_at(1000));
  EXPECT_FALSE(find(r, "card_watchdog").pass);
}

TEST(Expectations, WallPenetrationIsMeasuredFromThePlaneOfTheToolParams) {
  const scenario::Scenario s = scenario::parse_scenario(
      "[scenario]\nname = \"w\"\nduration_s = 1.0\n[tool]\nname = \"wall\"\n"
      "[tool.params]\nnormal_z_permille = 1000\noffset_mm = 1000\n"
      "[expect]\n[expect.wall]\npenetration_mm = 10.0\ntolerance_percent = 5.0\n",
      "w.toml");
  EXPECT_DOUBLE_EQ(wall_plane(s).offset_m, 1.0);
  RunTrace t = still_trace(100, 0.0);
  for (StepSample& st : t.steps) st.p_handle_m[2] = 0.9896;  // 10.4 mm deep: 4 % off
  EXPECT_TRUE(find(evaluate_expectations(s, t), "wall_penetration").pass);
  for (StepSample& st : t.steps) st.p_handle_m[2] = 0.9894;  // 10.6 mm deep: 6 % off
  EXPECT_FALSE(find(evaluate_expectations(s, t), "wall_penetration").pass);
}

TEST(Expectations, EnergyGainCountsOnlyWhatTheHandDidNotPutIn) {
  const scenario::Scenario s =
      scenario::parse_scenario(kHead + "[expect]\nmax_energy_gain_J = 0.01\n", "e.toml");
  RunTrace t = still_trace(100, 0.0);
  // The hand pushes 10 N at 0.1 m/s for 100 steps (0.1 J of work); the arm's kinetic energy
  // rises by the same amount: no gain.
  for (std::size_t k = 0; k < t.steps.size(); ++k) {
    t.steps[k].f_hand_N = {10.0, 0.0, 0.0};
    t.steps[k].v_handle_m_per_s = {0.1, 0.0, 0.0};
    t.steps[k].kinetic_energy_J = 0.001 * static_cast<double>(k);
  }
  EXPECT_TRUE(find(evaluate_expectations(s, t), "max_energy_gain_J").pass);
  // The same energy rise with the hand off: 0.099 J from nowhere.
  for (StepSample& st : t.steps) st.f_hand_N = {0.0, 0.0, 0.0};
  const CheckResult r = find(evaluate_expectations(s, t), "max_energy_gain_J");
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.measured, 0.099, 1e-9);
}

}  // namespace
}  // namespace haptos::simboard
