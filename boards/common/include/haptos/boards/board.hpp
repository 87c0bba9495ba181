// The board interface (DESIGN §4): the one narrow boundary between the servo runtime and a device.
// A board opens its device, turns what the device measured into a SensorFrame, turns a
// CommandFrame into what the device needs (DAC codes, register writes, a datagram), closes it into
// its safe state, and tells the time. It never decides anything: the supervisor does.
//
// Contract, the same for every board:
//   open()   claims the device and puts it in its safe state (zero torque, amplifiers off).
//   read()   real time: samples the device now and returns at once. Lockstep (the simulator owns
//            the clock): blocks until the simulator has stepped and delivered the next sample.
//            kTimeout: no new sample this cycle; `out` is left as it was (the estimator then sees
//            a stale frame and the supervisor's communication watchdog counts it).
//   write()  ships one command; a board applies torque only in CommandMode::kTorque and only to
//            joints in amp_enable_mask.
//   close()  zero torque, amplifiers off, brakes on, device released; safe to call twice.
//   now_ns() the board's clock (monotonic; the simulated time in lockstep).
// No method allocates, throws or blocks longer than one servo period outside lockstep.
#pragma once

#include <cstdint>

#include "haptos/wire/command_frame.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::boards {

enum class IoResult : std::uint8_t {
  kOk = 0,
  kTimeout = 1,  // nothing new this cycle (lost, late or corrupted sample)
  kClosed = 2,   // the device or the simulator went away: stop the loop
  kError = 3,    // a failure last_error() describes
};

class Board {
 public:
  Board() = default;
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;

  [[nodiscard]] virtual IoResult open() noexcept = 0;
  [[nodiscard]] virtual IoResult read(wire::SensorFrame& out) noexcept = 0;
  [[nodiscard]] virtual IoResult write(const wire::CommandFrame& cmd) noexcept = 0;
  virtual void close() noexcept = 0;
  [[nodiscard]] virtual std::uint64_t now_ns() noexcept = 0;
  // True when the simulator owns the clock: the loop must not sleep, read() paces it.
  [[nodiscard]] virtual bool lockstep() const noexcept = 0;
  // One line saying what failed, for the last kError (static storage; never null).
  [[nodiscard]] virtual const char* last_error() const noexcept = 0;

 protected:
  ~Board() = default;
};

}  // namespace haptos::boards
