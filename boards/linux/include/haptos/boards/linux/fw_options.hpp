// The command line of haptos-fw (boards/linux/README.md lists every flag). The sim board spawns
// haptos-fw with these flags; bad input is one line on stderr and exit status 2.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "haptos/app/servo_config.hpp"
#include "haptos/boards/linux/platform.hpp"

namespace haptos::boards::linux_platform {

inline constexpr std::uint32_t kDefaultRate_Hz = 1000;
// The CLI accepts 1..4000 Hz (brief item 5); the servo model then accepts its own range for the
// robot (app::rate_min_Hz(robot)..kRateMax_Hz: 500 Hz up for the UR5e, 1000 Hz up otherwise) and a
// rate outside it is a usage error too.
inline constexpr std::uint32_t kMinRate_Hz = 1;
inline constexpr std::uint32_t kMaxRate_Hz = 4000;
inline constexpr std::uint32_t kDefaultTelemetryDecimation = 10;

struct FwOptions {
  std::string board;          // "sim@HOST:PORT" or "trc:..." (boards/trc spec)
  std::string tool = "idle";  // a name of app::tool_table()
  std::uint32_t rate_Hz = kDefaultRate_Hz;
  std::string telemetry_url;  // "udp://HOST:PORT" or empty: no telemetry
  std::uint32_t telemetry_decimation = kDefaultTelemetryDecimation;
  std::string control_url;  // "udp://HOST:PORT" the firmware binds, or empty
  std::string config_path;  // TOML file, or empty
  bool lockstep = false;
  std::optional<double> duration_s;  // stop after this long (simulated time in lockstep)
  app::RobotId robot = app::RobotId::kPuma560;
  int rt_priority = kDefaultRtPriority;  // SCHED_FIFO priority when permitted
  std::string deadman;                   // TRC real card only: "lpt@0x379:7" (boards/trc spec.hpp)
  bool tool_given = false;               // --tool was on the command line (wins over --config)
};

// Thrown for bad flags; what() is the one line to print (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses argv. Returns nullopt after printing --help (exit 0); throws UsageError for bad flags.
[[nodiscard]] std::optional<FwOptions> parse_fw_options(int argc, char** argv);

// The robot's CLI name ("puma560", "ur5e", "phantom10a").
[[nodiscard]] const char* robot_name(app::RobotId robot) noexcept;
// The id of a tool of app::tool_table() by CLI name, or nullopt.
[[nodiscard]] std::optional<std::uint16_t> tool_id_by_name(const std::string& name);
// The tool names, comma separated (for messages).
[[nodiscard]] std::string tool_names();

}  // namespace haptos::boards::linux_platform
