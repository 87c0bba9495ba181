#include "haptos/tools/phantom/guidance_tool.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/sqrt.hpp"
#include "haptos/robot/crba.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/mass_inverse.hpp"
#include "haptos/safety/wire_units.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/compensation.hpp"
#include "haptos/tools/phantom/constrained_lagrangian.hpp"
#include "haptos/tools/phantom/constraint.hpp"
#include "haptos/tools/phantom/force_position.hpp"
#include "haptos/tools/phantom/handicap.hpp"
#include "haptos/tools/phantom/stroke_path.hpp"
#include "haptos/tools/phantom/tip_velocity.hpp"

namespace haptos::tools::phantom {
namespace {

constexpr std::size_t kAxes = 3;
constexpr std::size_t kKpIndex = 3;
constexpr std::size_t kKvIndex = 4;
constexpr std::size_t kKiIndex = 5;
constexpr std::size_t kAlphaIndex = 6;
constexpr std::size_t kDecayIndex = 7;
constexpr std::size_t kKdIndex = 8;
constexpr std::size_t kRadiusIndex = 9;
constexpr std::size_t kPeriodIndex = 10;
constexpr std::size_t kDurationIndex = 11;
constexpr std::size_t kHandicapIndex = 12;
constexpr std::size_t kAllowanceIndex = 13;
constexpr std::size_t kFieldIndex = 14;
constexpr std::size_t kModeIndex = 15;
constexpr std::int64_t kMilli = 1'000;
constexpr std::uint32_t kNsPerS = 1'000'000'000;

using QGain = fx::Q<16>;      // N·m/rad, N·m·s/rad, N·m/s, N/m, 1/s
using QSliding = fx::Q<24>;   // S_q, S_d: rad/s
using QIntegral = fx::Q<24>;  // ∫ sat dt: s
using QTurns = fx::Q<30>;
using QUnitF = fx::Q<30>;
using safety::QFraction;
constexpr QSliding kBoundary = QSliding::from_double(kSlidingBoundary_rad_per_s);
constexpr QIntegral kIntegralMax = QIntegral::from_double(kIntegralMax_s);
constexpr QPos kSeedY0 = QPos::from_double(kCircleY0_m);
constexpr QPos kEpsilon = QPos::from_double(kGuidanceEpsilon_m);
constexpr QForceGain kForceP = QForceGain::from_double(kGuidanceForceP);
constexpr QForceGain kForceI = QForceGain::from_double(kGuidanceForceI_per_s);

struct GuidanceMemory {
  VelocityFilter velocity;
  JointArray<QJointPos> q_d_prev_rad;
  JointArray<QSliding> S_d;
  JointArray<QIntegral> integral_s;
  QTurns phase;
  QFraction decay_alpha;
  QFraction score_alpha;
  HandicapScore score;
  QImpulse dF_N_s;
  std::int32_t contact_phase;
  std::uint32_t phase_changes;
  std::uint32_t steps;
  bool started;
};

QGain milli(std::int32_t v) {
  return safety::from_wire<QGain>(v, safety::kMilliPerUnit);
}

QUnitF saturated_ratio(QSliding s) {
  if (s >= kBoundary) {
    return QUnitF::one();
  }
  if (s <= -kBoundary) {
    return -QUnitF::one();
  }
  return fx::div<QUnitF>(s, kBoundary);
}

bool on_plane(std::int32_t mode) {
  return mode == kGuidanceModePlaneCircle || mode == kGuidanceModeStroke;
}

// Nearest point of the circle (centre c, radius r, in the plane z = c_z) to p, and p's offset
// from it.
fx::Vec<3, QPos> path_offset(const fx::Vec<3, QPos>& p, QPos radius) {
  const fx::Vec<3, QPos> c = circle_centre_m();
  const QPos dx = p[0] - c[0];
  const QPos dy = p[1] - c[1];
  const QPos rho = fx::sqrt(fx::mul<QPos>(dx, dx) + fx::mul<QPos>(dy, dy));
  fx::Vec<3, QPos> e;
  if (rho.raw == 0) {  // on the axis: every circle point is nearest; take the phase-0 one
    e[0] = dx;
    e[1] = dy - radius;
  } else {
    e[0] = dx - fx::mul<QPos>(radius, fx::div<QUnitF>(dx, rho));
    e[1] = dy - fx::mul<QPos>(radius, fx::div<QUnitF>(dy, rho));
  }
  e[2] = p[2] - c[2];
  return e;
}

// The teacher's pen at the current phase.
PenPoint teacher_pen(std::int32_t mode, QPos radius, QTurns phase) {
  if (mode == kGuidanceModeStroke) {
    return stroke_pen(phase);
  }
  return circle_pen(radius, phase);
}

// Eq. 15's sliding PID per joint (scaled by H), updating S_d and the integral.
JointArray<QTorque> sliding_pid(const ToolInput& in, GuidanceMemory& mem, const ToolState& state,
                                const JointArray<QJointPos>& q_d, QFraction H, std::uint32_t rate,
                                QFraction dt, std::array<std::int32_t, kPhantomJoints>& dq_urad) {
  const auto& p = state.params;
  const QGain alpha = QGain::from_int(p[kAlphaIndex]);
  const QGain kp = milli(p[kKpIndex]);
  const QGain kv = milli(p[kKvIndex]);
  const QGain ki = milli(p[kKiIndex]);
  const QGain kd = milli(p[kKdIndex]);
  JointArray<QTorque> tau{};
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    const QJointVel qd_d = mem.started
                               ? fx::mul_int(fx::convert<QJointVel>(q_d[j] - mem.q_d_prev_rad[j]),
                                             static_cast<std::int32_t>(rate))
                               : QJointVel::zero();
    const QJointPos dq = in.state->q_rad[j] - q_d[j];
    const QJointVel dqd = mem.velocity.qd_rad_per_s[j] - qd_d;
    const QSliding s_q0 = fx::convert<QSliding>(dqd) + fx::mul<QSliding>(alpha, dq);
    if (!mem.started) {
      mem.S_d[j] = s_q0;  // S_d(t0) = Δq̇(t0) + α Δq(t0)
    } else {
      mem.S_d[j] = mem.S_d[j] - fx::mul<QSliding>(mem.decay_alpha, mem.S_d[j]);
    }
    const QSliding s_q = s_q0 - mem.S_d[j];
    mem.integral_s[j] = fx::clamp(mem.integral_s[j] + fx::mul<QIntegral>(dt, saturated_ratio(s_q)),
                                  -kIntegralMax, kIntegralMax);
    const QTorque pid = -fx::mul<QTorque>(kp, dq) - fx::mul<QTorque>(kv, dqd) +
                        fx::mul<QTorque>(kd, mem.S_d[j]) - fx::mul<QTorque>(ki, mem.integral_s[j]);
    tau[j] = fx::mul<QTorque>(H, pid);
    dq_urad[j] = safety::to_micro(dq);
    mem.q_d_prev_rad[j] = q_d[j];
  }
  return tau;
}

// The training path's potential field (001 §IV): adds J_linᵀ F to tau, returns |F|.
QForce add_path_field(const robot::RobotData& rd, const fx::Vec<3, QPos>& e, QPos e_norm,
                      QPos allowance, QGain strength_N_per_m, JointArray<QTorque>& tau) {
  if (e_norm <= allowance || e_norm.raw == 0) {
    return QForce::zero();
  }
  const QForce f_field = fx::mul<QForce>(strength_N_per_m, e_norm - allowance);
  fx::Vec<3, QUnitF> u;  // e / |e|: three divisions, not one per joint and axis
  for (std::size_t a = 0; a < kAxes; ++a) {
    u[a] = fx::div<QUnitF>(e[a], e_norm);
  }
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    fx::Accum<QJac::kFracBits + QUnitF::kFracBits> acc;
    for (std::size_t a = 0; a < kAxes; ++a) {
      acc.add_product(rd.J_base_tool(a, j), u[a]);
    }
    tau[j] -= fx::mul<QTorque>(f_field, fx::round<QJac>(acc));
  }
  return f_field;
}

