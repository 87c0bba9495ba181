// The wall tool (id 3): a unilateral spring-damper wall in task space at the tool point
// (seed 000 §4.3: "virtual walls ... allowing the motion along a direction until a unilateral
// constraint is encountered"). The wall is either the half space n·p < d (unit normal n pointing
// out of the wall into free space, offset d along it), or a solid axis-aligned box (centre c, half
// sizes h; base frame) pushed out through its nearest face, n = ±e_a of the axis a with the
// smallest depth h_a - |p_a - c_a|. At the tool point p (base frame, FK) with velocity
// v = J_lin q̇:
//
//   penetration  x = d - n·p  (plane),  min_a h_a - |p_a - c_a|  (box);   rate ẋ = -n·v
//   force        F = clamp(k min(x, x_max) + b ẋ, 0, F_max) n   while x > 0, else 0
//                (pushes out, never pulls; x_max = 0.1 m, F_max = 1000 N keep the law inside its
//                formats when the tool starts deep inside a stiff wall — the joints' torque limits
//                bind long before: the PUMA's 187 N·m on joint 2 is about 230 N at the handle)
//   torque       τ = J_linᵀ F + the gravity tool's compensation (free space feels weightless)
//
// Passivity of a sampled wall (Colgate & Schenkel 1997; seed 000 §4.3: "for sampled data
// passivity, there must exist some inherent damping in the haptic display"): a wall of stiffness
// K and damping B rendered with a zero-order hold at period T is passive when the device's
// physical damping b satisfies  b > K T / 2 + |B|. This tool compensates the arm's friction
// (gravity_tool.hpp), so the handle's physical damping is not counted on; what it does enforce is
// the necessary half of the relation, that the rendered damping covers the energy the hold adds
// per unit of penetration speed:  B > K T / 2  (with K = 0 any B). set_tool_param refuses a
// stiffness or damping that breaks it at the servo rate (runtime kParamRejected event), e.g. at
// 1 kHz a 2000 N/m wall needs more than 1 N·s/m; at 4 kHz 0.25 N·s/m.
//
// Parameters (wire integers; the names carry the unit; ids 1..3 are the gravity tool's):
//   1..3 gravity_permille, friction_permille, coulomb_band_urad_s   (gravity_tool.hpp)
//   4 stiffness_N_per_m    k (0 .. 20000, default 2000)
//   5 damping_N_s_per_m    b (0 .. 500, default 5)
//   6..8 normal_x/y/z_permille  n before normalisation (-1000 .. 1000, default (0, 0, 1000): a
//        floor); the zero vector is refused
//   9 offset_mm            d (-2000 .. 2000, default 400: a floor 0.4 m above the PUMA's
//                          mounting surface, below the tool at the ready pose)
//   10 shape               0 plane (default), 1 box
//   11..13 box_centre_x/y/z_mm   c (-2000 .. 2000, default (600, 0, 600))
//   14..16 box_half_x/y/z_mm     h (1 .. 1000, default 100)
// State words: 0 penetration µm (x, 0 outside), 1 force mN (|F|), 2 contact flag (1 while x > 0).
#pragma once

#include <array>
#include <cstdint>

#include "haptos/runtime/tool.hpp"
#include "haptos/tools/gravity_tool.hpp"

