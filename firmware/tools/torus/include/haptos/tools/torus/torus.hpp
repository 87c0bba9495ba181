// The torus: a virtual 2-DOF manipulator the handle is bound to (seed 000 §3.3, §4.2, §5, §7.2).
//
// HOW TO USE IT (for a tool built on the torus, e.g. the shift pattern):
//   - torus_point(geom, θ) gives the virtual end point E(θ1, θ2), its frame R_v = [t1 t2 n] and
//     the 3x2 Jacobian dE/dθ; torus_closest(geom, p, fallback) gives the (θ1, θ2) of the point of
//     the torus nearest to p (flags say when p sits where that is not unique).
//   - Each cycle call torus_control(params, in, memory, bias, out, tau_Nm) with your tool's
//     TorusControlMemory kept inside your tool_memory struct (all-zero = just selected) and
//     tau_Nm as the tool step received it (zeroed). It adds everything: the constraint force
//     through Jᵀ, the wrist's orientation PD, your bias, the gravity/friction compensation. Call
//     it once per cycle; it does not touch ToolState::words (fill them yourself from `out`).
//     A tool that needs θ and θ̇ for its own law first calls torus_observe and hands the
//     observation to the torus_control overload that takes it: one closest-point query a cycle.
//   - The tangential force loop (params.force_gain, below) amplifies the hand's tangential force;
//     a tool that renders forces along the surface (the shift pattern) sets the gain to 0, since
//     the loop would divide them by 1 + G as well.
//   - TorusBias.Q_theta_Nm_per_rad: a generalized force in (θ1, θ2) (N·m per rad of each virtual
//     joint, the virtual joint torque, seed 000 eq. 4.18/5.1): walls, detents and assist along
//     the surface. It is rendered as the minimum-norm tangential force f = (J_E⁺)ᵀ Q at the
//     handle, not filtered by S.
//   - TorusBias.replace_desired: the constraint pulls toward E(theta_desired) (a wall's push-back
//     point) with desired rate theta_rate_desired, instead of toward the closest point.
//   - TorusParams: from your wire values with torus_params(values, first) where positions
//     first .. first + kTorusParamCount - 1 hold the torus's table entries in the order of
//     kTorusToolParams (ids may differ in your table), or build the struct from
//     torus_default_params() and change fields.
//   - out: closest point angles θ (Q29 rad) and their rate (from the θ(x) Jacobian, seed 000
//     eq. 3.136-3.143), the desired point, error and forces, for telemetry and your own logic.
//
// Geometry (eq. 3.115): E = C + (sθ1 (L1 + L2 cθ2), -L2 sθ2, cθ1 (L1 + L2 cθ2)); the torus's
// symmetry axis is the base y axis through C, L1 the radius of the tube's centre circle, L2 the
// tube's radius. t1 = (cθ1, 0, -sθ1), t2 = (sθ1 sθ2, cθ2, cθ1 sθ2) (= -dE/dθ2 / L2, the seed's
// sign), n = t1 x t2 = (sθ1 cθ2, -sθ2, cθ1 cθ2), outward from the tube (eq. 3.118-3.121).
#pragma once

#include <array>
#include <cstdint>

#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/tools/gravity_tool.hpp"

