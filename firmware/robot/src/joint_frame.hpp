// What the kernels share about a joint (robot_model.hpp): its axis as the coordinate index k with
// the two others a, b (a right-handed cycle k, a, b) and a sign, and the two rotations its
// transform is made of — the joint's own plane rotation Rot_k(θ) and the constant R_parent_joint,
// exact and free when it is a signed permutation — so that R_parent_link = R_parent_joint Rot_k(θ)
// costs four products per vector instead of nine.
#pragma once

#include <cstddef>

#include "haptos/fx/accum.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/trig.hpp"
#include "haptos/fx/accum.hpp"
#include "haptos/robot/detail/linalg.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/robot/robot_model.hpp"

namespace haptos::robot::detail {

// The joint axis as a compile-time index k with the two other coordinates a, b: the kernels'
// per-joint steps are instantiated for each of the three axes, so that every coordinate index
// is a constant and the exact sums stay in registers (visit_axis dispatches once per joint).
template <std::size_t kK>
struct AxisTag {
  static constexpr std::size_t k = kK;
  static constexpr std::size_t a = (kK + 1U) % kDims;
  static constexpr std::size_t b = (kK + 2U) % kDims;
};

// fn(AxisTag<k>{}) for the joint's axis k.
template <typename Fn>
constexpr decltype(auto) visit_axis(Axis axis, Fn&& fn) {
  switch (axis) {
    case Axis::kX:
      return fn(AxisTag<0>{});
    case Axis::kY:
      return fn(AxisTag<1>{});
    case Axis::kZ:
      break;
  }
  return fn(AxisTag<2>{});
}

[[nodiscard]] constexpr std::size_t axis_coordinate(const JointModel& j) noexcept {
  return static_cast<std::size_t>(j.axis);
}

[[nodiscard]] constexpr bool is_revolute(const JointModel& j) noexcept {
  return j.type == JointType::kRevolute;
}

// x with the joint axis' sign: the joint coordinate along +e_k.
template <int kF>
[[nodiscard]] constexpr fx::Q<kF> along_axis(const JointModel& j, fx::Q<kF> x) noexcept {
  return j.axis_negative ? -x : x;
}

// The joint axis in the base frame: column k of R_base_link, with the axis' sign.
[[nodiscard]] constexpr Vec3<fx::Q30> axis_in_base(const JointModel& j,
                                                   const fx::Rot3& R_base_link) noexcept {
  const std::size_t k = axis_coordinate(j);
  Vec3<fx::Q30> z;
  for (std::size_t r = 0; r < kDims; ++r) {
    z[r] = along_axis(j, R_base_link(r, k));
  }
  return z;
}

// Number of joints a kernel loops over: the model's, never more than the storage holds, so every
// joint loop is bounded by kMaxJoints at compile time (DESIGN §3).
[[nodiscard]] constexpr std::size_t joint_count(const RobotModel& model) noexcept {
  return model.n_joints < kMaxJoints ? model.n_joints : kMaxJoints;
}

// R_parent_joint x (parent axes from joint axes).
template <int kF>
[[nodiscard]] constexpr Vec3<fx::Q<kF>> frame_rotate(const JointModel& j,
                                                     const Vec3<fx::Q<kF>>& x) noexcept {
  const SignedPermutation& P = j.R_parent_joint_perm;
  if (!P.valid) {
    return detail::rotate(j.T_parent_joint.R, x);
  }
  Vec3<fx::Q<kF>> y;
  for (std::size_t r = 0; r < kDims; ++r) {
    y[r] = P.negative[r] ? -x[P.index[r]] : x[P.index[r]];
  }
  return y;
}

// R_parent_jointᵀ y (joint axes from parent axes).
template <int kF>
[[nodiscard]] constexpr Vec3<fx::Q<kF>> frame_rotate_inverse(const JointModel& j,
                                                             const Vec3<fx::Q<kF>>& y) noexcept {
  const SignedPermutation& P = j.R_parent_joint_perm;
  if (!P.valid) {
    return detail::rotate_inverse(j.T_parent_joint.R, y);
  }
  Vec3<fx::Q<kF>> x;
  for (std::size_t r = 0; r < kDims; ++r) {
    x[P.index[r]] = P.negative[r] ? -y[r] : y[r];
  }
  return x;
}

// Rot_k(θ) x for sc = (sin θ, cos θ): x_k stays, (x_a, x_b) turns by θ. Exact sums, one rounding.
template <typename AX, int kF>
[[nodiscard]] constexpr Vec3<fx::Q<kF>> joint_rotate(AX ax, const fx::SinCos& sc,
                                                     const Vec3<fx::Q<kF>>& x) noexcept {
  fx::Accum<kRotBits + kF> a;
  a.add_product(sc.cos, x[ax.a]);
  a.sub_product(sc.sin, x[ax.b]);
  fx::Accum<kRotBits + kF> b;
  b.add_product(sc.sin, x[ax.a]);
  b.add_product(sc.cos, x[ax.b]);
  Vec3<fx::Q<kF>> y;
  y[ax.k] = x[ax.k];
  y[ax.a] = fx::round<fx::Q<kF>>(a);
  y[ax.b] = fx::round<fx::Q<kF>>(b);
  return y;
}

// Rot_k(θ)ᵀ y as three exact sums the caller may add to before rounding: the joint's own terms
// of a motion vector moved into its link (rnea.cpp) join the rotated parent vector there.
template <int kF>
struct JointFrameSum {
  std::array<fx::Accum<kRotBits + kF>, kDims> acc{};

  template <typename AX>
  constexpr JointFrameSum(AX ax, const fx::SinCos& sc, const Vec3<fx::Q<kF>>& y) noexcept {
    acc[ax.k].add(y[ax.k]);
    acc[ax.a].add_product(sc.cos, y[ax.a]);
    acc[ax.a].add_product(sc.sin, y[ax.b]);
    acc[ax.b].sub_product(sc.sin, y[ax.a]);
    acc[ax.b].add_product(sc.cos, y[ax.b]);
  }
  template <fx::QFormat QOut>
  [[nodiscard]] constexpr Vec3<QOut> rounded() const noexcept {
    Vec3<QOut> out;
    for (std::size_t r = 0; r < kDims; ++r) {
      out[r] = fx::round<QOut>(acc[r]);
    }
    return out;
  }
};

}  // namespace haptos::robot::detail
