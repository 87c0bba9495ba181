// The torus tool: wire parameters to TorusParams, torus_control with no bias, state words.
#include "haptos/tools/torus/torus_tool.hpp"

#include <type_traits>

#include "haptos/safety/wire_units.hpp"

namespace haptos::tools::torus {
namespace {

constexpr std::int32_t kMilliPerUnit = 1'000;
constexpr std::size_t kAxes = 3;
// Offsets of the torus's own entries from `first` (kTorusOwnParams order).
constexpr std::size_t kStiffness = 0;
constexpr std::size_t kDamping = 1;
constexpr std::size_t kL1 = 2;
constexpr std::size_t kL2 = 3;
constexpr std::size_t kCentre = 4;  // x, y, z at 4, 5, 6
constexpr std::size_t kOrientKp = 7;
constexpr std::size_t kOrientKd = 8;
constexpr std::size_t kForceGain = 9;
constexpr std::size_t kForceMax = 10;
constexpr std::size_t kFirstInToolTable = kCompensationParams;

QPos mm_to_m(std::int32_t mm) { return safety::from_wire<QPos>(mm, kMilliPerUnit); }
QGain milli_to_unit(std::int32_t milli) { return safety::from_wire<QGain>(milli, kMilliPerUnit); }

TorusToolMemory& torus_memory(runtime::ToolState& state) {
  return runtime::tool_memory<TorusToolMemory>(state);
}

WireParams default_wire() {
  WireParams w{};
  for (std::size_t i = 0; i < kTorusToolParams; ++i) {
    w[i] = kTorusToolParamTable[i].default_value;
  }
  return w;
}

}  // namespace

const runtime::ToolParam kTorusToolParamTable[kTorusToolParams] = {
    kGravityToolParams[0], kGravityToolParams[1], kGravityToolParams[2], kTorusOwnParams[0],
    kTorusOwnParams[1],    kTorusOwnParams[2],    kTorusOwnParams[3],    kTorusOwnParams[4],
    kTorusOwnParams[5],    kTorusOwnParams[6],    kTorusOwnParams[7],    kTorusOwnParams[8],
    kTorusOwnParams[9],    kTorusOwnParams[10],
};

TorusParams torus_params(const WireParams& values, std::size_t first) noexcept {
  TorusParams p;
  p.compensation = compensation_params(values);
  p.stiffness_N_per_m = QGain::from_int(values[first + kStiffness]);
  p.damping_N_s_per_m = QGain::from_int(values[first + kDamping]);
  p.geometry.L1_m = mm_to_m(values[first + kL1]);
  p.geometry.L2_m = mm_to_m(values[first + kL2]);
  for (std::size_t a = 0; a < kAxes; ++a) {
    p.geometry.C_m[a] = mm_to_m(values[first + kCentre + a]);
  }
  p.orient_kp_Nm_per_rad = milli_to_unit(values[first + kOrientKp]);
  p.orient_kd_Nm_s_per_rad = milli_to_unit(values[first + kOrientKd]);
  p.force_gain = milli_to_unit(values[first + kForceGain]);
  p.force_max_N = safety::from_wire<QForce>(values[first + kForceMax], kMilliPerUnit);
  return p;
}

TorusParams torus_default_params() noexcept { return torus_params(default_wire(), kFirstInToolTable); }

bool torus_wire_ok(const WireParams& values, std::uint32_t rate_Hz, std::size_t first) noexcept {
  const std::int64_t k = values[first + kStiffness];
  const std::int64_t b = values[first + kDamping];
  // D > K T / 2  ⇔  2 D rate > K (integers: no rounding in the decision), as the wall.
  const bool passive = k == 0 || 2 * b * std::int64_t{rate_Hz} > k;
  return passive && values[first + kL2] < values[first + kL1];
}

bool torus_params_ok(const WireParams& params, std::uint32_t rate_Hz) noexcept {
  return torus_wire_ok(params, rate_Hz, kFirstInToolTable);
}

void write_torus_words(const TorusControlOut& out,
                       std::array<std::int32_t, wire::kToolStateWords>& words) noexcept {
  words[kTorusStateTheta1_urad] = safety::to_micro(out.closest.theta.theta1_rad);
  words[kTorusStateTheta2_urad] = safety::to_micro(out.closest.theta.theta2_rad);
  for (std::size_t a = 0; a < kAxes; ++a) {
    words[kTorusStateDesired_um + a] = safety::to_micro(out.desired.E_m[a]);
    words[kTorusStateError_um + a] = safety::to_micro(out.error_m[a]);
    words[kTorusStateOrientationError_micro + a] = safety::to_micro(out.orientation_error[a]);
  }
  words[kTorusStateForceNormal_mN] = safety::to_milli(out.force_normal_N);
  words[kTorusStateForceTangential_mN] = safety::to_milli(out.force_tangential_N);
  words[kTorusStateForceT1_mN] = safety::to_milli(out.force_t_N[0]);
  words[kTorusStateForceT2_mN] = safety::to_milli(out.force_t_N[1]);
  words[kTorusStateDistance_um] = safety::to_micro(out.closest.distance_m);
  words[kTorusStateFlags] = static_cast<std::int32_t>(out.closest.flags);
  words[kTorusStateTheta1Rate_urad_per_s] = safety::to_micro(out.theta_rate_rad_per_s[0]);
  words[kTorusStateTheta2Rate_urad_per_s] = safety::to_micro(out.theta_rate_rad_per_s[1]);
  words[kTorusStateAssistT1_mN] = safety::to_milli(out.assist_t_N[0]);
  words[kTorusStateAssistT2_mN] = safety::to_milli(out.assist_t_N[1]);
}

void torus_tool_step(const ToolInput& in, runtime::ToolState& state,
                     JointArray<QTorque>& tau_Nm) noexcept {
  state.words = {};
  TorusToolMemory& memory = torus_memory(state);
  TorusControlOut out;
  torus_control(torus_params(state.params, kFirstInToolTable), in, memory.control, TorusBias{},
                out, tau_Nm);
  write_torus_words(out, state.words);
}

}  // namespace haptos::tools::torus
