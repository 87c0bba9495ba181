#include "run.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <iterator>
#include <memory>
#include <stdexcept>

#include "firmware_process.hpp"
#include "fault_injector.hpp"
#include "haptos/app/servo_config.hpp"
#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/devices/ati/ati_sensor.hpp"
#include "haptos/plant/plant_step.hpp"
#include "haptos/scenario/parse.hpp"
#include "board_rig.hpp"
#include "operator_setup.hpp"

namespace haptos::simboard {
namespace {

namespace link = boards::sim_link;

constexpr std::uint64_t kNsPerS = 1'000'000'000;
constexpr double kNmPerUNm = 1.0e-6;  // telemetry torques are µN·m
constexpr std::uint32_t kLoopbackIpv4 = 0x7F000001U;
// Wall-clock bounds of the lockstep handshakes: generous, a loaded 2-core CI machine is slow.
constexpr std::chrono::seconds kFirmwareStartTimeout{10};
constexpr std::chrono::seconds kLockstepStepTimeout{5};
constexpr std::chrono::milliseconds kFirmwareStopGrace{3000};
constexpr std::uint64_t kTailDrain_ns = 200'000'000;
constexpr std::chrono::milliseconds kShutdownServeTimeout{20};

link::UdpAddress loopback(std::uint16_t port) {
  link::UdpAddress a{};
  const char host[] = "127.0.0.1";
  std::copy(std::begin(host), std::end(host), a.host.begin());
  a.ipv4 = kLoopbackIpv4;
  a.port = port;
  return a;
}

wire::ControlFrame control_frame(const scenario::ControlEvent& c) {
  wire::ControlFrame f{};
  switch (c.command) {
    case scenario::ControlKind::kArm: f.command = wire::ControlCommand::kArm; break;
    case scenario::ControlKind::kDisarm: f.command = wire::ControlCommand::kDisarm; break;
    case scenario::ControlKind::kSafeStop: f.command = wire::ControlCommand::kSafeStop; break;
    case scenario::ControlKind::kPing: f.command = wire::ControlCommand::kPing; break;
    case scenario::ControlKind::kReset:
      f.command = wire::ControlCommand::kResetFaults;
      f.fault_mask = c.fault_mask;
      break;
    case scenario::ControlKind::kSelectTool:
      f.command = wire::ControlCommand::kSelectTool;
      f.tool_id = *scenario::tool_id_from_name(c.tool);
      break;
    case scenario::ControlKind::kSetParam:
      f.command = wire::ControlCommand::kSetParam;
      f.param_id = c.param_id;
      f.param_value = c.value;
      break;
  }
  return f;
}

const char* state_name(std::uint8_t state) {
  static constexpr const char* kNames[] = {"boot", "idle", "armed", "active", "fault", "safe-stop"};
  return state < std::size(kNames) ? kNames[state] : "?";
}

// Receives every datagram already queued on the telemetry socket (waiting up to wait_ns for the
// first one), records it, and files telemetry and events into the trace.
void drain_telemetry(link::UdpSocket& sock, std::uint64_t wait_ns, std::uint64_t t_rx_ns,
                     telemetry::RecordingWriter& recording, RunTrace& trace) {
  std::array<std::uint8_t, link::kRecvBuffer_B> buf{};
  std::uint64_t timeout_ns = wait_ns;
  for (;;) {
    wire::AnyFrame frame;
    const link::FrameRecv r = link::recv_any_frame_bytes(sock, timeout_ns, buf.data(), buf.size(), frame);
    if (r.io != link::UdpResult::kOk) {
      return;
    }
    timeout_ns = 0;
    if (r.decode != wire::DecodeReason::kOk) {
      ++trace.rejected_datagrams;
      continue;
    }
    static_cast<void>(recording.append(t_rx_ns, buf.data(), r.n_B));
    if (frame.kind == wire::FrameKind::kTelemetry) {
      const wire::TelemetryFrame& t = frame.telemetry;
      TelemetrySample s;
      s.cycle = t.cycle;
      s.t_ns = t.t_ns;
      s.fault_latched = t.fault_latched;
      s.last_fault_code = t.last_fault_code;
      s.safety_state = t.safety_state;
      s.compute_ns = t.compute_ns;
      for (const std::int32_t tau : t.tau_cmd_uNm) {
        s.tau_zero = s.tau_zero && tau == 0;
      }
      s.tool_id = t.tool_id;
      s.tool_state = t.tool_state;
      for (std::size_t j = 0; j < s.tau_cmd_Nm.size() && j < t.tau_cmd_uNm.size(); ++j) {
        s.tau_cmd_Nm[j] = t.tau_cmd_uNm[j] * kNmPerUNm;
      }
      trace.telemetry.push_back(s);
    } else if (frame.kind == wire::FrameKind::kEvent) {
      const wire::EventFrame& e = frame.event;
      trace.events.push_back({e.cycle, e.code, static_cast<std::uint8_t>(e.severity),
                              std::string(e.text.data())});
    }
  }
}

}  // namespace

std::vector<ResolvedParam> resolve_tool_params(const scenario::Scenario& s) {
  const runtime::ToolTable& table = app::tool_table();
  const runtime::ToolEntry* tool = nullptr;
  for (std::size_t i = 0; i < table.count; ++i) {
    if (s.tool.name == table.entries[i].name) {
      tool = &table.entries[i];
    }
  }
  const auto fail = [&](const scenario::ToolParam& p, const std::string& reason) {
    throw scenario::ScenarioError(s.file + ":" + std::to_string(p.line) + ":" +
                                  std::to_string(p.column) + ": tool.params." + p.name + ": " +
                                  reason);
  };
  std::vector<ResolvedParam> out;
  for (const scenario::ToolParam& p : s.tool.params) {
    const runtime::ToolParam* found = nullptr;
    std::string names;
    for (std::size_t i = 0; tool != nullptr && i < tool->n_params; ++i) {
      names += std::string(names.empty() ? "" : ", ") + tool->params[i].name;
      if (p.name == tool->params[i].name) {
        found = &tool->params[i];
      }
    }
    if (found == nullptr) {
      fail(p, "not a parameter of tool '" + s.tool.name + "' (" +
                  (names.empty() ? std::string("it has none") : names) + ")");
    }
    if (p.value < found->min_value || p.value > found->max_value) {
      fail(p, std::to_string(p.value) + " is outside [" + std::to_string(found->min_value) + ", " +
                  std::to_string(found->max_value) + "]");
    }
    out.push_back({found->id, static_cast<std::int32_t>(p.value)});
  }
  return out;
}

RunResult run_scenario(const scenario::Scenario& s, const RunOptions& options,
                       telemetry::RecordingWriter& recording) {
  RunResult result;
  RunTrace& trace = result.trace;
  trace.rate_Hz = s.run.rate_Hz;
  trace.lockstep = !options.realtime;
  const std::uint64_t period_ns = kNsPerS / s.run.rate_Hz;
  const double period_s = 1.0 / s.run.rate_Hz;
  const auto n_steps = static_cast<std::uint64_t>(std::llround(s.run.duration_s * s.run.rate_Hz));

  const std::vector<ResolvedParam> params = resolve_tool_params(s);
  World world = make_world(s, options.models_dir);
  const FaultSchedule faults = make_fault_schedule(s);
  const std::unique_ptr<BoardRig> board = make_board_rig(s);

  link::UdpSocket telemetry_sock{};
  if (link::udp_bind(telemetry_sock, loopback(0)) != link::UdpResult::kOk) {
    throw std::runtime_error(std::string("telemetry socket: ") + telemetry_sock.error.c_str());
  }
  const std::uint16_t control_port = pick_free_udp_port();
  link::UdpSocket control_sock{};
  if (link::udp_connect(control_sock, loopback(control_port)) != link::UdpResult::kOk) {
    throw std::runtime_error(std::string("control socket: ") + control_sock.error.c_str());
  }

  std::vector<std::string> args = {
      "--board", board->board_spec(),
      "--robot", board->robot(),
      "--telemetry", "udp://127.0.0.1:" + std::to_string(telemetry_sock.local.port),
      "--telemetry-decimation", "1",
      "--control", "udp://127.0.0.1:" + std::to_string(control_port),
      "--tool", s.tool.name,
      "--rate", std::to_string(s.run.rate_Hz)};
  if (!options.realtime) {
    args.emplace_back("--lockstep");
  }
  FirmwareProcess firmware(options.firmware_path, args);

  const auto t_wall0 = std::chrono::steady_clock::now();
  if (!board->accept(world, !options.realtime, kFirmwareStartTimeout)) {
    throw std::runtime_error(std::string("haptos-fw did not open its ") + board->robot() +
                             " board within " + std::to_string(kFirmwareStartTimeout.count()) +
                             " s");
  }

  std::uint32_t control_seq = 0;
  std::size_t next_control = 0;
  const auto send_control = [&](wire::ControlFrame f, std::uint64_t t_ns) {
    f.seq = control_seq++;
    f.t_ns = t_ns;
    static_cast<void>(link::send_frame(control_sock, f));
  };
  for (const ResolvedParam& p : params) {
    wire::ControlFrame f{};
    f.command = wire::ControlCommand::kSetParam;
    f.param_id = p.id;
    f.param_value = p.value;
    send_control(f, 0);
  }

  timespec deadline{};
  ::clock_gettime(CLOCK_MONOTONIC, &deadline);
  std::uint64_t last_start_ns = 0;
  for (std::uint64_t k = 0; k < n_steps; ++k) {
    const std::uint64_t t_ns = k * period_ns;
    const double t_s = static_cast<double>(t_ns) / kNsPerS;
    if (options.realtime) {
      deadline.tv_nsec += static_cast<long>(period_ns);
      while (deadline.tv_nsec >= static_cast<long>(kNsPerS)) {
        deadline.tv_nsec -= static_cast<long>(kNsPerS);
        ++deadline.tv_sec;
      }
      ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr);
      timespec now{};
      ::clock_gettime(CLOCK_MONOTONIC, &now);
      const std::uint64_t now_ns = static_cast<std::uint64_t>(now.tv_sec) * kNsPerS +
                                   static_cast<std::uint64_t>(now.tv_nsec);
      const std::uint64_t dl_ns = static_cast<std::uint64_t>(deadline.tv_sec) * kNsPerS +
                                  static_cast<std::uint64_t>(deadline.tv_nsec);
      // A miss: the step starts more than one period after its deadline. The schedule then
      // rejoins the grid at now instead of catching up: each step waits for the firmware, which
      // runs on its own 1 kHz grid, so a backlog could never drain and every later step would
      // count as late (haptos-fw gives up overrun slots the same way).
      if (now_ns > dl_ns + period_ns) {
        ++result.deadline_misses;
        deadline = now;
      }
      if (last_start_ns != 0) {
        result.cycle_ns.push_back(static_cast<std::uint32_t>(now_ns - last_start_ns));
      }
      last_start_ns = now_ns;
    }
    while (next_control < s.controls.size() &&
           step_of(s.controls[next_control].t_s, s.run.rate_Hz) <= k) {
      send_control(control_frame(s.controls[next_control]), t_ns);
      ++next_control;
    }

    const StepInjection inj = injection_at(faults, k);
    board->inject(inj);
    const HandStep hand = hand_step(world, t_s, period_s, inj.deadman_release);
    board->present(world, hand, t_ns);

    LinkInputs inputs;
    inputs.t_sim_ns = t_ns + inj.late_ns;
    inputs.sim_step = static_cast<std::uint32_t>(k);
    inputs.lockstep = !options.realtime;
    inputs.hand = &hand;
    inputs.dropped = inj.drop;
    inputs.corrupt = inj.corrupt;

    bool served = false;
    if (!inj.stall) {
      const auto timeout = options.realtime ? std::chrono::nanoseconds(period_ns)
                                            : std::chrono::nanoseconds(kLockstepStepTimeout);
      served = board->serve(inputs, timeout);
      if (!served && !options.realtime) {
        throw std::runtime_error("haptos-fw did not finish cycle " + std::to_string(k) +
                                 (firmware.running()
                                     ? " within " + std::to_string(kLockstepStepTimeout.count()) + " s"
                                     : std::string(" (it exited)")));
      }
      if (served) {
        trace.served_steps.push_back(k);
      }
    } else {
      board->idle();
    }
    drain_telemetry(telemetry_sock, 0, t_ns, recording, trace);

    StepSample sample = sample_of(world, k, t_s, hand);
    sample.power_on = board->power_on();
    sample.watchdog_tripped = board->watchdog_tripped();
    sample.served = served;
    sample.injected = inj.any();
    sample.tau_dac_Nm = board->torques_Nm();
    trace.steps.push_back(sample);
    step_plant(world, sample.tau_dac_Nm, sample.power_on, board->holds_plant(t_s), hand, period_s);

    if (!options.quiet && k > 0 && k % s.run.rate_Hz == 0) {
      const TelemetrySample* last = trace.telemetry.empty() ? nullptr : &trace.telemetry.back();
      const double wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
      std::fprintf(stderr, "simboard: t = %5.1f s  %7.0f steps/s  state %-9s  faults 0x%08X\n",
                   t_s, static_cast<double>(k) / wall_s,
                   last != nullptr ? state_name(last->safety_state) : "-",
                   last != nullptr ? last->fault_latched : 0U);
    }
  }
  drain_telemetry(telemetry_sock, kTailDrain_ns, n_steps * period_ns, recording, trace);

