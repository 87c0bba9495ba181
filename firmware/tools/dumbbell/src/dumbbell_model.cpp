// The dumbbell's constants from its wire parameters, its initial state, and what the controller
// reads back (handle pose, twist, acceleration), in fixed point. The dynamics:
// dumbbell_model_step.cpp.
//
// Mass properties are formed exactly in integers of g·mm² (1e-9 kg·m²) and rounded once into
// Q28 kg·m²: It = m0 r²/4 + m0 L²/12 + (mw1 + mw2) R²/4 + (mw1 + mw2) L²/4 - (mw1 - mw2)² L²/(4 m)
// (the parallel-axis sum about the CM written without e). The rolling mass matrix of (u7, u8) in
// the same units, with Δm = mw1 - mw2 (the CM speed V + e Ω has coefficients -R (m ± Δm)/(2 m)):
//   M11 = R² (m + Δm)² / (4 m) + It R²/L² + I1w1,  M22 = R² (m - Δm)² / (4 m) + It R²/L² + I1w2,
//   M12 = R² (m² - Δm²) / (4 m) - It R²/L²;   locked wheels: M = I1D + I1w1 + I1w2 + m R².
#include "haptos/tools/dumbbell/dumbbell_model.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>

#include "haptos/fx/accum.hpp"
#include "haptos/fx/atan2.hpp"
#include "haptos/fx/sqrt.hpp"
#include "haptos/fx/trig.hpp"

