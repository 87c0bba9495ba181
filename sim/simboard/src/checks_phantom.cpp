#include "checks_phantom.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "haptos/model/load_robot.hpp"
#include "haptos/safety/fault_codes.hpp"
#include "haptos/safety/supervisor.hpp"
#include "haptos/wire/event_frame.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard::phantom_checks {

double param(const scenario::Scenario& s, const runtime::ToolParam* params, std::size_t n_params,
             std::uint16_t id) {
  for (std::size_t i = 0; i < n_params; ++i) {
    if (params[i].id != id) {
      continue;
    }
    for (const scenario::ToolParam& p : s.tool.params) {
      if (p.name == params[i].name) {
        return static_cast<double>(p.value);
      }
    }
    return static_cast<double>(params[i].default_value);
  }
  return 0.0;
}

bool in_window(const scenario::Scenario& s, double t_s) {
  return t_s >= s.expect.window_t0_s && (!s.expect.window_t1_s || t_s <= *s.expect.window_t1_s);
}

Eigen::Vector3d eig(const Vec3& v) { return {v[0], v[1], v[2]}; }
Eigen::Vector3d joints3(const Joints& q) { return {q[0], q[1], q[2]}; }

const model::RobotModelD& robot() {
  static const model::RobotModelD r =
      model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) / "phantom10a.drive.toml");
  return r;
}

double expect_or(const scenario::Scenario& s, const std::string& key, double fallback) {
  const std::optional<double> v = scenario::tool_expect(s, key);
  return v ? *v : fallback;
}

