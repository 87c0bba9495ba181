// The emulated PHANToM card (twins::phantom::PhantomCardEmulator, registers of
// boards/phantom/registers.hpp) on the sim link: the firmware's boards/phantom SimLinkPort reads
// the card's 0x40-byte window from PortSnapshotFrames and writes its registers with
// PortWriteFrames — the same frames and the same server socket as the TRC card
// (sim/devices/trc/sim_link_server.hpp), whose exchange this mirrors:
//   serve_step:      the step's snapshot; then the firmware's writes, applied in order, until its
//                    kPortWriteEndOfCycle (kEndOfCycle) or the timeout (kTimeout); then the card's
//                    own cycle (watchdog, amplifiers, STATUS: PhantomCardEmulator::step()).
//   accept_firmware: the firmware's open(): its hello is answered with a snapshot, its init writes
//                    applied up to the end of cycle 0.
// Only the writable registers take a write (CONTROL, WDOG_LIMIT, DAC0..2): the card ignores a write
// to ID, STATUS or a counter, as hardware would.
#pragma once

#include <chrono>

#include "haptos/sim/devices/trc/sim_link_server.hpp"
#include "haptos/twins/phantom/card_emulator.hpp"
#include "haptos/wire/port_snapshot_frame.hpp"
#include "haptos/wire/port_write_frame.hpp"

namespace haptos::sim::devices::phantom {

using trc::SimLinkServer;
using trc::StepInputs;
using trc::StepResult;

// The card's read window and the step's inputs as one snapshot.
[[nodiscard]] wire::PortSnapshotFrame make_snapshot(twins::phantom::PhantomCardEmulator& card,
                                                    const StepInputs& in, bool first);
// The writes of `w` on the card's writable registers, in order; returns how many it ignored.
std::size_t apply_writes(twins::phantom::PhantomCardEmulator& card, const wire::PortWriteFrame& w);

StepResult serve_step(twins::phantom::PhantomCardEmulator& card, SimLinkServer& server,
                      const StepInputs& inputs, std::chrono::nanoseconds timeout);
StepResult accept_firmware(twins::phantom::PhantomCardEmulator& card, SimLinkServer& server,
                           const StepInputs& inputs, std::chrono::nanoseconds timeout);

}  // namespace haptos::sim::devices::phantom
