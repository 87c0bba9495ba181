// The dumbbell tool's cycle in fixed point on the PUMA 560 (no double twin needed):
// - the wrench deadband: zero inside, |f| - f0 along f beyond;
// - the angle wall: zero inside θ_max, -(k_θ (θ - θ_max) + b_θ max(0, ω·k)) k beyond it;
// - the PD gains of tracking_mHz; the parameter set check (the model's wire check);
// - while the supervisor passes no torque the dumbbell sits on the measured handle;
// - under a constant hand force in free flight (gravity 0) the target handle moves as
//   x = F t² / (2 m) (as the model's semi-implicit Euler samples it): the admittance integrates
//   the measured wrench;
// - pushed down onto the plane with both wheels touching, the plane's normal forces add up to the
//   push (the wall "resists exactly the normal push") and the contact words say both wheels.
// Tolerances are stated at each check with where they come from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>

#include "haptos/fx/status.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"

namespace haptos::tools::dumbbell {
namespace {

using robot::QPos;

constexpr std::uint32_t kRate_Hz = 1000;
constexpr double kMicro = 1e-6;
constexpr double kMilli = 1e-3;
constexpr double kTwoPi = 6.283185307179586;
// The scenarios' start pose: the handle at (0.672, -0.015, 0.644) m with its z axis (the axle)
// along the base's x axis, σ_min(J) = 0.25, every joint >= 0.38 rad inside its soft limits.
constexpr double kQ0_rad[6] = {0.266, 0.906, -3.447, 0.320, 0.994, 0.0};

struct Arm {
  runtime::EstimatorData est{};
  robot::RobotData rd{};
  runtime::ToolInput input(bool torque_on) {
    runtime::ToolInput in;
    in.state = &est;
    in.robot = &robot::models::kPuma560;
    in.robot_data = &rd;
    in.rate_Hz = kRate_Hz;
    in.torque_on = torque_on;
    in.ft_status = wire::FtStatus::kOk;
    return in;
  }
};

// The arm at q0, at rest, with a hand force f (base axes) at the handle, as the estimator and
// servo_step leave it.
Arm arm_at_rest(const double f_base_N[3]) {
  Arm a;
  for (std::size_t j = 0; j < 6; ++j) {
    a.est.q_rad[j] = robot::QJointPos::from_double(kQ0_rad[j]);
    a.rd.q[j] = a.est.q_rad[j];
  }
  const robot::RobotModel& m = robot::models::kPuma560;
  robot::forward_kinematics(m, a.rd);
  robot::jacobians(m, a.rd);
  robot::gravity_torque(m, a.rd);
  // Sensor axes: f_s = R_base_sensorᵀ f; the moment of f about the sensor origin, m_s = (p_h - p_s) x f.
  const fx::Rot3& R = a.rd.T_base_sensor.R;
  double r[3];
  for (std::size_t i = 0; i < 3; ++i) {
    r[i] = a.rd.T_base_tool.p_m[i].to_double() - a.rd.T_base_sensor.p_m[i].to_double();
  }
  const double m_base[3] = {r[1] * f_base_N[2] - r[2] * f_base_N[1],
                            r[2] * f_base_N[0] - r[0] * f_base_N[2],
                            r[0] * f_base_N[1] - r[1] * f_base_N[0]};
  for (std::size_t c = 0; c < 3; ++c) {
    double fs = 0.0;
    double ms = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      fs += R(i, c).to_double() * f_base_N[i];
      ms += R(i, c).to_double() * m_base[i];
    }
    a.est.force_N[c] = safety::QForceN::from_double(fs);
    a.est.torque_Nm[c] = safety::QMomentNm::from_double(ms);
  }
  return a;
}

runtime::ToolState selected(std::initializer_list<std::pair<std::uint16_t, std::int32_t>> set) {
  runtime::ToolState s;
  runtime::reset_tool_state(kDumbbellTool, s);
  for (const auto& [id, value] : set) {
    EXPECT_TRUE(runtime::set_tool_param(kDumbbellTool, s, id, value, kRate_Hz)) << id;
  }
  return s;
}

TEST(DumbbellAngleWall, ZeroInsideSpringAndOutwardDamperBeyond) {
  const QAngle theta_max = QAngle::from_double(0.5);
  const robot::Vec3<QAngVel> w_out{{QAngVel::from_double(0.0), QAngVel::from_double(0.0),
                                    QAngVel::from_double(2.0)}};
  const robot::Vec3<QPos> inside{{QPos::zero(), QPos::from_double(0.3), QPos::from_double(0.3)}};
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_EQ(angle_wall_moment_Nm(inside, w_out, theta_max)[a].raw, 0);
  }
  // θ k = 0.6 z: spring 20 × 0.1 = 2 N·m, outward 2 rad/s through 1 N·m·s/rad: 4 N·m along -z.
  // Tolerance: the Q16 moment's rounding and the Q28 unit axis, 1e-4 N·m.
  const robot::Vec3<QPos> beyond{{QPos::zero(), QPos::zero(), QPos::from_double(0.6)}};
  const auto m = angle_wall_moment_Nm(beyond, w_out, theta_max);
  EXPECT_NEAR(m[2].to_double(),
              -(kAngleWallStiffness_Nm_per_rad * 0.1 + kAngleWallDamping_Nm_s_per_rad * 2.0), 1e-4);
  EXPECT_NEAR(m[0].to_double(), 0.0, 1e-4);
  // Moving back inside: the damper does not pull, only the spring pushes.
  const robot::Vec3<QAngVel> w_in{{QAngVel::zero(), QAngVel::zero(), QAngVel::from_double(-2.0)}};
  EXPECT_NEAR(angle_wall_moment_Nm(beyond, w_in, theta_max)[2].to_double(),
              -kAngleWallStiffness_Nm_per_rad * 0.1, 1e-4);
}

