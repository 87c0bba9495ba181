// The shift tool (id 5): the H shift pattern on the torus (seed 000 §4.3, §7.3). The handle is
// bound to the torus by the torus controller (torus.hpp: closest point, null-space filter S,
// optimal impedance, wrist PD, gravity and friction compensation), and the pattern adds its
// generalized force in (θ1, θ2) as the controller's TorusBias:
//
//   x = ρ1 θ1,  y = L2 θ2   (pattern coordinates, m; ρ1 = L1 + L2, the pattern centred at θ = 0,
//                            the torus's default handle point E(0, 0))
//   F = walls + detent + assist + knob   (pattern.hpp, feel.hpp; N along x, y)
//   Q = (ρ1 F_x, L2 F_y)                 (N·m per rad: the virtual joint torques)
//
// which the controller renders as the tangential force t1 Q1 / r - t2 Q2 / L2, r = L1 + L2 cθ2:
// |F| exactly at θ2 = 0, ρ1 / r times it along t1 elsewhere (at most 1.13 at the narrow pattern's
// gate ends, θ2 = ±0.5 rad: the walls there are that much stiffer along x, never softer). θ and θ̇
// of this cycle come from the same closest-point query the controller makes (torus_closest and
// the θ(x) Jacobian, eq. 3.135-3.143), so the walls act without a cycle's delay. The hand force for
// the assist is the F/T force (base axes) projected on t1 and on dE/dθ2 / L2 = -t2; without a
// healthy sensor the assist is off. The torus's geometry and wrist gains are its defaults
// (torus.hpp); its stiffness and damping are parameters here.
//
// Parameters (wire integers; the names carry the unit; ids 1..3 are the gravity tool's):
//   1..3 gravity_permille, friction_permille, coulomb_band_urad_s    (gravity_tool.hpp)
//   4 torus_stiffness_N_per_m    (0 .. 20000, default 4000)  the torus's K
//   5 torus_damping_N_s_per_m    (0 .. 500, default 40)       the torus's D (D > K T / 2)
//   6 preset                     0 wide (default), 1 narrow   (pattern.hpp)
//   7 lame_n                     even, 2 .. 40, default 12    (seed 000 §4.3)
//   8 wall_stiffness_N_per_m     (0 .. 100000, default 12000; stable at every n, corner_rig;
//                                haptos-shift-sweep finds the limit, README)
//   9 wall_damping_N_s_per_m     (0 .. 500, default 20)       D > K T / 2 like every wall
//   10 detent_depth_um           d (1000 .. 20000, default 8000; the preset must hold it:
//                                pattern.hpp detent_valid)
//   11 detent_force_mN           F_d (0 .. 20000, default 3000)
//   12 assist_permille           α (0 .. 500, default 100)
//   13 assist_max_mN             F_a,max (0 .. 10000, default 2000)
//   14 assist_on_mN              F_on (100 .. 10000, default 1500)
//   15 knob_mass_g               m (0 .. 2000, default 0: off)
// Fixed: the wall force cap 100 N (the PUMA's joint limits bind near 230 N at the handle), the
// knob force cap 10 N.
//
// State words (TelemetryFrame::tool_state):
//   0 θ1 µrad, 1 θ2 µrad (the handle's closest point), 2 gear (0 neutral, 1..4),
//   3 penetration µm (the deepest wall δ, 0 inside), 4 wall force mN (|F_walls|),
//   5 detent force mN (signed, toward neutral > 0: resisting a push in; < 0: pulling in),
//   6 assist force mN (|F_a|), 7 x µm, 8 y µm (pattern coordinates), 9 knob force mN (|F_k|),
//   10 distance from the torus µm (signed, > 0 outside the tube), 11 normal force mN,
//   12 tangential force mN (the torus controller's), 13 inside flag (1 inside the region).
#pragma once

#include <array>
#include <cstdint>

#include "haptos/runtime/tool.hpp"
#include "haptos/tools/gravity_tool.hpp"
#include "haptos/tools/shift/feel.hpp"
#include "haptos/tools/shift/pattern.hpp"
#include "haptos/tools/torus/torus.hpp"

