// The dumbbell tool (id 6): the PUMA handle is the axle of a virtual dumbbell (seed 000 §3.2,
// §4.1, §7.1) that the hand moves under admittance control. Each servo cycle:
//   filtered F/T wrench → the hand's wrench at the handle, base axes (hand_wrench_base)
//   + the angle wall (below) → dumbbell_step (dumbbell_model.hpp) over one period
//   → the handle's desired pose, twist and acceleration → computed_torque (below).
// While the supervisor passes no torque (in.torque_on false) the dumbbell is re-initialised at
// rest on the measured handle every cycle, so when torque comes on it starts where the hand is.
// The workspace box (position and tilt β) is the model's plastic wall; the tool adds a wall on the
// total rotation from the orientation at that (re)initialisation: beyond θ_max the moment
//   M = -(k_θ (θ - θ_max) + b_θ max(0, ω·k)) k     (k the rotation's unit axis, base axes)
// keeps the wrist away from its singularities as the thesis's angle limits do (§7.1: "the angular
// travel in these directions are forced to stay within certain values ... a wall effect").
// The hand's wrench passes a deadband before the dumbbell integrates it, f (1 - f0 / |f|) beyond
// |f| > f0 (continuous, direction kept), the same for the moment: a free virtual object integrates
// any offset of the sensor for ever (HIL: the ATI model's 0.12 N at rest turned the free dumbbell
// by 0.04 rad and spun its shaft, I1 = 0.0012 kg·m², at 0.4 rad/s within a second). f0 = 0.25 N
// is four times the sensor's noise σ (1/16 N) and twice that offset; m0 = 0.015 N·m covers that
// offset on the sensor's 0.1 m lever to the handle (a force offset appears as a moment there:
// 0.012 N·m) and 20 σ of the moment noise (1/1333 N·m).
// The PD's damping term compares the desired twist with J q̇ of the estimator's q̇, which lags
// behind by the velocity low-pass (1 / (2π 20 Hz) = 8 ms): under the dumbbell's acceleration a that
// lag alone would leave a position error K_v a τ / K_p (0.84 mm at 2 m/s² and 6 Hz, HIL
// dumbbell-wall). So the desired twist passes through the same first-order low-pass before the
// comparison (like with like; its start value is the measured J q̇), while the acceleration
// feed-forward and the pose error stay unfiltered.
//
// The law: task-space computed torque for an admittance display (seed 000 §4.1, eq. 4.1-4.8): the robot's
// handle follows a desired pose, twist and acceleration (the virtual object's, here the
// dumbbell's) while the hand's measured wrench is cancelled, so the hand feels only the object.
//
// Re-derived from the thesis (its OCR of eq. 4.1-4.7 is garbled):
//   e     = [p_d - p ; 2 vec(Q_d ⊗ Q⁻¹)]                    pose error, base axes (eq. 4.1;
//                                                            2 vec(...) ≈ θ k, rotation_error.hpp)
//   ė     = [v_d ; ω_d] - J q̇                               twist error (eq. 4.2-4.3)
//   ẍ_ref = [a_d ; α_d] + K_v ė + K_p e                      outer PD on the task acceleration
//   q̈_ref = J⁺ (ẍ_ref - J̇ q̇)                                eq. 4.4-4.5 (J⁺ damped, below)
//   τ     = M(q) q̈_ref + C(q, q̇) q̇ + g(q) + f(q̇_d) - Jᵀ F_hand  eq. 4.7, q̇_d = J⁺ [v_d; ω_d]
// Substituted into the arm's M q̈ + C q̇ + g + f = τ + Jᵀ F_hand (eq. 4.6) this leaves
// J q̈ + J̇ q̇ = ẍ_ref, i.e. ë + K_v ė + K_p e = 0 (eq. 4.8): stable for positive gains. The
// thesis states the PD on joint errors with θ̇_d = J⁻¹ ẋ_d, θ̈_d = J⁻¹(ẍ_d - J̇ θ̇); to first order
// in the error that is the same law (J⁻¹ e_x = e_q), written here on the pose error so no inverse
// kinematics is needed. The thesis's "- Jᵀ F" term (the hand's wrench, measured by the F/T
// sensor) is what makes it an admittance display: without it the PD would have to resist the hand,
// and the handle would lag the object by F / (Λ K_p).
//
// J⁺ = Jᵀ (J Jᵀ + ρ² I)⁻¹ (damped least squares, fx/dls.hpp; seed 002 §3.6): the exact inverse far
// from singularities (relative deviation ρ² / σ² = 4e-4 at the smallest singular value σ = 0.1 the
// PUMA keeps inside the tool's box), bounded near them. g(q) and f are the gravity tool's
// compensation (gravity_tool.hpp: friction_compensation, not written twice), f taken at q̇_d
// (friction feed-forward: the estimator's q̇ gives the Coulomb step's sign 8 ms late).
//
// Formats: gains Q16 (1/s², 1/s: ±32768, 1.5e-5), pose error Q28 (m, rad), twist error QVel (Q23),
// task and joint accelerations QAcc (Q17, ±16384 m/s², 7.6e-6) and QJointAcc (Q20, ±2048 rad/s²).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/fx/ldlt.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/robot/pose.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/tools/dumbbell/dumbbell_model.hpp"
#include "haptos/tools/gravity_tool.hpp"

