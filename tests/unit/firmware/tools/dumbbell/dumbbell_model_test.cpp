// The fixed-point dumbbell model (firmware/tools/dumbbell) against the physics it must obey, on
// its own (the comparison with the double twin: tests/unit/sim/twins/dumbbell): energy in
// force-free flight and rolling, the rolling constraints, steering, lift-off, the touch-down
// impact and the parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "haptos/fx/status.hpp"
#include "haptos/tools/dumbbell/dumbbell_model.hpp"

namespace haptos::tools::dumbbell {
namespace {

using robot::QPos;

constexpr int kStepsPer10s = 10'000;
constexpr std::int32_t kGravity_mm_per_s2 = 9'810;
const QSeconds kDt = QSeconds::from_double(1e-3);  // 1 kHz

DumbbellParams make_params(bool wheels_free = true, std::int32_t gravity = 0) {
  DumbbellWire w;
  w.wheels_free = wheels_free ? 1 : 0;
  w.gravity_mm_per_s2 = gravity;
  w.box_half_mm = kBoxHalfMax_mm;
  EXPECT_TRUE(dumbbell_wire_ok(w));
  return dumbbell_params(w);
}

// The axle along base x: the handle's z axis (the default axle_axis) mapped onto base x.
robot::Pose horizontal_pose(double z_m) {
  robot::Pose T;
  T.R = fx::Rot3{};
  T.R(0, 2) = fx::Q30::one();
  T.R(1, 0) = fx::Q30::one();
  T.R(2, 1) = fx::Q30::one();
  T.p_m[0] = QPos::from_double(0.5);
  T.p_m[2] = QPos::from_double(z_m);
  return T;
}

DumbbellState rolling_state(const DumbbellParams& p, double u7, double u8) {
  DumbbellState s;
  const double z = (p.surface_z_m + p.wheel_radius_m).to_double();
  dumbbell_init(p, horizontal_pose(z + 1e-3), s);
  s.contact = DumbbellContact::kRolling;
  s.p_cm_m[2] = p.surface_z_m + p.wheel_radius_m;
  s.wheel_spin_rad_per_s = {QAngVel::from_double(u7), QAngVel::from_double(u8)};
  dumbbell_step(p, DumbbellWrench{}, kDt, s);
  return s;
}

DumbbellWrench wrench(double fx_N, double fy_N, double fz_N, double mx = 0, double my = 0,
                      double mz = 0) {
  DumbbellWrench w;
  w.f_N = {{QForceN::from_double(fx_N), QForceN::from_double(fy_N), QForceN::from_double(fz_N)}};
  w.m_Nm = {{QMomentNm::from_double(mx), QMomentNm::from_double(my), QMomentNm::from_double(mz)}};
  return w;
}

TEST(DumbbellModel, WireChecks) {
  DumbbellWire w;
  EXPECT_TRUE(dumbbell_wire_ok(w));
  const DumbbellParams p = dumbbell_params(w);
  EXPECT_NEAR(p.m_kg.to_double(), 10.0, 1e-7);
  EXPECT_NEAR(p.It.to_double(), 0.1456, 4e-9);  // 6 (1e-4 + 7.5e-3) + 1e-2 + 9e-2
  EXPECT_NEAR(p.I1_wheel[0].to_double(), 0.01, 4e-9);
  DumbbellWire bad = w;
  bad.wheel_radius_mm = bad.shaft_radius_mm;  // the wheel must be larger than the shaft
  EXPECT_FALSE(dumbbell_wire_ok(bad));
  bad = w;
  bad.substeps = 0;
  EXPECT_FALSE(dumbbell_wire_ok(bad));
  bad = w;
  bad.wheel_radius_mm = 300;  // R > 2 L with L = 100
  bad.shaft_length_mm = 100;
  EXPECT_FALSE(dumbbell_wire_ok(bad));
  bad = w;  // 3 g on 30 mm wheels: M_r ≈ 1.2e-6 kg·m², its inverse beyond ±4096
  bad.shaft_mass_g = kMassMin_g;
  bad.wheel1_mass_g = kMassMin_g;
  bad.wheel2_mass_g = kMassMin_g;
  bad.wheel_radius_mm = 30;
  bad.shaft_radius_mm = 10;
  EXPECT_FALSE(dumbbell_wire_ok(bad));
  bad.wheels_free = 0;
  EXPECT_FALSE(dumbbell_wire_ok(bad));
}

// The lightest dumbbell of the default geometry the locked-wheel format admits (the stability
// sweep's floor, its 0.6 / 0.2 / 0.2 split): M_r = m0 r²/2 + 2 mw R²/2 + m R² (r 20 mm, R 100 mm)
// must stay at or above 2^-12 kg·m² (QInvInertia Q18 kept below 2^30 raw: 4096 1/(kg·m²)).
// 13 + 4 + 4 g: 2.6e-6 + 4e-5 + 2.1e-4 = 2.526e-4 kg·m², inverse 3958.8, admitted; 12 + 4 + 4 g:
// 2.424e-4, inverse 4125, refused, so 21 g is the floor. Tolerance: M_r is exact in g·mm² (Q28
// rounding 3.7e-9 kg·m², 1.5e-5 relative: 0.06) plus the division's half LSB of Q18 (1.9e-6): 0.07.
TEST(DumbbellModel, LightestLockedDumbbellFitsTheInverseFormat) {
  constexpr std::int32_t kShaft_g = 13;
  constexpr std::int32_t kWheel_g = 4;
  DumbbellWire w;
  w.shaft_mass_g = kShaft_g;
  w.wheel1_mass_g = kWheel_g;
  w.wheel2_mass_g = kWheel_g;
  w.wheels_free = 0;
  ASSERT_TRUE(dumbbell_wire_ok(w));
  const DumbbellParams p = dumbbell_params(w);
  constexpr double kShaftR_m = 0.02;
  constexpr double kWheelR_m = 0.1;
  constexpr double kGramsPerKg = 1000.0;
  const double m0 = kShaft_g / kGramsPerKg;
  const double mw = kWheel_g / kGramsPerKg;
  const double Mr_kg_m2 = m0 * kShaftR_m * kShaftR_m / 2.0 + 2.0 * mw * kWheelR_m * kWheelR_m / 2.0 +
                          (m0 + 2.0 * mw) * kWheelR_m * kWheelR_m;
  EXPECT_NEAR(p.Mr_inv(0, 0).to_double(), 1.0 / Mr_kg_m2, 0.07);
  EXPECT_GT(p.Mr_inv(0, 0).to_double(), 1024.0) << "refused by the Q20 format before session 5";
  DumbbellWire lighter = w;
  lighter.shaft_mass_g = kShaft_g - 1;  // 20 g: the inverse, 4125, leaves the kept range
  EXPECT_FALSE(dumbbell_wire_ok(lighter));
}

// Force-free flight over 10 s: T is invariant under the splitting; in fixed point it moves only by
// the rounding of the speeds (6e-8 rad/s, 1.5e-8 m/s per step, a random walk over 1e4 steps:
// ~1e-7 relative) and of the rotation by Λ h (|c² + s²| - 1 <= 2^-29 per step: <= 2e-5 if it
// all added up). Bound 2e-5 relative.
TEST(DumbbellModel, FreeFlightConservesEnergyOver10s) {
  for (const bool free_wheels : {true, false}) {
    fx::clear_sticky();
    const DumbbellParams p = make_params(free_wheels);
    DumbbellState s;
    dumbbell_init(p, horizontal_pose(0.5), s);
    s.omega_D_rad_per_s = {
        {QAngVel::from_double(2.0), QAngVel::from_double(0.1), QAngVel::from_double(-0.05)}};
    s.v_cm_m_per_s = {
        {QLinVel::from_double(0.001), QLinVel::from_double(-0.002), QLinVel::from_double(0.001)}};
    s.wheel_spin_rad_per_s =
        free_wheels ? std::array<QAngVel, 2>{QAngVel::from_double(15.0), QAngVel::from_double(-4.0)}
                    : std::array<QAngVel, 2>{QAngVel::from_double(2.0), QAngVel::from_double(2.0)};
    const double E0 = dumbbell_energy_J(p, s).to_double();
    double worst = 0.0;
    for (int i = 0; i < kStepsPer10s; ++i) {
      dumbbell_step(p, DumbbellWrench{}, kDt, s);
      worst = std::max(worst, std::abs(dumbbell_energy_J(p, s).to_double() - E0) / E0);
    }
    std::cout << "fixed free flight (wheels free " << free_wheels
              << "): worst relative energy error over 10 s " << worst << "\n";
    EXPECT_EQ(s.contact, DumbbellContact::kFree);
    EXPECT_LT(worst, 2e-5) << "wheels free " << free_wheels;
    EXPECT_FALSE(fx::any(fx::sticky()));
  }
}

// Force-free rolling while turning, gravity holding it down: the rolling speeds do not change at
// all (their increments are exactly zero), so T is exact; the bound 1e-6 relative covers the
// energy's own rounding (Q24 J of a 1.2 J total).
TEST(DumbbellModel, RollingConservesEnergyOver10s) {
  const DumbbellParams p = make_params(true, kGravity_mm_per_s2);
  DumbbellState s = rolling_state(p, -3.0, -7.0);
  const double E0 = dumbbell_energy_J(p, s).to_double();
  double worst = 0.0;
  for (int i = 0; i < kStepsPer10s; ++i) {
    dumbbell_step(p, DumbbellWrench{}, kDt, s);
    ASSERT_EQ(s.contact, DumbbellContact::kRolling) << "step " << i;
    worst = std::max(worst, std::abs(dumbbell_energy_J(p, s).to_double() - E0) / E0);
  }
  std::cout << "fixed rolling: worst relative energy error over 10 s " << worst << "\n";
  EXPECT_LT(worst, 1e-6);
}

// Pushed along +y while rolling with the axle along x: both spins equal v/R within 1 %, the
// handle's x moves less than 0.5 mm, its height stays on the plane.
TEST(DumbbellModel, RollingWithoutSlip) {
  const DumbbellParams p = make_params(true, kGravity_mm_per_s2);
  DumbbellState s = rolling_state(p, 0.0, 0.0);
  const robot::Pose T0 = dumbbell_handle_pose(p, s);
  const DumbbellWrench push = wrench(0.0, 5.0, -20.0);
  double y_prev = 0.0;
  for (int i = 0; i < 2'000; ++i) {
    y_prev = dumbbell_handle_pose(p, s).p_m[1].to_double();
    dumbbell_step(p, push, kDt, s);
    ASSERT_EQ(s.contact, DumbbellContact::kRolling);
  }
  const robot::Pose T1 = dumbbell_handle_pose(p, s);
  const double v = (T1.p_m[1].to_double() - y_prev) / 1e-3;
  EXPECT_GT(v, 0.5);
  for (const QAngVel spin : s.wheel_spin_rad_per_s) {
    EXPECT_NEAR(std::abs(spin.to_double()) * p.wheel_radius_m.to_double(), v, 0.01 * v);
  }
  EXPECT_LT(std::abs(T1.p_m[0].to_double() - T0.p_m[0].to_double()), 5e-4);
  EXPECT_EQ(T1.p_m[2], p.surface_z_m + p.wheel_radius_m);
  // The plane carries the weight and the push: 98.1 + 20 N, to the forces' Q16 rounding.
  EXPECT_NEAR((s.normal_force_N[0] + s.normal_force_N[1]).to_double(), 118.1, 1e-3);
}

TEST(DumbbellModel, VerticalTorqueSteers) {
  const DumbbellParams p = make_params(true, kGravity_mm_per_s2);
  DumbbellState s = rolling_state(p, -5.0, -5.0);
  const double alpha0 = s.euler_rad[0].to_double();
  for (int i = 0; i < 1'000; ++i) {
    dumbbell_step(p, wrench(0, 0, 0, 0, 0, 0.3), kDt, s);
    ASSERT_EQ(s.contact, DumbbellContact::kRolling);
  }
  EXPECT_GT(s.euler_rad[0].to_double() - alpha0, 0.1);
  EXPECT_GT(s.wheel_spin_rad_per_s[1], s.wheel_spin_rad_per_s[0]);
}

TEST(DumbbellModel, LiftsOffWhenPulledAndKeepsTheSpin) {
  const DumbbellParams p = make_params(true, kGravity_mm_per_s2);
  DumbbellState s = rolling_state(p, -8.0, -8.0);
  const auto spin = s.wheel_spin_rad_per_s;
  for (int i = 0; i < 100; ++i) {
    dumbbell_step(p, wrench(0, 0, 120.0), kDt, s);
    ASSERT_EQ(s.contact, DumbbellContact::kFree);
  }
  EXPECT_GT(dumbbell_wheel_gap_m(p, s, 0).to_double(), 1e-3);
  EXPECT_EQ(s.wheel_spin_rad_per_s, spin);
}

// Touch-down, falling with spinning wheels: V = -R ω, ω = 2 I1w ω0 / (2 I1w + m R²) = ω0 / 6
// with the defaults; bound 1e-5 rad/s (the momenta's Q26 and M_r⁻¹'s Q20 roundings: ~1e-7).
TEST(DumbbellModel, TouchDownDrivesWithTheStoredSpin) {
  const DumbbellParams p = make_params();
  DumbbellState s;
  const double z = (p.surface_z_m + p.wheel_radius_m).to_double();
  dumbbell_init(p, horizontal_pose(z + 5e-4), s);
  s.wheel_spin_rad_per_s = {QAngVel::from_double(30.0), QAngVel::from_double(30.0)};
  s.v_cm_m_per_s[2] = QLinVel::from_double(-1.0);
  dumbbell_step(p, DumbbellWrench{}, kDt, s);
  ASSERT_EQ(s.contact, DumbbellContact::kRolling);
  const double I1w = p.I1_wheel[0].to_double();
  const double R = p.wheel_radius_m.to_double();
  const double omega = 2 * I1w * 30.0 / (2 * I1w + p.m_kg.to_double() * R * R);
  EXPECT_NEAR(s.wheel_spin_rad_per_s[0].to_double(), omega, 1e-5);
  EXPECT_NEAR(dumbbell_handle_twist(p, s).v_m_per_s[1].to_double(), -R * omega, 1e-6);
  EXPECT_EQ(s.v_cm_m_per_s[2].raw, 0);
}

// One wheel lands first (the axle tilted): a frictionless contact that never pulls; the other
// wheel then comes down and the dumbbell rolls.
TEST(DumbbellModel, OneWheelThenBoth) {
  const DumbbellParams p = make_params(true, kGravity_mm_per_s2);
  DumbbellState s;
  const double z = (p.surface_z_m + p.wheel_radius_m).to_double();
  dumbbell_init(p, horizontal_pose(z + 0.01), s);
  s.euler_rad[1] = QAngle::from_double(0.05);  // wheel 1 (at +x) lower
  bool one_wheel = false;
  for (int i = 0; i < 2'000 && s.contact != DumbbellContact::kRolling; ++i) {
    dumbbell_step(p, DumbbellWrench{}, kDt, s);
    one_wheel = one_wheel || s.contact == DumbbellContact::kWheel1;
    ASSERT_GE(dumbbell_wheel_gap_m(p, s, 0).to_double(), -1e-9);
    ASSERT_GE(s.normal_force_N[0].raw, 0);
  }
  EXPECT_TRUE(one_wheel);
  EXPECT_EQ(s.contact, DumbbellContact::kRolling);
  EXPECT_EQ(s.euler_rad[1].raw, 0);
}

}  // namespace
}  // namespace haptos::tools::dumbbell
