// The trainee's handicap score and the training path's allowance (seed 001 §IV, §VI).
//
// 001 §IV: "by tuning feedback gains, the allowable training error can be controlled. In this way,
// as training is improved, the allowable training error can be reduced. Also, during the initial
// stage it is expected that the trainee delivers the task with larger errors, so in order to help
// during the initial training phase, it is proposed potential fields" — and the abstract: a
// training path by potential fields "tuned according to the handicap score of the user". The
// seeds give no formula for the score; ours, as in golf, is the recent level of play measured
// against a scale:
//   ē   the trainee's recent distance from the path, a first-order low-pass of |e| with time
//       constant kHandicapWindow_s (half a turn of 003 §6.1's 4 s circle: recent, yet not the
//       wobble of one stroke)
//   H = min(1, ē / e_max)  ∈ [0, 1], 1 = a novice; a trainee starts as a novice (ē = e_max) until
//       measured
//   e_a = H e_max           the allowance: a novice may stray up to e_max, and it shrinks as he
//                           improves (the seed's "allowable training error can be reduced")
//   K = H K_f               the field's strength: the help is strongest in the initial stage
// The field F = −K (|e| − e_a)₊ e/|e| (guidance_tool.hpp) therefore holds each trainee inside the
// tube his own recent play defines and narrows it as that play improves.
//
// Formats: ē, e_a, e_max QPos (Q28 m); H and the low-pass weight QFraction (Q30).
#pragma once

#include <cstdint>

#include "haptos/robot/formats.hpp"
#include "haptos/safety/formats.hpp"

namespace haptos::tools::phantom {

inline constexpr double kHandicapWindow_s = 2.0;
inline constexpr std::uint32_t kHandicapWindow_ns = 2'000'000'000U;

struct HandicapScore {
  robot::QPos mean_error_m{};  // ē
  bool primed = false;
};

// Restarts the score at a novice's (ē = e_max).
void handicap_reset(HandicapScore& s, robot::QPos e_max_m) noexcept;
// One cycle: ē += α (|e| − ē), α the window's low-pass weight at the servo period; returns H.
[[nodiscard]] safety::QFraction handicap_update(HandicapScore& s, robot::QPos error_m,
                                                robot::QPos e_max_m,
                                                safety::QFraction alpha) noexcept;
// H = min(1, ē / e_max) (1 when e_max = 0: nothing is allowed).
[[nodiscard]] safety::QFraction handicap_of(robot::QPos mean_error_m,
                                            robot::QPos e_max_m) noexcept;

}  // namespace haptos::tools::phantom
