// The operator model: reference path, hand wrench, segments, dead-man timeline.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "haptos/operator/operator_model.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::hand {
namespace {

Eigen::Vector3d start_m() {
  return {0.5, 0.1, 0.4};
}
Eigen::Vector3d end_m() {
  return {0.6, -0.1, 0.5};
}
constexpr double kT0_s = 1.0;
constexpr double kT1_s = 3.0;

OperatorScript two_point_script(Interpolation interpolation) {
  OperatorScript s;
  s.interpolation = interpolation;
  s.path = {Waypoint{kT0_s, start_m(), Eigen::Matrix3d::Identity()},
            Waypoint{kT1_s, end_m(),
                     Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()).toRotationMatrix()}};
  return s;
}

PoseD at(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  return PoseD{R, p};
}

TEST(OperatorReference, LinearLegHasConstantVelocity) {
  const OperatorModel m = make_operator_model(two_point_script(Interpolation::kLinear));
  const Reference mid = reference_at(m, 0.5 * (kT0_s + kT1_s));
  EXPECT_LT((mid.T_base_ref.p - 0.5 * (start_m() + end_m())).norm(), 1e-12);
  const Eigen::Vector3d v_expected = (end_m() - start_m()) / (kT1_s - kT0_s);
  EXPECT_LT((reference_at(m, 1.2).V_base_ref.head<3>() - v_expected).norm(), 1e-12);
  EXPECT_LT((reference_at(m, 2.9).V_base_ref.head<3>() - v_expected).norm(), 1e-12);
  // Held at the ends outside the path's times.
  EXPECT_LT((reference_at(m, 0.0).T_base_ref.p - start_m()).norm(), 1e-12);
  EXPECT_LT((reference_at(m, 10.0).T_base_ref.p - end_m()).norm(), 1e-12);
  EXPECT_EQ(reference_at(m, 10.0).V_base_ref, Vector6::Zero());
}

// Minimum jerk: half way at mid-time, peak speed 1.875 Δp / T there (Flash & Hogan 1985), rest at
// both ends, and the reported velocity is the derivative of the reported position (central
// difference with 1 µs, error O(1e-12)). The orientation turns by half the leg's 0.8 rad at mid-
// time, and its angular velocity is the derivative of the angle.
TEST(OperatorReference, MinimumJerkLegProperties) {
  const OperatorModel m = make_operator_model(two_point_script(Interpolation::kMinJerk));
  const double t_mid_s = 0.5 * (kT0_s + kT1_s);
  const Reference mid = reference_at(m, t_mid_s);
  const Eigen::Vector3d dp_m = end_m() - start_m();
  EXPECT_LT((mid.T_base_ref.p - (start_m() + 0.5 * dp_m)).norm(), 1e-12);
  EXPECT_LT((mid.V_base_ref.head<3>() - 1.875 * dp_m / (kT1_s - kT0_s)).norm(), 1e-12);
  EXPECT_LT(reference_at(m, kT0_s + 1e-9).V_base_ref.norm(), 1e-6);
  EXPECT_LT(reference_at(m, kT1_s - 1e-9).V_base_ref.norm(), 1e-6);
  EXPECT_NEAR(Eigen::AngleAxisd(mid.T_base_ref.R).angle(), 0.4, 1e-12);

  constexpr double kDt_s = 1e-6;
  for (const double t_s : {1.3, 2.0, 2.7}) {
    const Reference r = reference_at(m, t_s);
    const Eigen::Vector3d v_fd =
        (reference_at(m, t_s + kDt_s).T_base_ref.p - reference_at(m, t_s - kDt_s).T_base_ref.p) /
        (2.0 * kDt_s);
    EXPECT_LT((r.V_base_ref.head<3>() - v_fd).norm(), 1e-8) << "t = " << t_s;
    const double w_fd = (Eigen::AngleAxisd(reference_at(m, t_s + kDt_s).T_base_ref.R).angle() -
                         Eigen::AngleAxisd(reference_at(m, t_s - kDt_s).T_base_ref.R).angle()) /
                        (2.0 * kDt_s);
    EXPECT_NEAR(r.V_base_ref(5), w_fd, 1e-7) << "t = " << t_s;
  }
}

// Spring: f = K (p_ref − p) + D (v_ref − v) with the script's numbers (the reference at rest after
// the path's end).
TEST(OperatorWrench, SpringDamperPullsTowardReference) {
  const OperatorModel m = make_operator_model(two_point_script(Interpolation::kMinJerk));
  const HandImpedance& imp = m.script.impedance;
  const Eigen::Vector3d offset_m(0.01, -0.02, 0.03);
  Vector6 V = Vector6::Zero();
  V.head<3>() = Eigen::Vector3d(0.1, 0.0, -0.2);
  const Vector6 F = operator_wrench(m, 5.0, at(end_m() + offset_m), V);
  const Eigen::Vector3d f_expected =
      -imp.stiffness_N_per_m * offset_m - imp.damping_N_s_per_m * V.head<3>();
  EXPECT_LT((F.head<3>() - f_expected).norm(), 1e-12);
  EXPECT_EQ(F.tail<3>(), Eigen::Vector3d::Zero());  // orientation off by default
}

// Far from the reference the hand's force saturates at max_force_N, pointing at the reference.
TEST(OperatorWrench, SpringForceClippedToHandLimit) {
  const OperatorModel m = make_operator_model(two_point_script(Interpolation::kLinear));
  const Eigen::Vector3d far_m = end_m() + Eigen::Vector3d(1.0, 0.0, 0.0);
  const Vector6 F = operator_wrench(m, 5.0, at(far_m), Vector6::Zero());
  EXPECT_NEAR(F.head<3>().norm(), kDefaultHandMaxForce_N, 1e-9);
  EXPECT_LT((F.head<3>().normalized() - Eigen::Vector3d(-1.0, 0.0, 0.0)).norm(), 1e-12);
}

