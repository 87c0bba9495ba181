// The torus tool (id 4): the handle bound to the torus of a virtual 2-DOF manipulator (seed 000
// §3.3, §4.2, §5, §7.2): torus_control (torus.hpp) with no bias. Parameters: torus.hpp's table
// after the gravity tool's three.
//
// State words (TelemetryFrame::tool_state):
//   0, 1    θ1, θ2 of the closest point, µrad
//   2..4    desired point E (x, y, z), base frame, µm
//   5..7    error E - R (x, y, z), base frame, µm
//   8       normal force n · f, mN (f: the force the handle applies to the hand, base)
//   9       tangential force |(t1 · f, t2 · f)|, mN
//   10, 11  t1 · f, t2 · f, mN
//   12      signed distance of R from the torus, µm (> 0 outside the tube)
//   13      torus_closest flags (1 on the axis, 2 on the centre circle)
//   14, 15  θ̇1, θ̇2, µrad/s
//   16..18  orientation error vec(q_d q⁻¹) (≈ half the rotation vector), millionths
//   19, 20  the tangential force loop's added force along t1, t2, mN (not in 8..11)
#pragma once

#include <array>
#include <cstdint>

#include "haptos/runtime/tool.hpp"
#include "haptos/tools/gravity_tool.hpp"
#include "haptos/tools/torus/torus.hpp"

namespace haptos::tools::torus {

inline constexpr std::size_t kTorusStateTheta1_urad = 0;
inline constexpr std::size_t kTorusStateTheta2_urad = 1;
inline constexpr std::size_t kTorusStateDesired_um = 2;  // x, y, z at 2, 3, 4
inline constexpr std::size_t kTorusStateError_um = 5;    // x, y, z at 5, 6, 7
inline constexpr std::size_t kTorusStateForceNormal_mN = 8;
inline constexpr std::size_t kTorusStateForceTangential_mN = 9;
inline constexpr std::size_t kTorusStateForceT1_mN = 10;
inline constexpr std::size_t kTorusStateForceT2_mN = 11;
inline constexpr std::size_t kTorusStateDistance_um = 12;
inline constexpr std::size_t kTorusStateFlags = 13;
inline constexpr std::size_t kTorusStateTheta1Rate_urad_per_s = 14;
inline constexpr std::size_t kTorusStateTheta2Rate_urad_per_s = 15;
inline constexpr std::size_t kTorusStateOrientationError_micro = 16;  // x, y, z at 16, 17, 18
inline constexpr std::size_t kTorusStateAssistT1_mN = 19;
inline constexpr std::size_t kTorusStateAssistT2_mN = 20;

inline constexpr std::size_t kTorusToolParams = kCompensationParams + kTorusParamCount;
static_assert(kTorusToolParams <= runtime::kMaxToolParams, "the torus's table must fit ToolState");

// The tool's table: compensation, then the torus's own entries.
extern const runtime::ToolParam kTorusToolParamTable[kTorusToolParams];

// What the tool keeps between cycles.
struct TorusToolMemory {
  TorusControlMemory control;
};

// The state words of `out` (layout above); shared with tools built on the torus.
void write_torus_words(const TorusControlOut& out, std::array<std::int32_t, wire::kToolStateWords>& words) noexcept;

[[nodiscard]] bool torus_params_ok(const WireParams& params, std::uint32_t rate_Hz) noexcept;

void torus_tool_step(const ToolInput& in, runtime::ToolState& state, JointArray<QTorque>& tau_Nm) noexcept;

inline constexpr runtime::ToolEntry kTorusTool{kTorusToolId, "torus", &torus_tool_step,
                                               kTorusToolParamTable, kTorusToolParams,
                                               &torus_params_ok};

}  // namespace haptos::tools::torus
