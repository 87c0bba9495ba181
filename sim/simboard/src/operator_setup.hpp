// The simulated world of one run — plant, operator (hand + dead-man), ATI sensor (the PUMA's; the
// PHANToM has none) — built from a scenario, and the per-step functions the run loop calls on it.
// The card between the world and the firmware is the board rig's (board_rig.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>

#include "haptos/devices/ati/ati_sensor.hpp"
#include "haptos/operator/operator_model.hpp"
#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"
#include "haptos/scenario/scenario.hpp"
#include "trace.hpp"

namespace haptos::simboard {

struct World {
  plant::PlantModel plant;
  plant::PlantState state;
  hand::OperatorModel hand;
  bool has_ati = false;  // the PUMA's handle sensor
  devices::ati::AtiSensorModel ati;
  devices::ati::AtiSensorState ati_state;
};

// Loads <models_dir>/<robot>.drive.toml, puts the arm at q0 (the PUMA's [plant] q0_rad, the
// PHANToM's inkwell pose), turns the operator timeline into the operator model's script (offsets
// from the handle's start position) and the F/T faults into the sensor model's injections. Throws
// std::runtime_error / std::invalid_argument (one line).
[[nodiscard]] World make_world(const scenario::Scenario& s, const std::filesystem::path& models_dir);

// The plant's joint angles, padded with zeros to the trace's six.
[[nodiscard]] Joints joint_angles(const World& world);

// What the hand does in one step.
struct HandStep {
  model::Vector6 wrench_base = model::Vector6::Zero();  // on the handle, base axes
  bool deadman_held = false;
  std::uint32_t din = 0;
  std::array<std::uint8_t, devices::ati::kRdtRecord_B> rdt{};
};

[[nodiscard]] HandStep hand_step(World& world, double t_s, double dt_s, bool forced_release);

// The step's ground truth for the trace (before the plant moves on).
[[nodiscard]] StepSample sample_of(World& world, std::uint64_t step, double t_s,
                                   const HandStep& hand);

// Integrates the plant over one period with the card's torques (the first n joints); brakes
// engage without power (the PUMA's joints 1–3; the PHANToM has none). held: the plant is held at
// rest where it is (the PHANToM docked in its inkwell).
void step_plant(World& world, const Joints& tau_Nm, bool power_on, bool held,
                const HandStep& hand, double dt_s);

}  // namespace haptos::simboard
