// The OptoForce HEX-E on the UR5e's flange (seed 002 §5.4), read by Ur5eBoard next to the RTDE
// stream: its General DAQ bytes (devices.md §2, boards/ft optoforce.hpp) over one of two
// transports:
// - UDP (`ur5e@HOST,opto=PORT`): one frame per datagram from HOST:PORT, as haptos-ursim's
//   emulated sensor sends them;
// - serial (`ur5e@HOST,opto=/dev/ttyACM0`): the DAQ's USB CDC port or its UART (devices.md §2.1:
//   1 Mbaud 8N1, no flow control; CDC ignores the rate), raw termios, the byte stream framed by
//   boards/ft optoforce_stream.hpp (header, length, checksum; bad checksums counted).
//
// open: the 9-byte config command (speed code for the robot's 500 Hz, filter off: the firmware
// filters, and a 15 Hz sensor filter would add 10 ms of lag to a 2 ms loop; zero: remove the tare)
// and its 7-byte reply within kOptoReplyTimeout_ms, else one line saying why.
// Each robot package: every frame queued since the last one goes through the driver (offset from
// the first kOptoBiasSamples, gravity of sensor and handle at the sensor's orientation from the
// fixed-point FK of actual_q, overload against the nominal capacity); the newest reading fills
// the SensorFrame's F/T fields. No frame for kOptoStaleFrames packages: FtStatus::kFault.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/boards/ft/optoforce.hpp"
#include "haptos/boards/ft/optoforce_stream.hpp"
#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::boards::ur5e {

inline constexpr std::uint32_t kOptoReplyTimeout_ms = 1000;
// Frames the sensor sends per robot package at its 500 Hz speed code: one. More packages than
// this without any frame means the sensor (or its link) is gone.
inline constexpr std::uint32_t kOptoStaleFrames = 10;
inline constexpr std::uint32_t kOptoRate_Hz = 500;
inline constexpr std::uint8_t kOptoFilterOff = 0;

inline constexpr std::size_t kOptoDevice_B = 64;  // a device path, terminator included
// Serial open: this many bytes that start no known header, with no frame or reply among them,
// mean the device is not a General DAQ (or runs at another rate): two of the largest frames.
inline constexpr std::uint64_t kOptoWrongHeader_B = 2 * ft::kOptoMaxFrame_B;

struct OptoLinkStats {
  std::uint64_t frames = 0;      // frames received
  std::uint32_t bad_frames = 0;  // the driver's count plus the serial stream's bad checksums
  std::uint32_t lost = 0;        // counter gaps (the driver's)
  std::uint32_t bad_checksums = 0;   // serial: framed headers whose checksum failed
  std::uint64_t skipped_B = 0;       // serial: bytes that started no known header
  std::uint32_t foreign_frames = 0;  // serial: 3-axis frames (16 or 34 B), not the HEX-E's 22 B
};

struct OptoLink {
  sim_link::UdpSocket socket{};
  int serial_fd = -1;  // the serial transport's device, else -1
  ft::OptoStream stream{};
  ft::OptoDriverConfig config{};
  ft::OptoDriverState driver{};
  ft::OptoReading reading{};
  robot::RobotData fk{};
  std::uint32_t packages_without_frame = 0;
  OptoLinkStats stats{};
  bool open = false;
};

// The config command of both transports: the speed code of kOptoRate_Hz, the sensor's filter
// off, no tare (the driver takes its own offset).
void opto_link_config_command(std::array<std::uint8_t, ft::kOptoConfig_B>& out) noexcept;
// Connects to ipv4:port, sends the config command and waits for the reply. False with one line
// in `error` (the link closed) otherwise.
[[nodiscard]] bool opto_link_open(OptoLink& link, std::uint32_t ipv4, std::uint16_t port,
                                  char* error, std::size_t error_B) noexcept;
// Opens the serial device (raw, 1 Mbaud 8N1), sends the config command and waits for the reply.
// False with one line: no such device, not a tty, wrong frame header (the device sends bytes but
// no General DAQ header), a 3-axis DAQ, the DAQ refused, or no reply in time.
[[nodiscard]] bool opto_link_open_serial(OptoLink& link, const char* device, char* error,
                                         std::size_t error_B) noexcept;
void opto_link_close(OptoLink& link) noexcept;

// Drains the frames queued since the last call through the driver at the sensor orientation of
// q (µrad, the package's actual_q) and writes ft_status, force and torque into `out`.
void opto_link_poll(OptoLink& link, const std::array<std::int32_t, 6>& q_urad,
                    wire::SensorFrame& out) noexcept;

}  // namespace haptos::boards::ur5e
