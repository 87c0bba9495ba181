#include "haptos/twins/phantom/card_emulator.hpp"

#include <algorithm>
#include <cmath>

namespace haptos::twins::phantom {
namespace {

namespace bp = boards::phantom;
constexpr int kWordBits = 16;
constexpr std::uint32_t kWordMask = 0xFFFFU;

}  // namespace

PhantomCardEmulator::PhantomCardEmulator(const CardOptions& options) : options_(options) {
  reg(bp::offset(bp::Reg::kId)) = bp::kCardId;
  for (std::size_t i = 0; i < bp::kPhantomJoints; ++i) {
    reg(bp::dac(i)) = static_cast<std::uint16_t>(bp::kDacZeroCode);
  }
  set_joint_angles(Eigen::Vector3d::Zero());
  publish_status();
}

void PhantomCardEmulator::set_joint_angles(const Eigen::Vector3d& q_rad) {
  const std::array<double, bp::kPhantomJoints> theta = {q_rad[0], q_rad[1], q_rad[2] + q_rad[1]};
  for (std::size_t i = 0; i < bp::kPhantomJoints; ++i) {
    const auto counts = static_cast<std::int32_t>(std::lround(theta[i] / bp::rad_per_count(i))) *
                            bp::kDirection[i] +
                        options_.counter_offset[i];
    const auto raw = static_cast<std::uint32_t>(counts);
    reg(bp::enc_lo(i)) = static_cast<std::uint16_t>(raw & kWordMask);
    reg(bp::enc_hi(i)) = static_cast<std::uint16_t>((raw >> kWordBits) & kWordMask);
  }
}

void PhantomCardEmulator::set_switches(bool safety_held, bool in_inkwell) {
  safety_ = safety_held;
  inkwell_ = in_inkwell;
  publish_status();
}

void PhantomCardEmulator::set_amp_fault(bool fault) {
  amp_fault_ = fault;
  amps_on_ = amps_on_ && !fault;
  publish_status();
}

void PhantomCardEmulator::step() {
  const std::uint16_t control = reg(bp::offset(bp::Reg::kControl));
  const bool enable = (control & bp::kControlAmpEnable) != 0U;
  const std::uint16_t kick = control & bp::kControlKick;
  const std::uint16_t limit = reg(bp::offset(bp::Reg::kWatchdogLimit));
  if (!enable) {
    expired_ = false;
    missed_ = 0;
  } else {
    missed_ = kick != last_kick_ ? 0U : missed_ + 1U;
    expired_ = expired_ || (limit != 0U && missed_ >= limit);
  }
  last_kick_ = kick;
  amps_on_ = enable && !expired_ && !amp_fault_;
  publish_status();
}

void PhantomCardEmulator::publish_status() {
  reg(bp::offset(bp::Reg::kStatus)) = static_cast<std::uint16_t>(
      (inkwell_ ? bp::kStatusInkwell : 0U) | (safety_ ? bp::kStatusSafety : 0U) |
      (amps_on_ ? bp::kStatusAmpOn : 0U) | (amp_fault_ ? bp::kStatusAmpFault : 0U) |
      (expired_ ? bp::kStatusWdogExpired : 0U));
}

Eigen::Vector3d PhantomCardEmulator::motor_currents_A() const {
  Eigen::Vector3d i = Eigen::Vector3d::Zero();
  if (!amps_on_) {
    return i;
  }
  for (std::size_t k = 0; k < bp::kPhantomJoints; ++k) {
    const double volts = (static_cast<double>(reg(bp::dac(k))) - bp::kDacZeroCode) *
                         bp::kDacFullScale_V / bp::kDacHalfRange_codes;
    i[static_cast<Eigen::Index>(k)] =
        std::clamp(volts * options_.amp_gain_A_per_V, -bp::kStallCurrent_A, bp::kStallCurrent_A);
  }
  return i;
}

Eigen::Vector3d PhantomCardEmulator::joint_torques_Nm() const {
  const Eigen::Vector3d i = motor_currents_A();
  Eigen::Vector3d tau_act;
  for (std::size_t k = 0; k < bp::kPhantomJoints; ++k) {
    tau_act[static_cast<Eigen::Index>(k)] = i[static_cast<Eigen::Index>(k)] * bp::kDirection[k] *
                                            bp::kCableRatio[k] * bp::kTorqueConstant_Nm_per_A;
  }
  // τ = C⁻ᵀ τ_a (the inverse of conversions.hpp's τ_a = Cᵀ τ).
  return {tau_act[0], tau_act[1] + tau_act[2], tau_act[2]};
}

void ThermalTwin::step(const Eigen::Vector3d& current_A, double dt_s) {
  theta_max = 0.0;
  for (std::size_t k = 0; k < bp::kPhantomJoints; ++k) {
    const double i = current_A[static_cast<Eigen::Index>(k)];
    const double joule = i * i * bp::kTerminalResistance_Ohm;
    const double to_housing = (winding_K[k] - housing_K[k]) / bp::kRthWindingHousing_K_per_W;
    const double to_ambient = housing_K[k] / bp::kRthHousingAmbient_K_per_W;
    winding_K[k] += dt_s * (joule - to_housing) / bp::kHeatCapWinding_J_per_K;
    housing_K[k] += dt_s * (to_housing - to_ambient) / bp::kHeatCapHousing_J_per_K;
    theta_max = std::max(theta_max, winding_K[k] / bp::kWindingRiseMax_K);
  }
  if (theta_max > bp::kWarmLimitOn) {
    limiting = true;
  } else if (theta_max < bp::kWarmLimitOff) {
    limiting = false;
  }
  const double ramp = dt_s / bp::kWarmRampTau_s;
  if (limiting && theta_max > bp::kWarmLimitOn) {
    scale = std::max(scale - scale * ramp, bp::kContinuousFraction);
  } else if (!limiting) {
    scale += (1.0 - scale) * ramp;
  }
}

}  // namespace haptos::twins::phantom
