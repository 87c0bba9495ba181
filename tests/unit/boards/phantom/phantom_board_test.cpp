// The PhantomBoard through MmioPort against the emulated card: angles from counters (with the
// inkwell calibration), torques through the DACs back to joint torques, switches, the card's
// watchdog, amplifier faults and the thermal fault.
#include "haptos/boards/phantom/phantom_board.hpp"

#include <gtest/gtest.h>

#include "haptos/boards/phantom/mmio_port.hpp"
#include "haptos/twins/phantom/card_emulator.hpp"

namespace haptos::boards::phantom {
namespace {

constexpr std::uint64_t kPeriod_ns = 1'000'000;
constexpr double kMicro = 1e6;

struct Clock {
  std::uint64_t t_ns = 0;
  static std::uint64_t now(void* self) noexcept { return static_cast<Clock*>(self)->t_ns; }
};

struct Fixture {
  explicit Fixture(const twins::phantom::CardOptions& options = {}) : card(options) {}
  twins::phantom::PhantomCardEmulator card;
  Clock clock;
  MmioPort port{card.window(), &Clock::now, &clock};
  PhantomBoard board{port, PhantomBoardConfig{}};

  // One cycle: plant angles in, the board's read, the command, the card's step.
  wire::SensorFrame cycle(const Eigen::Vector3d& q, const wire::CommandFrame& cmd) {
    clock.t_ns += kPeriod_ns;
    card.set_joint_angles(q);
    wire::SensorFrame s;
    EXPECT_EQ(board.read(s), IoResult::kOk);
    EXPECT_EQ(board.write(cmd), IoResult::kOk);
    card.step();
    return s;
  }
};

wire::CommandFrame torque_command(double t1, double t2, double t3) {
  wire::CommandFrame c;
  c.mode = wire::CommandMode::kTorque;
  c.n_joints = 3;
  c.amp_enable_mask = 0b111;
  c.tau_uNm = {static_cast<std::int32_t>(t1 * kMicro), static_cast<std::int32_t>(t2 * kMicro),
               static_cast<std::int32_t>(t3 * kMicro)};
  return c;
}

TEST(PhantomBoard, OpenRefusesAWindowWithoutTheCard) {
  std::array<std::uint16_t, kRegisters> empty{};
  Clock clock;
  MmioPort port(empty.data(), &Clock::now, &clock);
  PhantomBoard board(port, PhantomBoardConfig{});
  EXPECT_EQ(board.open(), IoResult::kError);
  EXPECT_STRNE(board.last_error(), "");
}

TEST(PhantomBoard, InkwellCalibratesArbitraryCountersThenAnglesFollow) {
  twins::phantom::CardOptions options;
  options.counter_offset = {12345, -777, 40000};  // power-up counter values
  Fixture f(options);
  ASSERT_EQ(f.board.open(), IoResult::kOk);
  const wire::CommandFrame none{};
  // Before the inkwell: uncalibrated, no torque whatever is asked.
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), torque_command(0.1, 0.1, 0.1)));
  EXPECT_FALSE(f.board.calibrated());
  EXPECT_FALSE(f.card.amps_on());
  f.card.set_switches(true, true);
  const wire::SensorFrame docked = f.cycle(Eigen::Vector3d::Zero(), none);
  EXPECT_TRUE(f.board.calibrated());
  EXPECT_NE(docked.din & wire::kDinInkwellClosed, 0U);
  f.card.set_switches(true, false);
  const Eigen::Vector3d q(0.4, -0.3, 0.25);
  const wire::SensorFrame s = f.cycle(q, none);
  EXPECT_EQ(s.valid, wire::kSensorValidPosition);
  EXPECT_NE(s.din & wire::kDinDeadmanHeld, 0U);
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    // One count of the coarser joint plus the µrad wire rounding; joint3 = θ3 − θ2 adds a count.
    EXPECT_NEAR(s.q_urad[i] / kMicro, q[static_cast<Eigen::Index>(i)],
                2.0 * rad_per_count(1) + 1e-6)
        << i;
  }
}

