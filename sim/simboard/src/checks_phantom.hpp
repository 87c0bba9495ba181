// Helpers the PHANToM tools' HIL checkers share (checks_phantom_contact.cpp,
// checks_phantom_guidance.cpp): the scenario's tool parameters with the tool's defaults, the
// [expect] window, the plant's tip and the double robot model of the PHANToM 1.0A.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "haptos/model/robot_data.hpp"
#include "haptos/model/robot_model.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/scenario/scenario.hpp"
#include "expectations.hpp"
#include "trace.hpp"

namespace haptos::simboard::phantom_checks {

// The value the firmware runs with: the scenario's [tool.params] NAME, else the default of the
// parameter of that id in `params` (the tool's table).
[[nodiscard]] double param(const scenario::Scenario& s, const runtime::ToolParam* params,
                           std::size_t n_params, std::uint16_t id);

[[nodiscard]] bool in_window(const scenario::Scenario& s, double t_s);

[[nodiscard]] Eigen::Vector3d eig(const Vec3& v);
[[nodiscard]] Eigen::Vector3d joints3(const Joints& q);

// The phantom10a model from the drive file (HAPTOS_MODELS_DIR), loaded once.
[[nodiscard]] const model::RobotModelD& robot();

// [expect.tool] key or a default.
[[nodiscard]] double expect_or(const scenario::Scenario& s, const std::string& key, double fallback);

// The sim's inkwell (board_rig_phantom.cpp; the 1.0A's own pose is not published, so
// boards/phantom's kSimInkwellJoint_rad, repeated here for the checkers, which do not link the
// board): the switch is closed while the plant is held there before [plant] undock_s, and again
// once the stylus, having left by more than kInkwellLeave_rad on some joint, is back within
// kInkwellDock_rad on every joint (2 mm at the 0.21 m upper arm: the well's seat); it stays
// closed until the stylus is more than kInkwellOpen_rad out (6 mm: the well's depth, so a hand
// holding the unpowered stylus in the well, sagging a few mm, keeps it docked).
inline constexpr double kInkwellJoint_rad[3] = {0.0, 0.29, -0.25};
inline constexpr double kInkwellDock_rad = 0.01;
inline constexpr double kInkwellOpen_rad = 0.03;
inline constexpr double kInkwellLeave_rad = 0.05;

// The device's faults and limits (issue 9, "faults as in the runtime issue"), [expect.tool] keys
// of the PHANToM tools' checkers:
//   motor_theta0, thermal_limiting  (inputs) the firmware's thermal estimate starts at θ0 and
//                                   limits the force or not (board_rig_phantom.cpp)
//   fault_code        the first latched fault's code (fault_codes.hpp): == in the first telemetry
//                     frame with a latch; that frame's torque zero, the card's DACs zero after
//                     that cycle's writes, and the fault's event logged                       ==
//   thermal_derate_max  max |τ_card| / |τ_cmd| on joint 2 over the window's last fifth (the
//                     vendor's warm-motor force limiting; cycles with |τ_cmd| > 50 mN·m)       <=
//   dock_idle         the first step the stylus is back in its inkwell (InkwellSwitch): the
//                     telemetry of that cycle idle with zero torque, the kInkwellDocked event in
//                     it, the card's DACs zero; and the torque back on (active) after it left
//                     the well and was armed again                                           (1)
void check_device_faults(const scenario::Scenario& s, const RunTrace& trace,
                         std::vector<CheckResult>& out);
inline constexpr const char* kDeviceFaultKeys[] = {"motor_theta0", "thermal_limiting",
                                                   "fault_code", "thermal_derate_max",
                                                   "dock_idle"};

class InkwellSwitch {
 public:
  // One step: the plant's joints and whether the rig holds it docked; true while closed.
  bool update(const Joints& q_rad, bool held);

 private:
  bool left_ = false;
  bool docked_ = false;
};

}  // namespace haptos::simboard::phantom_checks
