#include "haptos/tools/phantom/contact_tool.hpp"

#include "haptos/fx/sqrt.hpp"
#include "haptos/robot/crba.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian_dot.hpp"
#include "haptos/robot/mass_inverse.hpp"
#include "haptos/safety/wire_units.hpp"
#include "haptos/tools/phantom/compensation.hpp"
#include "haptos/tools/phantom/constrained_lagrangian.hpp"
#include "haptos/tools/phantom/constraint.hpp"
#include "haptos/tools/phantom/surface.hpp"
#include "haptos/tools/phantom/tip_velocity.hpp"

namespace haptos::tools::phantom {
namespace {

constexpr std::size_t kAxes = 3;
constexpr std::size_t kShapeIndex = 3;
constexpr std::size_t kLevelIndex = 4;
constexpr std::size_t kVecIndex = 5;  // x, y, z at 5, 6, 7
constexpr std::size_t kObjectIndex = 8;
constexpr std::size_t kMassIndex = 9;
constexpr std::size_t kDampingIndex = 10;
constexpr std::size_t kStiffnessIndex = 11;
constexpr std::size_t kEpsilonIndex = 12;
constexpr std::size_t kPresetIndex = 13;
constexpr std::size_t kMuIndex = 14;
constexpr std::size_t kLoadIndex = 15;
constexpr std::int64_t kMilli = 1'000;
constexpr std::int64_t kMicro = 1'000'000;
// The sampled object's bound: √(k/m) T <= 2π / kSamplesPerPeriod, as integers
// k · 1e6 · N² · 1000 <= round((2π)² · 1000) · m_mg · rate².
constexpr std::int64_t kSamplesPerPeriod = 20;
constexpr std::int64_t kTwoPiSquared_milli = 39'478;

struct ContactMemory {
  VelocityFilter velocity;
  SurfacePhase surface;
  std::int32_t phase;
  std::uint32_t changes;
  bool started;
};

using Params = std::array<std::int32_t, runtime::kMaxToolParams>;

QPos micro_to_m(std::int32_t um) {
  return safety::from_wire<QPos>(um, safety::kMicroPerUnit);
}

ConstraintParams constraint_params(const Params& p) {
  ConstraintParams c;
  c.shape = static_cast<Shape>(p[kShapeIndex]);
  c.level_m = micro_to_m(p[kLevelIndex]);
  if (c.shape == Shape::kPlane) {
    fx::Vec<3, QPos> n;
    for (std::size_t a = 0; a < kAxes; ++a) {
      n[a] = safety::from_wire<QPos>(p[kVecIndex + a], static_cast<std::int32_t>(kMilli));
    }
    const QPos length = fx::sqrt(fx::norm_sq<QPos>(n));
    for (std::size_t a = 0; a < kAxes; ++a) {
      c.normal[a] = fx::div<QUnit>(n[a], length);
    }
  } else {
    for (std::size_t a = 0; a < kAxes; ++a) {
      c.centre_m[a] = micro_to_m(p[kVecIndex + a]);
    }
  }
  return c;
}

ObjectParams object_params(const Params& p, std::uint32_t rate_Hz) {
  ObjectParams o;
  // T / 2 = 1 / (2 rate), s (constrained_lagrangian.hpp: the hold's lead).
  o.lead_s = fx::div<QLead>(
      fx::Q<0>::from_raw(1),
      fx::Q<0>::from_raw(static_cast<std::int32_t>(2U * (rate_Hz == 0U ? 1U : rate_Hz))));
  o.kind = static_cast<ObjectKind>(p[kObjectIndex]);
  o.m_kg = safety::from_wire<QObjectMass>(p[kMassIndex], safety::kMicroPerUnit);
  o.b_N_s_per_m = safety::from_wire<QObjectGain>(p[kDampingIndex], safety::kMilliPerUnit);
  o.k_N_per_m = QObjectGain::from_int(p[kStiffnessIndex]);
  return o;
}

}  // namespace

Phase phase_of(QPos phi_m, QPos epsilon_m) noexcept {
  if (phi_m > epsilon_m) {
    return Phase::kFree;
  }
  return phi_m < -epsilon_m ? Phase::kDeformation : Phase::kCollision;
}

bool contact_params_ok(const Params& params, std::uint32_t rate_Hz) noexcept {
  const std::int64_t k = params[kStiffnessIndex];
  const std::int64_t b_mN = params[kDampingIndex];
  const std::int64_t rate = rate_Hz;
  bool object_ok = false;
  if (params[kObjectIndex] == static_cast<std::int32_t>(ObjectKind::kDynamic)) {
    const std::int64_t m_mg = params[kMassIndex];
    object_ok = m_mg > 0 && k * kMicro * kSamplesPerPeriod * kSamplesPerPeriod * kMilli <=
                                kTwoPiSquared_milli * m_mg * rate * rate;
  } else {
    // B > K T / 2 ⇔ 2 B rate > K, B in mN·s/m.
    object_ok = k <= kPhantomMaxStiffness_N_per_m && (k == 0 || 2 * b_mN * rate > k * kMilli);
  }
  bool normal = params[kShapeIndex] != static_cast<std::int32_t>(Shape::kPlane);
  for (std::size_t a = 0; a < kAxes; ++a) {
    normal = normal || params[kVecIndex + a] != 0;
  }
  return object_ok && normal;
}

void free_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept {
  add_gravity_compensation(in, compensation_params(state.params), tau_Nm);
}

void contact_tool_step(const ToolInput& in, ToolState& state,
                       JointArray<QTorque>& tau_Nm) noexcept {
  state.words = {};
  if (in.robot == nullptr || in.robot_data == nullptr || in.robot->n_joints != kPhantomJoints) {
    return;
  }
  ContactMemory& mem = runtime::tool_memory<ContactMemory>(state);
  const Params& p = state.params;
  update_velocity(in, mem.velocity);
  const SurfaceParams surface =
      surface_params(kSurfacePresets[static_cast<std::size_t>(p[kPresetIndex])], p[kMuIndex],
                     static_cast<RoughnessLoad>(p[kLoadIndex]), in.rate_Hz);
  advance(surface, mem.surface);

  robot::RobotData& rd = *in.robot_data;
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    rd.qd[j] = mem.velocity.qd_rad_per_s[j];
  }
  const ConstraintParams constraint = constraint_params(p);
  if (constraint.shape != Shape::kSeedPlane) {  // the seed plane's J̇_φ q̇ is closed-form
    robot::jacobian_dot_qd(*in.robot, rd);
  }
  const ConstraintEval e = evaluate_constraint(constraint, rd);
  const Phase phase = phase_of(e.phi_m, micro_to_m(p[kEpsilonIndex]));
  if (mem.started && static_cast<std::int32_t>(phase) != mem.phase) {
    ++mem.changes;
  }
  mem.phase = static_cast<std::int32_t>(phase);
  mem.started = true;