TEST(PhantomBoard, TorquesRoundTripThroughTheDacs) {
  Fixture f;
  ASSERT_EQ(f.board.open(), IoResult::kOk);
  f.card.set_switches(true, true);
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), wire::CommandFrame{}));
  f.card.set_switches(true, false);
  const Eigen::Vector3d tau(0.25, -0.4, 0.15);
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), torque_command(tau[0], tau[1], tau[2])));
  ASSERT_TRUE(f.card.amps_on());
  const Eigen::Vector3d out = f.card.joint_torques_Nm();
  for (Eigen::Index i = 0; i < 3; ++i) {
    // One DAC code is 1 / 22733 N·m (joints 2, 3) or 1 / 19145 (joint 1) of actuator torque;
    // joint 2's torque sums two actuators: 2 codes.
    EXPECT_NEAR(out[i], tau[i], 2.0 / 19145.0) << i;
  }
  // Zero-torque mode and a partial amp mask both give zero torque and amps off.
  wire::CommandFrame zero = torque_command(tau[0], tau[1], tau[2]);
  zero.mode = wire::CommandMode::kZeroTorque;
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), zero));
  EXPECT_FALSE(f.card.amps_on());
  wire::CommandFrame partial = torque_command(tau[0], tau[1], tau[2]);
  partial.amp_enable_mask = 0b011;
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), partial));
  EXPECT_EQ(f.card.joint_torques_Nm().norm(), 0.0);
}

TEST(PhantomBoard, InkwellDockingCutsTorque) {
  Fixture f;
  ASSERT_EQ(f.board.open(), IoResult::kOk);
  f.card.set_switches(true, true);
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), wire::CommandFrame{}));
  f.card.set_switches(true, false);
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), torque_command(0.2, 0.2, 0.2)));
  ASSERT_TRUE(f.card.amps_on());
  f.card.set_switches(true, true);
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), torque_command(0.2, 0.2, 0.2)));
  EXPECT_FALSE(f.card.amps_on());
  EXPECT_EQ(f.card.joint_torques_Nm().norm(), 0.0);
}

TEST(PhantomBoard, AWarmStartSeedsTheThermalEstimate) {
  twins::phantom::PhantomCardEmulator card;
  Clock clock;
  MmioPort port(card.window(), &Clock::now, &clock);
  PhantomBoardConfig config;
  constexpr double kTheta0 = 0.65;
  config.thermal_theta0 = QNormTemp::from_double(kTheta0);
  PhantomBoard board(port, config);
  ASSERT_EQ(board.open(), IoResult::kOk);
  // Winding and housing both at θ0 × 100 K (Q20 K rounds to 1e-6 K; the Q28 θ to 4e-9).
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    EXPECT_NEAR(board.thermal().winding_K[i].to_double(), kTheta0 * kWindingRiseMax_K, 1e-4) << i;
    EXPECT_NEAR(board.thermal().housing_K[i].to_double(), kTheta0 * kWindingRiseMax_K, 1e-4) << i;
  }
  // One idle cycle: no current, the estimate only cools (by < 1e-3 K in 1 ms).
  clock.t_ns += kPeriod_ns;
  card.set_switches(true, true);
  wire::SensorFrame s;
  ASSERT_EQ(board.read(s), IoResult::kOk);
  ASSERT_EQ(board.write(wire::CommandFrame{}), IoResult::kOk);
  EXPECT_NEAR(board.thermal().theta_max.to_double(), kTheta0, 1e-5);
  EXPECT_LE(board.thermal().theta_max.to_double(), kTheta0);
}

