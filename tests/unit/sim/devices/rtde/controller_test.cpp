// The emulated controller's cycle without sockets: the program applies the torque registers, the
// watchdog and the torque and speed limits protective-stop the arm, position hold keeps it still.
#include <gtest/gtest.h>

#include <cmath>

#include "haptos/model/crba.hpp"
#include "haptos/model/rnea.hpp"
#include "server_fixture.hpp"

namespace rt = haptos::sim::devices::rtde;
namespace ur = haptos::boards::ur5e;
namespace plant = haptos::plant;
namespace model = haptos::model;

namespace {

constexpr std::size_t kBase = 24;

rt::Ur5eController playing(rt::ControllerOptions options = {}) {
  rt::Ur5eController c = rt::testing::test_controller(options);
  EXPECT_EQ(c.runtime_state, ur::RuntimeState::kPlaying);
  return c;
}

double max_drift_rad(const rt::Ur5eController& c, const rt::ControllerOptions& o) {
  double worst = 0.0;
  for (std::size_t j = 0; j < rt::kJoints; ++j) {
    worst = std::max(worst, std::abs(c.state.q_rad[static_cast<Eigen::Index>(j)] - o.q0_rad[j]));
  }
  return worst;
}

// Writes the registers as one client input package would.
void command(rt::Ur5eController& c, const std::array<double, 6>& tau, int counter, int enable) {
  for (std::size_t j = 0; j < 6; ++j) {
    c.input_double[kBase + j] = tau[j];
  }
  c.input_int[kBase] = counter;
  c.input_int[kBase + 1] = enable;
  rt::note_input_written(c, "input_int_register_24");
}

TEST(Ur5eController, HoldsThePoseWithoutACommand) {
  const rt::ControllerOptions o;
  rt::Ur5eController c = playing(o);
  for (int i = 0; i < 500; ++i) {
    rt::controller_step(c);
  }
  // 1 s of position hold: the computed-torque hold uses the plant's own model, so only the
  // integrator's error remains; 1 µrad is far below anything the firmware resolves.
  EXPECT_LT(max_drift_rad(c, o), 1e-6);
  EXPECT_EQ(c.safety_mode, ur::SafetyMode::kNormal);
  EXPECT_FALSE(c.torque_mode);
}

TEST(Ur5eController, ZeroTorqueHoldsWhenTheControllerCompensatesGravity) {
  const rt::ControllerOptions o;
  rt::Ur5eController c = playing(o);
  for (int i = 0; i < 250; ++i) {
    command(c, {}, i + 1, 1);
    rt::controller_step(c);
  }
  EXPECT_TRUE(c.torque_mode);
  EXPECT_EQ(c.output_int[kBase], 250);  // the program echoes the counter
  EXPECT_LT(max_drift_rad(c, o), 1e-6);
}

TEST(Ur5eController, RegisterTorqueAcceleratesTheArmAsMInverseTau) {
  rt::ControllerOptions o;
  o.gravity_by_controller = true;
  rt::Ur5eController c = playing(o);
  const std::array<double, 6> tau{0.0, 0.0, 0.0, 0.0, 0.0, 0.5};
  command(c, tau, 1, 1);
  const plant::JointMatrix M = model::crba(c.plant.robot, c.scratch, c.state.q_rad);
  plant::JointVector t(6);
  t << 0, 0, 0, 0, 0, 0.5;
  const plant::JointVector qdd = M.ldlt().solve(t);
  rt::controller_step(c);
  // One 2 ms step from rest: q̇ = q̈ T to first order (the pose barely changes, <1 % error).
  EXPECT_NEAR(c.state.qd_rad_per_s[5], qdd[5] * rt::kControlPeriod_s, 0.01 * std::abs(qdd[5]) * rt::kControlPeriod_s);
}

TEST(Ur5eController, WatchdogStopsTheProgramAfterTenQuietCycles) {
  rt::Ur5eController c = playing();
  command(c, {}, 1, 1);
  for (int i = 0; i < 10; ++i) {
    rt::controller_step(c);
    ASSERT_EQ(c.safety_mode, ur::SafetyMode::kNormal) << "cycle " << i;
  }
  rt::controller_step(c);
  rt::controller_step(c);
  EXPECT_EQ(c.safety_mode, ur::SafetyMode::kProtectiveStop);
  EXPECT_EQ(c.runtime_state, ur::RuntimeState::kStopped);
  EXPECT_NE(c.stop_reason.find("RTDE watchdog"), std::string::npos);
  EXPECT_FALSE(c.torque_mode);
}

TEST(Ur5eController, TorqueBeyondTheJointLimitIsAProtectiveStop) {
  rt::Ur5eController c = playing();
  command(c, {0, 0, 0, 0, 28.5, 0}, 1, 1);
  rt::controller_step(c);
  EXPECT_EQ(c.safety_mode, ur::SafetyMode::kProtectiveStop);
  EXPECT_EQ(c.stop_reason, "joint 5 torque 28.500 N·m beyond its 28 N·m limit");
  EXPECT_EQ(c.protective_stops, 1U);
  // Below the limit on the big joints is fine.
  rt::Ur5eController d = playing();
  command(d, {149.0, 0, 0, 0, 0, 0}, 1, 1);
  rt::controller_step(d);
  EXPECT_EQ(d.safety_mode, ur::SafetyMode::kNormal);
}

TEST(Ur5eController, OverspeedIsAProtectiveStop) {
  rt::ControllerOptions o;
  rt::Ur5eController c = playing(o);
  // 27 N·m on the wrist's tiny inertia exceeds π rad/s within a few cycles.
  int cycles = 0;
  for (; cycles < 500 && c.safety_mode == ur::SafetyMode::kNormal; ++cycles) {
    command(c, {0, 0, 0, 0, 0, 27.0}, cycles + 1, 1);
    rt::controller_step(c);
  }
  EXPECT_EQ(c.safety_mode, ur::SafetyMode::kProtectiveStop);
  EXPECT_NE(c.stop_reason.find("joint 6 speed"), std::string::npos) << c.stop_reason;
  EXPECT_LT(cycles, 500);
}

TEST(Ur5eController, AnUploadedProgramStartsPlaying) {
  rt::ControllerOptions o;
  o.program_playing = false;
  rt::Ur5eController c = rt::testing::test_controller(o);
  command(c, {0, 0, 0, 0, 0, 1.0}, 1, 1);
  rt::controller_step(c);
  EXPECT_FALSE(c.torque_mode);  // no program: position hold
  rt::start_program(c);
  command(c, {0, 0, 0, 0, 0, 1.0}, 2, 1);
  rt::controller_step(c);
  EXPECT_TRUE(c.torque_mode);
}

}  // namespace
