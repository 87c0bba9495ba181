// SimLinkBackend: the TRC004 as the sim board emulates it (sim/devices/trc), over UDP with the
// wire's PortSnapshotFrame (sim -> firmware) and PortWriteFrame (firmware -> sim); see
// shared/include/haptos/wire/README.md "Port-level sim link". Plain POSIX sockets.
//
// Register reads come from the newest snapshot; writes are queued in order. A read after a
// queued write first ships the queue with kPortWriteSnapshotWanted and waits for the fresh
// snapshot of the same step (A/D polling), so reads always see the effect of earlier writes.
// end_cycle() ships the queue with kPortWriteEndOfCycle: in lockstep the sim board then steps.
// open() sends an empty PortWrite with kPortWriteSnapshotWanted: the sim board learns our address
// from it and answers with a snapshot; the init sequence runs on such snapshots and ends with
// kPortWriteEndOfCycle (the init exchange is cycle 0). Every begin_cycle() then waits for the next
// step's snapshot; it never reuses one. The snapshot wait, the write queue and the counters are
// boards/sim-link's PortLink; this class adds the TRC's mid-cycle requests and aux inputs.
#pragma once

#include <cstdint>

#include "haptos/boards/sim_link/port_link.hpp"
#include "haptos/boards/trc/dev_port_backend.hpp"
#include "haptos/boards/trc/trc_port.hpp"

namespace haptos::boards::trc {

// Lockstep: how long (wall time) to wait for the sim board before declaring it gone.
inline constexpr std::uint64_t kLockstepWait_ns = sim_link::kPortLinkLockstepWait_ns;

struct SimLinkConfig {
  char host[kSpecHost_chars] = "127.0.0.1";
  std::uint16_t udp_port = 0;
  bool lockstep = true;
  std::uint32_t rate_Hz = 1000;  // real time: wait at most one period for a snapshot
};

class SimLinkBackend final : public sim_link::PortOverLink<TrcPort> {
 public:
  explicit SimLinkBackend(const SimLinkConfig& config) noexcept;

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] std::uint16_t read16(std::uint8_t offset) noexcept override;
  void aux_inputs(TrcAuxInputs& out) const noexcept override;
  [[nodiscard]] std::uint64_t monotonic_ns() const noexcept override;

 private:
  SimLinkConfig config_;
};

}  // namespace haptos::boards::trc