namespace haptos::tools::dumbbell {
namespace {

using robot::QPos;

constexpr std::int64_t kMilli = 1'000;
constexpr std::int64_t kNanoPerUnit = 1'000'000'000;  // g·mm² per kg·m²
constexpr int kInvFrac = QInvInertia::kFracBits;
// |M_r⁻¹| entries are kept below 2^30 raw (4096 1/(kg·m²)): half the format, room for rounding.
// (Q18 since session 5: Q20's 1024 refused dumbbells below 81 g, the floor the stability sweep
// reached; Q18 admits 21 g of the default geometry, and still resolves the default dumbbell's
// largest entry, about 7 1/(kg·m²), to 5e-7.)
constexpr int kInvLimitBits = 30;
constexpr int kMantissaBits = 31;
// R / L bound: keeps the rolling coefficients R / L and It R / L inside their Q28 / Q26 formats.
constexpr std::int32_t kWheelOverLengthMax = 2;
// Mass-matrix entries below 8 kg·m² (the Q28 range), in g·mm².
constexpr std::int64_t kEntryMax_g_mm2 = 8 * 1'000'000'000LL;

// round(n · 2^frac / den) for den > 0, saturating: a wire integer ratio into a Q format.
template <fx::QFormat QOut>
QOut ratio(std::int64_t n, std::int64_t den) {
  constexpr std::int64_t kLimit = std::int64_t{1} << (62 - QOut::kFracBits);
  if (n >= kLimit || n <= -kLimit) {
    return QOut::from_raw(fx::detail::overflowed(n < 0));
  }
  return QOut::from_raw(
      fx::detail::saturate(fx::detail::div_round(n * (std::int64_t{1} << QOut::kFracBits), den)));
}

QInertiaKgm2 inertia_from_g_mm2(std::int64_t x) {
  return ratio<QInertiaKgm2>(x, kNanoPerUnit);
}

struct MassProperties {
  std::int64_t m_g;
  std::int64_t dm_g;  // mw1 - mw2
  std::int64_t I1_shaft;
  std::int64_t I1_wheel[2];
  std::int64_t It;
  std::int64_t Mr[3];  // M11, M12, M22 (free wheels) or M (locked, in Mr[0])
};

// All in g, mm, g·mm² (exact but for the two divisions by m, rounded to 1e-9 kg·m²).
MassProperties mass_properties(const DumbbellWire& w) {
  MassProperties mp{};
  const std::int64_t m0 = w.shaft_mass_g;
  const std::int64_t mw1 = w.wheel1_mass_g;
  const std::int64_t mw2 = w.wheel2_mass_g;
  const std::int64_t r = w.shaft_radius_mm;
  const std::int64_t L = w.shaft_length_mm;
  const std::int64_t R = w.wheel_radius_mm;
  constexpr std::int64_t kHalf = 2;
  constexpr std::int64_t kQuarter = 4;
  constexpr std::int64_t kTwelfth = 12;
  mp.m_g = m0 + mw1 + mw2;
  mp.dm_g = mw1 - mw2;
  mp.I1_shaft = fx::detail::div_round(m0 * r * r, kHalf);
  mp.I1_wheel[0] = fx::detail::div_round(mw1 * R * R, kHalf);
  mp.I1_wheel[1] = fx::detail::div_round(mw2 * R * R, kHalf);
  const std::int64_t wheels = mw1 + mw2;
  // The common denominator 12 m keeps every term but the last exact.
  const std::int64_t m12 = kTwelfth * mp.m_g;
  const std::int64_t it_num = 3 * m0 * r * r * mp.m_g + m0 * L * L * mp.m_g +
                              3 * wheels * R * R * mp.m_g + 3 * wheels * L * L * mp.m_g -
                              3 * mp.dm_g * mp.dm_g * L * L;
  mp.It = fx::detail::div_round(it_num, m12);
  if (w.wheels_free != 0) {
    const std::int64_t spin = fx::detail::div_round(mp.It * R * R, L * L);
    const std::int64_t sum = mp.m_g + mp.dm_g;
    const std::int64_t diff = mp.m_g - mp.dm_g;
    const std::int64_t m4 = kQuarter * mp.m_g;
    mp.Mr[0] = fx::detail::div_round(R * R * sum * sum, m4) + spin + mp.I1_wheel[0];
    mp.Mr[1] = fx::detail::div_round(R * R * sum * diff, m4) - spin;
    mp.Mr[2] = fx::detail::div_round(R * R * diff * diff, m4) + spin + mp.I1_wheel[1];
  } else {
    mp.Mr[0] = mp.I1_shaft + mp.I1_wheel[0] + mp.I1_wheel[1] + mp.m_g * R * R;
  }
  return mp;
}

// M_r⁻¹ in QInvInertia, or false when an entry would leave ±2^30 raw. The determinant is exact in
// Q56 (entries < 8 kg·m²), normalised to a 31-bit mantissa before each division.
bool rolling_inverse(const MassProperties& mp, bool free_wheels, fx::Mat<2, 2, QInvInertia>& inv) {
  constexpr std::int64_t kEntryMax = std::int64_t{1} << kMantissaBits;  // 8 kg·m² in Q28
  for (const std::int64_t entry : mp.Mr) {
    if (entry >= kEntryMax_g_mm2 || entry <= -kEntryMax_g_mm2) {
      return false;
    }
  }
  const QInertiaKgm2 m11 = inertia_from_g_mm2(mp.Mr[0]);
  if (m11.raw <= 0 || m11.raw >= kEntryMax - 1) {
    return false;
  }
  if (!free_wheels) {
    if (m11.raw < (std::int64_t{1} << (QInertiaKgm2::kFracBits - (kInvLimitBits - kInvFrac)))) {
      return false;
    }
    inv = {};
    inv(0, 0) = fx::div<QInvInertia>(QInertiaKgm2::one(), m11);
    return true;
  }
  const QInertiaKgm2 m12 = inertia_from_g_mm2(mp.Mr[1]);
  const QInertiaKgm2 m22 = inertia_from_g_mm2(mp.Mr[2]);
  if (m22.raw <= 0 || m22.raw >= kEntryMax - 1) {
    return false;
  }
  const std::int64_t det = std::int64_t{m11.raw} * m22.raw - std::int64_t{m12.raw} * m12.raw;
  if (det <= 0) {
    return false;
  }
  const int width = static_cast<int>(std::bit_width(static_cast<std::uint64_t>(det)));
  const int sd = width > kMantissaBits ? width - kMantissaBits : 0;
  const auto det_m = static_cast<std::int32_t>(fx::detail::round_shift(det, sd));
  // inv raw = M raw · 2^(46 - sd) / det_m; it stays below 2^30 iff |M| 2^(16 - sd) < det_m.
  constexpr int kShiftBase = 2 * QInertiaKgm2::kFracBits - QInertiaKgm2::kFracBits + kInvFrac;
  const auto fits = [&](std::int32_t num) {
    const std::int64_t mag = num < 0 ? -std::int64_t{num} : num;
    constexpr int kHeadroom = kShiftBase - kInvLimitBits;  // 16
    return sd <= kHeadroom ? (mag << (kHeadroom - sd)) < det_m
                           : mag < (std::int64_t{det_m} << (sd - kHeadroom));
  };
  if (!fits(m11.raw) || !fits(m12.raw) || !fits(m22.raw)) {
    return false;
  }
  const auto entry = [&](std::int32_t num) {
    return QInvInertia::from_raw(fx::detail::div_raw(num, det_m, kShiftBase - sd));
  };
  inv(0, 0) = entry(m22.raw);
  inv(0, 1) = entry(-m12.raw);
  inv(1, 0) = inv(0, 1);
  inv(1, 1) = entry(m11.raw);
  return true;
}

bool in_range(std::int32_t v, std::int32_t lo, std::int32_t hi) {
  return v >= lo && v <= hi;
}

// The axle frame in the handle frame: x_D along the handle's axis `axis`, the others cyclic.
fx::Rot3 handle_to_axle(std::int32_t axis) {
  fx::Rot3 R{};
  constexpr std::size_t kAxes = 3;
  for (std::size_t c = 0; c < kAxes; ++c) {
    R((static_cast<std::size_t>(axis) + c) % kAxes, c) = fx::Q30::one();
  }
  return R;
}

}  // namespace

bool dumbbell_wire_ok(const DumbbellWire& w) noexcept {
  const bool ranges = in_range(w.shaft_mass_g, kMassMin_g, kMassMax_g) &&
                      in_range(w.wheel1_mass_g, kMassMin_g, kMassMax_g) &&
                      in_range(w.wheel2_mass_g, kMassMin_g, kMassMax_g) &&
                      in_range(w.shaft_radius_mm, kLengthMin_mm, kRadiusMax_mm) &&
                      in_range(w.shaft_length_mm, kLengthMin_mm, kShaftLengthMax_mm) &&
                      in_range(w.wheel_radius_mm, w.shaft_radius_mm + 1, kRadiusMax_mm) &&
                      w.wheel_radius_mm <= kWheelOverLengthMax * w.shaft_length_mm &&
                      in_range(w.gravity_mm_per_s2, 0, kGravityMax_mm_per_s2) &&
                      in_range(w.surface_z_mm, -kSurfaceZMax_mm, kSurfaceZMax_mm) &&
                      in_range(w.wheels_free, 0, 1) && in_range(w.axle_axis, 0, 2) &&
                      in_range(w.box_half_mm, kLengthMin_mm, kBoxHalfMax_mm) &&
                      in_range(w.beta_max_mrad, 0, kBetaMaxMax_mrad) &&
                      in_range(w.substeps, 1, kSubstepsMax);
  if (!ranges) {
    return false;
  }
  fx::Mat<2, 2, QInvInertia> inv;
  return rolling_inverse(mass_properties(w), w.wheels_free != 0, inv);
}

DumbbellParams dumbbell_params(const DumbbellWire& w) noexcept {
  DumbbellParams p;
  const MassProperties mp = mass_properties(w);
  p.m_kg = ratio<QMassKg>(mp.m_g, kMilli);
  p.e_m = ratio<QPos>(mp.dm_g * w.shaft_length_mm, 2 * mp.m_g * kMilli);
  p.half_length_m = ratio<QPos>(w.shaft_length_mm, 2 * kMilli);
  p.wheel_radius_m = ratio<QPos>(w.wheel_radius_mm, kMilli);
  p.wheel_over_length =
      ratio<fx::Q<28>>(w.wheel_radius_mm, w.shaft_length_mm < 1 ? 1 : w.shaft_length_mm);
  p.I1_shaft = inertia_from_g_mm2(mp.I1_shaft);
  p.I1_wheel = {inertia_from_g_mm2(mp.I1_wheel[0]), inertia_from_g_mm2(mp.I1_wheel[1])};
  p.It = inertia_from_g_mm2(mp.It);
  p.I1_locked = inertia_from_g_mm2(mp.I1_shaft + mp.I1_wheel[0] + mp.I1_wheel[1]);
  p.gravity_m_per_s2 = ratio<robot::QAcc>(w.gravity_mm_per_s2, kMilli);
  p.surface_z_m = ratio<QPos>(w.surface_z_mm, kMilli);
  p.wheels_free = w.wheels_free != 0;
  p.R_handle_D = handle_to_axle(w.axle_axis);
  p.box_half_m = ratio<QPos>(w.box_half_mm, kMilli);
  p.beta_max_rad = ratio<QAngle>(w.beta_max_mrad, kMilli);
  p.substeps = w.substeps < 1 ? 1 : (w.substeps > kSubstepsMax ? kSubstepsMax : w.substeps);
  if (!rolling_inverse(mp, p.wheels_free, p.Mr_inv)) {
    p.Mr_inv = {};  // refused by dumbbell_wire_ok: rolling then never accelerates
  }
  return p;
}

fx::Rot3 dumbbell_axle_rotation(const DumbbellState& s) noexcept {
  return fx::compose(fx::rot_z(s.euler_rad[0]),
                     fx::compose(fx::rot_y(s.euler_rad[1]), fx::rot_x(s.euler_rad[2])));
}

QPos dumbbell_wheel_gap_m(const DumbbellParams& p, const DumbbellState& s, std::size_t k) noexcept {
  const fx::SinCos b = fx::sincos(s.euler_rad[1]);
  const QPos offset = (k == 0 ? p.half_length_m : -p.half_length_m) - p.e_m;
  return s.p_cm_m[2] - fx::mul<QPos>(offset, b.sin) - fx::mul<QPos>(p.wheel_radius_m, b.cos) -
         p.surface_z_m;
}

void dumbbell_init(const DumbbellParams& p, const robot::Pose& T_base_handle,
                   DumbbellState& s) noexcept {
  s = DumbbellState{};
  const fx::Rot3 R = fx::compose(T_base_handle.R, p.R_handle_D);
  // eq. 3.10: β = atan2(-r31, √(r11² + r21²)), α = atan2(r21, r11), γ = atan2(r32, r33).
  fx::Vec<2, fx::Q30> first_column;
  first_column[0] = R(0, 0);
  first_column[1] = R(1, 0);
  const QAngle beta = fx::atan2<QAngle>(-R(2, 0), fx::norm(first_column));
  s.euler_rad[0] = fx::atan2<QAngle>(R(1, 0), R(0, 0));
  s.euler_rad[1] = fx::clamp(beta, -p.beta_max_rad, p.beta_max_rad);
  s.euler_rad[2] = fx::atan2<QAngle>(R(2, 1), R(2, 2));
  const fx::Rot3 R_base_D = dumbbell_axle_rotation(s);
  for (std::size_t i = 0; i < 3; ++i) {
    s.p_cm_m[i] = T_base_handle.p_m[i] + fx::mul<QPos>(p.e_m, R_base_D(i, 0));
  }
  const QPos gap = fx::min(dumbbell_wheel_gap_m(p, s, 0), dumbbell_wheel_gap_m(p, s, 1));
  if (gap.raw < 0) {
    s.p_cm_m[2] -= gap;
  }
  s.box_centre_m = s.p_cm_m;
  s.initialized = 1;
}

robot::Pose dumbbell_handle_pose(const DumbbellParams& p, const DumbbellState& s) noexcept {
  const fx::Rot3 R = dumbbell_axle_rotation(s);
  robot::Pose T;
  T.R = fx::compose(R, fx::inverse(p.R_handle_D));
  for (std::size_t i = 0; i < 3; ++i) {
    T.p_m[i] = s.p_cm_m[i] - fx::mul<QPos>(p.e_m, R(i, 0));
  }
  return T;
}

DumbbellTwist dumbbell_handle_twist(const DumbbellParams& p, const DumbbellState& s) noexcept {
  const fx::Rot3 R = dumbbell_axle_rotation(s);
  DumbbellTwist t;
  t.w_rad_per_s = fx::rotate(R, s.omega_D_rad_per_s);
  // v_handle = v_cm + ω × (-e a) = v_cm - e (ω × a).
  const fx::Vec<3, QAngVel> w_x_a = fx::cross<QAngVel>(t.w_rad_per_s, R.col(0));
  for (std::size_t i = 0; i < 3; ++i) {
    t.v_m_per_s[i] = s.v_cm_m_per_s[i] - fx::mul<QLinVel>(p.e_m, w_x_a[i]);
  }
  return t;
}

DumbbellAccel dumbbell_handle_accel(const DumbbellParams&, const DumbbellState& s) noexcept {
  return DumbbellAccel{s.a_handle_m_per_s2, s.alpha_rad_per_s2};
}

fx::Q<24> dumbbell_energy_J(const DumbbellParams& p, const DumbbellState& s) noexcept {
  using QEnergy = fx::Q<24>;
  // ½ Σ (I u) u: each momentum rounded to Q26, then its product with the speed to Q50 exactly.
  fx::Accum<QMomentum::kFracBits + QAngVel::kFracBits> rot;
  const auto add = [&rot](QInertiaKgm2 I, QAngVel u) {
    rot.add_product(fx::mul<QMomentum>(I, u), u);
  };
  add(p.I1_shaft, s.omega_D_rad_per_s[0]);
  add(p.It, s.omega_D_rad_per_s[1]);
  add(p.It, s.omega_D_rad_per_s[2]);
  add(p.I1_wheel[0], s.wheel_spin_rad_per_s[0]);
  add(p.I1_wheel[1], s.wheel_spin_rad_per_s[1]);
  fx::Accum<QMomentum::kFracBits + QLinVel::kFracBits> lin;
  for (std::size_t i = 0; i < 3; ++i) {
    lin.add_product(fx::mul<QMomentum>(p.m_kg, s.v_cm_m_per_s[i]), s.v_cm_m_per_s[i]);
  }
  const QEnergy kinetic = fx::ldexp(fx::round<QEnergy>(rot) + fx::round<QEnergy>(lin), -1);
  const QForceN weight = fx::mul<QForceN>(p.m_kg, p.gravity_m_per_s2);
  return kinetic + fx::mul<QEnergy>(weight, s.p_cm_m[2]);
}

}  // namespace haptos::tools::dumbbell
