#include "haptos/tools/coupling/coupling_law.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/dls.hpp"
#include "haptos/fx/status.hpp"
#include "haptos/robot/mass_inverse.hpp"

namespace haptos::tools::coupling {
namespace {

using robot::QForce;
using robot::QTorque;

constexpr QGamma kRhoHat = QGamma::from_double(kRho);
// The damped solve factors Γ̂ Γ̂ᵀ + ρ² I, whose condition reaches (σ_max / ρ)² = (25 / 0.02)² ≈ 1.6e6
// on the UR5e: above fx's default pivot floor (2^-20, κ <= 1e6), so the floor is 2^-24 (κ up to
// 1.7e7). ρ² I keeps the matrix positive definite whatever Γ̂ does, so a pivot this small is
// still a real one; the solve's relative error grows as κ 2^-29, 3 % at the worst, 1e-3 measured
// (tests/unit/sim/twins/coupling).
constexpr fx::Q30 kDlsPivotMinRel = fx::Q30::from_raw(std::int32_t{1} << 6);
constexpr QWrenchWide kForceMax = QWrenchWide::from_double(kForceMax_N);
constexpr QWrenchWide kMomentMax = QWrenchWide::from_double(kMomentMax_Nm);
constexpr QGain kKpDefault = QGain::from_double(kKp_per_s2);
constexpr QGain kKdDefault = QGain::from_double(kKd_per_s);
constexpr std::int32_t kErrorScale = 2;  // e_o = 2 ε (eq. 3.27)

// max D / min D of the factor's pivots (equilibrated Γ, Q30 raws > 0): a lower bound on κ(S)
// that grows as 1/σ_min near a rank loss.
std::int32_t pivot_ratio(const fx::LdltFactor<kCartesianDim>& f) noexcept {
  std::int64_t d_max = 0;
  std::int64_t d_min = fx::Q30::max().raw;
  for (std::size_t i = 0; i < kCartesianDim; ++i) {
    const std::int64_t d = f.c(i, i).raw;
    d_max = d > d_max ? d : d_max;
    d_min = d < d_min ? d : d_min;
  }
  if (d_min <= 0) {
    return fx::Q30::max().raw;
  }
  const std::int64_t ratio = d_max / d_min;
  return ratio > fx::Q30::max().raw ? fx::Q30::max().raw : static_cast<std::int32_t>(ratio);
}

}  // namespace

CouplingGains default_gains() noexcept {
  CouplingGains g;
  g.kp_per_s2.fill(kKpDefault);
  g.kd_per_s.fill(kKdDefault);
  return g;
}

void arm_terms(const robot::RobotModel& model, const robot::RobotData& data,
               const JointArray<QTorque>& tau_ext_Nm, fx::Q<30> velocity_scale,
               const JointArray<robot::QDamping>& mu, ArmTerms& out) noexcept {
  // W J: the moment rows times L (an exact shift but for the rounding of the dropped bits).
  robot::Jacobian wj = data.J_base_tool;
  for (std::size_t r = kLinearRows; r < kCartesianDim; ++r) {
    for (std::size_t j = 0; j < kMaxJoints; ++j) {
      wj(r, j) = fx::ldexp(wj(r, j), kRotationLengthLog2);
    }
  }
  // X̂ = B⁻¹ (W J)ᵀ, one column per constraint direction: column c solves B x = (row c of W J).
  for (std::size_t c = 0; c < kCartesianDim; ++c) {
    JointArray<robot::QJac> jt_col{};
    for (std::size_t j = 0; j < kMaxJoints; ++j) {
      jt_col[j] = wj(c, j);
    }
    JointArray<QMinvJt> x{};
    static_cast<void>(robot::mass_solve(model, data, jt_col, x));
    for (std::size_t j = 0; j < kMaxJoints; ++j) {
      out.minv_jt(j, c) = x[j];
    }
  }
  // Γ_i = W J X̂ = W J B⁻¹ (W J)ᵀ is symmetric: its lower triangle (21 of 36 dot products), each
  // rounded once as matmul does, mirrored. The triangles differ only by the rounding of X̂; the
  // mirror makes Γ̂ exactly symmetric, as the LDLᵀ (which reads the lower triangle) and the damped
  // solve's Γ̂ Γ̂ᵀ = Γ̂² take it.
  for (std::size_t r = 0; r < kCartesianDim; ++r) {
    for (std::size_t c = 0; c <= r; ++c) {
      fx::Accum<robot::QJac::kFracBits + QMinvJt::kFracBits> acc;
      for (std::size_t k = 0; k < kMaxJoints; ++k) {
        acc.add_product(wj(r, k), out.minv_jt(k, c));
      }
      out.gamma(r, c) = fx::round<QGamma>(acc);
      out.gamma(c, r) = out.gamma(r, c);
    }
  }

  // w = s C q̇ + μ q̇ - τ_ext (τ_ext = Jᵀ h plus joint-space external torques); then
  // Â = W J B⁻¹ w - W J̇ q̇ = X̂ᵀ w - W J̇ q̇ (eq. 3.34; B is symmetric, so no second solve).
  fx::Vec<kMaxJoints, QTorque> w;
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= model.n_joints) {
      break;
    }
    w[j] = fx::mul<QTorque>(velocity_scale, data.tau_velocity_Nm[j]) +
           fx::mul<QTorque>(mu[j], data.qd[j]) - tau_ext_Nm[j];
  }
  out.a = fx::matvec_transposed<QCartAcc>(out.minv_jt, w);
  for (std::size_t r = 0; r < kCartesianDim; ++r) {
    const int shift = QCartAcc::kFracBits - robot::QAcc::kFracBits +
                      (r < kLinearRows ? 0 : kRotationLengthLog2);
    out.a[r] -= QCartAcc::from_raw(
        fx::detail::scale_pow2_sat(data.Jdot_qd_base_tool[r].raw, shift));
  }
}

