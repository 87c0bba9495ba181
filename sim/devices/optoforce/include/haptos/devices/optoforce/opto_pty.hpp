// The emulated OptoForce DAQ as a serial device: a pseudo-terminal (posix_openpt) whose slave
// side (/dev/pts/N) stands for the DAQ's USB CDC port /dev/ttyACM* (devices.md §2.1), so the
// board's serial transport (boards/ur5e opto_link_open_serial) runs its real path against the
// emulator. The master side carries the same General DAQ byte stream as the UDP transport:
// 22-byte data frames out, the 9-byte config command in, its 7-byte reply out (devices.md
// §2.2-2.3); nothing delimits them, as on the real wire.
//
// The slave is set raw at once and kept open here, so that the line discipline never rewrites
// a byte (0x0A, 0x0D, 0x11 …) and the master never sees a hang-up while the board reopens it.
// Host side: throws std::runtime_error with one line when the pty cannot be made.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "haptos/devices/optoforce/optoforce_sensor.hpp"

namespace haptos::devices::optoforce {

class OptoPty {
 public:
  OptoPty();
  ~OptoPty();
  OptoPty(const OptoPty&) = delete;
  OptoPty& operator=(const OptoPty&) = delete;

  // The device path the board opens (/dev/pts/N).
  [[nodiscard]] const std::string& device() const noexcept { return device_; }
  // Reads what the board wrote (without waiting) and answers every complete config command
  // through opto_configure; returns how many were answered.
  std::size_t serve_config(OptoSensor& sensor);
  // Writes bytes towards the board (frames, or anything a test wants it to see).
  void write(const std::uint8_t* data, std::size_t n);
  template <std::size_t N>
  void write(const std::array<std::uint8_t, N>& bytes) {
    write(bytes.data(), N);
  }

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string device_;
  std::vector<std::uint8_t> rx_;  // bytes from the board not yet a whole command
};

}  // namespace haptos::devices::optoforce
