// One scenario run: the sim board as lockstep master (brief item 4, DESIGN §5). Per servo step k
// (simulated time t = k T):
//   fault injection → operator wrench + dead-man at t (→ ATI record, PUMA) → the card's counters
//   and switches from the plant (board_rig.hpp: TRC004 or PHANToM card) → snapshot to haptos-fw
//   and its register writes back → telemetry and events drained → the card's torques and power →
//   plant integrated over [t, t + T) (held while the PHANToM sits in its inkwell).
// Control frames go to the firmware's control port at the start of the step their time falls in.
// Real-time mode runs the same loop paced by absolute deadlines (clock_nanosleep).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "haptos/scenario/scenario.hpp"
#include "haptos/telemetry/recording.hpp"
#include "trace.hpp"

namespace haptos::simboard {

struct RunOptions {
  std::string firmware_path;
  std::filesystem::path models_dir;
  bool realtime = false;
  bool quiet = false;
};

struct ResolvedParam {
  std::uint16_t id = 0;
  std::int32_t value = 0;
};

// The scenario's tool params as the firmware's parameter ids (app::tool_table()); throws
// scenario::ScenarioError `file:line:col: tool.params.NAME: reason` for a name the tool lacks or a
// value outside its range. Called before any output is created.
[[nodiscard]] std::vector<ResolvedParam> resolve_tool_params(const scenario::Scenario& s);

struct RunResult {
  RunTrace trace;
  int firmware_exit = 0;
  bool firmware_killed = false;
  // Real-time pacing: wall time between consecutive step starts, ns (empty in lockstep).
  std::vector<std::uint32_t> cycle_ns;
  std::uint64_t deadline_misses = 0;
};

// Runs the scenario; frames received from the firmware are appended to `recording`. Throws
// std::runtime_error (one line) when the firmware cannot be started or stops answering.
[[nodiscard]] RunResult run_scenario(const scenario::Scenario& s, const RunOptions& options,
                                     telemetry::RecordingWriter& recording);

}  // namespace haptos::simboard