CouplingOffsets offsets_from(const robot::Pose& T1, const robot::Pose& T2) noexcept {
  CouplingOffsets o;
  o.dp_base_m = T2.p_m - T1.p_m;
  o.dR = fx::compose(fx::inverse(T1.R), T2.R);
  return o;
}

fx::Vec<kCartesianDim, QError> constraint_error(const robot::Pose& T1, const robot::Pose& T2,
                                                const CouplingOffsets& o) noexcept {
  fx::Vec<kCartesianDim, QError> e;
  const robot::Vec3<robot::QPos> ep = T2.p_m - (T1.p_m + o.dp_base_m);
  // R_e = R2 (R1 ΔR)ᵀ, whose quaternion is Q2 ⊗ Q_d⁻¹ with Q_d = quat(R1 ΔR): the error of
  // robot::rotation_error(Q2, Q_d) (eq. 3.27). Formed as a matrix, it takes one conversion (one
  // square root) instead of two and a quaternion product; to_quaternion's η >= 0 is the short way.
  const fx::Rot3 r_e = fx::matmul_transposed<fx::Q30>(T2.R, fx::compose(T1.R, o.dR));
  const fx::Quat q_e = fx::to_quaternion(r_e);
  const fx::Vec3_Q30 eps{q_e.x, q_e.y, q_e.z};
  for (std::size_t r = 0; r < kLinearRows; ++r) {
    e[r] = fx::convert<QError>(ep[r]);
    e[kLinearRows + r] = fx::mul_int(fx::convert<QError>(eps[r]), kErrorScale);
  }
  return e;
}

fx::Vec<kCartesianDim, robot::QVel> constraint_rate(const robot::RobotData& arm1,
                                                    const robot::RobotData& arm2) noexcept {
  fx::Vec<kMaxJoints, robot::QJointVel> qd1;
  fx::Vec<kMaxJoints, robot::QJointVel> qd2;
  qd1.e = arm1.qd;
  qd2.e = arm2.qd;
  return fx::matvec<robot::QVel>(arm2.J_base_tool, qd2) -
         fx::matvec<robot::QVel>(arm1.J_base_tool, qd1);
}

CouplingSolution solve_coupling(const ArmTerms& arm1, const ArmTerms& arm2,
                                const fx::Vec<kCartesianDim, QError>& e,
                                const fx::Vec<kCartesianDim, robot::QVel>& ydot,
                                const CouplingGains& gains) noexcept {
  const GammaMat gamma_hat = arm1.gamma + arm2.gamma;
  // b̂ = Â2 - Â1 - W (Kd ẏ + Kp e).
  CartVec b_hat = arm2.a - arm1.a;
  for (std::size_t r = 0; r < kCartesianDim; ++r) {
    const QCartAcc pd = fx::mul<QCartAcc>(gains.kd_per_s[r], ydot[r]) +
                        fx::mul<QCartAcc>(gains.kp_per_s2[r], e[r]);
    b_hat[r] -= r < kLinearRows ? pd : fx::ldexp(pd, kRotationLengthLog2);
  }

  CouplingSolution s;
  // The condition estimate only: a factorisation that fails is no fault (the damped solve does
  // not need it), so the kSingular flag it raised is withdrawn; every flag raised before stays.
  const fx::Status before = fx::sticky();
  fx::LdltFactor<kCartesianDim> factor;
  if (fx::ldlt_factor(gamma_hat, factor) == fx::SolveStatus::kOk) {
    s.cond_estimate = pivot_ratio(factor);
  } else {
    fx::clear_sticky();
    fx::detail::raise(before);
    s.cond_estimate = fx::Q30::max().raw;
  }
  fx::Vec<kCartesianDim, QWrenchWide> u_hat;
  static_cast<void>(fx::dls_solve(gamma_hat, b_hat, kRhoHat, u_hat, kDlsPivotMinRel));
  for (std::size_t r = 0; r < kCartesianDim; ++r) {
    // u = W û, clipped.
    const bool linear = r < kLinearRows;
    const QWrenchWide u_r = linear ? u_hat[r] : fx::ldexp(u_hat[r], kRotationLengthLog2);
    const QWrenchWide limit = linear ? kForceMax : kMomentMax;
    const QWrenchWide clipped = fx::clamp(u_r, -limit, limit);
    s.clipped = s.clipped || clipped != u_r;
    s.u[r] = fx::convert<QForce>(clipped);
  }
  return s;
}

void constraint_torque(const robot::RobotModel& model, const robot::Jacobian& J,
                       const robot::Wrench& u, bool negate,
                       JointArray<QTorque>& tau_Nm) noexcept {
  const fx::Vec<kMaxJoints, QTorque> t = fx::matvec_transposed<QTorque>(J, u);
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= model.n_joints) {
      break;
    }
    tau_Nm[j] = negate ? -t[j] : t[j];
  }
}

}  // namespace haptos::tools::coupling
