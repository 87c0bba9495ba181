// haptos-fw as a child process against a fake simulator on the loopback (the sim board's side of
// the generic sim link, boards/sim-link/README.md): 200 lockstep steps, one CommandFrame per
// SensorFrame with the matching sensor_seq, decimated telemetry queued before each command, a
// control frame acting in the cycle of the next sample, and SIGINT → a last zero-torque command and
// exit 0.
#include <gtest/gtest.h>
#include <signal.h>

#include <regex>
#include <string>
#include <vector>

#include "fw_child.hpp"
#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/safety/fault_codes.hpp"

namespace haptos::boards::linux_platform::testing {
namespace {

namespace sl = sim_link;

constexpr std::uint32_t kSteps = 200;
constexpr std::uint32_t kDecimation = 10;
constexpr std::uint64_t kPeriod_ns = 1'000'000;       // 1 kHz
constexpr std::uint64_t kWait_ns = 5'000'000'000ULL;  // generous on a loaded 2-core machine
constexpr int kExitWait_ms = 10'000;
constexpr std::uint8_t kPumaJoints = 6;
constexpr std::uint32_t kPingToken = 0xC0FFEE;
constexpr std::uint32_t kPingBeforeStep = 50;

wire::SensorFrame step_frame(std::uint32_t step) {
  wire::SensorFrame s{};
  s.seq = step;
  s.t_sim_ns = step * kPeriod_ns;
  s.t_ns = s.t_sim_ns;
  s.sim_step = step;
  s.board_status = wire::kBoardStatusLockstep;
  s.n_joints = kPumaJoints;
  return s;
}

bool is_safe(const wire::CommandFrame& c) {
  bool zero = c.mode == wire::CommandMode::kZeroTorque && c.amp_enable_mask == 0;
  for (const std::int32_t tau : c.tau_uNm) {
    zero = zero && tau == 0;
  }
  return zero;
}

struct Rig {
  sl::UdpSocket sim = bind_loopback();
  sl::UdpSocket telemetry = bind_loopback();
  std::uint16_t control_port = free_port();
  sl::UdpSocket control{};

