// Shared set-up of the plant tests: the PUMA 560 plant from the shipped model files.
#pragma once

#include <filesystem>

#include "haptos/model/load_robot.hpp"
#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"
#include "haptos/plant/plant_step.hpp"

namespace haptos::plant::test {

inline const model::RobotModelD& puma() {
  static const model::RobotModelD robot =
      model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) / "puma560.drive.toml");
  return robot;
}

// Default PUMA options with some physics switched off.
inline PlantOptions puma_options(bool gravity, bool friction, bool hard_stops) {
  PlantOptions o = default_plant_options(puma());
  o.gravity = gravity;
  o.friction = friction;
  o.hard_stops = hard_stops;
  return o;
}

// A pose well inside every PUMA limit, away from singularities (q5 = 0.5 rad).
inline JointVector q_test() {
  JointVector q(6);
  q << 0.2, 0.9, -1.2, 0.3, 0.5, 0.2;
  return q;
}

inline PlantInput zero_input() {
  PlantInput in;
  in.tau_motor_Nm = JointVector::Zero(6);
  return in;
}

// The servo period the sim board steps the plant with (1 kHz, README).
inline constexpr double kServoPeriod_s = 1.0e-3;

}  // namespace haptos::plant::test
