// End to end over RTDE (label hil): haptos-fw --board ur5e@127.0.0.1:P --robot ur5e --tool gravity
// --lockstep against haptos-ursim --lockstep, armed over the control port, judged on the plant's
// CSV. Two setups:
//   * --controller-gravity off: the emulated direct_torque adds nothing, so the arm is held only
//     by the firmware's fixed-point g(q) reaching the plant every 2 ms through the board, the
//     registers and the emulated program — the torque must match the plant's g(q);
//   * --controller-gravity on (the real UR): the tool runs with gravity_permille = 0 and the arm
//     must not drift.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/devices/rtde/ur_scenario_run.hpp"
#include "haptos/wire/control_frame.hpp"

extern char** environ;

namespace sl = haptos::boards::sim_link;
namespace wire = haptos::wire;
namespace rtde = haptos::sim::devices::rtde;

namespace {

constexpr double kDuration_s = 3.0;
constexpr double kMinTorqueMode_s = 2.0;
constexpr std::uint8_t kSafetyIdle = 1;    // safety::SafetyState::kIdle
constexpr std::uint8_t kSafetyActive = 3;  // safety::SafetyState::kActive
// The supervisor ramps the torque in and limits its rate: the full g(q) is through after about
// 15 ms (measured: 20 N·m on the shoulder at 3 N·m per 2 ms package); compare from 50 ms on.
constexpr std::size_t kRampRows = 25;
// The gravity tool's g(q) is the firmware's fixed-point RNEA of the same URDF; what reaches the
// plant is that torque as the mean of two 1 ms sub-cycles, rounded to 1 µN·m on the wire, applied
// over the next 2 ms while the arm moves. 0.01 N·m is 0.05 % of the shoulder's 20 N·m.
constexpr double kTorqueTol_Nm = 0.01;
// The frictionless plant coasts once the torque is in (what the ramp lets through unbalanced
// stays in it: 0.3 rad in about 0.35 s) and drifts into the supervisor's soft-limit and
// singularity fields, which add torque on purpose (a clean-clone run once saw 21 N·m of them):
// g(q) alone is compared while every joint is within this of where torque mode began, over at
// least kMinComparedRows packages (179-190 measured). When the firmware arms depends on the wall clock (the
// arm request goes out when telemetry shows idle), so the window is found in the run itself.
constexpr double kComparedDrift_rad = 0.3;
constexpr std::size_t kMinComparedRows = 100;  // 0.2 s at 500 Hz
// Controller gravity on, the tool adds nothing (the UR5e model has no friction): the arm holds by
// the controller alone; 10 µrad allows for the firmware's rounding of a zero torque plus
// integration error over 3 s, far below one count of any real UR encoder (~ 0.1 mrad).
constexpr double kDriftTol_rad = 1e-5;

struct Child {
  pid_t pid = -1;
  int stdout_fd = -1;
};

Child spawn(const std::vector<std::string>& args, bool pipe_stdout) {
  std::vector<char*> argv;
  for (const std::string& a : args) {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  int fds[2] = {-1, -1};
  if (pipe_stdout) {
    EXPECT_EQ(::pipe(fds), 0);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
  }
  Child c;
  EXPECT_EQ(posix_spawn(&c.pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  if (pipe_stdout) {
    ::close(fds[1]);
    c.stdout_fd = fds[0];
  }
  return c;
}

std::string read_line(int fd) {
  std::string line;
  char ch = 0;
  while (::read(fd, &ch, 1) == 1 && ch != '\n') {
    line += ch;
  }
  return line;
}

std::uint16_t free_udp_port() {
  sl::UdpAddress a{};
  sl::ErrorText e{};
  EXPECT_TRUE(sl::parse_udp_url("udp://127.0.0.1:0", true, a, e));
  sl::UdpSocket s{};
  EXPECT_EQ(sl::udp_bind(s, a), sl::UdpResult::kOk);
  const std::uint16_t port = s.local.port;
  sl::udp_close(s);
  return port;
}

std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      row.push_back(std::stod(cell));
    }
    rows.push_back(row);
  }
  return rows;
}

// One lockstep run: haptos-ursim and haptos-fw --tool gravity with `config` (TOML), armed over
// the control port as soon as the supervisor is idle. Returns the plant's CSV rows.
struct GravityRun {
  std::vector<std::vector<double>> rows;
  bool active = false;
  int fw_status = -1;
  int sim_status = -1;
  std::string summary;
};

GravityRun run_gravity(const std::string& controller_gravity, const std::string& config_text,
                const std::string& name) {
  GravityRun run;
  const std::string dir = ::testing::TempDir();
  const std::string csv = dir + "/" + name + ".csv";
  const std::string config = dir + "/" + name + ".toml";
  {
    std::ofstream toml(config);
    toml << config_text;
  }
  Child sim = spawn({HAPTOS_URSIM_PATH, "--port", "0", "--lockstep", "--duration",
                     std::to_string(kDuration_s + 1.0), "--controller-gravity", controller_gravity,
                     "--out", csv},
                    true);
  const std::string banner = read_line(sim.stdout_fd);
  const std::string prefix = "haptos-ursim: listening on 127.0.0.1:";
  EXPECT_EQ(banner.rfind(prefix, 0), 0U) << banner;
  const std::string port = banner.substr(prefix.size());

  sl::UdpAddress telemetry_address{};
  sl::ErrorText error{};
  EXPECT_TRUE(sl::parse_udp_url("udp://127.0.0.1:0", true, telemetry_address, error));
  sl::UdpSocket telemetry{};
  EXPECT_EQ(sl::udp_bind(telemetry, telemetry_address), sl::UdpResult::kOk);
  const std::uint16_t control_port = free_udp_port();
  Child fw = spawn({HAPTOS_FW_PATH, "--board", "ur5e@127.0.0.1:" + port, "--robot", "ur5e",
                    "--tool", "gravity", "--lockstep", "--duration", std::to_string(kDuration_s),
                    "--config", config, "--telemetry",
                    "udp://127.0.0.1:" + std::to_string(telemetry.local.port), "--control",
                    "udp://127.0.0.1:" + std::to_string(control_port)},
                   false);
  sl::UdpAddress control_address{};
  EXPECT_TRUE(sl::parse_udp_url(("udp://127.0.0.1:" + std::to_string(control_port)).c_str(), false,
                                control_address, error));
  sl::UdpSocket control{};
  EXPECT_EQ(sl::udp_connect(control, control_address), sl::UdpResult::kOk);
  // Arm as soon as the supervisor is idle (telemetry), and keep asking until it is active.
  for (int i = 0; i < 2000 && !run.active; ++i) {
    wire::AnyFrame any{};
    const sl::FrameRecv r = sl::recv_any_frame(telemetry, 5'000'000, any);
    if (r.io == sl::UdpResult::kOk && r.decode == wire::DecodeReason::kOk &&
        any.kind == wire::FrameKind::kTelemetry) {
      run.active = any.telemetry.safety_state == kSafetyActive;
      if (any.telemetry.safety_state == kSafetyIdle) {
        wire::ControlFrame arm{};
        arm.command = wire::ControlCommand::kArm;
        static_cast<void>(sl::send_frame(control, arm));
      }
    }
  }
  run.fw_status = rtde::wait_child_exit(fw.pid, 60000);
  run.sim_status = rtde::wait_child_exit(sim.pid, 60000);
  run.summary = read_line(sim.stdout_fd);
  ::close(sim.stdout_fd);
  sl::udp_close(telemetry);
  sl::udp_close(control);
  run.rows = read_csv(csv);
  return run;
}

// CSV columns (haptos-ursim): t, q0..5, qd0..5, tau_applied0..5, tau_command0..5, g0..5,
// torque_mode, safety_mode, runtime_state.
constexpr std::size_t kQ = 1;
constexpr std::size_t kCommand = 19;
constexpr std::size_t kGravity = 25;
constexpr std::size_t kTorqueMode = 31;
constexpr std::size_t kJoints = 6;
constexpr double kPeriod_s = 0.002;

std::size_t first_torque_row(const GravityRun& run) {
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    if (run.rows[i][kTorqueMode] == 1.0) {
      return i;
    }
  }
  return run.rows.size();
}

