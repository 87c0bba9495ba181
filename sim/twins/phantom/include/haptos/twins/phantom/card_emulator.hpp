// The PHANToM interface card of boards/phantom/registers.hpp, emulated at its registers for the
// board's tests and the closed-loop rig: the register window is plain memory that the firmware's
// MmioPort reads and writes; between servo cycles the emulator plays the device — counters from
// the plant's joint angles, DAC codes to joint torques through the amplifiers, cable ratios and
// motor constants (boards/phantom/phantom_tables.hpp, in double), the safety and inkwell switches,
// the card's watchdog and an injectable amplifier fault. Plus the double twin of the motor thermal
// model (boards/phantom/thermal.hpp).
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Dense>

#include "haptos/boards/phantom/phantom_tables.hpp"
#include "haptos/boards/phantom/registers.hpp"

namespace haptos::twins::phantom {

struct CardOptions {
  double amp_gain_A_per_V = boards::phantom::kDefaultAmpGain_A_per_V;
  // Counter values at actuator angle 0: quadrature counters start wherever power-up left them.
  std::array<std::int32_t, boards::phantom::kPhantomJoints> counter_offset{};
};

class PhantomCardEmulator {
 public:
  explicit PhantomCardEmulator(const CardOptions& options = {});

  // The register window (kRegisters words) for boards::phantom::MmioPort.
  [[nodiscard]] std::uint16_t* window() { return regs_.data(); }

  // Plant side, before the board reads: URDF joint angles → counters.
  void set_joint_angles(const Eigen::Vector3d& q_rad);
  void set_switches(bool safety_held, bool in_inkwell);
  void set_amp_fault(bool fault);
  // After the board wrote: the watchdog, the amplifier state and STATUS.
  void step();

  // What the motors apply now, URDF joint side, and their currents.
  [[nodiscard]] Eigen::Vector3d joint_torques_Nm() const;
  [[nodiscard]] Eigen::Vector3d motor_currents_A() const;
  [[nodiscard]] bool amps_on() const { return amps_on_; }
  [[nodiscard]] bool watchdog_expired() const { return expired_; }

 private:
  [[nodiscard]] std::uint16_t& reg(std::uint8_t offset) { return regs_.at(offset / 2U); }
  [[nodiscard]] std::uint16_t reg(std::uint8_t offset) const { return regs_.at(offset / 2U); }
  void publish_status();

  CardOptions options_;
  std::array<std::uint16_t, boards::phantom::kRegisters> regs_{};
  bool safety_ = false;
  bool inkwell_ = false;
  bool amp_fault_ = false;
  bool amps_on_ = false;
  bool expired_ = false;
  std::uint16_t last_kick_ = 0;
  std::uint32_t missed_ = 0;
};

// boards/phantom/thermal.hpp in double: rises over ambient, K.
struct ThermalTwin {
  std::array<double, boards::phantom::kPhantomJoints> winding_K{};
  std::array<double, boards::phantom::kPhantomJoints> housing_K{};
  double theta_max = 0.0;
  double scale = 1.0;
  bool limiting = false;

  void step(const Eigen::Vector3d& current_A, double dt_s);
};

}  // namespace haptos::twins::phantom
