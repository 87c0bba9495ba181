// The coupling tool (id 7): the real UR5e (the master the hand moves, ToolInput's robot) coupled to
// a simulated UR5e (the slave, inside the tool) by the virtual constraints of seed 002 ch. 3
// (coupling_law.hpp), the virtual arm scaled, integrated and walled as in §4.4, §5.3
// (virtual_arm.hpp). Each servo cycle:
//   1. the real arm's B1 (crba, factor), C1 q̇1 and J̇1 q̇1 at the estimated state (FK, J1 and g1
//      come from servo_step); h1 = the filtered F/T wrench moved to the tool point (seed 002 §5.4:
//      the hand's wrench, offset, drift and the handle's weight removed by the sensor driver);
//      τ_ext1 = J1ᵀ h1 + the supervisor's fields (ToolInput::tau_field_Nm: the supervisor adds
//      them to the command after the tool, so the law counts them as known and never adds them);
//   2. the virtual arm's kinematics and dynamics at its state, its wall and joint-stop forces;
//   3. e, ẏ, A1, A2, Γ and u (eq. 3.21, 3.34);
//   4. τ1 = -J1ᵀ u + the gravity tool's compensation of the real arm (gravity_tool.hpp), the
//      command; the virtual arm advanced by ceil(T / 1 ms) ZOH steps under J2ᵀ u (u held; B2 and
//      C2 q̇2 held from step 1, the kinematics and contacts renewed per step: virtual_arm.hpp).
// While the supervisor holds the torque off (and on selection) the virtual arm is re-anchored to
// the real one: q2 = q1 (+ the elbow offset below), q̇2 = q̇1, and Δp, ΔR are taken from the two
// arms' poses (eq. 3.2), so coupling always starts with e = 0.
//
// Parameters (wire integers; the names carry the unit):
//   1 gravity_permille           the gravity tool's s_g (0 .. 1200, default 1000); its friction
//                                terms keep their defaults (the UR5e's drive file has no friction:
//                                the controller compensates its own)
//   2 mass_scale_permille        s (50 .. 1000, default 250: §5.3)
//   3..8 kp_{x,y,z,rx,ry,rz}_milli_per_s2   K_p per base axis (0 .. 1000000, default 110870)
//   9..14 kd_{x,y,z,rx,ry,rz}_milli_per_s   K_d per base axis (0 .. 100000, default 16850)
//   15 wall_stiffness_N_per_m    k of the virtual wall at x = 0.45 m (0 .. 20000, default 6000; 0:
//                                no wall)
//   16 elbow_offset_mrad         the virtual arm's elbow (joint 3) starts this far from the real
//                                one's (-3142 .. 3142, default 0): §6.4's virtual arm set closer
//                                to full extension than the real one
// State words (TelemetryFrame::tool_state):
//   0..2 e_p µm (base axes)         3..5 e_o µrad (2 ε ≈ θ k, base axes)
//   6..8 u force mN                 9..11 u moment mN·m
//   12 Γ condition estimate (max D / min D of Γ̂'s LDLᵀ, coupling_law.hpp; 2^31 - 1: not factorable)
//   13 flags: bit 0 Γ near singular (estimate above coupling::kCondNearSingular), bit 1 u clipped, bit 2 virtual wall contact,
//      bit 3 a virtual joint beyond its limit
//   14..19 virtual arm q µrad      20..22 virtual tool point µm (base)   23 wall penetration µm
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/runtime/tool.hpp"
#include "haptos/tools/coupling/coupling_law.hpp"
#include "haptos/tools/coupling/virtual_arm.hpp"
#include "haptos/tools/gravity_tool.hpp"

