// TrcBoard: the PUMA 560 on a Trident TRC004/TRC006 as a haptos Board (boards/common/board.hpp),
// over any TrcPort backend. Firmware-side: fixed point, no heap, bounded loops.
//
// open():  ROBOT.C system_init (trc.md §2 "Init"): read STATUS, write DISCRETE =
//          (STATUS & 0xC000) >> 8, re-read STATUS; if not calibrated preset every counter to its
//          encoderOffset (the arm must be in READY: q = (0, −π/2, +π/2, 0, 0, 0)) and write
//          DISCRETE = 0; then every DAC 0x800 and power off.
// read():  counts (unwrapped) -> q_urad; valid = encoder | position; din from the backend; F/T
//          from the snapshot's RDT record (boards/ft); board_status and watchdog as below.
// write(): τ -> DAC codes (trunc(τ·motorScale) + 0x800, clamped); 0x800 for joints without amp
//          enable or in zero-torque mode; DISCRETE POWER_BIT iff any amp is enabled (brakes follow
//          arm power on the TRC, §5).
// close(): every DAC 0x800, POWER_BIT off.
//
// board_status / watchdog (the TRC has no readable amp fault or watchdog, §5, so we infer them):
//   kBoardFaultAmp      POWER_BIT requested but STATUS POWER_ON still 0 after
//                       power_on_timeout_cycles, or POWER_ON fell while POWER_BIT stayed set.
//   watchdog kExpired   POWER_ON fell while POWER_BIT stayed set (the card's watchdog or the
//                       E-stop chain dropped power), or CommandFrame::wdog_kick stuck for
//                       kick_stuck_limit_cycles; latched until POWER_BIT is cleared.
//   watchdog kArmed     POWER_BIT set and power on; kDisarmed otherwise.
//   kBoardFaultEncoder  a counter moved more than the plausible maximum in one cycle (glitch).
//   kBoardFaultComm     the port failed a register access this cycle.
//   kBoardStatusLockstep the backend runs in lockstep.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/board.hpp"
#include "haptos/boards/ft/ft_driver.hpp"
#include "haptos/boards/trc/conversions.hpp"
#include "haptos/boards/trc/trc_port.hpp"

namespace haptos::boards::trc {

inline constexpr std::uint32_t kDefaultRate_Hz = 1000;
inline constexpr std::uint32_t kDefaultPowerOnTimeout_cycles = 200;  // 200 ms at 1 kHz
inline constexpr std::uint32_t kDefaultKickStuckLimit_cycles = 10;
// Fastest plausible joint speed (PUMA 560 wrist joints stay below ~5 rad/s); anything faster
// between two reads is an encoder glitch.
inline constexpr std::int32_t kMaxPlausibleSpeed_mrad_per_s = 8000;

struct TrcBoardConfig {
  TrcRevision revision = TrcRevision::kRevE;
  std::uint32_t rate_Hz = kDefaultRate_Hz;
  std::uint32_t power_on_timeout_cycles = kDefaultPowerOnTimeout_cycles;
  std::uint32_t kick_stuck_limit_cycles = kDefaultKickStuckLimit_cycles;
  bool ft_bias_on_open = true;  // tare the F/T sensor at open() (the mean of ft.bias_average_records)
  ft::FtConfig ft{};
};

class TrcBoard final : public Board {
 public:
  TrcBoard(TrcPort& port, const TrcBoardConfig& config) noexcept;

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] IoResult read(wire::SensorFrame& out) noexcept override;
  [[nodiscard]] IoResult write(const wire::CommandFrame& cmd) noexcept override;
  void close() noexcept override;
  [[nodiscard]] std::uint64_t now_ns() noexcept override;
  [[nodiscard]] bool lockstep() const noexcept override;
  [[nodiscard]] const char* last_error() const noexcept override;

  // For tests and diagnostics.
  [[nodiscard]] std::uint16_t discrete_shadow() const noexcept { return discrete_; }
  [[nodiscard]] const std::array<std::uint16_t, kTrcJoints>& last_dac_codes() const noexcept {
    return dac_codes_;
  }
  [[nodiscard]] const ft::FtDriverState& ft_state() const noexcept { return ft_; }

 private:
  std::uint32_t status_bits(std::uint16_t status, bool glitch, bool io_failed) noexcept;
  void write_safe_outputs() noexcept;

  TrcPort& port_;
  TrcBoardConfig config_;
  EncoderUnwrap unwrap_{};
  ft::FtDriverState ft_{};
  std::array<std::uint16_t, kTrcJoints> dac_codes_{};
  std::array<std::int32_t, kTrcJoints> max_delta_counts_{};
  std::uint16_t discrete_ = 0;
  std::uint32_t seq_ = 0;
  std::uint64_t last_t_ns_ = 0;
  std::uint32_t power_wait_cycles_ = 0;
  std::uint32_t kick_stuck_cycles_ = 0;
  std::uint32_t last_kick_ = 0;
  bool have_kick_ = false;
  bool power_seen_ = false;  // POWER_ON was observed since POWER_BIT was last set
  bool power_lost_ = false;  // latched: POWER_ON fell while POWER_BIT stayed set
  bool kick_expired_ = false;
  bool amp_fault_ = false;
  bool cycle_open_ = false;  // begin_cycle() happened, end_cycle() not yet
  bool opened_ = false;
  wire::BoardWatchdog watchdog_ = wire::BoardWatchdog::kDisarmed;
  const char* error_ = "";
};

}  // namespace haptos::boards::trc
