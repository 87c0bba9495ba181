// One servo cycle over any board (app.hpp).
#include "haptos/app/app.hpp"

#include "haptos/safety/event_log.hpp"

namespace haptos::app {
namespace {

// The compute time goes into a u32 field of the telemetry; anything longer is clamped (and far
// beyond every overrun budget anyway).
constexpr std::uint64_t kComputeClamp_ns = 0xFFFFFFFFULL;

std::uint64_t clock_now(const AppIo& io) noexcept {
  return io.clock_ns != nullptr ? io.clock_ns(io.ctx) : 0;
}

void take_controls(const AppModel& model, AppData& data, const AppIo& io) noexcept {
  if (io.poll_control == nullptr) {
    return;
  }
  for (std::uint32_t i = 0; i < kMaxControlPerCycle; ++i) {
    wire::ControlFrame control{};
    if (!io.poll_control(io.ctx, control)) {
      return;
    }
    runtime::handle_control(*model.servo, data.servo, control);
    ++data.controls_handled;
  }
}

void send_outputs(AppData& data, const AppIo& io) noexcept {
  wire::TelemetryFrame telemetry{};
  if (runtime::take_telemetry(data.servo, telemetry) && io.send_telemetry != nullptr) {
    io.send_telemetry(io.ctx, telemetry);
    ++data.telemetry_sent;
  }
  for (std::uint32_t i = 0; i < kMaxEventsPerCycle; ++i) {
    wire::EventFrame event{};
    if (!runtime::drain_event(data.servo, event)) {
      return;
    }
    if (io.send_event != nullptr) {
      io.send_event(io.ctx, event);
      ++data.events_sent;
    }
  }
}

}  // namespace

void app_init(const AppModel& model, AppData& data) noexcept {
  // Field by field: a whole AppData{} temporary would put the servo data on the stack twice.
  data.sensor = wire::SensorFrame{};
  data.command = wire::CommandFrame{};
  data.last_read = boards::IoResult::kOk;
  data.last_write = boards::IoResult::kOk;
  data.cycles = 0;
  data.read_timeouts = 0;
  data.telemetry_sent = 0;
  data.events_sent = 0;
  data.controls_handled = 0;
  runtime::servo_init(*model.servo, data.servo);
}

CycleResult app_cycle(const AppModel& model, AppData& data, boards::Board& board, const AppIo& io,
                      std::uint32_t& compute_ns) noexcept {
  data.last_read = board.read(data.sensor);
  if (data.last_read == boards::IoResult::kClosed) {
    return CycleResult::kBoardClosed;
  }
  if (data.last_read == boards::IoResult::kError) {
    return CycleResult::kBoardError;
  }
  if (data.last_read == boards::IoResult::kTimeout) {
    // The frame is left as it was: the estimator sees its seq unchanged and counts it stale.
    ++data.read_timeouts;
  }
  // Controls right after the sample: in lockstep a ControlFrame the simulator sent before sample k
  // is already queued now and acts in cycle k; one sent after command k waits for cycle k + 1.
  take_controls(model, data, io);

  const std::uint64_t start_ns = clock_now(io);
  runtime::servo_step(*model.servo, data.servo, data.sensor, data.command);
  const std::uint64_t elapsed_ns = clock_now(io) - start_ns;
  compute_ns =
      static_cast<std::uint32_t>(elapsed_ns < kComputeClamp_ns ? elapsed_ns : kComputeClamp_ns);
  runtime::record_compute_time(data.servo, compute_ns);

  // Telemetry and events before the command: in lockstep the simulator steps when the command
  // arrives, and by then everything of this cycle is already queued on its telemetry socket.
  send_outputs(data, io);
  data.last_write = board.write(data.command);
  ++data.cycles;
  if (data.last_write == boards::IoResult::kClosed) {
    return CycleResult::kBoardClosed;
  }
  if (data.last_write == boards::IoResult::kError) {
    return CycleResult::kBoardError;
  }
  return CycleResult::kContinue;
}

void app_shutdown(const AppModel& model, AppData& data, boards::Board& board,
                  const AppIo& io) noexcept {
  wire::ControlFrame stop{};
  stop.command = wire::ControlCommand::kSafeStop;
  runtime::handle_control(*model.servo, data.servo, stop);
  board.close();
  // Every event the runtime still holds (the safe stop's included), in bounded batches.
  for (std::uint32_t i = 0;
       i < static_cast<std::uint32_t>(safety::kEventLogCapacity) / kMaxEventsPerCycle + 1; ++i) {
    send_outputs(data, io);
  }
}

}  // namespace haptos::app
