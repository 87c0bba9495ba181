#include "checks.hpp"

#include <initializer_list>

#include "haptos/fx/q.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::safety::detail {
namespace {

using wire::WireUnit;

constexpr std::uint32_t kBoardFaultBits = wire::kBoardFaultAmp | wire::kBoardFaultEncoder |
                                          wire::kBoardFaultOvertemp | wire::kBoardFaultComm |
                                          wire::kBoardFaultPower |
                                          wire::kBoardFaultProtectiveStop;

std::int32_t as_value(std::uint32_t v) noexcept { return static_cast<std::int32_t>(v); }
std::int32_t as_value(std::size_t v) noexcept { return static_cast<std::int32_t>(v); }

void check_board(SupervisorData& data, const SupervisorInput& in, std::size_t model_joints) {
  if (in.n_joints != model_joints) {
    trip(data, in.cycle, FaultCode::kConfigMismatch,
         {{as_value(in.n_joints), WireUnit::none}, {as_value(model_joints), WireUnit::none}});
  }
  if ((in.board_status & kBoardFaultBits) != 0U) {
    trip(data, in.cycle, FaultCode::kBoardFault, {{as_value(in.board_status), WireUnit::none}});
  }
  if (in.watchdog == wire::BoardWatchdog::kExpired) {
    trip(data, in.cycle, FaultCode::kBoardWatchdog, {});
  }
  if ((in.din & wire::kDinEstopPressed) != 0U) {
    trip(data, in.cycle, FaultCode::kEstop, {{as_value(in.din), WireUnit::none}});
  }
}

void check_timing(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in) {
  if (in.fresh) {
    data.stale_cycles = 0;
  } else {
    ++data.stale_cycles;
  }
  if (data.stale_cycles > limits.stale_cycles_max) {
    trip(data, in.cycle, FaultCode::kCommWatchdog,
         {{as_value(data.stale_cycles), WireUnit::none},
          {as_value(limits.stale_cycles_max), WireUnit::none}});
  }
  if (in.fresh && in.lost_frames > limits.lost_frames_max) {
    trip(data, in.cycle, FaultCode::kSequenceGap,
         {{as_value(in.lost_frames), WireUnit::none},
          {as_value(limits.lost_frames_max), WireUnit::none}});
  }
  // Seed 000 §6.4: the sampling time is measured every cycle and power is cut when it varies
  // too much. A lost frame doubles the period; the sequence check owns that case.
  if (in.fresh && in.period_ns != 0U && in.lost_frames == 0U) {
    const std::int64_t deviation_ns =
        std::int64_t{in.period_ns} - std::int64_t{limits.period_ns};
    const std::int64_t magnitude_ns = deviation_ns < 0 ? -deviation_ns : deviation_ns;
    if (magnitude_ns > std::int64_t{limits.period_jitter_max_ns}) {
      trip(data, in.cycle, FaultCode::kCycleJitter,
           {{as_value(in.period_ns), WireUnit::ns},
            {as_value(limits.period_ns), WireUnit::ns},
            {as_value(limits.period_jitter_max_ns), WireUnit::ns}});
    }
  }
  if (limits.compute_checked && in.compute_ns > limits.compute_max_ns) {
    trip(data, in.cycle, FaultCode::kCycleOverrun,
         {{as_value(in.compute_ns), WireUnit::ns}, {as_value(limits.compute_max_ns), WireUnit::ns}});
  }
}

void check_joints(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in) {
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= limits.n_joints) {
      break;
    }
    const JointLimits& lim = limits.joints[j];
    const QJointPos q = in.q_rad[j];
    if (q < lim.q_hard_min_rad || q > lim.q_hard_max_rad) {
      const QJointPos bound = q < lim.q_hard_min_rad ? lim.q_hard_min_rad : lim.q_hard_max_rad;
      trip(data, in.cycle, FaultCode::kJointHardLimit,
           {{as_value(j), WireUnit::none}, {to_micro(q), WireUnit::urad},
            {to_micro(bound), WireUnit::urad}});
    }
    if (fx::abs(in.qd_rad_per_s[j]) > lim.qd_max_rad_per_s) {
      trip(data, in.cycle, FaultCode::kJointVelocity,
           {{as_value(j), WireUnit::none}, {to_micro(in.qd_rad_per_s[j]), WireUnit::urad_per_s},
            {to_micro(lim.qd_max_rad_per_s), WireUnit::urad_per_s}});
    }
    if (in.fresh && fx::abs(in.q_step_rad[j]) > lim.encoder_step_max_rad) {
      trip(data, in.cycle, FaultCode::kEncoderJump,
           {{as_value(j), WireUnit::none}, {to_micro(in.q_step_rad[j]), WireUnit::urad},
            {to_micro(lim.encoder_step_max_rad), WireUnit::urad}});
    }
  }
}