namespace haptos::tools::dumbbell {

using QGain = fx::Q<16>;  // 1/s² and 1/s

// Where the handle should be: the virtual object's handle frame, base axes.
struct HandleTarget {
  robot::Pose T_base_handle;
  robot::Vec3<robot::QVel> v_m_per_s{};
  robot::Vec3<robot::QVel> w_rad_per_s{};
  robot::Vec3<robot::QAcc> a_m_per_s2{};
  robot::Vec3<robot::QAcc> alpha_rad_per_s2{};
  // The twist before the low-pass that matches the estimator (below): the friction feed-forward's
  // desired joint speed q̇_d = J⁺ [v; ω].
  robot::Vec3<robot::QVel> v_ff_m_per_s{};
  robot::Vec3<robot::QVel> w_ff_rad_per_s{};
};

// Outer PD gains, translation and rotation separately (K_p 1/s², K_v 1/s).
struct TrackingGains {
  QGain kp_lin_per_s2{};
  QGain kv_lin_per_s{};
  QGain kp_ang_per_s2{};
  QGain kv_ang_per_s{};
};

// The hand's wrench on the handle, from the F/T sensor: force N and moment N·m about the handle
// point (the tool frame's origin), base axes.
struct HandWrench {
  robot::Vec3<robot::QForce> f_N{};
  robot::Vec3<robot::QForce> m_Nm{};
};

// What one cycle of the law measured (telemetry and tests).
struct TrackingError {
  robot::Vec3<robot::QPos> e_p_m{};     // p_d - p
  robot::Vec3<robot::QPos> e_rot_rad{};  // 2 vec(Q_d ⊗ Q⁻¹) ≈ θ k
  fx::SolveStatus solve = fx::SolveStatus::kOk;
};

// The hand's wrench about the handle in base axes from the filtered sensor reading (sensor axes,
// about the sensor origin): f = R_base_sensor f_s, m = R_base_sensor m_s + (p_sensor - p_handle) x f.
// Zero unless the F/T status is kOk and the robot has a sensor.
[[nodiscard]] HandWrench hand_wrench_base(const runtime::ToolInput& in) noexcept;

// τ of the law above for the whole arm into tau_Nm (n_joints entries; a robot without six joints
// or without data gets zero). Runs jacobian_dot_qd and inverse_dynamics on in.robot_data (scratch
// this cycle: its qdd and F_tool_ext are overwritten), then add_gravity_compensation with c.
TrackingError computed_torque(const runtime::ToolInput& in, const TrackingGains& gains,
                              const Compensation& c, const HandleTarget& target,
                              const HandWrench& hand, runtime::JointArray<runtime::QTorque>& tau_Nm)
    noexcept;

// --- the tool ---------------------------------------------------------------------------------------
inline constexpr std::uint16_t kDumbbellToolId = 6;

// Parameters (wire integers; names carry the unit; ids 1..3 are the gravity tool's):
//   1..3 gravity_permille, friction_permille, coulomb_band_urad_s   (gravity_tool.hpp; friction
//        defaults to 1000 ‰ here: eq. 4.7 assumes f̂ = f, and the PD supplies the damping)
//   4 shaft_mass_g, 5 wheel_mass_g (each wheel), 6 shaft_radius_mm, 7 shaft_length_mm,
//   8 wheel_radius_mm, 9 gravity_mm_per_s2, 10 surface_z_mm, 11 wheels_free (0/1),
//   12 box_half_mm, 13 beta_max_mrad, 14 substeps              (dumbbell_model.hpp's DumbbellWire;
//                                                               the axle is the handle's z axis)
//   15 tracking_mHz   ω_n / 2π of the outer PD, critically damped: K_p = ω_n², K_v = 2 ω_n, for
//                     translation and rotation (1000 .. 25000, default 6000)
//   16 angle_max_mrad θ_max of the angle wall (100 .. 3000, default 700)
inline constexpr std::uint16_t kParamShaftMass_g = 4;
inline constexpr std::uint16_t kParamWheelMass_g = 5;
inline constexpr std::uint16_t kParamShaftRadius_mm = 6;
inline constexpr std::uint16_t kParamShaftLength_mm = 7;
inline constexpr std::uint16_t kParamWheelRadius_mm = 8;
inline constexpr std::uint16_t kParamGravity_mm_per_s2 = 9;
inline constexpr std::uint16_t kParamSurfaceZ_mm = 10;
inline constexpr std::uint16_t kParamWheelsFree = 11;
inline constexpr std::uint16_t kParamBoxHalf_mm = 12;
inline constexpr std::uint16_t kParamBetaMax_mrad = 13;
inline constexpr std::uint16_t kParamSubsteps = 14;
inline constexpr std::uint16_t kParamTracking_mHz = 15;
inline constexpr std::uint16_t kParamAngleMax_mrad = 16;

inline constexpr std::int32_t kTrackingMin_mHz = 1'000;
inline constexpr std::int32_t kTrackingMax_mHz = 25'000;
inline constexpr std::int32_t kTrackingDefault_mHz = 6'000;
inline constexpr std::int32_t kAngleMaxMin_mrad = 100;
inline constexpr std::int32_t kAngleMaxMax_mrad = 3'000;
inline constexpr std::int32_t kAngleMaxDefault_mrad = 700;
// The angle wall: k_θ N·m/rad, b_θ N·m·s/rad. 20 N·m/rad stops the default dumbbell (It = 0.15
// kg·m²) at 1 rad/s within 0.09 rad; b_θ gives it a damping ratio of 0.3.
inline constexpr double kAngleWallStiffness_Nm_per_rad = 20.0;
inline constexpr double kAngleWallDamping_Nm_s_per_rad = 1.0;

inline constexpr double kForceDeadband_N = 0.25;
inline constexpr double kMomentDeadband_Nm = 0.015;
// The wrench after the deadband above (exposed for the tests): zero for |v| <= width.
template <int kF>
[[nodiscard]] constexpr robot::Vec3<fx::Q<kF>> deadband(const robot::Vec3<fx::Q<kF>>& v,
                                                        fx::Q<kF> width) noexcept {
  const fx::Q<kF> length = fx::norm(v);
  if (length <= width) {
    return robot::Vec3<fx::Q<kF>>{};
  }
  return fx::scale<fx::Q<kF>>(v, fx::div<fx::Q30>(length - width, length));
}

// The estimator's velocity cutoff (servo_config.cpp kVelocityCutoff_mHz: 20 Hz), which the desired
// twist's low-pass matches.
inline constexpr std::uint32_t kEstimatorVelocityCutoff_mHz = 20'000;

// The Coulomb ramp of the friction feed-forward at the desired joint speed q̇_d
// (dumbbell_tool_control.cpp): 20 mrad/s. The supervisor lets a torque rise at its limit per
// 0.1 s (servo_config.cpp kTorqueRiseTime_s; joint 1: 1 N·m per ms), so joint 1's Coulomb flip of
// 2 · 25 N·m takes 50 ms whatever the tool asks; at the dumbbell's joint accelerations (about
// 1.4 rad/s² for 1 m/s² at 0.7 m) the ±20 mrad/s ramp spreads the flip over about 30 ms centred on
// the reversal, which the rate limit can follow. HIL dumbbell-free at 1 kHz: worst tracking
// 1.66 mm; with a 2 mrad/s ramp the Y push's start alone left 2.27 mm (joint 1 reversing).
inline constexpr std::int32_t kDesiredCoulombBand_urad_per_s = 20'000;

inline constexpr std::size_t kDumbbellParams = 16;
static_assert(kDumbbellParams <= runtime::kMaxToolParams, "the table must fit ToolState");
inline constexpr ToolParam kDumbbellToolParams[kDumbbellParams] = {
    kGravityToolParams[0],
    {kParamFrictionPermille, "friction_permille", wire::WireUnit::none, 0, kPermille, kPermille},
    kGravityToolParams[2],
    {kParamShaftMass_g, "shaft_mass_g", wire::WireUnit::none, kMassMin_g, kMassMax_g,
     kShaftMassDefault_g},
    {kParamWheelMass_g, "wheel_mass_g", wire::WireUnit::none, kMassMin_g, kMassMax_g,
     kWheelMassDefault_g},
    {kParamShaftRadius_mm, "shaft_radius_mm", wire::WireUnit::none, kLengthMin_mm, kLengthMax_mm,
     kShaftRadiusDefault_mm},
    {kParamShaftLength_mm, "shaft_length_mm", wire::WireUnit::none, kLengthMin_mm, kLengthMax_mm,
     kShaftLengthDefault_mm},
    {kParamWheelRadius_mm, "wheel_radius_mm", wire::WireUnit::none, kLengthMin_mm, kLengthMax_mm,
     kWheelRadiusDefault_mm},
    {kParamGravity_mm_per_s2, "gravity_mm_per_s2", wire::WireUnit::none, 0, kGravityMax_mm_per_s2,
     kGravityDefault_mm_per_s2},
    {kParamSurfaceZ_mm, "surface_z_mm", wire::WireUnit::none, -kSurfaceZMax_mm, kSurfaceZMax_mm,
     kSurfaceZDefault_mm},
    {kParamWheelsFree, "wheels_free", wire::WireUnit::none, 0, 1, 1},
    {kParamBoxHalf_mm, "box_half_mm", wire::WireUnit::none, kLengthMin_mm, kBoxHalfMax_mm,
     kBoxHalfDefault_mm},
    {kParamBetaMax_mrad, "beta_max_mrad", wire::WireUnit::none, 0, kBetaMaxMax_mrad,
     kBetaMaxDefault_mrad},
    {kParamSubsteps, "substeps", wire::WireUnit::none, 1, kSubstepsMax, kSubstepsDefault},
    {kParamTracking_mHz, "tracking_mHz", wire::WireUnit::none, kTrackingMin_mHz, kTrackingMax_mHz,
     kTrackingDefault_mHz},
    {kParamAngleMax_mrad, "angle_max_mrad", wire::WireUnit::none, kAngleMaxMin_mrad,
     kAngleMaxMax_mrad, kAngleMaxDefault_mrad},
};

// State words (TelemetryFrame::tool_state), every cycle:
//   0..2   handle target position (the axle's midpoint), µm, base axes
//   3..5   Euler angles (α, β, γ) of the axle frame D, µrad (R_base_D = Rz Ry Rx)
//   6, 7   wheel angles relative to the axle, µrad
//   8, 9   wheel spins u7, u8, µrad/s (absolute, along x_D)
//   10, 11 wheel 1 / wheel 2 on the plane (0/1)
//   12, 13 the plane's normal force on wheel 1 / 2, mN
//   14..16 the wrench's force on the dumbbell (the hand's after the deadband), mN, base axes
//   17..19 its moment about the handle point (+ the angle wall), µN·m
//   20..22 tracking error p_target - p_handle (firmware FK), µm, base axes
//   23     the rotation error |θ|, µrad
inline constexpr std::size_t kWordHandle_um = 0;
inline constexpr std::size_t kWordEuler_urad = 3;
inline constexpr std::size_t kWordWheelAngle_urad = 6;
inline constexpr std::size_t kWordWheelSpin_urad_per_s = 8;
inline constexpr std::size_t kWordContact = 10;
inline constexpr std::size_t kWordNormalForce_mN = 12;
inline constexpr std::size_t kWordForce_mN = 14;
inline constexpr std::size_t kWordMoment_uNm = 17;
inline constexpr std::size_t kWordTrackingError_um = 20;
inline constexpr std::size_t kWordRotationError_urad = 23;

// The model's wire values from the tool's parameter values (wheels of equal mass, axle on the
// handle's z axis).
[[nodiscard]] DumbbellWire dumbbell_wire(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params) noexcept;

// The PD gains of the tracking_mHz value: K_p = (2π f)², K_v = 2 (2π f) for both parts.
[[nodiscard]] TrackingGains tracking_gains(std::int32_t tracking_mHz) noexcept;

// The angle wall's moment (above) for the rotation vector θ k from the wall's centre (base axes,
// rad) and the angular velocity ω (base axes), N·m; zero inside θ_max.
[[nodiscard]] robot::Vec3<QMomentNm> angle_wall_moment_Nm(const robot::Vec3<robot::QPos>& theta_k,
                                                          const robot::Vec3<QAngVel>& w_rad_per_s,
                                                          QAngle theta_max_rad) noexcept;

// dumbbell_wire_ok of the set (the set_tool_param check).
[[nodiscard]] bool dumbbell_params_ok(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params, std::uint32_t rate_Hz) noexcept;

void dumbbell_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept;

inline constexpr runtime::ToolEntry kDumbbellTool{kDumbbellToolId,     "dumbbell",
                                                  &dumbbell_tool_step, kDumbbellToolParams,
                                                  kDumbbellParams,     &dumbbell_params_ok};

}  // namespace haptos::tools::dumbbell
