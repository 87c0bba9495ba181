// haptos-fw's command line (fw_options.hpp) with CLI11.
#include "haptos/boards/linux/fw_options.hpp"

#include <CLI/CLI.hpp>
#include <array>
#include <cstdio>
#include <string_view>

namespace haptos::boards::linux_platform {
namespace {

struct RobotName {
  app::RobotId id;
  const char* name;
};

constexpr std::array<RobotName, 3> kRobots = {{
    {app::RobotId::kPuma560, "puma560"},
    {app::RobotId::kUr5e, "ur5e"},
    {app::RobotId::kPhantom10a, "phantom10a"},
}};

constexpr std::string_view kSimPrefix = "sim@";
constexpr std::string_view kTrcPrefix = "trc:";
constexpr std::string_view kUr5ePrefix = "ur5e@";
constexpr std::string_view kPhantomPrefix = "phantom:";

void check_board_spec(const std::string& board) {
  const std::string_view spec = board;
  if (spec.substr(0, kSimPrefix.size()) != kSimPrefix &&
      spec.substr(0, kTrcPrefix.size()) != kTrcPrefix &&
      spec.substr(0, kUr5ePrefix.size()) != kUr5ePrefix &&
      spec.substr(0, kPhantomPrefix.size()) != kPhantomPrefix) {
    throw UsageError(
        "--board: expected sim@HOST:PORT or trc:sim@HOST:PORT, trc:port@BASE, "
        "trc:mem@BASE, ur5e@HOST[:PORT], phantom:sim@HOST:PORT, got '" +
        board + "'");
  }
}

}  // namespace

const char* robot_name(app::RobotId robot) noexcept {
  for (const RobotName& r : kRobots) {
    if (r.id == robot) {
      return r.name;
    }
  }
  return "?";
}

std::optional<std::uint16_t> tool_id_by_name(const std::string& name) {
  const runtime::ToolTable& table = app::tool_table();
  for (std::size_t i = 0; i < table.count; ++i) {
    if (name == table.entries[i].name) {
      return table.entries[i].id;
    }
  }
  return std::nullopt;
}

std::string tool_names() {
  const runtime::ToolTable& table = app::tool_table();
  std::string names;
  for (std::size_t i = 0; i < table.count; ++i) {
    names += i == 0 ? "" : ", ";
    names += table.entries[i].name;
  }
  return names;
}

std::optional<FwOptions> parse_fw_options(int argc, char** argv) {
  FwOptions o;
  CLI::App app{"haptos-fw: the haptos firmware as a Linux process (boards/linux/README.md)"};
  double duration_s = 0.0;
  std::string robot = robot_name(o.robot);
  app.add_option("--board", o.board,
                 "sim@HOST:PORT, trc:sim@HOST:PORT | trc:port@BASE | trc:mem@BASE, or "
                 "ur5e@HOST[:PORT][,upload=PORT]")
      ->required();
  app.add_option("--tool", o.tool, "virtual tool at boot: " + tool_names());
  app.add_option("--rate", o.rate_Hz, "servo rate in Hz (default 1000)")
      ->check(CLI::Range(kMinRate_Hz, kMaxRate_Hz));
  app.add_option("--telemetry", o.telemetry_url, "udp://HOST:PORT to send telemetry and events to");
  app.add_option("--telemetry-decimation", o.telemetry_decimation,
                 "one TelemetryFrame every N cycles (default 10)")
      ->check(CLI::PositiveNumber);
  app.add_option("--control", o.control_url, "udp://HOST:PORT to bind for ControlFrames");
  app.add_option("--config", o.config_path, "TOML file: [tool] name, [tool.params], [limits]");
  app.add_flag("--lockstep", o.lockstep, "the simulator owns the clock: no sleeping, read() paces");
  app.add_option("--duration", duration_s, "stop after this many seconds (simulated in lockstep)")
      ->check(CLI::PositiveNumber);
  app.add_option("--robot", robot, "puma560 (default), ur5e or phantom10a");
  app.add_option("--priority", o.rt_priority, "SCHED_FIFO priority (default 80)")
      ->check(CLI::Range(kMinRtPriority, kMaxRtPriority));
  app.add_option("--deadman", o.deadman, "TRC real card: dead-man switch, e.g. lpt@0x379:7");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  if (app.count("--duration") > 0) {
    o.duration_s = duration_s;
  }
  o.tool_given = app.count("--tool") > 0;
  const RobotName* known = nullptr;
  for (const RobotName& r : kRobots) {
    known = robot == r.name ? &r : known;
  }
  if (known == nullptr) {
    throw UsageError("--robot: unknown robot '" + robot + "' (known: puma560, ur5e, phantom10a)");
  }
  o.robot = known->id;
  check_board_spec(o.board);
  // A UR5e board drives a UR5e: --robot ur5e is implied, and any other robot is a usage error.
  if (std::string_view(o.board).substr(0, kUr5ePrefix.size()) == kUr5ePrefix) {
    if (app.count("--robot") > 0 && o.robot != app::RobotId::kUr5e) {
      throw UsageError("--board " + o.board + ": a UR5e board needs --robot ur5e, got '" + robot +
                       "'");
    }
    o.robot = app::RobotId::kUr5e;
  }
  if (!tool_id_by_name(o.tool)) {
    throw UsageError("--tool: unknown tool '" + o.tool + "' (known: " + tool_names() + ")");
  }
  if (o.rate_Hz < app::rate_min_Hz(o.robot) || o.rate_Hz > app::kRateMax_Hz) {
    throw UsageError("--rate " + std::to_string(o.rate_Hz) + ": the servo model runs at " +
                     std::to_string(app::rate_min_Hz(o.robot)) + ".." +
                     std::to_string(app::kRateMax_Hz) +
                     " Hz");
  }
  return o;
}

}  // namespace haptos::boards::linux_platform
