// Trc004Emulator: the TRC004 at the register level (ref trc.md §8; see trc004_emulator.hpp).
#include "haptos/sim/devices/trc/trc004_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace haptos::sim::devices::trc {
namespace {

using namespace haptos::boards::trc;

// The source's decimals (trc.md §3–4), independent of the driver's fixed-point tables.
constexpr std::array<double, kTrcJoints> kEncScaleRevE_rad_per_count = {
    1.0035e-4, -7.3156e-5, 1.17e-4, -8.2663e-5, -8.7376e-5, -1.6377e-4};
constexpr double kEncScaleRevDJ6_rad_per_count = -8.1885e-5;
constexpr std::array<double, kTrcJoints> kMotorScale_counts_per_Nm = {19.99,  -10.97, 22.65,
                                                                      -84.80, -97.68, -95.00};
constexpr double kC45 = 0.0139037;
constexpr double kC46 = -0.0130401;
constexpr double kC56 = 0.180556;
constexpr std::size_t kJ2 = 1, kJ3 = 2, kJ4 = 3, kJ5 = 4, kJ6 = 5;
constexpr std::uint16_t kAdcChanMask = 0x7;
constexpr double kAdcRawMax = 0xFFF0;
constexpr std::uint16_t kWordMask = 0xFFFF;

double enc_scale(TrcRevision rev, std::size_t j) {
  return (rev == TrcRevision::kRevD && j == kJ6) ? kEncScaleRevDJ6_rad_per_count
                                                 : kEncScaleRevE_rad_per_count[j];
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

}  // namespace

Trc004Emulator::Trc004Emulator(const Trc004Config& config) : config_(config) {
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    count_shift_[j] = kEncOffset_counts[j];  // power-up: counters as if zeroed in READY
  }
  dac_.fill(kDacZeroCode);
  calib_status_ = config_.calibrated_at_power_up;
  if (calib_status_) {
    discrete_ = kDiscreteCalib;
  }
  set_joint_angles(JointArray{0.0, -std::numbers::pi / 2, std::numbers::pi / 2, 0.0, 0.0, 0.0});
}

void Trc004Emulator::set_joint_angles(const JointArray& q_rad) {
  // Invert §3: encoder angles from joint angles.
  JointArray theta = q_rad;
  theta[kJ2] = q_rad[kJ2] + std::numbers::pi / 2;
  theta[kJ3] = q_rad[kJ3] - std::numbers::pi / 2;
  theta[kJ5] = q_rad[kJ5] + kC45 * q_rad[kJ4];
  theta[kJ6] = q_rad[kJ6] + kC46 * q_rad[kJ4] + kC56 * theta[kJ5];
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    const auto m =
        static_cast<std::int64_t>(std::llround(theta[j] / enc_scale(config_.revision, j)));
    if (have_angles_) {
      update_index(j, motor_[j], m);
    }
    motor_[j] = m;
  }
  q_rad_ = q_rad;
  have_angles_ = true;
}

void Trc004Emulator::update_index(std::size_t j, std::int64_t before, std::int64_t after) {
  if (before == after) {
    return;
  }
  // Index pulses sit at counter values ≡ phase (mod cpr) of the calibrated counter.
  const std::int64_t cpr = kCountsPerMotorRev[j];
  const std::int64_t shift = kEncOffset_counts[j] - config_.index_phase_counts[j];
  const std::int64_t k_before = floor_div(before + shift, cpr);
  const std::int64_t k_after = floor_div(after + shift, cpr);
  if (k_before == k_after) {
    return;
  }
  // The last pulse passed on the way from before to after (motor counts).
  const std::int64_t pulse = (after > before ? k_after : k_before) * cpr - shift;
  const bool armed = (discrete_ & discrete_index_enable(j)) != 0U;
  if (armed && !index_captured_[j]) {
    index_captured_[j] = true;
    index_latch_[j] = static_cast<std::uint16_t>((pulse + count_shift_[j]) & kWordMask);
  }
}

void Trc004Emulator::set_time_ns(std::uint64_t t_sim_ns) {
  t_ns_ = t_sim_ns;
  if (config_.watchdog_timeout_ns != 0U && !watchdog_tripped_ &&
      t_ns_ - last_end_of_cycle_ns_ > config_.watchdog_timeout_ns) {
    watchdog_tripped_ = true;
    dac_.fill(kDacZeroCode);
  }
}

bool Trc004Emulator::power_on() const {
  return (discrete_ & kDiscretePower) != 0U && permit_ && !amp_fault_ && !watchdog_tripped_;
}

std::array<std::uint16_t, kTrcJoints> Trc004Emulator::dac_codes() const {
  std::array<std::uint16_t, kTrcJoints> codes = dac_;
  if (watchdog_tripped_) {
    codes.fill(kDacZeroCode);
  }
  return codes;
}

JointArray Trc004Emulator::dac_torques_Nm() const {
  JointArray tau{};
  if (!power_on()) {
    return tau;  // amplifiers without arm power deliver nothing
  }
  const auto codes = dac_codes();
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    tau[j] = (static_cast<double>(codes[j]) - kDacZeroCode) / kMotorScale_counts_per_Nm[j];
  }
  return tau;
}

