#include "haptos/tools/coupling/coupling_tool.hpp"

#include <memory>
#include <new>
#include <type_traits>

#include "haptos/fx/vec.hpp"
#include "haptos/robot/crba.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian_dot.hpp"
#include "haptos/robot/mass_inverse.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::tools {
namespace {

using coupling::kLinearRows;
using robot::QForce;
using robot::QPos;

constexpr std::uint32_t kInitialized = 1;

// The storage is 8-aligned (CouplingMemory), so the view through void* is sound; a direct
// reinterpret_cast from unsigned char* trips -Wcast-align on the Cortex-M build.
void* storage_of(CouplingMemory& mem) noexcept { return static_cast<void*>(mem.storage); }

CouplingState* state_in(CouplingMemory& mem) noexcept {
  return std::launder(static_cast<CouplingState*>(storage_of(mem)));
}

CouplingMemory& memory_of(ToolState& state) noexcept {
  return runtime::tool_memory<CouplingMemory>(state);
}

coupling::QGain milli_gain(std::int32_t milli) noexcept {
  return fx::div<coupling::QGain>(fx::Q<0>::from_raw(milli), fx::Q<0>::from_raw(kMilli));
}

// q2 = q1 (+ the elbow offset), q̇2 = q̇1, and Δp, ΔR from the two arms' poses (eq. 3.2).
void anchor(const ToolInput& in, const coupling::VirtualArmConfig& cfg, std::int32_t elbow_mrad,
            CouplingState& cs) noexcept {
  const robot::RobotModel& model = *in.robot;
  const robot::RobotData& real = *in.robot_data;
  cs.arm.q = real.q;
  cs.arm.qd = real.qd;
  if (kElbowJoint < model.n_joints) {
    cs.arm.q[kElbowJoint] +=
        safety::from_wire<robot::QJointPos>(elbow_mrad, safety::kMilliPerUnit);
  }
  coupling::VirtualContact unused;
  coupling::virtual_arm_prepare(model, cfg, cs.arm, false, unused);
  cs.offsets = coupling::offsets_from(real.T_base_tool, cs.arm.T_base_tool);
}

void add_field_torque(const robot::RobotModel& model, const JointArray<QTorque>& field_Nm,
                      JointArray<QTorque>& tau_ext_Nm) noexcept {
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= model.n_joints) {
      break;
    }
    tau_ext_Nm[j] += field_Nm[j];
  }
}

void write_words(const coupling::CouplingSolution& sol,
                 const fx::Vec<robot::kCartesianDim, coupling::QError>& e, const CouplingState& cs,
                 const coupling::VirtualContact& contact, ToolState& state) noexcept {
  auto& w = state.words;
  for (std::size_t r = 0; r < kLinearRows; ++r) {
    w[kCouplingStateEp_um + r] = safety::to_micro(e[r]);
    w[kCouplingStateEo_urad + r] = safety::to_micro(e[kLinearRows + r]);
    w[kCouplingStateForce_mN + r] = safety::to_milli(sol.u[r]);
    w[kCouplingStateMoment_mNm + r] = safety::to_milli(sol.u[kLinearRows + r]);
    w[kCouplingStateP2_um + r] = safety::to_micro(cs.arm.T_base_tool.p_m[r]);
  }
  w[kCouplingStateCond] = sol.cond_estimate;
  std::int32_t flags = 0;
  flags |= sol.cond_estimate > coupling::kCondNearSingular ? kCouplingFlagNearSingular : 0;
  flags |= sol.clipped ? kCouplingFlagClipped : 0;
  flags |= contact.penetration_m.raw > 0 ? kCouplingFlagWall : 0;
  flags |= contact.at_stop ? kCouplingFlagStop : 0;
  w[kCouplingStateFlags] = flags;
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    w[kCouplingStateQ2_urad + j] = safety::to_micro(cs.arm.q[j]);
  }
  w[kCouplingStatePenetration_um] = safety::to_micro(contact.penetration_m);
}

}  // namespace

coupling::VirtualArmConfig coupling_virtual_config(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params, std::uint32_t rate_Hz) noexcept {
  coupling::VirtualArmConfig cfg;
  cfg.mass_scale = fx::div<coupling::QScale>(fx::Q<0>::from_raw(params[kCouplingMassScaleAt]),
                                             fx::Q<0>::from_raw(kPermille));
  cfg.wall_stiffness_N_per_m = params[kCouplingWallAt];
  cfg.rate_Hz = rate_Hz;
  return cfg;
}

coupling::CouplingGains coupling_gains(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params) noexcept {
  coupling::CouplingGains g;
  for (std::size_t r = 0; r < robot::kCartesianDim; ++r) {
    g.kp_per_s2[r] = milli_gain(params[kCouplingKpAt + r]);
    g.kd_per_s[r] = milli_gain(params[kCouplingKdAt + r]);
  }
  return g;
}

