// PhantomBoard: the PHANToM 1.0A on the card of registers.hpp as a haptos Board
// (boards/common/board.hpp), over any PhantomPort. Firmware side: fixed point, no heap, bounded
// loops.
//
// open():  checks the card id (the port), writes every DAC 0x8000, amps off, the watchdog limit.
// read():  counters (lo, then hi) → actuator angles (minus the inkwell calibration offset) →
//          URDF joint angles (conversions.hpp) → q_urad, valid = position. din: the safety
//          (stylus) switch is the dead-man (kDinDeadmanHeld), the inkwell switch kDinInkwellClosed,
//          amp-ok bits while the amps are on without fault.
// write(): τ (URDF joints) → actuator torques → × the thermal scale (1 with thermal_limiting off)
//          → DAC codes, only in
//          CommandMode::kTorque with all three amps enabled, calibrated and out of the inkwell;
//          0x8000 and amps off otherwise. The thermal model (thermal.hpp) runs on the currents of
//          the codes written, every cycle (it cools while the amps are off).
//
// Inkwell calibration (HD_CALIBRATION_INKWELL, devices.md §1.5): the counters are relative
// (quadrature, no index); while the stylus sits in the inkwell the board knows the pose
// (config.inkwell_actuator_rad) and re-zeroes each counter there. Until the first inkwell visit
// after open() the angles are not trusted: no torque (the vendor's "needs calibration").
//
// board_status: kBoardFaultAmp (STATUS amp fault), kBoardFaultOvertemp (θ ≥ 1, the vendor's
// HD_WARM_MOTORS error; the supervisor latches it), kBoardFaultComm (a failed register access).
// watchdog: kExpired while STATUS says the card's watchdog cut the amps, kArmed while they are on.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/board.hpp"
#include "haptos/boards/phantom/conversions.hpp"
#include "haptos/boards/phantom/phantom_port.hpp"
#include "haptos/boards/phantom/thermal.hpp"

namespace haptos::boards::phantom {

inline constexpr std::uint32_t kDefaultRate_Hz = 1000;
// The card cuts the amplifiers after this many cycles without a kick (10 ms at 1 kHz).
inline constexpr std::uint16_t kDefaultWatchdogLimit_cycles = 10;

struct PhantomBoardConfig {
  std::uint32_t rate_Hz = kDefaultRate_Hz;
  DriveScales scales = kDefaultDriveScales;
  std::uint16_t watchdog_limit_cycles = kDefaultWatchdogLimit_cycles;
  // Actuator angles (seed 003's q1, q2, q3) with the stylus in its inkwell.
  ActuatorArray<QJointPos> inkwell_actuator_rad{};
  // The vendor's warm-motor force limiting (HD_SOFTWARE_FORCE_LIMIT may switch it off there too).
  // Off, a sustained stall heats the winding past θ = 1 and the overtemp fault stops the servo.
  bool thermal_limiting = true;
  // The motors' normalised temperature θ (0 room .. 1 overheat) the estimate starts from at
  // open(), winding and housing alike: 0 for a device that rested; a restart right after a session
  // starts warm (the estimate cannot measure it, devices.md §1.4).
  QNormTemp thermal_theta0{};
};

class PhantomBoard final : public Board {
 public:
  PhantomBoard(PhantomPort& port, const PhantomBoardConfig& config) noexcept;

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] IoResult read(wire::SensorFrame& out) noexcept override;
  [[nodiscard]] IoResult write(const wire::CommandFrame& cmd) noexcept override;
  void close() noexcept override;
  [[nodiscard]] std::uint64_t now_ns() noexcept override { return port_.monotonic_ns(); }
  [[nodiscard]] bool lockstep() const noexcept override { return port_.lockstep(); }
  [[nodiscard]] const char* last_error() const noexcept override { return error_; }

  // For tests and diagnostics.
  [[nodiscard]] const ActuatorArray<std::uint16_t>& last_dac_codes() const noexcept {
    return codes_;
  }
  [[nodiscard]] const ThermalState& thermal() const noexcept { return thermal_; }
  [[nodiscard]] bool calibrated() const noexcept { return calibrated_; }
  [[nodiscard]] const PhantomBoardConfig& config() const noexcept { return config_; }

 private:
  void write_outputs(bool amps_on, std::uint16_t watchdog_kick) noexcept;

  PhantomPort& port_;
  PhantomBoardConfig config_;
  ThermalModel thermal_model_{};
  ThermalState thermal_{};
  ActuatorArray<std::int32_t> offset_counts_{};
  ActuatorArray<std::uint16_t> codes_{};
  std::uint32_t seq_ = 0;
  std::uint16_t kick_ = 0;
  std::uint16_t status_ = 0;
  bool calibrated_ = false;
  bool opened_ = false;
  const char* error_ = "";
};

}  // namespace haptos::boards::phantom
