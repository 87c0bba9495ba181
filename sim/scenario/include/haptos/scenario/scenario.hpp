// A sim-board scenario as plain data: what the run is (robot, tool, rate, clock), what the plant
// and the ATI sensor start from, what the operator's hand and dead-man switch do, which Control
// frames are sent when, which faults are injected when, what the run must show ([expect]) and
// where its outputs go. The TOML schema (every key, unit, default and range) is
// sim/scenarios/README.md; parse.hpp turns a file into this struct or one file:line:col error.
//
// All times are simulated time from the start of the run, in seconds; all vectors are in the
// robot's base axes unless their name says otherwise.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace haptos::scenario {

inline constexpr std::size_t kPumaJoints = 6;
using Vec3 = std::array<double, 3>;
using JointVec = std::array<double, kPumaJoints>;

// The robots with a sim board (RunSpec::robot): the PUMA 560 on its TRC card (6 joints) and the
// PHANToM 1.0A on its interface card (3 joints, boards/phantom).
inline constexpr const char* kRobotPuma560 = "puma560";
inline constexpr const char* kRobotPhantom10a = "phantom10a";
inline constexpr std::size_t kPhantomJoints = 3;

enum class ClockMode : std::uint8_t { kLockstep, kRealtime };

struct RunSpec {
  std::string name;              // [a-z0-9-], names the default output dir
  std::string robot = "puma560";
  double duration_s = 0.0;
  std::uint64_t seed = 1;        // seeds the sensor noise
  std::uint32_t rate_Hz = 1000;  // the servo rate haptos-fw runs at
  ClockMode mode = ClockMode::kLockstep;
};

// One tunable of the tool, by the name the firmware's --config file knows it, in its own unit.
struct ToolParam {
  std::string name;
  std::int64_t value = 0;
  int line = 0;  // for errors found against the firmware's parameter table
  int column = 0;
};

struct ToolSpec {
  std::string name = "idle";
  std::vector<ToolParam> params;
};

struct PlantSpec {
  std::uint32_t substeps = 10;  // plant substeps per servo period (substeps * rate >= 10 kHz)
  JointVec q0_rad{};        // puma560
  JointVec qd0_rad_per_s{};
  double undock_s = 0.0;    // phantom10a: the stylus leaves its inkwell at this time (at rest before)
};

// The ATI F/T model at the handle (sim/devices/ati, devices.md §3): white noise and random-walk
// drift (σ; empty: the model's defaults), constant bias. noise = false turns noise and drift off.
struct SensorSpec {
  bool noise = true;
  std::optional<double> noise_force_N;
  std::optional<double> noise_torque_Nm;
  std::optional<double> drift_force_N_per_sqrt_s;
  std::optional<double> drift_torque_Nm_per_sqrt_s;
  Vec3 bias_N{};
  Vec3 bias_Nm{};
};

enum class SegmentKind : std::uint8_t {
  kOff,    // hand off the handle: no force
  kPull,   // spring-damper toward a reference moving linearly from_offset_m → offset_m
  kForce,  // a scripted wrench on the handle
  kPath,   // spring-damper toward a reference through absolute points (plus an optional wrench)
};

// One point of a path segment: the hand's spring reference at time t_s, base frame, metres.
struct PathPoint {
  double t_s = 0.0;
  Vec3 p_base_m{};
};

struct OperatorSegment {
  double t0_s = 0.0;
  double t1_s = 0.0;
  SegmentKind kind = SegmentKind::kOff;
  Vec3 from_offset_m{};  // pull: reference at t0, from the handle's start position
  Vec3 offset_m{};       // pull: reference at t1
  Vec3 force_N{};        // force; path: added to the spring (zero: none)
  Vec3 torque_Nm{};      // force; path: added to the spring
  std::vector<PathPoint> points;  // path: strictly increasing t_s within [t0_s, t1_s]
  int line = 0;
};

struct OperatorSpec {
  double stiffness_N_per_m = 300.0;
  double damping_N_s_per_m = 10.0;
  std::vector<OperatorSegment> segments;  // sorted, not overlapping; gaps are "off"
};

struct Interval {
  double t0_s = 0.0;
  double t1_s = 0.0;
};

enum class ControlKind : std::uint8_t { kArm, kDisarm, kReset, kSelectTool, kSetParam, kSafeStop, kPing };

