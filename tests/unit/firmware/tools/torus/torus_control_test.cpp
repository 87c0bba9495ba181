// The torus controller's law on the PUMA 560 in fixed point (seed 000 eq. 4.19-4.21, 5.7): with
// the handle δ off the surface the constraint pushes it back with K δ along n and nothing along
// the surface; sliding along the surface is free (no tangential force), leaving it is damped
// (D v along n); a bias generalized force Q reaches the virtual joints as J_Eᵀ f = Q; the wire
// parameters are checked. The geometry is placed around the handle of a fixed pose, so each case
// knows its closest point exactly.
// Tolerances: the error E - R is exact to 1e-7 m (torus_geometry_test), times K = 16000 N/m:
// 2e-3 N; velocities from q̇ in Q24 (6e-8 rad/s) times J: 1e-7 m/s, times D: 1e-5 N; S's 5e-8.
// Bound 5e-3 N on forces, 1e-3 N·m/rad on the bias's generalized force.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/torus/torus.hpp"
#include "haptos/tools/torus/torus_tool.hpp"

namespace haptos::tools::torus {
namespace {

constexpr double kForceTol_N = 5e-3;
constexpr double kBiasTol = 1e-3;
constexpr std::uint32_t kRate_Hz = 1000;
constexpr double kQ0_rad[6] = {0.55, 0.02, -0.12, -0.48, -1.13, 0.03};
constexpr double kTheta1 = 0.2;
constexpr double kTheta2 = -0.3;

struct Case {
  runtime::EstimatorData est{};
  robot::RobotData rd{};
  runtime::ToolInput in{};
  TorusParams params = torus_default_params();
  TorusControlMemory memory{};
  double n[3]{};
  double t1[3]{};
  double t2[3]{};

  // The torus placed so that the handle is at E(θ) + δ n(θ).
  explicit Case(double delta_m) {
    const robot::RobotModel& m = robot::models::kPuma560;
    for (std::size_t j = 0; j < 6; ++j) {
      est.q_rad[j] = robot::QJointPos::from_double(kQ0_rad[j]);
      rd.q[j] = est.q_rad[j];
    }
    robot::forward_kinematics(m, rd);
    robot::jacobians(m, rd);
    robot::gravity_torque(m, rd);
    in.state = &est;
    in.robot = &m;
    in.robot_data = &rd;
    in.rate_Hz = kRate_Hz;
    in.torque_on = true;
    const double L1 = params.geometry.L1_m.to_double();
    const double L2 = params.geometry.L2_m.to_double();
    const double s1 = std::sin(kTheta1);
    const double c1 = std::cos(kTheta1);
    const double s2 = std::sin(kTheta2);
    const double c2 = std::cos(kTheta2);
    const double r = L1 + L2 * c2;
    const double e_rel[3] = {s1 * r, -L2 * s2, c1 * r};
    const double nn[3] = {s1 * c2, -s2, c1 * c2};
    const double tt1[3] = {c1, 0.0, -s1};
    const double tt2[3] = {s1 * s2, c2, c1 * s2};
    for (std::size_t a = 0; a < 3; ++a) {
      n[a] = nn[a];
      t1[a] = tt1[a];
      t2[a] = tt2[a];
      params.geometry.C_m[a] =
          QPos::from_double(rd.T_base_tool.p_m[a].to_double() - e_rel[a] - delta_m * nn[a]);
    }
  }

