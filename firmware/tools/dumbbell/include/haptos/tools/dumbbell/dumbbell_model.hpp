// The dumbbell of seed 000 §3.2 in fixed point: a cylindrical shaft (mass m0, radius r, length L)
// with two sharp-edged wheels (masses mw1, mw2, radius R, negligible thickness) at its ends,
// free to spin on the axle (8 DOF) or locked to it (6 DOF), touching the plane z = z_s with one
// wheel, or rolling on it without slip with both (3 DOF). The hand's wrench at the handle (the
// axle's midpoint) drives it; the admittance controller reads the handle's pose, twist and
// acceleration back. The double twin is sim/twins/dumbbell (haptos::twins::dumbbell), same API.
//
// Coordinates (seed 000 eq. 3.6–3.45): frame D on the axle, x_D along it from wheel 2 to wheel 1,
// R_base_D = Rz(α) Ry(β) Rx(γ) (ZYX Euler, eq. 3.8; inverse eq. 3.10); the system's centre of mass
// (on the axle, e = (mw1 - mw2) L / (2 m) from the midpoint towards wheel 1); the wheels' angles
// relative to the axle. Speeds: u1..u3 the axle's angular velocity in D, u4..u6 the CM velocity in
// base axes, u7, u8 each wheel's absolute spin along x_D (eq. 3.45; locked wheels: u7 = u8 = u1).
// The Euler reference frame is the base frame (z up, the plane's normal), so cβ = 0 is the axle
// vertical. The thesis (§3.2) orients the dumbbell so that this singularity coincides with the
// PUMA's own (q4 = q6 = 0); here the axle is horizontal whenever it rolls, and in flight the
// workspace box's |β| <= β_max keeps it away (1/cβ <= 2.8 at the default 1.2 rad).
//
// Mass properties (eq. 3.27–3.28, 3.59–3.63), principal in D, about the CM:
//   I1D = m0 r²/2 (shaft), I1w_i = mw_i R²/2 (wheel i), transverse
//   It = m0 r²/4 + m0 L²/12 + (mw1 + mw2) R²/4 + m0 e² + mw1 (L/2 - e)² + mw2 (L/2 + e)².
// Kinetic energy T = ½ (I1D u1² + It (u2² + u3²) + m |v|² + I1w1 u7² + I1w2 u8²): the mass matrix
// is diagonal and constant in these speeds (the wheels are axisymmetric), which the integrator
// uses.
//
// Dynamics and integrator (one servo period dt, split into `substeps` equal steps):
// - Free flight (eq. 3.67–3.74): I1D u̇1 = M1, It u̇2 = M2 - Λ It u3, It u̇3 = M3 + Λ It u2 with
//   Λ = (Hx - It u1) / It, Hx = I1D u1 + I1w1 u7 + I1w2 u8 (the axial momentum), u̇7 = u̇8 = 0,
//   m v̇ = F - m g z. Integrated by Strang splitting: half a kick of the wrench impulse, then the
//   force-free motion, which is exact here — u1, u7, u8 and v constant and (u2, u3) rotating by
//   Λ dt — then the other half kick; then the coordinates from the updated speeds (semi-implicit /
//   symplectic Euler, kinematic equations eq. 3.44). Force-free, T is conserved exactly (in fixed
//   point to the rounding of the rotation by Λ dt).
// - One wheel on the plane: a frictionless unilateral contact at its lowest point, handled at the
//   velocity level (Moreau time stepping): a normal impulse that stops the contact point's approach
//   (plastic, never pulling), then a position projection onto the plane.
// - Both wheels on the plane: rolling without slip (eq. 3.105–3.112, re-derived): with the axle
//   horizontal, a = x_D, n = z, f = n × a, the midpoint moves at V f and the axle yaws at Ω,
//   V = -R (u7 + u8) / 2, Ω = -R (u7 - u8) / L, ω = u1 a + Ω n. Independent speeds (u1, u7, u8)
//   (locked wheels: u1 alone, Ω = 0); their mass matrix is constant, and every gyroscopic term
//   of the reduced (Kane) equations vanishes, so I1D u̇1 = M·a and M_r (u̇7, u̇8) = Q_r with
//   Q_r = (F·f) ∂V/∂u + (M·n) ∂Ω/∂u. Force-free, (u1, u7, u8) are constant and T is conserved
//   exactly (the thesis's eq. 3.104 formulation does not conserve it). The normal forces N1, N2
//   follow from the vertical force and the moment balance about f (with the gyroscopic Hx Ω and
//   the lateral friction); a wheel whose N < 0 lifts off.
// - Touch-down of the second wheel (impact into rolling): a perfectly plastic, sticking impact —
//   impulses only at the two contact points, so the generalised momenta of the rolling speeds,
//   p = Bᵀ M u (B: the rolling velocity basis), are conserved: among them the angular momentum
//   about the contact line and the shaft's axial momentum I1D u1. The stored wheel spin therefore
//   drives the dumbbell after touch-down (seed 000 Fig. 7.20–7.23). Lift-off keeps every speed.
// - Workspace box: the CM stays within ±box_half of its position at dumbbell_init and |β| <= β_max;
//   at a face the outward speed is removed (a plastic wall, the thesis's "wall effect").
//
// Formats: angles Q28 rad (±8; α, γ and the wheel angles wrap to (-π, π]); positions Q28 m;
// angular speeds Q24 rad/s (±128, 6.0e-8); linear speeds Q26 m/s (±32, 1.5e-8); masses Q24 kg;
// inertias Q28 kg·m² (±8, 3.7e-9); momenta Q26 (±32, 1.5e-8); accelerations Q17 (±16384,
// 7.6e-6). Inside a step the moments are Q24 N·m and each kick's speed change M t / I is one
// rounding of the exact product (the shaft's I1D = 1.2e-3 kg·m² would magnify any intermediate
// rounding); the rolling accelerations are Q20 rad/s². Measured against the twin
// (tests/unit/sim/twins/dumbbell): the speeds drift apart by at most ½ LSB per step.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/fx/accum.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/status.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/robot/pose.hpp"
#include "haptos/safety/formats.hpp"