// Modes 3, 4 in contact (phases b, c): eq. 16–17 on the seed plane. Returns whether M factored.
bool constrained_guidance(const ToolInput& in, GuidanceMemory& mem, const ConstraintEval& e,
                          const JointArray<QTorque>& tau_pid, QForce lambda_d, QFraction H,
                          QFraction dt, ToolState& state, JointArray<QTorque>& tau) {
  robot::RobotData& rd = *in.robot_data;
  robot::crba(*in.robot, rd);
  const bool factored = robot::mass_factor(*in.robot, rd) == fx::SolveStatus::kOk;
  robot::velocity_torque(*in.robot, rd);
  ObjectParams obj;
  obj.kind = ObjectKind::kStatic;
  obj.k_N_per_m = QObjectGain::from_double(kGuidancePlaneStiffness_N_per_m);
  obj.b_N_s_per_m = QObjectGain::from_double(kGuidancePlaneDamping_N_s_per_m);
  const ContactForce cf = constrained_lagrangian(*in.robot, rd, e, obj);
  if (!factored || !cf.ok) {
    return factored;
  }
  if (H.raw == 0) {
    mem.dF_N_s = QImpulse::zero();
  }
  const ForceGains gains{fx::mul<QForceGain>(H, kForceP), fx::mul<QForceGain>(H, kForceI)};
  const ForcePositionTorque fp =
      force_position_torque(e.J_phi, tau_pid, cf.lambda_N, lambda_d, gains, dt, mem.dF_N_s);
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    tau[j] = cf.tau_Nm[j] + fp.tau_p_Nm[j] + fp.tau_f_Nm[j];
  }
  state.words[kGuidanceLambda_mN] = safety::to_milli(cf.lambda_N);
  state.words[kGuidanceNormalForce_mN] = safety::to_milli(fp.f_n_N);
  return factored;
}

}  // namespace

