// The dumbbell tool's computed-torque law (dumbbell_tool.hpp, seed 000 eq. 4.1-4.8) on the
// PUMA 560 against the double-precision robot twin (sim/model):
// 1. The torque of one cycle equals the double law at random states, targets and hand wrenches:
//      τ = M q̈_ref + C q̇ + armature - Jᵀ F_hand + g + friction(q̇_d),
//      q̈_ref = J⁺(ẍ_d + K_v ė + K_p e - J̇ q̇),  q̇_d = J⁺ [v_d; ω_d]
//    within 0.05 N·m. Where it comes from: the gravity tool's 0.01 N·m (issue 3) plus the RNEA of
//    M q̈ + C q̇ at |q̈| up to 60 rad/s² (issue 3's inverse-dynamics bound scaled: 0.02 N·m) plus the
//    DLS solve's relative 1e-6 of q̈ (solve.hpp) times |M| <= 4 kg·m² (0.0003 N·m) with margin 2x
//    for the hand wrench's rotation into tool axes (1e-9 relative).
// 2. Closed loop: the double plant (M q̈ + C q̇ + g + f = τ + Jᵀ F_hand) under the fixed-point law
//    follows a 5 cm circle at 0.5 Hz while the hand pushes 20 N and 1 N·m, with the tool's full
//    friction compensation (eq. 4.7 assumes f̂ = f): the error obeys ë + K_v ė + K_p e = 0
//    (eq. 4.8) but for what the law cannot cancel exactly — the Coulomb levels inside the
//    feed-forward's ramp at the desired joint speed (20 mrad/s, up to 25 N·m on joint 1) and the
//    one-period hold of τ. After five time constants of the PD it stays below 0.5 mm and 4 mrad
//    (measured: the position error below the 0.25 mm its Q24 square resolves, 0.59 mrad; with the
//    estimator-q̇ compensation of session 3 0.35 mm, 2.5 mrad, and with 80 % friction
//    compensation 0.81 mm).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "haptos/model/crba.hpp"
#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/model/jacobian_dot.hpp"
#include "haptos/model/rotation_error.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "tool_twin_support.hpp"

namespace haptos::tools::dumbbell {
namespace {

constexpr double kTorqueBound_Nm = 0.05;
constexpr double kTrackPosBound_m = 0.5e-3;
constexpr double kTrackRotBound_rad = 4e-3;
constexpr std::uint32_t kRate_Hz = 1000;
constexpr int kStates = 300;
constexpr std::uint64_t kSeed = 61;
constexpr double kDlsDamping = 0.002;  // dumbbell_tool.hpp's ρ
constexpr double kMicro = 1e-6;
constexpr double kDesiredCoulombBand_rad_per_s = kDesiredCoulombBand_urad_per_s * kMicro;
constexpr double kMilli = 1e-3;
constexpr double kTwoPi = 6.283185307179586;
// Far from the PUMA's singularities (the tool's box keeps it there): σ_min(J) above this.
constexpr double kSigmaMin = 0.1;

Eigen::Matrix3d rot_of(const fx::Rot3& R) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out(r, c) = R(static_cast<std::size_t>(r), static_cast<std::size_t>(c)).to_double();
    }
  }
  return out;
}

fx::Rot3 rot_from(const Eigen::Matrix3d& R) {
  fx::Rot3 out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out(static_cast<std::size_t>(r), static_cast<std::size_t>(c)) = fx::Q30::from_double(R(r, c));
    }
  }
  return out;
}

template <fx::QFormat QT>
robot::Vec3<QT> vec_from(const Eigen::Vector3d& v) {
  robot::Vec3<QT> out;
  for (int a = 0; a < 3; ++a) {
    out[static_cast<std::size_t>(a)] = QT::from_double(v(a));
  }
  return out;
}

// The double law of dumbbell_tool.hpp: torque of the whole arm.
struct DoubleTarget {
  model::PoseD T;
  Eigen::Vector3d v, w, a, alpha;
};