  // Stop: SIGINT, then keep serving snapshots (the arm held where it is, time running on) so the
  // firmware's blocking read returns, it sees the signal and ships its safe-stop writes.
  firmware.interrupt();
  const auto stop_deadline = std::chrono::steady_clock::now() + kFirmwareStopGrace;
  std::uint64_t k = n_steps;
  const HandStep still = hand_step(world, static_cast<double>(k * period_ns) / kNsPerS, period_s,
                                   false);
  while (firmware.running() && std::chrono::steady_clock::now() < stop_deadline) {
    LinkInputs inputs;
    inputs.t_sim_ns = k * period_ns;
    inputs.sim_step = static_cast<std::uint32_t>(k);
    inputs.lockstep = !options.realtime;
    inputs.hand = &still;
    board->present(world, still, inputs.t_sim_ns);
    static_cast<void>(board->serve(inputs, kShutdownServeTimeout));
    drain_telemetry(telemetry_sock, 0, inputs.t_sim_ns, recording, trace);
    ++k;
  }
  result.firmware_killed = firmware.running();
  result.firmware_exit = firmware.kill_and_wait();
  drain_telemetry(telemetry_sock, 0, k * period_ns, recording, trace);
  trace.rejected_datagrams += board->rejected_datagrams();
  trace.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_wall0).count();
  link::udp_close(telemetry_sock);
  link::udp_close(control_sock);
  match_telemetry_to_steps(trace);
  return result;
}

}  // namespace haptos::simboard
