#include "haptos/boards/phantom/hd_board.hpp"

#include <HD/hd.h>

#include <array>
#include <chrono>
#include <cmath>

#include "haptos/boards/phantom/phantom_tables.hpp"

namespace haptos::boards::phantom {
namespace {

constexpr double kMicroPerUnit = 1e6;
constexpr double kMilliPerUnit = 1e3;
constexpr std::uint8_t kAllAmps = (1U << kPhantomJoints) - 1U;

bool hd_failed() {
  const HDErrorInfo e = hdGetError();
  return HD_DEVICE_ERROR(e);
}

}  // namespace

IoResult HdBoard::open() noexcept {
  device_ = hdInitDevice(HD_DEFAULT_DEVICE);
  if (hd_failed()) {
    error_ = "phantom hd: hdInitDevice failed";
    return IoResult::kError;
  }
  hdEnable(HD_FORCE_OUTPUT);
  hdStartScheduler();
  if (hd_failed()) {
    error_ = "phantom hd: scheduler did not start";
    return IoResult::kError;
  }
  opened_ = true;
  return IoResult::kOk;
}

IoResult HdBoard::read(wire::SensorFrame& out) noexcept {
  if (!opened_) {
    return IoResult::kClosed;
  }
  hdBeginFrame(device_);
  in_frame_ = true;
  std::array<HDdouble, kPhantomJoints> q{};
  HDboolean safety = HD_FALSE;
  HDboolean inkwell = HD_FALSE;
  std::array<HDdouble, kPhantomJoints> temperature{};
  hdGetDoublev(HD_CURRENT_JOINT_ANGLES, q.data());
  hdGetBooleanv(HD_CURRENT_SAFETY_SWITCH, &safety);
  hdGetBooleanv(HD_CURRENT_INKWELL_SWITCH, &inkwell);
  hdGetDoublev(HD_MOTOR_TEMPERATURE, temperature.data());
  const bool failed = hd_failed();
  out = wire::SensorFrame{};
  out.seq = ++seq_;
  out.t_ns = now_ns();
  out.n_joints = static_cast<std::uint8_t>(kPhantomJoints);
  out.valid = wire::kSensorValidPosition;
  const std::array<double, kPhantomJoints> q_joint = {q[0], q[1], q[2] - q[1]};
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    out.q_urad[i] = static_cast<std::int32_t>(std::lround(q_joint[i] * kMicroPerUnit));
  }
  bool overheated = false;
  for (const HDdouble t : temperature) {
    overheated = overheated || t >= 1.0;
  }
  out.din = (safety != HD_FALSE ? wire::kDinDeadmanHeld : 0U) |
            (inkwell != HD_FALSE ? wire::kDinInkwellClosed : 0U) |
            (std::uint32_t{kAllAmps} << wire::kDinAmpOkShift);
  out.board_status =
      (overheated ? wire::kBoardFaultOvertemp : 0U) | (failed ? wire::kBoardFaultComm : 0U);
  out.watchdog = wire::BoardWatchdog::kArmed;
  return IoResult::kOk;
}

IoResult HdBoard::write(const wire::CommandFrame& cmd) noexcept {
  if (!opened_ || !in_frame_) {
    return IoResult::kClosed;
  }
  const bool torque =
      cmd.mode == wire::CommandMode::kTorque && (cmd.amp_enable_mask & kAllAmps) == kAllAmps;
  std::array<double, kPhantomJoints> tau{};
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    tau[i] = torque ? cmd.tau_uNm[i] / kMicroPerUnit : 0.0;
  }
  // Actuator torques Cᵀ τ (conversions.hpp), in mN·m as HD_CURRENT_JOINT_TORQUE takes them.
  const std::array<HDdouble, kPhantomJoints> tau_mNm = {
      tau[0] * kMilliPerUnit, (tau[1] - tau[2]) * kMilliPerUnit, tau[2] * kMilliPerUnit};
  hdSetDoublev(HD_CURRENT_JOINT_TORQUE, tau_mNm.data());
  hdEndFrame(device_);
  in_frame_ = false;
  return hd_failed() ? IoResult::kError : IoResult::kOk;
}

void HdBoard::close() noexcept {
  if (!opened_) {
    return;
  }
  hdStopScheduler();
  hdDisableDevice(device_);
  opened_ = false;
}

std::uint64_t HdBoard::now_ns() noexcept {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::steady_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace haptos::boards::phantom
