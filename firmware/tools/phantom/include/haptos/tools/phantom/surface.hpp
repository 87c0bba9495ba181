// Surface properties rendered on top of the contact force (seed 003 §4, seed 001 §V):
//
//   texture    T_tex = Amp (sin 2πft + 1)                                           (003 eq. 14)
//              a periodic torque of magnitude T_tex along the constraint's joint-space normal,
//              τ_tex = T_tex J_φᵀ / |J_φ| (pushing out of the object; never pulling: T_tex >= 0).
//              Amp is "half of the maximum value of texture torque"; we read it in mN·m, the unit
//              of the device's joint torques (HD_CURRENT_JOINT_TORQUE, devices.md §1.5).
//   roughness  f_T = μ sqrt(f_x² + f_z²) Ẋ,  τ_t = J_linᵀ f_T                         (003 eq. 13)
//              opposing the tip's tangential velocity Ẋ_t = (1 − n nᵀ) J q̇ (the friction lies in
//              the tangent plane S_t, Fig. 2). μ sqrt(f_x² + f_z²) is read as a viscous
//              coefficient, N per m/s (the seeds give no unit). The load sqrt(f_x² + f_z²) is
//              either eq. 19's scripted load  f_x = R sin(2π f_R t) J_φ,1 / |J_φ|, f_z = … J_φ,3 /
//              |J_φ| (seed joint coordinates, q3 absolute: J_φ,3 = ∂φ/∂j3, |J_φ| over the seed's
//              three partials; the printed ‖J_φ J_φᵀ‖ normaliser is taken as |J_φ|, a direction
//              cosine, so R is in N), or the contact's own normal force λ (friction ∝ normal load).
//   shape      the normal force itself (003 §4.3: eq. 9 "directly provides this perception").
//
// The four experiments of 003 Table 1 are kSurfacePresets[1..4] (0: none).
//
// Formats: phases in turns Q30 (wrapped to [0, 1)); T_tex QTorque; μ Q30; loads QForce (N);
// the viscous coefficient Q16 N·s/m; Ẋ_t Q28 m/s.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/tools/phantom/constraint.hpp"

namespace haptos::tools::phantom {

using robot::QForce;
using robot::QTorque;
using QTurns = fx::Q<30>;
using QMu = fx::Q<30>;

// One row of 003 Table 1, in wire units: Amp mN·m, f mHz, μ ppm, R mN, f_R mHz.
struct SurfacePreset {
  std::int32_t amp_mNm = 0;
  std::int32_t f_mHz = 0;
  std::int32_t mu_ppm = 0;
  std::int32_t R_mN = 0;
  std::int32_t fR_mHz = 0;
};

inline constexpr std::size_t kSurfacePresetCount = 5;
// Index 0: a bare surface; 1..4: 003 Table 1's experiments 1–4 (4 is 2's surface on a deforming
// object: the contact's object parameters make the difference).
inline constexpr std::array<SurfacePreset, kSurfacePresetCount> kSurfacePresets = {{
    {0, 0, 0, 0, 0},
    {0, 0, 0, 0, 0},
    {150, 500, 15'000, 50'000, 500},
    {150, 1'500, 15'000, 50'000, 1'500},
    {150, 500, 15'000, 50'000, 500},
}};

enum class RoughnessLoad : std::int32_t { kScripted = 0, kNormalForce = 1 };

struct SurfaceParams {
  QTorque amp_Nm{};
  QTurns f_turns_per_step{};  // f T
  QMu mu{};
  QForce R_N{};
  QTurns fR_turns_per_step{};  // f_R T
  RoughnessLoad load = RoughnessLoad::kScripted;
};

// The wire preset at the servo rate, μ replaced by mu_ppm unless it is negative.
[[nodiscard]] SurfaceParams surface_params(const SurfacePreset& p, std::int32_t mu_ppm,
                                           RoughnessLoad load, std::uint32_t rate_Hz) noexcept;

struct SurfacePhase {
  QTurns texture{};
  QTurns roughness{};
};
// Advances both phases by one period, wrapped to [0, 1).
void advance(const SurfaceParams& s, SurfacePhase& phase) noexcept;

struct SurfaceTorque {
  QTorque texture_Nm{};          // T_tex
  QForce load_N{};               // sqrt(f_x² + f_z²)
  QForce tangential_N{};         // |f_T|
  JointArray<QTorque> tau_Nm{};  // τ_tex + τ_t
};

// The surface's torques at this state (after forward_kinematics and jacobians on `data`),
// λ the contact's normal force.
[[nodiscard]] SurfaceTorque surface_torque(const SurfaceParams& s, const SurfacePhase& phase,
                                           const ConstraintEval& e, const robot::RobotData& data,
                                           QForce lambda_N) noexcept;

}  // namespace haptos::tools::phantom