TEST(DumbbellDeadband, ZeroInsideAndShiftedByTheWidthOutside) {
  using F = safety::QForceN;
  const F width = F::from_double(kForceDeadband_N);
  const robot::Vec3<F> small{{F::from_double(0.1), F::from_double(-0.15), F::from_double(0.1)}};
  EXPECT_EQ(deadband(small, width), (robot::Vec3<F>{}));
  // (3, 4, 0) N: |f| = 5 N, out (3, 4, 0) (5 - 0.25) / 5; Q16 and Q30 roundings, 1e-4 N.
  const robot::Vec3<F> big{{F::from_double(3.0), F::from_double(4.0), F::zero()}};
  const auto out = deadband(big, width);
  EXPECT_NEAR(out[0].to_double(), 3.0 * 4.75 / 5.0, 1e-4);
  EXPECT_NEAR(out[1].to_double(), 4.0 * 4.75 / 5.0, 1e-4);
  EXPECT_EQ(out[2].raw, 0);
}

TEST(DumbbellTracking, GainsAreCriticallyDampedAtTheNaturalFrequency) {
  for (const std::int32_t f_mHz : {kTrackingMin_mHz, kTrackingDefault_mHz, kTrackingMax_mHz}) {
    const TrackingGains g = tracking_gains(f_mHz);
    const double w = kTwoPi * f_mHz * kMilli;
    // ω_n rounds once to Q16 (7.6e-6 rad/s): K_p within 2 ω_n of that plus its own LSB.
    EXPECT_NEAR(g.kp_lin_per_s2.to_double(), w * w, 2.0 * w * 1.6e-5 + 1.6e-5) << f_mHz;
    EXPECT_NEAR(g.kv_lin_per_s.to_double(), 2.0 * w, 3.1e-5) << f_mHz;
    EXPECT_EQ(g.kp_ang_per_s2, g.kp_lin_per_s2);
  }
}

TEST(DumbbellParamsCheck, DefaultsPassAndAWheelInsideTheShaftIsRefused) {
  runtime::ToolState s;
  runtime::reset_tool_state(kDumbbellTool, s);
  EXPECT_TRUE(dumbbell_params_ok(s.params, kRate_Hz));
  // R <= r: the wheels would not reach past the shaft (dumbbell_wire_ok).
  EXPECT_FALSE(runtime::set_tool_param(kDumbbellTool, s, kParamWheelRadius_mm,
                                       kShaftRadiusDefault_mm, kRate_Hz));
  EXPECT_EQ(s.params[7], kWheelRadiusDefault_mm);
}

