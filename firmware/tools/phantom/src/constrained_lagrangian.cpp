#include "haptos/tools/phantom/constrained_lagrangian.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/robot/mass_inverse.hpp"

namespace haptos::tools::phantom {
namespace {

using QW = fx::Q<20>;  // M⁻¹ J_φᵀ

// Σ_j x_j y_j over the three joints, rounded once.
template <class QOut, int kFa, int kFb>
QOut dot3(const JointArray<fx::Q<kFa>>& x, const JointArray<fx::Q<kFb>>& y) {
  fx::Accum<kFa + kFb> acc;
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    acc.add_product(x[j], y[j]);
  }
  return fx::round<QOut>(acc);
}

}  // namespace

ContactForce constrained_lagrangian(const robot::RobotModel& model, const robot::RobotData& data,
                                    const ConstraintEval& e, const ObjectParams& obj) noexcept {
  ContactForce out;
  JointArray<QJac> J_phi{};
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    J_phi[j] = e.J_phi[j];
  }
  JointArray<QW> w{};
  if (robot::mass_solve(model, data, J_phi, w) != fx::SolveStatus::kOk) {
    return out;
  }
  const QInvMass a = dot3<QInvMass>(J_phi, w);
  if (a.raw <= 0) {
    return out;
  }
  out.m_normal_kg = fx::div<QObjectMass>(QInvMass::one(), a);
  // J_φ M⁻¹ C q̇ = wᵀ (C q̇), m/s².
  const QPhiAcc coriolis = dot3<QPhiAcc>(w, data.tau_velocity_Nm);
  const QPhiAcc device = coriolis - e.Jdot_phi_qd_m_per_s2;
  QForce lambda{};
  if (obj.kind == ObjectKind::kDynamic) {
    const QGainPerS b_over_m = fx::div<QGainPerS>(obj.b_N_s_per_m, obj.m_kg);
    const QGainPerS2 k_over_m = fx::div<QGainPerS2>(obj.k_N_per_m, obj.m_kg);
    const robot::QPos phi_held_m =
        e.phi_m + fx::mul<robot::QPos>(e.phi_dot_m_per_s, obj.lead_s);
    const QPhiAcc object =
        -(fx::mul<QPhiAcc>(b_over_m, e.phi_dot_m_per_s) + fx::mul<QPhiAcc>(k_over_m, phi_held_m));
    lambda = fx::mul<QForce>(out.m_normal_kg, object + device);
  } else {
    const QForce object = -(fx::mul<QForce>(obj.b_N_s_per_m, e.phi_dot_m_per_s) +
                            fx::mul<QForce>(obj.k_N_per_m, e.phi_m));
    lambda = object + fx::mul<QForce>(out.m_normal_kg, device);
  }
  out.lambda_N = lambda;
  out.f_r = fx::mul<QFr>(fx::norm_sq<fx::Q<28>>(e.J_phi), lambda);
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    out.tau_Nm[j] = fx::mul<QTorque>(J_phi[j], lambda);
  }
  out.ok = true;
  return out;
}

}  // namespace haptos::tools::phantom
