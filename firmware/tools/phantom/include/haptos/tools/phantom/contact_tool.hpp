// The PHANToM contact tool (id 9, "phantom-contact"): a virtual object φ(q) = 0 (constraint.hpp)
// rendered by the constrained Lagrangian (constrained_lagrangian.hpp) with texture and roughness
// (surface.hpp), switched as seed 003 §5.3 (001 §IV):
//   phase a  φ > ε        free motion: the free tool's compensation only
//   phase b  |φ| <= ε     collision: constrained motion control
//   phase c  φ < −ε       deformation: constrained motion control
// In phases b and c τ = J_φᵀ λ + surface + compensation; the multiplier may pull inside the ε band
// (the seeds' bilateral constraint): it snaps the tip onto φ = 0 from at most ε away, and a hand
// lifting with more than k ε m_n / m (dynamic) or k ε (static) leaves the band into phase a.
//
// Parameters (wire integers; names carry the unit):
//   1..3  gravity_permille, friction_permille (default 1000: 001 eq. 4 cancels B q̇ fully),
//         coulomb_band_urad_s                                   (gravity_tool.hpp)
//   4  shape              0 seed plane of 003 §6.1 (default), 1 plane, 2 sphere
//   5  level_um           y0 (seed plane, default 20000), d (plane), R (sphere)
//   6..8 vec_x/y/z        plane: normal ‰ (default (0, 0, 1000)); sphere: centre µm (base)
//   9  object             0 static (001 eq. 6–7, default), 1 dynamic (001 eq. 10–11, 003 eq. 9)
//   10 mass_mg            m of the dynamic object (1 .. 1e6, default 50000)
//   11 damping_mN_s_per_m b (0 .. 1e6, default 2000)
//   12 stiffness_N_per_m  k (0 .. 30000, default 500)
//   13 epsilon_um         ε (1 .. 50000, default 2000)
//   14 surface_preset     0 none (default), 1..4 seed 003 Table 1
//   15 mu_ppm             μ instead of the preset's (−1: the preset's, default)
//   16 roughness_load     0 eq. 19's scripted load (default), 1 the normal force λ
// params_ok: static k <= kPhantomMaxStiffness_N_per_m (the device's renderable stiffness) and the
// sampled-wall bound b > k T / 2 (wall_tool.hpp); dynamic m > 0 and √(k/m) T <= 2π / 20 (at least
// 20 samples per period of the object); a non-zero plane normal.
//
// State words: 0 phase (0 a, 1 b, 2 c), 1 φ µm, 2 λ mN, 3 f_r µN·m²/rad², 4 φ̇ µm/s,
// 5 m_n mg, 6 T_tex µN·m, 7 roughness load mN, 8 |f_T| µN, 9 phase changes since selection,
// 10 φ̈ target µm/s² (dynamic: −(bφ̇ + kφ)/m; static 0).
#pragma once

#include <array>
#include <cstdint>

#include "haptos/runtime/tool.hpp"
#include "haptos/tools/gravity_tool.hpp"
#include "haptos/tools/phantom/constraint.hpp"

