// The PHANToM tools' fixed-point kernels against their double twins (sim/twins/phantom) on random
// states of the PHANToM 1.0A inside its joint and velocity ranges: φ and its derivatives for the
// three shapes, the constrained Lagrangian (003 eq. 9), the surface torques (003 eq. 13, 14, 19),
// the circle's inverse kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "haptos/model/load_robot.hpp"
#include "haptos/robot/crba.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/jacobian_dot.hpp"
#include "haptos/robot/mass_inverse.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/constrained_lagrangian.hpp"
#include "haptos/tools/phantom/constraint.hpp"
#include "haptos/tools/phantom/surface.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"

namespace haptos::tools::phantom {
namespace {

namespace tw = twins::phantom;
constexpr int kStates = 300;
constexpr unsigned kSeed = 20260613;

struct Both {
  model::RobotModelD robot_d =
      model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) / "phantom10a.drive.toml");
  model::RobotDataD data_d = model::make_data(robot_d);
  const robot::RobotModel& robot = robot::models::kPhantom10a;
  robot::RobotData data{};
  model::JointVector q = model::JointVector::Zero(3);
  model::JointVector qd = model::JointVector::Zero(3);

  // A state in the working region: q within 0.6 of the joint-limit span around the middle, q̇ of
  // a brisk hand motion (|q̇| <= 3 rad/s: 0.4 m/s at the tip).
  void random_state(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const std::array<double, 3> centre = {0.0, 0.2, -0.2};
    const std::array<double, 3> half = {0.8, 0.6, 0.5};
    for (Eigen::Index j = 0; j < 3; ++j) {
      q[j] = centre[static_cast<std::size_t>(j)] + half[static_cast<std::size_t>(j)] * u(rng);
      qd[j] = 3.0 * u(rng);
      data.q[static_cast<std::size_t>(j)] = robot::QJointPos::from_double(q[j]);
      data.qd[static_cast<std::size_t>(j)] = robot::QJointVel::from_double(qd[j]);
    }
    robot::forward_kinematics(robot, data);
    robot::jacobians(robot, data);
    robot::jacobian_dot_qd(robot, data);
  }
};

ConstraintParams fixed_params(const tw::ConstraintD& c) {
  ConstraintParams p;
  p.shape = static_cast<Shape>(static_cast<int>(c.shape));
  p.level_m = QPos::from_double(c.level_m);
  for (Eigen::Index a = 0; a < 3; ++a) {
    p.normal[static_cast<std::size_t>(a)] = QUnit::from_double(c.normal.normalized()[a]);
    p.centre_m[static_cast<std::size_t>(a)] = QPos::from_double(c.centre_m[a]);
  }
  return p;
}

std::vector<tw::ConstraintD> shapes() {
  tw::ConstraintD seed;
  tw::ConstraintD plane;
  plane.shape = tw::Shape::kPlane;
  plane.normal = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  plane.level_m = -0.05;
  tw::ConstraintD sphere;
  sphere.shape = tw::Shape::kSphere;
  sphere.centre_m = Eigen::Vector3d(0.15, 0.02, -0.2);
  sphere.level_m = 0.04;
  return {seed, plane, sphere};
}

TEST(PhantomKernelsTwin, SeedPlaneIsTheHorizontalPlaneOfTheUrdfFrame) {
  // 003 §6.1's φ = l2 − l2 cos q3 + l1 sin q2 − y0 equals z + l2 − y0 of the model's tip (FK):
  // the seed's y axis is the base's z (shared/models/phantom10a.urdf).
  Both b;
  std::mt19937 rng(kSeed);
  for (int k = 0; k < kStates; ++k) {
    b.random_state(rng);
    const double z = b.data.T_base_tool.p_m[2].to_double();
    const double phi = seed_plane_phi(b.data.q, QPos::from_double(0.02)).to_double();
    // Two Q30 sines times l and the Q28 FK: a few 1e-9 m.
    ASSERT_NEAR(phi, z + kL2_m - 0.02, 2e-8) << k;
  }
}

