// The scenario schema, section by section (sim/scenarios/README.md documents the same keys,
// units, defaults and ranges). Every section is read fully, then unknown keys are rejected.
#include "haptos/scenario/parse.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "sections.hpp"
#include "table_reader.hpp"

namespace haptos::scenario {
namespace detail {
namespace {

constexpr std::size_t kMaxName_chars = 64;
constexpr double kMaxJointAngle_rad = 2.0 * std::numbers::pi;
constexpr double kMaxJointSpeed_rad_per_s = 10.0;
// Sensor model knobs: the ATI Net F/T's range is ±133 N x/y (devices.md §3); a bias or noise
// anywhere near it would be a broken sensor rather than a model of one.
constexpr double kMaxNoiseForce_N = 5.0;
constexpr double kMaxNoiseTorque_Nm = 0.5;
constexpr double kMaxBiasForce_N = 50.0;
constexpr double kMaxBiasTorque_Nm = 5.0;
constexpr double kMaxDriftForce_N = 1.0;  // per √s
constexpr double kMaxDriftTorque_Nm = 0.1;
constexpr std::int64_t kMaxSeed = (std::int64_t{1} << 53);
// The PHANToM's inkwell: the board needs at least one docked cycle to calibrate (4 kHz: 0.25 ms);
// by default it sits there 50 ms, time for the supervisor's arming.
constexpr double kMinUndock_s = 1.0e-3;
constexpr double kDefaultUndock_s = 0.05;

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxName_chars || name.front() == '-') {
    return false;
  }
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
    if (!ok) {
      return false;
    }
  }
  return true;
}

bool valid_param_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxName_chars) {
    return false;
  }
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) {
      return false;
    }
  }
  return true;
}

}  // namespace

double read_time(const TableReader& t, std::string_view key, const Scenario& s) {
  return t.number(key, 0.0, s.run.duration_s);
}

void read_interval(const TableReader& t, const Scenario& s, double& t0_s, double& t1_s) {
  t0_s = read_time(t, "t0_s", s);
  t1_s = read_time(t, "t1_s", s);
  if (t1_s <= t0_s) {
    t.fail("t1_s", "must be later than t0_s (" + format_number(t0_s) + " s)", t.node("t1_s"));
  }
}

void read_run(const TableReader& root, Scenario& s) {
  const TableReader t(*root.table("scenario", true), root.file(), "scenario");
  s.run.name = t.string("name");
  if (!valid_name(s.run.name)) {
    t.fail("name", "'" + s.run.name + "' must be 1-64 characters of a-z, 0-9 and '-'",
           t.node("name"));
  }
  s.run.robot = t.string("robot", std::string("puma560"));
  if (s.run.robot != kRobotPuma560 && s.run.robot != kRobotPhantom10a) {
    t.fail("robot", "'" + s.run.robot + "' has no sim board yet (robots: puma560, phantom10a)",
           t.node("robot"));
  }
  s.run.duration_s = t.number("duration_s", 0.0, kMaxDuration_s);
  if (s.run.duration_s <= 0.0) {
    t.fail("duration_s", "must be positive", t.node("duration_s"));
  }
  s.run.seed = static_cast<std::uint64_t>(t.integer("seed", 0, kMaxSeed, 1));
  s.run.rate_Hz = static_cast<std::uint32_t>(t.integer("rate_Hz", kMinRate_Hz, kMaxRate_Hz, 1000));
  const std::string mode = t.string("mode", std::string("lockstep"));
  if (mode == "lockstep") {
    s.run.mode = ClockMode::kLockstep;
  } else if (mode == "realtime") {
    s.run.mode = ClockMode::kRealtime;
  } else {
    t.fail("mode", "'" + mode + "' is not a clock mode (lockstep, realtime)", t.node("mode"));
  }
  t.finish();
}

void read_tool(const TableReader& root, Scenario& s) {
  const TableReader t(*root.table("tool", true), root.file(), "tool");
  s.tool.name = t.string("name");
  if (!tool_id_from_name(s.tool.name)) {
    t.fail("name", "'" + s.tool.name + "' is not a tool (" + tool_names() + ")", t.node("name"));
  }
  if (const toml::table* params = t.table("params", false)) {
    const TableReader p(*params, root.file(), "tool.params");
    for (const auto& [key, value] : *params) {
      const std::string name(key.str());
      if (!valid_param_name(name)) {
        p.fail(name, "parameter names are letters, digits and '_'", &value);
      }
      const auto v = p.integer(name, INT32_MIN, INT32_MAX);
      s.tool.params.push_back({name, v, static_cast<int>(value.source().begin.line),
                               static_cast<int>(value.source().begin.column)});
    }
  }
  t.finish();
}