  // q̇ with handle twist (v, ω): solves J q̇ = [v; ω] by Gaussian elimination (partial pivoting).
  void set_twist(const std::array<double, 6>& twist) {
    double A[6][7];
    for (std::size_t r = 0; r < 6; ++r) {
      for (std::size_t c = 0; c < 6; ++c) {
        A[r][c] = rd.J_base_tool(r, c).to_double();
      }
      A[r][6] = twist[r];
    }
    for (std::size_t k = 0; k < 6; ++k) {
      std::size_t p = k;
      for (std::size_t r = k + 1; r < 6; ++r) {
        p = std::fabs(A[r][k]) > std::fabs(A[p][k]) ? r : p;
      }
      for (std::size_t c = 0; c < 7; ++c) {
        std::swap(A[k][c], A[p][c]);
      }
      for (std::size_t r = 0; r < 6; ++r) {
        if (r != k) {
          const double f = A[r][k] / A[k][k];
          for (std::size_t c = k; c < 7; ++c) {
            A[r][c] -= f * A[k][c];
          }
        }
      }
    }
    for (std::size_t j = 0; j < 6; ++j) {
      est.qd_rad_per_s[j] = robot::QJointVel::from_double(A[j][6] / A[j][j]);
    }
  }

  TorusControlOut run(const TorusBias& bias = {}) {
    TorusControlOut out;
    runtime::JointArray<QTorque> tau{};
    torus_control(params, in, memory, bias, out, tau);
    return out;
  }
};

TEST(TorusControl, OffTheSurfaceTheSpringPushesBackAlongTheNormalOnly) {
  for (const double delta : {-0.004, -0.001, 0.0, 0.002, 0.006}) {
    Case c(delta);
    const TorusControlOut out = c.run();
    EXPECT_EQ(out.closest.flags, 0U);
    EXPECT_NEAR(out.closest.theta.theta1_rad.to_double(), kTheta1, 1e-6);
    EXPECT_NEAR(out.closest.theta.theta2_rad.to_double(), kTheta2, 1e-6);
    EXPECT_NEAR(out.closest.distance_m.to_double(), delta, 1e-6);
    const double K = c.params.stiffness_N_per_m.to_double();
    EXPECT_NEAR(out.force_normal_N.to_double(), -K * delta, kForceTol_N) << "delta " << delta;
    EXPECT_NEAR(out.force_tangential_N.to_double(), 0.0, kForceTol_N);
  }
}

TEST(TorusControl, SlidingIsFreeLeavingIsDamped) {
  constexpr double kSpeed_m_per_s = 0.1;
  Case c(0.0);
  (void)c.run();  // selection
  std::array<double, 6> twist{};
  for (std::size_t a = 0; a < 3; ++a) {
    twist[a] = kSpeed_m_per_s * (0.6 * c.t1[a] + 0.8 * c.t2[a]);
  }
  c.set_twist(twist);
  TorusControlOut out = c.run();
  EXPECT_NEAR(out.force_tangential_N.to_double(), 0.0, kForceTol_N);
  EXPECT_NEAR(out.force_normal_N.to_double(), 0.0, kForceTol_N);
  // The closest point moves with the handle: θ̇ = (v·t1 / r, -v·t2 / L2).
  const double r = c.params.geometry.L1_m.to_double() +
                   c.params.geometry.L2_m.to_double() * std::cos(kTheta2);
  EXPECT_NEAR(out.theta_rate_rad_per_s[0].to_double(), 0.06 / r, 1e-5);
  EXPECT_NEAR(out.theta_rate_rad_per_s[1].to_double(), -0.08 / c.params.geometry.L2_m.to_double(),
              1e-5);
  for (std::size_t a = 0; a < 3; ++a) {
    twist[a] = kSpeed_m_per_s * c.n[a];
  }
  c.set_twist(twist);
  out = c.run();
  EXPECT_NEAR(out.force_normal_N.to_double(),
              -c.params.damping_N_s_per_m.to_double() * kSpeed_m_per_s, kForceTol_N);
  EXPECT_NEAR(out.force_tangential_N.to_double(), 0.0, kForceTol_N);
}

TEST(TorusControl, BiasReachesTheVirtualJoints) {
  Case c(0.0);
  TorusBias bias;
  bias.Q_theta_Nm_per_rad[0] = QForce::from_double(1.5);
  bias.Q_theta_Nm_per_rad[1] = QForce::from_double(-0.4);
  const TorusControlOut out = c.run(bias);
  // J_Eᵀ f = Q with J_E = [r t1, -L2 t2] (eq. 4.18).
  double q1 = 0.0;
  double q2 = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    q1 += out.desired.J_E(a, 0).to_double() * out.force_base_N[a].to_double();
    q2 += out.desired.J_E(a, 1).to_double() * out.force_base_N[a].to_double();
  }
  EXPECT_NEAR(q1, 1.5, kBiasTol);
  EXPECT_NEAR(q2, -0.4, kBiasTol);
  EXPECT_NEAR(out.force_normal_N.to_double(), 0.0, kForceTol_N);
  // A replaced desired point pulls toward E(θ_d): here 10 mm along t1's arc.
  Case d(0.0);
  TorusBias push;
  push.replace_desired = true;
  const double r = d.params.geometry.L1_m.to_double() +
                   d.params.geometry.L2_m.to_double() * std::cos(kTheta2);
  push.theta_desired = TorusAngles{QTheta::from_double(kTheta1 + 0.01 / r), QTheta::from_double(kTheta2)};
  const TorusControlOut pulled = d.run(push);
  EXPECT_GT(pulled.force_t_N[0].to_double(), 0.0);
  EXPECT_NEAR(pulled.error_m[0].to_double() * d.t1[0] + pulled.error_m[2].to_double() * d.t1[2],
              0.01, 1e-4);
}

// The tangential force loop: with a healthy F/T sensor reading the hand force f (sensor axes in
// the estimate) the tool adds G (|f_t| - f_db) f_t / |f_t| along t1, t2 (torus.hpp) and exactly
// J_linᵀ of that force to the joints (compensation off here so only the tool's torque differs);
// the constraint's own force words are unchanged; without the sensor, or at gain 0, nothing.
TEST(TorusControl, ForceLoopAddsTheAmplifiedTangentialHandForce) {
  constexpr double kF_t1_N = 1.2;  // |f_t| = 1.5 N: G (|f_t| - f_db) = 25 N, below the cap
  constexpr double kF_t2_N = -0.9;
  constexpr double kF_n_N = 5.0;
  Case c(0.0);
  c.params.compensation = Compensation{0, 0, 0};
  const auto& R = c.rd.T_base_sensor.R;
  double f_base[3];
  for (std::size_t a = 0; a < 3; ++a) {
    f_base[a] = kF_t1_N * c.t1[a] + kF_t2_N * c.t2[a] + kF_n_N * c.n[a];
  }
  for (std::size_t a = 0; a < 3; ++a) {
    double f_s = 0.0;
    for (std::size_t b = 0; b < 3; ++b) {
      f_s += R(b, a).to_double() * f_base[b];  // Rᵀ f: base to sensor axes
    }
    c.est.force_N[a] = safety::QForceN::from_double(f_s);
  }
  const auto torques = [&c](wire::FtStatus status, TorusControlOut& out) {
    c.in.ft_status = status;
    c.memory = TorusControlMemory{};
    runtime::JointArray<QTorque> tau{};
    torus_control(c.params, c.in, c.memory, TorusBias{}, out, tau);
    return tau;
  };
  TorusControlOut off;
  TorusControlOut on;
  const runtime::JointArray<QTorque> tau_off = torques(wire::FtStatus::kAbsent, off);
  const runtime::JointArray<QTorque> tau_on = torques(wire::FtStatus::kOk, on);
  EXPECT_EQ(off.assist_t_N[0].raw, 0);
  EXPECT_EQ(off.assist_t_N[1].raw, 0);
  const double G = c.params.force_gain.to_double();
  const double f_t = std::hypot(kF_t1_N, kF_t2_N);
  const double scale = G * (f_t - kForceDeadband_N) / f_t;
  EXPECT_NEAR(on.assist_t_N[0].to_double(), scale * kF_t1_N, kForceTol_N);
  EXPECT_NEAR(on.assist_t_N[1].to_double(), scale * kF_t2_N, kForceTol_N);
  EXPECT_NEAR(on.force_tangential_N.to_double(), off.force_tangential_N.to_double(), 1e-9);
  for (std::size_t j = 0; j < 6; ++j) {
    double expect = 0.0;
    for (std::size_t a = 0; a < 3; ++a) {
      expect += c.rd.J_base_tool(a, j).to_double() *
                (on.assist_t_N[0].to_double() * c.t1[a] + on.assist_t_N[1].to_double() * c.t2[a]);
    }
    EXPECT_NEAR(tau_on[j].to_double() - tau_off[j].to_double(), expect, kForceTol_N) << "joint " << j;
  }
  c.params.force_gain = QGain::zero();
  TorusControlOut zero_gain;
  (void)torques(wire::FtStatus::kOk, zero_gain);
  EXPECT_EQ(zero_gain.assist_t_N[0].raw, 0);
  EXPECT_EQ(zero_gain.assist_t_N[1].raw, 0);
}

TEST(TorusTool, WireParametersAreChecked) {
  runtime::ToolState state;
  runtime::reset_tool_state(kTorusTool, state);
  EXPECT_TRUE(torus_params_ok(state.params, kRate_Hz));
  EXPECT_TRUE(torus_params_ok(state.params, 4 * kRate_Hz));
  // A tube as wide as the centre circle is refused, and so is a damping below K T / 2.
  EXPECT_FALSE(runtime::set_tool_param(kTorusTool, state, kParamTorusL2_mm, kTorusL1Default_mm,
                                       kRate_Hz));
  EXPECT_FALSE(runtime::set_tool_param(kTorusTool, state, kParamTorusDamping_N_s_per_m,
                                       kTorusStiffnessDefault_N_per_m / (2 * 1000), kRate_Hz));
  EXPECT_TRUE(runtime::set_tool_param(kTorusTool, state, kParamTorusL1_mm, 300, kRate_Hz));
  const TorusParams p = torus_params(state.params);
  EXPECT_NEAR(p.geometry.L1_m.to_double(), 0.3, 1e-8);
  EXPECT_NEAR(p.geometry.C_m[0].to_double(), kTorusCentreDefaultX_mm * 1e-3, 1e-8);
  EXPECT_NEAR(p.orient_kp_Nm_per_rad.to_double(), kTorusOrientKpDefault_mNm_per_rad * 1e-3, 1e-4);
  EXPECT_TRUE(runtime::set_tool_param(kTorusTool, state, kParamTorusForceGain_permille, 5000,
                                      kRate_Hz));
  EXPECT_TRUE(runtime::set_tool_param(kTorusTool, state, kParamTorusForceMax_mN, 12000, kRate_Hz));
  EXPECT_FALSE(runtime::set_tool_param(kTorusTool, state, kParamTorusForceGain_permille,
                                       kTorusForceGainMax_permille + 1, kRate_Hz));
  const TorusParams pf = torus_params(state.params);
  EXPECT_NEAR(pf.force_gain.to_double(), 5.0, 1e-4);
  EXPECT_NEAR(pf.force_max_N.to_double(), 12.0, 1e-4);
  // The tool writes its state words: θ in µrad.
  Case c(0.003);
  runtime::ToolState st;
  runtime::reset_tool_state(kTorusTool, st);
  for (std::size_t a = 0; a < 3; ++a) {
    st.params[kCompensationParams + 4 + a] =
        static_cast<std::int32_t>(std::lround(c.params.geometry.C_m[a].to_double() * 1e3));
  }
  runtime::JointArray<QTorque> tau{};
  torus_tool_step(c.in, st, tau);
  EXPECT_NEAR(st.words[kTorusStateTheta1_urad] * 1e-6, kTheta1, 2e-3);  // C rounded to 1 mm
  EXPECT_NEAR(st.words[kTorusStateDistance_um] * 1e-6, 0.003, 1.5e-3);
  EXPECT_LT(st.words[kTorusStateForceNormal_mN], 0);
}

}  // namespace
}  // namespace haptos::tools::torus
