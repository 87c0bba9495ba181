#include "haptos/safety/supervisor.hpp"

#include "checks.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/safety/command_shaping.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::safety {
namespace {

using wire::WireUnit;

void log_info(SupervisorData& data, std::uint64_t cycle, InfoCode code,
              std::initializer_list<EventValue> values) {
  log_event(data.log, cycle, static_cast<std::uint16_t>(code), wire::Severity::kInfo, values);
}

void enter(SupervisorData& data, std::uint64_t cycle, SafetyState next) {
  if (next == data.state) {
    return;
  }
  log_info(data, cycle, InfoCode::kStateChange,
           {{static_cast<std::int32_t>(data.state), WireUnit::none},
            {static_cast<std::int32_t>(next), WireUnit::none}});
  data.state = next;
  if (next == SafetyState::kArmed) {
    data.armed_at_cycle = cycle;
    data.armed_elapsed_ns = 0;
    data.ramp = QFraction::zero();
  }
}

bool deadman_held(const SupervisorInput& in) { return (in.din & wire::kDinDeadmanHeld) != 0U; }

bool torque_state(SafetyState s) { return s == SafetyState::kArmed || s == SafetyState::kActive; }

bool docked(const SafetyLimits& limits, const SupervisorInput& in) {
  return limits.inkwell_idles && (in.din & wire::kDinInkwellClosed) != 0U;
}

// The device's own force limit (JointLimits::tau_overload_Nm): the tool's command, before any
// saturation, on the joints that check it, past the limit for more than overload_cycles_max
// consecutive cycles. The values name the first joint over the limit in the tripping cycle.
void check_overload(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in,
                    const JointArray<QTorque>& tau_tool_Nm) {
  const std::size_t n = limits.n_joints < kMaxJoints ? limits.n_joints : kMaxJoints;
  std::size_t over = kMaxJoints;
  for (std::size_t j = 0; j < n; ++j) {
    const QTorque limit = limits.joints[j].tau_overload_Nm;
    if (limit > QTorque::zero() && fx::abs(tau_tool_Nm[j]) > limit) {
      over = j;
      break;
    }
  }
  data.overload_cycles = over == kMaxJoints ? 0U : data.overload_cycles + 1U;
  if (data.overload_cycles > limits.overload_cycles_max) {
    detail::trip(data, in.cycle, FaultCode::kDeviceOverload,
                 {{static_cast<std::int32_t>(over), WireUnit::none},
                  {to_micro(tau_tool_Nm[over]), WireUnit::uNm},
                  {to_micro(limits.joints[over].tau_overload_Nm), WireUnit::uNm}});
  }
}

void handle_request(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in) {
  const Request request = data.pending;
  data.pending = Request::kNone;
  switch (request) {
    case Request::kNone:
      return;
    case Request::kSafeStop:
      enter(data, in.cycle, SafetyState::kSafeStop);
      return;
    case Request::kReset: {
      if (deadman_held(in)) {
        log_info(data, in.cycle, InfoCode::kResetRefused,
                 {{static_cast<std::int32_t>(ResetRefusal::kDeadmanHeld), WireUnit::none}});
        return;
      }
      const std::uint32_t cleared = data.latched.bits & data.reset_mask;
      data.latched.bits &= ~data.reset_mask;
      log_info(data, in.cycle, InfoCode::kFaultsReset,
               {{static_cast<std::int32_t>(cleared), WireUnit::none},
                {static_cast<std::int32_t>(data.latched.bits), WireUnit::none}});
      if (!data.latched.any() &&
          (data.state == SafetyState::kFault || data.state == SafetyState::kSafeStop)) {
        data.last_fault = FaultCode::kNone;
        enter(data, in.cycle, SafetyState::kIdle);
      }
      return;
    }
    case Request::kArm:
      if (data.state == SafetyState::kIdle && deadman_held(in) && !data.latched.any() &&
          !docked(limits, in)) {
        enter(data, in.cycle, SafetyState::kArmed);
      }
      return;
    case Request::kDisarm:
      if (torque_state(data.state)) {
        enter(data, in.cycle, SafetyState::kIdle);
      }
      return;
  }
}

void transition(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in) {
  if (data.latched.any()) {
    enter(data, in.cycle, SafetyState::kFault);
    return;
  }
  if (data.state == SafetyState::kBoot && in.fresh) {
    enter(data, in.cycle, SafetyState::kIdle);
    return;
  }
  if (torque_state(data.state) && !deadman_held(in)) {
    log_info(data, in.cycle, InfoCode::kDeadmanReleased, {});
    enter(data, in.cycle, SafetyState::kIdle);
    return;
  }
  if (torque_state(data.state) && docked(limits, in)) {
    log_info(data, in.cycle, InfoCode::kInkwellDocked, {});
    enter(data, in.cycle, SafetyState::kIdle);
    return;
  }
  if (data.state == SafetyState::kArmed) {
    const std::uint32_t ramp_ns = limits.arm_ramp_ns;
    const std::uint32_t left_ns = ramp_ns - data.armed_elapsed_ns;
    data.armed_elapsed_ns += left_ns < limits.period_ns ? left_ns : limits.period_ns;
    data.ramp = ramp_ns == 0U ? QFraction::one()
                              : fx::div<QFraction>(
                                    fx::Q<0>::from_raw(static_cast<std::int32_t>(data.armed_elapsed_ns)),
                                    fx::Q<0>::from_raw(static_cast<std::int32_t>(ramp_ns)));
    if (data.armed_elapsed_ns >= ramp_ns) {
      data.ramp = QFraction::one();
      enter(data, in.cycle, SafetyState::kActive);
    }
  }
}

JointArray<QTorque> shaped_command(const SafetyLimits& limits, const SupervisorData& data,
                                   const SupervisorInput& in,
                                   const JointArray<QTorque>& tau_tool_Nm) {
  const JointArray<QTorque> field = field_torque(limits, in);
  JointArray<QTorque> tau{};
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= limits.n_joints) {
      break;
    }
    tau[j] = fx::mul<QTorque>(tau_tool_Nm[j] + field[j], data.ramp);
  }
  return saturate_and_rate_limit(limits, tau, data.tau_last_Nm);
}

