// The motors' temperature as the vendor's software estimates it (devices.md §1.4: the device has
// no temperature sensor, "the proprietary library reports motor temperatures" — a host model fed
// by the commanded currents) and the force limiting of OpenHaptics' PreventWarmMotors (§1.5).
//
// Two-node model per motor (Maxon data: R_th winding–housing 3.1 K/W, housing–ambient 14 K/W,
// τ_winding 12 s, τ_motor 612 s; C = τ / R), temperatures as rises over ambient:
//   C_w dT_w/dt = i² R − (T_w − T_h) / R_wh
//   C_h dT_h/dt = (T_w − T_h) / R_wh − T_h / R_ha
// integrated by explicit Euler at the servo period (T / τ_winding = 8e-5 at 1 kHz: stable and
// within 1e-4 of the exact step). Normalised temperature θ = T_w / 100 K (0 room, 1 overheat:
// HD_MOTOR_TEMPERATURE's scale). Limiting: while max θ > 0.7 the torque scale s decays as
// ṡ = −s / 1 s (0.999 per 1 ms tick) down to the continuous-current fraction 1.24 / 5.5; below 0.5
// it recovers as ṡ = (1 − s) / 1 s; between, it holds. θ ≥ 1 is a fault (board_status overtemp).
//
// Formats: temperatures Q20 K (±2048 K, 9.5e-7 K: the housing's rise per 1 ms tick at the
// continuous current is 7.7e-5 K = 80 LSB), heat flows Q16 W (±32768 W; stall 66 W), θ Q28,
// s Q30, per-step coefficients Q30.
#pragma once

#include <cstdint>

#include "haptos/boards/phantom/conversions.hpp"

namespace haptos::boards::phantom {

using QTemperatureK = fx::Q<20>;
using QPowerW = fx::Q<16>;
using QNormTemp = fx::Q<28>;

// Per-step coefficients of the model at one servo period (thermal_model()).
struct ThermalModel {
  QFraction dt_over_c_winding{};  // T / C_w, K/J
  QFraction dt_over_c_housing{};  // T / C_h, K/J
  QFraction g_winding_housing{};  // 1 / R_wh, W/K
  QFraction g_housing_ambient{};  // 1 / R_ha, W/K
  QCurrent resistance_ohm{};      // terminal resistance (in Q24)
  QFraction inv_rise_max{};       // 1 / 100 K
  QFraction ramp_per_step{};      // T / 1 s
  QFraction scale_floor{};        // continuous / stall current
  QNormTemp limit_on{};
  QNormTemp limit_off{};
};

struct ThermalState {
  ActuatorArray<QTemperatureK> winding_K{};
  ActuatorArray<QTemperatureK> housing_K{};
  QNormTemp theta_max{};  // max over the motors, after the last step
  QFraction scale = QFraction::one();
  bool limiting = false;    // above the on threshold since the last release
  bool overheated = false;  // θ_max >= 1
};

[[nodiscard]] ThermalModel thermal_model(std::uint32_t rate_Hz) noexcept;
// One period with the motors' currents: heats, cools, updates θ_max, the scale and the flags.
void thermal_step(const ThermalModel& m, ThermalState& s,
                  const ActuatorArray<QCurrent>& i_A) noexcept;
[[nodiscard]] QNormTemp normalised_temperature(const ThermalModel& m,
                                               QTemperatureK winding_K) noexcept;

}  // namespace haptos::boards::phantom
