// T_parent_link = T_parent_joint · (Rot_k(θ) or a slide along e_k), and the chain of them. With
// R_parent_joint a signed permutation, R_parent_link is Rot_k's rows permuted (exact) and the
// base rotation of each link costs two plane-rotated columns: R_base_link = (R_base_parent
// R_parent_joint) Rot_k(θ), the first product a signed column permutation.
#include "haptos/robot/forward_kinematics.hpp"

#include <cstddef>

#include "haptos/fx/trig.hpp"
#include "haptos/fx/accum.hpp"
#include "haptos/robot/detail/linalg.hpp"
#include "joint_frame.hpp"

namespace haptos::robot {
namespace {

constexpr int kQ60 = 2 * detail::kRotBits;  // a product of two rotation entries

// R Rot_k(θ): columns a and b of R turn, col_a' = c col_a + s col_b, col_b' = c col_b - s col_a.
template <typename AX>
fx::Rot3 turn_columns(AX ax, const fx::Rot3& R, const fx::SinCos& sc) {
  fx::Rot3 out = R;
  for (std::size_t r = 0; r < detail::kDims; ++r) {
    fx::Accum<kQ60> col_a;
    col_a.add_product(R(r, ax.a), sc.cos);
    col_a.add_product(R(r, ax.b), sc.sin);
    fx::Accum<kQ60> col_b;
    col_b.add_product(R(r, ax.b), sc.cos);
    col_b.sub_product(R(r, ax.a), sc.sin);
    out(r, ax.a) = fx::round<fx::Q30>(col_a);
    out(r, ax.b) = fx::round<fx::Q30>(col_b);
  }
  return out;
}

// R R_parent_joint for a signed permutation: column index[m] of the product is ±column m of R.
fx::Rot3 permute_columns(const fx::Rot3& R, const SignedPermutation& P) {
  fx::Rot3 out;
  for (std::size_t m = 0; m < detail::kDims; ++m) {
    for (std::size_t r = 0; r < detail::kDims; ++r) {
      out(r, P.index[m]) = P.negative[m] ? -R(r, m) : R(r, m);
    }
  }
  return out;
}

// R_parent_joint Rot_k(θ) for a signed permutation R_parent_joint: Rot_k's rows, permuted and
// signed (no product, no rounding).
template <typename AX>
fx::Rot3 permuted_joint_rotation(AX ax, const SignedPermutation& P, const fx::SinCos& sc) {
  fx::Rot3 rot;
  rot(ax.k, ax.k) = fx::Q30::one();
  rot(ax.a, ax.a) = sc.cos;
  rot(ax.a, ax.b) = -sc.sin;
  rot(ax.b, ax.a) = sc.sin;
  rot(ax.b, ax.b) = sc.cos;
  fx::Rot3 out;
  for (std::size_t r = 0; r < detail::kDims; ++r) {
    for (std::size_t c = 0; c < detail::kDims; ++c) {
      const fx::Q30 x = rot(P.index[r], c);
      out(r, c) = P.negative[r] ? -x : x;
    }
  }
  return out;
}

fx::Rot3 times_parent_joint(const fx::Rot3& R, const JointModel& joint) {
  return joint.R_parent_joint_perm.valid ? permute_columns(R, joint.R_parent_joint_perm)
                                         : detail::compose(R, joint.T_parent_joint.R);
}

}  // namespace

void joint_transforms(const RobotModel& model, RobotData& data) {
  const std::size_t n = detail::joint_count(model);
  for (std::size_t i = 0; i < n; ++i) {
    const JointModel& joint = model.joints[i];
    const QJointPos q_axis = detail::along_axis(joint, data.q[i]);
    Pose& T = data.T_parent_link[i];
    T = joint.T_parent_joint;
    if (detail::is_revolute(joint)) {
      data.joint_sincos[i] = fx::sincos(q_axis);
      T.R = detail::visit_axis(joint.axis, [&](auto ax) {
        return joint.R_parent_joint_perm.valid
                   ? permuted_joint_rotation(ax, joint.R_parent_joint_perm, data.joint_sincos[i])
                   : turn_columns(ax, joint.T_parent_joint.R, data.joint_sincos[i]);
      });
    } else {
      data.joint_sincos[i] = fx::SinCos{fx::Q30{}, fx::Q30::one()};
      for (std::size_t r = 0; r < detail::kDims; ++r) {
        fx::Accum<detail::kRotBits + QPos::kFracBits> acc;
        acc.add(joint.T_parent_joint.p_m[r]);
        acc.add_product(joint.T_parent_joint.R(r, detail::axis_coordinate(joint)), q_axis);
        T.p_m[r] = fx::round<QPos>(acc);
      }
    }
  }
}

void forward_kinematics(const RobotModel& model, RobotData& data) {
  joint_transforms(model, data);
  const std::size_t n = detail::joint_count(model);
  if (n == 0) {
    return;
  }
  data.T_base_link[0] = data.T_parent_link[0];
  for (std::size_t i = 1; i < n; ++i) {
    const JointModel& joint = model.joints[i];
    const Pose& T_base_parent = data.T_base_link[i - 1];
    Pose& T = data.T_base_link[i];
    T.p_m = transform_point(T_base_parent, data.T_parent_link[i].p_m);
    const fx::Rot3 R_base_joint = times_parent_joint(T_base_parent.R, joint);
    T.R = detail::is_revolute(joint)
              ? detail::visit_axis(
                    joint.axis,
                    [&](auto ax) { return turn_columns(ax, R_base_joint, data.joint_sincos[i]); })
              : R_base_joint;
  }
  const Pose& T_base_last = data.T_base_link[n - 1];
  data.T_base_tool = compose(T_base_last, model.T_last_tool);
  if (model.has_ft_sensor) {
    data.T_base_sensor = compose(T_base_last, model.T_last_sensor);
  }
}

}  // namespace haptos::robot
