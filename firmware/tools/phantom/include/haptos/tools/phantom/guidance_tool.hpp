// The PHANToM guidance tool (id 10, "phantom-guidance"): a teacher's trajectory guides the
// trainee's hand (seed 003 §5, seed 001 §IV, §VI). The teacher is scripted, started at selection,
// held at its end point after the duration: the circle of 003 §6.1 (circle_path.hpp) in the air
// (modes 0–2) or drawn ON the plane φ = 0 with a pressing teacher (mode 3), or a calligraphy
// stroke on the plane with a thick/thin pen pressure (mode 4, stroke_path.hpp).
//
// Free-motion guidance, the nonlinear PID with sliding surface (003 eq. 15, 001 eq. 14), per joint:
//   Δq = q − q_d, Δq̇ = q̇ − q̇_d,  S_q = Δq̇ + α Δq − S_d,  S_d = S_q(t0) e^{−k (t − t0)}
//   τ_pid = −k_p Δq − k_v Δq̇ + k_d S_d − k_i ∫ sat(S_q / s_b) dt
// sgn is replaced by the saturation sat(S_q / s_b) with the boundary layer s_b =
// kSlidingBoundary_rad_per_s (the velocity estimate's quantisation is 0.064 rad/s: sgn would
// switch on noise and chatter); the integral is clamped to kIntegralMax_s (anti-windup).
// q̇_d by differencing q_d of consecutive periods.
//
// Constrained-motion guidance (modes 3, 4): the object is the seed plane of 003 §6.1 (y0 = 20 mm,
// static, k = kGuidancePlaneStiffness_N_per_m, b = kGuidancePlaneDamping_N_s_per_m, rendered by
// the constrained Lagrangian as the contact tool does), switched by 003 §5.3's phases with
// ε = kGuidanceEpsilon_m: phase a (φ > ε) eq. 15 as above; phases b, c (φ <= ε) the simultaneous
// force–position control of eq. 16–17 (force_position.hpp): the constrained Lagrangian's J_φᵀ λ,
// eq. 15's τ_pid projected onto the surface, and the normal-force loop regulating λ to the
// teacher's λ_d with gains kGuidanceForceP, kGuidanceForceI_per_s. ΔF restarts at zero on every
// entry into contact and while H = 0.
//
// Training path (001 §IV, §VI; handicap.hpp): the circle as a potential field, F = −K (|e| −
// e_a)₊ e / |e| with e the tip's offset from the nearest circle point, τ = J_linᵀ F. The handicap
// H ∈ [0, 1] (1 = a novice) is the parameter's ‰, or with handicap_permille = −1 the score from
// the trainee's recent error (handicap.hpp). The help follows H: the PID's, the force loop's and
// the field's gains are scaled by H (K = H K_f), and the allowance is e_a = H e_max (a novice may
// stray further; "as training is improved, the allowable training error can be reduced").
//
// Parameters (wire integers; names carry the unit):
//   1..3  compensation (contact_tool.hpp's kPhantomCompensationParams)
//   4 kp_mNm_per_rad (default 4000)   5 kv_mNm_s_per_rad (default 40)   6 ki_mNm_per_s (default
//   300) 7 alpha_per_s α (default 20)       8 decay_per_s k of S_d (default 10) 9 kd_mNm_s_per_rad
//   (default 40)    10 radius_um r (default 25000) 11 period_ms 2π/ω (default 4000)   12
//   duration_ms (default 5000) 13 handicap_permille H (default 1000; −1: the score)   14
//   allowance_max_um e_max (default 10000) 15 field_N_per_m K_f (default 400)      16 mode: 0 PID,
//   1 field, 2 both, 3 circle on the plane, 4 stroke on the plane (default 0)
// State words: 0..2 Δq µrad, 3 |p − p_d| µm (teacher point), 4 |e| µm (path distance; mode 4: the
// teacher point's distance in the plane), 5 e_a µm, 6 |F_field| mN, 7 teacher progress ‰ of the
// duration, 8 H ‰ in use, 9..11 p_d µm (base), 12 phase (0 a, 1 b, 2 c; modes 3, 4), 13 λ mN,
// 14 λ_d mN, 15 f_n mN, 16 φ µm, 17 ē µm (the score's recent error), 18 phase changes, 19 the
// score's H ‰ (whether or not in use).
#pragma once

#include <array>
#include <cstdint>

#include "haptos/runtime/tool.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"