void check_ft(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in) {
  if (!limits.ft_checked) {
    return;
  }
  if (in.ft_status == wire::FtStatus::kFault) {
    trip(data, in.cycle, FaultCode::kFtSensorFault, {});
  }
  if (in.ft_status == wire::FtStatus::kSaturated) {
    // A saturated channel has reached the sensor's range: the load is at least the limit.
    trip(data, in.cycle, FaultCode::kFtOverloadForce,
         {{static_cast<std::int32_t>(in.ft_status), WireUnit::none}});
  }
  constexpr std::size_t kAxes = 3;
  for (std::size_t a = 0; a < kAxes; ++a) {
    if (fx::abs(in.force_sensor_N[a]) > limits.ft_force_max_N[a]) {
      trip(data, in.cycle, FaultCode::kFtOverloadForce,
           {{as_value(a), WireUnit::none}, {to_milli(in.force_sensor_N[a]), WireUnit::mN},
            {to_milli(limits.ft_force_max_N[a]), WireUnit::mN}});
    }
    if (fx::abs(in.torque_sensor_Nm[a]) > limits.ft_torque_max_Nm[a]) {
      trip(data, in.cycle, FaultCode::kFtOverloadTorque,
           {{as_value(a), WireUnit::none}, {to_micro(in.torque_sensor_Nm[a]), WireUnit::uNm},
            {to_micro(limits.ft_torque_max_Nm[a]), WireUnit::uNm}});
    }
  }
}

void check_geometry(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in) {
  for (std::size_t m = 0; m < kSingularityMeasures; ++m) {
    const SingularityMeasure& measure = in.singularity.measures[m];
    if (measure.enabled && measure.value < limits.singularity[m].hard) {
      // Which measure (SingularityMeasureId), its value and the margin, raw Q24 (rad or m).
      trip(data, in.cycle, FaultCode::kSingularity,
           {{as_value(m), WireUnit::none}, {measure.value.raw, WireUnit::fx_raw},
            {limits.singularity[m].hard.raw, WireUnit::fx_raw}});
    }
  }
  if (!in.workspace_checked) {
    return;
  }
  constexpr std::size_t kAxes = 3;
  for (std::size_t a = 0; a < kAxes; ++a) {
    const QPos p = in.p_base_tool_m[a];
    if (p < limits.workspace_min_m[a] || p > limits.workspace_max_m[a]) {
      const QPos bound = p < limits.workspace_min_m[a] ? limits.workspace_min_m[a]
                                                      : limits.workspace_max_m[a];
      trip(data, in.cycle, FaultCode::kWorkspace,
           {{as_value(a), WireUnit::none}, {to_micro(p), WireUnit::um},
            {to_micro(bound), WireUnit::um}});
    }
  }
}

}  // namespace

void trip(SupervisorData& data, std::uint64_t cycle, FaultCode code,
          std::initializer_list<EventValue> values) noexcept {
  data.last_fault = code;
  if (data.latched.test(code)) {
    return;
  }
  data.latched.set(code);
  log_event(data.log, cycle, static_cast<std::uint16_t>(code), wire::Severity::kFault, values);
}

void run_checks(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in,
                fx::Status fx_status) noexcept {
  check_board(data, in, limits.n_joints);
  check_timing(limits, data, in);
  check_joints(limits, data, in);
  check_ft(limits, data, in);
  check_geometry(limits, data, in);
  if (fx::any(fx_status)) {
    trip(data, in.cycle, FaultCode::kFxOverflow,
         {{static_cast<std::int32_t>(fx_status), WireUnit::none}});
  }
}

}  // namespace haptos::safety::detail
