#include "haptos/boards/phantom/thermal.hpp"

namespace haptos::boards::phantom {
namespace {

// T in s from the rate: 1 / rate in Q30 (one division at configuration).
QFraction period_s(std::uint32_t rate_Hz) {
  return fx::div<QFraction>(fx::Q<0>::from_raw(1),
                            fx::Q<0>::from_raw(static_cast<std::int32_t>(rate_Hz)));
}

}  // namespace

ThermalModel thermal_model(std::uint32_t rate_Hz) noexcept {
  // Every constant is folded at compile time (no double at run time on the MCU).
  static constexpr QFraction kInvCw = QFraction::from_double(1.0 / kHeatCapWinding_J_per_K);
  static constexpr QFraction kInvCh = QFraction::from_double(1.0 / kHeatCapHousing_J_per_K);
  static constexpr QFraction kInvTauRamp = QFraction::from_double(1.0 / kWarmRampTau_s);
  static constexpr QFraction kGwh = QFraction::from_double(1.0 / kRthWindingHousing_K_per_W);
  static constexpr QFraction kGha = QFraction::from_double(1.0 / kRthHousingAmbient_K_per_W);
  static constexpr QCurrent kResistance = QCurrent::from_double(kTerminalResistance_Ohm);
  static constexpr QFraction kInvRise = QFraction::from_double(1.0 / kWindingRiseMax_K);
  static constexpr QFraction kFloor = QFraction::from_double(kContinuousFraction);
  static constexpr QNormTemp kOn = QNormTemp::from_double(kWarmLimitOn);
  static constexpr QNormTemp kOff = QNormTemp::from_double(kWarmLimitOff);
  const QFraction dt = period_s(rate_Hz == 0U ? 1U : rate_Hz);
  ThermalModel m;
  m.dt_over_c_winding = fx::mul<QFraction>(dt, kInvCw);
  m.dt_over_c_housing = fx::mul<QFraction>(dt, kInvCh);
  m.g_winding_housing = kGwh;
  m.g_housing_ambient = kGha;
  m.resistance_ohm = kResistance;
  m.inv_rise_max = kInvRise;
  m.ramp_per_step = fx::mul<QFraction>(dt, kInvTauRamp);
  m.scale_floor = kFloor;
  m.limit_on = kOn;
  m.limit_off = kOff;
  return m;
}

QNormTemp normalised_temperature(const ThermalModel& m, QTemperatureK winding_K) noexcept {
  return fx::mul<QNormTemp>(winding_K, m.inv_rise_max);
}

void thermal_step(const ThermalModel& m, ThermalState& s,
                  const ActuatorArray<QCurrent>& i_A) noexcept {
  QNormTemp theta_max{};
  for (std::size_t k = 0; k < kPhantomJoints; ++k) {
    const QPowerW joule = fx::mul<QPowerW>(fx::mul<QCurrent>(i_A[k], i_A[k]), m.resistance_ohm);
    const QPowerW to_housing =
        fx::mul<QPowerW>(s.winding_K[k] - s.housing_K[k], m.g_winding_housing);
    const QPowerW to_ambient = fx::mul<QPowerW>(s.housing_K[k], m.g_housing_ambient);
    s.winding_K[k] += fx::mul<QTemperatureK>(joule - to_housing, m.dt_over_c_winding);
    s.housing_K[k] += fx::mul<QTemperatureK>(to_housing - to_ambient, m.dt_over_c_housing);
    theta_max = fx::max(theta_max, normalised_temperature(m, s.winding_K[k]));
  }
  s.theta_max = theta_max;
  if (theta_max > m.limit_on) {
    s.limiting = true;
  } else if (theta_max < m.limit_off) {
    s.limiting = false;
  }
  if (s.limiting && theta_max > m.limit_on) {
    s.scale = fx::max(s.scale - fx::mul<QFraction>(s.scale, m.ramp_per_step), m.scale_floor);
  } else if (!s.limiting) {
    s.scale = s.scale + fx::mul<QFraction>(QFraction::one() - s.scale, m.ramp_per_step);
  }
  s.overheated = theta_max >= QNormTemp::one();
}

}  // namespace haptos::boards::phantom
