// Ur5eBoard against a scripted controller (fake_controller.hpp): the refusals at open(), the
// SensorFrames built from data packages (sub-cycles, seq from the controller clock), missed and
// late packages, protective stop and dead-man bits, the torque registers it writes, and the
// --board spec's one-line errors.
#include <gtest/gtest.h>

#include <bit>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "fake_controller.hpp"
#include "haptos/boards/ur5e/ieee754.hpp"
#include "haptos/boards/ur5e/ur5e_board.hpp"
#include "haptos/boards/ur5e/urscript_text.hpp"

namespace ur = haptos::boards::ur5e;
namespace wire = haptos::wire;
using haptos::boards::IoResult;
using ur::testing::FakeController;
using ur::testing::FakePolicy;
using ur::testing::FakeSample;

namespace {

constexpr std::uint32_t kLoopback = 0x7F000001;

ur::Ur5eBoardConfig config_for(const FakeController& fake, bool lockstep) {
  ur::Ur5eBoardConfig c{};
  c.ipv4 = kLoopback;
  c.port = fake.port();
  c.lockstep = lockstep;
  c.rate_Hz = 1000;
  return c;
}

std::string open_error(FakePolicy policy) {
  FakeController fake(std::move(policy));
  ur::Ur5eBoard board(config_for(fake, true));
  EXPECT_EQ(board.open(), IoResult::kError);
  return board.last_error();
}

// Opens the board against the fake and answers package 0 (sample s) in its two sub-cycles.
void answer_first_package(FakeController& fake, ur::Ur5eBoard& board, const FakeSample& s) {
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  ASSERT_TRUE(fake.wait_started());
  fake.send(s);
  wire::SensorFrame f{};
  wire::CommandFrame c{};
  for (int k = 0; k < 2; ++k) {
    ASSERT_EQ(board.read(f), IoResult::kOk) << board.last_error();
    ASSERT_EQ(board.write(c), IoResult::kOk);
  }
}

TEST(Ur5eBoard, RefusesAControllerWithoutDirectTorque) {
  FakePolicy p;
  p.version = {5, 11, 1, 108318};
  EXPECT_EQ(open_error(p),
            "ur5e board: controller 5.11.1.108318 is too old: direct_torque needs PolyScope >= "
            "5.23 (or >= 10.10)");
}

TEST(Ur5eBoard, RefusesWhenProtocolTwoIsRefused) {
  FakePolicy p;
  p.accept_protocol = false;
  EXPECT_EQ(open_error(p), "ur5e board: the controller refused RTDE protocol version 2");
}

TEST(Ur5eBoard, NamesTheOutputVariableThatIsNotFound) {
  FakePolicy p;
  p.type_override["actual_TCP_pose"] = ur::VarType::kNotFound;
  EXPECT_EQ(open_error(p),
            "ur5e board: output variable 'actual_TCP_pose' is NOT_FOUND on this controller "
            "(expected VECTOR6D)");
}

TEST(Ur5eBoard, NamesTheInputVariableThatIsInUse) {
  FakePolicy p;
  p.type_override["input_int_register_24"] = ur::VarType::kInUse;
  EXPECT_EQ(open_error(p),
            "ur5e board: input variable 'input_int_register_24' is IN_USE (another RTDE client "
            "or a fieldbus owns it; try base=N)");
}

TEST(Ur5eBoard, SetsUpTheDocumentedRecipes) {
  FakeController fake(FakePolicy{});
  ur::Ur5eBoard board(config_for(fake, true));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  ASSERT_TRUE(fake.wait_started());
  const std::vector<std::string> expected = {
      "input_double_register_24", "input_double_register_25", "input_double_register_26",
      "input_double_register_27", "input_double_register_28", "input_double_register_29",
      "input_int_register_24",    "input_int_register_25"};
  EXPECT_EQ(fake.input_names(), expected);
  EXPECT_EQ(board.stats().version.minor, 23U);
}

// Lockstep: two SensorFrames per package; the second extrapolated by q̇ over 1 ms; the mean of
// the two commands goes out as one input package with the counter and the enable flag.
TEST(Ur5eBoard, TwoSubCyclesPerPackageAndOneInputPackage) {
  FakeController fake(FakePolicy{});
  ur::Ur5eBoard board(config_for(fake, true));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  ASSERT_TRUE(fake.wait_started());
  FakeSample s;
  s.q_rad = {0.1, -1.0, 1.0, 0.0, 0.5, -0.25};
  s.qd_rad_per_s = {1.0, 0.0, -2.0, 0.0, 0.0, 0.0};
  fake.send(s);
  wire::SensorFrame f{};
  ASSERT_EQ(board.read(f), IoResult::kOk) << board.last_error();
  EXPECT_EQ(f.seq, 1U);
  EXPECT_EQ(f.t_ns, 0U);
  EXPECT_EQ(f.n_joints, 6U);
  EXPECT_EQ(f.q_urad[0], 100'000);
  EXPECT_EQ(f.q_urad[5], -250'000);
  EXPECT_EQ(f.qd_urad_per_s[2], -2'000'000);
  EXPECT_NE(f.din & wire::kDinDeadmanHeld, 0U);
  EXPECT_EQ(f.board_status & wire::kBoardFaultProtectiveStop, 0U);
  EXPECT_NE(f.board_status & wire::kBoardStatusLockstep, 0U);
  wire::CommandFrame c{};
  c.mode = wire::CommandMode::kTorque;
  c.n_joints = 6;
  c.amp_enable_mask = 0x3F;
  c.tau_uNm = {10'000'000, -2'000'000, 0, 0, 0, 1};
  ASSERT_EQ(board.write(c), IoResult::kOk);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.seq, 2U);
  EXPECT_EQ(f.t_ns, 1'000'000U);
  EXPECT_EQ(f.q_urad[0], 101'000);  // + 1 rad/s · 1 ms
  EXPECT_EQ(f.q_urad[2], 998'000);
  c.tau_uNm = {20'000'000, -2'000'000, 0, 0, 0, 1};
  ASSERT_EQ(board.write(c), IoResult::kOk);
  std::vector<std::vector<std::uint8_t>> in;
  for (int i = 0; i < 100 && in.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    in = fake.inputs();
  }
  ASSERT_EQ(in.size(), 1U);
  ASSERT_EQ(in[0].size(), 6U * 8U + 8U);
  const auto d = [&in](std::size_t k) { return std::bit_cast<double>(ur::load_u64(in[0].data() + 8 * k)); };
  EXPECT_DOUBLE_EQ(d(0), 15.0);  // the mean of 10 and 20 N·m
  EXPECT_DOUBLE_EQ(d(1), -2.0);
  EXPECT_EQ(static_cast<std::int32_t>(ur::load_u32(in[0].data() + 48)), 1);  // counter
  EXPECT_EQ(static_cast<std::int32_t>(ur::load_u32(in[0].data() + 52)), 1);  // enable
  board.close();
}

TEST(Ur5eBoard, AMissedPackageIsASeqGapAndIsCounted) {
  FakeController fake(FakePolicy{});
  ur::Ur5eBoard board(config_for(fake, true));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  ASSERT_TRUE(fake.wait_started());
  FakeSample s;
  wire::SensorFrame f{};
  wire::CommandFrame c{};
  fake.send(s);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  ASSERT_EQ(board.write(c), IoResult::kOk);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  ASSERT_EQ(board.write(c), IoResult::kOk);
  s.t_s += 3 * 0.002;  // two packages never came
  fake.send(s);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.seq, 3U * 2U + 1U);
  EXPECT_EQ(f.t_ns, 6'000'000U);
  EXPECT_EQ(board.stats().missed, 2U);
  EXPECT_NE(std::string(board.last_error()).find("2 data package(s) missed"), std::string::npos);
}

TEST(Ur5eBoard, ALatePackageIsATimeoutInRealTime) {
  FakeController fake(FakePolicy{});
  ur::Ur5eBoard board(config_for(fake, false));
  wire::SensorFrame f{};
  wire::CommandFrame c{};
  FakeSample s;
  ASSERT_NO_FATAL_FAILURE(answer_first_package(fake, board, s));
  // Nothing within 3 ms: a timeout; the command of that cycle answers no frame and is not sent.
  EXPECT_EQ(board.read(f), IoResult::kTimeout);
  EXPECT_EQ(board.write(c), IoResult::kOk);
  EXPECT_EQ(board.stats().timeouts, 1U);
  EXPECT_EQ(board.stats().late, 0U);  // nothing newer had arrived: not late by the robot's clock
  EXPECT_NE(std::string(board.last_error()).find("no data package within 3 ms"), std::string::npos);
  s.t_s += 0.002;
  fake.send(s);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.seq, 3U);  // package 1, sub-cycle 0: the late package did not shift the sub-cycles
  EXPECT_EQ(f.board_status & wire::kBoardStatusLockstep, 0U);
  // The real-time setup input (counter 1) and the one after package 0 (counter 2), no more.
  EXPECT_EQ(board.stats().inputs_sent, 2U);
}

// Real time: package 1 is held back 10 ms and arrives with packages 2 and 3. However many reads
// timed out meanwhile (wall clock), the timestamps say two packages were late and none missed;
// the frame is the newest package's.
TEST(Ur5eBoard, PackagesArrivingWithANewerOneAreLateInRealTime) {
  FakeController fake(FakePolicy{});
  ur::Ur5eBoard board(config_for(fake, false));
  wire::SensorFrame f{};
  wire::CommandFrame c{};
  FakeSample s;
  ASSERT_NO_FATAL_FAILURE(answer_first_package(fake, board, s));
  std::thread burst([&fake, s] {
    constexpr int kHeld_ms = 10;
    std::this_thread::sleep_for(std::chrono::milliseconds(kHeld_ms));
    std::vector<FakeSample> v(3, s);
    for (std::size_t k = 0; k < v.size(); ++k) {
      v[k].t_s += 0.002 * static_cast<double>(k + 1);
      v[k].q_rad[0] = 0.01 * static_cast<double>(k + 1);
    }
    fake.send_burst(v);
  });
  IoResult r = IoResult::kTimeout;
  constexpr int kMaxReads = 1000;  // 3 ms each: far beyond the 10 ms hold
  for (int i = 0; i < kMaxReads && r == IoResult::kTimeout; ++i) {
    r = board.read(f);
    if (r == IoResult::kTimeout) {
      ASSERT_EQ(board.write(c), IoResult::kOk);
    }
  }
  burst.join();
  ASSERT_EQ(r, IoResult::kOk) << board.last_error();
  EXPECT_EQ(board.stats().late, 2U);
  EXPECT_EQ(board.stats().missed, 0U);
  EXPECT_GE(board.stats().timeouts, 1U);
  EXPECT_EQ(f.seq, 3U * 2U + 1U);  // package 3, sub-cycle 0
  EXPECT_EQ(f.q_urad[0], 30'000);
  EXPECT_NE(std::string(board.last_error()).find("2 data package(s) late"), std::string::npos);
}

// Lockstep: no wall time passes, so each late package becomes s = 2 stale reads before the
// newest package's frame (the supervisor's watchdog counts them as in real time); the commands
// of the stale cycles send nothing.
TEST(Ur5eBoard, LatePackagesAreStaleCyclesInLockstep) {
  FakeController fake(FakePolicy{});
  ur::Ur5eBoard board(config_for(fake, true));
  wire::SensorFrame f{};
  wire::CommandFrame c{};
  FakeSample s;
  ASSERT_NO_FATAL_FAILURE(answer_first_package(fake, board, s));
  std::vector<FakeSample> v(4, s);
  for (std::size_t k = 0; k < v.size(); ++k) {
    v[k].t_s += 0.002 * static_cast<double>(k + 1);
  }
  fake.send_burst(v);
  constexpr int kLate = 3;
  constexpr int kSubcycles = 2;
  constexpr std::uint32_t kUntouched = 12345;
  f.seq = kUntouched;
  for (int i = 0; i < kLate * kSubcycles; ++i) {
    EXPECT_EQ(board.read(f), IoResult::kTimeout) << i;
    EXPECT_EQ(f.seq, kUntouched);  // the frame is left as it was
    ASSERT_EQ(board.write(c), IoResult::kOk);
  }
  ASSERT_EQ(board.read(f), IoResult::kOk) << board.last_error();
  EXPECT_EQ(f.seq, 4U * 2U + 1U);
  EXPECT_EQ(f.t_ns, 8'000'000U);
  EXPECT_EQ(board.stats().late, 3U);
  EXPECT_EQ(board.stats().missed, 0U);
  EXPECT_EQ(board.stats().timeouts, 0U);
  EXPECT_EQ(board.stats().inputs_sent, 1U);  // after package 0 only, not after the stale cycles
}

TEST(Ur5eBoard, ProtectiveStopAndReleasedDeadmanReachTheFrame) {
  FakeController fake(FakePolicy{});
  ur::Ur5eBoard board(config_for(fake, true));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  ASSERT_TRUE(fake.wait_started());
  FakeSample s;
  s.safety_mode = static_cast<std::int32_t>(ur::SafetyMode::kProtectiveStop);
  s.digital_inputs = 0;
  fake.send(s);
  wire::SensorFrame f{};
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_NE(f.board_status & wire::kBoardFaultProtectiveStop, 0U);
  EXPECT_EQ(f.din & wire::kDinDeadmanHeld, 0U);
  EXPECT_EQ(f.din >> wire::kDinAmpOkShift & 0x3FU, 0U);  // no amp ok while stopped
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kDisarmed);  // the script never echoed
}

TEST(Ur5eBoard, RefusesWhenNobodyListens) {
  ur::Ur5eBoardConfig c{};
  {
    FakeController fake(FakePolicy{});
    c = config_for(fake, true);
  }
  ur::Ur5eBoard board(c);
  EXPECT_EQ(board.open(), IoResult::kError);
  EXPECT_NE(std::string(board.last_error()).find("RTDE connect"), std::string::npos);
}

TEST(Ur5eSpec, ParsesHostPortAndOptions) {
  ur::Ur5eBoardConfig c{};
  std::array<char, ur::kClientError_B> e{};
  ASSERT_TRUE(ur::parse_ur5e_spec("127.0.0.1", c, e)) << e.data();
  EXPECT_EQ(c.port, ur::kRtdePort);
  EXPECT_EQ(c.ipv4, kLoopback);
  ASSERT_TRUE(ur::parse_ur5e_spec("127.0.0.1:4000,upload=30002,deadman=3", c, e)) << e.data();
  EXPECT_EQ(c.port, 4000);
  EXPECT_EQ(c.upload_port, 30002);
  EXPECT_EQ(c.deadman_input, 3U);
  EXPECT_FALSE(ur::parse_ur5e_spec("127.0.0.1,turbo=1", c, e));
  EXPECT_STREQ(e.data(),
               "ur5e@: unknown option 'turbo=1' (known: upload=PORT, base=0..40, deadman=0..63, "
               "opto=PORT|/dev/PATH)");
  c = {};
  ASSERT_TRUE(ur::parse_ur5e_spec("127.0.0.1,opto=/dev/ttyACM0", c, e)) << e.data();
  EXPECT_STREQ(c.opto_device.data(), "/dev/ttyACM0");
  EXPECT_EQ(c.opto_port, 0U);
  c = {};
  ASSERT_TRUE(ur::parse_ur5e_spec("127.0.0.1,opto=49152", c, e)) << e.data();
  EXPECT_EQ(c.opto_port, 49152U);
  EXPECT_EQ(c.opto_device[0], '\0');
  const std::string long_path = "127.0.0.1,opto=/dev/" + std::string(ur::kOptoDevice_B, 'x');
  EXPECT_FALSE(ur::parse_ur5e_spec(long_path.c_str(), c, e));
  EXPECT_NE(std::string(e.data()).find("ur5e@: bad value in 'opto=/dev/xx"), std::string::npos);
  EXPECT_FALSE(ur::parse_ur5e_spec("127.0.0.1,base=41", c, e));
  EXPECT_STREQ(e.data(), "ur5e@: bad value in 'base=41'");
  EXPECT_FALSE(ur::parse_ur5e_spec("1.2.3:5", c, e));
  EXPECT_NE(std::string(e.data()).find("ur5e@: host is not an IPv4 address"), std::string::npos);
  c = {};
  EXPECT_FALSE(ur::parse_ur5e_spec("127.0.0.1,base=30,upload=30001", c, e));
  EXPECT_NE(std::string(e.data()).find("upload= sends the shipped program"), std::string::npos);
}

}  // namespace

namespace {

// The program the board uploads is the shipped file, and it uses the registers the board writes.
TEST(Ur5eScript, TheUploadedTextIsTheShippedProgram) {
  std::string file;
  std::FILE* in = std::fopen(HAPTOS_UR5E_SCRIPT, "rb");
  ASSERT_NE(in, nullptr);
  char chunk[4096];
  for (std::size_t n = 0; (n = std::fread(chunk, 1, sizeof chunk, in)) > 0;) {
    file.append(chunk, n);
  }
  std::fclose(in);
  EXPECT_EQ(std::string(ur::kUrscriptText), file);
  EXPECT_NE(file.find("rtde_set_watchdog(\"input_int_register_24\", 50"), std::string::npos);
  for (int r = 24; r <= 29; ++r) {
    EXPECT_NE(file.find("read_input_float_register(" + std::to_string(r) + ")"), std::string::npos);
  }
  EXPECT_NE(file.find("write_output_integer_register(24, counter)"), std::string::npos);
  EXPECT_NE(file.find("direct_torque(tau"), std::string::npos);
}

}  // namespace
