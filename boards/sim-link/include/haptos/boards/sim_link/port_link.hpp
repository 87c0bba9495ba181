// PortLink: a register window over the sim link. The sim board emulates a register-level card
// (sim/devices/trc, sim/devices/phantom) and serves its whole read window in a PortSnapshotFrame
// each step; the firmware side ships its register writes in order in PortWriteFrames
// (shared/include/haptos/wire/README.md "Port-level sim link"). The TRC's SimLinkBackend and the
// PHANToM's SimLinkPort are this link plus what their cards differ in (the card id check, the
// TRC's mid-cycle snapshot requests, their port interfaces).
//
// open():        connects, sends an empty PortWrite with kPortWriteSnapshotWanted (the sim board
//                learns our address from it) and waits for the answer (kPortLinkLockstepWait_ns).
// begin_cycle(): ships writes still queued, then waits for the next step's snapshot, never
//                reusing one (lockstep: kPortLinkLockstepWait_ns then kClosed; real time: one
//                period then kTimeout). A snapshot marked kInjectDropped or failing the decoder is
//                a lost sample: kTimeout, counted in dropped_snapshots() / rejected_snapshots().
// end_cycle():   ships the queue with kPortWriteEndOfCycle: in lockstep the sim board then steps.
// Host side (POSIX sockets); firmware rules all the same: no heap, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "haptos/boards/board.hpp"
#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/wire/port_snapshot_frame.hpp"
#include "haptos/wire/port_write_frame.hpp"

namespace haptos::boards::sim_link {

// Lockstep: how long (wall time) to wait for the sim board before declaring it gone.
inline constexpr std::uint64_t kPortLinkLockstepWait_ns = 2'000'000'000ULL;
inline constexpr std::size_t kPortLinkError_chars = 160;
inline constexpr std::uint64_t kPortLinkNs_per_s = 1'000'000'000ULL;

struct PortLinkConfig {
  UdpAddress sim{};  // the sim board's link port (host as written, for messages)
  bool lockstep = true;
  std::uint32_t rate_Hz = 1000;  // real time: wait at most one period for a snapshot; 0 is refused
};

// Outcome of one wait for a snapshot.
enum class PortWait : std::uint8_t { kFresh, kDropped, kRejected, kTimeout, kClosed };

class PortLink {
 public:
  // `board` prefixes every message ("trc", "phantom"); it must outlive the link.
  PortLink(const char* board, const PortLinkConfig& config) noexcept;
  ~PortLink();
  PortLink(const PortLink&) = delete;
  PortLink& operator=(const PortLink&) = delete;

  [[nodiscard]] IoResult open() noexcept;
  // wait_for_step false: begin the cycle on the snapshot already held (open()'s answer).
  [[nodiscard]] IoResult begin_cycle(bool wait_for_step = true) noexcept;
  [[nodiscard]] IoResult end_cycle() noexcept;
  void close() noexcept;

  // Register `offset` (bytes) of the newest accepted snapshot.
  [[nodiscard]] std::uint16_t read16(std::uint8_t offset) const noexcept {
    return wire::snapshot_reg(view_, offset);
  }
  // Queues one write (ships a full queue first); a bad offset or a failed send marks io_failed.
  void write16(std::uint8_t offset, std::uint16_t value) noexcept;
  // Mid-cycle: ships the queue with kPortWriteSnapshotWanted and waits up to wait_ns for the
  // snapshot of the same step; false if none came.
  [[nodiscard]] bool request_snapshot(std::uint64_t wait_ns) noexcept;

  // Sets io_failed and the one-line last_error "<board>: sim link HOST:PORT: what"; returns result.
  IoResult fail(IoResult result, const char* what) noexcept;

  [[nodiscard]] const wire::PortSnapshotFrame& view() const noexcept { return view_; }
  [[nodiscard]] std::uint8_t pending_writes() const noexcept { return pending_.n_writes; }
  [[nodiscard]] std::uint32_t cycle() const noexcept { return cycle_; }  // end_cycle()s so far
  [[nodiscard]] bool is_open() const noexcept { return sock_.fd >= 0; }
  [[nodiscard]] bool io_failed() const noexcept { return failed_; }
  [[nodiscard]] bool lockstep() const noexcept { return config_.lockstep; }
  [[nodiscard]] std::uint64_t period_ns() const noexcept {
    return kPortLinkNs_per_s / config_.rate_Hz;
  }
  [[nodiscard]] const char* last_error() const noexcept { return error_; }
  [[nodiscard]] std::uint32_t rejected_snapshots() const noexcept { return rejected_; }
  [[nodiscard]] std::uint32_t dropped_snapshots() const noexcept { return dropped_; }

  // CLOCK_MONOTONIC in ns (wall time of the firmware process).
  [[nodiscard]] static std::uint64_t now_ns() noexcept;

 private:
  PortWait wait_snapshot(std::uint64_t timeout_ns) noexcept;
  bool send_pending(std::uint8_t flags) noexcept;

  const char* board_;
  PortLinkConfig config_;
  UdpSocket sock_{};
  wire::PortSnapshotFrame view_{};  // newest accepted snapshot
  wire::PortWriteFrame pending_{};
  std::uint32_t write_seq_ = 0;
  std::uint32_t cycle_ = 0;
  bool failed_ = false;
  std::uint32_t rejected_ = 0;
  std::uint32_t dropped_ = 0;
  char error_[kPortLinkError_chars] = {};
};

// The members of a register port interface (boards/trc's TrcPort, boards/phantom's PhantomPort
// declare the same ones) that are the link's alone; a port over the link derives from
// PortOverLink<its interface>, implements the rest (open, read16, monotonic_ns, and what else its
// interface has) and overrides begin_cycle/end_cycle where its card differs.
template <class Port>
class PortOverLink : public Port {
 public:
  [[nodiscard]] IoResult begin_cycle() noexcept override { return link_.begin_cycle(); }
  [[nodiscard]] IoResult end_cycle() noexcept override { return link_.end_cycle(); }
  void write16(std::uint8_t offset, std::uint16_t value) noexcept override {
    link_.write16(offset, value);
  }
  void close() noexcept override { link_.close(); }
  [[nodiscard]] bool io_failed() const noexcept override { return link_.io_failed(); }
  [[nodiscard]] bool lockstep() const noexcept override { return link_.lockstep(); }
  [[nodiscard]] const char* last_error() const noexcept override { return link_.last_error(); }

  // Snapshots rejected by the decoder (bad CRC, ...) and snapshots marked kInjectDropped.
  [[nodiscard]] std::uint32_t rejected_snapshots() const noexcept {
    return link_.rejected_snapshots();
  }
  [[nodiscard]] std::uint32_t dropped_snapshots() const noexcept {
    return link_.dropped_snapshots();
  }

 protected:
  PortOverLink(const char* board, const PortLinkConfig& config) noexcept : link_(board, config) {}
  ~PortOverLink() = default;  // as the interfaces': ports are not deleted through a base
  PortOverLink(const PortOverLink&) = delete;
  PortOverLink& operator=(const PortOverLink&) = delete;

  PortLink link_;  // closes the socket when the port goes
};

}  // namespace haptos::boards::sim_link
