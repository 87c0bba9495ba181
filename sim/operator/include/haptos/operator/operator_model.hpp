// The operator model: a checked OperatorScript and the functions the sim board calls every step.
#pragma once

#include <cstdint>
#include <stdexcept>

#include "haptos/operator/operator_script.hpp"

namespace haptos::hand {

// A script that cannot be used: one line saying which entry and why.
class OperatorScriptError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct OperatorModel {
  OperatorScript script;
};

// Checks the script (times finite and increasing, segments and dead-man intervals sorted and
// non-overlapping, impedance within the ranges of operator_script.hpp, rotation matrices
// orthonormal, a path present when a spring mode is used) and throws OperatorScriptError if not.
[[nodiscard]] OperatorModel make_operator_model(OperatorScript script);

// The reference pose of the handle at t and its twist [v; ω] (base axes).
struct Reference {
  PoseD T_base_ref;
  Vector6 V_base_ref = Vector6::Zero();
};
[[nodiscard]] Reference reference_at(const OperatorModel& model, double t_s);

// The mode in force at t (the segment containing t, else the default mode).
[[nodiscard]] HandMode mode_at(const OperatorModel& model, double t_s);

// The wrench the hand applies ON the handle at time t, given the handle's pose and twist
// [v; ω] (base axes): [f N; m N·m] in base axes about the handle origin — PlantInput::F_ext with
// WrenchFrame::kBase. Spring: f = K (p_ref − p) + D (v_ref − v), clipped to max_force_N;
// m = K_r 2 e(R_ref, R) + D_r (ω_ref − ω), e the quaternion error of sim/model (2e ≈ θk),
// clipped to max_moment_Nm, only with orientation on.
[[nodiscard]] Vector6 operator_wrench(const OperatorModel& model, double t_s,
                                      const PoseD& T_base_handle, const Vector6& V_base_handle);

// The dead-man switch at t, and the SensorFrame din bits it sets (wire kDinDeadmanHeld).
[[nodiscard]] bool deadman_held(const OperatorModel& model, double t_s);
[[nodiscard]] std::uint32_t operator_din(const OperatorModel& model, double t_s);

}  // namespace haptos::hand
