// Shared by the tools' twin tests: the fixed-point robot, the double twin of the same robot, and a
// ToolInput at a joint state (FK, Jacobians and g(q) computed as servo_step does).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "haptos/model/load_robot.hpp"
#include "haptos/model/robot_data.hpp"
#include "haptos/model/robot_model.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/runtime/tool.hpp"

namespace haptos::tools::testing {

inline model::RobotModelD load_twin(const std::string& robot) {
  return model::load_robot(std::string(HAPTOS_MODELS_DIR) + "/" + robot + ".drive.toml");
}

// The firmware side of one state: estimator data and robot data as servo_step leaves them.
struct FixedState {
  runtime::EstimatorData est{};
  robot::RobotData rd{};
  runtime::ToolInput input(const robot::RobotModel& m, std::uint32_t rate_Hz) {
    runtime::ToolInput in;
    in.state = &est;
    in.robot = &m;
    in.robot_data = &rd;
    in.rate_Hz = rate_Hz;
    return in;
  }
};

inline FixedState fixed_state(const robot::RobotModel& m, const model::JointVector& q,
                              const model::JointVector& qd) {
  FixedState s;
  for (int j = 0; j < static_cast<int>(m.n_joints); ++j) {
    const auto k = static_cast<std::size_t>(j);
    s.est.q_rad[k] = robot::QJointPos::from_double(q[j]);
    s.est.qd_rad_per_s[k] = robot::QJointVel::from_double(qd[j]);
    s.rd.q[k] = s.est.q_rad[k];
    s.rd.qd[k] = s.est.qd_rad_per_s[k];
  }
  robot::forward_kinematics(m, s.rd);
  robot::jacobians(m, s.rd);
  robot::gravity_torque(m, s.rd);
  return s;
}

// The double twin of gravity_tool.hpp's friction compensation of one joint, N·m: s_f times the
// viscous part and the velocity-directed Coulomb ramp, plus the rest of the Coulomb level in the
// direction of the drive torque tau_drive_Nm, reached at a hundredth of that level.
inline double friction_twin(const model::DriveD& dr, double qd, double band_rad_per_s,
                            double tau_drive_Nm, double s_f) {
  constexpr double kDriveBandFraction = 0.01;
  const double level = qd > 0 ? dr.coulomb_pos_Nm : (qd < 0 ? dr.coulomb_neg_Nm : 0.0);
  const double ramp = std::min(1.0, std::fabs(qd) / band_rad_per_s);
  const double drive_level =
      tau_drive_Nm > 0 ? dr.coulomb_pos_Nm : (tau_drive_Nm < 0 ? dr.coulomb_neg_Nm : 0.0);
  const double drive_band = std::fabs(drive_level) * kDriveBandFraction;
  const double drive_ramp =
      drive_band > 0 ? std::min(1.0, std::fabs(tau_drive_Nm) / drive_band) : 1.0;
  return s_f * (dr.viscous_Nm_s_per_rad * qd + level * ramp) +
         (1.0 - ramp) * drive_level * drive_ramp;
}

// A uniform random state within the twin's joint and velocity limits.
inline void random_state(const model::RobotModelD& twin, std::mt19937_64& rng,
                         model::JointVector& q, model::JointVector& qd) {
  q.resize(twin.n_joints);
  qd.resize(twin.n_joints);
  for (int j = 0; j < twin.n_joints; ++j) {
    const auto k = static_cast<std::size_t>(j);
    std::uniform_real_distribution<double> uq(twin.joints[k].q_min, twin.joints[k].q_max);
    std::uniform_real_distribution<double> uqd(-twin.joints[k].qd_max, twin.joints[k].qd_max);
    q[j] = uq(rng);
    qd[j] = uqd(rng);
  }
}

}  // namespace haptos::tools::testing
