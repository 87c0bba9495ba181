// [expect]: what the run must show. Each key is one check the sim board evaluates after the run
// (sim/simboard/src/expectations.cpp); the parser checks that a check can be evaluated at all
// (a fault check needs a [[fault]], a reset check needs a reset command after it).
#include <string>

#include "haptos/scenario/parse.hpp"
#include "sections.hpp"

namespace haptos::scenario::detail {
namespace {

constexpr double kMaxDrift_mm = 1000.0;
constexpr double kMaxFelt_N = 1000.0;
constexpr double kMaxEnergy_J = 1000.0;
constexpr double kMaxPenetration_mm = 500.0;
constexpr double kMaxPercent = 100.0;
constexpr std::int64_t kMaxDetectCycles = 100000;
constexpr std::int64_t kMaxCycles = 100'000'000;
constexpr double kMaxWatchdog_ms = 1000.0;

WallExpect read_wall(const TableReader& t) {
  WallExpect w;
  w.penetration_mm = t.number("penetration_mm", 0.0, kMaxPenetration_mm);
  if (w.penetration_mm <= 0.0) {
    t.fail("penetration_mm", "must be positive", t.node("penetration_mm"));
  }
  w.tolerance_percent = t.number("tolerance_percent", 0.0, kMaxPercent, 5.0);
  t.finish();
  return w;
}

}  // namespace

void read_expect(const TableReader& root, Scenario& s) {
  const toml::table* table = root.table("expect", false);
  if (table == nullptr) {
    return;
  }
  const TableReader t(*table, root.file(), "expect");
  Expectations& e = s.expect;
  e.window_t0_s = t.number("window_t0_s", 0.0, s.run.duration_s, 0.0);
  if (t.has("window_t1_s")) {
    e.window_t1_s = t.number("window_t1_s", 0.0, s.run.duration_s);
    if (*e.window_t1_s <= e.window_t0_s) {
      t.fail("window_t1_s", "must be later than window_t0_s", t.node("window_t1_s"));
    }
  }
  if (t.has("max_handle_drift_mm")) {
    e.max_handle_drift_mm = t.number("max_handle_drift_mm", 0.0, kMaxDrift_mm);
  }
  if (t.has("max_felt_force_N")) {
    e.max_felt_force_N = t.number("max_felt_force_N", 0.0, kMaxFelt_N);
  }
  if (t.has("max_energy_gain_J")) {
    e.max_energy_gain_J = t.number("max_energy_gain_J", 0.0, kMaxEnergy_J);
  }
  if (const toml::table* wall = t.table("wall", false)) {
    if (s.tool.name != "wall") {
      t.fail("wall", "needs tool.name = \"wall\"", wall);
    }
    e.wall = read_wall(TableReader(*wall, root.file(), "expect.wall"));
  }
  if (const toml::table* tool = t.table("tool", false)) {
    for (const auto& [key, node] : *tool) {
      ToolExpectValue v;
      v.key = std::string(key.str());
      v.line = static_cast<int>(node.source().begin.line);
      v.column = static_cast<int>(node.source().begin.column);
      if (const auto b = node.value_exact<bool>()) {
        v.value = *b ? 1.0 : 0.0;
      } else if (const auto d = node.value<double>(); d && (node.is_integer() || node.is_floating_point())) {
        v.value = *d;
      } else {
        TableReader(*tool, root.file(), "expect.tool")
            .fail(v.key, "expected a number or true/false, got " + type_name(node), &node);
      }
      e.tool.push_back(v);
    }
  }
  e.no_fault = t.boolean("no_fault", false);
  if (t.has("fault")) {
    const std::string name = t.string("fault");
    e.fault_code = fault_code_from_name(name);
    if (!e.fault_code) {
      t.fail("fault", "'" + name + "' is not a supervisor fault code (fault_codes.hpp, snake_case)",
             t.node("fault"));
    }
    if (e.no_fault) {
      t.fail("fault", "contradicts no_fault = true", t.node("fault"));
    }
  }
  e.detect_within_cycles =
      static_cast<std::uint32_t>(t.integer("detect_within_cycles", 1, kMaxDetectCycles, 0));
  e.torque_zero_in_fault_cycle = t.boolean("torque_zero_in_fault_cycle", false);
  e.amps_off_in_fault_cycle = t.boolean("amps_off_in_fault_cycle", false);
  e.reset_requires_deadman_released = t.boolean("reset_requires_deadman_released", false);
  if (t.has("card_watchdog_within_ms")) {
    e.card_watchdog_within_ms = t.number("card_watchdog_within_ms", 0.0, kMaxWatchdog_ms);
    bool stall = false;
    for (const FaultEvent& f : s.faults) {
      stall = stall || f.kind == FaultKind::kFirmwareStall;
    }
    if (!stall) {
      t.fail("card_watchdog_within_ms", "needs a firmware_stall [[fault]]",
             t.node("card_watchdog_within_ms"));
    }
  }
  e.zero_torque_on_release = t.boolean("zero_torque_on_release", false);
  if (e.zero_torque_on_release) {
    bool release = false;
    for (const FaultEvent& f : s.faults) {
      release = release || f.kind == FaultKind::kDeadmanRelease;
    }
    for (const Interval& held : s.deadman) {
      release = release || held.t1_s < s.run.duration_s;
    }
    if (!release) {
      t.fail("zero_torque_on_release", "the dead-man switch is never released in this run",
             t.node("zero_torque_on_release"));
    }
  }
  if (t.has("min_cycles")) {
    e.min_cycles = static_cast<std::uint32_t>(t.integer("min_cycles", 1, kMaxCycles));
  }

  const bool fault_checks = e.fault_code || e.detect_within_cycles != 0 ||
                            e.torque_zero_in_fault_cycle || e.amps_off_in_fault_cycle ||
                            e.reset_requires_deadman_released;
  if (fault_checks && s.faults.empty()) {
    t.fail("", "fault checks need at least one [[fault]] to detect", table);
  }
  if ((e.detect_within_cycles != 0 || e.torque_zero_in_fault_cycle ||
       e.amps_off_in_fault_cycle || e.reset_requires_deadman_released) &&
      !e.fault_code) {
    t.fail("fault", "missing: the fault checks need the code the supervisor must latch", table);
  }
  if (e.reset_requires_deadman_released) {
    bool reset_after_fault = false;
    for (const ControlEvent& c : s.controls) {
      reset_after_fault = reset_after_fault ||
                          (c.command == ControlKind::kReset && c.t_s > s.faults.front().t_s);
    }
    if (!reset_after_fault) {
      t.fail("reset_requires_deadman_released",
             "needs a [[control]] command = \"reset\" after the first fault",
             t.node("reset_requires_deadman_released"));
    }
  }
  t.finish();
}

}  // namespace haptos::scenario::detail