void read_plant(const TableReader& root, Scenario& s) {
  const toml::table empty;
  const toml::table* table = root.table("plant", false);
  const TableReader t(table != nullptr ? *table : empty, root.file(), "plant");
  const auto min_substeps = (kMinPlantRate_Hz + s.run.rate_Hz - 1) / s.run.rate_Hz;
  s.plant.substeps = static_cast<std::uint32_t>(t.integer("substeps", 1, kMaxSubsteps, min_substeps));
  if (s.plant.substeps * s.run.rate_Hz < kMinPlantRate_Hz) {
    t.fail("substeps", std::to_string(s.plant.substeps) + " x " + std::to_string(s.run.rate_Hz) +
                           " Hz is below the 10 kHz the plant integrates at (need >= " +
                           std::to_string(min_substeps) + ")",
           t.node("substeps"));
  }
  if (s.run.robot == kRobotPhantom10a) {
    // The PHANToM starts docked in its inkwell (the firmware's board calibrates there,
    // boards/phantom sim_link_port.hpp): no start pose of its own, an undocking time instead.
    for (const std::string_view key : {"q0_rad", "qd0_rad_per_s"}) {
      if (t.has(key)) {
        t.fail(std::string(key), "the phantom10a starts at rest in its inkwell (set undock_s)",
               t.node(key));
      }
    }
    s.plant.undock_s = t.number("undock_s", kMinUndock_s, s.run.duration_s, kDefaultUndock_s);
    t.finish();
    return;
  }
  if (t.has("undock_s")) {
    t.fail("undock_s", "only the phantom10a has an inkwell", t.node("undock_s"));
  }
  s.plant.q0_rad = t.numbers<kPumaJoints>("q0_rad", -kMaxJointAngle_rad, kMaxJointAngle_rad,
                                          JointVec{0.0, -0.5, 0.5, 0.0, 0.3, 0.0});
  s.plant.qd0_rad_per_s = t.numbers<kPumaJoints>("qd0_rad_per_s", -kMaxJointSpeed_rad_per_s,
                                                 kMaxJointSpeed_rad_per_s, JointVec{});
  t.finish();
}

void read_sensor(const TableReader& root, Scenario& s) {
  const toml::table empty;
  const toml::table* table = root.table("sensor", false);
  const TableReader t(table != nullptr ? *table : empty, root.file(), "sensor");
  s.sensor.noise = t.boolean("noise", true);
  const auto optional = [&t](std::string_view key, double max) -> std::optional<double> {
    if (!t.has(key)) {
      return std::nullopt;
    }
    return t.number(key, 0.0, max);
  };
  s.sensor.noise_force_N = optional("noise_force_N", kMaxNoiseForce_N);
  s.sensor.noise_torque_Nm = optional("noise_torque_Nm", kMaxNoiseTorque_Nm);
  s.sensor.drift_force_N_per_sqrt_s = optional("drift_force_N_per_sqrt_s", kMaxDriftForce_N);
  s.sensor.drift_torque_Nm_per_sqrt_s = optional("drift_torque_Nm_per_sqrt_s", kMaxDriftTorque_Nm);
  s.sensor.bias_N = t.numbers<3>("bias_N", -kMaxBiasForce_N, kMaxBiasForce_N, Vec3{});
  s.sensor.bias_Nm = t.numbers<3>("bias_Nm", -kMaxBiasTorque_Nm, kMaxBiasTorque_Nm, Vec3{});
  t.finish();
}

void read_output(const TableReader& root, Scenario& s) {
  const toml::table* table = root.table("output", false);
  if (table == nullptr) {
    return;
  }
  const TableReader t(*table, root.file(), "output");
  s.output.dir = t.string("dir");
  if (s.output.dir.empty()) {
    t.fail("dir", "must not be empty", t.node("dir"));
  }
  t.finish();
}

}  // namespace detail

Scenario parse_scenario(std::string_view text, const std::string& file) {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw ScenarioError(file + ":" + std::to_string(begin.line) + ":" +
                        std::to_string(begin.column) + ": " + std::string(e.description()));
  }
  Scenario s;
  s.file = file;
  const detail::TableReader r(root, s.file, "");
  // Order matters: later sections check times against the duration and names against the tool.
  detail::read_run(r, s);
  detail::read_tool(r, s);
  detail::read_plant(r, s);
  detail::read_sensor(r, s);
  detail::read_operator(r, s);
  detail::read_deadman(r, s);
  detail::read_controls(r, s);
  detail::read_faults(r, s);
  detail::read_expect(r, s);
  detail::read_output(r, s);
  r.finish();
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ScenarioError(path + ": cannot open the scenario file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path);
}

}  // namespace haptos::scenario