// With orientation on, a handle turned by θ about z from the reference feels the moment
// −K_r 2 sin(θ/2) ẑ (the quaternion error of sim/model, 2e = 2 sin(θ/2) k).
TEST(OperatorWrench, OrientationSpringTurnsHandleBack) {
  OperatorScript s = two_point_script(Interpolation::kLinear);
  s.impedance.orientation = true;
  const OperatorModel m = make_operator_model(s);
  constexpr double kTheta_rad = 0.1;
  const Eigen::Matrix3d R_ref = s.path.back().R_base;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(kTheta_rad, Eigen::Vector3d::UnitZ()) * R_ref;
  const Vector6 F = operator_wrench(m, 5.0, at(end_m(), R), Vector6::Zero());
  const double expected_Nm = -s.impedance.rot_stiffness_Nm_per_rad * 2.0 * std::sin(kTheta_rad / 2);
  EXPECT_LT((F.tail<3>() - Eigen::Vector3d(0.0, 0.0, expected_Nm)).norm(), 1e-12);
  EXPECT_LT(F.head<3>().norm(), 1e-12);
}

// Scripted wrench segments ramp linearly and ignore the handle; spring-and-force adds the spring;
// hand-off gives zero whatever the handle does.
TEST(OperatorWrench, ScriptedAndHandOffSegments) {
  OperatorScript s = two_point_script(Interpolation::kLinear);
  Vector6 w0;
  w0 << 0.0, 0.0, -10.0, 0.0, 0.0, 0.0;
  Vector6 w1;
  w1 << 4.0, 0.0, -20.0, 0.0, 0.5, 0.0;
  s.segments = {HandSegment{4.0, 6.0, HandMode::kForce, w0, w1},
                HandSegment{6.0, 7.0, HandMode::kOff, Vector6::Zero(), Vector6::Zero()},
                HandSegment{7.0, 8.0, HandMode::kSpringAndForce, w1, w1}};
  const OperatorModel m = make_operator_model(s);
  const PoseD away = at(end_m() + Eigen::Vector3d(0.05, 0.0, 0.0));
  Vector6 moving = Vector6::Zero();
  moving(0) = 0.3;
  EXPECT_EQ(mode_at(m, 5.0), HandMode::kForce);
  EXPECT_LT((operator_wrench(m, 5.0, away, moving) - 0.5 * (w0 + w1)).norm(), 1e-12);
  EXPECT_EQ(operator_wrench(m, 6.5, away, moving), Vector6::Zero());
  const Vector6 spring_only = operator_wrench(m, 9.0, away, moving);  // default mode: spring
  EXPECT_LT((operator_wrench(m, 7.5, away, moving) - (spring_only + w1)).norm(), 1e-12);
  EXPECT_EQ(mode_at(m, 8.0), HandMode::kSpring);
}

// Closed loop: a 2 kg point "handle" driven only by the hand follows the min-jerk path; the hand's
// spring-damper (300 N/m, 10 N·s/m: ω = 12 rad/s, ζ = 0.2) lags by 2.9 mm (measured; bound 15 mm)
// during the 2 s move and is 0.075 mm from the end one second after it (bound 0.2 mm).
TEST(OperatorWrench, HandDragsPointMassAlongPath) {
  const OperatorModel m = make_operator_model(two_point_script(Interpolation::kMinJerk));
  constexpr double kMass_kg = 2.0;
  constexpr double kDt_s = 1e-4;
  Eigen::Vector3d p_m = start_m();
  Vector6 V = Vector6::Zero();
  double worst_lag_m = 0.0;
  const int steps = static_cast<int>(std::lround((kT1_s + 1.0) / kDt_s));
  for (int i = 0; i < steps; ++i) {
    const double t_s = i * kDt_s;
    const Vector6 F = operator_wrench(m, t_s, at(p_m), V);
    V.head<3>() += kDt_s * F.head<3>() / kMass_kg;
    p_m += kDt_s * V.head<3>();
    worst_lag_m = std::max(worst_lag_m, (reference_at(m, t_s).T_base_ref.p - p_m).norm());
  }

  RecordProperty("worst_lag_m", std::to_string(worst_lag_m));
  RecordProperty("final_error_m", std::to_string((p_m - end_m()).norm()));
  EXPECT_LT(worst_lag_m, 0.015);
  EXPECT_LT((p_m - end_m()).norm(), 2e-4);
}

TEST(OperatorDeadman, TimelineAndDinBits) {
  OperatorScript s = two_point_script(Interpolation::kLinear);
  s.deadman_held = {DeadmanInterval{0.5, 2.0}, DeadmanInterval{3.0, 4.0}};
  const OperatorModel m = make_operator_model(s);
  EXPECT_FALSE(deadman_held(m, 0.0));
  EXPECT_TRUE(deadman_held(m, 0.5));  // [begin, end)
  EXPECT_TRUE(deadman_held(m, 1.999));
  EXPECT_FALSE(deadman_held(m, 2.0));
  EXPECT_TRUE(deadman_held(m, 3.5));
  EXPECT_FALSE(deadman_held(m, 4.0));
  EXPECT_EQ(operator_din(m, 1.0), wire::kDinDeadmanHeld);
  EXPECT_EQ(operator_din(m, 2.5), 0U);
}

}  // namespace
}  // namespace haptos::hand
