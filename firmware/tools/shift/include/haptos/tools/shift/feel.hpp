// What makes the shift pattern feel like a gearbox (seed 000 §1.2, §7.3): the detent at each gear
// end, the friction assist from the measured handle force, and the optional inertial knob.
// Forces in the pattern's (x, y) surface coordinates (pattern.hpp), fixed point.
//
// Detent ("as the user pushes in and out, the motion is first resisted and then released. Thus,
// the push feels like a click", §1.2; "an attractive field", §7.3). Along the gate, with
// s = |y_g| - |y| the distance from the gear point toward the neutral bar:
//   f(s) = -F_d sin(π s / d)  for -d <= s <= 2d, else 0      (f > 0 pushes toward neutral)
// Coming from neutral (s from 2d down to d) f > 0 resists, from d to 0 it pulls the knob into the
// gear, past the gear point (s < 0, toward the gate's end wall) it pulls back: a potential well of
// depth 2 F_d d / π behind a bump of the same height, continuous everywhere (zero at both ends and
// at the crest s = d). Across the gate it is weighted by min(1, |x| / (g - w)) (zero at x = 0, one
// over the gate), so the field has no seam between the left and right gates.
//
// Friction assist ("the user-applied forces are measured to predict the desired direction of
// motion, and the motion is then accelerated in that direction by applying a slight torque",
// §1.2): from the hand force F_h on the handle in (x, y) (the F/T force projected on the surface),
// the part that pushes into an active wall is removed (that direction is not allowed), and
//   F_a = r min(α |F'|, F_a,max) F' / |F'|,   r = clamp((|F_h| - F_on) / F_on, 0, 1)
// so it is bounded by F_a,max and off when the hand lets go (|F_h| < F_on: sensor noise and a
// resting hand stay below it), ramping in over F_on .. 2 F_on without a step.
//
// Inertial knob (§1.2: "inertial effects of the stick shift might be added ... by assigning
// dynamic characteristics to the virtual manipulator"): F_k = -m â with â the knob's acceleration
// along the surface, the difference of the surface velocity filtered by a first-order low-pass at
// kKnobFilter_Hz (backward Euler: â += (a - â) ωT / (1 + ωT)), bounded by F_k,max. m = 0 turns it off.
#pragma once

#include <cstdint>

#include "haptos/tools/shift/pattern.hpp"

namespace haptos::tools::shift {

using robot::QAcc;  // m/s²: Q17, ±16384 m/s²
using Vec2Acc = fx::Vec<2, QAcc>;
using QMassKg = fx::Q<24>;  // kg: ±128, 6.0e-8 kg

// The detent force along the gate (x weight included), N, and its signed value toward neutral.
struct DetentForce {
  Vec2Force force_N{};
  QForce toward_neutral_N{};  // f(s) times the weight: > 0 resists pushing in, < 0 pulls in
};
[[nodiscard]] DetentForce detent_force(const PatternGeometry& g, const DetentParams& d,
                                       const Vec2Len& p_m) noexcept;

struct AssistParams {
  QUnit gain{};          // α
  QForce force_max_N{};  // F_a,max
  QForce force_on_N{};   // F_on (> 0)
};

[[nodiscard]] Vec2Force assist_force(const AssistParams& a, const WallForces& walls,
                                     const Vec2Force& hand_N) noexcept;

inline constexpr std::int32_t kKnobFilter_Hz = 15;  // well below the 1 kHz loop, above a shift's 2-5 Hz

struct KnobParams {
  QMassKg mass_kg{};
  QForce force_max_N{};
};

// The knob filter's state (part of the tool's memory; all zero on selection).
struct KnobState {
  std::uint32_t initialized = 0;
  Vec2Vel v_prev_m_per_s{};
  Vec2Acc a_filt_m_per_s2{};
};

// One servo period of the filter at rate_Hz; the knob's force (zero with m = 0).
[[nodiscard]] Vec2Force knob_force(const KnobParams& k, KnobState& state, const Vec2Vel& v_m_per_s,
                                   std::uint32_t rate_Hz) noexcept;

}  // namespace haptos::tools::shift
