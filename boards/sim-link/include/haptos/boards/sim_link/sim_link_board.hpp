// SimLinkBoard: the generic board of `--board sim@HOST:PORT`. The simulator sends whole
// SensorFrames and receives whole CommandFrames over one UDP socket (boards/sim-link/README.md);
// used for robots without a register-level driver (UR5e, PHANToM) and for the MCU path.
//
// On the wire, besides one CommandFrame per SensorFrame (sensor_seq = that frame's seq):
//   open()  sends one safe CommandFrame (zero torque, amps off, sensor_seq 0) so the simulator
//           learns the firmware's address before it sends the first SensorFrame;
//   close() sends one more safe CommandFrame answering the last SensorFrame seen.
// Lockstep: read() blocks until the next SensorFrame (or a signal, or kLockstepSilence_ns of
// silence → kClosed). Real time: read() takes the newest SensorFrame queued, or kTimeout.
#pragma once

#include <cstdint>

#include "haptos/boards/board.hpp"
#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/wire/command_frame.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::boards::sim_link {

// A simulator that sends nothing for this long in lockstep is gone: read() returns kClosed.
inline constexpr std::uint64_t kLockstepSilence_ns = 10'000'000'000ULL;

struct SimLinkBoardConfig {
  UdpAddress sim{};           // where the simulator listens
  bool lockstep = false;      // the simulator owns the clock
  std::uint8_t n_joints = 0;  // joints of the robot: the safe commands cover them
};

class SimLinkBoard final : public Board {
 public:
  explicit SimLinkBoard(const SimLinkBoardConfig& config) noexcept;
  ~SimLinkBoard();

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] IoResult read(wire::SensorFrame& out) noexcept override;
  [[nodiscard]] IoResult write(const wire::CommandFrame& cmd) noexcept override;
  void close() noexcept override;
  [[nodiscard]] std::uint64_t now_ns() noexcept override;
  [[nodiscard]] bool lockstep() const noexcept override { return config_.lockstep; }
  [[nodiscard]] const char* last_error() const noexcept override { return error_.c_str(); }

  // Counters for the exit statistics: datagrams that did not decode as a SensorFrame, and
  // SensorFrames skipped in real time because a newer one was queued.
  [[nodiscard]] std::uint32_t rejected_frames() const noexcept { return rejected_; }
  [[nodiscard]] std::uint32_t skipped_frames() const noexcept { return skipped_; }

 private:
  [[nodiscard]] IoResult send_safe_command() noexcept;

  SimLinkBoardConfig config_{};
  UdpSocket sock_{};
  ErrorText error_{};
  bool open_ = false;
  std::uint32_t last_sensor_seq_ = 0;
  std::uint32_t command_seq_ = 0;
  std::uint64_t last_sim_ns_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t skipped_ = 0;
};

}  // namespace haptos::boards::sim_link