void Trc004Emulator::set_power_permit(bool permit) {
  permit_ = permit;
}
void Trc004Emulator::amp_fault(bool faulted) {
  amp_fault_ = faulted;
}

void Trc004Emulator::glitch_encoder(std::size_t joint, std::int32_t counts) {
  if (joint < kTrcJoints) {
    count_shift_[joint] += counts;
  }
}

std::uint16_t Trc004Emulator::counter(std::size_t joint) const {
  return static_cast<std::uint16_t>((motor_[joint] + count_shift_[joint]) & kWordMask);
}

std::uint16_t Trc004Emulator::pot_raw(std::size_t chan) const {
  const double raw = config_.pot_raw_at_zero[chan] + config_.pot_raw_per_rad[chan] * q_rad_[chan];
  return static_cast<std::uint16_t>(static_cast<std::uint16_t>(std::clamp(raw, 0.0, kAdcRawMax)) &
                                    kAdcValueMask);
}

std::uint16_t Trc004Emulator::status() const {
  std::uint16_t s = 0;
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    s = static_cast<std::uint16_t>(s | (index_captured_[j] ? 0U : status_index_flag(j)));
  }
  s = static_cast<std::uint16_t>(s | (calib_status_ ? kStatusCalib : 0U) |
                                 (adc_busy_left_ > 0 ? kStatusAdcBusy : 0U) |
                                 (power_on() ? kStatusPowerOn : 0U));
  return s;
}

void Trc004Emulator::poll_adc() {
  if (adc_busy_left_ > 0) {
    --adc_busy_left_;
  }
}

void Trc004Emulator::write16(std::uint8_t offset, std::uint16_t value) {
  if (offset >= kEncLoadBase && offset < kEncLoadBase + kTrcWord_B * kTrcJoints) {
    const std::size_t j = (offset - kEncLoadBase) / kTrcWord_B;
    count_shift_[j] = static_cast<std::int64_t>(value) - motor_[j];
  } else if (offset >= kDacBase && offset < kDacBase + kTrcWord_B * kTrcJoints) {
    const std::size_t j = (offset - kDacBase) / kTrcWord_B;
    dac_[j] = watchdog_tripped_ ? kDacZeroCode : static_cast<std::uint16_t>(value & kDacMaxCode);
  } else if (offset == kAdcMuxSelect) {
    const std::size_t chan = (value >> kAdcMuxChanShift) & kAdcChanMask;
    if (chan < kTrcJoints && (value & kAdcMuxStart) == kAdcMuxStart) {
      adc_value_ = pot_raw(chan);
      adc_busy_left_ = config_.adc_busy_polls;
    }
  } else if (offset == kDiscreteReg) {
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      if ((value & discrete_index_enable(j)) == 0U) {
        index_captured_[j] = false;  // enable bit 0 clears the latch; 1 re-arms it
      }
    }
    if ((value & kDiscretePower) == 0U) {
      watchdog_tripped_ = false;  // power must be requested again after a trip
    }
    // CALIB latches: set by a write of bit 6, kept by later writes without it (see the header).
    calib_status_ = calib_status_ || (value & kDiscreteCalib) != 0U;
    discrete_ = value;
  }
  // Writes anywhere else (read-only registers, unused words) have no effect, as on the card.
}

std::uint16_t Trc004Emulator::read16(std::uint8_t offset) {
  const std::uint8_t word = static_cast<std::uint8_t>(offset & ~1U);
  if (word < kEncIndexBase + kTrcWord_B * kTrcJoints) {
    return index_latch_[(word - kEncIndexBase) / kTrcWord_B];
  }
  if (word == kStatusReg) {
    const std::uint16_t s = status();
    poll_adc();
    return s;
  }
  if (word >= kEncCountBase && word < kEncCountBase + kTrcWord_B * kTrcJoints) {
    return counter((word - kEncCountBase) / kTrcWord_B);
  }
  if (word == kAdcValue) {
    return adc_value_;
  }
  return 0;  // write-only and unused words read as 0
}

void Trc004Emulator::apply(const wire::PortWriteFrame& frame) {
  for (std::size_t k = 0; k < frame.n_writes && k < wire::kPortWriteMax; ++k) {
    write16(frame.write_offset[k], frame.write_value[k]);
  }
  if ((frame.flags & wire::kPortWriteEndOfCycle) != 0U) {
    last_end_of_cycle_ns_ = t_ns_;
  }
}

void Trc004Emulator::snapshot(wire::PortSnapshotFrame& out) {
  for (std::size_t k = 0; k < wire::kTrcRegWords; ++k) {
    const auto offset = static_cast<std::uint8_t>(k * kTrcWord_B);
    out.trc_regs[k] = offset == kStatusReg ? status() : read16(offset);
  }
  poll_adc();  // one snapshot is one look at STATUS
}

}  // namespace haptos::sim::devices::trc
