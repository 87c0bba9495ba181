// The firmware process (fw_process.hpp): startup may allocate and throw; from the first cycle on
// only the loop below runs, over static storage, without allocating.
#include "haptos/boards/linux/fw_process.hpp"

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "haptos/app/app.hpp"
#include "haptos/app/servo_config.hpp"
#include "haptos/boards/linux/fw_config.hpp"
#include "haptos/boards/linux/platform.hpp"
#include "haptos/boards/sim_link/sim_link_board.hpp"
#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/boards/phantom/sim_link_port.hpp"
#include "haptos/boards/trc/factory.hpp"
#include "haptos/boards/ur5e/ur5e_board.hpp"

namespace haptos::boards::linux_platform {
namespace {

namespace sl = sim_link;

constexpr std::uint64_t kNsPerS = 1'000'000'000ULL;
// Datagrams looked at per poll_control call before giving up on finding a ControlFrame.
constexpr std::uint32_t kMaxForeignControl = 16;

// The sockets behind AppIo.
struct FwIo {
  sl::UdpSocket telemetry{};
  bool telemetry_on = false;
  sl::UdpSocket control{};
  bool control_on = false;
  std::uint64_t send_failures = 0;  // e.g. no one listening on the telemetry port yet
  std::uint64_t control_rejected = 0;
};

std::uint64_t io_clock(void* /*ctx*/) {
  return monotonic_ns();
}

bool io_poll_control(void* ctx, wire::ControlFrame& out) {
  auto& io = *static_cast<FwIo*>(ctx);
  if (!io.control_on) {
    return false;
  }
  for (std::uint32_t i = 0; i < kMaxForeignControl; ++i) {
    wire::AnyFrame any{};
    const sl::FrameRecv r = sl::recv_any_frame(io.control, 0, any);
    if (r.io != sl::UdpResult::kOk) {
      return false;
    }
    if (r.decode == wire::DecodeReason::kOk && any.kind == wire::FrameKind::kControl) {
      out = any.control;
      return true;
    }
    ++io.control_rejected;
  }
  return false;
}

template <class F>
void io_send(FwIo& io, const F& frame) {
  if (io.telemetry_on && sl::send_frame(io.telemetry, frame) != sl::UdpResult::kOk) {
    ++io.send_failures;
  }
}

void io_send_telemetry(void* ctx, const wire::TelemetryFrame& frame) {
  io_send(*static_cast<FwIo*>(ctx), frame);
}

void io_send_event(void* ctx, const wire::EventFrame& frame) {
  io_send(*static_cast<FwIo*>(ctx), frame);
}

void open_sockets(const FwOptions& options, FwIo& io) {
  sl::ErrorText error{};
  if (!options.telemetry_url.empty()) {
    sl::UdpAddress address{};
    if (!sl::parse_udp_url(options.telemetry_url.c_str(), false, address, error)) {
      throw UsageError(std::string("--telemetry: ") + error.c_str());
    }
    if (sl::udp_connect(io.telemetry, address) != sl::UdpResult::kOk) {
      throw std::runtime_error(std::string("--telemetry: ") + io.telemetry.error.c_str());
    }
    io.telemetry_on = true;
  }
  if (!options.control_url.empty()) {
    sl::UdpAddress address{};
    if (!sl::parse_udp_url(options.control_url.c_str(), false, address, error)) {
      throw UsageError(std::string("--control: ") + error.c_str());
    }
    if (sl::udp_bind(io.control, address) != sl::UdpResult::kOk) {
      throw std::runtime_error(std::string("--control: ") + io.control.error.c_str());
    }
    io.control_on = true;
  }
}

// The board of --board, in static storage (boards own no heap): the generic sim link
// (sim@HOST:PORT) or a TRC card through one of its backends (trc:..., boards/trc).
struct BoardStorage {
  std::optional<sl::SimLinkBoard> sim;
  trc::TrcBoardStorage trc;
  std::optional<ur5e::Ur5eBoard> ur5e;
  phantom::SimBoardStorage phantom;
};

constexpr std::string_view kSimPrefix = "sim@";
constexpr std::string_view kUr5ePrefix = "ur5e@";
constexpr std::string_view kPhantomPrefix = "phantom:";

// The board for `options` (not yet opened); throws UsageError for a bad spec or combination.
Board& make_board(const FwOptions& options, std::uint8_t n_joints, BoardStorage& storage) {
  const std::string_view spec = options.board;
  if (spec.substr(0, kSimPrefix.size()) == kSimPrefix) {
    if (!options.deadman.empty()) {
      throw UsageError(
          "--deadman: only a real TRC card has a dead-man input (the simulator "
          "sends the switch in its SensorFrames)");
    }
    sl::SimLinkBoardConfig config{};
    sl::ErrorText error{};
    if (!sl::parse_host_port(options.board.c_str() + kSimPrefix.size(), false, config.sim, error)) {
      throw UsageError(std::string("--board: ") + error.c_str());
    }
    config.lockstep = options.lockstep;
    config.n_joints = n_joints;
    storage.sim.emplace(config);
    return *storage.sim;
  }
  if (spec.substr(0, kUr5ePrefix.size()) == kUr5ePrefix) {
    // A UR5e over RTDE (boards/ur5e): the robot's 2 ms packages pace the loop.
    ur5e::Ur5eBoardConfig config{};
    std::array<char, ur5e::kClientError_B> error{};
    if (!ur5e::parse_ur5e_spec(options.board.c_str() + kUr5ePrefix.size(), config, error)) {
      throw UsageError(std::string("--board: ") + error.data());
    }
    if (options.rate_Hz % ur5e::kRobotRate_Hz != 0U || !options.deadman.empty()) {
      throw UsageError(!options.deadman.empty()
                           ? "--deadman: the UR5e reads its dead-man switch from a digital input "
                             "(ur5e@HOST,deadman=BIT)"
                           : "--rate " + std::to_string(options.rate_Hz) +
                                 ": the UR5e board needs a multiple of the robot's 500 Hz");
    }
    config.lockstep = options.lockstep;
    config.rate_Hz = options.rate_Hz;
    storage.ur5e.emplace(config);
    return *storage.ur5e;
  }
  if (spec.substr(0, kPhantomPrefix.size()) == kPhantomPrefix) {
    // The PHANToM 1.0A's card as the sim board emulates it (boards/phantom sim_link_port.hpp),
    // the only PHANToM backend haptos-fw has: any other phantom: spec gets its error.
    sl::ErrorText error{};
    Board* board = phantom::make_sim_board(options.board.c_str(), options.rate_Hz,
                                           options.lockstep, storage.phantom, error);
    if (board == nullptr || !options.deadman.empty()) {
      throw UsageError(board == nullptr ? std::string("--board: ") + error.c_str()
                                        : "--deadman: the PHANToM's safety switch is on its card");
    }
    return *board;
  }
  trc::TrcBoardSpec trc_spec{};
  trc::SpecError error{};
  if (!trc::parse_trc_board_spec(options.board.c_str(), trc_spec, error)) {
    throw UsageError(std::string("--board: ") + error.text);
  }
  trc::TrcBoardOptions trc_options{};
  trc_options.rate_Hz = options.rate_Hz;
  trc_options.lockstep = options.lockstep;
  if (!options.deadman.empty() &&
      !trc::parse_deadman_spec(options.deadman.c_str(), trc_options.deadman, error)) {
    throw UsageError(std::string("--deadman: ") + error.text);
  }
  Board* board = trc::make_trc_board(trc_spec, trc_options, storage.trc, error);
  if (board == nullptr) {
    throw UsageError(std::string("--board: ") + error.text);
  }
  return *board;
}

// Everything that must outlive startup, in static storage (the ServoModel and the histogram are
// large; the boards must not move once constructed).
struct FwStatics {
  runtime::ServoModel servo{};
  app::AppData data{};
  BoardStorage boards{};
  FwIo io{};
  ComputeHistogram histogram{};
};

FwStatics g_fw;

void print_stats(const app::AppData& data, const ComputeHistogram& h, std::uint64_t misses,
                 const FwIo& io) {
  constexpr double kMedian = 0.5;
  constexpr double kP99 = 0.99;
  std::fprintf(stderr,
               "haptos-fw: stats: cycles %llu, deadline misses %llu, read timeouts %llu, "
               "compute p50 %u ns, p99 %u ns, max %u ns, telemetry %llu, events %llu, "
               "controls %llu, send failures %llu\n",
               static_cast<unsigned long long>(data.cycles),
               static_cast<unsigned long long>(misses),
               static_cast<unsigned long long>(data.read_timeouts),
               histogram_quantile_ns(h, kMedian), histogram_quantile_ns(h, kP99), h.max_ns,
               static_cast<unsigned long long>(data.telemetry_sent),
               static_cast<unsigned long long>(data.events_sent),
               static_cast<unsigned long long>(data.controls_handled),
               static_cast<unsigned long long>(io.send_failures));
}

}  // namespace

int run_firmware(const FwOptions& options) {
  FwConfig config;
  if (!options.config_path.empty()) {
    config = load_fw_config(options.config_path);
  }
  const std::string tool =
      options.tool_given || !config.tool_name ? options.tool : *config.tool_name;
  app::AppOptions app_options{};
  app_options.robot = options.robot;
  app_options.rate_Hz = options.rate_Hz;
  app_options.telemetry_decimation = options.telemetry_decimation;
  app_options.tool_id = *tool_id_by_name(tool);
  if (!app::build_servo_model(app_options, g_fw.servo)) {
    throw UsageError(std::string("no servo model for ") + robot_name(options.robot) + " at " +
                     std::to_string(options.rate_Hz) + " Hz with tool '" + tool + "'");
  }
  apply_config_limits(config, g_fw.servo.limits);
  // The overrun check needs real time (safety_limits.hpp); compute time is still measured and sent.
  g_fw.servo.limits.compute_checked = !options.lockstep;
  const runtime::ToolTable& tools = g_fw.servo.tools;
  const std::size_t tool_index = runtime::find_tool(tools, app_options.tool_id);
  const std::vector<wire::ControlFrame> params =
      config_param_controls(config, tools.entries[tool_index]);

  Board& board =
      make_board(options, static_cast<std::uint8_t>(g_fw.servo.limits.n_joints), g_fw.boards);
  open_sockets(options, g_fw.io);
  if (!options.lockstep) {
    // Lockstep needs no real-time scheduling: the simulator paces every cycle.
    static_cast<void>(setup_realtime(options.rt_priority));
  }
  install_stop_signals();

  const app::AppModel model{&g_fw.servo};
  const app::AppIo io{&g_fw.io, io_clock, io_poll_control, io_send_telemetry, io_send_event};
  app::app_init(model, g_fw.data);
  for (const wire::ControlFrame& control : params) {
    runtime::handle_control(g_fw.servo, g_fw.data.servo, control);
  }
  if (board.open() != IoResult::kOk) {
    std::fprintf(stderr, "haptos-fw: board %s: %s\n", options.board.c_str(), board.last_error());
    board.close();
    return kExitFailure;
  }

  const std::uint64_t period_ns = kNsPerS / options.rate_Hz;
  const std::uint64_t duration_ns =
      options.duration_s ? static_cast<std::uint64_t>(*options.duration_s * kNsPerS) : 0;
  std::uint64_t misses = 0;
  std::uint64_t start_ns = 0;
  std::uint64_t next_deadline_ns = monotonic_ns() + period_ns;  // after open(): it may take long
  int status = kExitOk;
  while (!stop_requested()) {
    std::uint32_t compute_ns = 0;
    const app::CycleResult result = app::app_cycle(model, g_fw.data, board, io, compute_ns);
    if (result != app::CycleResult::kContinue) {
      std::fprintf(stderr, "haptos-fw: board %s: %s\n",
                   result == app::CycleResult::kBoardClosed ? "closed" : "failed",
                   board.last_error());
      status = kExitFailure;
      break;
    }
    histogram_add(g_fw.histogram, compute_ns);
    const std::uint64_t now_ns = options.lockstep ? board.now_ns() : monotonic_ns();
    if (g_fw.data.cycles == 1) {
      start_ns = now_ns;
    }
    if (duration_ns != 0 && now_ns - start_ns + period_ns >= duration_ns) {
      break;  // this cycle was the last one that starts within the duration
    }
    if (!options.lockstep && !board.lockstep()) {  // a board that paces the loop: no sleeping
      if (now_ns > next_deadline_ns) {
        ++misses;
        const std::uint64_t late_periods = (now_ns - next_deadline_ns) / period_ns + 1;
        next_deadline_ns += late_periods * period_ns;  // stay on the period grid
      }
      sleep_until_ns(next_deadline_ns);
      next_deadline_ns += period_ns;
    }
  }
  app::app_shutdown(model, g_fw.data, board, io);
  print_stats(g_fw.data, g_fw.histogram, misses, g_fw.io);
  sl::udp_close(g_fw.io.telemetry);
  sl::udp_close(g_fw.io.control);
  return status;
}

}  // namespace haptos::boards::linux_platform
