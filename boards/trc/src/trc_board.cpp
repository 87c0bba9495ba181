// TrcBoard: PUMA 560 on a TRC004/TRC006 as a haptos Board (see trc_board.hpp).
#include "haptos/boards/trc/trc_board.hpp"

#include "haptos/boards/trc/registers.hpp"

namespace haptos::boards::trc {
namespace {

constexpr std::int64_t kUrad_per_mrad = 1000;
constexpr std::uint64_t kNs_per_s = 1000000000ULL;
constexpr std::uint8_t kTrcJointMask = (1U << kTrcJoints) - 1U;
constexpr std::uint32_t kTrcDinJointBits =
    (static_cast<std::uint32_t>(kTrcJointMask) << wire::kDinAmpOkShift) |
    (static_cast<std::uint32_t>(kTrcJointMask) << wire::kDinBrakeReleasedShift);

}  // namespace

TrcBoard::TrcBoard(TrcPort& port, const TrcBoardConfig& config) noexcept
    : port_(port), config_(config) {
  if (config_.rate_Hz == 0U) {
    config_.rate_Hz = kDefaultRate_Hz;
  }
  // Counts one cycle can move at the plausible top speed: v / (|scale| · rate), + 1 for rounding.
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    const std::int64_t scale = enc_scale_Q16(config_.revision, j);
    const std::int64_t abs_scale = scale < 0 ? -scale : scale;
    const std::int64_t v_urad_per_s = kMaxPlausibleSpeed_mrad_per_s * kUrad_per_mrad;
    max_delta_counts_[j] = static_cast<std::int32_t>(
        (v_urad_per_s << kEncScaleFrac_bits) / (abs_scale * config_.rate_Hz) + 1);
  }
  dac_codes_.fill(kDacZeroCode);
}

void TrcBoard::write_safe_outputs() noexcept {
  dac_codes_.fill(kDacZeroCode);
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    port_.write16(dac_offset(j), kDacZeroCode);
  }
  discrete_ = static_cast<std::uint16_t>(discrete_ & ~kDiscretePower);
  port_.write16(kDiscreteReg, discrete_);
}

IoResult TrcBoard::open() noexcept {
  if (opened_) {
    return IoResult::kOk;
  }
  const IoResult opened = port_.open();
  if (opened != IoResult::kOk) {
    error_ = port_.last_error();
    return opened;
  }
  // ROBOT.C system_init (trc.md §2 "Init"); the backend's open() made the first read view.
  std::uint16_t status = port_.read16(kStatusReg);
  discrete_ = static_cast<std::uint16_t>((status & kInitStatusKeepMask) >> kInitStatusShift);
  port_.write16(kDiscreteReg, discrete_);
  status = port_.read16(kStatusReg);
  if ((status & kStatusCalib) == 0U) {
    // Not calibrated: zero every counter at its offset, i.e. declare the arm in READY.
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      port_.write16(enc_load_offset(j), static_cast<std::uint16_t>(kEncOffset_counts[j]));
    }
    discrete_ = 0;
  } else {
    discrete_ = kDiscreteCalib;  // calibrated counters survive a PC restart: keep them and the flag
  }
  write_safe_outputs();
  std::array<std::uint16_t, kTrcJoints> raw{};
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    raw[j] = port_.read16(enc_count_offset(j));
  }
  unwrap_ = EncoderUnwrap{};
  static_cast<void>(unwrap_update(unwrap_, raw));
  const IoResult ended = port_.end_cycle();
  if (port_.io_failed() || ended != IoResult::kOk) {
    error_ = port_.last_error();
    port_.close();
    return ended == IoResult::kOk ? IoResult::kError : ended;
  }
  ft::ft_reset(ft_);
  if (config_.ft_bias_on_open) {
    ft::ft_request_bias(ft_);
  }
  power_seen_ = power_lost_ = kick_expired_ = have_kick_ = cycle_open_ = false;
  power_wait_cycles_ = kick_stuck_cycles_ = 0;
  opened_ = true;
  return IoResult::kOk;
}

std::uint32_t TrcBoard::status_bits(std::uint16_t status, bool glitch, bool io_failed) noexcept {
  const bool power_requested = (discrete_ & kDiscretePower) != 0U;
  const bool power_on = (status & kStatusPowerOn) != 0U;
  if (!power_requested) {
    power_seen_ = power_lost_ = false;
    power_wait_cycles_ = 0;
  } else if (power_on) {
    power_seen_ = true;
    power_wait_cycles_ = 0;
  } else if (power_seen_) {
    power_lost_ = true;  // power fell under us: card watchdog, E-stop chain or amplifier
  } else if (power_wait_cycles_ <= config_.power_on_timeout_cycles) {
    ++power_wait_cycles_;
  }
  amp_fault_ =
      power_requested && (power_lost_ || power_wait_cycles_ > config_.power_on_timeout_cycles);
  if (power_lost_ || kick_expired_) {
    watchdog_ = wire::BoardWatchdog::kExpired;
  } else if (power_requested && power_on) {
    watchdog_ = wire::BoardWatchdog::kArmed;
  } else {
    watchdog_ = wire::BoardWatchdog::kDisarmed;
  }
  std::uint32_t bits = port_.lockstep() ? wire::kBoardStatusLockstep : 0U;
  bits |= amp_fault_ ? wire::kBoardFaultAmp : 0U;
  bits |= glitch ? wire::kBoardFaultEncoder : 0U;
  bits |= io_failed ? wire::kBoardFaultComm : 0U;
  return bits;
}