TEST(PhantomBoard, CardWatchdogCutsAmpsWhenTheBoardStopsWriting) {
  Fixture f;
  ASSERT_EQ(f.board.open(), IoResult::kOk);
  f.card.set_switches(true, true);
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), wire::CommandFrame{}));
  f.card.set_switches(true, false);
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), torque_command(0.1, 0.0, 0.0)));
  ASSERT_TRUE(f.card.amps_on());
  // The firmware stalls: the card steps on without writes.
  for (std::uint16_t k = 0; k < kDefaultWatchdogLimit_cycles; ++k) {
    f.card.step();
  }
  EXPECT_TRUE(f.card.watchdog_expired());
  EXPECT_FALSE(f.card.amps_on());
  wire::SensorFrame s;
  ASSERT_EQ(f.board.read(s), IoResult::kOk);
  EXPECT_EQ(s.watchdog, wire::BoardWatchdog::kExpired);
}

TEST(PhantomBoard, AmpFaultAndOvertemperatureReachBoardStatus) {
  Fixture f;
  ASSERT_EQ(f.board.open(), IoResult::kOk);
  f.card.set_switches(true, true);
  static_cast<void>(f.cycle(Eigen::Vector3d::Zero(), wire::CommandFrame{}));
  f.card.set_switches(true, false);
  f.card.set_amp_fault(true);
  const wire::SensorFrame s = f.cycle(Eigen::Vector3d::Zero(), torque_command(0.1, 0.0, 0.0));
  EXPECT_NE(s.board_status & wire::kBoardFaultAmp, 0U);
}

// Stall torque on joint 1 (1.716 N·m = 5.5 A) for 30 s with and without the vendor's limiting.
double hottest_after_stall(bool limiting, bool& overheated, double& scale_min) {
  twins::phantom::CardOptions options;
  Fixture f(options);
  PhantomBoardConfig config;
  config.thermal_limiting = limiting;
  PhantomBoard board(f.port, config);
  EXPECT_EQ(board.open(), IoResult::kOk);
  f.card.set_switches(true, true);
  auto cycle = [&](const wire::CommandFrame& cmd) {
    f.clock.t_ns += kPeriod_ns;
    wire::SensorFrame s;
    EXPECT_EQ(board.read(s), IoResult::kOk);
    EXPECT_EQ(board.write(cmd), IoResult::kOk);
    f.card.step();
    return s;
  };
  static_cast<void>(cycle(wire::CommandFrame{}));
  f.card.set_switches(true, false);
  overheated = false;
  scale_min = 1.0;
  double theta_max = 0.0;
  for (int k = 0; k < 30000 && !overheated; ++k) {
    const wire::SensorFrame r = cycle(torque_command(1.7, 0.0, 0.0));
    overheated = (r.board_status & wire::kBoardFaultOvertemp) != 0U;
    scale_min = std::min(scale_min, board.thermal().scale.to_double());
    theta_max = std::max(theta_max, board.thermal().theta_max.to_double());
  }
  return theta_max;
}

TEST(PhantomBoard, WarmMotorLimitingKeepsAStalledMotorBelowOverheat) {
  bool overheated = false;
  double scale_min = 1.0;
  const double theta = hottest_after_stall(true, overheated, scale_min);
  // The limiter floors at the continuous current (1.24 A: 3.35 W × 17.1 K/W = 57 K in steady
  // state), so the winding never reaches the 100 K of θ = 1.
  EXPECT_FALSE(overheated);
  EXPECT_LT(theta, 1.0);
  EXPECT_GT(theta, 0.7);
  // The scale ramps down while θ > 0.7 and holds once the reduced current lets θ fall below it:
  // it ends near, never below, the continuous fraction (measured 0.2296 of the floor's 0.2255).
  EXPECT_GE(scale_min, kContinuousFraction - 1e-6);
  EXPECT_LT(scale_min, 0.3);
  RecordProperty("scale_min_limited", std::to_string(scale_min));
  RecordProperty("theta_max_limited", std::to_string(theta));
}

TEST(PhantomBoard, WithoutLimitingAStallOverheatsIntoABoardFault) {
  bool overheated = false;
  double scale_min = 1.0;
  static_cast<void>(hottest_after_stall(false, overheated, scale_min));
  EXPECT_TRUE(overheated);
}

}  // namespace
}  // namespace haptos::boards::phantom
