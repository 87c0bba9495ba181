// The UR5e scenario runner (ur_scenario_run.hpp); the checks are in ur_scenario_checks.cpp.
#include "haptos/devices/rtde/ur_scenario_run.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/devices/optoforce/optoforce_sensor.hpp"
#include "haptos/devices/rtde/rtde_server.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/operator/operator_model.hpp"
#include "haptos/telemetry/recording.hpp"
#include "ur_scenario_checks.hpp"

extern char** environ;

namespace haptos::sim::devices::rtde {
namespace {

namespace sl = boards::sim_link;
namespace opto = haptos::devices::optoforce;
// The controller's 2 ms cycle in ns: the recording's receive times.
constexpr std::uint64_t kCyclePeriod_ns = 2'000'000;

constexpr std::uint8_t kStateIdle = 1;    // safety::SafetyState::kIdle
constexpr std::uint8_t kStateActive = 3;  // safety::SafetyState::kActive
// The arm request is repeated this often (in cycles) until the supervisor is active.
constexpr std::uint64_t kArmRetryCycles = 25;
// The firmware serves a little longer than the scenario's hooks record; its exit ends the run.
constexpr int kExitWait_ms = 60'000;
// A lockstep run takes well under this many wall seconds per simulated second (about 1 measured);
// beyond it the firmware counts as hung.
constexpr double kWallPerSimLimit = 20.0;
constexpr int kServerGrace_ms = 500;
// The firmware runs this many robot periods past the scenario's duration, and the run is judged
// over [0, duration] only. How the last command meets the firmware's exit (the server may see the
// close before or after that command, and then steps the arm without it) depends on the host's
// scheduling; inside the judged window every step has a command, so the verdict is deterministic.
constexpr int kTeardownPeriods = 4;
constexpr std::uint64_t kOptoConfigPoll_ns = 100'000'000;
constexpr int kOptoConfigPolls = 100;  // 10 s for the firmware to start and send its command

pid_t spawn_fw(const std::vector<std::string>& args, const std::string& log_path) {
  std::vector<char*> argv;
  for (const std::string& a : args) {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + args[0]);
  }
  return pid;
}

sl::UdpSocket bind_local() {
  sl::UdpAddress a{};
  sl::ErrorText e{};
  if (!sl::parse_udp_url("udp://127.0.0.1:0", true, a, e)) {
    throw std::runtime_error(std::string("udp: ") + e.c_str());
  }
  sl::UdpSocket s{};
  if (sl::udp_bind(s, a) != sl::UdpResult::kOk) {
    throw std::runtime_error(std::string("udp bind: ") + s.error.c_str());
  }
  return s;
}

// The handle's reference path: the start pose, then each waypoint (dq_rad: the pose of q0 + dq;
// dp_m: the previous waypoint's pose moved by dp).
hand::OperatorModel make_hand(const UrScenario& s, const model::RobotModelD& robot,
                              const model::PoseD& T_start) {
  hand::OperatorScript script;
  script.interpolation = hand::Interpolation::kMinJerk;
  script.impedance.stiffness_N_per_m = s.stiffness_N_per_m;
  script.impedance.damping_N_s_per_m = s.damping_N_s_per_m;
  script.impedance.orientation = s.orientation;
  script.impedance.rot_stiffness_Nm_per_rad = s.rot_stiffness_Nm_per_rad;
  script.impedance.rot_damping_Nm_s_per_rad = s.rot_damping_Nm_s_per_rad;
  script.impedance.max_force_N = s.max_force_N;
  script.path.push_back({0.0, T_start.p, T_start.R});
  model::RobotDataD d = model::make_data(robot);
  for (const UrWaypoint& w : s.path) {
    hand::Waypoint p = script.path.back();
    p.t_s = w.t_s;
    if (w.joint) {
      model::JointVector q(static_cast<Eigen::Index>(kScenarioJoints));
      for (std::size_t j = 0; j < kScenarioJoints; ++j) {
        q[static_cast<Eigen::Index>(j)] = s.q0_rad[j] + w.dq_rad[j];
      }
      model::forward_kinematics(robot, d, q);
      p.p_base_m = d.T_base_tool.p;
      p.R_base = d.T_base_tool.R;
    } else {
      p.p_base_m += w.dp_m;
    }
    if (p.t_s > 0.0) {
      script.path.push_back(p);
    }
  }
  script.default_mode = hand::HandMode::kSpring;
  if (s.grab_s > 0.0) {
    script.segments.push_back(
        {0.0, s.grab_s, hand::HandMode::kOff, hand::Vector6::Zero(), hand::Vector6::Zero()});
  }
  for (const UrPush& p : s.pushes) {
    hand::Vector6 w = hand::Vector6::Zero();
    w.head<3>() = p.force_N;
    script.segments.push_back({p.t0_s, p.t1_s,
                               p.spring ? hand::HandMode::kSpringAndForce : hand::HandMode::kForce,
                               w, w});
  }
  std::sort(script.segments.begin(), script.segments.end(),
            [](const hand::HandSegment& a, const hand::HandSegment& b) { return a.t_begin_s < b.t_begin_s; });
  // The switch is held the whole run but for the scenario's releases.
  double from = 0.0;
  const double end = s.duration_s + 1.0;
  for (const UrFault& f : s.faults) {
    if (f.kind == UrFaultKind::kDeadmanRelease) {
      script.deadman_held.push_back({from, f.t_s});
      from = f.t_s + f.duration_s;
    }
  }
  script.deadman_held.push_back({from, end});
  return hand::make_operator_model(std::move(script));
}

std::string fw_config_text(const UrScenario& s) {
  std::string text = "[tool]\nname = \"" + s.tool + "\"\n[tool.params]\n";
  for (const auto& [k, v] : s.params) {
    text += k + " = " + std::to_string(v) + "\n";
  }
  return text;
}

}  // namespace

