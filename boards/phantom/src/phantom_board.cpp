#include "haptos/boards/phantom/phantom_board.hpp"

#include "haptos/boards/phantom/registers.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::boards::phantom {
namespace {

constexpr std::uint8_t kAllAmps = (1U << kPhantomJoints) - 1U;
constexpr int kWordBits = 16;

}  // namespace

PhantomBoard::PhantomBoard(PhantomPort& port, const PhantomBoardConfig& config) noexcept
    : port_(port), config_(config), thermal_model_(thermal_model(config.rate_Hz)) {
  codes_.fill(static_cast<std::uint16_t>(kDacZeroCode));
}

IoResult PhantomBoard::open() noexcept {
  const IoResult r = port_.open();
  if (r != IoResult::kOk) {
    error_ = port_.last_error();
    return r;
  }
  opened_ = true;
  calibrated_ = false;
  thermal_ = ThermalState{};
  static constexpr QTemperatureK kRiseMax_K = QTemperatureK::from_double(kWindingRiseMax_K);
  const QTemperatureK warm_K = fx::mul<QTemperatureK>(config_.thermal_theta0, kRiseMax_K);
  thermal_.winding_K.fill(warm_K);
  thermal_.housing_K.fill(warm_K);
  if (port_.begin_cycle() != IoResult::kOk) {
    error_ = "phantom: card did not answer after open";
    return IoResult::kError;
  }
  port_.write16(offset(Reg::kWatchdogLimit), config_.watchdog_limit_cycles);
  write_outputs(false, 0);
  return port_.end_cycle();
}

IoResult PhantomBoard::read(wire::SensorFrame& out) noexcept {
  if (!opened_) {
    return IoResult::kClosed;
  }
  const IoResult begun = port_.begin_cycle();
  if (begun != IoResult::kOk) {
    return begun;
  }
  ActuatorArray<std::int32_t> counts{};
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    const std::uint32_t lo = port_.read16(enc_lo(i));
    const std::uint32_t hi = port_.read16(enc_hi(i));
    counts[i] = static_cast<std::int32_t>((hi << kWordBits) | lo);
  }
  status_ = port_.read16(offset(Reg::kStatus));
  const bool inkwell = (status_ & kStatusInkwell) != 0U;
  ActuatorArray<QJointPos> theta{};
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    if (inkwell) {
      offset_counts_[i] = counts[i] - counts_at(config_.scales, i, config_.inkwell_actuator_rad[i]);
    }
    theta[i] = actuator_angle(config_.scales, i, counts[i] - offset_counts_[i]);
  }
  calibrated_ = calibrated_ || inkwell;
  const ActuatorArray<QJointPos> q = joints_from_actuators(theta);

  out = wire::SensorFrame{};
  out.seq = ++seq_;
  out.t_ns = port_.monotonic_ns();
  out.n_joints = static_cast<std::uint8_t>(kPhantomJoints);
  out.valid = wire::kSensorValidPosition;
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    out.q_urad[i] = safety::to_micro(q[i]);
  }
  const bool amps_on = (status_ & kStatusAmpOn) != 0U;
  const bool amp_fault = (status_ & kStatusAmpFault) != 0U;
  out.din = ((status_ & kStatusSafety) != 0U ? wire::kDinDeadmanHeld : 0U) |
            (inkwell ? wire::kDinInkwellClosed : 0U) |
            (amps_on && !amp_fault ? (std::uint32_t{kAllAmps} << wire::kDinAmpOkShift) : 0U);
  out.board_status = (amp_fault ? wire::kBoardFaultAmp : 0U) |
                     (thermal_.overheated ? wire::kBoardFaultOvertemp : 0U) |
                     (port_.io_failed() ? wire::kBoardFaultComm : 0U) |
                     (port_.lockstep() ? wire::kBoardStatusLockstep : 0U);
  out.watchdog = (status_ & kStatusWdogExpired) != 0U ? wire::BoardWatchdog::kExpired
                 : amps_on                            ? wire::BoardWatchdog::kArmed
                                                      : wire::BoardWatchdog::kDisarmed;
  return IoResult::kOk;
}

IoResult PhantomBoard::write(const wire::CommandFrame& cmd) noexcept {
  if (!opened_) {
    return IoResult::kClosed;
  }
  const bool inkwell = (status_ & kStatusInkwell) != 0U;
  const bool torque = cmd.mode == wire::CommandMode::kTorque &&
                      (cmd.amp_enable_mask & kAllAmps) == kAllAmps && calibrated_ && !inkwell;
  ActuatorArray<QTorque> tau_joint{};
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    tau_joint[i] = torque ? safety::from_wire<QTorque>(cmd.tau_uNm[i], safety::kMicroPerUnit)
                          : QTorque::zero();
  }
  const ActuatorArray<QTorque> tau_act = actuator_torques(tau_joint);
  ActuatorArray<QCurrent> current{};
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    const QFraction scale = config_.thermal_limiting ? thermal_.scale : QFraction::one();
    codes_[i] = torque ? dac_code(config_.scales, i, tau_act[i], scale)
                       : static_cast<std::uint16_t>(kDacZeroCode);
    current[i] = motor_current(config_.scales, codes_[i]);
  }
  thermal_step(thermal_model_, thermal_, current);
  kick_ = static_cast<std::uint16_t>(kick_ ^ kControlKick);
  write_outputs(torque, kick_);
  return port_.end_cycle() == IoResult::kOk ? IoResult::kOk : IoResult::kError;
}

void PhantomBoard::write_outputs(bool amps_on, std::uint16_t watchdog_kick) noexcept {
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    port_.write16(dac(i), amps_on ? codes_[i] : static_cast<std::uint16_t>(kDacZeroCode));
  }
  port_.write16(offset(Reg::kControl),
                static_cast<std::uint16_t>((amps_on ? kControlAmpEnable : 0U) | watchdog_kick));
}

void PhantomBoard::close() noexcept {
  if (!opened_) {
    return;
  }
  codes_.fill(static_cast<std::uint16_t>(kDacZeroCode));
  if (port_.begin_cycle() == IoResult::kOk) {
    write_outputs(false, 0);
    static_cast<void>(port_.end_cycle());
  }
  port_.close();
  opened_ = false;
}

}  // namespace haptos::boards::phantom
