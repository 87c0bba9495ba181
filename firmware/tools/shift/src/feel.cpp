// Detent, friction assist and inertial knob (feel.hpp; seed 000 §1.2, §7.3).
#include "haptos/tools/shift/feel.hpp"

#include "haptos/fx/trig.hpp"

namespace haptos::tools::shift {

namespace {

using QPhase = fx::Q<28>;  // rad, the detent's phase π s / d in [-π, 2π]: ±8 rad
using QRatio = fx::Q<24>;  // s / d in [-1, 2]: ±128
constexpr QPhase kPi = QPhase::from_double(3.14159265358979323846);
constexpr QRatio kRatioLow = QRatio::from_int(-1);
constexpr QRatio kRatioHigh = QRatio::from_int(2);
constexpr double kTwoPi = 6.28318530717958647692;
// ω = 2π f_c of the knob's acceleration filter, rad/s.
constexpr fx::Q<16> kKnobOmega_rad_per_s = fx::Q<16>::from_double(kTwoPi * kKnobFilter_Hz);
// The largest knob acceleration taken from the velocity difference, m/s² (a hand's shift peaks at
// a few m/s²; the estimator's velocity noise differenced at 4 kHz stays below this too).
constexpr fx::Q<16> kMaxKnobAccel_m_per_s2 = fx::Q<16>::from_int(200);

}  // namespace

DetentForce detent_force(const PatternGeometry& g, const DetentParams& d,
                         const Vec2Len& p_m) noexcept {
  DetentForce out;
  const QLen y_gear = g.gate_length_m - fx::ldexp(d.depth_m, -1);
  const QLen s = y_gear - fx::abs(p_m.e[1]);
  // The window [-d, 2d] in lengths first, so s / d cannot leave Q24.
  if (s < -d.depth_m || s > fx::mul_int(d.depth_m, 2)) {
    return out;
  }
  const QRatio ratio = fx::clamp(fx::div<QRatio>(s, d.depth_m), kRatioLow, kRatioHigh);
  const QPhase phase = fx::mul<QPhase>(ratio, kPi);
  const QForce f = -fx::mul<QForce>(d.force_N, fx::sin(phase));
  const QLen block_a = g.gate_x_m - g.gate_half_width_m;
  const QUnit weight =
      fx::abs(p_m.e[0]) >= block_a ? QUnit::one() : fx::div<QUnit>(fx::abs(p_m.e[0]), block_a);
  out.toward_neutral_N = fx::mul<QForce>(f, weight);
  // Toward neutral is -y in the upper gates, +y in the lower ones.
  out.force_N.e[1] = p_m.e[1].raw > 0 ? -out.toward_neutral_N : out.toward_neutral_N;
  return out;
}

Vec2Force assist_force(const AssistParams& a, const WallForces& walls,
                       const Vec2Force& hand_N) noexcept {
  Vec2Force f = hand_N;
  for (const WallContact& k : walls.contact) {
    if (!k.active) {
      continue;
    }
    const QForce along = fx::dot<QForce>(f, k.n_push);
    if (along.raw < 0) {
      f -= fx::scale<QForce>(k.n_push, along);  // the part into the wall
    }
  }
  const QForce hand = fx::norm(hand_N);
  const QForce allowed = fx::norm(f);
  if (hand <= a.force_on_N || allowed.raw == 0 || a.force_on_N.raw <= 0) {
    return Vec2Force{};
  }
  const QForce over = hand - a.force_on_N;
  const QUnit ramp = over >= a.force_on_N ? QUnit::one() : fx::div<QUnit>(over, a.force_on_N);
  const QForce magnitude = fx::min(fx::mul<QForce>(allowed, a.gain), a.force_max_N);
  const QForce scaled = fx::mul<QForce>(magnitude, ramp);
  Vec2Force out;
  for (std::size_t i = 0; i < 2; ++i) {
    out.e[i] = fx::mul<QForce>(scaled, fx::div<QUnit>(f.e[i], allowed));
  }
  return out;
}

Vec2Force knob_force(const KnobParams& k, KnobState& state, const Vec2Vel& v_m_per_s,
                     std::uint32_t rate_Hz) noexcept {
  if (state.initialized == 0U || rate_Hz == 0U) {
    state.initialized = 1U;
    state.v_prev_m_per_s = v_m_per_s;
    state.a_filt_m_per_s2 = Vec2Acc{};
    return Vec2Force{};
  }
  const auto rate = static_cast<std::int32_t>(rate_Hz);
  const QUnit wT = fx::div<QUnit>(kKnobOmega_rad_per_s, fx::Q<16>::from_int(rate));
  const QUnit alpha = wT / (QUnit::one() + wT);
  // Δv bounded by what a hand does in one period, so Δv · rate stays inside Q17.
  const QVel dv_max = fx::div<QVel>(kMaxKnobAccel_m_per_s2, fx::Q<16>::from_int(rate));
  Vec2Force out;
  for (std::size_t i = 0; i < 2; ++i) {
    const QVel dv = fx::clamp(v_m_per_s.e[i] - state.v_prev_m_per_s.e[i], -dv_max, dv_max);
    const QAcc a = fx::mul<QAcc>(dv, fx::Q<16>::from_int(rate));  // one rounding of Δv · rate
    QAcc& a_filt = state.a_filt_m_per_s2.e[i];
    a_filt += fx::mul<QAcc>(a - a_filt, alpha);
    out.e[i] = fx::clamp(-fx::mul<QForce>(k.mass_kg, a_filt), -k.force_max_N, k.force_max_N);
  }
  state.v_prev_m_per_s = v_m_per_s;
  return out;
}

}  // namespace haptos::tools::shift