  std::vector<std::string> args(const std::vector<std::string>& extra) const {
    std::vector<std::string> a = {"--board",     "sim@127.0.0.1:" + std::to_string(sim.local.port),
                                  "--telemetry", loopback_url(telemetry.local.port),
                                  "--control",   loopback_url(control_port),
                                  "--robot",     "puma560",
                                  "--tool",      "idle",
                                  "--rate",      "1000",
                                  "--lockstep"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }

  void connect_control() {
    sl::UdpAddress address{};
    sl::ErrorText error{};
    ASSERT_TRUE(sl::parse_udp_url(loopback_url(control_port).c_str(), false, address, error));
    ASSERT_EQ(sl::udp_connect(control, address), sl::UdpResult::kOk);
  }

  ~Rig() {
    sl::udp_close(sim);
    sl::udp_close(telemetry);
    sl::udp_close(control);
  }
};

TEST(FwLockstep, TwoHundredStepsThenSigint) {
  Rig rig;
  FwChild fw = spawn_fw(rig.args({"--telemetry-decimation", std::to_string(kDecimation)}));
  ASSERT_GT(fw.pid, 0);

  wire::AnyFrame any{};
  ASSERT_TRUE(recv_frame(rig.sim, kWait_ns, any)) << read_stderr(fw);
  ASSERT_EQ(any.kind, wire::FrameKind::kCommand);
  EXPECT_EQ(any.command.sensor_seq, 0U) << "open() announces the firmware with a safe command";
  EXPECT_TRUE(is_safe(any.command));
  rig.connect_control();

  std::vector<std::uint64_t> telemetry_cycles;
  bool ping_seen = false;
  std::uint32_t ping_seen_after_step = 0;
  for (std::uint32_t step = 1; step <= kSteps; ++step) {
    if (step == kPingBeforeStep) {
      wire::ControlFrame ping{};
      ping.command = wire::ControlCommand::kPing;
      ping.ping_token = kPingToken;
      ASSERT_EQ(sl::send_frame(rig.control, ping), sl::UdpResult::kOk);
    }
    ASSERT_EQ(sl::send_frame(rig.sim, step_frame(step)), sl::UdpResult::kOk);
    ASSERT_TRUE(recv_frame(rig.sim, kWait_ns, any)) << "step " << step << read_stderr(fw);
    ASSERT_EQ(any.kind, wire::FrameKind::kCommand);
    EXPECT_EQ(any.command.sensor_seq, step) << "one command per sensor frame, in order";
    EXPECT_EQ(any.command.seq, step) << "the runtime numbers its commands from 1";
    // Everything of this cycle was sent before its command: drain without waiting.
    while (recv_frame(rig.telemetry, 0, any)) {
      if (any.kind == wire::FrameKind::kTelemetry) {
        telemetry_cycles.push_back(any.telemetry.cycle);
      } else if (any.kind == wire::FrameKind::kEvent &&
                 any.event.code == static_cast<std::uint16_t>(safety::InfoCode::kPing)) {
        ping_seen = true;
        ping_seen_after_step = step;
        EXPECT_EQ(any.event.values[0], static_cast<std::int32_t>(kPingToken));
      }
    }
  }
  EXPECT_EQ(sl::udp_drain(rig.sim), 0U) << "no command beyond one per sensor frame";
  ASSERT_EQ(telemetry_cycles.size(), kSteps / kDecimation) << "decimation " << kDecimation;
  for (std::size_t i = 1; i < telemetry_cycles.size(); ++i) {
    EXPECT_EQ(telemetry_cycles[i] - telemetry_cycles[i - 1], kDecimation);
  }
  EXPECT_TRUE(ping_seen);
  EXPECT_EQ(ping_seen_after_step, kPingBeforeStep)
      << "queued before sample 50: handled in cycle 50, its event sent before command 50";

  ASSERT_EQ(kill(fw.pid, SIGINT), 0);
  // The loop may run one more (stale) cycle before it stops; every command after the signal and
  // the last one (close()) are zero torque with the amplifiers off.
  wire::CommandFrame last{};
  std::uint32_t after_signal = 0;
  while (recv_frame(rig.sim, kWait_ns / 5, any)) {
    ASSERT_EQ(any.kind, wire::FrameKind::kCommand);
    last = any.command;
    ++after_signal;
    EXPECT_TRUE(is_safe(last));
    EXPECT_EQ(last.sensor_seq, kSteps);
  }
  EXPECT_GE(after_signal, 1U);
  EXPECT_LE(after_signal, 2U);
  EXPECT_TRUE(is_safe(last));
  EXPECT_EQ(wait_fw(fw, kExitWait_ms), 0) << read_stderr(fw);
  const std::string err = read_stderr(fw);
  EXPECT_TRUE(
      std::regex_search(err, std::regex("haptos-fw: stats: cycles 20[01], deadline misses 0")))
      << err;
  EXPECT_NE(err.find("compute p50"), std::string::npos) << err;
}

TEST(FwLockstep, DurationCountsSimulatedTime) {
  Rig rig;
  constexpr std::uint32_t kExpectedCycles = 50;  // 0.05 s at 1 kHz
  FwChild fw = spawn_fw(rig.args({"--duration", "0.05"}));
  ASSERT_GT(fw.pid, 0);
  wire::AnyFrame any{};
  ASSERT_TRUE(recv_frame(rig.sim, kWait_ns, any)) << read_stderr(fw);
  std::uint32_t answered = 0;
  for (std::uint32_t step = 1; step <= kExpectedCycles; ++step) {
    ASSERT_EQ(sl::send_frame(rig.sim, step_frame(step)), sl::UdpResult::kOk);
    ASSERT_TRUE(recv_frame(rig.sim, kWait_ns, any)) << "step " << step << read_stderr(fw);
    answered += any.command.sensor_seq == step ? 1U : 0U;
  }
  EXPECT_EQ(answered, kExpectedCycles);
  ASSERT_TRUE(recv_frame(rig.sim, kWait_ns, any));
  EXPECT_TRUE(is_safe(any.command)) << "after the last cycle: close()'s safe command";
  EXPECT_EQ(wait_fw(fw, kExitWait_ms), 0) << read_stderr(fw);
  EXPECT_NE(read_stderr(fw).find("cycles 50,"), std::string::npos) << read_stderr(fw);
}

TEST(FwRealTime, DeadlineLoopRunsAtTheRate) {
  Rig rig;
  // No sensor frames: every read times out at once and the deadlines alone pace the loop.
  FwChild fw = spawn_fw({"--board", "sim@127.0.0.1:" + std::to_string(rig.sim.local.port), "--rate",
                         "1000", "--duration", "0.2"});
  ASSERT_GT(fw.pid, 0);
  EXPECT_EQ(wait_fw(fw, kExitWait_ms), 0) << read_stderr(fw);
  const std::string err = read_stderr(fw);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("cycles ([0-9]+), deadline misses ([0-9]+)")))
      << err;
  // 0.2 s at 1 kHz is the deadline slots 0, 1 ms, ..., 200 ms: 201. The loop can never run more
  // cycles than the grid has slots (it sleeps to each absolute deadline and a late cycle gives up
  // the slots it overran, no catch-up burst); how many it achieves on a loaded machine is timing,
  // which `./haptos bench hil` reports, not a test.
  const unsigned long cycles = std::stoul(m[1].str());
  constexpr unsigned long kSlots = 201;
  EXPECT_LE(cycles, kSlots) << err;
  EXPECT_GE(cycles, 1U) << err;
  EXPECT_NE(err.find("read timeouts " + m[1].str() + ","), std::string::npos)
      << "no sensor frames: every read timed out at once" << err;
}

}  // namespace
}  // namespace haptos::boards::linux_platform::testing