TEST(PhantomKernelsTwin, ConstraintMatchesTwin) {
  Both b;
  std::mt19937 rng(kSeed);
  double worst_phi = 0.0;
  double worst_rate = 0.0;
  double worst_acc = 0.0;
  for (const tw::ConstraintD& c : shapes()) {
    for (int k = 0; k < kStates; ++k) {
      b.random_state(rng);
      const ConstraintEval e = evaluate_constraint(fixed_params(c), b.data);
      const tw::ConstraintEvalD d = tw::evaluate_constraint(b.robot_d, b.data_d, c, b.q, b.qd);
      worst_phi = std::max(worst_phi, std::abs(e.phi_m.to_double() - d.phi_m));
      worst_rate =
          std::max(worst_rate, std::abs(e.phi_dot_m_per_s.to_double() - d.phi_dot_m_per_s));
      worst_acc = std::max(worst_acc,
                           std::abs(e.Jdot_phi_qd_m_per_s2.to_double() - d.Jdot_phi_qd_m_per_s2));
      for (std::size_t j = 0; j < 3; ++j) {
        ASSERT_NEAR(e.J_phi[j].to_double(), d.J_phi[static_cast<Eigen::Index>(j)], 1e-7);
      }
    }
  }
  // φ: FK's Q28 chain (a few LSB) plus the Q30 normal: 1e-7 m. φ̇: J_φ (1e-7 m/rad) × |q̇| <= 3:
  // 1e-6 m/s. J̇_φ q̇: the robot library's J̇ q̇ in Q17 (7.6e-6 m/s² LSB) and the Q16 result:
  // 1e-4 m/s² (against values of up to ~2 m/s²).
  EXPECT_LT(worst_phi, 1e-7);
  EXPECT_LT(worst_rate, 1e-6);
  EXPECT_LT(worst_acc, 1e-4);
  RecordProperty("worst_phi_m", std::to_string(worst_phi));
  RecordProperty("worst_Jdot_phi_qd", std::to_string(worst_acc));
}

TEST(PhantomKernelsTwin, ConstrainedLagrangianMatchesTwin) {
  Both b;
  std::mt19937 rng(kSeed + 1);
  std::uniform_real_distribution<double> depth(-0.01, 0.002);
  double worst_rel = 0.0;
  for (const tw::ConstraintD& c : shapes()) {
    for (const tw::ObjectKind kind : {tw::ObjectKind::kStatic, tw::ObjectKind::kDynamic}) {
      for (int k = 0; k < kStates; ++k) {
        b.random_state(rng);
        tw::ObjectD obj;
        obj.kind = kind;
        obj.m_kg = 0.05;
        obj.k_N_per_m = kind == tw::ObjectKind::kStatic ? 800.0 : 60.0;
        obj.b_N_s_per_m = kind == tw::ObjectKind::kStatic ? 2.0 : 0.3;
        // The hold lead T / 2 at 1 kHz (constrained_lagrangian.hpp), dynamic objects only.
        obj.lead_s = 0.0005;
        robot::crba(b.robot, b.data);
        ASSERT_EQ(robot::mass_factor(b.robot, b.data), fx::SolveStatus::kOk);
        robot::velocity_torque(b.robot, b.data);
        ConstraintEval e = evaluate_constraint(fixed_params(c), b.data);
        tw::ConstraintEvalD d = tw::evaluate_constraint(b.robot_d, b.data_d, c, b.q, b.qd);
        // A penetration in the contact's range; the same in both.
        const double phi = depth(rng);
        e.phi_m = QPos::from_double(phi);
        d.phi_m = e.phi_m.to_double();
        ObjectParams o;
        o.kind = static_cast<ObjectKind>(static_cast<int>(kind));
        o.m_kg = QObjectMass::from_double(obj.m_kg);
        o.k_N_per_m = QObjectGain::from_double(obj.k_N_per_m);
        o.b_N_s_per_m = QObjectGain::from_double(obj.b_N_s_per_m);
        o.lead_s = QLead::from_double(obj.lead_s);
        const ContactForce f = constrained_lagrangian(b.robot, b.data, e, o);
        const tw::ContactForceD g =
            tw::constrained_lagrangian(b.robot_d, b.data_d, d, obj, b.q, b.qd);
        ASSERT_TRUE(f.ok);
        const double scale = std::max(std::abs(g.lambda_N), 0.1);
        worst_rel = std::max(worst_rel, std::abs(f.lambda_N.to_double() - g.lambda_N) / scale);
        // The generated model's link inertias in Q26 (the smallest, 1.6e-5 kg·m², keeps 1100 LSB:
        // 5e-4 relative) bound the mass matrix's agreement with the URDF's doubles.
        ASSERT_NEAR(f.m_normal_kg.to_double(), g.m_normal_kg, 5e-4 * g.m_normal_kg);
        for (std::size_t j = 0; j < 3; ++j) {
          ASSERT_NEAR(f.tau_Nm[j].to_double(), g.tau_Nm[static_cast<Eigen::Index>(j)],
                      1e-3 * scale);
        }
      }
    }
  }
  // λ relative to max(|λ|, 0.1 N): the mass matrix in Q24 (6e-8 kg·m² of ~2e-3: 3e-5 relative),
  // the LDLᵀ solve in block floating point, J̇_φ q̇ to 1e-4 m/s² times m_n ~0.05 kg: 1e-3.
  EXPECT_LT(worst_rel, 1e-3);
  RecordProperty("worst_lambda_rel", std::to_string(worst_rel));
}