// The controller does not compensate gravity: the firmware's fixed-point g(q) must reach the
// plant. Compared after the supervisor's torque ramp and rate limit have let the full torque
// through (kRampRows).
TEST(Ur5eGravityHil, TheFirmwaresGravityTorqueReachesThePlant) {
  // A 2 ms arming ramp keeps the frictionless arm's sag while the torque ramps in small.
  const GravityRun run = run_gravity("off", "[limits]\narm_ramp_ns = 2000000\n", "gravity_off");
  EXPECT_TRUE(run.active) << "the supervisor never became active";
  EXPECT_EQ(run.fw_status, 0);
  EXPECT_EQ(run.sim_status, 0);
  EXPECT_NE(run.summary.find("protective stops 0"), std::string::npos) << run.summary;
  const std::size_t first = first_torque_row(run);
  ASSERT_LT(first + kRampRows, run.rows.size());
  double worst_Nm = 0.0;
  std::size_t torque_rows = 0;
  std::size_t compared_rows = 0;
  bool near_start = true;
  for (std::size_t i = first + kRampRows; i < run.rows.size(); ++i) {
    const std::vector<double>& r = run.rows[i];
    torque_rows += r[kTorqueMode] == 1.0 ? 1U : 0U;
    for (std::size_t j = 0; j < kJoints; ++j) {
      near_start = near_start && std::abs(r[kQ + j] - run.rows[first][kQ + j]) <= kComparedDrift_rad;
    }
    if (!near_start) {
      continue;
    }
    ++compared_rows;
    for (std::size_t j = 0; j < kJoints; ++j) {
      worst_Nm = std::max(worst_Nm, std::abs(r[kCommand + j] - r[kGravity + j]));
    }
  }
  EXPECT_GE(compared_rows, kMinComparedRows) << "the arm left the start pose too soon";
  const double torque_mode_s = static_cast<double>(torque_rows) * kPeriod_s;
  std::printf("ur5e gravity over RTDE (controller gravity off): %.3f s in torque mode, "
              "max |tau_cmd - g(q)| = %.6f N·m over %zu packages near the start pose\n",
              torque_mode_s, worst_Nm, compared_rows);
  RecordProperty("max_torque_error_Nm", std::to_string(worst_Nm));
  EXPECT_GE(torque_mode_s, kMinTorqueMode_s);
  EXPECT_LT(worst_Nm, kTorqueTol_Nm);
}

