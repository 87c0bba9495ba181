// The OptoForce HEX-E on the UR5e's flange (seed 002 §5.4), read by Ur5eBoard next to the RTDE
// stream: its General DAQ bytes (devices.md §2, boards/ft optoforce.hpp) one frame per UDP
// datagram from HOST:PORT (`ur5e@HOST,opto=PORT`) — the transport haptos-ursim's emulated sensor
// uses; a USB-serial DAQ (/dev/ttyACM*, the same byte format) needs a serial bridge to that port.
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
#include <cstdint>

#include "haptos/boards/ft/optoforce.hpp"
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

struct OptoLinkStats {
  std::uint64_t frames = 0;      // frames received
  std::uint32_t bad_frames = 0;  // the driver's count
  std::uint32_t lost = 0;        // counter gaps (the driver's)
};

struct OptoLink {
  sim_link::UdpSocket socket{};
  ft::OptoDriverConfig config{};
  ft::OptoDriverState driver{};
  ft::OptoReading reading{};
  robot::RobotData fk{};
  std::uint32_t packages_without_frame = 0;
  OptoLinkStats stats{};
  bool open = false;
};

// Connects to ipv4:port, sends the config command and waits for the reply. False with one line
// in `error` (the link closed) otherwise.
[[nodiscard]] bool opto_link_open(OptoLink& link, std::uint32_t ipv4, std::uint16_t port,
                                  char* error, std::size_t error_B) noexcept;
void opto_link_close(OptoLink& link) noexcept;

// Drains the frames queued since the last call through the driver at the sensor orientation of
// q (µrad, the package's actual_q) and writes ft_status, force and torque into `out`.
void opto_link_poll(OptoLink& link, const std::array<std::int32_t, 6>& q_urad,
                    wire::SensorFrame& out) noexcept;

}  // namespace haptos::boards::ur5e