namespace haptos::tools {

inline constexpr std::uint16_t kCouplingToolId = 7;

inline constexpr std::uint16_t kParamCouplingMassScalePermille = 2;
inline constexpr std::uint16_t kParamCouplingKpFirst = 3;  // 3..8
inline constexpr std::uint16_t kParamCouplingKdFirst = 9;  // 9..14
inline constexpr std::uint16_t kParamCouplingWallStiffness = 15;
inline constexpr std::uint16_t kParamCouplingElbowOffset = 16;

inline constexpr std::size_t kCouplingMassScaleAt = 1;
inline constexpr std::size_t kCouplingKpAt = 2;
inline constexpr std::size_t kCouplingKdAt = 8;
inline constexpr std::size_t kCouplingWallAt = 14;
inline constexpr std::size_t kCouplingElbowAt = 15;

inline constexpr std::int32_t kMassScaleMinPermille = 50;
inline constexpr std::int32_t kMassScaleDefaultPermille = 250;
inline constexpr std::int32_t kMilli = 1000;
inline constexpr std::int32_t kKpMax_milli = 1'000'000;
inline constexpr std::int32_t kKpDefault_milli = 110'870;
inline constexpr std::int32_t kKdMax_milli = 100'000;
inline constexpr std::int32_t kKdDefault_milli = 16'850;
inline constexpr std::int32_t kCouplingWallMax_N_per_m = 20'000;
inline constexpr std::int32_t kCouplingWallDefault_N_per_m = coupling::kWallStiffnessDefault_N_per_m;
inline constexpr std::int32_t kElbowOffsetMax_mrad = 3'142;
inline constexpr std::size_t kElbowJoint = 2;  // UR5e joint 3

inline constexpr std::size_t kCouplingStateEp_um = 0;
inline constexpr std::size_t kCouplingStateEo_urad = 3;
inline constexpr std::size_t kCouplingStateForce_mN = 6;
inline constexpr std::size_t kCouplingStateMoment_mNm = 9;
inline constexpr std::size_t kCouplingStateCond = 12;
inline constexpr std::size_t kCouplingStateFlags = 13;
inline constexpr std::size_t kCouplingStateQ2_urad = 14;
inline constexpr std::size_t kCouplingStateP2_um = 20;
inline constexpr std::size_t kCouplingStatePenetration_um = 23;
inline constexpr std::int32_t kCouplingFlagNearSingular = 1 << 0;
inline constexpr std::int32_t kCouplingFlagClipped = 1 << 1;
inline constexpr std::int32_t kCouplingFlagWall = 1 << 2;
inline constexpr std::int32_t kCouplingFlagStop = 1 << 3;

inline constexpr std::size_t kCouplingParams = 16;
static_assert(kCouplingParams <= runtime::kMaxToolParams, "the coupling's table must fit ToolState");
inline constexpr ToolParam kCouplingToolParams[kCouplingParams] = {
    kGravityToolParams[0],
    {kParamCouplingMassScalePermille, "mass_scale_permille", wire::WireUnit::none,
     kMassScaleMinPermille, kPermille, kMassScaleDefaultPermille},
    {3, "kp_x_milli_per_s2", wire::WireUnit::none, 0, kKpMax_milli, kKpDefault_milli},
    {4, "kp_y_milli_per_s2", wire::WireUnit::none, 0, kKpMax_milli, kKpDefault_milli},
    {5, "kp_z_milli_per_s2", wire::WireUnit::none, 0, kKpMax_milli, kKpDefault_milli},
    {6, "kp_rx_milli_per_s2", wire::WireUnit::none, 0, kKpMax_milli, kKpDefault_milli},
    {7, "kp_ry_milli_per_s2", wire::WireUnit::none, 0, kKpMax_milli, kKpDefault_milli},
    {8, "kp_rz_milli_per_s2", wire::WireUnit::none, 0, kKpMax_milli, kKpDefault_milli},
    {9, "kd_x_milli_per_s", wire::WireUnit::none, 0, kKdMax_milli, kKdDefault_milli},
    {10, "kd_y_milli_per_s", wire::WireUnit::none, 0, kKdMax_milli, kKdDefault_milli},
    {11, "kd_z_milli_per_s", wire::WireUnit::none, 0, kKdMax_milli, kKdDefault_milli},
    {12, "kd_rx_milli_per_s", wire::WireUnit::none, 0, kKdMax_milli, kKdDefault_milli},
    {13, "kd_ry_milli_per_s", wire::WireUnit::none, 0, kKdMax_milli, kKdDefault_milli},
    {14, "kd_rz_milli_per_s", wire::WireUnit::none, 0, kKdMax_milli, kKdDefault_milli},
    {kParamCouplingWallStiffness, "wall_stiffness_N_per_m", wire::WireUnit::none, 0,
     kCouplingWallMax_N_per_m, kCouplingWallDefault_N_per_m},
    {kParamCouplingElbowOffset, "elbow_offset_mrad", wire::WireUnit::none, -kElbowOffsetMax_mrad,
     kElbowOffsetMax_mrad, 0},
};

// The tool's persistent state (the virtual arm and the offsets) in ToolState::memory. The runtime
// zeroes the block on selection; the state is constructed in it then (`initialized` 0).
struct CouplingState {
  robot::RobotData arm;  // the virtual arm: q, q̇ persist, the rest is this cycle's
  coupling::CouplingOffsets offsets;
};
struct CouplingMemory {
  std::uint32_t initialized;
  alignas(8) unsigned char storage[sizeof(CouplingState)];
};
static_assert(sizeof(CouplingMemory) <= runtime::kToolMemoryBytes, "the virtual arm must fit");

// The virtual arm's configuration and the gains from a parameter set at the servo rate.
[[nodiscard]] coupling::VirtualArmConfig coupling_virtual_config(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params, std::uint32_t rate_Hz) noexcept;
[[nodiscard]] coupling::CouplingGains coupling_gains(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params) noexcept;

// The hand's wrench on the real arm at its tool point, base axes (zero unless the F/T status is
// kOk): f = R_base_sensor f_s, m = R_base_sensor m_s + (p_sensor - p_tool) x f.
[[nodiscard]] robot::Wrench hand_wrench_at_tool(const runtime::ToolInput& in) noexcept;

// The virtual arm in `state`'s memory (constructed on first use), for the tests and telemetry.
[[nodiscard]] CouplingState& coupling_state(ToolState& state) noexcept;

// How the virtual arm's later substeps of a servo period get B2 and C2 q̇2: held from the first
// (what the tool runs; virtual_arm.hpp states the approximation) or renewed at each (the exact
// ZOH of eq. 4.2 at h = 1 ms). kRenewed is in the firmware only for coupling_bench
// (tests/bench/firmware), which times both cycles in one binary; the tool never selects it, and
// the held cycle's accuracy is bounded against the exact ZOH by the double twin
// (CouplingSubsteps.HeldDynamicsAgainstTheExactZoh), not through this switch.
enum class SubstepDynamics : std::uint8_t { kHeld, kRenewed };

void coupling_tool_cycle(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm,
                         SubstepDynamics substeps) noexcept;

// The tool's step: coupling_tool_cycle with SubstepDynamics::kHeld.
void coupling_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept;

inline constexpr runtime::ToolEntry kCouplingTool{kCouplingToolId, "coupling", &coupling_tool_step,
                                                  kCouplingToolParams, kCouplingParams, nullptr};

}  // namespace haptos::tools