  state.words[kContactPhase] = mem.phase;
  state.words[kContactPhi_um] = safety::to_micro(e.phi_m);
  state.words[kContactPhiDot_um_per_s] = safety::to_micro(e.phi_dot_m_per_s);
  state.words[kContactPhaseChanges] = static_cast<std::int32_t>(mem.changes);
  bool factored = false;
  if (phase != Phase::kFree) {
    robot::crba(*in.robot, rd);
    factored = robot::mass_factor(*in.robot, rd) == fx::SolveStatus::kOk;
    robot::velocity_torque(*in.robot, rd);
    const ObjectParams obj = object_params(p, in.rate_Hz);
    const ContactForce cf = constrained_lagrangian(*in.robot, rd, e, obj);
    if (factored && cf.ok) {
      const SurfaceTorque st = surface_torque(surface, mem.surface, e, rd, cf.lambda_N);
      for (std::size_t j = 0; j < kPhantomJoints; ++j) {
        tau_Nm[j] = cf.tau_Nm[j] + st.tau_Nm[j];
      }
      state.words[kContactLambda_mN] = safety::to_milli(cf.lambda_N);
      state.words[kContactFr_micro] = safety::to_micro(cf.f_r);
      state.words[kContactNormalMass_mg] = safety::to_micro(cf.m_normal_kg);
      state.words[kContactTexture_uNm] = safety::to_micro(st.texture_Nm);
      state.words[kContactLoad_mN] = safety::to_milli(st.load_N);
      state.words[kContactTangential_uN] = safety::to_micro(st.tangential_N);
      if (obj.kind == ObjectKind::kDynamic) {
        const QGainPerS b_over_m = fx::div<QGainPerS>(obj.b_N_s_per_m, obj.m_kg);
        const QGainPerS2 k_over_m = fx::div<QGainPerS2>(obj.k_N_per_m, obj.m_kg);
        state.words[kContactTargetAcc_um_per_s2] = safety::to_micro(
            -(fx::mul<QPhiAcc>(b_over_m, e.phi_dot_m_per_s) + fx::mul<QPhiAcc>(k_over_m, e.phi_m)));
      }
    }
  }
  add_constrained_compensation(in, compensation_params(p), mem.velocity.qd_rad_per_s, factored,
                               tau_Nm);
}

}  // namespace haptos::tools::phantom
