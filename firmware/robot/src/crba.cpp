// Fixed-point CRBA. Composite inertias are carried inward as (m, h = m c, I about the origin) in
// 3D blocks rather than as 6x6 products: in the parent frame, with R = R_parent_joint Rot_k(θ)
// and c = R h (Featherstone eq. 2.66 written out, the parallel-axis theorem for a moved origin),
//   h' = c + m p,   I' = R I Rᵀ + p·(h' + c) 1 - h' pᵀ - p cᵀ,
// R I Rᵀ as the joint's plane rotation (a few products) and the frame's signed permutation.
// Column i of M is then F = I_c,i S_i carried from frame i to each ancestor j (X_jᵀ), M_ij = S_jᵀ
// F.
#include "haptos/robot/crba.hpp"

#include <cstddef>

#include "haptos/fx/mat.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/accum.hpp"
#include "haptos/robot/detail/linalg.hpp"
#include "joint_frame.hpp"
#include "spatial.hpp"

namespace haptos::robot {
namespace {

using detail::kDims;

using Inertia3 = fx::Mat<3, 3, QInertia>;

constexpr int kInertiaTimesRot = QInertia::kFracBits + detail::kRotBits;
constexpr int kMomentTimesPos = QFirstMoment::kFracBits + QPos::kFracBits;

// Rot_k(θ) I Rot_k(θ)ᵀ for a symmetric I: I_kk stays, the k row turns once, the (a, b) block
// twice: I_aa' = c² I_aa - 2cs I_ab + s² I_bb, I_bb' = s² I_aa + 2cs I_ab + c² I_bb,
// I_ab' = cs (I_aa - I_bb) + (c² - s²) I_ab.
template <typename AX>
Inertia3 joint_rotate_inertia(AX ax, const fx::SinCos& sc, const Inertia3& I) {
  const fx::Q30 cc = detail::product<fx::Q30>(sc.cos, sc.cos);
  const fx::Q30 ss = detail::product<fx::Q30>(sc.sin, sc.sin);
  const fx::Q30 cs = detail::product<fx::Q30>(sc.cos, sc.sin);
  const QInertia I_aa = I(ax.a, ax.a);
  const QInertia I_bb = I(ax.b, ax.b);
  const QInertia I_ab = I(ax.a, ax.b);
  fx::Accum<kInertiaTimesRot> aa;
  aa.add_product(cc, I_aa);
  aa.sub_product(cs, I_ab);
  aa.sub_product(cs, I_ab);
  aa.add_product(ss, I_bb);
  fx::Accum<kInertiaTimesRot> bb;
  bb.add_product(ss, I_aa);
  bb.add_product(cs, I_ab);
  bb.add_product(cs, I_ab);
  bb.add_product(cc, I_bb);
  fx::Accum<kInertiaTimesRot> ab;
  ab.add_product(cs, I_aa);
  ab.sub_product(cs, I_bb);
  ab.add_product(cc, I_ab);
  ab.sub_product(ss, I_ab);
  const Vec3<QInertia> row_k = detail::joint_rotate(ax, sc, I.row(ax.k));
  Inertia3 out;
  for (std::size_t c = 0; c < kDims; ++c) {
    out(ax.k, c) = row_k[c];
    out(c, ax.k) = row_k[c];
  }
  out(ax.a, ax.a) = fx::round<QInertia>(aa);
  out(ax.b, ax.b) = fx::round<QInertia>(bb);
  out(ax.a, ax.b) = fx::round<QInertia>(ab);
  out(ax.b, ax.a) = out(ax.a, ax.b);
  return out;
}

// R_parent_joint I R_parent_jointᵀ: a signed permutation of rows and columns (exact), or two
// matrix products.
Inertia3 frame_rotate_inertia(const JointModel& joint, const Inertia3& I) {
  const SignedPermutation& P = joint.R_parent_joint_perm;
  if (!P.valid) {
    return fx::matmul_transposed<QInertia>(fx::matmul<QInertia>(joint.T_parent_joint.R, I),
                                           joint.T_parent_joint.R);
  }
  Inertia3 out;
  for (std::size_t r = 0; r < kDims; ++r) {
    for (std::size_t c = 0; c < kDims; ++c) {
      const QInertia x = I(P.index[r], P.index[c]);
      out(r, c) = P.negative[r] != P.negative[c] ? -x : x;
    }
  }
  return out;
}

// A body's inertia about the child frame's origin, moved to the parent frame across joint i.
template <typename AX>
BodyInertia inertia_in_parent(AX ax, const JointModel& joint, const fx::SinCos& sc,
                              const Vec3<QPos>& p, const BodyInertia& b) {
  BodyInertia out;
  out.mass_kg = b.mass_kg;
  const Vec3<QFirstMoment> c = detail::frame_rotate(joint, detail::joint_rotate(ax, sc, b.h_kg_m));
  for (std::size_t r = 0; r < kDims; ++r) {
    out.h_kg_m[r] = c[r] + detail::product<QFirstMoment>(p[r], b.mass_kg);
  }
  const Inertia3 I_rot =
      frame_rotate_inertia(joint, joint_rotate_inertia(ax, sc, b.I_origin_kg_m2));
  for (std::size_t r = 0; r < kDims; ++r) {
    for (std::size_t col = r; col < kDims; ++col) {
      fx::Accum<kMomentTimesPos> acc;
      acc.add(I_rot(r, col));
      if (r == col) {
        for (std::size_t k = 0; k < kDims; ++k) {
          acc.add_product(out.h_kg_m[k], p[k]);
          acc.add_product(c[k], p[k]);
        }
      }
      acc.sub_product(out.h_kg_m[r], p[col]);
      acc.sub_product(c[col], p[r]);
      out.I_origin_kg_m2(r, col) = fx::round<QInertia>(acc);
      out.I_origin_kg_m2(col, r) = out.I_origin_kg_m2(r, col);
    }
  }
  return out;
}

void add_into(BodyInertia& sum, const BodyInertia& b) {
  sum.mass_kg += b.mass_kg;
  sum.h_kg_m += b.h_kg_m;
  sum.I_origin_kg_m2 += b.I_origin_kg_m2;
}

// I_c S for the joint's motion subspace S = s [e_k; 0] (revolute) or s [0; e_k] (prismatic):
// [I e_k; e_k x h] or [h x e_k; m e_k], with (h x e_k)_a = h_b, (h x e_k)_b = -h_a.
template <typename AX>
Spatial<QInertia> inertia_times_subspace(AX ax, const JointModel& joint, const BodyInertia& b) {
  Spatial<QInertia> F;
  if (detail::is_revolute(joint)) {
    for (std::size_t r = 0; r < kDims; ++r) {
      F.ang[r] = b.I_origin_kg_m2(r, ax.k);
    }
    F.lin[ax.a] = -b.h_kg_m[ax.b];
    F.lin[ax.b] = b.h_kg_m[ax.a];
  } else {
    F.ang[ax.a] = b.h_kg_m[ax.b];
    F.ang[ax.b] = -b.h_kg_m[ax.a];
    F.lin[ax.k] = b.mass_kg;
  }
  if (joint.axis_negative) {
    F.ang = -F.ang;
    F.lin = -F.lin;
  }
  return F;
}

// S_jᵀ F.
QInertia project_on_subspace(const JointModel& joint, const Spatial<QInertia>& F) {
  const std::size_t k = detail::axis_coordinate(joint);
  return detail::along_axis(joint, detail::is_revolute(joint) ? F.ang[k] : F.lin[k]);
}

}  // namespace

void crba(const RobotModel& model, RobotData& data) {
  const std::size_t n = detail::joint_count(model);
  for (std::size_t i = 0; i < n; ++i) {
    const LinkModel& link = model.links[i];
    data.I_composite[i] =
        BodyInertia{fx::convert<QMass>(link.mass_kg), fx::convert<QFirstMoment>(link.h_kg_m),
                    fx::convert<QInertia>(link.I_origin_kg_m2)};
  }
  for (std::size_t k = 1; k < n; ++k) {
    const std::size_t i = n - k;
    const JointModel& joint = model.joints[i];
    detail::visit_axis(joint.axis, [&](auto ax) {
      add_into(data.I_composite[i - 1],
               inertia_in_parent(ax, joint, data.joint_sincos[i], data.T_parent_link[i].p_m,
                                 data.I_composite[i]));
    });
  }
  for (std::size_t i = 0; i < n; ++i) {
    Spatial<QInertia> F = detail::visit_axis(model.joints[i].axis, [&](auto ax) {
      return inertia_times_subspace(ax, model.joints[i], data.I_composite[i]);
    });
    data.M_rigid_kg_m2(i, i) = project_on_subspace(model.joints[i], F);
    for (std::size_t k = 1; k <= i; ++k) {
      const std::size_t j = i - k;
      const JointModel& child = model.joints[j + 1U];
      F = detail::visit_axis(child.axis, [&](auto ax) {
        return detail::force_to_parent(ax, child, data.joint_sincos[j + 1U],
                                       data.T_parent_link[j + 1U].p_m, F);
      });
      data.M_rigid_kg_m2(i, j) = project_on_subspace(model.joints[j], F);
      data.M_rigid_kg_m2(j, i) = data.M_rigid_kg_m2(i, j);
    }
  }
  data.M_kg_m2 = data.M_rigid_kg_m2;
  for (std::size_t i = 0; i < n; ++i) {
    data.M_kg_m2(i, i) += model.drives[i].armature_kg_m2;
  }
}

}  // namespace haptos::robot
