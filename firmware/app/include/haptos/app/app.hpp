// The platform-independent servo cycle of the firmware (brief item 5), libfranka-style: the
// platform owns the clock and the loop, app_cycle does one cycle over a constant model and mutable
// data:
//
//   board.read → control frames (handle_control, up to kMaxControlPerCycle) → servo_step (timed
//   with the platform clock → record_compute_time) → telemetry (decimated by servo_step) and
//   pending events out → board.write.
//
// The order makes a lockstep run deterministic: a ControlFrame the simulator sends before sample
// k is queued when read() returns sample k, so it acts in cycle k (its events go out with cycle
// k); and telemetry goes out before the command, so everything of cycle k is queued at the
// simulator when command k makes it step.
// The same function runs in the Linux process (boards/linux) and on an MCU; I/O other than the
// board is reached through AppIo's function pointers so nothing here knows about sockets.
// No heap, no exceptions, bounded loops.
#pragma once

#include <cstdint>

#include "haptos/boards/board.hpp"
#include "haptos/runtime/servo.hpp"
#include "haptos/wire/command_frame.hpp"
#include "haptos/wire/control_frame.hpp"
#include "haptos/wire/event_frame.hpp"
#include "haptos/wire/sensor_frame.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::app {

// At most this many control frames are taken per cycle; the rest wait for the next one, so a
// flooding host cannot stretch a cycle.
inline constexpr std::uint32_t kMaxControlPerCycle = 8;
// At most this many events are sent per cycle (the runtime's log keeps the rest).
inline constexpr std::uint32_t kMaxEventsPerCycle = 16;

// The platform's side of the cycle. Every callback may be null (that output is dropped, that
// input is empty); `ctx` is handed back to each.
struct AppIo {
  void* ctx = nullptr;
  // Monotonic clock for timing servo_step, ns.
  std::uint64_t (*clock_ns)(void* ctx) = nullptr;
  // The next pending control frame: true and `out` filled, or false when none is pending.
  bool (*poll_control)(void* ctx, wire::ControlFrame& out) = nullptr;
  void (*send_telemetry)(void* ctx, const wire::TelemetryFrame& frame) = nullptr;
  void (*send_event)(void* ctx, const wire::EventFrame& frame) = nullptr;
};

struct AppModel {
  const runtime::ServoModel* servo = nullptr;  // never null once app_init ran
};

// Per-cycle outcome and running counters (for the exit statistics line).
struct AppData {
  runtime::ServoData servo{};
  wire::SensorFrame sensor{};  // last frame read (kept on kTimeout: the estimator sees it stale)
  wire::CommandFrame command{};
  boards::IoResult last_read = boards::IoResult::kOk;
  boards::IoResult last_write = boards::IoResult::kOk;
  std::uint64_t cycles = 0;
  std::uint64_t read_timeouts = 0;
  std::uint64_t telemetry_sent = 0;
  std::uint64_t events_sent = 0;
  std::uint64_t controls_handled = 0;
};

enum class CycleResult : std::uint8_t {
  kContinue = 0,
  kBoardClosed = 1,  // the board reported kClosed: stop the loop
  kBoardError = 2,   // the board reported kError (board.last_error()): stop the loop
};

// Boot: servo_init. `model.servo` must point at a built ServoModel.
void app_init(const AppModel& model, AppData& data) noexcept;

// One servo cycle. The measured servo_step time is returned in `compute_ns` for statistics.
[[nodiscard]] CycleResult app_cycle(const AppModel& model, AppData& data, boards::Board& board,
                                    const AppIo& io, std::uint32_t& compute_ns) noexcept;

// Shutdown: one last cycle's worth of events out (those left after the safe stop), then
// board.close() (zero torque, amps off). Safe to call after a kBoardClosed/kBoardError cycle.
void app_shutdown(const AppModel& model, AppData& data, boards::Board& board,
                  const AppIo& io) noexcept;

}  // namespace haptos::app
