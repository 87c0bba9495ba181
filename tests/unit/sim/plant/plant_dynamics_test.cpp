// The plant's rigid-body dynamics against sim/model and against conservation laws.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "haptos/model/crba.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/model/ldlt.hpp"
#include "plant_test_support.hpp"

namespace haptos::plant {
namespace {

using test::kServoPeriod_s;
using test::puma;
using test::puma_options;
using test::q_test;
using test::zero_input;

// Zero torque, no friction, no gravity, no stops: the total energy ½ q̇ᵀ M q̇ is a constant of the
// motion. Semi-implicit Euler keeps it within O(h) without secular drift; measured at 10 kHz over
// 10 s: relative deviation 5e-6; the bound 1e-4 leaves room for another pose or compiler.
TEST(PlantDynamics, EnergyConservedWithoutTorqueFrictionOrGravity) {
  const PlantModel m = make_plant_model(puma(), puma_options(false, false, false));
  JointVector qd0(6);
  qd0 << 0.3, -0.2, 0.4, 0.5, -0.5, 0.8;
  PlantState s = make_plant_state(m, q_test(), qd0);
  const double E0_J = kinetic_energy_J(m, s);
  ASSERT_GT(E0_J, 0.1);
  constexpr double kDuration_s = 10.0;
  constexpr double kMaxRelativeEnergyError = 1e-4;
  double worst = 0.0;
  const PlantInput in = zero_input();
  const int steps = static_cast<int>(std::lround(kDuration_s / kServoPeriod_s));
  for (int i = 0; i < steps; ++i) {
    plant_step(m, s, in, kServoPeriod_s);
    worst = std::max(worst, std::abs(kinetic_energy_J(m, s) - E0_J) / E0_J);
  }
  RecordProperty("worst_relative_energy_error", std::to_string(worst));
  EXPECT_LT(worst, kMaxRelativeEnergyError);
  EXPECT_NEAR(s.t_s, kDuration_s, 1e-9);
}

// With gravity, no friction, no torque: kinetic + potential energy is conserved. Measured: the
// total deviates by at most 1.2e-4 of the peak kinetic energy over 2 s of free fall; bound 1e-3.
TEST(PlantDynamics, TotalEnergyConservedInFreeFall) {
  const PlantModel m = make_plant_model(puma(), puma_options(true, false, false));
  PlantState s = make_plant_state(m, q_test());
  const double E0_J = kinetic_energy_J(m, s) + potential_energy_J(m, s);
  double worst_J = 0.0;
  double max_T_J = 0.0;
  for (int i = 0; i < 2000; ++i) {
    plant_step(m, s, zero_input(), kServoPeriod_s);
    const double T_J = kinetic_energy_J(m, s);
    max_T_J = std::max(max_T_J, T_J);
    worst_J = std::max(worst_J, std::abs(T_J + potential_energy_J(m, s) - E0_J));
  }
  ASSERT_GT(max_T_J, 10.0);  // it really fell
  RecordProperty("worst_energy_error_over_max_kinetic", std::to_string(worst_J / max_T_J));
  EXPECT_LT(worst_J / max_T_J, 1e-3);
}

// At t = 0 from rest: q̈ = M⁻¹(−g(q)) of sim/model (crba + ldlt + gravity_torque). One substep of
// h = 1e-7 s; the only difference is rounding (1e-9 relative).
TEST(PlantDynamics, GravityDropAccelerationMatchesModel) {
  PlantOptions o = puma_options(true, false, true);
  o.substeps = 1;
  const PlantModel m = make_plant_model(puma(), o);
  PlantState s = make_plant_state(m, q_test());

  model::RobotDataD d = model::make_data(puma());
  model::crba(puma(), d, q_test());
  ASSERT_TRUE(model::ldlt_factor(puma(), d));
  const JointVector minus_g = -model::gravity_torque(puma(), d, q_test());
  JointVector qdd_ref(6);
  model::ldlt_solve(puma(), d, minus_g, qdd_ref);

  constexpr double kTinyStep_s = 1.0e-7;
  ASSERT_EQ(plant_step(m, s, zero_input(), kTinyStep_s), 1);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(s.qdd_rad_per_s2(j), qdd_ref(j), 1e-9 * qdd_ref.norm()) << "joint " << j + 1;
    EXPECT_NEAR(s.qd_rad_per_s(j), kTinyStep_s * qdd_ref(j), 1e-9 * kTinyStep_s * qdd_ref.norm());
  }
  ASSERT_GT(qdd_ref.norm(), 1.0);  // a real fall, not a trivial zero
}

// τ_motor = g(q0), no friction: the arm floats; over 1 s it stays within 1e-9 rad (the equilibrium
// is unstable, so only rounding, amplified by e^{λt}, can move it).
TEST(PlantDynamics, GravityHoldingTorqueKeepsArmStill) {
  const PlantModel m = make_plant_model(puma(), puma_options(true, false, true));
  PlantState s = make_plant_state(m, q_test());
  model::RobotDataD d = model::make_data(puma());
  PlantInput in = zero_input();
  in.tau_motor_Nm = model::gravity_torque(puma(), d, q_test());
  for (int i = 0; i < 1000; ++i) {
    plant_step(m, s, in, kServoPeriod_s);
  }
  EXPECT_LT((s.q_rad - q_test()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(s.saturated, 0U);
}

// A handle wrench balanced by τ = −Jᵀ F (no gravity, no friction) leaves the arm still, in base
// and in tool axes; the two frames give the same joint torques for the same physical wrench.
TEST(PlantDynamics, ExternalWrenchEntersAsJacobianTranspose) {
  const PlantModel m = make_plant_model(puma(), puma_options(false, false, true));
  model::RobotDataD d = model::make_data(puma());
  model::jacobians(puma(), d, q_test());
  Vector6 F_base;
  F_base << 10.0, -5.0, 20.0, 0.5, -0.3, 0.2;
  for (const WrenchFrame frame : {WrenchFrame::kBase, WrenchFrame::kTool}) {
    PlantState s = make_plant_state(m, q_test());
    PlantInput in = zero_input();
    in.wrench_frame = frame;
    const Eigen::Matrix3d R_tool_base = d.T_base_tool.R.transpose();
    in.F_ext = F_base;
    if (frame == WrenchFrame::kTool) {
      in.F_ext.head<3>() = R_tool_base * F_base.head<3>();
      in.F_ext.tail<3>() = R_tool_base * F_base.tail<3>();
    }
    in.tau_motor_Nm = -(d.J_base_tool.transpose() * F_base);
    for (int i = 0; i < 100; ++i) {
      plant_step(m, s, in, kServoPeriod_s);
    }
    EXPECT_LT((s.q_rad - q_test()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((s.tau_ext_Nm + in.tau_motor_Nm).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// A command beyond the drive file's torque limit is clipped to it (amplifier saturation): the
// motion equals that under exactly the limit torque, and the saturated bit is set.
TEST(PlantDynamics, MotorTorqueSaturatesAtDriveLimit) {
  const PlantModel m = make_plant_model(puma(), puma_options(false, false, true));
  PlantState over = make_plant_state(m, q_test());
  PlantState at = make_plant_state(m, q_test());
  PlantInput in_over = zero_input();
  PlantInput in_at = zero_input();
  in_over.tau_motor_Nm(0) = 1000.0;
  in_at.tau_motor_Nm(0) = puma().drives[0].torque_limit_Nm;
  in_over.tau_motor_Nm(4) = -500.0;
  in_at.tau_motor_Nm(4) = -puma().drives[4].torque_limit_Nm;
  for (int i = 0; i < 50; ++i) {
    plant_step(m, over, in_over, kServoPeriod_s);
    plant_step(m, at, in_at, kServoPeriod_s);
  }
  EXPECT_DOUBLE_EQ(over.tau_motor_applied_Nm(0), 102.451);
  EXPECT_DOUBLE_EQ(over.tau_motor_applied_Nm(4), -20.966);
  EXPECT_EQ(over.saturated, (1U << 0U) | (1U << 4U));
  EXPECT_EQ(at.saturated, 0U);
  EXPECT_EQ(over.q_rad, at.q_rad);
}

// A constant push into joint 1's upper URDF limit settles at the penetration τ / k of the stop
// spring (within 2 %), at rest, with at_stop set.
TEST(PlantDynamics, HardStopHoldsAtUrdfLimit) {
  const PlantModel m = make_plant_model(puma(), puma_options(false, false, true));
  JointVector q0 = q_test();
  const double q_max = puma().joints[0].q_max;
  q0(0) = q_max - 0.05;
  PlantState s = make_plant_state(m, q0);
  PlantInput in = zero_input();
  constexpr double kPush_Nm = 40.0;
  in.tau_motor_Nm(0) = kPush_Nm;
  for (int i = 0; i < 3000; ++i) {
    plant_step(m, s, in, kServoPeriod_s);
  }
  const double expected_pen_rad = kPush_Nm / m.options.stop_stiffness_Nm_per_rad;
  EXPECT_NEAR(s.q_rad(0) - q_max, expected_pen_rad, 0.02 * expected_pen_rad);
  EXPECT_LT(std::abs(s.qd_rad_per_s(0)), 1e-6);
  EXPECT_NE(s.at_stop & 1U, 0U);
}

// The handle accessors are sim/model's forward kinematics and J q̇.
TEST(PlantDynamics, HandleAccessorsMatchModelKinematics) {
  const PlantModel m = make_plant_model(puma(), puma_options(true, true, true));
  JointVector qd0(6);
  qd0 << 0.1, 0.2, -0.3, 0.4, 0.5, -0.6;
  PlantState s = make_plant_state(m, q_test(), qd0);
  model::RobotDataD d = model::make_data(puma());
  model::jacobians(puma(), d, q_test());
  EXPECT_LT((handle_position_m(s) - d.T_base_tool.p).norm(), 1e-12);
  EXPECT_LT((handle_rotation(s) - d.T_base_tool.R).norm(), 1e-12);
  EXPECT_LT((sensor_pose(s).p - d.T_base_sensor.p).norm(), 1e-12);
  EXPECT_LT((handle_twist(s) - d.J_base_tool * qd0).norm(), 1e-12);
}

// Generic over the robot: the UR5e and the PHANToM 1.0A (no brakes) float at their gravity torque
// like the PUMA, and a fall from rest starts with M⁻¹(−g).
TEST(PlantDynamics, OtherRobotsHoldAtGravityTorque) {
  for (const char* name : {"ur5e", "phantom10a"}) {
    const model::RobotModelD robot = model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) /
                                                       (std::string(name) + ".drive.toml"));
    PlantOptions o = default_plant_options(robot);
    o.friction = false;
    const PlantModel m = make_plant_model(robot, o);
    EXPECT_EQ(m.brake_mask, 0U) << name;
    const int n = robot.n_joints;
    JointVector q0(n);
    for (int j = 0; j < n; ++j) {
      const model::JointD& joint = robot.joints[static_cast<std::size_t>(j)];
      q0(j) = joint.q_min + 0.4 * (joint.q_max - joint.q_min);  // inside the limits
    }
    PlantState s = make_plant_state(m, q0);
    model::RobotDataD d = model::make_data(robot);
    PlantInput in;
    in.tau_motor_Nm = model::gravity_torque(robot, d, q0);
    for (int i = 0; i < 500; ++i) {
      plant_step(m, s, in, kServoPeriod_s);
    }
    EXPECT_LT((s.q_rad - q0).cwiseAbs().maxCoeff(), 1e-9) << name;
  }
}

TEST(PlantDynamics, RejectsBadInput) {
  const PlantModel m = make_plant_model(puma());
  PlantState s = make_plant_state(m, q_test());
  PlantInput in = zero_input();
  EXPECT_THROW(plant_step(m, s, in, 0.0), std::invalid_argument);
  EXPECT_THROW(plant_step(m, s, in, NAN), std::invalid_argument);
  in.tau_motor_Nm = JointVector::Zero(5);
  EXPECT_THROW(plant_step(m, s, in, kServoPeriod_s), std::invalid_argument);
  in = zero_input();
  in.F_ext(2) = INFINITY;
  EXPECT_THROW(plant_step(m, s, in, kServoPeriod_s), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(make_plant_state(m, JointVector::Zero(3))), std::invalid_argument);
  PlantOptions o = default_plant_options(puma());
  o.substeps = 0;
  EXPECT_THROW(static_cast<void>(make_plant_model(puma(), o)), std::invalid_argument);
  o = default_plant_options(puma());
  o.brake_holding_Nm[7] = 10.0;
  EXPECT_THROW(static_cast<void>(make_plant_model(puma(), o)), std::invalid_argument);
}

// ≥ 10 kHz internal rate whatever the caller's step.
TEST(PlantDynamics, SubstepsMeetMinimumRate) {
  const PlantModel m = make_plant_model(puma());
  EXPECT_EQ(substeps_for(m, 1.0e-3), 10);
  EXPECT_EQ(substeps_for(m, 4.0e-3), 40);
  EXPECT_EQ(substeps_for(m, 2.5e-4), 10);
}

}  // namespace
}  // namespace haptos::plant