std::uint8_t joint_bits(std::size_t n_joints) {
  return static_cast<std::uint8_t>((1U << n_joints) - 1U);
}

}  // namespace

void supervisor_request(SupervisorData& data, Request request, std::uint32_t reset_mask) noexcept {
  data.pending = request;
  data.reset_mask = request == Request::kReset ? reset_mask : 0U;
}

void supervisor_step(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in,
                     const JointArray<QTorque>& tau_tool_Nm, wire::CommandFrame& cmd) noexcept {
  handle_request(limits, data, in);
  // The estimator's and the tool's flags: the command path up to here.
  detail::run_checks(limits, data, in, fx::sticky());
  if (torque_state(data.state)) {
    check_overload(limits, data, in, tau_tool_Nm);
  } else {
    data.overload_cycles = 0;
  }
  transition(limits, data, in);

  JointArray<QTorque> tau{};
  if (torque_state(data.state)) {
    tau = shaped_command(limits, data, in, tau_tool_Nm);
    // The shaping is part of the command path too: a flag it raised stops this very command.
    if (fx::any(fx::sticky())) {
      detail::trip(data, in.cycle, FaultCode::kFxOverflow,
                   {{static_cast<std::int32_t>(fx::sticky()), WireUnit::none}});
      enter(data, in.cycle, SafetyState::kFault);
      tau = JointArray<QTorque>{};
    }
  }
  data.tau_last_Nm = tau;

  const bool on = torque_state(data.state);
  const std::size_t n = limits.n_joints;
  cmd.mode = on ? wire::CommandMode::kTorque : wire::CommandMode::kZeroTorque;
  cmd.n_joints = static_cast<std::uint8_t>(n);
  cmd.amp_enable_mask = on ? joint_bits(n) : std::uint8_t{0};
  cmd.brake_release_mask = on ? joint_bits(n) : std::uint8_t{0};
  cmd.tau_uNm = {};
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= n) {
      break;
    }
    cmd.tau_uNm[j] = to_micro(tau[j]);
  }
}

}  // namespace haptos::safety
