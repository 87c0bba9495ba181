// The OptoForce's serial path end to end: boards/ur5e's serial transport (opto_link_open_serial,
// opto_link_poll) opens the emulator's pseudo-terminal (sim/devices/optoforce opto_pty.hpp) as it
// would open /dev/ttyACM0, sends its config command through the line and gets the reply, takes the
// offset from the first 100 frames and then reads the hand's wrench. Noise, drift and gravity are
// off so that the tolerance is quantisation alone: one count is 0.1 N and 1 mN·m (seed 002 Table
// 5.2), the emulator rounds to the nearest count, the driver's offset mean to the nearest mN, so
// the error stays within one count. Then the one-line errors: no such device, not a tty, a wrong
// frame header, and a bad checksum counted without losing the next frame.
#include <gtest/gtest.h>
#include <poll.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "haptos/boards/ur5e/opto_link.hpp"
#include "haptos/devices/optoforce/opto_pty.hpp"

namespace haptos::devices::optoforce {
namespace {

namespace ft = boards::ft;
namespace ur = boards::ur5e;

constexpr double kPeriod_s = 0.002;   // the board's 500 Hz speed code
constexpr int kServeRounds = 400;     // 5 ms each: 2 s for the board to send its command
constexpr int kServeStep_ms = 5;
constexpr std::int32_t kCountForce_mN = 100;
constexpr std::int32_t kCountTorque_uNm = 1000;
constexpr std::size_t kError_B = 200;
constexpr int kArrival_ms = 1000;  // the pty's hand-over takes microseconds
constexpr int kTalkBursts = 10;
constexpr int kTalkStep_ms = 20;
const std::array<std::int32_t, 6> kPose_urad = {0, -1900000, 1400000, -1070000, -785000, 0};

OptoSensor quiet_sensor() {
  OptoSensorOptions o;
  o.noise_sigma.setZero();
  o.drift_sigma_per_sqrt_s.setZero();
  o.g_base_m_per_s2.setZero();
  return make_opto_sensor(o);
}

void weightless(ur::OptoLink& link) {
  link.config.g_base_m_per_s2 = {{fx::Q<16>::zero(), fx::Q<16>::zero(), fx::Q<16>::zero()}};
}

// Answers the config command from a thread while opto_link_open_serial waits for the reply.
std::thread serve_once(OptoPty& pty, OptoSensor& sensor) {
  return std::thread([&pty, &sensor] {
    for (int i = 0; i < kServeRounds && pty.serve_config(sensor) == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(kServeStep_ms));
    }
  });
}

TEST(OptoSerial, ReadsTheHandsWrenchThroughThePty) {
  OptoPty pty;
  OptoSensor sensor = quiet_sensor();
  ur::OptoLink link;
  weightless(link);
  std::array<char, kError_B> error{};
  std::thread server = serve_once(pty, sensor);
  const bool opened = ur::opto_link_open_serial(link, pty.device().c_str(), error.data(), error.size());
  server.join();
  ASSERT_TRUE(opened) << error.data();
  EXPECT_EQ(sensor.config.speed, ft::opto_speed_code(ur::kOptoRate_Hz));
  EXPECT_EQ(sensor.config.filter, ur::kOptoFilterOff);
  EXPECT_EQ(sensor.config.zero, ft::kOptoZeroRemove);

  const PoseD T{};
  Vector6 F = Vector6::Zero();
  wire::SensorFrame frame{};
  double t = 0.0;
  // The pty hands bytes to the other side asynchronously: wait until they are there.
  const auto deliver = [&](const std::vector<std::uint8_t>& bytes) {
    pty.write(bytes.data(), bytes.size());
    pollfd p{link.serial_fd, POLLIN, 0};
    ASSERT_EQ(::poll(&p, 1, kArrival_ms), 1);
    ur::opto_link_poll(link, kPose_urad, frame);
  };
  const auto sample = [&] {
    const auto bytes = opto_sample(sensor, t, kPeriod_s, F, T, T);
    t += kPeriod_s;
    EXPECT_TRUE(bytes.has_value());
    return bytes ? std::vector<std::uint8_t>(bytes->begin(), bytes->end())
                 : std::vector<std::uint8_t>{};
  };
  const auto step = [&] { deliver(sample()); };
  for (std::uint32_t k = 0; k < ft::kOptoBiasSamples; ++k) {
    step();
  }
  F << 5.0, -3.0, 10.0, 0.1, -0.2, 0.05;
  step();
  ASSERT_EQ(frame.ft_status, wire::FtStatus::kOk);
  const std::array<std::int32_t, 3> f_mN = {5000, -3000, 10000};
  const std::array<std::int32_t, 3> m_uNm = {100000, -200000, 50000};
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_NEAR(frame.force_sensor_mN[a], f_mN[a], kCountForce_mN) << a;
    EXPECT_NEAR(frame.torque_sensor_uNm[a], m_uNm[a], kCountTorque_uNm) << a;
  }
  EXPECT_EQ(link.stats.frames, ft::kOptoBiasSamples + 1U);
  EXPECT_EQ(link.stats.bad_frames, 0U);
  EXPECT_EQ(link.stats.lost, 0U);