namespace haptos::tools::dumbbell {

using QAngle = fx::Q<28>;        // rad
using QAngVel = fx::Q<24>;       // rad/s
using QLinVel = fx::Q<26>;       // m/s
using QMassKg = fx::Q<24>;       // kg
using QInertiaKgm2 = fx::Q<28>;  // kg·m²
using QMomentum = fx::Q<26>;     // kg·m²/s and kg·m/s: ±32, 1.5e-8
using QImpulse = fx::Q<28>;      // N·s and N·m·s over one step: ±8, 3.7e-9
using QInvInertia = fx::Q<18>;   // 1/(kg·m²): the rolling mass matrix's inverse, ±8192, 3.8e-6
using QAccel = robot::QAcc;      // m/s², rad/s²
using safety::QForceN;
using safety::QMomentNm;
using safety::QSeconds;

// --- parameters as wire integers (a tool's parameter table maps onto these) --------------------
inline constexpr std::int32_t kShaftMassDefault_g = 6'000;  // 6 + 2 + 2 = 10 kg (seed 000 §7.1)
inline constexpr std::int32_t kWheelMassDefault_g = 2'000;
inline constexpr std::int32_t kShaftRadiusDefault_mm = 20;
inline constexpr std::int32_t kShaftLengthDefault_mm = 300;
inline constexpr std::int32_t kWheelRadiusDefault_mm = 100;
inline constexpr std::int32_t kGravityDefault_mm_per_s2 = 0;  // "set to zero for all simulations"
inline constexpr std::int32_t kSurfaceZDefault_mm = 210;      // seed 000 §7.1: z = 0.21 m
inline constexpr std::int32_t kBoxHalfDefault_mm = 300;
inline constexpr std::int32_t kBetaMaxDefault_mrad = 1'200;  // 69°: cβ >= 0.36
inline constexpr std::int32_t kSubstepsDefault = 1;

// Ranges: they keep every inertia below 8 kg·m² (Q28) and the rolling M_r⁻¹ inside ±4096; a
// combination whose M_r⁻¹ does not fit (a very light dumbbell on large wheels) is refused. The
// per-part floor is 1 g (10 g before session 6): the format, not the table, decides how light a
// dumbbell can be (21 g of the default geometry, dumbbell_model_test.cpp).
inline constexpr std::int32_t kMassMin_g = 1;
inline constexpr std::int32_t kMassMax_g = 20'000;
inline constexpr std::int32_t kLengthMin_mm = 1;
inline constexpr std::int32_t kLengthMax_mm = 600;  // any dimension's wire range
inline constexpr std::int32_t kShaftLengthMax_mm = kLengthMax_mm;
inline constexpr std::int32_t kRadiusMax_mm = 300;  // r and R (dumbbell_wire_ok)
inline constexpr std::int32_t kGravityMax_mm_per_s2 = 20'000;
inline constexpr std::int32_t kSurfaceZMax_mm = 2'000;
inline constexpr std::int32_t kBoxHalfMax_mm = 1'000;
inline constexpr std::int32_t kBetaMaxMax_mrad = 1'400;  // cβ >= 0.17: the kinematics' 1/cβ <= 6
inline constexpr std::int32_t kSubstepsMax = 16;

enum class AxleAxis : std::int32_t { kHandleX = 0, kHandleY = 1, kHandleZ = 2 };

struct DumbbellWire {
  std::int32_t shaft_mass_g = kShaftMassDefault_g;             // m0
  std::int32_t shaft_radius_mm = kShaftRadiusDefault_mm;       // r
  std::int32_t shaft_length_mm = kShaftLengthDefault_mm;       // L, wheel to wheel
  std::int32_t wheel1_mass_g = kWheelMassDefault_g;            // mw1 (at +L/2 x_D)
  std::int32_t wheel2_mass_g = kWheelMassDefault_g;            // mw2 (at -L/2 x_D)
  std::int32_t wheel_radius_mm = kWheelRadiusDefault_mm;       // R (> r)
  std::int32_t gravity_mm_per_s2 = kGravityDefault_mm_per_s2;  // g along -z (0 .. 20000)
  std::int32_t surface_z_mm = kSurfaceZDefault_mm;             // z_s of the plane (±2000)
  std::int32_t wheels_free = 1;                                // 1: 8 DOF, 0: locked (6 DOF)
  std::int32_t axle_axis =
      static_cast<std::int32_t>(AxleAxis::kHandleZ);  // the handle's axis = x_D
  std::int32_t box_half_mm = kBoxHalfDefault_mm;      // workspace box half size (CM)
  std::int32_t beta_max_mrad = kBetaMaxDefault_mrad;  // |β| bound
  std::int32_t substeps = kSubstepsDefault;           // integration steps per call (1 .. 16)
};

// Every field in range, r < R <= 2 L, and the rolling mass matrix's inverse inside QInvInertia.
[[nodiscard]] bool dumbbell_wire_ok(const DumbbellWire& w) noexcept;

// --- the model's constants (built once from the wire values) -----------------------------------
struct DumbbellParams {
  QMassKg m_kg{};                 // m0 + mw1 + mw2
  robot::QPos e_m{};              // CM offset from the midpoint along x_D (towards wheel 1)
  robot::QPos half_length_m{};    // L / 2
  robot::QPos wheel_radius_m{};   // R
  fx::Q<28> wheel_over_length{};  // R / L (<= 2: dumbbell_wire_ok)
  QInertiaKgm2 I1_shaft{};        // I1D
  std::array<QInertiaKgm2, 2> I1_wheel{};  // I1w1, I1w2
  QInertiaKgm2 It{};                       // transverse, about the CM (wheels included)
  QInertiaKgm2 I1_locked{};                // I1D + I1w1 + I1w2
  robot::QAcc gravity_m_per_s2{};
  robot::QPos surface_z_m{};
  bool wheels_free = true;
  fx::Rot3 R_handle_D = fx::Rot3::identity();  // the axle frame in the handle frame
  robot::QPos box_half_m{};
  QAngle beta_max_rad{};
  std::int32_t substeps = 1;
  // Rolling: M_r⁻¹ of the speeds (u7, u8) (free wheels) or of u1 (locked: entry (0, 0)).
  fx::Mat<2, 2, QInvInertia> Mr_inv{};
};

[[nodiscard]] DumbbellParams dumbbell_params(const DumbbellWire& w) noexcept;

// --- state ---------------------------------------------------------------------------------------
enum class DumbbellContact : std::int32_t {
  kFree = 0,     // no wheel on the plane
  kWheel1 = 1,   // wheel 1 touching, sliding without friction
  kWheel2 = 2,   // wheel 2 touching
  kRolling = 3,  // both wheels down, rolling without slip
};

struct DumbbellState {
  fx::Vec<3, QAngle> euler_rad{};                 // (α, β, γ), R_base_D = Rz Ry Rx
  fx::Vec<3, robot::QPos> p_cm_m{};               // CM, base frame
  std::array<QAngle, 2> wheel_rad{};              // wheel angles relative to the axle
  fx::Vec<3, QAngVel> omega_D_rad_per_s{};        // u1, u2, u3 (axes of D)
  fx::Vec<3, QLinVel> v_cm_m_per_s{};             // u4, u5, u6 (base axes)
  std::array<QAngVel, 2> wheel_spin_rad_per_s{};  // u7, u8 (absolute spin along x_D)
  DumbbellContact contact = DumbbellContact::kFree;
  std::array<QForceN, 2> normal_force_N{};  // the plane's push on each wheel, last step
  fx::Vec<3, robot::QPos> box_centre_m{};   // the workspace box's centre (CM at init)
  // The handle's acceleration over the last call without impulses (computed-torque feed-forward).
  fx::Vec<3, QAccel> a_handle_m_per_s2{};
  fx::Vec<3, QAccel> alpha_rad_per_s2{};
  // Each integrated quantity's sub-LSB remainder, in 1/256 LSB (error feedback: a steady push
  // rounds every step's increment the same way, and carrying the remainder keeps the state within
  // one LSB of its exact sum instead of drifting by up to ½ LSB per step). Order: u1..u8, p_cm,
  // α β γ, the wheel angles.
  std::array<std::int32_t, 16> residual{};
  std::int32_t initialized = 0;  // 0: never initialised (all-zero tool memory)
};

// The hand's wrench on the dumbbell at the handle point, base axes.
struct DumbbellWrench {
  fx::Vec<3, QForceN> f_N{};
  fx::Vec<3, QMomentNm> m_Nm{};
};

struct DumbbellTwist {
  fx::Vec<3, QLinVel> v_m_per_s{};    // the handle point's velocity, base axes
  fx::Vec<3, QAngVel> w_rad_per_s{};  // the axle's angular velocity, base axes
};

struct DumbbellAccel {
  fx::Vec<3, QAccel> a_m_per_s2{};        // the handle point's acceleration, base axes
  fx::Vec<3, QAccel> alpha_rad_per_s2{};  // the axle's angular acceleration, base axes
};

// At rest with the handle at T_base_handle (the axle is the handle's axle_axis), free of the plane:
// a pose whose wheels are below it is lifted onto it, a |β| beyond β_max is clamped, and the box
// is centred on the resulting CM.
void dumbbell_init(const DumbbellParams& params, const robot::Pose& T_base_handle,
                   DumbbellState& state) noexcept;

// Advance by dt (one servo period) under the hand's wrench.
void dumbbell_step(const DumbbellParams& params, const DumbbellWrench& wrench, QSeconds dt_s,
                   DumbbellState& state) noexcept;

// What the controller tracks: the handle frame's pose, twist and acceleration (base frame).
[[nodiscard]] robot::Pose dumbbell_handle_pose(const DumbbellParams& params,
                                               const DumbbellState& state) noexcept;
[[nodiscard]] DumbbellTwist dumbbell_handle_twist(const DumbbellParams& params,
                                                  const DumbbellState& state) noexcept;
[[nodiscard]] DumbbellAccel dumbbell_handle_accel(const DumbbellParams& params,
                                                  const DumbbellState& state) noexcept;

// Height of wheel k's lowest point above the plane (k = 0: wheel 1, 1: wheel 2), m:
// z_cm - (±L/2 - e) sβ - R cβ - z_s.
[[nodiscard]] robot::QPos dumbbell_wheel_gap_m(const DumbbellParams& params,
                                               const DumbbellState& state, std::size_t k) noexcept;

// R_base_D from the Euler angles (eq. 3.8).
[[nodiscard]] fx::Rot3 dumbbell_axle_rotation(const DumbbellState& state) noexcept;

// Kinetic energy T (above) and potential m g z_cm, J (Q24: ±128 J, 6.0e-8 J).
[[nodiscard]] fx::Q<24> dumbbell_energy_J(const DumbbellParams& params,
                                          const DumbbellState& state) noexcept;

// --- the step's integration helpers (dumbbell_model_step.cpp; here to keep that file short) -----
namespace detail {

inline constexpr std::int32_t kPi_Q28 = 843'314'857;       // round(π 2^28)
inline constexpr std::int32_t kTwoPi_Q28 = 1'686'629'713;  // round(2π 2^28)

// An angle wrapped to (-π, π] after a step's increment (< π).
inline QAngle wrap(QAngle a) {
  if (a.raw > kPi_Q28) {
    return QAngle::from_raw(a.raw - kTwoPi_Q28);
  }
  if (a.raw <= -kPi_Q28) {
    return QAngle::from_raw(a.raw + kTwoPi_Q28);
  }
  return a;
}

// Error feedback (DumbbellState::residual): increments are formed with kResidualBits more
// fraction bits than their quantity, and the remainder below its LSB is carried to the next step.
inline constexpr int kResidualBits = 8;
enum ResidualSlot : std::size_t {
  kResOmega = 0,   // 0..2: u1..u3
  kResVel = 3,     // 3..5: u4..u6
  kResSpin = 6,    // 6..7: u7, u8
  kResPos = 8,     // 8..10: p_cm
  kResEuler = 11,  // 11..13: α, β, γ
  kResWheel = 14,  // 14..15: wheel angles
};

// x += fine · 2^-kResidualBits LSB, the remainder kept in `residual` (floor split: 0 <= r < 256).
template <int kF>
void accumulate(fx::Q<kF>& x, std::int32_t& residual, std::int64_t fine) {
  const std::int64_t total = fine + residual;
  const std::int64_t whole = total >> kResidualBits;  // arithmetic: floor
  residual = static_cast<std::int32_t>(total - whole * (std::int64_t{1} << kResidualBits));
  x = x + fx::Q<kF>::from_raw(fx::detail::saturate(whole));
}

// rate · h as a fine increment of a quantity in Q<kFx> (rate in Q<kFr>, h in Q30).
template <int kFx, int kFr>
std::int64_t fine_product(fx::Q<kFr> rate, QSeconds h) {
  constexpr int kShift = kFr + QSeconds::kFracBits - kFx - kResidualBits;
  static_assert(kShift > 0, "fine_product: the product must carry more bits than the result");
  return fx::detail::round_shift(std::int64_t{rate.raw} * h.raw, kShift);
}

// round(a t / d) with one rounding: a kick's speed change, impulse a t over inertia d,
// without forming the small impulse a t in a fixed format (a 1e-6 N·m·s impulse has 8 bits in
// Q28, and the shaft's 1.2e-3 kg·m² would turn that into 1.5e-6 rad/s, 25 LSB of Q24).
// The result is a fine increment (kResidualBits below QOut's LSB) for accumulate().
template <fx::QFormat QOut, int kFa, int kFd>
std::int64_t kick_fine(fx::Q<kFa> a, QSeconds t, fx::Q<kFd> d) {
  if (d.raw == 0) {
    fx::detail::raise(fx::Status::kDivideByZero);
    return 0;
  }
  constexpr int kShift = QOut::kFracBits + kResidualBits + kFd - kFa - QSeconds::kFracBits;
  constexpr int kNumLimitBits = 62;
  constexpr std::int64_t kFineLimit = std::int64_t{1} << (31 + kResidualBits);
  const std::int64_t prod = std::int64_t{a.raw} * t.raw;  // exact: |t| < 2
  std::int64_t num = prod;
  std::int64_t den = d.raw;
  if constexpr (kShift >= 0) {
    constexpr std::int64_t kLimit = std::int64_t{1} << (kNumLimitBits - kShift);
    if (prod >= kLimit || prod <= -kLimit) {
      fx::detail::raise(fx::Status::kOverflow);
      return (prod < 0) != (d.raw < 0) ? -kFineLimit : kFineLimit;
    }
    num = prod * (std::int64_t{1} << kShift);
  } else {
    den = den * (std::int64_t{1} << -kShift);
  }
  return fx::detail::div_round(num, den);
}

}  // namespace detail

}  // namespace haptos::tools::dumbbell
