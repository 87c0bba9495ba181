#include "haptos/plant/plant_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "haptos/model/load_robot.hpp"

namespace haptos::plant {
namespace {

// Joints 1–3 of the PUMA 560 carry the fail-safe brakes (trc.md §5).
constexpr int kPumaBrakedJoints = 3;

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw std::invalid_argument("plant: " + what);
  }
}

bool finite_nonnegative(double x) {
  return std::isfinite(x) && x >= 0.0;
}

}  // namespace

PlantOptions default_plant_options(const model::RobotModelD& robot) {
  PlantOptions options;
  if (robot.name == "puma560") {
    for (int j = 0; j < kPumaBrakedJoints && j < robot.n_joints; ++j) {
      const auto k = static_cast<std::size_t>(j);
      options.brake_holding_Nm[k] = robot.drives[k].torque_limit_Nm;
    }
  }
  return options;
}

PlantModel make_plant_model(const model::RobotModelD& robot, const PlantOptions& options) {
  const int n = robot.n_joints;
  require(n > 0 && n <= kMaxJoints, "robot '" + robot.name + "' has " + std::to_string(n) +
                                        " joints, expected 1.." + std::to_string(kMaxJoints));
  require(options.substeps >= 1 && options.substeps <= kMaxSubsteps,
          "substeps " + std::to_string(options.substeps) + " outside 1.." +
              std::to_string(kMaxSubsteps));
  require(finite_nonnegative(options.stick_band_rad_per_s),
          "stick_band_rad_per_s must be finite and >= 0");
  require(std::isfinite(options.stiction_factor) && options.stiction_factor >= 1.0,
          "stiction_factor must be finite and >= 1 (breakaway below the Coulomb level)");
  require(finite_nonnegative(options.stop_stiffness_Nm_per_rad),
          "stop_stiffness_Nm_per_rad must be finite and >= 0");
  require(finite_nonnegative(options.stop_damping_Nm_s_per_rad),
          "stop_damping_Nm_s_per_rad must be finite and >= 0");
  for (int j = 0; j < kMaxJoints; ++j) {
    const double brake_Nm = options.brake_holding_Nm[static_cast<std::size_t>(j)];
    require(finite_nonnegative(brake_Nm),
            "brake_holding_Nm of joint " + std::to_string(j + 1) + " must be finite and >= 0");
    require(j < n || brake_Nm == 0.0, "brake on joint " + std::to_string(j + 1) + " but robot '" +
                                          robot.name + "' has " + std::to_string(n) + " joints");
  }

  PlantModel m;
  m.robot = robot;
  m.options = options;
  m.viscous_Nm_s_per_rad = JointVector::Zero(n);
  m.kinetic_pos_Nm = JointVector::Zero(n);
  m.kinetic_neg_Nm = JointVector::Zero(n);
  m.static_pos_Nm = JointVector::Zero(n);
  m.static_neg_Nm = JointVector::Zero(n);
  m.torque_limit_Nm = JointVector::Zero(n);
  m.brake_holding_Nm = JointVector::Zero(n);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const model::DriveD& d = robot.drives[k];
    require(d.torque_limit_Nm > 0.0,
            "joint " + std::to_string(j + 1) + " has no torque limit in the drive file");
    m.torque_limit_Nm(j) = d.torque_limit_Nm;
    if (options.friction) {
      m.viscous_Nm_s_per_rad(j) = d.viscous_Nm_s_per_rad;
      // Coulomb for q̇ > 0 resists motion toward +q; the negative-side value is stored <= 0.
      m.kinetic_pos_Nm(j) = std::abs(d.coulomb_pos_Nm);
      m.kinetic_neg_Nm(j) = std::abs(d.coulomb_neg_Nm);
      m.static_pos_Nm(j) = options.stiction_factor * m.kinetic_pos_Nm(j);
      m.static_neg_Nm(j) = options.stiction_factor * m.kinetic_neg_Nm(j);
    }
    m.brake_holding_Nm(j) = options.brake_holding_Nm[k];
    if (m.brake_holding_Nm(j) > 0.0) {
      m.brake_mask |= 1U << static_cast<unsigned>(j);
    }
  }
  m.g_base_m_per_s2 = options.gravity ? robot.g_base_m_per_s2 : Eigen::Vector3d::Zero();
  return m;
}

PlantModel make_plant_model(const model::RobotModelD& robot) {
  return make_plant_model(robot, default_plant_options(robot));
}

PlantModel load_plant(const std::filesystem::path& drive_file) {
  return make_plant_model(model::load_robot(drive_file));
}

}  // namespace haptos::plant