model::JointVector reference_torque(const model::RobotModelD& twin, const model::JointVector& q,
                                    const model::JointVector& qd, const DoubleTarget& t,
                                    const Eigen::Vector3d& f_hand, const Eigen::Vector3d& m_hand,
                                    double kp, double kv, double s_f) {
  model::RobotDataD d = model::make_data(twin);
  model::jacobians(twin, d, q);
  const model::Jacobian J = d.J_base_tool;
  const model::Vector6 jdqd = model::jacobian_dot_qd(twin, d, q, qd);
  model::Vector6 e;
  e.head<3>() = t.T.p - d.T_base_tool.p;
  e.tail<3>() = 2.0 * model::rotation_error(model::quaternion_from_rotation(t.T.R),
                                            model::quaternion_from_rotation(d.T_base_tool.R));
  model::Vector6 xd_dot;
  xd_dot << t.v, t.w;
  model::Vector6 xd_ddot;
  xd_ddot << t.a, t.alpha;
  const model::Vector6 rhs = xd_ddot + kv * (xd_dot - J * qd) + kp * e - jdqd;
  const Eigen::Matrix<double, 6, 6> JJt =
      J * J.transpose() + kDlsDamping * kDlsDamping * Eigen::Matrix<double, 6, 6>::Identity();
  const model::JointVector qdd = J.transpose() * JJt.ldlt().solve(rhs);
  model::DynamicsTerms terms;
  terms.gravity = false;
  terms.friction = false;
  model::JointVector tau = model::inverse_dynamics(twin, d, q, qd, qdd, terms);
  model::Vector6 F;
  F << f_hand, m_hand;
  tau -= J.transpose() * F;
  const model::JointVector grav = model::gravity_torque(twin, d, q);
  const model::JointVector drive_hand = J.topRows<3>().transpose() * f_hand;
  // The friction feed-forward at the desired joint speed q̇_d = J⁺ [v_d; ω_d].
  const model::JointVector qd_d = J.transpose() * JJt.ldlt().solve(xd_dot);
  for (int j = 0; j < twin.n_joints; ++j) {
    const model::DriveD& dr = twin.drives[static_cast<std::size_t>(j)];
    tau[j] += grav[j] + testing::friction_twin(dr, qd_d[j], kDesiredCoulombBand_rad_per_s,
                                               drive_hand[j] + tau[j], s_f);
  }
  return tau;
}

double sigma_min(const model::Jacobian& J) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  return svd.singularValues().minCoeff();
}

// Sets the sensor reading of the hand wrench (base axes, about the handle) the way the ATI sees it.
void set_sensor(const model::RobotDataD& d, const Eigen::Vector3d& f, const Eigen::Vector3d& m,
                runtime::EstimatorData& est) {
  const Eigen::Matrix3d R_sb = d.T_base_sensor.R.transpose();
  const Eigen::Vector3d m_s = m + (d.T_base_tool.p - d.T_base_sensor.p).cross(f);
  est.force_N = vec_from<safety::QForceN>(R_sb * f);
  est.torque_Nm = vec_from<safety::QMomentNm>(R_sb * m_s);
}

TEST(DumbbellControlTwin, TorqueMatchesDoubleLaw) {
  const robot::RobotModel& m = robot::models::kPuma560;
  const model::RobotModelD twin = testing::load_twin("puma560");
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Compensation c;
  const TrackingGains g = tracking_gains(kTrackingDefault_mHz);
  const double kp = g.kp_lin_per_s2.to_double();
  const double kv = g.kv_lin_per_s.to_double();
  double worst = 0.0;
  int tested = 0;
  for (int s = 0; s < kStates * 4 && tested < kStates; ++s) {
    model::JointVector q;
    model::JointVector qd;
    testing::random_state(twin, rng, q, qd);
    qd *= 0.2;  // a hand's pace
    model::RobotDataD d = model::make_data(twin);
    model::jacobians(twin, d, q);
    if (sigma_min(d.J_base_tool) < kSigmaMin) {
      continue;
    }
    ++tested;
    DoubleTarget t;
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    t.T.R = Eigen::AngleAxisd(0.05 * u(rng), axis).toRotationMatrix() * d.T_base_tool.R;
    t.T.R = rot_of(rot_from(t.T.R));  // the firmware sees the rounded rotation
    t.T.p = d.T_base_tool.p + 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    t.v = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    t.w = 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    t.a = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    t.alpha = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d f = 20.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d mh = 1.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const model::JointVector tau_ref =
        reference_torque(twin, q, qd, t, f, mh, kp, kv, kFrictionPermilleDefault * kMilli);

    testing::FixedState fs = testing::fixed_state(m, q, qd);
    set_sensor(d, f, mh, fs.est);
    runtime::ToolInput in = fs.input(m, kRate_Hz);
    in.ft_status = wire::FtStatus::kOk;
    in.torque_on = true;
    HandleTarget target;
    target.T_base_handle.R = rot_from(t.T.R);
    target.T_base_handle.p_m = vec_from<robot::QPos>(t.T.p);
    target.v_m_per_s = vec_from<robot::QVel>(t.v);
    target.w_rad_per_s = vec_from<robot::QVel>(t.w);
    target.a_m_per_s2 = vec_from<robot::QAcc>(t.a);
    target.alpha_rad_per_s2 = vec_from<robot::QAcc>(t.alpha);
    target.v_ff_m_per_s = target.v_m_per_s;
    target.w_ff_rad_per_s = target.w_rad_per_s;
    runtime::JointArray<runtime::QTorque> tau{};
    const TrackingError err = computed_torque(in, g, c, target, hand_wrench_base(in), tau);
    ASSERT_EQ(err.solve, fx::SolveStatus::kOk);
    for (int j = 0; j < twin.n_joints; ++j) {
      worst = std::max(worst, std::fabs(tau[static_cast<std::size_t>(j)].to_double() - tau_ref[j]));
    }
  }
  ASSERT_GT(tested, kStates / 2);
  RecordProperty("worst_torque_error_Nm", std::to_string(worst));
  std::printf("computed torque vs double law: worst %.3g N·m over %d states (bound %.3g)\n", worst,
              tested, kTorqueBound_Nm);
  EXPECT_LT(worst, kTorqueBound_Nm);
}

