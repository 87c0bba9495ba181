// HdBoard: the PHANToM through 3D Systems' OpenHaptics HD API (devices.md §1.5) as a haptos Board —
// joint angles in, joint torques out, for a device whose card only the vendor driver speaks
// (FireWire, EPP). Compiled only where HD/hd.h and libHD exist (boards/phantom/CMakeLists.txt);
// absent on the build machines, so this file is not compiled or tested there.
//
// read():  hdBeginFrame; HD_CURRENT_JOINT_ANGLES (rad, seed 003's q1, q2, q3 with q3 absolute) →
//          URDF joints (q1, q2, q3 − q2); HD_CURRENT_SAFETY_SWITCH → kDinDeadmanHeld,
//          HD_CURRENT_INKWELL_SWITCH → kDinInkwellClosed; HD_MOTOR_TEMPERATURE ≥ 1 →
//          kBoardFaultOvertemp; an HD error → kBoardFaultComm (once, then cleared).
// write(): URDF torques → actuator torques (Cᵀ τ) → HD_CURRENT_JOINT_TORQUE in mN·m (only in
//          CommandMode::kTorque with all amps enabled; zero otherwise); hdEndFrame.
// The vendor driver keeps its own force ramping, clamping and warm-motor limiting (hdEnable flags).
#pragma once

#include <cstdint>

#include "haptos/boards/board.hpp"

namespace haptos::boards::phantom {

class HdBoard final : public Board {
 public:
  HdBoard() noexcept = default;

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] IoResult read(wire::SensorFrame& out) noexcept override;
  [[nodiscard]] IoResult write(const wire::CommandFrame& cmd) noexcept override;
  void close() noexcept override;
  [[nodiscard]] std::uint64_t now_ns() noexcept override;
  [[nodiscard]] bool lockstep() const noexcept override { return false; }
  [[nodiscard]] const char* last_error() const noexcept override { return error_; }

 private:
  unsigned int device_ = 0;  // HHD
  bool opened_ = false;
  bool in_frame_ = false;
  std::uint32_t seq_ = 0;
  const char* error_ = "";
};

}  // namespace haptos::boards::phantom
