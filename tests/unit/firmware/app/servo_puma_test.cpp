// servo_step end-to-end on the PUMA 560 with the firmware's own servo model: the gravity and wall
// tools' commands, the workspace box and each singularity measure as time-stepped scenarios
// (field inside the soft margin, fault below the hard one with zero torque and amps off in that
// same cycle), and the DH facts the singularity measures rest on, checked against the generated
// model's FK.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/runtime/idle_tool.hpp"
#include "haptos/selftest/servo_check.hpp"
#include "haptos/tools/gravity_tool.hpp"
#include "haptos/tools/wall_tool.hpp"
#include "puma_rig.hpp"

namespace haptos::app {
namespace {

using testing::PumaRig;
using safety::FaultCode;

// PUMA DH lengths (ref robot-models.md §1.4), m.
constexpr double kA2 = 0.4318;
constexpr double kA3 = 0.0203;
constexpr double kD3 = 0.15005;
constexpr double kD4 = 0.4318;
constexpr double kElbowStretched_rad = -1.5238184;  // servo_config.cpp
// servo_config.cpp's margins and gains.
constexpr double kWristSoft = 0.2, kWristHard = 0.05, kWristGain = 20.0;
constexpr double kElbowSoft = 0.2, kElbowHard = 0.05, kElbowGain = 50.0;
constexpr double kShoulderSoft = 0.15, kShoulderHard = 0.05, kShoulderGain = 200.0;
constexpr double kWorkspaceZMin_m = 0.2;
// Command tolerance: the wire's 1 µN·m, the µrad of the frame's angles through the field gains
// (200 N·m/m × 1e-6 m) and the Q roundings: 5e-4 N·m.
constexpr double kFieldTol_Nm = 5e-4;

// The in-plane radius of the wrist centre from the joint-1 axis, and its partial derivatives
// (singularity.hpp), in this URDF's convention.
double shoulder_r(double q2, double q3) {
  return kA2 * std::cos(q2) + kA3 * std::cos(q2 + q3) - kD4 * std::sin(q2 + q3);
}
double shoulder_dr_dq3(double q2, double q3) {
  return -kA3 * std::sin(q2 + q3) - kD4 * std::cos(q2 + q3);
}
double shoulder_dr_dq2(double q2, double q3) {
  return -kA2 * std::sin(q2) + shoulder_dr_dq3(q2, q3);
}

TEST(PumaServo, GravityToolHoldsThePoseWithGOfQ) {
  PumaRig rig(tools::kGravityToolId);
  rig.arm();
  for (std::size_t j = 0; j < testing::kJoints; ++j) {
    // The command is the model's g(q) (q̇ = 0: no friction term), to the wire's µN·m ...
    EXPECT_NEAR(rig.tau_Nm(j), rig.data->robot.tau_gravity_Nm[j].to_double(), 2e-6) << j;
    // ... and the twin's within issue 3's 0.01 N·m (the self-test's constants, checked against
    // the twin by servo_check_reference_test).
    EXPECT_NEAR(rig.cmd.tau_uNm[j], selftest::kServoCheckExpected_uNm[j],
                selftest::kServoCheckBound_uNm)
        << j;
  }
  EXPECT_EQ(rig.data->supervisor.latched.bits, 0U);
}

TEST(PumaServo, EstimatorTakesTheBoardsAnglesWhenThePositionIsValid) {
  PumaRig rig(runtime::kIdleToolId);
  wire::SensorFrame f = rig.frame();
  f.seq = 1;
  f.valid = wire::kSensorValidPosition | wire::kSensorValidEncoder;
  f.enc_counts = {1234, -999, 77, 0, 5, 6};  // ignored: the board resolved the coupled wrist
  runtime::servo_step(rig.model, *rig.data, f, rig.cmd);
  for (std::size_t j = 0; j < testing::kJoints; ++j) {
    EXPECT_NEAR(rig.data->estimator.q_rad[j].to_double(), testing::kHomePose_rad[j], 1e-6) << j;
  }
  // Without the position bit the encoders give the angle (a calibration of 1000 counts/rad).
  runtime::ServoModel m = rig.model;
  for (runtime::EncoderCalibration& c : m.estimator.encoders) {
    c.counts_per_rad = runtime::QCountsPerRad::from_int(1000);
  }
  f.seq = 2;
  f.t_ns += testing::kPeriod_ns;
  f.valid = wire::kSensorValidEncoder;
  runtime::servo_step(m, *rig.data, f, rig.cmd);
  EXPECT_NEAR(rig.data->estimator.q_rad[0].to_double(), 1.234, 1e-6);
  EXPECT_NEAR(rig.data->estimator.q_rad[1].to_double(), -0.999, 1e-6);
  EXPECT_NEAR(rig.data->estimator.q_rad[2].to_double(), 0.077, 1e-6);
}

TEST(PumaServo, WorkspaceFaultWhenTheToolDropsBelowTheBox) {
  PumaRig rig(runtime::kIdleToolId);
  rig.arm();
  bool faulted = false;
  while (rig.move_step(1, -0.3)) {
    const double z = rig.data->robot.T_base_tool.p_m[2].to_double();
    if (z < kWorkspaceZMin_m) {
      faulted = true;
      EXPECT_TRUE(rig.faulted());
      EXPECT_TRUE(rig.data->supervisor.latched.test(FaultCode::kWorkspace));
      rig.expect_zero_command();
      safety::EventRecord r;
      ASSERT_TRUE(rig.find_event(FaultCode::kWorkspace, r));
      EXPECT_EQ(r.values[0], 2);  // z
      break;
    }
    ASSERT_FALSE(rig.faulted()) << "z " << z;
  }
  EXPECT_TRUE(faulted);
}

// Moves joint `j` to `target` and checks every cycle: the field on `j` (and, for the shoulder, on
// q2 and q3) as `expected` says, and the fault in the first cycle the measure is below `hard`.
template <typename Measure, typename Expected>
void singularity_scenario(std::size_t j, double target, double hard, std::int32_t measure_id,
                          Measure measure, Expected expected) {
  PumaRig rig(runtime::kIdleToolId);
  rig.arm();
  bool faulted = false;
  bool field_seen = false;
  while (rig.move_step(j, target)) {
    const double q_j = std::round(rig.q_rad[j] * 1e6) * 1e-6;  // as the frame carried it
    const double sigma = measure(rig, q_j);
    // On the margin itself (to the frame's µrad) either outcome is right: no check this cycle.
    constexpr double kMarginTol = 1e-6;
    if (std::fabs(sigma - hard) < kMarginTol) {
      continue;
    }
    if (sigma < hard) {
      faulted = true;
      EXPECT_TRUE(rig.faulted());
      EXPECT_TRUE(rig.data->supervisor.latched.test(FaultCode::kSingularity));
      rig.expect_zero_command();
      safety::EventRecord r;
      ASSERT_TRUE(rig.find_event(FaultCode::kSingularity, r));
      EXPECT_EQ(r.values[0], measure_id);
      break;
    }
    ASSERT_FALSE(rig.faulted()) << "sigma " << sigma;
    std::array<double, testing::kJoints> tau{};
    field_seen = expected(rig, q_j, sigma, tau) || field_seen;
    for (std::size_t k = 0; k < testing::kJoints; ++k) {
      ASSERT_NEAR(rig.tau_Nm(k), tau[k], kFieldTol_Nm) << "joint " << k << " sigma " << sigma;
    }
  }
  EXPECT_TRUE(field_seen);
  EXPECT_TRUE(faulted);
}

TEST(PumaServo, WristSingularityFieldThenFault) {
  singularity_scenario(
      4, 0.0, kWristHard, 0, [](PumaRig&, double q5) { return std::fabs(q5); },
      [](PumaRig&, double q5, double sigma, std::array<double, 6>& tau) {
        if (sigma >= kWristSoft) return false;
        tau[4] = kWristGain * (kWristSoft - sigma) * (q5 < 0 ? -1.0 : 1.0);
        return true;
      });
}

TEST(PumaServo, ElbowSingularityFieldThenFault) {
  singularity_scenario(
      2, -1.0, kElbowHard, 1,
      [](PumaRig&, double q3) { return std::fabs(q3 - kElbowStretched_rad); },
      [](PumaRig&, double q3, double sigma, std::array<double, 6>& tau) {
        if (sigma >= kElbowSoft) return false;
        tau[2] = kElbowGain * (kElbowSoft - sigma) * (q3 < kElbowStretched_rad ? -1.0 : 1.0);
        return true;
      });
}

TEST(PumaServo, ShoulderSingularityFieldThenFault) {
  singularity_scenario(
      1, 2.5, kShoulderHard, 2,
      [](PumaRig& rig, double q2) {
        // The measure from the model's FK is the DH formula's radius (the model check).
        const double r = shoulder_r(q2, rig.q_rad[2]);
        const auto& w = rig.data->robot.T_base_link[4].p_m;
        const double x = w[0].to_double();
        const double y = w[1].to_double();
        EXPECT_NEAR(std::sqrt(x * x + y * y - kD3 * kD3), r, 1e-6);
        return r;
      },
      [](PumaRig& rig, double q2, double sigma, std::array<double, 6>& tau) {
        if (sigma >= kShoulderSoft) return false;
        const double push = kShoulderGain * (kShoulderSoft - sigma);
        tau[1] = push * shoulder_dr_dq2(q2, rig.q_rad[2]);
        tau[2] = push * shoulder_dr_dq3(q2, rig.q_rad[2]);
        return true;
      });
}

// The elbow's stretched value is where the model's shoulder-to-wrist-centre distance peaks, at
// a2 + sqrt(a3² + d4²) in the arm plane (the DH derivation of singularity.hpp).
TEST(PumaServo, ElbowStretchedValueIsTheModelsLongestArm) {
  const robot::RobotModel& m = robot::models::kPuma560;
  auto arm_length = [&](double q3) {
    robot::RobotData d;
    d.q[1] = robot::QJointPos::from_double(0.3);
    d.q[2] = robot::QJointPos::from_double(q3);
    robot::forward_kinematics(m, d);
    double s2 = 0.0;
    for (std::size_t a = 0; a < 3; ++a) {
      const double diff = d.T_base_link[4].p_m[a].to_double() - d.T_base_link[1].p_m[a].to_double();
      s2 += diff * diff;
    }
    return std::sqrt(s2 - kD3 * kD3);
  };
  const double stretched = arm_length(kElbowStretched_rad);
  EXPECT_NEAR(stretched, kA2 + std::sqrt(kA3 * kA3 + kD4 * kD4), 1e-6);
  for (const double dq : {-0.01, 0.01, -0.2, 0.2}) {
    EXPECT_LT(arm_length(kElbowStretched_rad + dq), stretched) << dq;
  }
}

TEST(PumaServo, WallPushesOutAlongTheNormalThroughJTranspose) {
  PumaRig rig(tools::kWallToolId);
  // The floor 5 mm above the tool point: 10 N up at the default 2000 N/m.
  const double z = 0.9626;
  robot::RobotData d;
  for (std::size_t j = 0; j < testing::kJoints; ++j) {
    d.q[j] = robot::QJointPos::from_double(testing::kHomePose_rad[j]);
  }
  robot::forward_kinematics(robot::models::kPuma560, d);
  const double z_tool = d.T_base_tool.p_m[2].to_double();
  ASSERT_NEAR(z_tool, z, 1e-3);
  const std::int32_t offset_mm = static_cast<std::int32_t>(std::lround(z_tool * 1000.0 + 5.0));
  wire::ControlFrame set;
  set.command = wire::ControlCommand::kSetParam;
  set.param_id = tools::kParamOffset_mm;
  set.param_value = offset_mm;
  runtime::handle_control(rig.model, *rig.data, set);
  rig.arm();
  const double x = offset_mm * 1e-3 - z_tool;
  const double f = tools::kStiffnessDefault_N_per_m * x;
  EXPECT_EQ(rig.data->tool.words[tools::kWallStateContact], 1);
  EXPECT_NEAR(rig.data->tool.words[tools::kWallStateForce_mN] * 1e-3, f, 1e-3);
  // At rest the wall's torque also directs the Coulomb compensation (gravity_tool.hpp): the
  // joint's level in the sign of Jᵀ f, full beyond a hundredth of it.
  constexpr double kDriveBandFraction = 0.01;
  for (std::size_t j = 0; j < testing::kJoints; ++j) {
    const double jz = rig.data->robot.J_base_tool(2, j).to_double();
    const double g = rig.data->robot.tau_gravity_Nm[j].to_double();
    const robot::DriveModel& drive = robot::models::kPuma560.drives[j];
    const double tau_wall = jz * f;
    const double level = tau_wall > 0   ? drive.coulomb_pos_Nm.to_double()
                         : tau_wall < 0 ? drive.coulomb_neg_Nm.to_double()
                                        : 0.0;
    const double band = std::fabs(level) * kDriveBandFraction;
    const double coulomb = band > 0 ? level * std::min(1.0, std::fabs(tau_wall) / band) : 0.0;
    EXPECT_NEAR(rig.tau_Nm(j), g + tau_wall + coulomb, 1e-4) << j;
  }
}

TEST(PumaServo, WallParameterBreakingPassivityIsRejectedWithAnEvent) {
  PumaRig rig(tools::kWallToolId);
  rig.step();
  auto set = [&](std::uint16_t id, std::int32_t value) {
    wire::ControlFrame c;
    c.command = wire::ControlCommand::kSetParam;
    c.param_id = id;
    c.param_value = value;
    runtime::handle_control(rig.model, *rig.data, c);
    safety::EventRecord r;
    EXPECT_TRUE(safety::pop_event(rig.data->supervisor.log, r));
    return r;
  };
  safety::EventRecord r;
  while (safety::pop_event(rig.data->supervisor.log, r)) {
  }
  // 1 kHz, k = 2000 N/m: b must exceed k T / 2 = 1 N·s/m.
  r = set(tools::kParamDamping_N_s_per_m, 1);
  EXPECT_EQ(r.code, static_cast<std::uint16_t>(runtime::RuntimeEvent::kParamRejected));
  EXPECT_EQ(r.values[0], tools::kParamDamping_N_s_per_m);
  EXPECT_EQ(r.values[1], 1);
  r = set(tools::kParamDamping_N_s_per_m, 2);
  EXPECT_EQ(r.code, static_cast<std::uint16_t>(runtime::RuntimeEvent::kParamSet));
  r = set(tools::kParamStiffness_N_per_m, 4000);  // needs b > 2
  EXPECT_EQ(r.code, static_cast<std::uint16_t>(runtime::RuntimeEvent::kParamRejected));
  EXPECT_EQ(rig.data->tool.params[3], tools::kStiffnessDefault_N_per_m);
}

}  // namespace
}  // namespace haptos::app
