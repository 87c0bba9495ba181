// The gravity tool (id 2): "a weightless handle" (seed 000 §6, seed 001). The motors supply the
// arm's gravity torque and overcome its friction, so the operator feels only the inertia:
//
//   τ_j = s_g g_j(q) + s_f (B_j q̇_j + r_j Tc_j(q̇_j))
//         + (1 - r_j) Tc_j(τd_j) min(1, 100 |τd_j| / |Tc_j|)
//   r_j = min(1, |q̇_j| / v_s),   τd_j = (J_linᵀ f_hand)_j + the tool's own torque
//
// g(q) from the robot model (RNEA gravity term, computed by servo_step), B_j the joint-side
// viscous coefficient G² B and Tc_j the Coulomb level |G| Tc± of the drive's direction
// (robot-models.md §1.7). Coulomb friction is a step at q̇ = 0; compensating the step exactly
// would chatter with the sign of the estimator's noise, so below the smoothing velocity v_s the
// velocity-directed compensation ramps linearly (a saturation, not a sign) and the rest of the
// level follows the direction of the torque driving the joint: the hand force the F/T sensor
// measures (seed 000, abstract: the user's forces "predict the desired direction of motion")
// plus what the tool renders (a wall's push). Without it an arm at rest keeps all of its
// stiction and the hand feels stick-slip (PUMA joint 3's 7 N·m: 10-15 N at the handle). This
// part is not scaled by s_f: it never exceeds the stiction it cancels, so alone it cannot move a
// resting joint (the plant breaks away at Tc), while any drive beyond Tc / 101 does.
// Default v_s = 0.05 rad/s: about 4x the velocity estimate's quantisation on the PUMA
// (α δ / T = 0.118 · 1.0e-4 rad / 1 ms = 0.012 rad/s with the 20 Hz velocity filter at 1 kHz,
// estimator.hpp).
//
// Parameters (wire integers; the names carry the unit):
//   1 gravity_permille     s_g, ‰ (0 .. 1200, default 1000)
//   2 friction_permille    s_f, ‰ (0 .. 1000, default 800: full viscous compensation would leave
//                          the handle with no damping of its own; 20 % of it stays)
//   3 coulomb_band_urad_s  v_s, µrad/s (1000 .. 1000000, default 50000)
// State words: none (the torques are in the telemetry's tau_cmd).
#pragma once

#include <array>
#include <cstdint>

#include "haptos/runtime/tool.hpp"

namespace haptos::tools {

using runtime::JointArray;
using runtime::QTorque;
using runtime::ToolInput;
using runtime::ToolParam;
using runtime::ToolState;

inline constexpr std::uint16_t kGravityToolId = 2;

inline constexpr std::uint16_t kParamGravityPermille = 1;
inline constexpr std::uint16_t kParamFrictionPermille = 2;
inline constexpr std::uint16_t kParamCoulombBand_urad_per_s = 3;

inline constexpr std::int32_t kPermille = 1000;
inline constexpr std::int32_t kGravityPermilleMax = 1200;  // 20 % over: a payload held in hand
inline constexpr std::int32_t kFrictionPermilleDefault = 800;
inline constexpr std::int32_t kCoulombBandMin_urad_per_s = 1'000;
inline constexpr std::int32_t kCoulombBandMax_urad_per_s = 1'000'000;
inline constexpr std::int32_t kCoulombBandDefault_urad_per_s = 50'000;

// The three compensation parameters, shared by every tool that floats the arm (the wall uses the
// same ids and positions 0..2 of its table).
inline constexpr std::size_t kCompensationParams = 3;
inline constexpr ToolParam kGravityToolParams[kCompensationParams] = {
    {kParamGravityPermille, "gravity_permille", wire::WireUnit::none, 0, kGravityPermilleMax,
     kPermille},
    {kParamFrictionPermille, "friction_permille", wire::WireUnit::none, 0, kPermille,
     kFrictionPermilleDefault},
    {kParamCoulombBand_urad_per_s, "coulomb_band_urad_s", wire::WireUnit::urad_per_s,
     kCoulombBandMin_urad_per_s, kCoulombBandMax_urad_per_s, kCoulombBandDefault_urad_per_s},
};

struct Compensation {
  std::int32_t gravity_permille = kPermille;
  std::int32_t friction_permille = kFrictionPermilleDefault;
  std::int32_t coulomb_band_urad_per_s = kCoulombBandDefault_urad_per_s;
};

// The compensation parameters from positions 0..2 of a tool's parameter values.
[[nodiscard]] Compensation compensation_params(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params) noexcept;

// Adds s_g g(q) + s_f friction(q̇) to tau_Nm (n_joints entries of the robot; nothing without a
// robot). Reads in.robot_data->tau_gravity_Nm, J_base_tool, T_base_sensor, in.state->qd_rad_per_s
// and force_N (only with in.ft_status kOk); tau_Nm's incoming entries are the tool's own torque.
void add_gravity_compensation(const ToolInput& in, const Compensation& c,
                              JointArray<QTorque>& tau_Nm) noexcept;

// The smoothed friction compensation of one joint, N·m (seed 000 §6: the motors overcome
// friction); exposed for the tests. s_f scales the viscous and velocity-directed parts;
// tau_drive_Nm is what drives the joint apart from gravity and friction (the sensed hand force
// through J_linᵀ plus the tool's rendered torque): inside the band it gives the direction of the
// rest of the Coulomb level, so a resting arm breaks away at a hundredth of its stiction.
[[nodiscard]] QTorque friction_compensation(const robot::DriveModel& drive,
                                            runtime::QJointVel qd_rad_per_s,
                                            std::int32_t coulomb_band_urad_per_s,
                                            QTorque tau_drive_Nm = QTorque::zero(),
                                            runtime::QFraction s_f =
                                                runtime::QFraction::one()) noexcept;

void gravity_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept;

inline constexpr runtime::ToolEntry kGravityTool{kGravityToolId, "gravity", &gravity_tool_step,
                                                 kGravityToolParams, kCompensationParams, nullptr};

}  // namespace haptos::tools
