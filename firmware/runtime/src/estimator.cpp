#include "haptos/runtime/estimator.hpp"

#include "haptos/fx/exp.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::runtime {
namespace {

inline constexpr std::int32_t kNsPerS = 1'000'000'000;
inline constexpr std::int32_t kMilliHzPerHz = 1'000;
// Exponent arguments, dimensionless: ±128, 6.0e-8 (the filters' T/τ are well below 1).
using QExponent = fx::Q<24>;
inline constexpr fx::Q<28> kTwoPi = fx::Q<28>::from_double(6.283185307179586);

QFraction one_minus_exp_neg(QExponent x) {
  return QFraction::one() - fx::exp<QFraction>(-x);
}

fx::Q<0> as_q0(std::uint32_t v) { return fx::Q<0>::from_raw(static_cast<std::int32_t>(v)); }

}  // namespace

QFraction lowpass_alpha_tau(std::uint32_t period_ns, std::uint32_t tau_ns) noexcept {
  return one_minus_exp_neg(fx::div<QExponent>(as_q0(period_ns), as_q0(tau_ns)));
}

QFraction lowpass_alpha_cutoff(std::uint32_t period_ns, std::uint32_t cutoff_mHz) noexcept {
  const auto period_s = fx::div<fx::Q<30>>(as_q0(period_ns), fx::Q<0>::from_raw(kNsPerS));
  const auto cutoff_Hz = fx::div<fx::Q<16>>(as_q0(cutoff_mHz), fx::Q<0>::from_raw(kMilliHzPerHz));
  const auto omega_rad_per_s = fx::mul<fx::Q<16>>(kTwoPi, cutoff_Hz);
  return one_minus_exp_neg(fx::mul<QExponent>(omega_rad_per_s, period_s));
}

QJointPos joint_angle(const EncoderCalibration& c, std::int32_t counts) noexcept {
  const QJointPos turned = fx::div<QJointPos>(fx::Q<0>::from_raw(counts), c.counts_per_rad);
  return (c.sign < 0 ? -turned : turned) + c.offset_rad;
}

void estimate(const EstimatorModel& model, EstimatorData& data,
              const wire::SensorFrame& frame) noexcept {
  data.fresh = !data.primed || frame.seq != data.last_seq;
  if (!data.fresh) {
    return;
  }
  const bool first = !data.primed;
  data.lost_frames = first ? 0U : frame.seq - data.last_seq - 1U;
  data.period_ns = first ? 0U : static_cast<std::uint32_t>(frame.t_ns - data.last_t_ns);
  data.primed = true;
  data.last_seq = frame.seq;
  data.last_t_ns = frame.t_ns;

  // A board that resolves its own kinematics (the TRC board: the PUMA wrist is coupled, trc.md §3)
  // sends joint angles; otherwise the angles come from the encoder counts.
  const bool from_encoders = (frame.valid & wire::kSensorValidPosition) == 0U;
  const bool board_velocity = (frame.valid & wire::kSensorValidVelocity) != 0U;
  // Frames elapsed since the previous sample: the difference spans them all.
  // (Capped: a gap that large is a fault of its own, and the count must stay an int32.)
  constexpr std::uint32_t kFramesCap = 1U << 20U;
  const auto frames = static_cast<std::int32_t>(
      (data.lost_frames < kFramesCap ? data.lost_frames : kFramesCap) + 1U);
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= model.n_joints) {
      break;
    }
    const QJointPos q = from_encoders
                            ? joint_angle(model.encoders[j], frame.enc_counts[j])
                            : safety::from_wire<QJointPos>(frame.q_urad[j], safety::kMicroPerUnit);
    data.q_step_rad[j] = first ? QJointPos::zero() : q - data.q_rad[j];
    data.q_rad[j] = q;
    if (board_velocity) {
      data.qd_rad_per_s[j] =
          safety::from_wire<QJointVel>(frame.qd_urad_per_s[j], safety::kMicroPerUnit);
      continue;
    }
    if (first) {
      continue;
    }
    // v = Δq / (frames T) = Δq rate / frames, rounded into Q24 (Q28 would cap it at 8 rad/s).
    QJointVel v = fx::mul<QJointVel>(data.q_step_rad[j],
                                     fx::Q<0>::from_raw(static_cast<std::int32_t>(model.rate_Hz)));
    if (frames > 1) {
      v = fx::div<QJointVel>(v, fx::Q<0>::from_raw(frames));
    }
    data.qd_rad_per_s[j] = lowpass_step(data.qd_rad_per_s[j], v, model.velocity_alpha);
  }

  constexpr std::size_t kAxes = 3;
  for (std::size_t a = 0; a < kAxes; ++a) {
    const QForceN f = safety::from_wire<QForceN>(frame.force_sensor_mN[a], safety::kMilliPerUnit);
    const QMomentNm m =
        safety::from_wire<QMomentNm>(frame.torque_sensor_uNm[a], safety::kMicroPerUnit);
    data.force_raw_N[a] = f;
    data.torque_raw_Nm[a] = m;
    data.force_N[a] = first ? f : lowpass_step(data.force_N[a], f, model.ft_alpha);
    data.torque_Nm[a] = first ? m : lowpass_step(data.torque_Nm[a], m, model.ft_alpha);
  }
}

}  // namespace haptos::runtime