int run_ur_scenario(const UrScenario& s, const UrRunOptions& o) {
  const std::filesystem::path out(o.out_dir);
  std::filesystem::create_directories(out);
  const auto wall_start = std::chrono::steady_clock::now();

  ControllerOptions co;
  co.q0_rad = s.q0_rad;
  co.gravity_by_controller = s.controller_gravity;
  ServerOptions so;
  so.port = 0;
  so.lockstep = true;
  RtdeServer server(so, make_controller(o.models_dir, co));

  opto::OptoSensorOptions oo;
  oo.seed = s.seed;
  oo.noise_sigma *= s.sensor_noise_scale;
  oo.drift_sigma_per_sqrt_s *= s.sensor_drift_scale;
  opto::OptoSensor sensor = opto::make_opto_sensor(oo);
  sl::UdpSocket opto_socket = bind_local();
  sl::UdpSocket telemetry = bind_local();
  sl::UdpSocket control_probe = bind_local();
  const std::uint16_t control_port = control_probe.local.port;
  sl::udp_close(control_probe);

  const Ur5eController& c0 = server.controller();
  const model::PoseD T_start = plant::handle_pose(c0.state);
  const hand::OperatorModel hand_model = make_hand(s, c0.plant.robot, T_start);

  const std::string config_path = (out / "fw.toml").string();
  {
    std::ofstream cfg(config_path);
    cfg << fw_config_text(s);
  }
  const double fw_duration_s = s.duration_s + kTeardownPeriods * kControlPeriod_s;
  const pid_t fw = spawn_fw(
      {o.fw_path, "--board",
       "ur5e@127.0.0.1:" + std::to_string(server.port()) +
           ",opto=" + std::to_string(opto_socket.local.port),
       "--robot", "ur5e", "--lockstep", "--rate", std::to_string(s.rate_Hz),
       "--telemetry-decimation", "1", "--duration",
       std::to_string(fw_duration_s), "--config", config_path, "--telemetry",
       "udp://127.0.0.1:" + std::to_string(telemetry.local.port), "--control",
       "udp://127.0.0.1:" + std::to_string(control_port)},
      (out / "fw.log").string());

  // The OptoForce's config command comes during the firmware's setup, before any step: answered
  // here while the server's loop answers the RTDE setup.
  std::atomic<bool> opto_ready{false};
  std::thread opto_thread([&]() {
    for (int i = 0; i < kOptoConfigPolls; ++i) {
      std::array<std::uint8_t, 64> buf{};
      std::size_t n = 0;
      if (sl::udp_recv(opto_socket, buf.data(), buf.size(), kOptoConfigPoll_ns, n) ==
          sl::UdpResult::kOk) {
        const auto reply = opto::opto_configure(sensor, buf.data(), n);
        static_cast<void>(sl::udp_send(opto_socket, reply.data(), reply.size()));
        opto_ready.store(true);
        return;
      }
    }
  });

  sl::UdpAddress control_address{};
  sl::ErrorText error{};
  static_cast<void>(sl::parse_udp_url(("udp://127.0.0.1:" + std::to_string(control_port)).c_str(),
                                      false, control_address, error));
  sl::UdpSocket control{};
  static_cast<void>(sl::udp_connect(control, control_address));

  RunRecord rec;
  // Every frame haptos-fw sends, as the sim board keeps them (host/telemetry format): what
  // `haptos-viz --replay` and `haptos plot` read; receive time = simulated time of the cycle.
  haptos::telemetry::RecordingWriter recording(out / "recording.htrec");
  std::uint8_t state = 0;
  std::uint64_t last_arm_step = 0;
  bool armed_once = false;
  bool stopped = false;
  // Half a period of slack: t is a multiple of the period, duration_s a decimal.
  const double judged_until_s = s.duration_s + 0.5 * kControlPeriod_s;
  server.set_scenario_hook([&](Ur5eController& c) -> Delivery {
    const double t = static_cast<double>(c.steps) * kControlPeriod_s;
    for (int i = 0; i < 64; ++i) {
      wire::AnyFrame any{};
      std::array<std::uint8_t, sl::kRecvBuffer_B> bytes{};
      const sl::FrameRecv r = sl::recv_any_frame_bytes(telemetry, 0, bytes.data(), bytes.size(), any);
      if (r.io != sl::UdpResult::kOk) {
        break;
      }
      if (r.decode == wire::DecodeReason::kOk) {
        static_cast<void>(recording.append(c.steps * kCyclePeriod_ns, bytes.data(), r.n_B));
      }
      if (r.decode == wire::DecodeReason::kOk && any.kind == wire::FrameKind::kTelemetry &&
          t - kControlPeriod_s <= judged_until_s) {
        rec.telemetry.push_back(telemetry_row(any.telemetry, t - kControlPeriod_s));
        state = any.telemetry.safety_state;
      }
    }
    armed_once = armed_once || state == kStateActive;
    if (!armed_once && t >= s.arm_s && state == kStateIdle &&
        c.steps >= last_arm_step + kArmRetryCycles) {
      wire::ControlFrame arm{};
      arm.command = wire::ControlCommand::kArm;
      static_cast<void>(sl::send_frame(control, arm));
      last_arm_step = c.steps;
    }
    const model::PoseD& T = plant::handle_pose(c.state);
    const model::Vector6 w = hand::operator_wrench(hand_model, t, T, plant::handle_twist(c.state));
    c.F_hand_base = w;
    if (!c.hand) {
      c.hand = [&hand_model](const plant::PlantState& st) {
        return hand::operator_wrench(hand_model, st.t_s, plant::handle_pose(st),
                                     plant::handle_twist(st));
      };
    }
    c.options.deadman_held = hand::deadman_held(hand_model, t);
    Delivery send = Delivery::kSend;
    for (const UrFault& f : s.faults) {
      const bool now = t >= f.t_s && t < f.t_s + kControlPeriod_s;
      if (f.kind == UrFaultKind::kProtectiveStop && now && !stopped) {
        protective_stop(c, "scenario: protective stop at t = " + std::to_string(f.t_s) + " s");
        stopped = true;
      }
      const bool within = t >= f.t_s && t < f.t_s + static_cast<double>(f.packets) * kControlPeriod_s;
      if (f.kind == UrFaultKind::kPacketLoss && within) {
        send = Delivery::kWithhold;
      }
      if (f.kind == UrFaultKind::kLatePackets && within && send == Delivery::kSend) {
        send = Delivery::kHold;
      }
    }
    if (opto_ready.load()) {
      if (const auto frame = opto::opto_sample(sensor, t, kControlPeriod_s, w, T,
                                               plant::sensor_pose(c.state))) {
        static_cast<void>(sl::udp_send(opto_socket, frame->data(), frame->size()));
      }
    }
    if (t <= judged_until_s) {
      rec.plant.push_back(plant_row(c, t, T));
      rec.protective_stops = c.protective_stops;
      rec.stop_reason = c.stop_reason;
    }
    return send;
  });
  // The firmware's exit ends the run (the server also returns once its client has left); one
  // that never connects or hangs is killed after kExitWait_ms beyond the scenario's length.
  std::atomic<bool> stop{false};
  std::atomic<int> fw_status{-1};
  std::thread reaper([&]() {
    const auto limit_ms = static_cast<int>(s.duration_s * kWallPerSimLimit * 1e3) + kExitWait_ms;
    fw_status.store(wait_child_exit(fw, limit_ms));
    std::this_thread::sleep_for(std::chrono::milliseconds(kServerGrace_ms));
    stop.store(true);
  });
  server.run(stop);
  reaper.join();
  opto_thread.join();
  rec.fw_status = fw_status.load();
  rec.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  sl::udp_close(opto_socket);
  sl::udp_close(telemetry);
  sl::udp_close(control);
  recording.commit();
  write_plant_csv(rec, (out / "plant.csv").string());
  write_telemetry_csv(rec, (out / "telemetry.csv").string());
  const Verdict v = check_run(s, rec);
  write_summary(s, rec, v, out);
  print_verdict(s, rec, v, o.quiet);
  return v.passed ? 0 : 1;
}

int wait_child_exit(pid_t pid, int timeout_ms) {
  for (int waited = 0; waited < timeout_ms; waited += 10) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

}  // namespace haptos::sim::devices::rtde