IoResult TrcBoard::read(wire::SensorFrame& out) noexcept {
  if (!opened_) {
    error_ = "trc: read before open";
    return IoResult::kError;
  }
  if (cycle_open_) {
    // The last cycle got no write(): ship it anyway so a lockstep simulator can step.
    static_cast<void>(port_.end_cycle());
    cycle_open_ = false;
  }
  const IoResult begun = port_.begin_cycle();
  if (begun == IoResult::kOk || begun == IoResult::kTimeout) {
    cycle_open_ = true;
  }
  if (begun != IoResult::kOk) {
    if (begun != IoResult::kTimeout) {
      error_ = port_.last_error();
    }
    return begun;
  }
  const std::uint16_t status = port_.read16(kStatusReg);
  std::array<std::uint16_t, kTrcJoints> raw{};
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    raw[j] = port_.read16(enc_count_offset(j));
  }
  const std::array<std::int32_t, kTrcJoints> moved = unwrap_update(unwrap_, raw);
  TrcAuxInputs aux{};
  port_.aux_inputs(aux);
  const bool locked = port_.lockstep();
  const std::uint64_t t_ns = locked ? aux.t_sim_ns : port_.monotonic_ns();
  // A glitch is more motion than the top speed allows in the time since the last read (one
  // period normally; longer after a stall or lost samples).
  const std::uint64_t period_ns = kNs_per_s / config_.rate_Hz;
  const std::uint64_t elapsed_ns = (seq_ > 0 && t_ns > last_t_ns_) ? t_ns - last_t_ns_ : period_ns;
  const std::int64_t periods = static_cast<std::int64_t>(
      elapsed_ns < period_ns ? 1U : (elapsed_ns + period_ns - 1) / period_ns);
  bool glitch = false;
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    glitch = glitch || moved[j] > max_delta_counts_[j] * periods;
  }
  const std::array<std::int32_t, kTrcJoints> q =
      joint_angles_urad(config_.revision, unwrap_.counts);

  wire::SensorFrame f{};
  f.seq = ++seq_;
  f.t_ns = t_ns;
  f.t_sim_ns = locked ? aux.t_sim_ns : 0U;
  f.sim_step = locked ? aux.sim_step : 0U;
  f.n_joints = static_cast<std::uint8_t>(kTrcJoints);
  f.valid = wire::kSensorValidEncoder | wire::kSensorValidPosition;
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    f.enc_counts[j] = unwrap_.counts[j];
    f.q_urad[j] = q[j];
  }
  const ft::FtReading ft =
      aux.ft_valid ? ft::ft_update(config_.ft, ft_, aux.ft_rdt.data(), aux.ft_rdt.size())
                   : ft::ft_absent(ft_);
  f.ft_status = ft.status;
  f.force_sensor_mN = ft.force_sensor_mN;
  f.torque_sensor_uNm = ft.torque_sensor_uNm;
  f.board_status = status_bits(status, glitch, port_.io_failed());
  f.watchdog = watchdog_;
  std::uint32_t din =
      aux.have_din ? (aux.din & (wire::kDinSwitchesDefined | kTrcDinJointBits)) : 0U;
  if (!aux.have_din || (aux.din & kTrcDinJointBits) == 0U) {
    // The card reports no per-joint amp or brake state: infer it from arm power (§5).
    const std::uint32_t joints = kTrcJointMask;
    din |= amp_fault_ ? 0U : (joints << wire::kDinAmpOkShift);
    din |= (status & kStatusPowerOn) != 0U ? (joints << wire::kDinBrakeReleasedShift) : 0U;
  }
  f.din = din;
  last_t_ns_ = f.t_ns;
  out = f;
  return IoResult::kOk;
}

IoResult TrcBoard::write(const wire::CommandFrame& cmd) noexcept {
  if (!opened_) {
    error_ = "trc: write before open";
    return IoResult::kError;
  }
  if (have_kick_ && cmd.wdog_kick == last_kick_) {
    if (kick_stuck_cycles_ <= config_.kick_stuck_limit_cycles) {
      ++kick_stuck_cycles_;
    }
  } else {
    kick_stuck_cycles_ = 0;
  }
  have_kick_ = true;
  last_kick_ = cmd.wdog_kick;
  const bool any_enabled = (cmd.amp_enable_mask & kTrcJointMask) != 0U;
  if (!any_enabled) {
    kick_expired_ = false;  // the latch clears with POWER_BIT
  } else if (kick_stuck_cycles_ > config_.kick_stuck_limit_cycles) {
    kick_expired_ = true;
  }
  const bool cut = kick_expired_ || power_lost_;
  const bool torque = cmd.mode == wire::CommandMode::kTorque && !cut;
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    const bool enabled = torque && j < cmd.n_joints && (cmd.amp_enable_mask & (1U << j)) != 0U;
    dac_codes_[j] = enabled ? dac_code(j, cmd.tau_uNm[j]) : kDacZeroCode;
    port_.write16(dac_offset(j), dac_codes_[j]);
  }
  discrete_ = (any_enabled && !kick_expired_)
                  ? static_cast<std::uint16_t>(discrete_ | kDiscretePower)
                  : static_cast<std::uint16_t>(discrete_ & ~kDiscretePower);
  port_.write16(kDiscreteReg, discrete_);
  const IoResult ended = port_.end_cycle();
  cycle_open_ = false;
  if (ended != IoResult::kOk) {
    error_ = port_.last_error();
  }
  return ended;
}

void TrcBoard::close() noexcept {
  if (!opened_) {
    return;
  }
  write_safe_outputs();
  port_.close();
  opened_ = false;
  cycle_open_ = false;
}

std::uint64_t TrcBoard::now_ns() noexcept {
  return port_.lockstep() ? last_t_ns_ : port_.monotonic_ns();
}

bool TrcBoard::lockstep() const noexcept {
  return port_.lockstep();
}

const char* TrcBoard::last_error() const noexcept {
  return error_;
}

}  // namespace haptos::boards::trc
