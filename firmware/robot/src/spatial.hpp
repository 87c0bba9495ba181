// Spatial (6D) algebra of the dynamics kernels in fixed point, after Featherstone, "Rigid Body
// Dynamics Algorithms" (2008), ch. 2: motion and force vectors [angular; linear] in a link's own
// frame. Each output coordinate is one rounding of an exact sum (fx::Accum); a sum of products
// in different formats is rounded once per part.
#pragma once

#include <cstddef>

#include "haptos/fx/accum.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/trig.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/robot/pose.hpp"
#include "haptos/robot/robot_data.hpp"
#include "joint_frame.hpp"

namespace haptos::robot::detail {

// lin - p x ang in ang's format, one rounding: the linear part of a motion vector moved from the
// parent's origin to the child's (p the child's origin in the parent frame).
template <int kF>
[[nodiscard]] constexpr Vec3<fx::Q<kF>> shift_to_child_origin(const Vec3<QPos>& p,
                                                              const Vec3<fx::Q<kF>>& ang,
                                                              const Vec3<fx::Q<kF>>& lin) noexcept {
  Vec3<fx::Q<kF>> out;
  for (std::size_t r = 0; r < kDims; ++r) {
    const std::size_t s = (r + 1U) % kDims;
    const std::size_t t = (r + 2U) % kDims;
    fx::Accum<QPos::kFracBits + kF> acc;
    acc.add(lin[r]);
    acc.sub_product(p[s], ang[t]);
    acc.add_product(p[t], ang[s]);
    out[r] = fx::round<fx::Q<kF>>(acc);
  }
  return out;
}

// n + p x f, the moment of a force vector about the parent's origin (f already in parent axes).
template <int kF>
[[nodiscard]] constexpr Spatial<fx::Q<kF>> add_lever(const Vec3<QPos>& p, const Vec3<fx::Q<kF>>& n,
                                                     const Vec3<fx::Q<kF>>& f) noexcept {
  return Spatial<fx::Q<kF>>{n + detail::cross<fx::Q<kF>>(p, f), f};
}

// A force vector given in frame b, expressed in frame a (T = T_a_b, a general pose):
// [R n + p x (R f); R f] (Featherstone eq. 2.25 with X* = X^-T).
template <int kF>
[[nodiscard]] constexpr Spatial<fx::Q<kF>> force_to_parent(const Pose& T,
                                                           const Spatial<fx::Q<kF>>& f) noexcept {
  return add_lever(T.p_m, detail::rotate(T.R, f.ang), detail::rotate(T.R, f.lin));
}

// The same across joint i, R_parent_link = R_parent_joint Rot_k(θ): the plane rotation, then the
// constant frame rotation (exact for a signed permutation), then the lever of the link's origin.
template <typename AX, int kF>
[[nodiscard]] constexpr Spatial<fx::Q<kF>> force_to_parent(AX ax, const JointModel& joint,
                                                           const fx::SinCos& sc,
                                                           const Vec3<QPos>& p_parent_link,
                                                           const Spatial<fx::Q<kF>>& f) noexcept {
  return add_lever(p_parent_link, frame_rotate(joint, joint_rotate(ax, sc, f.ang)),
                   frame_rotate(joint, joint_rotate(ax, sc, f.lin)));
}

}  // namespace haptos::robot::detail
