// The double twin of the dumbbell (sim/twins/dumbbell) against the physics it must obey: energy
// in force-free flight and rolling, momentum about the contact line at touch-down, the rolling
// constraints, steering, lift-off and the hidden wheel dynamics (seed 000 §3.2, §7.1).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "haptos/twins/dumbbell/dumbbell_model.hpp"

namespace haptos::twins::dumbbell {
namespace {

constexpr double kDt_s = 1e-3;  // the servo period at 1 kHz
constexpr int kStepsPer10s = 10'000;
constexpr double kG_mm_per_s2 = 9'810.0;
constexpr double kStartZ_m = 0.5;  // handle height in free flight, above the plane

Params default_params(bool wheels_free = true, int gravity_mm_per_s2 = 0) {
  DumbbellWire w;
  w.wheels_free = wheels_free ? 1 : 0;
  w.gravity_mm_per_s2 = gravity_mm_per_s2;
  w.box_half_mm = tools::dumbbell::kBoxHalfMax_mm;
  return params_from_wire(w);
}

// Axle along the base x axis (the handle's z: R_base_handle maps the handle z to base x).
Pose horizontal_pose(double z_m) {
  Pose T;
  T.R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  T.p_m = Eigen::Vector3d(0.5, 0.0, z_m);
  return T;
}

// On the plane, rolling, with both wheels' spins given (rad/s).
State rolling_state(const Params& p, double u7, double u8) {
  State s;
  init(p, horizontal_pose(p.surface_z_m + p.wheel_radius_m + 1e-3), s);
  s.contact = DumbbellContact::kRolling;
  s.p_cm_m.z() = p.surface_z_m + p.wheel_radius_m;
  s.wheel_spin_rad_per_s = {u7, u8};
  Wrench none;
  step(p, none, 0.0 + kDt_s, s);  // one force-free step makes every speed consistent
  return s;
}

TEST(DumbbellTwin, MassPropertiesOfTheDefaults) {
  const Params p = default_params();
  EXPECT_DOUBLE_EQ(p.m_kg, 10.0);  // seed 000 §7.1
  EXPECT_DOUBLE_EQ(p.e_m, 0.0);
  // I1D = 6 · 0.02² / 2, I1w = 2 · 0.1² / 2, It = 6 (0.02²/4 + 0.3²/12) + 4 (0.1²/4) + 4 · 0.15².
  EXPECT_NEAR(p.I1_shaft, 1.2e-3, 1e-15);
  EXPECT_NEAR(p.I1_wheel[0], 1e-2, 1e-15);
  EXPECT_NEAR(p.It, 6 * (1e-4 + 7.5e-3) + 1e-2 + 9e-2, 1e-15);
  DumbbellWire bad;
  bad.wheel_radius_mm = bad.shaft_radius_mm;
  EXPECT_THROW((void)params_from_wire(bad), std::invalid_argument);
}

// The twin refuses exactly the wire sets the firmware's dumbbell_wire_ok refuses, over a grid of
// masses and sizes that straddles every limit (the M_r⁻¹ bound is met within rounding: a set
// within 1e-6 of it may fall either way, none of the grid's does).
TEST(DumbbellTwin, WireChecksAgreeWithTheFirmware) {
  int refused = 0;
  int accepted = 0;
  for (const int mass_g : {5, 10, 100, 2'000, 20'000, 25'000}) {
    for (const int radius_mm : {10, 20, 30, 100, 300, 400}) {
      for (const int length_mm : {1, 50, 300, 600, 700}) {
        for (const int free_wheels : {0, 1}) {
          DumbbellWire w;
          w.shaft_mass_g = mass_g;
          w.wheel1_mass_g = mass_g;
          w.wheel2_mass_g = 2 * mass_g;
          w.wheel_radius_mm = radius_mm;
          w.shaft_radius_mm = 5;
          w.shaft_length_mm = length_mm;
          w.wheels_free = free_wheels;
          bool twin_ok = true;
          try {
            (void)params_from_wire(w);
          } catch (const std::invalid_argument&) {
            twin_ok = false;
          }
          EXPECT_EQ(twin_ok, tools::dumbbell::dumbbell_wire_ok(w))
              << mass_g << " g, R " << radius_mm << " mm, L " << length_mm << " mm, free "
              << free_wheels;
          (twin_ok ? accepted : refused) += 1;
        }
      }
    }
  }
  EXPECT_GT(accepted, 30);  // the grid exercises both outcomes
  EXPECT_GT(refused, 30);
}

// Force-free flight, 8 DOF, tumbling with spinning wheels: T is conserved by the splitting up to
// round-off (1e4 steps of a few ulps: the bound 1e-11 relative is 100x the expected 1e-13).
TEST(DumbbellTwin, FreeFlightConservesEnergyOver10s) {
  for (const bool free_wheels : {true, false}) {
    const Params p = default_params(free_wheels);
    State s;
    init(p, horizontal_pose(kStartZ_m), s);
    s.omega_D_rad_per_s = Eigen::Vector3d(2.0, 0.1, -0.05);  // β stays inside its guard
    s.wheel_spin_rad_per_s = {15.0, -4.0};
    s.v_cm_m_per_s = Eigen::Vector3d(0.001, -0.002, 0.001);
    if (!free_wheels) {
      s.wheel_spin_rad_per_s = {2.0, 2.0};
    }
    const double E0 = energy_J(p, s);
    const Wrench none;
    double worst = 0.0;
    for (int i = 0; i < kStepsPer10s; ++i) {
      step(p, none, kDt_s, s);
      worst = std::max(worst, std::abs(energy_J(p, s) - E0) / E0);
    }
    std::cout << "twin free flight (wheels free " << free_wheels
              << "): worst relative energy error over 10 s " << worst << "\n";
    EXPECT_EQ(s.contact, DumbbellContact::kFree);
    EXPECT_LT(worst, 1e-11) << "wheels free " << free_wheels;
  }
}

// A constant force: p(t) = ½ F/m t² (semi-implicit Euler adds F/m h t / 2).
TEST(DumbbellTwin, FreeFlightTranslatesUnderAForce) {
  const Params p = default_params();
  State s;
  init(p, horizontal_pose(kStartZ_m), s);
  const Eigen::Vector3d p0 = s.p_cm_m;
  Wrench w;
  w.f_N = Eigen::Vector3d(2.0, -1.0, 0.5);
  constexpr int kSteps = 500;
  for (int i = 0; i < kSteps; ++i) {
    step(p, w, kDt_s, s);
  }
  const double t = kSteps * kDt_s;
  const Eigen::Vector3d expected = p0 + (0.5 * t * t + 0.5 * kDt_s * t) / p.m_kg * w.f_N;
  EXPECT_LT((s.p_cm_m - expected).norm(), 1e-12);
  EXPECT_LT((handle_twist(p, s).v_m_per_s - t / p.m_kg * w.f_N).norm(), 1e-12);
  EXPECT_LT((handle_accel(p, s).a_m_per_s2 - w.f_N / p.m_kg).norm(), 1e-9);
}

// Substeps shrink the semi-implicit Euler lag: with n substeps of h/n the position leads the
// exact ½ F/m t² by F/m (h/n) t / 2.
TEST(DumbbellTwin, SubstepsShrinkTheIntegratorLag) {
  for (const int n : {1, 4, 16}) {
    DumbbellWire w;
    w.substeps = n;
    const Params p = params_from_wire(w);
    State s;
    init(p, horizontal_pose(kStartZ_m), s);
    const Eigen::Vector3d p0 = s.p_cm_m;
    Wrench push;
    push.f_N = Eigen::Vector3d(0.0, 3.0, 0.0);
    constexpr int kSteps = 400;
    for (int i = 0; i < kSteps; ++i) {
      step(p, push, kDt_s, s);
    }
    const double t = kSteps * kDt_s;
    const double a = push.f_N.y() / p.m_kg;
    EXPECT_NEAR(s.p_cm_m.y() - p0.y() - 0.5 * a * t * t, 0.5 * a * (kDt_s / n) * t, 1e-12)
        << n << " substeps";
  }
}

// Force-free rolling while turning (u7 != u8), with gravity holding both wheels down: the reduced
// equations keep (u1, u7, u8) constant, so T is exact up to round-off (bound 1e-12 relative).
TEST(DumbbellTwin, RollingConservesEnergyOver10s) {
  const Params p = default_params(true, static_cast<int>(kG_mm_per_s2));
  State s = rolling_state(p, -3.0, -7.0);  // a 0.375 m circle, inside the box
  const double E0 = energy_J(p, s);
  const Wrench none;
  double worst = 0.0;
  for (int i = 0; i < kStepsPer10s; ++i) {
    step(p, none, kDt_s, s);
    ASSERT_EQ(s.contact, DumbbellContact::kRolling) << "step " << i;
    worst = std::max(worst, std::abs(energy_J(p, s) - E0) / E0);
  }
  std::cout << "twin rolling: worst relative energy error over 10 s " << worst << "\n";
  EXPECT_LT(worst, 1e-12);
}

// The acceleration the controller feeds forward, in a steady force-free turn: centripetal, |a| =
// V Ω towards the centre (the step's finite difference is that to O(Ω h) = 1e-3 relative).
TEST(DumbbellTwin, RollingAccelerationIsCentripetal) {
  const Params p = default_params(true, static_cast<int>(kG_mm_per_s2));
  State s = rolling_state(p, -3.0, -7.0);
  step(p, Wrench{}, kDt_s, s);
  const Twist t = handle_twist(p, s);
  const Accel a = handle_accel(p, s);
  const double omega = t.w_rad_per_s.z();
  const double v = t.v_m_per_s.norm();
  EXPECT_NEAR(a.a_m_per_s2.norm(), v * std::abs(omega), 2e-3 * v * std::abs(omega));
  EXPECT_LT(std::abs(a.a_m_per_s2.dot(t.v_m_per_s)), 2e-3 * v * v * std::abs(omega));
  EXPECT_LT(a.alpha_rad_per_s2.norm(), 1e-9);
}

// Pushed along the rolling direction f: both spins equal the measured speed over R (the bound
// 1 % is the issue's; the reduced model makes them equal to round-off) and the axle's own
// direction (x) does not drift (bound 0.5 mm).
TEST(DumbbellTwin, RollingWithoutSlipAlongY) {
  const Params p = default_params(true, static_cast<int>(kG_mm_per_s2));
  State s = rolling_state(p, 0.0, 0.0);
  const Eigen::Vector3d p0 = handle_pose(p, s).p_m;
  Wrench w;
  w.f_N = Eigen::Vector3d(0.0, 5.0, -20.0);  // along +y, pressing down
  constexpr int kSteps = 2'000;
  Eigen::Vector3d p_prev = p0;
  for (int i = 0; i < kSteps; ++i) {
    p_prev = handle_pose(p, s).p_m;
    step(p, w, kDt_s, s);
    ASSERT_EQ(s.contact, DumbbellContact::kRolling);
  }
  const Eigen::Vector3d p1 = handle_pose(p, s).p_m;
  const double v_measured = (p1.y() - p_prev.y()) / kDt_s;
  EXPECT_GT(v_measured, 0.5);
  for (const double spin : s.wheel_spin_rad_per_s) {
    EXPECT_NEAR(std::abs(spin) * p.wheel_radius_m, v_measured, 0.01 * v_measured);
  }
  EXPECT_LT(std::abs(p1.x() - p0.x()), 5e-4);
  EXPECT_NEAR(p1.z(), p.surface_z_m + p.wheel_radius_m, 1e-12);
  EXPECT_NEAR(s.normal_force_N[0] + s.normal_force_N[1], 20.0 + 98.1, 1e-9);
}

// A vertical torque while rolling turns the axle; the velocity stays across it (no slip along a).
TEST(DumbbellTwin, VerticalTorqueSteers) {
  const Params p = default_params(true, static_cast<int>(kG_mm_per_s2));
  State s = rolling_state(p, -5.0, -5.0);
  const double alpha0 = s.euler_rad.x();
  Wrench w;
  w.m_Nm = Eigen::Vector3d(0.0, 0.0, 0.3);
  for (int i = 0; i < 1'000; ++i) {
    step(p, w, kDt_s, s);
    ASSERT_EQ(s.contact, DumbbellContact::kRolling);
    const Eigen::Vector3d a = axle_rotation(s).col(0);
    ASSERT_LT(std::abs(handle_twist(p, s).v_m_per_s.dot(a)), 1e-12);
  }
  EXPECT_GT(s.euler_rad.x() - alpha0, 0.1);  // turned left (positive yaw) by more than 0.1 rad
  EXPECT_GT(s.wheel_spin_rad_per_s[1], s.wheel_spin_rad_per_s[0]);
}

// Pulled up harder than gravity and the hand's push: the plane releases both wheels, which keep
// their spins (the hidden dynamics).
TEST(DumbbellTwin, LiftsOffWhenPulledAndKeepsTheSpin) {
  const Params p = default_params(true, static_cast<int>(kG_mm_per_s2));
  State s = rolling_state(p, -8.0, -8.0);
  Wrench w;
  w.f_N = Eigen::Vector3d(0.0, 0.0, 120.0);
  step(p, w, kDt_s, s);
  EXPECT_EQ(s.contact, DumbbellContact::kFree);
  for (int i = 0; i < 100; ++i) {
    step(p, w, kDt_s, s);
  }
  EXPECT_EQ(s.contact, DumbbellContact::kFree);
  EXPECT_GT(wheel_gap_m(p, s, 0), 1e-3);
  EXPECT_NEAR(s.wheel_spin_rad_per_s[0], -8.0, 1e-12);
  EXPECT_NEAR(s.wheel_spin_rad_per_s[1], -8.0, 1e-12);
}

// Touch-down of a horizontal dumbbell falling with spinning wheels: the angular momentum about
// the contact line is conserved through the impact (exact here: no horizontal CM speed, so the
// position projection moves no moment arm), and the stored spin drives it: V = -R ω with
// ω = 2 I1w ω0 / (2 I1w + m R²) (seed 000 Fig. 7.21).
TEST(DumbbellTwin, TouchDownConservesMomentumAboutTheContactLine) {
  const Params p = default_params();
  State s;
  init(p, horizontal_pose(p.surface_z_m + p.wheel_radius_m + 5e-4), s);
  constexpr double kSpin0 = 30.0;
  s.wheel_spin_rad_per_s = {kSpin0, kSpin0};
  s.v_cm_m_per_s = Eigen::Vector3d(0.0, 0.0, -1.0);
  const Wrench none;
  const Eigen::Vector3d axis = axle_rotation(s).col(0);
  const Eigen::Vector3d point(0.0, s.p_cm_m.y(), p.surface_z_m);
  const double H0 = angular_momentum_about_line(p, s, point, axis);
  step(p, none, kDt_s, s);
  ASSERT_EQ(s.contact, DumbbellContact::kRolling);
  const double H1 = angular_momentum_about_line(p, s, point, axis);
  std::cout << "twin touch-down: H_line " << H0 << " -> " << H1 << " kg·m²/s\n";
  EXPECT_NEAR(H1, H0, 1e-12 * std::abs(H0));
  const double omega = 2 * p.I1_wheel[0] * kSpin0 /
                       (2 * p.I1_wheel[0] + p.m_kg * p.wheel_radius_m * p.wheel_radius_m);
  EXPECT_NEAR(s.wheel_spin_rad_per_s[0], omega, 1e-12);
  EXPECT_NEAR(handle_twist(p, s).v_m_per_s.y(), -p.wheel_radius_m * omega, 1e-12);
  EXPECT_NEAR(s.v_cm_m_per_s.z(), 0.0, 1e-15);
}

// Touch-down while also moving sideways and yawing, unequal wheels: the momentum about the contact
// line changes only by the position projection's moment arm, δz m |v_f| (δz <= |v_z| h).
TEST(DumbbellTwin, TouchDownMomentumWithHorizontalSpeed) {
  DumbbellWire w;
  w.wheel1_mass_g = 3'000;
  w.wheel2_mass_g = 1'000;
  const Params p = params_from_wire(w);
  State s;
  init(p, horizontal_pose(p.surface_z_m + p.wheel_radius_m + 2e-4), s);
  s.wheel_spin_rad_per_s = {-10.0, 25.0};
  s.v_cm_m_per_s = Eigen::Vector3d(0.0, 0.3, -0.5);
  s.omega_D_rad_per_s = Eigen::Vector3d(1.0, 0.0, 0.4);
  const Eigen::Vector3d axis = axle_rotation(s).col(0);
  const Eigen::Vector3d point(0.0, s.p_cm_m.y(), p.surface_z_m);
  const double H0 = angular_momentum_about_line(p, s, point, axis);
  step(p, Wrench{}, kDt_s, s);
  ASSERT_EQ(s.contact, DumbbellContact::kRolling);
  // The line moved with the dumbbell during the step: take it through the new contact points.
  const Eigen::Vector3d c1 = wheel_contact_point(p, s, 0);
  const Eigen::Vector3d c2 = wheel_contact_point(p, s, 1);
  const double H1 = angular_momentum_about_line(p, s, c1, (c1 - c2).normalized());
  const double H0_moved =
      H0 + (point - c1).cross(p.m_kg * Eigen::Vector3d(0.0, 0.3, -0.5)).dot(axis);
  const double bound = 0.5 * kDt_s * p.m_kg * 0.3 + 1e-3 * std::abs(H0);
  std::cout << "twin touch-down with horizontal speed: H_line " << H0_moved << " -> " << H1
            << " (bound " << bound << ")\n";
  EXPECT_NEAR(H1, H0_moved, bound);
  EXPECT_NEAR(s.omega_D_rad_per_s.x(), 1.0, 1e-12);  // the shaft's axial momentum is kept
}

// The workspace box and the β guard hold in free flight.
TEST(DumbbellTwin, BoxAndBetaGuard) {
  DumbbellWire w;
  w.box_half_mm = 50;
  const Params p = params_from_wire(w);
  State s;
  init(p, horizontal_pose(kStartZ_m), s);
  Wrench push;
  push.f_N = Eigen::Vector3d(50.0, 0.0, 0.0);
  push.m_Nm = Eigen::Vector3d(0.0, -3.0, 0.0);  // pitches the axle towards vertical
  for (int i = 0; i < 3'000; ++i) {
    step(p, push, kDt_s, s);
    ASSERT_LE(std::abs(s.euler_rad.y()), p.beta_max_rad + 1e-12);
    ASSERT_LE(std::abs(s.p_cm_m.x() - s.box_centre_m.x()), p.box_half_m + 1e-12);
  }
  EXPECT_NEAR(std::abs(s.euler_rad.y()), p.beta_max_rad, 1e-12);
  EXPECT_NEAR(s.p_cm_m.x() - s.box_centre_m.x(), p.box_half_m, 1e-12);
}

}  // namespace
}  // namespace haptos::twins::dumbbell