  // One flipped bit in a frame, the next frame right behind it on the line.
  std::vector<std::uint8_t> two = sample();
  two[9] ^= 0x01U;
  const std::vector<std::uint8_t> good = sample();
  two.insert(two.end(), good.begin(), good.end());
  deliver(two);
  EXPECT_EQ(link.stats.bad_checksums, 1U);
  EXPECT_EQ(link.stats.bad_frames, 1U);
  EXPECT_EQ(link.stats.lost, 1U);  // the counter says one sample is missing
  EXPECT_EQ(frame.ft_status, wire::FtStatus::kOk);
  EXPECT_NEAR(frame.force_sensor_mN[2], f_mN[2], kCountForce_mN);
  ur::opto_link_close(link);
}

std::string open_error(const char* device) {
  ur::OptoLink link;
  std::array<char, kError_B> error{};
  EXPECT_FALSE(ur::opto_link_open_serial(link, device, error.data(), error.size()));
  EXPECT_EQ(link.serial_fd, -1);
  return error.data();
}

TEST(OptoSerial, NoSuchDeviceAndNotATtyAreOneLine) {
  EXPECT_EQ(open_error("/dev/ttyACM_haptos_absent"),
            "OptoForce /dev/ttyACM_haptos_absent: no such device (is the DAQ plugged in? USB "
            "shows as /dev/ttyACM*)");
  EXPECT_EQ(open_error("/dev/null"),
            "OptoForce /dev/null: not a tty (a DAQ is a serial device, /dev/ttyACM*)");
}

// A device that answers with text (a modem, another instrument): no General DAQ header anywhere.
TEST(OptoSerial, AWrongFrameHeaderIsRefused) {
  OptoPty pty;
  // Repeated, so that some of it comes after the board has flushed the line at open; each burst
  // alone is more than kOptoWrongHeader_B bytes.
  std::thread talker([&pty] {
    const std::string text = "AT\r\nOK\r\nAT\r\nOK\r\nERROR unknown command\r\n"
                             "AT\r\nOK\r\nAT\r\nOK\r\nERROR unknown command\r\n"
                             "AT\r\nOK\r\nAT\r\nOK\r\nERROR unknown command\r\n";
    for (int i = 0; i < kTalkBursts; ++i) {
      pty.write(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(kTalkStep_ms));
    }
  });
  ur::OptoLink link;
  std::array<char, kError_B> error{};
  const bool opened = ur::opto_link_open_serial(link, pty.device().c_str(), error.data(), error.size());
  talker.join();
  EXPECT_FALSE(opened);
  EXPECT_NE(std::string(error.data()).find("OptoForce " + pty.device() + ": wrong frame header ("),
            std::string::npos)
      << error.data();
}

}  // namespace
}  // namespace haptos::devices::optoforce
