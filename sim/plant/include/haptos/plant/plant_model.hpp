// PlantModel: the constant description of the simulated arm the sim board integrates — the robot
// (sim/model's RobotModelD from the URDF + drive file) plus what only the simulation needs: the
// brakes, the stiction band, the joint hard stops and the integrator's substep rate. Generic over
// the robot; the defaults below are the PUMA 560's (DESIGN §5, seed 000 §6).
//
// Sign conventions (those of sim/model, RTB): joint torques are what the actuators apply to the
// joint (positive accelerates q positive); DriveD's Coulomb pair (coulomb_pos_Nm >= 0 for q̇ > 0,
// coulomb_neg_Nm <= 0 for q̇ < 0) is the torque the motor must ADD to overcome friction, so the
// friction torque acting on the joint is its negative.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>

#include "haptos/model/robot_model.hpp"
#include "haptos/model/types.hpp"

namespace haptos::plant {

using model::JointMatrix;
using model::JointVector;
using model::kMaxJoints;
using model::PoseD;
using model::Vector6;

// At least this many integrator substeps per simulated second (task: ≥ 10 kHz internal rate).
inline constexpr double kMinSubstepRate_Hz = 10000.0;
// Substeps per plant_step() by default: 10 at the 1 kHz servo rate = 10 kHz.
inline constexpr int kDefaultSubsteps = 10;
// Hard upper bound on substeps per plant_step() (a 1 s step at 10 kHz); more is a caller bug.
inline constexpr int kMaxSubsteps = 10000;

// Karnopp stick band (Karnopp 1985, "Computer simulation of stick-slip friction in mechanical
// dynamic systems", ASME J. Dyn. Syst. Meas. Control 107): a joint slower than this is treated as
// stuck as long as the friction (plus brake) torque needed to hold it stays within its static
// limit. 1e-3 rad/s (0.06 °/s) is far below what the firmware resolves by differencing encoder
// counts: one count (≈ 1e-4 rad, trc.md §3) per 1 ms servo period is 0.1 rad/s.
inline constexpr double kDefaultStickBand_rad_per_s = 1.0e-3;

// Joint hard stops at the URDF limits: unilateral spring-damper, active only while the joint is
// beyond a limit, pushing back only (the damper never pulls the joint into the stop). The
// stiffness keeps the stop's natural frequency √(k/m) well below the substep rate for the lightest
// joint (PUMA wrist: m ≈ armature 0.17 kg·m² → √(2e4/0.17) ≈ 340 rad/s, h·ω = 0.034 at 10 kHz);
// a 100 N·m push penetrates 5 mrad.
inline constexpr double kDefaultStopStiffness_Nm_per_rad = 2.0e4;
inline constexpr double kDefaultStopDamping_Nm_s_per_rad = 50.0;

struct PlantOptions {
  int substeps = kDefaultSubsteps;  // per plant_step(); raised to meet kMinSubstepRate_Hz
  bool gravity = true;              // off: g = 0 (tests)
  bool friction = true;             // off: no viscous, no Coulomb (tests)
  bool hard_stops = true;           // off: no joint-limit springs (tests)
  double stick_band_rad_per_s = kDefaultStickBand_rad_per_s;
  // Static (breakaway) friction as a multiple of the Coulomb level. 1: the RTB model has no
  // separate stiction value (robot-models.md §1.7), so the joint breaks away at the Coulomb torque.
  double stiction_factor = 1.0;
  double stop_stiffness_Nm_per_rad = kDefaultStopStiffness_Nm_per_rad;
  double stop_damping_Nm_s_per_rad = kDefaultStopDamping_Nm_s_per_rad;
  // Holding torque of each joint's brake; 0 = the joint has no brake. Filled by
  // default_plant_options() for the robots whose brakes are known.
  std::array<double, kMaxJoints> brake_holding_Nm{};
};

// PUMA 560: fail-safe electromechanical brakes on joints 1–3 (trc.md §5, after the Unimate 500
// description), released with arm power. ASSUMPTION (no source gives the brake torque): each
// holds up to its joint's torque limit (the TRC DAC saturation torque of the drive file), so the
// arm holds against gravity in every pose and a saturated motor does not back-drive an engaged
// brake. Other robots: no brakes until their data exist.
[[nodiscard]] PlantOptions default_plant_options(const model::RobotModelD& robot);

struct PlantModel {
  model::RobotModelD robot;
  PlantOptions options;
  // Per joint, joint side, resolved from the drive file and the options (friction off → zeros):
  JointVector viscous_Nm_s_per_rad;
  JointVector kinetic_pos_Nm;   // friction magnitude while q̇ > 0 (>= 0)
  JointVector kinetic_neg_Nm;   // friction magnitude while q̇ < 0 (>= 0)
  JointVector static_pos_Nm;    // breakaway magnitude toward +q (>= 0)
  JointVector static_neg_Nm;    // breakaway magnitude toward −q (>= 0)
  JointVector torque_limit_Nm;  // amplifier saturation |τ_motor| <= this (drive file)
  JointVector brake_holding_Nm;
  std::uint32_t brake_mask = 0;                               // bit j: joint j has a brake
  Eigen::Vector3d g_base_m_per_s2 = Eigen::Vector3d::Zero();  // zero when options.gravity is off
};

// Checks the options (throws std::invalid_argument with a one-line reason: negative gains, a
// brake torque on a joint beyond n, substeps outside 1..kMaxSubsteps) and resolves the tables.
[[nodiscard]] PlantModel make_plant_model(const model::RobotModelD& robot,
                                          const PlantOptions& options);
// make_plant_model(robot, default_plant_options(robot)).
[[nodiscard]] PlantModel make_plant_model(const model::RobotModelD& robot);

// load_robot(drive_file) then make_plant_model with the robot's default options.
[[nodiscard]] PlantModel load_plant(const std::filesystem::path& drive_file);

}  // namespace haptos::plant