TEST(DumbbellControlTwin, ClosedLoopTracksMovingTargetUnderHandWrench) {
  const robot::RobotModel& m = robot::models::kPuma560;
  const model::RobotModelD twin = testing::load_twin("puma560");
  constexpr double kDuration_s = 2.0;
  constexpr double kSettle_s = 0.5;      // > 5 / ω_n = 0.13 s at 6 Hz
  constexpr int kSubsteps = 10;          // plant steps per servo period (semi-implicit Euler)
  constexpr double kCircle_m = 0.05;     // target: a 5 cm circle at 0.5 Hz in the x-y plane
  constexpr double kCircle_Hz = 0.5;
  const Eigen::Vector3d f_hand(20.0, -10.0, 5.0);
  const Eigen::Vector3d m_hand(0.0, 0.5, 1.0);
  const double dt = 1.0 / kRate_Hz;
  const TrackingGains g = tracking_gains(kTrackingDefault_mHz);
  Compensation c;
  c.friction_permille = kPermille;

  model::JointVector q(6);
  q << 0.0, -0.5, 0.5, 0.0, 0.8, 0.0;
  model::JointVector qd = model::JointVector::Zero(6);
  model::RobotDataD d = model::make_data(twin);
  model::jacobians(twin, d, q);
  const model::PoseD T0 = d.T_base_tool;
  double worst_p = 0.0;
  double worst_r = 0.0;
  for (int k = 0; k < static_cast<int>(kDuration_s * kRate_Hz); ++k) {
    const double t = k * dt;
    const double ph = kTwoPi * kCircle_Hz * t;
    const double om = kTwoPi * kCircle_Hz;
    HandleTarget target;
    target.T_base_handle.R = rot_from(T0.R);
    target.T_base_handle.p_m = vec_from<robot::QPos>(
        T0.p + kCircle_m * Eigen::Vector3d(std::cos(ph) - 1.0, std::sin(ph), 0.0));
    target.v_m_per_s =
        vec_from<robot::QVel>(kCircle_m * om * Eigen::Vector3d(-std::sin(ph), std::cos(ph), 0.0));
    target.a_m_per_s2 = vec_from<robot::QAcc>(-kCircle_m * om * om *
                                              Eigen::Vector3d(std::cos(ph), std::sin(ph), 0.0));
    target.v_ff_m_per_s = target.v_m_per_s;
    model::jacobians(twin, d, q);
    testing::FixedState fs = testing::fixed_state(m, q, qd);
    set_sensor(d, f_hand, m_hand, fs.est);
    runtime::ToolInput in = fs.input(m, kRate_Hz);
    in.ft_status = wire::FtStatus::kOk;
    in.torque_on = true;
    runtime::JointArray<runtime::QTorque> tau_fx{};
    const TrackingError err = computed_torque(in, g, c, target, hand_wrench_base(in), tau_fx);
    if (t >= kSettle_s) {
      worst_p = std::max(worst_p, std::sqrt(fx::norm_sq<fx::Q<24>>(err.e_p_m).to_double()));
      worst_r = std::max(worst_r, fx::norm(err.e_rot_rad).to_double());
    }
    model::JointVector tau(6);
    for (int j = 0; j < 6; ++j) {
      tau[j] = tau_fx[static_cast<std::size_t>(j)].to_double();
    }
    for (int s = 0; s < kSubsteps; ++s) {
      model::jacobians(twin, d, q);
      model::Vector6 F;
      F << f_hand, m_hand;
      const model::JointVector ext = d.J_base_tool.transpose() * F;
      const model::JointVector bias =
          model::inverse_dynamics(twin, d, q, qd, model::JointVector::Zero(6));
      const model::JointMatrix M = model::crba(twin, d, q);
      const model::JointVector qdd = M.ldlt().solve(tau + ext - bias);
      qd += qdd * (dt / kSubsteps);
      q += qd * (dt / kSubsteps);
    }
  }
  std::printf("closed loop: worst |e_p| %.3g mm, |e_rot| %.3g mrad after %.1f s\n", worst_p * 1e3,
              worst_r * 1e3, kSettle_s);
  EXPECT_LT(worst_p, kTrackPosBound_m);
  EXPECT_LT(worst_r, kTrackRotBound_rad);
}

}  // namespace
}  // namespace haptos::tools::dumbbell