namespace haptos::tools::shift {

inline constexpr std::uint16_t kShiftToolId = 5;

inline constexpr std::uint16_t kParamTorusStiffness_N_per_m = 4;
inline constexpr std::uint16_t kParamTorusDamping_N_s_per_m = 5;
inline constexpr std::uint16_t kParamPreset = 6;
inline constexpr std::uint16_t kParamLameExponent = 7;
inline constexpr std::uint16_t kParamWallStiffness_N_per_m = 8;
inline constexpr std::uint16_t kParamWallDamping_N_s_per_m = 9;
inline constexpr std::uint16_t kParamDetentDepth_um = 10;
inline constexpr std::uint16_t kParamDetentForce_mN = 11;
inline constexpr std::uint16_t kParamAssistPermille = 12;
inline constexpr std::uint16_t kParamAssistMax_mN = 13;
inline constexpr std::uint16_t kParamAssistOn_mN = 14;
inline constexpr std::uint16_t kParamKnobMass_g = 15;

inline constexpr std::int32_t kWallStiffnessMax_N_per_m = 100'000;
inline constexpr std::int32_t kWallStiffnessDefault_N_per_m = 12'000;
inline constexpr std::int32_t kWallDampingMax_N_s_per_m = 500;
inline constexpr std::int32_t kWallDampingDefault_N_s_per_m = 20;
inline constexpr std::int32_t kDetentDepthMin_um = 1'000;
inline constexpr std::int32_t kDetentDepthMax_um = 20'000;
inline constexpr std::int32_t kDetentDepthDefault_um = 8'000;
inline constexpr std::int32_t kDetentForceMax_mN = 20'000;
inline constexpr std::int32_t kDetentForceDefault_mN = 3'000;
inline constexpr std::int32_t kAssistPermilleMax = 500;
inline constexpr std::int32_t kAssistPermilleDefault = 100;
inline constexpr std::int32_t kAssistMaxMax_mN = 10'000;
inline constexpr std::int32_t kAssistMaxDefault_mN = 2'000;
inline constexpr std::int32_t kAssistOnMin_mN = 100;
inline constexpr std::int32_t kAssistOnMax_mN = 10'000;
inline constexpr std::int32_t kAssistOnDefault_mN = 1'500;
inline constexpr std::int32_t kKnobMassMax_g = 2'000;
inline constexpr double kWallForceMax_N = 100.0;
inline constexpr double kKnobForceMax_N = 10.0;

inline constexpr std::size_t kShiftParamCount = 15;
inline constexpr runtime::ToolParam kShiftToolParams[kShiftParamCount] = {
    kGravityToolParams[0],
    kGravityToolParams[1],
    kGravityToolParams[2],
    {kParamTorusStiffness_N_per_m, "torus_stiffness_N_per_m", wire::WireUnit::none, 0,
     torus::kTorusStiffnessMax_N_per_m, torus::kTorusStiffnessDefault_N_per_m},
    {kParamTorusDamping_N_s_per_m, "torus_damping_N_s_per_m", wire::WireUnit::none, 0,
     torus::kTorusDampingMax_N_s_per_m, torus::kTorusDampingDefault_N_s_per_m},
    {kParamPreset, "preset", wire::WireUnit::none, static_cast<std::int32_t>(PatternPreset::kWide),
     static_cast<std::int32_t>(PatternPreset::kNarrow), static_cast<std::int32_t>(PatternPreset::kWide)},
    {kParamLameExponent, "lame_n", wire::WireUnit::none, kLameExponentMin, kLameExponentMax,
     kLameExponentDefault},
    {kParamWallStiffness_N_per_m, "wall_stiffness_N_per_m", wire::WireUnit::none, 0,
     kWallStiffnessMax_N_per_m, kWallStiffnessDefault_N_per_m},
    {kParamWallDamping_N_s_per_m, "wall_damping_N_s_per_m", wire::WireUnit::none, 0,
     kWallDampingMax_N_s_per_m, kWallDampingDefault_N_s_per_m},
    {kParamDetentDepth_um, "detent_depth_um", wire::WireUnit::um, kDetentDepthMin_um,
     kDetentDepthMax_um, kDetentDepthDefault_um},
    {kParamDetentForce_mN, "detent_force_mN", wire::WireUnit::mN, 0, kDetentForceMax_mN,
     kDetentForceDefault_mN},
    {kParamAssistPermille, "assist_permille", wire::WireUnit::none, 0, kAssistPermilleMax,
     kAssistPermilleDefault},
    {kParamAssistMax_mN, "assist_max_mN", wire::WireUnit::mN, 0, kAssistMaxMax_mN,
     kAssistMaxDefault_mN},
    {kParamAssistOn_mN, "assist_on_mN", wire::WireUnit::mN, kAssistOnMin_mN, kAssistOnMax_mN,
     kAssistOnDefault_mN},
    {kParamKnobMass_g, "knob_mass_g", wire::WireUnit::none, 0, kKnobMassMax_g, 0},
};

inline constexpr std::size_t kShiftStateTheta1_urad = 0;
inline constexpr std::size_t kShiftStateTheta2_urad = 1;
inline constexpr std::size_t kShiftStateGear = 2;
inline constexpr std::size_t kShiftStatePenetration_um = 3;
inline constexpr std::size_t kShiftStateWallForce_mN = 4;
inline constexpr std::size_t kShiftStateDetentForce_mN = 5;
inline constexpr std::size_t kShiftStateAssistForce_mN = 6;
inline constexpr std::size_t kShiftStateX_um = 7;
inline constexpr std::size_t kShiftStateY_um = 8;
inline constexpr std::size_t kShiftStateKnobForce_mN = 9;
inline constexpr std::size_t kShiftStateTorusDistance_um = 10;
inline constexpr std::size_t kShiftStateNormalForce_mN = 11;
inline constexpr std::size_t kShiftStateTangentialForce_mN = 12;
inline constexpr std::size_t kShiftStateInside = 13;

// Everything the parameters determine, in the firmware's formats.
struct ShiftConfig {
  torus::TorusParams torus{};
  PatternGeometry geometry{};
  PatternCurves curves{};
  WallParams wall{};
  DetentParams detent{};
  AssistParams assist{};
  KnobParams knob{};
  QLen rho1_m{};  // L1 + L2: metres of x per rad of θ1
};

// The configuration of a parameter set; false when it is not a valid pattern (odd n, a detent
// the gates cannot hold).
[[nodiscard]] bool shift_config(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                                ShiftConfig& out) noexcept;

// The tool's private state (tool_memory): all-zero on selection. The configuration is converted
// from the parameters once and again only when they change (a kSetParam between cycles), not
// every cycle: it is a third of the cycle's work otherwise (shift_bench.cpp).
struct ShiftMemory {
  torus::TorusControlMemory torus{};
  KnobState knob{};
  std::uint32_t config_valid = 0;
  std::array<std::int32_t, runtime::kMaxToolParams> config_params{};
  ShiftConfig config{};
};

// One cycle's pattern quantities, for the tool's words and the tests.
struct ShiftOut {
  torus::TorusControlOut torus{};
  Vec2Len p_m{};
  WallForces walls{};
  DetentForce detent{};
  Vec2Force assist_N{};
  Vec2Force knob_N{};
  std::int32_t gear = 0;
  bool inside = false;
};

// The cycle with an explicit configuration (the step converts its parameters and calls this).
void shift_control(const ShiftConfig& cfg, const runtime::ToolInput& in, ShiftMemory& memory,
                   ShiftOut& out, runtime::JointArray<runtime::QTorque>& tau_Nm) noexcept;

[[nodiscard]] bool shift_params_ok(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                                   std::uint32_t rate_Hz) noexcept;

void shift_tool_step(const runtime::ToolInput& in, runtime::ToolState& state,
                     runtime::JointArray<runtime::QTorque>& tau_Nm) noexcept;

inline constexpr runtime::ToolEntry kShiftTool{kShiftToolId,      "shift",          &shift_tool_step,
                                               kShiftToolParams,  kShiftParamCount, &shift_params_ok};

}  // namespace haptos::tools::shift
