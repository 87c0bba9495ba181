// What a run leaves for the expectations and the outputs: one StepSample per simulated servo step
// (the plant's ground truth and the card's state after the firmware's writes of that step), and
// the firmware's telemetry matched to the step it answered.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "haptos/scenario/scenario.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::simboard {

using Vec3 = std::array<double, 3>;
using Joints = std::array<double, scenario::kPumaJoints>;
using Mat3 = std::array<Vec3, 3>;  // row-major: R[i][j]

struct StepSample {
  std::uint64_t step = 0;
  double t_s = 0.0;
  Joints q_rad{};
  Joints qd_rad_per_s{};
  Joints tau_dac_Nm{};         // what the card's DACs command after this step's writes
  Vec3 p_handle_m{};           // handle origin, base axes (plant truth)
  Mat3 R_handle{};             // handle orientation in the base (plant truth)
  Vec3 v_handle_m_per_s{};
  Vec3 w_handle_rad_per_s{};   // handle angular velocity, base axes
  Vec3 f_hand_N{};             // force the hand applies on the handle, base axes
  Vec3 m_hand_Nm{};            // moment the hand applies about the handle origin, base axes
  double kinetic_energy_J = 0.0;
  bool power_on = false;       // card STATUS power bit after the writes
  bool watchdog_tripped = false;
  bool deadman_held = false;   // what the snapshot's din said
  bool served = false;         // the firmware got a snapshot and ended its cycle
  bool injected = false;       // a fault was injected in this step
};

struct TelemetrySample {
  std::uint64_t cycle = 0;        // firmware's cycle index
  std::uint64_t t_ns = 0;         // firmware time (simulated in lockstep)
  std::int64_t step = -1;         // the sim step this cycle answered; -1 when unknown
  std::uint32_t fault_latched = 0;
  std::uint16_t last_fault_code = 0;
  std::uint8_t safety_state = 0;
  bool tau_zero = true;           // every tau_cmd entry zero
  std::uint32_t compute_ns = 0;
  std::uint16_t tool_id = 0;
  std::array<std::int32_t, wire::kToolStateWords> tool_state{};  // units: the tool's docs
  Joints tau_cmd_Nm{};            // commanded joint torque after safety
};

struct EventSample {
  std::uint64_t cycle = 0;
  std::uint16_t code = 0;
  std::uint8_t severity = 0;
  std::string text;
};

struct RunTrace {
  std::uint32_t rate_Hz = 1000;
  bool lockstep = true;  // every served cycle must be answered by one telemetry frame
  std::vector<StepSample> steps;
  std::vector<TelemetrySample> telemetry;
  std::vector<EventSample> events;
  std::vector<std::uint64_t> served_steps;  // step index of the n-th served cycle
  std::uint64_t rejected_datagrams = 0;
  double wall_time_s = 0.0;
};

// Sets TelemetrySample::step: the n-th telemetry frame after the first answers the n-th served
// step after the first (decimation 1, lockstep: one frame per served cycle, in order).
void match_telemetry_to_steps(RunTrace& trace);

}  // namespace haptos::simboard