namespace haptos::tools::phantom {

inline constexpr double kSlidingBoundary_rad_per_s = 0.1;
inline constexpr double kIntegralMax_s = 1.0;

inline constexpr std::uint16_t kParamKp = 4;
inline constexpr std::uint16_t kParamKv = 5;
inline constexpr std::uint16_t kParamKi = 6;
inline constexpr std::uint16_t kParamAlpha = 7;
inline constexpr std::uint16_t kParamDecay = 8;
inline constexpr std::uint16_t kParamKd = 9;
inline constexpr std::uint16_t kParamRadius_um = 10;
inline constexpr std::uint16_t kParamPeriod_ms = 11;
inline constexpr std::uint16_t kParamDuration_ms = 12;
inline constexpr std::uint16_t kParamHandicap_permille = 13;
inline constexpr std::uint16_t kParamAllowanceMax_um = 14;
inline constexpr std::uint16_t kParamField_N_per_m = 15;
inline constexpr std::uint16_t kParamMode = 16;

inline constexpr std::int32_t kGuidanceModePid = 0;
inline constexpr std::int32_t kGuidanceModeField = 1;
inline constexpr std::int32_t kGuidanceModeBoth = 2;
inline constexpr std::int32_t kGuidanceModePlaneCircle = 3;
inline constexpr std::int32_t kGuidanceModeStroke = 4;
inline constexpr std::int32_t kHandicapFromScore = -1;

// The plane of modes 3, 4: 003 §6.1's seed plane, static, at the device's renderable stiffness
// (contact_tool.hpp: 1000 N/m), b = 2 N·s/m (> k T / 2 = 0.5 at 1 kHz, the sampled-wall bound);
// ε = 2 mm, the contact scenarios' (the teacher's press of <= 1.5 N sinks the tip 1.5 mm).
inline constexpr double kGuidancePlaneStiffness_N_per_m = 1000.0;
inline constexpr double kGuidancePlaneDamping_N_s_per_m = 2.0;
inline constexpr double kGuidanceEpsilon_m = 0.002;
// eq. 17's force gains: K_λ = 1 doubles the object's stiffness and damping in the normal
// response (the 0.1 kg tip on 2000 N/m, 4 N·s/m and the hand's 2 N·s/m: 22 Hz, ζ 0.2); K_F = 40/s
// sets the force loop's time constant (1 + K_λ + K_hand/k) / K_F ≈ 0.054 s: crossover at 20 rad/s,
// 7× below the contact's 141 rad/s, 75× above the circle's ω (measured with K_λ = 0.5,
// K_F = 10/s: 0.2 N RMS off the teacher's profile, the loop too slow for a 0.7 Hz hand).
inline constexpr double kGuidanceForceP = 1.0;
inline constexpr double kGuidanceForceI_per_s = 40.0;

inline constexpr std::size_t kGuidanceDq_urad = 0;  // 0, 1, 2
inline constexpr std::size_t kGuidanceTrackError_um = 3;
inline constexpr std::size_t kGuidancePathError_um = 4;
inline constexpr std::size_t kGuidanceAllowance_um = 5;
inline constexpr std::size_t kGuidanceFieldForce_mN = 6;
inline constexpr std::size_t kGuidanceProgress_permille = 7;
inline constexpr std::size_t kGuidanceHandicap_permille = 8;
inline constexpr std::size_t kGuidanceTeacher_um = 9;  // 9, 10, 11
inline constexpr std::size_t kGuidancePhase = 12;
inline constexpr std::size_t kGuidanceLambda_mN = 13;
inline constexpr std::size_t kGuidanceLambdaTarget_mN = 14;
inline constexpr std::size_t kGuidanceNormalForce_mN = 15;
inline constexpr std::size_t kGuidancePhi_um = 16;
inline constexpr std::size_t kGuidanceRecentError_um = 17;
inline constexpr std::size_t kGuidancePhaseChanges = 18;
inline constexpr std::size_t kGuidanceScore_permille = 19;

inline constexpr std::int32_t kGainParamMax = 100'000;
inline constexpr std::int32_t kRadiusMax_um = 60'000;
inline constexpr std::int32_t kTimeMax_ms = 600'000;

inline constexpr std::size_t kGuidanceParams = 16;
inline constexpr ToolParam kGuidanceToolParams[kGuidanceParams] = {
    kPhantomCompensationParams[0],
    kPhantomCompensationParams[1],
    kPhantomCompensationParams[2],
    {kParamKp, "kp_mNm_per_rad", wire::WireUnit::none, 0, kGainParamMax, 4'000},
    {kParamKv, "kv_mNm_s_per_rad", wire::WireUnit::none, 0, kGainParamMax, 40},
    {kParamKi, "ki_mNm_per_s", wire::WireUnit::none, 0, kGainParamMax, 300},
    {kParamAlpha, "alpha_per_s", wire::WireUnit::none, 0, 1'000, 20},
    {kParamDecay, "decay_per_s", wire::WireUnit::none, 1, 1'000, 10},
    {kParamKd, "kd_mNm_s_per_rad", wire::WireUnit::none, 0, kGainParamMax, 40},
    {kParamRadius_um, "radius_um", wire::WireUnit::none, 0, kRadiusMax_um, 25'000},
    {kParamPeriod_ms, "period_ms", wire::WireUnit::none, 100, kTimeMax_ms, 4'000},
    {kParamDuration_ms, "duration_ms", wire::WireUnit::none, 0, kTimeMax_ms, 5'000},
    {kParamHandicap_permille, "handicap_permille", wire::WireUnit::none, kHandicapFromScore,
     kPermille, kPermille},
    {kParamAllowanceMax_um, "allowance_max_um", wire::WireUnit::none, 0, kRadiusMax_um, 10'000},
    {kParamField_N_per_m, "field_N_per_m", wire::WireUnit::none, 0, kPhantomMaxStiffness_N_per_m,
     400},
    {kParamMode, "mode", wire::WireUnit::none, kGuidanceModePid, kGuidanceModeStroke,
     kGuidanceModePid},
};

void guidance_tool_step(const ToolInput& in, ToolState& state,
                        JointArray<QTorque>& tau_Nm) noexcept;

inline constexpr runtime::ToolEntry kPhantomGuidanceTool{
    kPhantomGuidanceToolId, "phantom-guidance", &guidance_tool_step,
    kGuidanceToolParams,    kGuidanceParams,    nullptr};

}  // namespace haptos::tools::phantom
