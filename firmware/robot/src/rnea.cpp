// Fixed-point RNEA. Outward: v_i = X_i v_{i-1} + S_i q̇_i, a_i = X_i a_{i-1} + S_i q̈_i +
// v_i x S_i q̇_i, f_i = I_i a_i + v_i x* I_i v_i; inward: τ_i = S_iᵀ f_i, f_{i-1} += X_iᵀ f_i.
// Each coordinate of v and a is one rounding of its exact sum (the joint's own terms enter the
// accumulator of the rotated parent vector); f is two (the I a and v x* I v parts have different
// formats and are rounded apart). Each joint's step is instantiated per axis (joint_frame.hpp).
#include "haptos/robot/rnea.hpp"

#include <array>
#include <cstddef>

#include "haptos/fx/accum.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/fx/accum.hpp"
#include "joint_frame.hpp"
#include "spatial.hpp"

namespace haptos::robot {
namespace {

using detail::JointFrameSum;
using detail::kDims;

// Products of the spatial inertia: mass/inertia times velocity and times acceleration.
constexpr int kInertiaTimesVel = QLinkInertia::kFracBits + QVel::kFracBits;
constexpr int kInertiaTimesAcc = QLinkInertia::kFracBits + QAcc::kFracBits;
constexpr int kVelTimesMomentum = QVel::kFracBits + QMomentum::kFracBits;
static_assert(QLinkMass::kFracBits == QLinkInertia::kFracBits &&
                  QLinkFirstMoment::kFracBits == QLinkInertia::kFracBits,
              "the inertia products share one accumulator format");

template <int kF>
using Sums = std::array<fx::Accum<kF>, kDims>;

// acc += x x y, or acc -= x x y.
template <int kF, int kFx, int kFy>
constexpr void add_cross(Sums<kF>& acc, const Vec3<fx::Q<kFx>>& x, const Vec3<fx::Q<kFy>>& y,
                         bool negate = false) noexcept {
  for (std::size_t r = 0; r < kDims; ++r) {
    const std::size_t s = (r + 1U) % kDims;
    const std::size_t t = (r + 2U) % kDims;
    if (negate) {
      acc[r].sub_product(x[s], y[t]);
      acc[r].add_product(x[t], y[s]);
    } else {
      acc[r].add_product(x[s], y[t]);
      acc[r].sub_product(x[t], y[s]);
    }
  }
}

template <fx::QFormat QOut, int kF>
[[nodiscard]] constexpr Vec3<QOut> rounded(const Sums<kF>& acc) noexcept {
  Vec3<QOut> out;
  for (std::size_t r = 0; r < kDims; ++r) {
    out[r] = fx::round<QOut>(acc[r]);
  }
  return out;
}

// acc += (x x e_k) rate: (x x e_k)_a = x_b, (x x e_k)_b = -x_a, (x x e_k)_k = 0.
template <typename AX, int kF, int kFx, int kFr>
constexpr void add_cross_axis(AX ax, Sums<kF>& acc, const Vec3<fx::Q<kFx>>& x,
                              fx::Q<kFr> rate) noexcept {
  acc[ax.a].add_product(x[ax.b], rate);
  acc[ax.b].sub_product(x[ax.a], rate);
}

struct JointRates {
  QJointVel qd;  // along +e_k (the axis sign applied)
  QJointAcc qdd;
};

// The parent's motion vector in the link's frame, before the joint's own terms:
// Rot_kᵀ R_parent_jointᵀ [ang; lin - p x ang], each coordinate still an exact sum.
template <int kF>
struct MotionInLink {
  JointFrameSum<kF> ang;
  JointFrameSum<kF> lin;
};

template <typename AX, int kF>
MotionInLink<kF> motion_in_link(AX ax, const JointModel& joint, const fx::SinCos& sc,
                                const Vec3<QPos>& p, const Spatial<fx::Q<kF>>& m_parent) {
  const Vec3<fx::Q<kF>> lin = detail::shift_to_child_origin(p, m_parent.ang, m_parent.lin);
  return MotionInLink<kF>{
      JointFrameSum<kF>(ax, sc, detail::frame_rotate_inverse(joint, m_parent.ang)),
      JointFrameSum<kF>(ax, sc, detail::frame_rotate_inverse(joint, lin))};
}

// v_i = X v_parent + S q̇.
template <typename AX>
Spatial<QVel> link_velocity(AX ax, const JointModel& joint, const fx::SinCos& sc,
                            const Vec3<QPos>& p, const Spatial<QVel>& v_parent,
                            const JointRates& rate) {
  MotionInLink<QVel::kFracBits> m = motion_in_link(ax, joint, sc, p, v_parent);
  (detail::is_revolute(joint) ? m.ang : m.lin).acc[ax.k].add(rate.qd);
  return Spatial<QVel>{m.ang.template rounded<QVel>(), m.lin.template rounded<QVel>()};
}

// a_i = X a_parent + S q̈ + v_i x S q̇: for S = [e; 0] the last term is [ω x e; v x e] q̇, for
// S = [0; e] it is [0; ω x e] q̇ (Featherstone eq. 2.31).
template <typename AX>
Spatial<QAcc> link_acceleration(AX ax, const JointModel& joint, const fx::SinCos& sc,
                                const Vec3<QPos>& p, const Spatial<QAcc>& a_parent,
                                const Spatial<QVel>& v, const JointRates& rate,
                                bool with_velocity) {
  MotionInLink<QAcc::kFracBits> m = motion_in_link(ax, joint, sc, p, a_parent);
  const bool revolute = detail::is_revolute(joint);
  (revolute ? m.ang : m.lin).acc[ax.k].add(rate.qdd);
  if (with_velocity) {
    if (revolute) {
      add_cross_axis(ax, m.ang.acc, v.ang, rate.qd);
      add_cross_axis(ax, m.lin.acc, v.lin, rate.qd);
    } else {
      add_cross_axis(ax, m.lin.acc, v.ang, rate.qd);
    }
  }
  return Spatial<QAcc>{m.ang.template rounded<QAcc>(), m.lin.template rounded<QAcc>()};
}

// acc += I m for a motion vector m: [I_o ω + h x v; m v - h x ω] (Featherstone eq. 2.63).
template <int kF, int kFm>
void add_inertia_times(const LinkModel& link, const Spatial<fx::Q<kFm>>& m, Sums<kF>& ang,
                       Sums<kF>& lin) {
  for (std::size_t r = 0; r < kDims; ++r) {
    for (std::size_t c = 0; c < kDims; ++c) {
      ang[r].add_product(link.I_origin_kg_m2(r, c), m.ang[c]);
    }
    lin[r].add_product(link.mass_kg, m.lin[r]);
  }
  add_cross(ang, link.h_kg_m, m.lin);
  add_cross(lin, link.h_kg_m, m.ang, true);
}

// f_i = I a + v x* (I v), v x* h = [ω x h_ang + v x h_lin; ω x h_lin] (Featherstone eq. 2.32).
Spatial<QForce> link_force(const LinkModel& link, const Spatial<QVel>& v, const Spatial<QAcc>& a,
                           bool with_velocity) {
  Sums<kInertiaTimesAcc> ang_ia{};
  Sums<kInertiaTimesAcc> lin_ia{};
  add_inertia_times(link, a, ang_ia, lin_ia);
  Spatial<QForce> f{rounded<QForce>(ang_ia), rounded<QForce>(lin_ia)};
  if (!with_velocity) {
    return f;
  }
  Sums<kInertiaTimesVel> ang_h{};
  Sums<kInertiaTimesVel> lin_h{};
  add_inertia_times(link, v, ang_h, lin_h);
  const Spatial<QMomentum> h{rounded<QMomentum>(ang_h), rounded<QMomentum>(lin_h)};
  Sums<kVelTimesMomentum> ang_vh{};
  Sums<kVelTimesMomentum> lin_vh{};
  add_cross(ang_vh, v.ang, h.ang);
  add_cross(ang_vh, v.lin, h.lin);
  add_cross(lin_vh, v.ang, h.lin);
  f.ang += rounded<QForce>(ang_vh);
  f.lin += rounded<QForce>(lin_vh);
  return f;
}

// The outward step of joint i from its parent's velocity and acceleration.
template <typename AX>
void outward_step(AX ax, const RobotModel& model, RobotData& data, std::size_t i,
                  const DynamicsTerms& terms, const Spatial<QVel>& v_parent,
                  const Spatial<QAcc>& a_parent) {
  const JointModel& joint = model.joints[i];
  const JointRates rate{terms.velocity ? detail::along_axis(joint, data.qd[i]) : QJointVel{},
                        terms.inertial ? detail::along_axis(joint, data.qdd[i]) : QJointAcc{}};
  const fx::SinCos& sc = data.joint_sincos[i];
  const Vec3<QPos>& p = data.T_parent_link[i].p_m;
  data.v_link[i] =
      terms.velocity ? link_velocity(ax, joint, sc, p, v_parent, rate) : Spatial<QVel>{};
  data.a_link[i] =
      link_acceleration(ax, joint, sc, p, a_parent, data.v_link[i], rate, terms.velocity);
  data.f_link[i] = link_force(model.links[i], data.v_link[i], data.a_link[i], terms.velocity);
}

// The inward step of joint i: its torque, and its force passed to the parent.
template <typename AX>
void inward_step(AX ax, const RobotModel& model, RobotData& data, std::size_t i,
                 JointArray<QTorque>& tau_Nm) {
  const JointModel& joint = model.joints[i];
  const Spatial<QForce>& f = data.f_link[i];
  const QForce f_axis = detail::is_revolute(joint) ? f.ang[ax.k] : f.lin[ax.k];
  tau_Nm[i] = fx::convert<QTorque>(detail::along_axis(joint, f_axis));
  if (i > 0) {
    const Spatial<QForce> f_parent =
        detail::force_to_parent(ax, joint, data.joint_sincos[i], data.T_parent_link[i].p_m, f);
    data.f_link[i - 1].ang += f_parent.ang;
    data.f_link[i - 1].lin += f_parent.lin;
  }
}

}  // namespace

void rnea(const RobotModel& model, RobotData& data, const DynamicsTerms& terms,
          JointArray<QTorque>& tau_Nm) {
  const std::size_t n = detail::joint_count(model);
  if (n == 0) {
    return;
  }
  Spatial<QAcc> base_acceleration{};
  if (terms.gravity) {
    base_acceleration.lin = -model.g_base_m_per_s2;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Spatial<QVel> v_parent = i == 0 ? Spatial<QVel>{} : data.v_link[i - 1];
    const Spatial<QAcc> a_parent = i == 0 ? base_acceleration : data.a_link[i - 1];
    detail::visit_axis(model.joints[i].axis, [&](auto ax) {
      outward_step(ax, model, data, i, terms, v_parent, a_parent);
    });
  }
  if (terms.external) {
    const Spatial<QForce> F_tool{
        Vec3<QForce>{{data.F_tool_ext[3], data.F_tool_ext[4], data.F_tool_ext[5]}},
        Vec3<QForce>{{data.F_tool_ext[0], data.F_tool_ext[1], data.F_tool_ext[2]}}};
    const Spatial<QForce> F_last = detail::force_to_parent(model.T_last_tool, F_tool);
    data.f_link[n - 1].ang += F_last.ang;
    data.f_link[n - 1].lin += F_last.lin;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n - 1U - k;
    detail::visit_axis(model.joints[i].axis,
                       [&](auto ax) { inward_step(ax, model, data, i, tau_Nm); });
  }
}

}  // namespace haptos::robot