namespace haptos::tools::phantom {

inline constexpr std::uint16_t kPhantomFreeToolId = 8;
inline constexpr std::uint16_t kPhantomContactToolId = 9;
inline constexpr std::uint16_t kPhantomGuidanceToolId = 10;

// The device's limits (devices.md §1.3, CHAI3D's values for a "PHANTOM" of no listed model — the
// 1.0A): 6 N, 1000 N/m, 8 N·s/m. The force limit enters the supervisor (servo_config.cpp), the
// stiffness limit the tools' params_ok.
inline constexpr double kPhantomMaxForce_N = 6.0;
inline constexpr std::int32_t kPhantomMaxStiffness_N_per_m = 1000;
inline constexpr std::int32_t kPhantomMaxDamping_N_s_per_m = 8;

inline constexpr std::uint16_t kParamShape = 4;
inline constexpr std::uint16_t kParamLevel_um = 5;
inline constexpr std::uint16_t kParamVecX = 6;
inline constexpr std::uint16_t kParamVecY = 7;
inline constexpr std::uint16_t kParamVecZ = 8;
inline constexpr std::uint16_t kParamObject = 9;
inline constexpr std::uint16_t kParamMass_mg = 10;
inline constexpr std::uint16_t kParamDamping_mN_s_per_m = 11;
inline constexpr std::uint16_t kParamStiffness_N_per_m = 12;
inline constexpr std::uint16_t kParamEpsilon_um = 13;
inline constexpr std::uint16_t kParamSurfacePreset = 14;
inline constexpr std::uint16_t kParamMu_ppm = 15;
inline constexpr std::uint16_t kParamRoughnessLoad = 16;

inline constexpr std::int32_t kLevelMax_um = 500'000;
inline constexpr std::int32_t kSeedY0Default_um = 20'000;  // seed 003 §6.1: y0 = 20 mm
inline constexpr std::int32_t kGainMax = 1'000'000;
// Stiffness in Q16 N/m (±32768).
inline constexpr std::int32_t kStiffnessMax_N_per_m = 30'000;
inline constexpr std::int32_t kMassDefault_mg = 50'000;
inline constexpr std::int32_t kDampingDefault_mN_s_per_m = 2'000;
inline constexpr std::int32_t kStiffnessDefault_N_per_m = 500;
inline constexpr std::int32_t kEpsilonMax_um = 50'000;
inline constexpr std::int32_t kEpsilonDefault_um = 2'000;
inline constexpr std::int32_t kMuMax_ppm = 1'000'000;
inline constexpr std::int32_t kFullCompensation_permille = 1000;

inline constexpr std::size_t kContactPhase = 0;
inline constexpr std::size_t kContactPhi_um = 1;
inline constexpr std::size_t kContactLambda_mN = 2;
inline constexpr std::size_t kContactFr_micro = 3;
inline constexpr std::size_t kContactPhiDot_um_per_s = 4;
inline constexpr std::size_t kContactNormalMass_mg = 5;
inline constexpr std::size_t kContactTexture_uNm = 6;
inline constexpr std::size_t kContactLoad_mN = 7;
inline constexpr std::size_t kContactTangential_uN = 8;
inline constexpr std::size_t kContactPhaseChanges = 9;
inline constexpr std::size_t kContactTargetAcc_um_per_s2 = 10;

enum class Phase : std::int32_t { kFree = 0, kCollision = 1, kDeformation = 2 };

// The compensation parameters of every PHANToM tool: the gravity tool's, with full viscous
// compensation by default (001 eq. 4).
inline constexpr ToolParam kPhantomCompensationParams[kCompensationParams] = {
    kGravityToolParams[0],
    {kParamFrictionPermille, "friction_permille", wire::WireUnit::none, 0, kPermille,
     kFullCompensation_permille},
    kGravityToolParams[2],
};

inline constexpr std::size_t kContactParams = 16;
static_assert(kContactParams <= runtime::kMaxToolParams, "the table must fit ToolState");
inline constexpr ToolParam kContactToolParams[kContactParams] = {
    kPhantomCompensationParams[0],
    kPhantomCompensationParams[1],
    kPhantomCompensationParams[2],
    {kParamShape, "shape", wire::WireUnit::none, 0, 2, 0},
    {kParamLevel_um, "level_um", wire::WireUnit::none, -kLevelMax_um, kLevelMax_um,
     kSeedY0Default_um},
    {kParamVecX, "vec_x", wire::WireUnit::none, -kLevelMax_um, kLevelMax_um, 0},
    {kParamVecY, "vec_y", wire::WireUnit::none, -kLevelMax_um, kLevelMax_um, 0},
    {kParamVecZ, "vec_z", wire::WireUnit::none, -kLevelMax_um, kLevelMax_um, kPermille},
    {kParamObject, "object", wire::WireUnit::none, 0, 1, 0},
    {kParamMass_mg, "mass_mg", wire::WireUnit::none, 1, kGainMax, kMassDefault_mg},
    {kParamDamping_mN_s_per_m, "damping_mN_s_per_m", wire::WireUnit::none, 0, kGainMax,
     kDampingDefault_mN_s_per_m},
    {kParamStiffness_N_per_m, "stiffness_N_per_m", wire::WireUnit::none, 0, kStiffnessMax_N_per_m,
     kStiffnessDefault_N_per_m},
    {kParamEpsilon_um, "epsilon_um", wire::WireUnit::none, 1, kEpsilonMax_um, kEpsilonDefault_um},
    {kParamSurfacePreset, "surface_preset", wire::WireUnit::none, 0, 4, 0},
    {kParamMu_ppm, "mu_ppm", wire::WireUnit::none, -1, kMuMax_ppm, -1},
    {kParamRoughnessLoad, "roughness_load", wire::WireUnit::none, 0, 1, 0},
};

[[nodiscard]] bool contact_params_ok(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params,
    std::uint32_t rate_Hz) noexcept;

// The phase of 003 §5.3 for φ and ε (exposed for the tests).
[[nodiscard]] Phase phase_of(robot::QPos phi_m, robot::QPos epsilon_m) noexcept;

void contact_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept;
void free_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept;

inline constexpr runtime::ToolEntry kPhantomFreeTool{
    kPhantomFreeToolId,         "phantom-free",      &free_tool_step,
    kPhantomCompensationParams, kCompensationParams, nullptr};
inline constexpr runtime::ToolEntry kPhantomContactTool{kPhantomContactToolId, "phantom-contact",
                                                        &contact_tool_step,    kContactToolParams,
                                                        kContactParams,        &contact_params_ok};

}  // namespace haptos::tools::phantom