namespace {

constexpr auto kEventInkwellDocked = static_cast<std::uint16_t>(safety::InfoCode::kInkwellDocked);
constexpr auto kStateIdle = static_cast<std::uint8_t>(safety::SafetyState::kIdle);
constexpr auto kStateActive = static_cast<std::uint8_t>(safety::SafetyState::kActive);
constexpr auto kSeverityFault = static_cast<std::uint8_t>(wire::Severity::kFault);
constexpr double kDerateMinCmd_Nm = 0.05;
constexpr double kLastFifth = 0.8;
constexpr std::size_t kJoint2 = 1;

// The telemetry frame answering each step (-1: none).
std::vector<std::int64_t> telemetry_by_step(const RunTrace& trace) {
  std::vector<std::int64_t> out(trace.steps.size(), -1);
  for (std::size_t i = 0; i < trace.telemetry.size(); ++i) {
    const std::int64_t k = trace.telemetry[i].step;
    if (k >= 0 && static_cast<std::size_t>(k) < out.size()) {
      out[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(i);
    }
  }
  return out;
}

bool dacs_zero(const StepSample& st) {
  return st.tau_dac_Nm[0] == 0.0 && st.tau_dac_Nm[1] == 0.0 && st.tau_dac_Nm[2] == 0.0;
}

bool has_event(const RunTrace& trace, std::uint64_t cycle, std::uint16_t code) {
  return std::any_of(trace.events.begin(), trace.events.end(), [&](const EventSample& e) {
    return e.cycle == cycle && e.code == code;
  });
}

void check_fault_code(const RunTrace& trace, double code, std::vector<CheckResult>& out) {
  const auto first = std::find_if(trace.telemetry.begin(), trace.telemetry.end(),
                                  [](const TelemetrySample& t) { return t.fault_latched != 0U; });
  CheckResult r{"phantom_fault_code", false, 0.0, code, "code", "no fault latched"};
  CheckResult z{"phantom_fault_torque_zero", false, 0.0, 1.0, "bool", "no fault latched"};
  if (first != trace.telemetry.end()) {
    r.measured = first->last_fault_code;
    const bool logged =
        std::any_of(trace.events.begin(), trace.events.end(), [&](const EventSample& e) {
          return e.code == first->last_fault_code && e.severity == kSeverityFault;
        });
    r.pass = r.measured == code && logged;
    char bits[16];
    std::snprintf(bits, sizeof bits, "0x%08X", first->fault_latched);
    r.detail = "latched " + std::string(bits) + " in cycle " + std::to_string(first->cycle) +
               (logged ? ", event logged" : ", no event");
    const bool card_zero =
        first->step >= 0 && dacs_zero(trace.steps[static_cast<std::size_t>(first->step)]);
    z.measured = first->tau_zero && card_zero ? 1.0 : 0.0;
    z.pass = z.measured == 1.0;
    z.detail =
        std::string("tau_cmd ") + (first->tau_zero ? "zero" : "not zero") + ", card DACs " +
        (card_zero ? "zero" : "not zero") + " at t = " +
        (first->step >= 0 ? std::to_string(trace.steps[static_cast<std::size_t>(first->step)].t_s)
                          : std::string("?")) +
        " s";
  }
  out.push_back(r);
  out.push_back(z);
}

void check_derate(const scenario::Scenario& s, const RunTrace& trace, double limit,
                  std::vector<CheckResult>& out) {
  std::vector<const TelemetrySample*> win;
  for (const TelemetrySample& t : trace.telemetry) {
    if (t.step >= 0 && in_window(s, trace.steps[static_cast<std::size_t>(t.step)].t_s)) {
      win.push_back(&t);
    }
  }
  double worst = 0.0;
  std::size_t n = 0;
  for (std::size_t i = static_cast<std::size_t>(kLastFifth * static_cast<double>(win.size()));
       i < win.size(); ++i) {
    const double cmd = win[i]->tau_cmd_Nm[kJoint2];
    if (std::abs(cmd) < kDerateMinCmd_Nm) continue;
    const double card = trace.steps[static_cast<std::size_t>(win[i]->step)].tau_dac_Nm[kJoint2];
    worst = std::max(worst, std::abs(card / cmd));
    ++n;
  }
  CheckResult r = bound("phantom_thermal_derate", n > 0 ? worst : 1.0, limit, "ratio");
  r.pass = r.pass && n > 0;
  r.detail += " (max |tau_card| / |tau_cmd| on joint 2 over " + std::to_string(n) + " cycles)";
  out.push_back(r);
}

void check_dock(const scenario::Scenario& s, const RunTrace& trace, std::vector<CheckResult>& out) {
  const std::vector<std::int64_t> tm_of = telemetry_by_step(trace);
  InkwellSwitch sw;
  std::int64_t dock = -1;
  for (std::size_t k = 0; k < trace.steps.size() && dock < 0; ++k) {
    const bool held = trace.steps[k].t_s < s.plant.undock_s;
    if (sw.update(trace.steps[k].q_rad, held) && !held) dock = static_cast<std::int64_t>(k);
  }
  CheckResult r{"phantom_dock_idle", false, 0.0, 1.0, "bool", "the stylus never re-docked"};
  if (dock >= 0) {
    const std::int64_t i = tm_of[static_cast<std::size_t>(dock)];
    const StepSample& st = trace.steps[static_cast<std::size_t>(dock)];
    const TelemetrySample* t = i >= 0 ? &trace.telemetry[static_cast<std::size_t>(i)] : nullptr;
    const bool idle = t != nullptr && t->safety_state == kStateIdle && t->tau_zero;
    const bool event = t != nullptr && has_event(trace, t->cycle, kEventInkwellDocked);
    // While it stays docked no cycle may have the torque on (an Arm request is ignored).
    bool torque_while_docked = false;
    std::size_t k = static_cast<std::size_t>(dock);
    for (; k < trace.steps.size() && sw.update(trace.steps[k].q_rad, false); ++k) {
      const std::int64_t ik = tm_of[k];
      torque_while_docked =
          torque_while_docked ||
          (ik >= 0 && safety::torque_enabled(static_cast<safety::SafetyState>(
                          trace.telemetry[static_cast<std::size_t>(ik)].safety_state)));
    }
    const std::size_t undock = std::min(k, trace.steps.size() - 1);
    bool rearmed = false;
    for (; k < trace.steps.size(); ++k) {
      const std::int64_t ik = tm_of[k];
      rearmed = rearmed || (ik >= 0 && trace.telemetry[static_cast<std::size_t>(ik)].safety_state ==
                                           kStateActive);
    }
    r.measured = idle && event && dacs_zero(st) && !torque_while_docked && rearmed ? 1.0 : 0.0;
    r.pass = r.measured == 1.0;
    r.detail = "docked at t = " + std::to_string(st.t_s) +
               " s: " + (idle ? "idle, zero torque" : "NOT idle") +
               (event ? ", event logged" : ", no event") +
               (dacs_zero(st) ? ", DACs zero" : ", DACs on") +
               (torque_while_docked ? ", ARMED while docked" : ", stayed idle while docked") +
               " until t = " + std::to_string(trace.steps[undock].t_s) + " s" +
               (rearmed ? ", re-armed after undocking" : ", never re-armed");
  }
  out.push_back(r);
}

}  // namespace

void check_device_faults(const scenario::Scenario& s, const RunTrace& trace,
                         std::vector<CheckResult>& out) {
  if (const auto code = scenario::tool_expect(s, "fault_code")) {
    check_fault_code(trace, *code, out);
  }
  if (const auto limit = scenario::tool_expect(s, "thermal_derate_max")) {
    check_derate(s, trace, *limit, out);
  }
  if (const auto dock = scenario::tool_expect(s, "dock_idle"); dock && *dock != 0.0) {
    check_dock(s, trace, out);
  }
}

bool InkwellSwitch::update(const Joints& q_rad, bool held) {
  if (held) {
    left_ = false;
    docked_ = false;
    return true;
  }
  double off_rad = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    off_rad = std::max(off_rad, std::abs(q_rad[j] - kInkwellJoint_rad[j]));
  }
  left_ = left_ || off_rad > kInkwellLeave_rad;
  docked_ = left_ && off_rad < (docked_ ? kInkwellOpen_rad : kInkwellDock_rad);
  return docked_;
}

}  // namespace haptos::simboard::phantom_checks