robot::Wrench hand_wrench_at_tool(const ToolInput& in) noexcept {
  robot::Wrench h{};
  if (in.ft_status != wire::FtStatus::kOk || in.robot == nullptr || in.robot_data == nullptr ||
      !in.robot->has_ft_sensor) {
    return h;
  }
  const robot::RobotData& rd = *in.robot_data;
  const robot::Vec3<QForce> f_s = fx::convert<QForce>(in.state->force_N);
  const robot::Vec3<QForce> m_s = fx::convert<QForce>(in.state->torque_Nm);
  const robot::Vec3<QForce> f = fx::rotate(rd.T_base_sensor.R, f_s);
  const robot::Vec3<QPos> lever = rd.T_base_sensor.p_m - rd.T_base_tool.p_m;
  const robot::Vec3<QForce> m = fx::rotate(rd.T_base_sensor.R, m_s) + fx::cross<QForce>(lever, f);
  for (std::size_t r = 0; r < kLinearRows; ++r) {
    h[r] = f[r];
    h[kLinearRows + r] = m[r];
  }
  return h;
}

CouplingState& coupling_state(ToolState& state) noexcept {
  CouplingMemory& mem = memory_of(state);
  if (mem.initialized != kInitialized) {
    std::construct_at(static_cast<CouplingState*>(storage_of(mem)));
    mem.initialized = kInitialized;
  }
  return *state_in(mem);
}

void coupling_tool_cycle(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm,
                         SubstepDynamics substeps) noexcept {
  if (in.robot == nullptr || in.robot_data == nullptr) {
    return;
  }
  CouplingMemory& mem = memory_of(state);
  const bool fresh = mem.initialized != kInitialized;
  CouplingState& cs = coupling_state(state);
  const robot::RobotModel& model = *in.robot;
  robot::RobotData& real = *in.robot_data;
  const coupling::VirtualArmConfig cfg = coupling_virtual_config(state.params, in.rate_Hz);
  if (fresh || !in.torque_on) {
    anchor(in, cfg, state.params[kCouplingElbowAt], cs);
  }

  // 1. The real arm: B1, C1 q̇1, J̇1 q̇1; h1 from the F/T sensor. The UR5e's controller compensates
  // its drive friction (ur5e.drive.toml), so μ1 = 0 beyond what the gravity tool leaves.
  robot::crba(model, real);
  static_cast<void>(robot::mass_factor(model, real));
  robot::velocity_torque(model, real);
  robot::jacobian_dot_qd(model, real);
  const robot::Wrench h1 = hand_wrench_at_tool(in);
  JointArray<QTorque> tau_ext1{};
  coupling::constraint_torque(model, real.J_base_tool, h1, false, tau_ext1);
  // The supervisor's soft-limit and singularity fields act on the real arm too (it adds them after
  // this tool): a known external torque of eq. 3.34's τ_ext1, so the constraint force carries them
  // to the virtual arm and both arms stop at the field together. Left out, the real arm stops
  // while the virtual one goes on through q5 = 0 or q3 = 0 (sim/scenarios/ur5e/free-space-*.toml).
  add_field_torque(model, in.tau_field_Nm, tau_ext1);

  // 2. The virtual arm at its state, with its wall and stops.
  coupling::VirtualContact contact;
  coupling::virtual_arm_prepare(model, cfg, cs.arm, true, contact);
  JointArray<QTorque> tau_ext2{};
  coupling::contact_torque(model, cs.arm, contact, tau_ext2);

  // 3. The constraint law.
  const JointArray<robot::QDamping> mu1{};
  coupling::ArmTerms t1;
  coupling::ArmTerms t2;
  coupling::arm_terms(model, real, tau_ext1, coupling::QScale::one(), mu1, t1);
  coupling::arm_terms(model, cs.arm, tau_ext2, cfg.mass_scale, cfg.mu, t2);
  const auto e = coupling::constraint_error(real.T_base_tool, cs.arm.T_base_tool, cs.offsets);
  const auto ydot = coupling::constraint_rate(real, cs.arm);
  const coupling::CouplingSolution sol =
      coupling::solve_coupling(t1, t2, e, ydot, coupling_gains(state.params));
  write_words(sol, e, cs, contact, state);

  // 4. The master's command, then the virtual arm's ZOH steps under the held u.
  coupling::constraint_torque(model, real.J_base_tool, sol.u, true, tau_Nm);
  Compensation comp;
  comp.gravity_permille = state.params[0];
  add_gravity_compensation(in, comp, tau_Nm);
  if (!in.torque_on) {
    return;
  }
  const std::uint32_t n_sub = coupling::virtual_substeps(in.rate_Hz);
  const auto steps = fx::Q<0>::from_raw(static_cast<std::int32_t>(n_sub * in.rate_Hz));
  const fx::Q<30> h_s = fx::div<fx::Q<30>>(fx::Q<0>::from_raw(1), steps);
  for (std::uint32_t k = 0; k < coupling::kMaxVirtualSubsteps; ++k) {
    if (k >= n_sub) {
      break;
    }
    if (k > 0 && substeps == SubstepDynamics::kRenewed) {
      coupling::virtual_arm_prepare(model, cfg, cs.arm, false, contact);
    } else if (k > 0) {
      // B2 and C q̇ held from the period's start (virtual_arm.hpp), the kinematics renewed.
      coupling::virtual_arm_kinematics(model, cfg, cs.arm, contact);
    }
    JointArray<QTorque> tau2{};
    coupling::constraint_torque(model, cs.arm.J_base_tool, sol.u, false, tau2);
    static_cast<void>(coupling::virtual_arm_advance(model, cfg, cs.arm, contact, tau2, h_s));
  }
}

void coupling_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept {
  coupling_tool_cycle(in, state, tau_Nm, SubstepDynamics::kHeld);
}

}  // namespace haptos::tools
