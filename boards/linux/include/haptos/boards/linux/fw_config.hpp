// haptos-fw --config FILE (TOML): the tool at boot, its parameters, and named safety limits.
//
//   [tool]
//   name = "wall"                 # a tool of app::tool_table(); --tool on the command line wins
//   [tool.params]
//   k_wall = 2000000              # integer, in the unit the tool's parameter table states
//   [limits]
//   compute_max_ns = 300000       # see kLimitKeys in fw_config.cpp / boards/linux/README.md
//   tau_max_Nm = [50.0, 80.0, 40.0, 10.0, 10.0, 10.0]   # may only lower the robot's own limits
//
// Unknown tables, keys and parameter names, wrong types and out-of-range values are one line
// "FILE:LINE: ..." (a UsageError: exit status 2).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "haptos/runtime/servo.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/safety/safety_limits.hpp"
#include "haptos/wire/control_frame.hpp"

namespace haptos::boards::linux_platform {

struct ConfigValue {
  std::string key;
  int line = 0;
  std::int64_t integer = 0;   // integer keys and tool parameters
  std::vector<double> reals;  // array keys (tau_max_Nm)
  bool boolean = false;       // boolean keys
};

struct FwConfig {
  std::string path;
  std::optional<std::string> tool_name;
  int tool_line = 0;
  std::vector<ConfigValue> params;  // [tool.params], in file order
  std::vector<ConfigValue> limits;  // [limits], in file order
};

// Reads and checks the file's structure and types; throws UsageError "FILE:LINE: ...".
[[nodiscard]] FwConfig load_fw_config(const std::string& path);

// Applies [limits] to `limits` (built for the robot and rate); throws UsageError for a value out
// of its range (e.g. a torque limit above the robot's own).
void apply_config_limits(const FwConfig& config, safety::SafetyLimits& limits);

// [tool.params] as kSetParam ControlFrames for `tool` (handed to handle_control after
// servo_init); throws UsageError for a name the tool does not have or a value outside its range.
[[nodiscard]] std::vector<wire::ControlFrame> config_param_controls(const FwConfig& config,
                                                                    const runtime::ToolEntry& tool);

}  // namespace haptos::boards::linux_platform
