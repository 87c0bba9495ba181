#include "haptos/tools/phantom/guidance_tool.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/sqrt.hpp"
#include "haptos/safety/wire_units.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/constraint.hpp"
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

using robot::QForce;
using QGain = fx::Q<16>;      // N·m/rad, N·m·s/rad, N·m/s, N/m, 1/s
using QSliding = fx::Q<24>;   // S_q, S_d: rad/s
using QIntegral = fx::Q<24>;  // ∫ sat dt: s
using QTurns = fx::Q<30>;
using QUnitF = fx::Q<30>;
constexpr QSliding kBoundary = QSliding::from_double(kSlidingBoundary_rad_per_s);
constexpr QIntegral kIntegralMax = QIntegral::from_double(kIntegralMax_s);

struct GuidanceMemory {
  VelocityFilter velocity;
  JointArray<QJointPos> q_d_prev_rad;
  JointArray<QSliding> S_d;
  JointArray<QIntegral> integral_s;
  QTurns phase;
  runtime::QFraction decay_alpha;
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
  update_velocity(in, mem.velocity);

  // The teacher: the circle's phase advances T / period per cycle for the duration.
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
  const fx::Vec<3, QPos> p_d = circle_point_m(radius, mem.phase);
  JointArray<QJointPos> q_d = mem.started ? mem.q_d_prev_rad : in.state->q_rad;
  static_cast<void>(phantom_ik(p_d, q_d));

  const QGain H =
      fx::div<QGain>(fx::Q<0>::from_raw(p[kHandicapIndex]), fx::Q<0>::from_raw(kPermille));
  const QGain alpha = QGain::from_int(p[kAlphaIndex]);
  const QGain kp = milli(p[kKpIndex]);
  const QGain kv = milli(p[kKvIndex]);
  const QGain ki = milli(p[kKiIndex]);
  const QGain kd = milli(p[kKdIndex]);
  const runtime::QFraction dt = fx::div<runtime::QFraction>(
      fx::Q<0>::from_raw(1), fx::Q<0>::from_raw(static_cast<std::int32_t>(rate)));
  const std::int32_t mode = p[kModeIndex];
  JointArray<QTorque> tau_guide{};
  if (!mem.started) {
    const std::uint32_t tau_ns = kNsPerS / static_cast<std::uint32_t>(p[kDecayIndex]);
    mem.decay_alpha = runtime::lowpass_alpha_tau(kNsPerS / rate, tau_ns);
  }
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
    if (mode != kGuidanceModeField) {
      tau_guide[j] = fx::mul<QTorque>(H, pid);
    }
    state.words[kGuidanceDq_urad + j] = safety::to_micro(dq);
    mem.q_d_prev_rad[j] = q_d[j];
  }
  mem.started = true;

  // The training path's potential field (001 §IV).
  const robot::RobotData& rd = *in.robot_data;
  const fx::Vec<3, QPos> e = path_offset(rd.T_base_tool.p_m, radius);
  const QPos e_norm = fx::sqrt(fx::norm_sq<QPos>(e));
  const QPos e_max = safety::from_wire<QPos>(p[kAllowanceIndex], safety::kMicroPerUnit);
  const QPos allowance = fx::mul<QPos>(QGain::one() - H, e_max);
  QForce f_field{};
  if (mode != kGuidanceModePid && e_norm > allowance) {
    f_field =
        fx::mul<QForce>(fx::mul<QGain>(H, QGain::from_int(p[kFieldIndex])), e_norm - allowance);
    for (std::size_t j = 0; j < kPhantomJoints; ++j) {
      fx::Accum<QJac::kFracBits + QUnitF::kFracBits> acc;
      for (std::size_t a = 0; a < kAxes; ++a) {
        acc.add_product(rd.J_base_tool(a, j), fx::div<QUnitF>(e[a], e_norm));
      }
      tau_guide[j] -= fx::mul<QTorque>(f_field, fx::round<QJac>(acc));
    }
  }
  fx::Vec<3, QPos> track;
  for (std::size_t a = 0; a < kAxes; ++a) {
    track[a] = rd.T_base_tool.p_m[a] - p_d[a];
    state.words[kGuidanceTeacher_um + a] = safety::to_micro(p_d[a]);
  }
  state.words[kGuidanceTrackError_um] = safety::to_micro(fx::sqrt(fx::norm_sq<QPos>(track)));
  state.words[kGuidancePathError_um] = safety::to_micro(e_norm);
  state.words[kGuidanceAllowance_um] = safety::to_micro(allowance);
  state.words[kGuidanceFieldForce_mN] = safety::to_milli(f_field);
  state.words[kGuidanceProgress_permille] =
      duration_steps <= 0
          ? kPermille
          : static_cast<std::int32_t>(std::int64_t{mem.steps} * kPermille / duration_steps);
  state.words[kGuidanceHandicap_permille] = p[kHandicapIndex];
  tau_Nm = tau_guide;
  add_gravity_compensation(in, compensation_params(p), tau_Nm);
}

}  // namespace haptos::tools::phantom