TEST(PhantomKernelsTwin, SurfaceTorquesMatchTwin) {
  Both b;
  std::mt19937 rng(kSeed + 2);
  constexpr std::uint32_t kRate_Hz = 1000;
  double worst = 0.0;
  double worst_t = 0.0;
  for (std::size_t preset = 2; preset <= 3; ++preset) {
    for (const RoughnessLoad load : {RoughnessLoad::kScripted, RoughnessLoad::kNormalForce}) {
      const SurfaceParams s = surface_params(kSurfacePresets[preset], -1, load, kRate_Hz);
      tw::SurfaceD sd;
      sd.amp_Nm = kSurfacePresets[preset].amp_mNm / 1e3;
      sd.f_Hz = kSurfacePresets[preset].f_mHz / 1e3;
      sd.mu = kSurfacePresets[preset].mu_ppm / 1e6;
      sd.R_N = kSurfacePresets[preset].R_mN / 1e3;
      sd.fR_Hz = kSurfacePresets[preset].fR_mHz / 1e3;
      sd.load_from_normal_force = load == RoughnessLoad::kNormalForce;
      SurfacePhase phase;
      for (int k = 0; k < kStates; ++k) {
        advance(s, phase);
        b.random_state(rng);
        const tw::ConstraintD c;
        const ConstraintEval e = evaluate_constraint(fixed_params(c), b.data);
        const tw::ConstraintEvalD d = tw::evaluate_constraint(b.robot_d, b.data_d, c, b.q, b.qd);
        const double lambda = 2.0;
        const SurfaceTorque st = surface_torque(s, phase, e, b.data, QForce::from_double(lambda));
        const tw::SurfaceTorqueD sd_t =
            tw::surface_torque(sd, (k + 1) * 1e-3, d, b.data_d, b.qd, lambda);
        ASSERT_NEAR(st.texture_Nm.to_double(), sd_t.texture_Nm, 1e-5) << k;
        // R = 50 N times a direction cosine resolved to 1e-4 relative in Q30 (its small values
        // near q3 = 0): 5e-4 N.
        ASSERT_NEAR(st.load_N.to_double(), sd_t.load_N, 5e-4) << k;
        // |f_T| = μ·load·|Ẋ_t|: μ·load in Q16 (7.6e-6 N·s/m) plus μ times the load's 5e-4 N, on
        // tip speeds under 1 m/s, and three Q19 components: 2e-5 N. (Session 5's sqrt(norm_sq)
        // squared in Q19 and erred by up to 1 mN below 1 mN.)
        worst_t = std::max(worst_t, std::abs(st.tangential_N.to_double() - sd_t.tangential_N));
        for (std::size_t j = 0; j < 3; ++j) {
          worst = std::max(worst, std::abs(st.tau_Nm[j].to_double() -
                                           sd_t.tau_Nm[static_cast<Eigen::Index>(j)]));
        }
      }
    }
  }
  // The phase accumulator in Q30 turns drifts < 1e-9 turn per step; sines in Q30; torques Q19
  // (1.9e-6): below 2e-5 N·m on values up to 0.3 N·m.
  EXPECT_LT(worst, 2e-5);
  EXPECT_LT(worst_t, 2e-5);
  RecordProperty("worst_surface_torque_Nm", std::to_string(worst));
  RecordProperty("worst_tangential_N", std::to_string(worst_t));
}

TEST(PhantomKernelsTwin, CircleInverseKinematicsMatchesTwinAndFk) {
  double worst_q = 0.0;
  double worst_p = 0.0;
  for (int k = 0; k < kStates; ++k) {
    const double phase = k / static_cast<double>(kStates);
    const fx::Vec<3, QPos> p =
        circle_point_m(QPos::from_double(kCircleRadius_m), fx::Q<30>::from_double(phase));
    const Eigen::Vector3d pd = tw::circle_point_m(kCircleRadius_m, phase);
    JointArray<QJointPos> q{};
    Eigen::Vector3d qd_twin;
    ASSERT_TRUE(phantom_ik(p, q));
    ASSERT_TRUE(tw::phantom_ik(pd, qd_twin));
    const Eigen::Vector3d tip = tw::phantom_fk(qd_twin);
    worst_p = std::max(worst_p, (tip - pd).norm());
    for (std::size_t j = 0; j < 3; ++j) {
      worst_q =
          std::max(worst_q, std::abs(q[j].to_double() - qd_twin[static_cast<Eigen::Index>(j)]));
    }
  }
  // atan2 to Q28 and a sqrt near γ's small angles: the worst is at D close to 2l, not on this
  // circle (D/2l <= 0.73): 1e-6 rad (0.14 µm at the tip).
  EXPECT_LT(worst_q, 1e-6);
  EXPECT_LT(worst_p, 1e-12);
  RecordProperty("worst_ik_rad", std::to_string(worst_q));
}

}  // namespace
}  // namespace haptos::tools::phantom