struct ControlEvent {
  double t_s = 0.0;
  ControlKind command = ControlKind::kArm;
  std::string tool;                   // select_tool
  std::uint16_t param_id = 0;         // set_param
  std::int32_t value = 0;             // set_param
  std::uint32_t fault_mask = 0xFFFFFFFFU;  // reset
  int line = 0;
};

enum class FaultKind : std::uint8_t {
  kLostFrames,      // `count` snapshots marked dropped (the board returns kTimeout)
  kLateFrame,       // `count` snapshots with t_sim_ns shifted by delay_us
  kCorruptFrame,    // `count` snapshots with a broken CRC
  kEncoderGlitch,   // joint's encoder reads `counts` off for `count` cycles
  kFtSpike,         // force_N added to the sensor for `count` cycles
  kFtOverload,      // force_N added to the sensor for duration_s (saturates the gauges)
  kDeadmanRelease,  // the switch reads released for duration_s, whatever the timeline says
  kFirmwareStall,   // no exchange with the firmware for duration_s; the plant keeps running
  kAmpFault,        // joint's amplifier reports a fault for duration_s
};
inline constexpr std::size_t kFaultKinds = 9;

struct FaultEvent {
  double t_s = 0.0;
  FaultKind kind = FaultKind::kLostFrames;
  std::uint32_t count = 1;
  double duration_s = 0.0;
  std::uint32_t joint = 1;       // 1-based, as the PUMA documentation numbers them
  std::int32_t counts = 0;
  std::uint32_t delay_us = 0;
  Vec3 force_N{};
  int line = 0;
};

// The wall tool's plane comes from the scenario's tool params (normal_*_permille, offset_mm, with
// the tool's defaults); the measured penetration is d - n·p of the plant's true handle position.
struct WallExpect {
  double penetration_mm = 0.0;    // F / k of the steady push
  double tolerance_percent = 5.0;
};

struct ToolExpectValue {
  std::string key;
  double value = 0.0;
  int line = 0;
  int column = 0;
};

struct Expectations {
  double window_t0_s = 0.0;                   // metrics over [window_t0_s, window_t1_s]
  std::optional<double> window_t1_s;          // default: the end of the run
  std::optional<double> max_handle_drift_mm;  // |p(t) - p(window_t0_s)| over the window
  std::optional<double> max_felt_force_N;     // |operator force| over the window
  std::optional<WallExpect> wall;
  std::optional<double> max_energy_gain_J;    // device → hand work over the window
  bool no_fault = false;                      // nothing latched in the whole run
  std::optional<std::uint16_t> fault_code;    // this code latched after the first [[fault]]
  std::uint32_t detect_within_cycles = 0;     // 0: any time after injection
  bool torque_zero_in_fault_cycle = false;
  bool amps_off_in_fault_cycle = false;
  bool reset_requires_deadman_released = false;
  // firmware_stall: the card's own watchdog zeroes the DACs and drops power within this time of
  // the firmware's last end-of-cycle write (the firmware itself can only act after the stall).
  std::optional<double> card_watchdog_within_ms;
  bool zero_torque_on_release = false;        // torque zero + amps off the cycle the switch opens
  std::optional<std::uint32_t> min_cycles;    // telemetry frames the run must produce
  // [expect.tool]: key = number checks of the tool's own checker (sim/simboard tool_checks.hpp),
  // which knows the keys; the parser only requires numbers (true/false read as 1/0).
  std::vector<ToolExpectValue> tool;
};

struct OutputSpec {
  std::string dir;  // empty: out/run/<name> under the working directory
};

struct Scenario {
  std::string file;
  RunSpec run;
  ToolSpec tool;
  PlantSpec plant;
  SensorSpec sensor;
  OperatorSpec op;
  std::vector<Interval> deadman;  // held intervals, sorted, not overlapping
  std::vector<ControlEvent> controls;  // sorted by t_s
  std::vector<FaultEvent> faults;      // sorted by t_s
  Expectations expect;
  OutputSpec output;
};

// The value of [expect.tool] key `key`, or nothing when the scenario does not set it.
[[nodiscard]] inline std::optional<double> tool_expect(const Scenario& s, const std::string& key) {
  for (const ToolExpectValue& v : s.expect.tool) {
    if (v.key == key) {
      return v.value;
    }
  }
  return std::nullopt;
}

}  // namespace haptos::scenario
