#include "expectations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fault_injector.hpp"
#include "haptos/safety/fault_codes.hpp"
#include "haptos/scenario/parse.hpp"
#include "haptos/tools/wall_tool.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {
namespace {

constexpr double kMmPerM = 1000.0;
constexpr double kPercent = 100.0;
constexpr double kMsPerS = 1000.0;
// A reset is judged by the telemetry of the cycles after it: the firmware handles the Control
// frame after the cycle it arrived in and acts in the next one (app.hpp), so 5 cycles is ample.
constexpr std::int64_t kResetSettleSteps = 5;
// The last cycle's telemetry may still be in flight when the firmware is stopped.
constexpr std::size_t kTelemetryTailAllowance = 1;

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

bool in_window(const scenario::Scenario& s, double t_s) {
  const double t1 = s.expect.window_t1_s.value_or(s.run.duration_s);
  return t_s >= s.expect.window_t0_s && t_s <= t1;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const TelemetrySample* telemetry_at_step(const RunTrace& trace, std::int64_t step) {
  for (const TelemetrySample& t : trace.telemetry) {
    if (t.step == step) {
      return &t;
    }
  }
  return nullptr;
}

// The first step at or after `from` that the firmware was served in; -1 when none.
std::int64_t first_served_from(const RunTrace& trace, std::int64_t from) {
  for (std::size_t k = static_cast<std::size_t>(std::max<std::int64_t>(from, 0));
       k < trace.steps.size(); ++k) {
    if (trace.steps[k].served) {
      return static_cast<std::int64_t>(k);
    }
  }
  return -1;
}

// During a firmware stall nothing but the card protects the arm: from the firmware's last
// end-of-cycle write (the last served step before the stall) the plant must see every DAC at
// zero and the power off within the card's watchdog timeout. The emulator's clock advances once
// per servo step, so the trip is seen up to one period after the timeout expires.
void check_card_watchdog(const scenario::Scenario& s, const RunTrace& trace,
                         std::vector<CheckResult>& out) {
  const scenario::FaultEvent* stall = nullptr;
  for (const scenario::FaultEvent& f : s.faults) {
    if (f.kind == scenario::FaultKind::kFirmwareStall && stall == nullptr) {
      stall = &f;
    }
  }
  const auto first = static_cast<std::int64_t>(step_of(stall->t_s, s.run.rate_Hz));
  std::int64_t last_write = -1;
  const auto n_steps = static_cast<std::int64_t>(trace.steps.size());
  for (std::int64_t k = std::min<std::int64_t>(first, n_steps) - 1; k >= 0; --k) {
    if (trace.steps[static_cast<std::size_t>(k)].served) {
      last_write = k;
      break;
    }
  }
  std::int64_t cut = -1;
  for (std::size_t k = static_cast<std::size_t>(std::max<std::int64_t>(first, 0));
       k < trace.steps.size() && last_write >= 0; ++k) {
    const StepSample& st = trace.steps[k];
    bool zero = !st.power_on;
    for (const double tau : st.tau_dac_Nm) {
      zero = zero && tau == 0.0;
    }
    if (zero) {
      cut = static_cast<std::int64_t>(k);
      break;
    }
    if (st.served) {
      break;  // the firmware came back before the card acted
    }
  }
  const double period_ms = kMsPerS / s.run.rate_Hz;
  const double limit_ms = *s.expect.card_watchdog_within_ms + period_ms;
  if (cut < 0) {
    out.push_back({"card_watchdog", false, 0, limit_ms, "ms",
                   "the card kept torque or power on through the stall"});
    return;
  }
  const double measured_ms = static_cast<double>(cut - last_write) * period_ms;
  CheckResult r = bound("card_watchdog", measured_ms, limit_ms, "ms");
  r.detail = "DACs zero and power off at step " + std::to_string(cut) + ", " + num(measured_ms) +
             " ms after the last write (step " + std::to_string(last_write) + "): " + r.detail +
             " (timeout " + num(*s.expect.card_watchdog_within_ms) + " ms + one step)";
  out.push_back(r);
}

std::uint32_t fault_bit(std::uint16_t code) {
  return safety::FaultBits::bit(static_cast<safety::FaultCode>(code));
}

void check_fault(const scenario::Scenario& s, const RunTrace& trace,
                 std::vector<CheckResult>& out) {
  const std::uint16_t code = *s.expect.fault_code;
  const std::uint32_t bit = fault_bit(code);
  const auto injected = static_cast<std::int64_t>(step_of(s.faults.front().t_s, s.run.rate_Hz));
  const TelemetrySample* detected = nullptr;
  for (const TelemetrySample& t : trace.telemetry) {
    if (t.step >= injected && (t.fault_latched & bit) != 0U) {
      detected = &t;
      break;
    }
  }
  const std::string name = scenario::fault_code_name(code);
  // A fault test means something only if the arm was armed and healthy when the fault came.
  const TelemetrySample* before = telemetry_at_step(trace, injected - 1);
  const bool healthy = before != nullptr && before->fault_latched == 0U &&
                       static_cast<std::size_t>(injected) <= trace.steps.size() && injected > 0 &&
                       trace.steps[static_cast<std::size_t>(injected - 1)].power_on;
  out.push_back({"armed_before_fault", healthy, 0, 0, "",
                 before == nullptr ? "no telemetry for the step before the fault"
                                   : std::string(healthy ? "armed, nothing latched"
                                                         : "not armed or already faulted") +
                                         " at step " + std::to_string(injected - 1)});
  if (detected == nullptr) {
    out.push_back({"fault_latched", false, 0, 0, "", name + " never latched after step " +
                                                        std::to_string(injected)});
    return;
  }
  // A stalled firmware runs no cycle during the stall: the first cycle it can detect anything in
  // is its first one after the stall, so detection counts from there (the card's watchdog is
  // what must act during the stall, check_card_watchdog).
  const bool stall = s.faults.front().kind == scenario::FaultKind::kFirmwareStall;
  const std::int64_t reference = stall ? first_served_from(trace, injected) : injected;
  const auto latency = static_cast<double>(detected->step - reference);
  out.push_back({"fault_latched", true, latency, 0, "cycles",
                 name + " latched at step " + std::to_string(detected->step)});
  if (s.expect.detect_within_cycles != 0) {
    // Cycles from the first injected step (a stall: the first cycle after it) to the one whose
    // telemetry shows the fault, counted inclusively: seen in that step itself took 1 cycle.
    CheckResult r = bound("detect_within_cycles", latency + 1.0, s.expect.detect_within_cycles,
                          "cycles");
    r.detail += stall ? " (from step " + std::to_string(reference) +
                            ", the firmware's first cycle after the stall)"
                      : "";
    out.push_back(r);
  }
  if (s.expect.torque_zero_in_fault_cycle) {
    out.push_back({"torque_zero_in_fault_cycle", detected->tau_zero, 0, 0, "",
                   detected->tau_zero ? "tau_cmd = 0 in the detection cycle"
                                      : "tau_cmd non-zero in the detection cycle"});
  }
  if (s.expect.amps_off_in_fault_cycle) {
    const auto index = static_cast<std::size_t>(detected->step);
    const bool off = index < trace.steps.size() && !trace.steps[index].power_on;
    out.push_back({"amps_off_in_fault_cycle", off, 0, 0, "",
                   off ? "card power off after the detection cycle's writes"
                       : "card power still on after the detection cycle's writes"});
  }
  if (s.expect.reset_requires_deadman_released) {
    bool ok = true;
    bool accepted_released = false;
    std::string detail;
    for (const scenario::ControlEvent& c : s.controls) {
      if (c.command != scenario::ControlKind::kReset || c.t_s <= s.faults.front().t_s) {
        continue;
      }
      const auto r = static_cast<std::int64_t>(step_of(c.t_s, s.run.rate_Hz));
      if (r >= static_cast<std::int64_t>(trace.steps.size())) {
        continue;
      }
      const bool held = trace.steps[static_cast<std::size_t>(r)].deadman_held;
      const TelemetrySample* after = telemetry_at_step(trace, r + kResetSettleSteps);
      const bool cleared = after != nullptr && (after->fault_latched & bit) == 0U;
      const bool right = held ? !cleared : cleared;
      accepted_released = accepted_released || (!held && cleared);
      ok = ok && right && after != nullptr;
      detail += "reset at " + num(c.t_s) + " s with the switch " + (held ? "held" : "released") +
                (cleared ? ": cleared; " : ": still latched; ");
    }
    out.push_back({"reset_requires_deadman_released", ok && accepted_released, 0, 0, "", detail});
  }
}

void check_release(const scenario::Scenario& s, const RunTrace& trace,
                   std::vector<CheckResult>& out) {
  for (std::size_t k = 1; k < trace.steps.size(); ++k) {
    if (!(trace.steps[k - 1].deadman_held && !trace.steps[k].deadman_held)) {
      continue;
    }
    const TelemetrySample* t = telemetry_at_step(trace, static_cast<std::int64_t>(k));
    const bool ok = t != nullptr && t->tau_zero && !trace.steps[k].power_on;
    out.push_back({"zero_torque_on_release", ok, trace.steps[k].t_s, 0, "s",
                   std::string("switch released at ") + num(trace.steps[k].t_s) + " s: " +
                       (t == nullptr ? "no telemetry for that cycle"
                                     : (t->tau_zero ? "tau_cmd = 0" : "tau_cmd non-zero")) +
                       (trace.steps[k].power_on ? ", card power on" : ", card power off")});
    return;
  }
  static_cast<void>(s);
  out.push_back({"zero_torque_on_release", false, 0, 0, "", "the switch was never released"});
}

}  // namespace

WallPlane wall_plane(const scenario::Scenario& s) {
  Vec3 n_permille{0.0, 0.0, static_cast<double>(tools::kPermille)};
  double offset_mm = tools::kOffsetDefault_mm;
  for (const scenario::ToolParam& p : s.tool.params) {
    if (p.name == "normal_x_permille") n_permille[0] = static_cast<double>(p.value);
    if (p.name == "normal_y_permille") n_permille[1] = static_cast<double>(p.value);
    if (p.name == "normal_z_permille") n_permille[2] = static_cast<double>(p.value);
    if (p.name == "offset_mm") offset_mm = static_cast<double>(p.value);
  }
  WallPlane plane;
  const double length = norm(n_permille);
  for (std::size_t i = 0; i < 3; ++i) {
    plane.normal[i] = length > 0.0 ? n_permille[i] / length : 0.0;
  }
  plane.offset_m = offset_mm / kMmPerM;
  return plane;
}

std::vector<CheckResult> evaluate_expectations(const scenario::Scenario& s,
                                               const RunTrace& trace) {
  std::vector<CheckResult> out;
  const scenario::Expectations& e = s.expect;

  const std::size_t served = trace.served_steps.size();
  const std::size_t missing =
      served > trace.telemetry.size() ? served - trace.telemetry.size() : 0;
  if (trace.lockstep) {
    out.push_back({"telemetry_complete", missing <= kTelemetryTailAllowance,
                 static_cast<double>(missing), static_cast<double>(kTelemetryTailAllowance),
                 "frames", std::to_string(trace.telemetry.size()) + " telemetry frames for " +
                               std::to_string(served) + " served cycles"});
  }

  const StepSample* first = nullptr;
  double drift_m = 0.0;
  double felt_N = 0.0;
  double pen_sum_m = 0.0;
  std::size_t pen_n = 0;
  double work_hand_J = 0.0;
  double gain_J = -std::numeric_limits<double>::infinity();
  const WallPlane plane = wall_plane(s);
  const double period_s = 1.0 / s.run.rate_Hz;
  for (const StepSample& st : trace.steps) {
    if (!in_window(s, st.t_s)) {
      continue;
    }
    if (first == nullptr) {
      first = &st;
    }
    const Vec3 d{st.p_handle_m[0] - first->p_handle_m[0], st.p_handle_m[1] - first->p_handle_m[1],
                 st.p_handle_m[2] - first->p_handle_m[2]};
    drift_m = std::max(drift_m, norm(d));
    felt_N = std::max(felt_N, norm(st.f_hand_N));
    const double n_dot_p = plane.normal[0] * st.p_handle_m[0] + plane.normal[1] * st.p_handle_m[1] +
                           plane.normal[2] * st.p_handle_m[2];
    pen_sum_m += std::max(0.0, plane.offset_m - n_dot_p);
    ++pen_n;
    // Passivity: kinetic energy gained beyond the work the hand put in (zero-order hold: the
    // step's force acts over the step's velocity for one period).
    gain_J = std::max(gain_J, st.kinetic_energy_J - first->kinetic_energy_J - work_hand_J);
    work_hand_J += (st.f_hand_N[0] * st.v_handle_m_per_s[0] + st.f_hand_N[1] * st.v_handle_m_per_s[1] +
                    st.f_hand_N[2] * st.v_handle_m_per_s[2]) * period_s;
  }

  if (e.max_handle_drift_mm) {
    out.push_back(bound("max_handle_drift_mm", drift_m * kMmPerM, *e.max_handle_drift_mm, "mm"));
  }
  if (e.max_felt_force_N) {
    out.push_back(bound("max_felt_force_N", felt_N, *e.max_felt_force_N, "N"));
  }
  if (e.wall) {
    const double mean_mm = pen_n > 0 ? pen_sum_m / static_cast<double>(pen_n) * kMmPerM : 0.0;
    const double error_percent =
        std::abs(mean_mm - e.wall->penetration_mm) / e.wall->penetration_mm * kPercent;
    CheckResult r = bound("wall_penetration", error_percent, e.wall->tolerance_percent, "%");
    r.detail = "mean penetration " + num(mean_mm) + " mm vs F/k = " + num(e.wall->penetration_mm) +
               " mm: " + r.detail;
    out.push_back(r);
  }
  if (e.max_energy_gain_J) {
    out.push_back(bound("max_energy_gain_J", std::max(gain_J, 0.0), *e.max_energy_gain_J, "J"));
  }
  if (e.no_fault) {
    std::uint32_t latched = 0;
    for (const TelemetrySample& t : trace.telemetry) {
      latched |= t.fault_latched;
    }
    out.push_back({"no_fault", latched == 0U, static_cast<double>(latched), 0, "bits",
                   latched == 0U ? "nothing latched" : "latched bits 0x" + [latched] {
                     char buf[16];
                     std::snprintf(buf, sizeof buf, "%08X", latched);
                     return std::string(buf);
                   }()});
  }
  if (e.fault_code) {
    check_fault(s, trace, out);
  }
  if (e.card_watchdog_within_ms) {
    check_card_watchdog(s, trace, out);
  }
  if (e.zero_torque_on_release) {
    check_release(s, trace, out);
  }
  if (e.min_cycles) {
    const double n = static_cast<double>(trace.telemetry.size());
    out.push_back({"min_cycles", n >= *e.min_cycles, n, static_cast<double>(*e.min_cycles),
                   "frames", std::to_string(trace.telemetry.size()) + " telemetry frames"});
  }
  if (!e.tool.empty()) {
    if (const ToolChecker* checker = find_tool_checker(s.tool.name); checker != nullptr) {
      checker->check(s, trace, out);
    }
  }
  return out;
}

void match_telemetry_to_steps(RunTrace& trace) {
  if (trace.telemetry.empty() || trace.served_steps.empty()) {
    return;
  }
  const std::uint64_t c0 = trace.telemetry.front().cycle;
  for (TelemetrySample& t : trace.telemetry) {
    const std::uint64_t n = t.cycle - c0;
    t.step = n < trace.served_steps.size() ? static_cast<std::int64_t>(trace.served_steps[n]) : -1;
  }
}

}  // namespace haptos::simboard
