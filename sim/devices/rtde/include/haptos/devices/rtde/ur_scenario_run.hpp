// Runs a UR5e scenario (ur_scenario.hpp) in lockstep: haptos-fw --board ur5e@…,opto=… against
// this process's RtdeServer, the emulated OptoForce HEX-E on its UDP link, and the operator's
// hand (sim/operator) on the handle; then checks the scenario's [expect] and writes
// OUT/summary.json, OUT/plant.csv and OUT/fw.log (summary.json via a temporary and a rename).
#pragma once

#include <sys/types.h>

#include <string>

#include "haptos/devices/rtde/ur_scenario.hpp"

namespace haptos::sim::devices::rtde {

struct UrRunOptions {
  std::string fw_path;     // the haptos-fw executable
  std::string models_dir;  // ur5e.drive.toml
  std::string out_dir;
  bool quiet = false;      // only the verdict line
};

// 0: every check passed; 1: a check failed or a process did not finish. Throws
// std::runtime_error (one line) when the run cannot be set up.
[[nodiscard]] int run_ur_scenario(const UrScenario& s, const UrRunOptions& o);

// Waits up to timeout_ms for the child process pid: its exit status, or -1 when it was killed by a
// signal or did not finish in time (then it is killed and reaped).
[[nodiscard]] int wait_child_exit(pid_t pid, int timeout_ms);

}  // namespace haptos::sim::devices::rtde
