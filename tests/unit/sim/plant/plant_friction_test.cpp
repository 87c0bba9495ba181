// Friction (Karnopp stick band with the coupled holding torques solved) and the brakes.
#include <gtest/gtest.h>

#include <cmath>

#include "haptos/model/inverse_dynamics.hpp"
#include "plant_test_support.hpp"

namespace haptos::plant {
namespace {

using test::kServoPeriod_s;
using test::puma;
using test::puma_options;
using test::q_test;
using test::zero_input;

constexpr std::uint32_t kBrakes123 = 0b111U;

// Gravity off, friction on: 90 % of joint 1's Coulomb torque (|G| Tc+ = 62.6111 × 0.395 =
// 24.73 N·m) does not move it at all — exactly zero velocity, every step, no chatter; the friction
// reported balances the torque exactly.
TEST(PlantFriction, StictionHoldsSubThresholdTorque) {
  const PlantModel m = make_plant_model(puma(), puma_options(false, true, true));
  ASSERT_NEAR(m.static_pos_Nm(0), 62.6111 * 0.395, 1e-9);
  PlantState s = make_plant_state(m, q_test());
  PlantInput in = zero_input();
  in.tau_motor_Nm(0) = 0.9 * m.static_pos_Nm(0);
  in.tau_motor_Nm(3) = -0.9 * m.static_neg_Nm(3);
  for (int i = 0; i < 2000; ++i) {
    plant_step(m, s, in, kServoPeriod_s);
    ASSERT_EQ(s.qd_rad_per_s, JointVector::Zero(6)) << "step " << i;
    ASSERT_EQ(s.stuck, 0b111111U);
  }
  EXPECT_EQ(s.q_rad, q_test());
  EXPECT_NEAR(s.tau_friction_Nm(0), -in.tau_motor_Nm(0), 1e-9);
  EXPECT_NEAR(s.tau_friction_Nm(3), -in.tau_motor_Nm(3), 1e-9);
}

// 110 % of the breakaway torque moves the joint in the push's direction, with the acceleration the
// net torque (push − Coulomb, minus viscous) gives; the other joints stay stuck.
TEST(PlantFriction, BreaksAwayAboveThreshold) {
  const PlantModel m = make_plant_model(puma(), puma_options(false, true, true));
  PlantState s = make_plant_state(m, q_test());
  PlantInput in = zero_input();
  in.tau_motor_Nm(0) = 1.1 * m.static_pos_Nm(0);
  for (int i = 0; i < 200; ++i) {
    plant_step(m, s, in, kServoPeriod_s);
  }
  EXPECT_GT(s.qd_rad_per_s(0), 0.01);
  EXPECT_EQ(s.stuck & 1U, 0U);
  // Moving: kinetic Coulomb plus viscous opposes the motion. The torque is that of the last
  // substep, evaluated at the velocity one substep h earlier: tolerance viscous × |q̈| h.
  const double h_s = kServoPeriod_s / m.options.substeps;
  EXPECT_NEAR(s.tau_friction_Nm(0),
              -m.kinetic_pos_Nm(0) - m.viscous_Nm_s_per_rad(0) * s.qd_rad_per_s(0),
              m.viscous_Nm_s_per_rad(0) * std::abs(s.qdd_rad_per_s2(0)) * h_s + 1e-9);
}

// A moving joint with no drive slows down under friction and then stays stuck (q̇ exactly 0, no
// sign flipping afterwards) — the stick band catches it.
TEST(PlantFriction, CoastingJointComesToRestAndStays) {
  const PlantModel m = make_plant_model(puma(), puma_options(false, true, true));
  JointVector qd0 = JointVector::Zero(6);
  qd0(0) = 0.5;
  PlantState s = make_plant_state(m, q_test(), qd0);
  int stopped_at = -1;
  for (int i = 0; i < 3000; ++i) {
    plant_step(m, s, zero_input(), kServoPeriod_s);
    if (stopped_at < 0 && s.qd_rad_per_s(0) == 0.0) {
      stopped_at = i;
    }
    if (stopped_at >= 0) {
      ASSERT_EQ(s.qd_rad_per_s(0), 0.0) << "restarted at step " << i;
    }
  }
  EXPECT_GE(stopped_at, 0);
  EXPECT_NE(s.stuck & 1U, 0U);
}

// Brakes 1–3 engaged, gravity on, amplifiers off: joints 1–3 do not move at all for 1 s; the brake
// torque reported carries the gravity load. Released, the shoulder falls.
TEST(PlantFriction, BrakesHoldAgainstGravity) {
  const PlantModel m = make_plant_model(puma(), puma_options(true, true, true));
  EXPECT_EQ(m.brake_mask, kBrakes123);
  PlantState held = make_plant_state(m, q_test());
  PlantState free = make_plant_state(m, q_test());
  PlantInput brake_on = zero_input();
  brake_on.brake_engaged = kBrakes123;
  for (int i = 0; i < 1000; ++i) {
    plant_step(m, held, brake_on, kServoPeriod_s);
    plant_step(m, free, zero_input(), kServoPeriod_s);
  }
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(held.q_rad(j), q_test()(j)) << "joint " << j + 1;
    EXPECT_NE((held.stuck >> j) & 1U, 0U);
  }
  model::RobotDataD d = model::make_data(puma());
  const JointVector& g = model::gravity_torque(puma(), d, q_test());
  // Joint 2 carries the largest gravity load; friction + brake hold it all.
  ASSERT_GT(std::abs(g(1)), m.static_pos_Nm(1));
  EXPECT_NEAR(held.tau_friction_Nm(1) + held.tau_brake_Nm(1), g(1), 0.02 * std::abs(g(1)));
  EXPECT_GT(std::abs(free.q_rad(1) - q_test()(1)), 0.1);
}

// A brake holds only up to its stated torque: with a 5 N·m brake on joint 2 the gravity load
// (far above brake + Coulomb) makes it slip, and the brake torque then opposes the motion at its
// holding value.
TEST(PlantFriction, WeakBrakeSlipsAtItsLimit) {
  PlantOptions o = puma_options(true, true, true);
  constexpr double kWeakBrake_Nm = 5.0;
  o.brake_holding_Nm[1] = kWeakBrake_Nm;
  const PlantModel m = make_plant_model(puma(), o);
  PlantState s = make_plant_state(m, q_test());
  PlantInput in = zero_input();
  in.brake_engaged = kBrakes123;
  for (int i = 0; i < 300; ++i) {
    plant_step(m, s, in, kServoPeriod_s);
  }
  EXPECT_GT(std::abs(s.qd_rad_per_s(1)), 0.01);
  EXPECT_NEAR(std::abs(s.tau_brake_Nm(1)), kWeakBrake_Nm, 1e-9);
  EXPECT_LT(s.tau_brake_Nm(1) * s.qd_rad_per_s(1), 0.0);
}

// Brakes only exist where the robot has them: the wrist (no brake on the PUMA) ignores the mask.
TEST(PlantFriction, BrakeMaskIgnoredOnJointsWithoutBrakes) {
  const PlantModel m = make_plant_model(puma(), puma_options(false, false, true));
  JointVector qd0 = JointVector::Zero(6);
  qd0(4) = 0.2;
  PlantState s = make_plant_state(m, q_test(), qd0);
  PlantInput in = zero_input();
  in.brake_engaged = 0b111111U;
  plant_step(m, s, in, kServoPeriod_s);
  EXPECT_GT(s.qd_rad_per_s(4), 0.1);
  EXPECT_EQ(s.tau_brake_Nm(4), 0.0);
}

}  // namespace
}  // namespace haptos::plant
