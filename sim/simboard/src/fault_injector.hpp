// The scenario's [[fault]] list as per-step decisions. Faults are scheduled in servo steps
// (step k covers simulated time [k T, (k+1) T)): a fault at t_s starts at step round(t_s / T) and
// lasts `count` steps or round(duration_s / T) steps, so a lockstep run injects at exactly the
// same cycles every time.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "haptos/scenario/scenario.hpp"

namespace haptos::simboard {

struct StepInjection {
  bool drop = false;              // snapshot marked kInjectDropped
  bool corrupt = false;           // snapshot with a broken CRC
  std::uint32_t late_ns = 0;      // t_sim_ns of the snapshot shifted by this
  bool stall = false;             // no exchange with the firmware this step
  bool deadman_release = false;   // the switch reads released whatever the timeline says
  bool amp_fault = false;         // the card's amplifiers report a fault
  std::array<std::int32_t, scenario::kPumaJoints> glitch_counts{};  // encoder offset this step
  [[nodiscard]] bool any() const noexcept;
};

struct ScheduledFault {
  scenario::FaultEvent event;
  std::uint64_t first_step = 0;
  std::uint64_t steps = 0;  // >= 1
};

struct FaultSchedule {
  std::vector<ScheduledFault> faults;
};

[[nodiscard]] FaultSchedule make_fault_schedule(const scenario::Scenario& s);

// What is injected in step k.
[[nodiscard]] StepInjection injection_at(const FaultSchedule& schedule, std::uint64_t step);

// The step a time falls in: round(t_s · rate).
[[nodiscard]] std::uint64_t step_of(double t_s, std::uint32_t rate_Hz);

}  // namespace haptos::simboard
