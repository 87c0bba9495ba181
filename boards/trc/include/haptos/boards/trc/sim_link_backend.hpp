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
// step's snapshot; it never reuses one.
#pragma once

#include <cstdint>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/boards/trc/dev_port_backend.hpp"
#include "haptos/boards/trc/trc_port.hpp"
#include "haptos/wire/port_snapshot_frame.hpp"
#include "haptos/wire/port_write_frame.hpp"

namespace haptos::boards::trc {

// Lockstep: how long (wall time) to wait for the sim board before declaring it gone.
inline constexpr std::uint64_t kLockstepWait_ns = 2'000'000'000ULL;

struct SimLinkConfig {
  char host[kSpecHost_chars] = "127.0.0.1";
  std::uint16_t udp_port = 0;
  bool lockstep = true;
  std::uint32_t rate_Hz = 1000;  // real time: wait at most one period for a snapshot
};

class SimLinkBackend final : public TrcPort {
 public:
  explicit SimLinkBackend(const SimLinkConfig& config) noexcept;
  ~SimLinkBackend();

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] IoResult begin_cycle() noexcept override;
  [[nodiscard]] std::uint16_t read16(std::uint8_t offset) noexcept override;
  void write16(std::uint8_t offset, std::uint16_t value) noexcept override;
  [[nodiscard]] IoResult end_cycle() noexcept override;
  void close() noexcept override;
  [[nodiscard]] bool io_failed() const noexcept override { return failed_; }
  [[nodiscard]] bool lockstep() const noexcept override { return config_.lockstep; }
  void aux_inputs(TrcAuxInputs& out) const noexcept override;
  [[nodiscard]] std::uint64_t monotonic_ns() const noexcept override;
  [[nodiscard]] const char* last_error() const noexcept override { return error_; }

  // Snapshots rejected by the decoder (bad CRC, ...) and snapshots marked kInjectDropped.
  [[nodiscard]] std::uint32_t rejected_snapshots() const noexcept { return rejected_; }
  [[nodiscard]] std::uint32_t dropped_snapshots() const noexcept { return dropped_; }

 private:
  enum class Wait : std::uint8_t { kFresh, kDropped, kRejected, kTimeout, kClosed };
  Wait wait_snapshot(std::uint64_t timeout_ns) noexcept;
  bool send_pending(std::uint8_t flags) noexcept;
  IoResult fail(IoResult result, const char* what) noexcept;

  SimLinkConfig config_;
  sim_link::UdpSocket sock_{};
  wire::PortSnapshotFrame view_{};  // newest accepted snapshot
  wire::PortWriteFrame pending_{};
  std::uint32_t write_seq_ = 0;
  std::uint32_t cycle_ = 0;
  bool failed_ = false;
  std::uint32_t rejected_ = 0;
  std::uint32_t dropped_ = 0;
  char error_[kBackendError_chars] = {};
};

}  // namespace haptos::boards::trc
