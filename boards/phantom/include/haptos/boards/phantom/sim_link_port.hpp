// SimLinkPort: the card of registers.hpp as the sim board emulates it (sim/devices/phantom), over
// UDP with the wire's port-level frames (shared/include/haptos/wire/README.md "Port-level sim
// link"): a PortSnapshotFrame carries the card's whole 0x40-byte read window (its trc_regs words
// are the window's words whatever the card), a PortWriteFrame the cycle's register writes in order.
// Host side (POSIX sockets, boards/sim-link's UdpSocket), the PHANToM's twin of boards/trc's
// SimLinkBackend — simpler: PhantomBoard never reads a register after writing one in a cycle, so
// there is no mid-cycle snapshot request. The snapshot wait, the write queue and the counters are
// boards/sim-link's PortLink; this class adds the card id check and the reuse of the hello.
//
// open():        sends an empty PortWrite with kPortWriteSnapshotWanted (the sim board learns our
//                address from it), waits for the answer and checks the card id in it.
// begin_cycle(): the first one after open() uses that answer (PhantomBoard::open's cycle 0); every
//                later one waits for the next step's snapshot, never reusing one. A snapshot marked
//                kInjectDropped or failing the decoder is a lost sample: kTimeout.
// end_cycle():   ships the writes with kPortWriteEndOfCycle: in lockstep the sim board then steps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "haptos/boards/phantom/phantom_board.hpp"
#include "haptos/boards/phantom/phantom_port.hpp"
#include "haptos/boards/sim_link/port_link.hpp"
#include "haptos/boards/sim_link/udp.hpp"

namespace haptos::boards::phantom {

// Lockstep: how long (wall time) to wait for the sim board before declaring it gone.
inline constexpr std::uint64_t kSimLinkLockstepWait_ns = sim_link::kPortLinkLockstepWait_ns;
inline constexpr std::size_t kSimLinkError_chars = sim_link::kPortLinkError_chars;

// The inkwell of the emulated device: URDF joint angles with the stylus docked. The 1.0A's own
// inkwell pose is not published (devices.md §1.5 gives only the calibration style); this one puts
// the tip at (0.1395, 0, −0.0997) m, 20 mm above seed 003 §6.1's plane z = y0 − l2 = −0.1197 m
// and its circle's centre line, so every scenario starts near where it works. The sim board's
// plant starts here and the firmware's board calibrates here (make_sim_board).
inline constexpr double kSimInkwellJoint_rad[kPhantomJoints] = {0.0, 0.29, -0.25};

struct SimLinkPortConfig {
  sim_link::UdpAddress sim{};  // the sim board's link port
  bool lockstep = true;
  std::uint32_t rate_Hz = kDefaultRate_Hz;  // real time: wait at most one period for a snapshot
};

class SimLinkPort final : public sim_link::PortOverLink<PhantomPort> {
 public:
  explicit SimLinkPort(const SimLinkPortConfig& config) noexcept;

  [[nodiscard]] IoResult open() noexcept override;
  // The first cycle after open() is PhantomBoard::open's: it runs on the hello's answer.
  [[nodiscard]] IoResult begin_cycle() noexcept override;
  // Offsets outside the card's window (registers.hpp) fail instead of wrapping.
  [[nodiscard]] std::uint16_t read16(std::uint8_t offset) noexcept override;
  // A cycle with a failed register access is reported as failed too (the TRC's is not).
  [[nodiscard]] IoResult end_cycle() noexcept override;
  // In lockstep the board's clock is the sim board's: the snapshot's simulated time.
  [[nodiscard]] std::uint64_t monotonic_ns() const noexcept override;

 private:
  bool hello_unused_ = false;  // open()'s answer not yet consumed by a begin_cycle()
};

// haptos-fw's --board phantom:sim@HOST:PORT: the port and the board over it, in caller storage
// (boards own no heap; neither may move once built).
struct SimBoardStorage {
  std::optional<SimLinkPort> port;
  std::optional<PhantomBoard> board;
};

inline constexpr const char* kSimBoardPrefix = "phantom:sim@";
inline constexpr std::size_t kMaxHostPortChars = 64;

// Parses `spec` ("phantom:sim@HOST:PORT[,warm=PERMILLE][,limiting=0|1]") and builds the board
// (not yet opened) calibrating at kSimInkwellJoint_rad; null with a one-line `error` for a bad
// spec. warm: PhantomBoardConfig::thermal_theta0 in ‰ (0..999; the sim board's warm-motor fault
// scenarios), limiting: thermal_limiting (default 1).
[[nodiscard]] Board* make_sim_board(const char* spec, std::uint32_t rate_Hz, bool lockstep,
                                    SimBoardStorage& storage, sim_link::ErrorText& error) noexcept;

}  // namespace haptos::boards::phantom
