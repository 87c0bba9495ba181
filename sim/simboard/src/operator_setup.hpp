// The simulated world of one run — plant, operator (hand + dead-man), ATI sensor — built from a
// scenario, and the per-step functions the run loop calls on it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>

#include "haptos/devices/ati/ati_sensor.hpp"
#include "haptos/operator/operator_model.hpp"
#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"
#include "haptos/scenario/scenario.hpp"
#include "haptos/sim/devices/trc/trc004_emulator.hpp"
#include "trace.hpp"

namespace haptos::simboard {

struct Rig {
  plant::PlantModel plant;
  plant::PlantState state;
  hand::OperatorModel hand;
  devices::ati::AtiSensorModel ati;
  devices::ati::AtiSensorState ati_state;
};

// Loads <models_dir>/<robot>.drive.toml, puts the arm at q0, turns the operator timeline into
// the operator model's script (offsets from the handle's start position) and the F/T faults
// into the sensor model's injections. Throws std::runtime_error / std::invalid_argument (one line).
[[nodiscard]] Rig make_rig(const scenario::Scenario& s, const std::filesystem::path& models_dir);

// What the hand does in one step.
struct HandStep {
  model::Vector6 wrench_base = model::Vector6::Zero();  // on the handle, base axes
  bool deadman_held = false;
  std::uint32_t din = 0;
  std::array<std::uint8_t, devices::ati::kRdtRecord_B> rdt{};
};

[[nodiscard]] HandStep hand_step(Rig& rig, double t_s, double dt_s, bool forced_release);

// The card's plant side at time t: joint angles (its counters) and the watchdog clock.
void update_card(const Rig& rig, sim::devices::trc::Trc004Emulator& card, std::uint64_t t_ns);

// The step's ground truth for the trace (before the plant moves on).
[[nodiscard]] StepSample sample_of(Rig& rig, std::uint64_t step, double t_s, const HandStep& hand);

// Integrates the plant over one period with the card's torques; brakes engage without power.
void step_plant(Rig& rig, const sim::devices::trc::JointArray& tau_Nm, bool power_on,
                const HandStep& hand, double dt_s);

}  // namespace haptos::simboard