TEST(DumbbellTool, WithoutTorqueTheDumbbellSitsOnTheMeasuredHandle) {
  const double f[3] = {15.0, -5.0, 3.0};
  Arm arm = arm_at_rest(f);
  runtime::ToolState s = selected({});
  runtime::JointArray<runtime::QTorque> tau{};
  for (int k = 0; k < 50; ++k) {
    dumbbell_tool_step(arm.input(false), s, tau);
  }
  // The target is the measured handle to its µm words' rounding (and dumbbell_init's Q28 pose).
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_NEAR(s.words[kWordHandle_um + a] * kMicro, arm.rd.T_base_tool.p_m[a].to_double(), 1e-6);
    EXPECT_LE(std::abs(s.words[kWordTrackingError_um + a]), 1);
  }
}

TEST(DumbbellTool, ConstantForceInFreeFlightMovesTheTargetAsFtSquaredOverTwoM) {
  constexpr double kF_N = 10.0;
  constexpr int kCycles = 200;
  const double f[3] = {0.0, kF_N, 0.0};
  Arm arm = arm_at_rest(f);
  // The plane far below: free flight.
  runtime::ToolState s = selected({{kParamSurfaceZ_mm, -1000}});
  runtime::JointArray<runtime::QTorque> tau{};
  dumbbell_tool_step(arm.input(false), s, tau);  // rests on the handle
  const double y0 = s.words[kWordHandle_um + 1] * kMicro;
  fx::clear_sticky();
  for (int k = 0; k < kCycles; ++k) {
    dumbbell_tool_step(arm.input(true), s, tau);
  }
  EXPECT_FALSE(fx::any(fx::sticky()));
  const double m_kg = (kShaftMassDefault_g + 2.0 * kWheelMassDefault_g) * kMilli;
  const double T = 1.0 / kRate_Hz;
  // Semi-implicit Euler (dumbbell_model.hpp: speeds first, then the coordinates from the new
  // speeds): x_N = a T² N (N + 1) / 2, the exact F t² / (2 m) at t = T sqrt(N (N + 1)). The force's
  // Q16 rounding and the µm words leave 1e-3 relative plus 2 µm.
  // The deadband takes f0 off the force (dumbbell_tool.hpp).
  const double f_eff_N = kF_N - kForceDeadband_N;
  const double expected = f_eff_N / m_kg * T * T * kCycles * (kCycles + 1) / 2.0;
  EXPECT_NEAR(s.words[kWordHandle_um + 1] * kMicro - y0, expected, 1e-3 * expected + 2e-6);
  EXPECT_NEAR(s.words[kWordForce_mN + 1] * kMilli, f_eff_N, 2e-3);
  EXPECT_EQ(s.words[kWordContact], 0);
  EXPECT_EQ(s.words[kWordContact + 1], 0);
}

TEST(DumbbellTool, PushedOntoThePlaneTheNormalForcesCarryThePush) {
  constexpr double kPush_N = 20.0;
  const double f[3] = {0.0, 0.0, -kPush_N};
  Arm arm = arm_at_rest(f);
  // The plane 2 mm below the wheels' lowest points (handle z - R - 2 mm).
  const double z_plane_m = arm.rd.T_base_tool.p_m[2].to_double() - kWheelRadiusDefault_mm * kMilli -
                           2e-3;
  runtime::ToolState s =
      selected({{kParamSurfaceZ_mm, static_cast<std::int32_t>(std::lround(z_plane_m / kMilli))}});
  runtime::JointArray<runtime::QTorque> tau{};
  dumbbell_tool_step(arm.input(false), s, tau);
  for (int k = 0; k < 300; ++k) {
    dumbbell_tool_step(arm.input(true), s, tau);
  }
  EXPECT_EQ(s.words[kWordContact], 1);
  EXPECT_EQ(s.words[kWordContact + 1], 1);
  // At rest on the plane the normal forces balance the push the dumbbell receives (the hand's
  // less the deadband's f0): to the mN words and the model's impulse-per-step rounding, 0.5 %.
  const double n_sum = (s.words[kWordNormalForce_mN] + s.words[kWordNormalForce_mN + 1]) * kMilli;
  EXPECT_NEAR(n_sum, kPush_N - kForceDeadband_N, 0.005 * kPush_N);
}

}  // namespace
}  // namespace haptos::tools::dumbbell