// The real controller's setup: direct_torque adds g(q) itself, the gravity tool runs with
// gravity_permille = 0 (boards/ur5e/README.md). The arm must stay where it was armed.
TEST(Ur5eGravityHil, TheArmStaysStillWithTheRealControllersGravity) {
  const GravityRun run = run_gravity("on", "[tool.params]\ngravity_permille = 0\n", "gravity_on");
  EXPECT_TRUE(run.active) << "the supervisor never became active";
  EXPECT_EQ(run.fw_status, 0);
  EXPECT_EQ(run.sim_status, 0);
  EXPECT_NE(run.summary.find("protective stops 0"), std::string::npos) << run.summary;
  const std::size_t first = first_torque_row(run);
  ASSERT_LT(first, run.rows.size());
  double drift_rad = 0.0;
  std::size_t torque_rows = 0;
  for (std::size_t i = first; i < run.rows.size(); ++i) {
    torque_rows += run.rows[i][kTorqueMode] == 1.0 ? 1U : 0U;
    for (std::size_t j = 0; j < kJoints; ++j) {
      drift_rad = std::max(drift_rad, std::abs(run.rows[i][kQ + j] - run.rows[first][kQ + j]));
    }
  }
  const double torque_mode_s = static_cast<double>(torque_rows) * kPeriod_s;
  std::printf("ur5e hold over RTDE (controller gravity on): %.3f s in torque mode, "
              "max drift = %.3e rad\n",
              torque_mode_s, drift_rad);
  RecordProperty("max_drift_rad", std::to_string(drift_rad));
  EXPECT_GE(torque_mode_s, kMinTorqueMode_s);
  EXPECT_LT(drift_rad, kDriftTol_rad);
}

}  // namespace
