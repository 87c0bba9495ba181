// SimLinkServer: the sim board's end of the TRC sim link (UDP on 127.0.0.1, ephemeral port). The
// firmware's SimLinkBackend sends first (an empty PortWrite asking for a snapshot), which tells
// the server where to send snapshots. Host code: throws std::runtime_error on socket errors.
//
// One lockstep step, as serve_step() does it:
//   send the step's snapshot; then receive PortWrites and apply them to the emulator in order;
//   answer each kPortWriteSnapshotWanted with a fresh snapshot of the same step; return at the
//   first kPortWriteEndOfCycle (the caller steps the plant) or when the wait times out.
// Fault injection in lockstep: a lost sample is StepInputs::inject = kInjectDropped, a corrupted
// one StepInputs::corrupt (the firmware's read() returns kTimeout, it still ends the cycle); a
// firmware stall of N steps is N plant steps with set_time_ns() advancing and no serve_step() (the
// firmware just waits for its next snapshot, the card's watchdog sees no end-of-cycle meanwhile).
#pragma once

#include <chrono>
#include <cstdint>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/sim/devices/trc/trc004_emulator.hpp"
#include "haptos/wire/port_snapshot_frame.hpp"
#include "haptos/wire/port_write_frame.hpp"

namespace haptos::sim::devices::trc {

class SimLinkServer {
 public:
  SimLinkServer();  // binds 127.0.0.1:0
  ~SimLinkServer();
  SimLinkServer(const SimLinkServer&) = delete;
  SimLinkServer& operator=(const SimLinkServer&) = delete;

  [[nodiscard]] std::uint16_t port() const { return port_; }
  [[nodiscard]] bool has_peer() const { return has_peer_; }
  // Sends to the peer (the sender of the last PortWrite); false when no peer is known yet.
  // corrupt: flips one payload byte after the CRC was computed (the decoder rejects it).
  bool send_snapshot(const wire::PortSnapshotFrame& frame, bool corrupt = false);
  // Waits up to timeout for a decodable PortWrite; other datagrams are skipped and counted.
  bool receive_write(wire::PortWriteFrame& out, std::chrono::nanoseconds timeout);
  [[nodiscard]] std::uint32_t rejected_datagrams() const { return rejected_; }

 private:
  boards::sim_link::UdpSocket sock_{};  // replies go to its peer: the firmware
  std::uint16_t port_ = 0;
  bool has_peer_ = false;  // a decodable PortWrite came (a stray datagram does not count)
  std::uint32_t snapshot_seq_ = 0;
  std::uint32_t rejected_ = 0;
};

enum class StepResult : std::uint8_t {
  kEndOfCycle,  // the firmware finished the cycle: step the plant
  kTimeout,     // no end-of-cycle within the timeout (firmware stalled or gone)
};

// What serve_step puts in every snapshot besides the registers.
struct StepInputs {
  std::uint64_t t_sim_ns = 0;
  std::uint32_t sim_step = 0;
  bool lockstep = true;
  std::uint32_t din = 0;
  bool ft_valid = false;
  std::array<std::uint8_t, wire::kFtRdtRecord_B> ft_rdt{};
  std::uint32_t inject = 0;  // kInject* bits of this step's first snapshot
  bool corrupt = false;      // break the CRC of this step's first snapshot
};

// Serves one step (see above); timeout bounds each wait for a PortWrite.
StepResult serve_step(Trc004Emulator& emulator, SimLinkServer& server, const StepInputs& inputs,
                      std::chrono::nanoseconds timeout);

// Serves the firmware's open(): waits for its hello (the first PortWrite), then answers every
// snapshot request with a snapshot of `inputs` (inject/corrupt ignored) until the init sequence
// ends with kPortWriteEndOfCycle. Afterwards call serve_step() once per step. kTimeout when the
// firmware did not finish opening within timeout per wait.
StepResult accept_firmware(Trc004Emulator& emulator, SimLinkServer& server,
                           const StepInputs& inputs, std::chrono::nanoseconds timeout);

}  // namespace haptos::sim::devices::trc