namespace haptos::tools::torus {

using robot::QForce;
using robot::QJac;
using robot::QPos;
using robot::Vec3;
using runtime::JointArray;
using runtime::QTorque;
using runtime::ToolInput;

// Virtual joint angles, rad: ±4, 1.9e-9 rad (atan2 results in (-π, π]).
using QTheta = fx::Q<29>;
// Virtual joint rates, rad/s: ±128, 6.0e-8 rad/s.
using QThetaRate = fx::Q<24>;
// dθ/dx, rad/m: ±2048, 9.5e-7 rad/m (1/ρ is capped at 1 / kDegenerate_m = 1000 rad/m).
using QThetaJac = fx::Q<20>;
// Gains: N/m, N·s/m, N·m/rad, N·m·s/rad: ±32768, 1.5e-5.
using QGain = fx::Q<16>;

// --- geometry ---------------------------------------------------------------------------------
struct TorusGeometry {
  QPos L1_m{};           // centre-circle radius
  QPos L2_m{};           // tube radius
  Vec3<QPos> C_m{};      // base point C, base frame
};

struct TorusAngles {
  QTheta theta1_rad{};
  QTheta theta2_rad{};
};

// E, its frame and Jacobian at (θ1, θ2), base axes.
struct TorusPoint {
  Vec3<QPos> E_m{};
  fx::Vec3_Q30 t1{};
  fx::Vec3_Q30 t2{};
  fx::Vec3_Q30 n{};
  fx::Rot3 R_v{};                 // columns t1, t2, n: the virtual end effector frame (eq. 3.121)
  fx::Mat<3, 2, QJac> J_E{};      // dE/dθ, m/rad (column 1 = (L1 + L2 cθ2) t1, column 2 = -L2 t2)
};

// Flags of torus_closest: where the nearest point is not unique the fallback angle is used.
inline constexpr std::uint32_t kTorusOnAxis = 1U;          // ρ < kDegenerate_m: any θ1
inline constexpr std::uint32_t kTorusOnCentreCircle = 2U;  // |p - centre circle| < kDegenerate_m: any θ2
inline constexpr double kDegenerate_m = 1e-3;

struct TorusClosest {
  TorusAngles theta{};
  std::uint32_t flags = 0;
  QPos distance_m{};  // signed: > 0 outside the tube, < 0 inside
};

[[nodiscard]] TorusPoint torus_point(const TorusGeometry& geom, const TorusAngles& theta) noexcept;

// θ1 = atan2(x - x_c, z - z_c), θ2 = atan2(y_c - y, ρ - L1) with ρ = |(x - x_c, z - z_c)|
// (eq. 3.135 in the form that needs no division by cθ1). Degenerate: on the axis θ1 =
// fallback.theta1, on the centre circle θ2 = fallback.theta2 (the controller passes the previous
// cycle's angles: the point stays where it was).
[[nodiscard]] TorusClosest torus_closest(const TorusGeometry& geom, const Vec3<QPos>& p_m,
                                         const TorusAngles& fallback = {}) noexcept;

// dθ/dp at p (eq. 3.136-3.143), rad/m; a degenerate row (flags) is zero.
[[nodiscard]] fx::Mat<2, 3, QThetaJac> torus_angle_jacobian(const TorusGeometry& geom,
                                                            const Vec3<QPos>& p_m,
                                                            const TorusClosest& closest) noexcept;

// The null-space filter S = I - J_v (J_vᵀ J_v)⁻¹ J_vᵀ (seed 000 eq. 5.6) of the 6x2 virtual
// Jacobian J_v in the virtual end effector frame (eq. 3.129: rows [v; ω], v in m/rad, ω in 1):
// 6x6, Q30 (entries in [-1, 1]).
using NullSpaceFilter = fx::Mat<6, 6, fx::Q30>;
[[nodiscard]] fx::Mat<6, 2, QJac> torus_virtual_jacobian(const TorusGeometry& geom,
                                                         const TorusAngles& theta) noexcept;
[[nodiscard]] NullSpaceFilter null_space_filter(const fx::Mat<6, 2, QJac>& J_v) noexcept;

// --- wire parameters ---------------------------------------------------------------------------
// The torus tool's table (ids 1..3 are the gravity tool's compensation, gravity_tool.hpp):
//   4 stiffness_N_per_m       K (0 .. 20000, default 16000): HIL torus-sweep, 300 N/m hand
//                             20 mm off the surface at up to 0.17 m/s: 0.68 mm RMS, 1.37 mm max
//                             (4000 N/m: 2.5 / 5.2 mm; 12000 N/m: 0.89 / 1.82 mm)
//   5 damping_N_s_per_m       D (0 .. 500, default 100); K and D must satisfy D > K T / 2 at the
//                             servo rate (the wall's sampled-passivity bound, wall_tool.hpp)
//   6 L1_mm                   centre-circle radius (50 .. 1000, default 200)
//   7 L2_mm                   tube radius (10 .. 500, default 100); L2 < L1 is required (a ring
//                             torus: the tube never reaches the symmetry axis)
//   8..10 centre_x/y/z_mm     C, base frame (-2000 .. 2000, default (648, 141, 850))
//   11 orient_kp_mNm_per_rad  wrist PD stiffness (0 .. 200000, default 20000)
//   12 orient_kd_mNm_s_per_rad wrist PD damping (0 .. 20000, default 1500)
//   13 force_gain_permille    G of the tangential force loop (0 .. 40000, default 20000: 20)
//   14 force_max_mN           cap of the force loop's added force (0 .. 60000, default 40000)
// The tangential force loop (force feedback, seed 000 §1.2's "friction assist" on the torus):
// along t1, t2 the tool adds G times the hand's measured tangential force (the F/T force, base
// axes), beyond a deadband kForceDeadband_N, capped at force_max. Along the surface the arm
// then moves under (1 + G) f_hand: its inertia and the friction the compensation leaves are felt
// divided by 1 + G (HIL torus-sweep: 24.2 N felt at G = 0, 3.3 N at 10, 1.9 N at 20). Normal to
// the surface nothing changes (the constraint renders the wall). Stability: along a tangent the
// loop is the arm's mass m against the hand Z_h(s) = b_h + k_h / s with the gain 1 + G H(s), H
// the F/T filter (τ_f = 5 ms, estimator.hpp), and one period's delay. Continuous, the
// characteristic polynomial m τ_f s³ + (m + τ_f b_h) s² + (τ_f k_h + (1 + G) b_h) s + (1 + G) k_h
// is Hurwitz (Routh) iff (m + τ_f b_h)(τ_f k_h + (1 + G) b_h) > m τ_f (1 + G) k_h, true for every
// G with the scripted hand (300 N/m, 20 N·s/m: b_h > τ_f k_h). Sampled, the delay bounds G: the
// loop's crossover (1 + G) b_h / m must stay below the filter's and the delay's corner, so the
// bound scales with m / b_h. The sampled model of one tangent (torus_force_loop_test.cpp: 1 and
// 4 kHz, zero-order hold, the filter, one period's delay) is stable at G = 20 for every m from
// 0.5 kg (the PUMA's handle, with its reflected armature, is several kg in every direction) and
// diverges at G = 40 with m = 0.5 kg at 1 kHz: the table's maximum 40 needs m >= 2 kg. The cap
// bounds what a sensor fault or a hand slamming the handle can make the tool push.
// Default geometry (checked with the double model over θ1 ∈ ±40°, θ2 ∈ ±60° by
// tests/unit/sim/twins/torus/torus_reach_test.cpp): E(0, 0) = C + (0, 0, L1 + L2) =
// (0.648, 0.141, 1.150) m is the handle at the PUMA pose q = (0.55, 0, -0.1, -0.5, -1.15, 0) rad,
// whose handle z axis points along t1 within 20° (the only direction the patch's rotations move
// on a single arc, so the wrist never folds onto its q5 = 0 singularity): over the patch the
// PUMA's |q5| >= 0.63 rad, the elbow stays >= 0.51 rad from stretched, the wrist centre >= 0.39 m
// from the shoulder axis and every joint >= 0.16 rad inside its limits (all outside the
// servo's singularity and soft-limit fields, servo_config.cpp).
inline constexpr std::uint16_t kTorusToolId = 4;
inline constexpr std::uint16_t kParamTorusStiffness_N_per_m = 4;
inline constexpr std::uint16_t kParamTorusDamping_N_s_per_m = 5;
inline constexpr std::uint16_t kParamTorusL1_mm = 6;
inline constexpr std::uint16_t kParamTorusL2_mm = 7;
inline constexpr std::uint16_t kParamTorusCentreX_mm = 8;
inline constexpr std::uint16_t kParamTorusCentreY_mm = 9;
inline constexpr std::uint16_t kParamTorusCentreZ_mm = 10;
inline constexpr std::uint16_t kParamTorusOrientKp_mNm_per_rad = 11;
inline constexpr std::uint16_t kParamTorusOrientKd_mNm_s_per_rad = 12;
inline constexpr std::uint16_t kParamTorusForceGain_permille = 13;
inline constexpr std::uint16_t kParamTorusForceMax_mN = 14;

inline constexpr std::int32_t kTorusStiffnessMax_N_per_m = 20'000;
inline constexpr std::int32_t kTorusStiffnessDefault_N_per_m = 16'000;
inline constexpr std::int32_t kTorusDampingMax_N_s_per_m = 500;
inline constexpr std::int32_t kTorusDampingDefault_N_s_per_m = 100;
inline constexpr std::int32_t kTorusL1Min_mm = 50;
inline constexpr std::int32_t kTorusL1Max_mm = 1'000;
inline constexpr std::int32_t kTorusL1Default_mm = 200;
inline constexpr std::int32_t kTorusL2Min_mm = 10;
inline constexpr std::int32_t kTorusL2Max_mm = 500;
inline constexpr std::int32_t kTorusL2Default_mm = 100;
inline constexpr std::int32_t kTorusCentreMax_mm = 2'000;
inline constexpr std::int32_t kTorusCentreDefaultX_mm = 648;
inline constexpr std::int32_t kTorusCentreDefaultY_mm = 141;
inline constexpr std::int32_t kTorusCentreDefaultZ_mm = 850;
inline constexpr std::int32_t kTorusOrientKpMax_mNm_per_rad = 200'000;
inline constexpr std::int32_t kTorusOrientKpDefault_mNm_per_rad = 20'000;
inline constexpr std::int32_t kTorusOrientKdMax_mNm_s_per_rad = 20'000;
inline constexpr std::int32_t kTorusOrientKdDefault_mNm_s_per_rad = 1'500;
inline constexpr std::int32_t kTorusForceGainMax_permille = 40'000;
inline constexpr std::int32_t kTorusForceGainDefault_permille = 20'000;
inline constexpr std::int32_t kTorusForceMaxMax_mN = 60'000;
inline constexpr std::int32_t kTorusForceMaxDefault_mN = 40'000;
// Below this tangential hand force the loop adds nothing: 4x the sensor's noise (1/16 N, the
// ATI's resolution, sim/devices/ati), so a hand-off handle is not pushed around by noise x G.
inline constexpr double kForceDeadband_N = 0.25;

// The torus's own entries (without the three compensation entries that precede them).
inline constexpr std::size_t kTorusParamCount = 11;
inline constexpr runtime::ToolParam kTorusOwnParams[kTorusParamCount] = {
    {kParamTorusStiffness_N_per_m, "stiffness_N_per_m", wire::WireUnit::none, 0,
     kTorusStiffnessMax_N_per_m, kTorusStiffnessDefault_N_per_m},
    {kParamTorusDamping_N_s_per_m, "damping_N_s_per_m", wire::WireUnit::none, 0,
     kTorusDampingMax_N_s_per_m, kTorusDampingDefault_N_s_per_m},
    {kParamTorusL1_mm, "L1_mm", wire::WireUnit::none, kTorusL1Min_mm, kTorusL1Max_mm,
     kTorusL1Default_mm},
    {kParamTorusL2_mm, "L2_mm", wire::WireUnit::none, kTorusL2Min_mm, kTorusL2Max_mm,
     kTorusL2Default_mm},
    {kParamTorusCentreX_mm, "centre_x_mm", wire::WireUnit::none, -kTorusCentreMax_mm,
     kTorusCentreMax_mm, kTorusCentreDefaultX_mm},
    {kParamTorusCentreY_mm, "centre_y_mm", wire::WireUnit::none, -kTorusCentreMax_mm,
     kTorusCentreMax_mm, kTorusCentreDefaultY_mm},
    {kParamTorusCentreZ_mm, "centre_z_mm", wire::WireUnit::none, -kTorusCentreMax_mm,
     kTorusCentreMax_mm, kTorusCentreDefaultZ_mm},
    {kParamTorusOrientKp_mNm_per_rad, "orient_kp_mNm_per_rad", wire::WireUnit::none, 0,
     kTorusOrientKpMax_mNm_per_rad, kTorusOrientKpDefault_mNm_per_rad},
    {kParamTorusOrientKd_mNm_s_per_rad, "orient_kd_mNm_s_per_rad", wire::WireUnit::none, 0,
     kTorusOrientKdMax_mNm_s_per_rad, kTorusOrientKdDefault_mNm_s_per_rad},
    {kParamTorusForceGain_permille, "force_gain_permille", wire::WireUnit::none, 0,
     kTorusForceGainMax_permille, kTorusForceGainDefault_permille},
    {kParamTorusForceMax_mN, "force_max_mN", wire::WireUnit::mN, 0, kTorusForceMaxMax_mN,
     kTorusForceMaxDefault_mN},
};

// --- controller -------------------------------------------------------------------------------
struct TorusParams {
  Compensation compensation{};
  QGain stiffness_N_per_m{};          // K, along every axis of the error (eq. 5.35)
  QGain damping_N_s_per_m{};          // D (eq. 5.58)
  TorusGeometry geometry{};
  QGain orient_kp_Nm_per_rad{};       // wrist PD of eq. 5.64, the same on joints 4..6
  QGain orient_kd_Nm_s_per_rad{};
  QGain force_gain{};                 // G of the tangential force loop (0: off)
  QForce force_max_N{};               // cap of its added force
};

struct TorusBias {
  fx::Vec<2, QForce> Q_theta_Nm_per_rad{};  // generalized force on θ1, θ2
  bool replace_desired = false;
  TorusAngles theta_desired{};
  fx::Vec<2, QThetaRate> theta_rate_desired{};
};

// The controller's persistent state: all-zero means just selected.
struct TorusControlMemory {
  std::uint32_t initialized = 0;
  TorusAngles theta_prev{};  // the fallback of the next closest-point query
  fx::Rot3 R_v_handle{};     // the handle's orientation in the virtual frame, fixed at selection
};

struct TorusControlOut {
  TorusClosest closest{};                       // at the handle's position R
  fx::Vec<2, QThetaRate> theta_rate_rad_per_s{};  // θ̇ = (dθ/dx) ẋ_R
  TorusPoint desired{};                         // E and its frame at the desired angles
  Vec3<QPos> p_handle_m{};                      // R
  Vec3<QPos> error_m{};                         // E - R, base
  Vec3<QForce> force_base_N{};                  // the filtered constraint force plus the bias, base
  QForce force_normal_N{};                      // its component along n
  QForce force_tangential_N{};                  // the magnitude of its part along t1, t2
  fx::Vec<2, QForce> force_t_N{};               // its components along t1, t2
  fx::Vec3_Q30 orientation_error{};             // vec of the error quaternion, base axes
  fx::Vec<2, QForce> assist_t_N{};              // the force loop's added force along t1, t2
};

// The tangential force loop's added force along (t1, t2) of `pt`: G (|f_t| - deadband) f_t / |f_t|
// with f_t the tangential part of the hand force f_hand (base axes), capped at force_max; zero
// inside the deadband.
[[nodiscard]] fx::Vec<2, QForce> torus_force_assist(const TorusParams& params, const TorusPoint& pt,
                                                    const Vec3<QForce>& f_hand_N) noexcept;

// What torus_control computes first from the handle: its closest point and θ̇ (the shift tool
// reads them for its pattern and hands them back, so the query runs once per cycle).
struct TorusObservation {
  TorusClosest closest{};
  fx::Vec<2, QThetaRate> theta_rate_rad_per_s{};
  TorusPoint at_closest{};  // torus_point at closest.theta
};
[[nodiscard]] TorusObservation torus_observe(const TorusParams& params, const ToolInput& in,
                                             const TorusControlMemory& memory) noexcept;

using WireParams = std::array<std::int32_t, runtime::kMaxToolParams>;

// The torus parameters from wire values: the compensation from positions 0..2, the torus's own
// eleven (in kTorusOwnParams order) from positions first .. first + 10 (3 in the torus tool's
// table).
[[nodiscard]] TorusParams torus_params(const WireParams& values, std::size_t first = 3) noexcept;
// The defaults of every table entry, converted.
[[nodiscard]] TorusParams torus_default_params() noexcept;
// L2 < L1 and D > K T / 2 (or K = 0) at `rate_Hz`, for the torus's entries at `first`.
[[nodiscard]] bool torus_wire_ok(const WireParams& values, std::uint32_t rate_Hz,
                                 std::size_t first = 3) noexcept;

// τ += Jᵀ [R_v S(K e + D ė) + force loop] + (J_E⁺)ᵀ-force of the bias + wrist PD + compensation.
void torus_control(const TorusParams& params, const ToolInput& in, TorusControlMemory& memory,
                   const TorusBias& bias, TorusControlOut& out, JointArray<QTorque>& tau_Nm) noexcept;
// The same with this cycle's torus_observe (made with the same params, in and memory).
void torus_control(const TorusParams& params, const ToolInput& in, TorusControlMemory& memory,
                   const TorusObservation& obs, const TorusBias& bias, TorusControlOut& out,
                   JointArray<QTorque>& tau_Nm) noexcept;

}  // namespace haptos::tools::torus
