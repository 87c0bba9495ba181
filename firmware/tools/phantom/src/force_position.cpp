#include "haptos/tools/phantom/force_position.hpp"

#include "haptos/fx/accum.hpp"

namespace haptos::tools::phantom {
namespace {

using QJTau = fx::Q<24>;    // J_φ·τ, N·m²/rad
using QJJ = fx::Q<28>;      // J_φ·J_φ, m²/rad²
using QRatio = QForce;      // (J_φ·τ) / (J_φ·J_φ), N
constexpr QImpulse kIntegralMax = QImpulse::from_double(kForceIntegralMax_N_s);

QJJ norm_sq_of(const fx::Vec<3, QJac>& J_phi) {
  fx::Accum<2 * QJac::kFracBits> jj;
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    jj.add_product(J_phi[j], J_phi[j]);
  }
  return fx::round<QJJ>(jj);
}

// Q τ = τ − J_φᵀ (J_φ τ) / (J_φ J_φᵀ) with J_φ J_φᵀ > 0 given: a rank-1 update, no 3×3 Q.
JointArray<QTorque> project(const fx::Vec<3, QJac>& J_phi, QJJ norm_sq,
                            const JointArray<QTorque>& tau_Nm) {
  JointArray<QTorque> out = tau_Nm;
  fx::Accum<QJac::kFracBits + QTorque::kFracBits> jt;
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    jt.add_product(J_phi[j], tau_Nm[j]);
  }
  const QRatio normal = fx::div<QRatio>(fx::round<QJTau>(jt), norm_sq);
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    out[j] -= fx::mul<QTorque>(J_phi[j], normal);
  }
  return out;
}

}  // namespace

JointArray<QTorque> tangent_projection(const fx::Vec<3, QJac>& J_phi,
                                       const JointArray<QTorque>& tau_Nm) noexcept {
  const QJJ norm_sq = norm_sq_of(J_phi);
  if (norm_sq.raw <= 0) {
    return tau_Nm;
  }
  return project(J_phi, norm_sq, tau_Nm);
}

ForcePositionTorque force_position_torque(const fx::Vec<3, QJac>& J_phi,
                                          const JointArray<QTorque>& tau_pid_Nm, QForce lambda_N,
                                          QForce lambda_d_N, const ForceGains& gains,
                                          safety::QFraction dt_s, QImpulse& dF_N_s) noexcept {
  ForcePositionTorque out;
  const QJJ norm_sq = norm_sq_of(J_phi);
  if (norm_sq.raw <= 0) {
    return out;
  }
  const QForce d_lambda = lambda_N - lambda_d_N;
  dF_N_s = fx::clamp(dF_N_s + fx::mul<QImpulse>(dt_s, d_lambda), -kIntegralMax, kIntegralMax);
  out.f_n_N = fx::mul<QForce>(gains.k_lambda, d_lambda) + fx::mul<QForce>(gains.k_F_per_s, dF_N_s);
  out.tau_p_Nm = project(J_phi, norm_sq, tau_pid_Nm);
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    out.tau_f_Nm[j] = fx::mul<QTorque>(J_phi[j], out.f_n_N);
  }
  out.ok = true;
  return out;
}

}  // namespace haptos::tools::phantom
