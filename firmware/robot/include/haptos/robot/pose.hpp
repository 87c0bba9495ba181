// Rigid transforms in fixed point: T_a_b is the pose of frame b in frame a, p_a = R p_b + p.
// Same convention as fx/rotation.hpp (R_a_b maps b coordinates to a) and the double twin's PoseD.
#pragma once

#include <cstddef>

#include "haptos/fx/rotation.hpp"
#include "haptos/fx/accum.hpp"
#include "haptos/robot/detail/linalg.hpp"
#include "haptos/robot/formats.hpp"

namespace haptos::robot {

struct Pose {
  fx::Rot3 R = fx::Rot3::identity();
  Vec3<QPos> p_m{};

  [[nodiscard]] static constexpr Pose identity() noexcept { return Pose{}; }
};

// R_a_b p_b + p_a_b, each coordinate one rounding of the exact sum (the offset enters the
// accumulator exactly: Q28 widened to Q58).
[[nodiscard]] constexpr Vec3<QPos> transform_point(const Pose& T_a_b,
                                                   const Vec3<QPos>& p_b) noexcept {
  Vec3<QPos> p_a;
  for (std::size_t r = 0; r < detail::kDims; ++r) {
    fx::Accum<detail::kRotBits + QPos::kFracBits> acc;
    acc.add(T_a_b.p_m[r]);
    for (std::size_t c = 0; c < detail::kDims; ++c) {
      acc.add_product(T_a_b.R(r, c), p_b[c]);
    }
    p_a[r] = fx::round<QPos>(acc);
  }
  return p_a;
}

// T_a_c = T_a_b T_b_c.
[[nodiscard]] constexpr Pose compose(const Pose& T_a_b, const Pose& T_b_c) noexcept {
  return Pose{detail::compose(T_a_b.R, T_b_c.R), transform_point(T_a_b, T_b_c.p_m)};
}

}  // namespace haptos::robot
