// Random valid frames of every kind, for round-trip tests and the fuzz seed corpus. Every field
// the decoder accepts with more than one value gets a random one, with the extremes of each
// integer range drawn often, so that the tests see sign bits, carries and all-ones bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "haptos/wire/wire.hpp"

namespace haptos::wire::testing {

using Rng = std::mt19937_64;

// One draw in kExtremeOneIn picks min, max, 0 or -1 instead of a uniform value.
inline constexpr unsigned kExtremeOneIn = 8;

template <class T>
T random_int(Rng& rng) {
  using Limits = std::numeric_limits<T>;
  if (std::uniform_int_distribution<unsigned>(1, kExtremeOneIn)(rng) == 1) {
    const T extremes[] = {Limits::min(), Limits::max(), T{0}, static_cast<T>(-1)};
    return extremes[std::uniform_int_distribution<std::size_t>(0, 3)(rng)];
  }
  return static_cast<T>(rng());
}

inline std::uint8_t random_below(Rng& rng, unsigned bound_exclusive) {
  return static_cast<std::uint8_t>(
      std::uniform_int_distribution<unsigned>(0, bound_exclusive - 1)(rng));
}

template <class T, std::size_t N>
void fill_first(std::array<T, N>& a, std::size_t used, Rng& rng) {
  for (std::size_t i = 0; i < used; ++i) {
    a[i] = random_int<T>(rng);
  }
}

inline std::uint8_t random_joints(Rng& rng) {
  return random_below(rng, kWireMaxJoints + 1);
}

inline SensorFrame random_sensor(Rng& rng) {
  SensorFrame f{};
  f.seq = random_int<std::uint32_t>(rng);
  f.t_ns = random_int<std::uint64_t>(rng);
  f.t_sim_ns = random_int<std::uint64_t>(rng);
  f.sim_step = random_int<std::uint32_t>(rng);
  f.n_joints = random_joints(rng);
  const std::uint32_t joints = joint_mask(f.n_joints);
  f.din = random_int<std::uint32_t>(rng) &
          (kDinSwitchesDefined | (joints << kDinAmpOkShift) | (joints << kDinBrakeReleasedShift));
  f.board_status = random_int<std::uint32_t>(rng) & kBoardStatusDefined;
  f.valid = random_int<std::uint8_t>(rng) & kSensorValidDefined;
  f.ft_status = static_cast<FtStatus>(random_below(rng, kFtStatusLast + 1U));
  f.watchdog = static_cast<BoardWatchdog>(random_below(rng, kBoardWatchdogLast + 1U));
  fill_first(f.enc_counts, f.n_joints, rng);
  fill_first(f.q_urad, f.n_joints, rng);
  fill_first(f.qd_urad_per_s, f.n_joints, rng);
  fill_first(f.force_sensor_mN, kWireAxes, rng);
  fill_first(f.torque_sensor_uNm, kWireAxes, rng);
  return f;
}

inline CommandFrame random_command(Rng& rng) {
  CommandFrame f{};
  f.seq = random_int<std::uint32_t>(rng);
  f.t_ns = random_int<std::uint64_t>(rng);
  f.sensor_seq = random_int<std::uint32_t>(rng);
  f.wdog_kick = random_int<std::uint32_t>(rng);
  f.mode = static_cast<CommandMode>(random_below(rng, kCommandModeLast + 1U));
  f.n_joints = random_joints(rng);
  const auto joints = static_cast<std::uint8_t>(joint_mask(f.n_joints));
  f.amp_enable_mask = random_int<std::uint8_t>(rng) & joints;
  f.brake_release_mask = random_int<std::uint8_t>(rng) & joints;
  fill_first(f.tau_uNm, f.n_joints, rng);
  return f;
}

inline TelemetryFrame random_telemetry(Rng& rng) {
  TelemetryFrame f{};
  f.seq = random_int<std::uint32_t>(rng);
  f.t_ns = random_int<std::uint64_t>(rng);
  f.cycle = random_int<std::uint64_t>(rng);
  f.fault_latched = random_int<std::uint32_t>(rng);
  f.compute_ns = random_int<std::uint32_t>(rng);
  f.fx_sticky = random_int<std::uint32_t>(rng);
  f.last_fault_code = random_int<std::uint16_t>(rng);
  f.tool_id = random_int<std::uint16_t>(rng);
  f.n_joints = random_joints(rng);
  f.safety_state = random_int<std::uint8_t>(rng);
  f.ft_status = static_cast<FtStatus>(random_below(rng, kFtStatusLast + 1U));
  fill_first(f.q_urad, f.n_joints, rng);
  fill_first(f.qd_urad_per_s, f.n_joints, rng);
  fill_first(f.tau_cmd_uNm, f.n_joints, rng);
  fill_first(f.force_sensor_mN, kWireAxes, rng);
  fill_first(f.torque_sensor_uNm, kWireAxes, rng);
  fill_first(f.tool_state, kToolStateWords, rng);
  return f;
}

inline EventFrame random_event(Rng& rng) {
  EventFrame f{};
  f.seq = random_int<std::uint32_t>(rng);
  f.t_ns = random_int<std::uint64_t>(rng);
  f.cycle = random_int<std::uint64_t>(rng);
  f.code = random_int<std::uint16_t>(rng);
  f.severity = static_cast<Severity>(random_below(rng, kSeverityLast + 1U));
  f.n_values = random_below(rng, kEventValues + 1);
  fill_first(f.values, f.n_values, rng);
  for (std::size_t i = 0; i < f.n_values; ++i) {
    f.units[i] = static_cast<WireUnit>(random_below(rng, kWireUnitLast + 1U));
  }
  // Printable ASCII (0x20-0x7E) and some bytes above 0x7F (UTF-8 text): any non-NUL byte is
  // allowed.
  const std::size_t length = random_below(rng, kEventTextMax_chars + 1);
  for (std::size_t i = 0; i < length; ++i) {
    f.text[i] = static_cast<char>(std::uniform_int_distribution<int>(1, 255)(rng));
  }
  return f;
}

inline ControlFrame random_control(Rng& rng) {
  ControlFrame f{};
  f.seq = random_int<std::uint32_t>(rng);
  f.t_ns = random_int<std::uint64_t>(rng);
  f.command = static_cast<ControlCommand>(
      std::uniform_int_distribution<unsigned>(kControlCommandFirst, kControlCommandLast)(rng));
  switch (f.command) {
    case ControlCommand::kResetFaults:
      f.fault_mask = random_int<std::uint32_t>(rng);
      break;
    case ControlCommand::kSelectTool:
      f.tool_id = random_int<std::uint16_t>(rng);
      break;
    case ControlCommand::kSetParam:
      f.param_id = random_int<std::uint16_t>(rng);
      f.param_value = random_int<std::int32_t>(rng);
      break;
    case ControlCommand::kPing:
      f.ping_token = random_int<std::uint32_t>(rng);
      break;
    case ControlCommand::kArm:
    case ControlCommand::kDisarm:
    case ControlCommand::kSafeStop:
      break;
  }
  return f;
}

inline PortSnapshotFrame random_port_snapshot(Rng& rng) {
  PortSnapshotFrame f{};
  f.seq = random_int<std::uint32_t>(rng);
  f.t_ns = random_int<std::uint64_t>(rng);
  f.t_sim_ns = random_int<std::uint64_t>(rng);
  f.sim_step = random_int<std::uint32_t>(rng);
  f.flags = random_int<std::uint8_t>(rng) & kPortSnapshotFlagsDefined;
  fill_first(f.trc_regs, kTrcRegWords, rng);
  f.din = random_int<std::uint32_t>(rng) & kPortSnapshotDinDefined;
  f.ft_valid = random_below(rng, 2);
  if (f.ft_valid != 0U) {
    fill_first(f.ft_rdt, kFtRdtRecord_B, rng);
  }
  f.inject = random_int<std::uint32_t>(rng);
  return f;
}

inline PortWriteFrame random_port_write(Rng& rng) {
  PortWriteFrame f{};
  f.seq = random_int<std::uint32_t>(rng);
  f.t_ns = random_int<std::uint64_t>(rng);
  f.cycle = random_int<std::uint32_t>(rng);
  f.flags = random_int<std::uint8_t>(rng) & kPortWriteFlagsDefined;
  f.n_writes = random_below(rng, kPortWriteMax + 1);
  for (std::size_t k = 0; k < f.n_writes; ++k) {
    f.write_offset[k] = static_cast<std::uint8_t>(2U * random_below(rng, kPortWindow_B / 2U));
    f.write_value[k] = random_int<std::uint16_t>(rng);
  }
  return f;
}

// A random frame of a random kind.
inline AnyFrame random_any(Rng& rng) {
  AnyFrame a{};
  switch (static_cast<FrameKind>(
      std::uniform_int_distribution<unsigned>(kFrameKindFirst, kFrameKindLast)(rng))) {
    case FrameKind::kSensor:
      store(a, random_sensor(rng));
      break;
    case FrameKind::kCommand:
      store(a, random_command(rng));
      break;
    case FrameKind::kTelemetry:
      store(a, random_telemetry(rng));
      break;
    case FrameKind::kEvent:
      store(a, random_event(rng));
      break;
    case FrameKind::kControl:
      store(a, random_control(rng));
      break;
    case FrameKind::kPortSnapshot:
      store(a, random_port_snapshot(rng));
      break;
    case FrameKind::kPortWrite:
      store(a, random_port_write(rng));
      break;
  }
  return a;
}

// The encoded bytes of a frame that must encode.
template <class F>
std::vector<std::uint8_t> encoded(const F& f) {
  std::vector<std::uint8_t> bytes(kWireMaxFrame_B);
  bytes.resize(encode(f, bytes.data(), bytes.size()));
  return bytes;
}

}  // namespace haptos::wire::testing