void guidance_tool_step(const ToolInput& in, ToolState& state,
                        JointArray<QTorque>& tau_Nm) noexcept {
  state.words = {};
  if (in.robot == nullptr || in.robot_data == nullptr || in.robot->n_joints != kPhantomJoints) {
    return;
  }
  GuidanceMemory& mem = runtime::tool_memory<GuidanceMemory>(state);
  const auto& p = state.params;
  const std::uint32_t rate = in.rate_Hz == 0U ? 1U : in.rate_Hz;
  const std::int32_t mode = p[kModeIndex];
  update_velocity(in, mem.velocity);
  const QPos e_max = safety::from_wire<QPos>(p[kAllowanceIndex], safety::kMicroPerUnit);
  if (!mem.started) {
    const std::uint32_t tau_ns = kNsPerS / static_cast<std::uint32_t>(p[kDecayIndex]);
    mem.decay_alpha = runtime::lowpass_alpha_tau(kNsPerS / rate, tau_ns);
    mem.score_alpha = runtime::lowpass_alpha_tau(kNsPerS / rate, kHandicapWindow_ns);
    handicap_reset(mem.score, e_max);
  }

  // The teacher: the phase advances T / period per cycle for the duration.
  const std::int64_t duration_steps = std::int64_t{p[kDurationIndex]} * rate / kMilli;
  if (mem.started && std::int64_t{mem.steps} < duration_steps) {
    mem.phase =
        mem.phase +
        fx::div<QTurns>(fx::Q<0>::from_raw(static_cast<std::int32_t>(kMilli)),
                        fx::Q<0>::from_raw(p[kPeriodIndex] * static_cast<std::int32_t>(rate)));
    mem.phase = mem.phase >= QTurns::one() ? mem.phase - QTurns::one() : mem.phase;
    ++mem.steps;
  }
  const QPos radius = safety::from_wire<QPos>(p[kRadiusIndex], safety::kMicroPerUnit);
  const PenPoint pen = teacher_pen(mode, radius, mem.phase);
  JointArray<QJointPos> q_d = mem.started ? mem.q_d_prev_rad : in.state->q_rad;
  static_cast<void>(phantom_ik(pen.p_m, q_d));

  // The trainee's error: from the circle path (modes 0–3), from the pen in the plane (mode 4).
  const robot::RobotData& rd = *in.robot_data;
  fx::Vec<3, QPos> track;
  for (std::size_t a = 0; a < kAxes; ++a) {
    track[a] = rd.T_base_tool.p_m[a] - pen.p_m[a];
    state.words[kGuidanceTeacher_um + a] = safety::to_micro(pen.p_m[a]);
  }
  fx::Vec<3, QPos> e = path_offset(rd.T_base_tool.p_m, radius);
  if (mode == kGuidanceModeStroke) {
    e = track;
    e[2] = QPos::zero();
  }
  const QPos e_norm = fx::sqrt(fx::norm_sq<QPos>(e));
  const QFraction score = handicap_update(mem.score, e_norm, e_max, mem.score_alpha);
  const QFraction H =
      p[kHandicapIndex] == kHandicapFromScore
          ? score
          : fx::div<QFraction>(fx::Q<0>::from_raw(p[kHandicapIndex]),
                               fx::Q<0>::from_raw(kPermille));

  std::array<std::int32_t, kPhantomJoints> dq_urad{};
  // One cycle, s: one division shared by eq. 15's integral and eq. 17's force integral.
  const QFraction dt = fx::div<QFraction>(fx::Q<0>::from_raw(1),
                                          fx::Q<0>::from_raw(static_cast<std::int32_t>(rate)));
  JointArray<QTorque> tau_pid = sliding_pid(in, mem, state, q_d, H, rate, dt, dq_urad);
  if (mode == kGuidanceModeField) {
    tau_pid = {};
  }
  mem.started = true;
  const QPos allowance = fx::mul<QPos>(H, e_max);
  QForce f_field{};
  if (mode == kGuidanceModeField || mode == kGuidanceModeBoth) {
    f_field = add_path_field(rd, e, e_norm, allowance,
                             fx::mul<QGain>(H, QGain::from_int(p[kFieldIndex])), tau_pid);
  }

  JointArray<QTorque> tau = tau_pid;
  bool constrained = false;
  bool factored = false;
  if (on_plane(mode)) {
    robot::RobotData& rdm = *in.robot_data;
    for (std::size_t j = 0; j < kPhantomJoints; ++j) {
      rdm.qd[j] = mem.velocity.qd_rad_per_s[j];
    }
    // The seed plane's J̇_φ q̇ is closed-form (constraint.cpp, from q and q̇): no jacobian_dot_qd().
    ConstraintParams plane;
    plane.shape = Shape::kSeedPlane;
    plane.level_m = kSeedY0;
    const ConstraintEval ce = evaluate_constraint(plane, rdm);
    const Phase phase = phase_of(ce.phi_m, kEpsilon);
    if (static_cast<std::int32_t>(phase) != mem.contact_phase && mem.steps > 0) {
      ++mem.phase_changes;
    }
    if (phase == Phase::kFree) {
      mem.dF_N_s = QImpulse::zero();  // each contact's force loop starts afresh
    } else {
      constrained = true;
      factored = constrained_guidance(in, mem, ce, tau_pid, pen.press_N, H, dt, state, tau);
    }
    mem.contact_phase = static_cast<std::int32_t>(phase);
    state.words[kGuidancePhase] = mem.contact_phase;
    state.words[kGuidancePhi_um] = safety::to_micro(ce.phi_m);
    state.words[kGuidanceLambdaTarget_mN] = safety::to_milli(pen.press_N);
    state.words[kGuidancePhaseChanges] = static_cast<std::int32_t>(mem.phase_changes);
  }

  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    state.words[kGuidanceDq_urad + j] = dq_urad[j];
  }
  state.words[kGuidanceTrackError_um] = safety::to_micro(fx::sqrt(fx::norm_sq<QPos>(track)));
  state.words[kGuidancePathError_um] = safety::to_micro(e_norm);
  state.words[kGuidanceAllowance_um] = safety::to_micro(allowance);
  state.words[kGuidanceFieldForce_mN] = safety::to_milli(f_field);
  state.words[kGuidanceProgress_permille] =
      duration_steps <= 0
          ? kPermille
          : static_cast<std::int32_t>(std::int64_t{mem.steps} * kPermille / duration_steps);
  state.words[kGuidanceHandicap_permille] = safety::to_milli(H);
  state.words[kGuidanceRecentError_um] = safety::to_micro(mem.score.mean_error_m);
  state.words[kGuidanceScore_permille] = safety::to_milli(score);
  tau_Nm = tau;
  if (constrained) {
    add_constrained_compensation(in, compensation_params(p), mem.velocity.qd_rad_per_s, factored,
                                 tau_Nm);
  } else {
    add_gravity_compensation(in, compensation_params(p), tau_Nm);
  }
}

}  // namespace haptos::tools::phantom
