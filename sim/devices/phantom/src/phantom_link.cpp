#include "haptos/sim/devices/phantom/phantom_link.hpp"

#include <stdexcept>

#include "haptos/boards/phantom/registers.hpp"

namespace haptos::sim::devices::phantom {
namespace {

namespace bp = boards::phantom;

bool writable(std::uint8_t offset) {
  return offset == bp::offset(bp::Reg::kControl) || offset == bp::offset(bp::Reg::kWatchdogLimit) ||
         offset == bp::dac(0) || offset == bp::dac(1) || offset == bp::dac(2);
}

// Applies writes until the end of the cycle, answering snapshot requests (the board sends one
// only with its hello).
StepResult serve_writes(twins::phantom::PhantomCardEmulator& card, SimLinkServer& server,
                        const StepInputs& inputs, std::chrono::nanoseconds timeout) {
  for (;;) {
    wire::PortWriteFrame w{};
    if (!server.receive_write(w, timeout)) {
      return StepResult::kTimeout;
    }
    static_cast<void>(apply_writes(card, w));
    if ((w.flags & wire::kPortWriteSnapshotWanted) != 0U) {
      server.send_snapshot(make_snapshot(card, inputs, false));
    }
    if ((w.flags & wire::kPortWriteEndOfCycle) != 0U) {
      return StepResult::kEndOfCycle;
    }
  }
}

}  // namespace

wire::PortSnapshotFrame make_snapshot(twins::phantom::PhantomCardEmulator& card,
                                      const StepInputs& in, bool first) {
  wire::PortSnapshotFrame f{};
  const std::uint16_t* window = card.window();
  for (std::size_t k = 0; k < bp::kRegisters && k < f.trc_regs.size(); ++k) {
    f.trc_regs[k] = window[k];
  }
  f.t_ns = in.t_sim_ns;
  f.t_sim_ns = in.t_sim_ns;
  f.sim_step = in.sim_step;
  f.flags = in.lockstep ? wire::kPortSnapshotLockstep : 0U;
  // The switches are the card's STATUS bits; the PHANToM has no F/T sensor.
  f.inject = first ? in.inject : 0U;
  return f;
}

std::size_t apply_writes(twins::phantom::PhantomCardEmulator& card, const wire::PortWriteFrame& w) {
  std::size_t ignored = 0;
  std::uint16_t* window = card.window();
  for (std::size_t k = 0; k < w.n_writes; ++k) {
    const std::uint8_t offset = w.write_offset[k];
    if (!writable(offset)) {
      ++ignored;
      continue;
    }
    window[offset / 2U] = w.write_value[k];
  }
  return ignored;
}

StepResult serve_step(twins::phantom::PhantomCardEmulator& card, SimLinkServer& server,
                      const StepInputs& inputs, std::chrono::nanoseconds timeout) {
  if (!server.send_snapshot(make_snapshot(card, inputs, true), inputs.corrupt)) {
    throw std::runtime_error("phantom sim link: no firmware connected (call accept_firmware first)");
  }
  const StepResult r = serve_writes(card, server, inputs, timeout);
  card.step();
  return r;
}

StepResult accept_firmware(twins::phantom::PhantomCardEmulator& card, SimLinkServer& server,
                           const StepInputs& inputs, std::chrono::nanoseconds timeout) {
  StepInputs clean = inputs;
  clean.inject = 0;
  clean.corrupt = false;
  const StepResult r = serve_writes(card, server, clean, timeout);
  card.step();
  return r;
}

}  // namespace haptos::sim::devices::phantom