namespace haptos::tools {

inline constexpr std::uint16_t kWallToolId = 3;

inline constexpr std::uint16_t kParamStiffness_N_per_m = 4;
inline constexpr std::uint16_t kParamDamping_N_s_per_m = 5;
inline constexpr std::uint16_t kParamNormalX_permille = 6;
inline constexpr std::uint16_t kParamNormalY_permille = 7;
inline constexpr std::uint16_t kParamNormalZ_permille = 8;
inline constexpr std::uint16_t kParamOffset_mm = 9;

inline constexpr std::uint16_t kParamShape = 10;
inline constexpr std::uint16_t kParamBoxCentreX_mm = 11;
inline constexpr std::uint16_t kParamBoxCentreY_mm = 12;
inline constexpr std::uint16_t kParamBoxCentreZ_mm = 13;
inline constexpr std::uint16_t kParamBoxHalfX_mm = 14;
inline constexpr std::uint16_t kParamBoxHalfY_mm = 15;
inline constexpr std::uint16_t kParamBoxHalfZ_mm = 16;

inline constexpr std::int32_t kWallShapePlane = 0;
inline constexpr std::int32_t kWallShapeBox = 1;
inline constexpr std::int32_t kBoxCentreDefaultXZ_mm = 600;
inline constexpr std::int32_t kBoxHalfMin_mm = 1;
inline constexpr std::int32_t kBoxHalfMax_mm = 1'000;
inline constexpr std::int32_t kBoxHalfDefault_mm = 100;

inline constexpr std::int32_t kStiffnessMax_N_per_m = 20'000;
inline constexpr std::int32_t kStiffnessDefault_N_per_m = 2'000;
inline constexpr std::int32_t kDampingMax_N_s_per_m = 500;
inline constexpr std::int32_t kDampingDefault_N_s_per_m = 5;
inline constexpr std::int32_t kOffsetMax_mm = 2'000;
inline constexpr std::int32_t kOffsetDefault_mm = 400;

inline constexpr double kPenetrationMax_m = 0.1;
inline constexpr double kWallForceMax_N = 1000.0;

inline constexpr std::size_t kWallStatePenetration_um = 0;
inline constexpr std::size_t kWallStateForce_mN = 1;
inline constexpr std::size_t kWallStateContact = 2;

inline constexpr std::size_t kWallParams = 16;
static_assert(kWallParams <= runtime::kMaxToolParams, "the wall's table must fit ToolState");
inline constexpr ToolParam kWallToolParams[kWallParams] = {
    kGravityToolParams[0],
    kGravityToolParams[1],
    kGravityToolParams[2],
    {kParamStiffness_N_per_m, "stiffness_N_per_m", wire::WireUnit::none, 0, kStiffnessMax_N_per_m,
     kStiffnessDefault_N_per_m},
    {kParamDamping_N_s_per_m, "damping_N_s_per_m", wire::WireUnit::none, 0, kDampingMax_N_s_per_m,
     kDampingDefault_N_s_per_m},
    {kParamNormalX_permille, "normal_x_permille", wire::WireUnit::none, -kPermille, kPermille, 0},
    {kParamNormalY_permille, "normal_y_permille", wire::WireUnit::none, -kPermille, kPermille, 0},
    {kParamNormalZ_permille, "normal_z_permille", wire::WireUnit::none, -kPermille, kPermille,
     kPermille},
    {kParamOffset_mm, "offset_mm", wire::WireUnit::none, -kOffsetMax_mm, kOffsetMax_mm,
     kOffsetDefault_mm},
    {kParamShape, "shape", wire::WireUnit::none, kWallShapePlane, kWallShapeBox, kWallShapePlane},
    {kParamBoxCentreX_mm, "box_centre_x_mm", wire::WireUnit::none, -kOffsetMax_mm, kOffsetMax_mm,
     kBoxCentreDefaultXZ_mm},
    {kParamBoxCentreY_mm, "box_centre_y_mm", wire::WireUnit::none, -kOffsetMax_mm, kOffsetMax_mm,
     0},
    {kParamBoxCentreZ_mm, "box_centre_z_mm", wire::WireUnit::none, -kOffsetMax_mm, kOffsetMax_mm,
     kBoxCentreDefaultXZ_mm},
    {kParamBoxHalfX_mm, "box_half_x_mm", wire::WireUnit::none, kBoxHalfMin_mm, kBoxHalfMax_mm,
     kBoxHalfDefault_mm},
    {kParamBoxHalfY_mm, "box_half_y_mm", wire::WireUnit::none, kBoxHalfMin_mm, kBoxHalfMax_mm,
     kBoxHalfDefault_mm},
    {kParamBoxHalfZ_mm, "box_half_z_mm", wire::WireUnit::none, kBoxHalfMin_mm, kBoxHalfMax_mm,
     kBoxHalfDefault_mm},
};

// The wall's force law along the normal, N: clamp(k min(x, x_max) + b ẋ, 0, F_max) for x > 0,
// else 0. x in m, ẋ in m/s, k in N/m, b in N·s/m (exposed for the tests).
[[nodiscard]] robot::QForce wall_force_N(std::int32_t stiffness_N_per_m,
                                         std::int32_t damping_N_s_per_m, robot::QPos x_m,
                                         robot::QPos xdot_m_per_s) noexcept;

// B > K T / 2 (or K = 0) at rate 1/T, and a non-zero normal for the plane: the set_tool_param
// check.
[[nodiscard]] bool wall_params_ok(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                                  std::uint32_t rate_Hz) noexcept;

void wall_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept;

inline constexpr runtime::ToolEntry kWallTool{kWallToolId, "wall", &wall_tool_step,
                                              kWallToolParams, kWallParams, &wall_params_ok};

}  // namespace haptos::tools
