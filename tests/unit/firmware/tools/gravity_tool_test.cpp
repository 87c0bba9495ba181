// The gravity tool against the double twin: τ = s_g g(q) + s_f (B q̇ + Tc(q̇) min(1, |q̇|/v_s))
// (no hand force in the random states; the F/T-directed part at rest has its own test below),
// g and the friction coefficients from sim/model (URDF + drive file), over random states within
// each robot's joint and velocity limits. Bound: issue 3's gravity bound of the robot (0.01 N·m
// PUMA and UR5e, 1e-4 N·m PHANToM; the firmware's g(q) meets it, tests/unit/firmware/robot) plus
// the friction path's rounding (Q24 coefficients and velocities, two Q19 products: < 1e-5 N·m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>

#include "haptos/model/drive_torques.hpp"
#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/tools/gravity_tool.hpp"
#include "tool_twin_support.hpp"

namespace haptos::tools {
namespace {

constexpr int kStates = 2000;
constexpr std::uint64_t kSeed = 20240603;
constexpr std::uint32_t kRate_Hz = 1000;
constexpr double kFrictionRoundingTol_Nm = 1e-5;
constexpr double kPermilleToFraction = 1e-3;
constexpr double kMicro = 1e-6;

struct Case {
  const char* name;
  const robot::RobotModel* model;
  double gravity_bound_Nm;
};

// How GoogleTest names a case in its messages.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class GravityTool : public ::testing::TestWithParam<Case> {};

// The twin's expected torque of one state with the tool's parameters.
model::JointVector expected_torque(const model::RobotModelD& twin, const model::JointVector& q,
                                   const model::JointVector& qd, const Compensation& c) {
  model::RobotDataD d = model::make_data(twin);
  const model::JointVector g = model::gravity_torque(twin, d, q);
  const double band = c.coulomb_band_urad_per_s * kMicro;
  model::JointVector tau(twin.n_joints);
  for (int j = 0; j < twin.n_joints; ++j) {
    const model::DriveD& drive = twin.drives[static_cast<std::size_t>(j)];
    const double level = qd[j] > 0 ? drive.coulomb_pos_Nm : (qd[j] < 0 ? drive.coulomb_neg_Nm : 0.0);
    const double friction = drive.viscous_Nm_s_per_rad * qd[j] + level * std::min(1.0, std::fabs(qd[j]) / band);
    tau[j] = c.gravity_permille * kPermilleToFraction * g[j] +
             c.friction_permille * kPermilleToFraction * friction;
  }
  return tau;
}

void check_states(const Case& c, const Compensation& comp, double speed_scale) {
  const model::RobotModelD twin = testing::load_twin(c.name);
  ASSERT_EQ(static_cast<std::size_t>(twin.n_joints), c.model->n_joints);
  std::mt19937_64 rng(kSeed);
  runtime::ToolState state;
  reset_tool_state(kGravityTool, state);
  state.params[0] = comp.gravity_permille;
  state.params[1] = comp.friction_permille;
  state.params[2] = comp.coulomb_band_urad_per_s;
  double worst_Nm = 0.0;
  for (int k = 0; k < kStates; ++k) {
    model::JointVector q;
    model::JointVector qd;
    testing::random_state(twin, rng, q, qd);
    qd *= speed_scale;
    testing::FixedState s = testing::fixed_state(*c.model, q, qd);
    runtime::JointArray<runtime::QTorque> tau{};
    gravity_tool_step(s.input(*c.model, kRate_Hz), state, tau);
    const model::JointVector ref = expected_torque(twin, q, qd, comp);
    for (int j = 0; j < twin.n_joints; ++j) {
      const double err = std::fabs(tau[static_cast<std::size_t>(j)].to_double() - ref[j]);
      worst_Nm = std::max(worst_Nm, err);
      ASSERT_LE(err, c.gravity_bound_Nm + kFrictionRoundingTol_Nm)
          << c.name << " state " << k << " joint " << j;
    }
  }
  std::printf("[ measured ] %s gravity tool worst |τ - twin| = %.3g N·m over %d states\n", c.name,
              worst_Nm, kStates);
}

TEST_P(GravityTool, DefaultsMatchTheTwinOverRandomStates) {
  check_states(GetParam(), Compensation{}, 1.0);
}

TEST_P(GravityTool, SlowStatesInsideTheCoulombBandMatchTheRamp) {
  // |q̇| below 0.05 rad/s: every joint inside the smoothing band.
  constexpr double kSlow = 0.02;
  check_states(GetParam(), Compensation{kPermille, kPermille, kCoulombBandDefault_urad_per_s}, kSlow);
}

TEST_P(GravityTool, ScalesApply) {
  check_states(GetParam(), Compensation{500, 250, kCoulombBandMax_urad_per_s}, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Robots, GravityTool,
                         ::testing::Values(Case{"puma560", &robot::models::kPuma560, 0.01},
                                           Case{"ur5e", &robot::models::kUr5e, 0.01},
                                           Case{"phantom10a", &robot::models::kPhantom10a, 1e-4}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

// The compensation is continuous through q̇ = 0 (no chatter): its jump across ±ε is at most the
// ramp's slope, |Tc| 2ε / v_s, plus the viscous 2 B ε, plus rounding.
TEST(GravityToolFriction, ContinuousThroughZeroVelocity) {
  const robot::RobotModel& m = robot::models::kPuma560;
  constexpr double kEps_rad_per_s = 1e-4;
  constexpr double kBand_rad_per_s = kCoulombBandDefault_urad_per_s * kMicro;
  for (std::size_t j = 0; j < m.n_joints; ++j) {
    const robot::DriveModel& d = m.drives[j];
    const QTorque up = friction_compensation(d, runtime::QJointVel::from_double(kEps_rad_per_s),
                                             kCoulombBandDefault_urad_per_s);
    const QTorque down = friction_compensation(d, runtime::QJointVel::from_double(-kEps_rad_per_s),
                                               kCoulombBandDefault_urad_per_s);
    const double coulomb = std::max(d.coulomb_pos_Nm.to_double(), -d.coulomb_neg_Nm.to_double());
    const double bound = coulomb * 2.0 * kEps_rad_per_s / kBand_rad_per_s +
                         2.0 * d.viscous_Nm_s_per_rad.to_double() * kEps_rad_per_s +
                         kFrictionRoundingTol_Nm;
    EXPECT_LE(std::fabs(up.to_double() - down.to_double()), bound) << "joint " << j;
    EXPECT_GT(coulomb, 0.0) << "the PUMA drive file has Coulomb friction on joint " << j;
  }
}

// Seed 000 (abstract): the user's measured force predicts the direction of motion. At rest
// (q̇ = 0) with a sensed hand force f (sensor axes) the compensation is the Coulomb level in the
// direction of (J_linᵀ R_base_sensor f)_j, full once that torque exceeds a hundredth of the level; with the
// sensor not kOk it is zero (the arm keeps its stiction). Reference: friction_twin in double from
// the firmware's own J and R, so the bound is the rounding of the Q16 force through Q28 J and the
// Q19 products (1e-4 N·m); joints whose drive torque lies within 10 % of the band edge are skipped
// (there the ramp's slope amplifies that rounding).
TEST(GravityToolFriction, HandForceDirectsCoulombAtRest) {
  constexpr double kBound_Nm = 1e-4;
  constexpr double kEdgeMargin = 0.1;
  constexpr double kDriveBandFraction = 0.01;
  const robot::RobotModel& m = robot::models::kPuma560;
  ASSERT_TRUE(m.has_ft_sensor);
  model::JointVector q(6);
  q << 0.0, -0.5, 0.5, 0.0, 0.3, 0.0;  // the HIL scenarios' start pose
  const model::JointVector qd = model::JointVector::Zero(6);
  const double f_sensor_N[3] = {5.0, -1.0, -3.0};
  testing::FixedState fs = testing::fixed_state(m, q, qd);
  for (std::size_t a = 0; a < 3; ++a) {
    fs.est.force_N[a] = safety::QForceN::from_double(f_sensor_N[a]);
  }
  runtime::ToolState state;
  reset_tool_state(kGravityTool, state);
  const double s_f = kFrictionPermilleDefault * kPermilleToFraction;
  const double band = kCoulombBandDefault_urad_per_s * kMicro;
  int full_level = 0;
  for (const wire::FtStatus status : {wire::FtStatus::kOk, wire::FtStatus::kSaturated}) {
    runtime::ToolInput in = fs.input(m, kRate_Hz);
    in.ft_status = status;
    runtime::JointArray<runtime::QTorque> tau{};
    gravity_tool_step(in, state, tau);
    for (std::size_t j = 0; j < m.n_joints; ++j) {
      double tau_hand = 0.0;
      for (std::size_t a = 0; a < 3 && status == wire::FtStatus::kOk; ++a) {
        double f_base = 0.0;
        for (std::size_t b = 0; b < 3; ++b) {
          f_base += fs.rd.T_base_sensor.R(a, b).to_double() * f_sensor_N[b];
        }
        tau_hand += fs.rd.J_base_tool(a, j).to_double() * f_base;
      }
      const robot::DriveModel& d = m.drives[j];
      model::DriveD dr;
      dr.viscous_Nm_s_per_rad = d.viscous_Nm_s_per_rad.to_double();
      dr.coulomb_pos_Nm = d.coulomb_pos_Nm.to_double();
      dr.coulomb_neg_Nm = d.coulomb_neg_Nm.to_double();
      const double level = tau_hand > 0 ? dr.coulomb_pos_Nm : -dr.coulomb_neg_Nm;
      const double edge = std::fabs(level) * kDriveBandFraction;
      if (std::fabs(std::fabs(tau_hand) - edge) < kEdgeMargin * edge) {
        continue;
      }
      full_level += std::fabs(tau_hand) > edge ? 1 : 0;
      const double expected = fs.rd.tau_gravity_Nm[j].to_double() +
                              testing::friction_twin(dr, 0.0, band, tau_hand, s_f);
      EXPECT_NEAR(tau[j].to_double(), expected, kBound_Nm)
          << "joint " << j << " ft_status " << static_cast<int>(status) << " tau_hand " << tau_hand;
    }
  }
  EXPECT_GE(full_level, 3) << "the test force must drive several joints past the band";
}

// Without a robot the tool commands nothing (it cannot know g).
TEST(GravityToolFriction, NoRobotNoTorque) {
  runtime::EstimatorData est;
  runtime::ToolInput in;
  in.state = &est;
  runtime::ToolState state;
  reset_tool_state(kGravityTool, state);
  runtime::JointArray<runtime::QTorque> tau{};
  gravity_tool_step(in, state, tau);
  for (const QTorque t : tau) {
    EXPECT_EQ(t.raw, 0);
  }
}

}  // namespace
}  // namespace haptos::tools
