#include "haptos/tools/phantom/surface.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/sqrt.hpp"
#include "haptos/fx/trig.hpp"

namespace haptos::tools::phantom {
namespace {

constexpr std::size_t kAxes = 3;
constexpr std::int32_t kMilli = 1'000;
constexpr std::int32_t kMicro = 1'000'000;
constexpr fx::Q<28> kTwoPi = fx::Q<28>::from_double(6.283185307179586);
using QSpeed = fx::Q<28>;
using QViscous = fx::Q<16>;

QTurns per_step(std::int32_t mHz, std::uint32_t rate_Hz) {
  // f T in turns: mHz / (1000 rate).
  return fx::div<QTurns>(fx::Q<0>::from_raw(mHz),
                         fx::Q<0>::from_raw(kMilli * static_cast<std::int32_t>(rate_Hz)));
}

QTurns wrap(QTurns t) {
  return t >= QTurns::one() ? t - QTurns::one() : t;
}

fx::Q<30> sin_turns(QTurns t) {
  return fx::sin(fx::mul<fx::Q<28>>(kTwoPi, t));
}

}  // namespace

SurfaceParams surface_params(const SurfacePreset& p, std::int32_t mu_ppm, RoughnessLoad load,
                             std::uint32_t rate_Hz) noexcept {
  SurfaceParams s;
  const std::uint32_t rate = rate_Hz == 0U ? 1U : rate_Hz;
  s.amp_Nm = fx::div<QTorque>(fx::Q<0>::from_raw(p.amp_mNm), fx::Q<0>::from_raw(kMilli));
  s.f_turns_per_step = per_step(p.f_mHz, rate);
  s.mu =
      fx::div<QMu>(fx::Q<0>::from_raw(mu_ppm < 0 ? p.mu_ppm : mu_ppm), fx::Q<0>::from_raw(kMicro));
  s.R_N = fx::div<QForce>(fx::Q<0>::from_raw(p.R_mN), fx::Q<0>::from_raw(kMilli));
  s.fR_turns_per_step = per_step(p.fR_mHz, rate);
  s.load = load;
  return s;
}

void advance(const SurfaceParams& s, SurfacePhase& phase) noexcept {
  phase.texture = wrap(phase.texture + s.f_turns_per_step);
  phase.roughness = wrap(phase.roughness + s.fR_turns_per_step);
}

SurfaceTorque surface_torque(const SurfaceParams& s, const SurfacePhase& phase,
                             const ConstraintEval& e, const robot::RobotData& data,
                             QForce lambda_N) noexcept {
  SurfaceTorque out;
  const QJac grad_norm = fx::sqrt(fx::norm_sq<QJac>(e.J_phi));
  // Texture: Amp (sin 2πft + 1) along J_φᵀ / |J_φ| (003 eq. 14).
  // Amp sin + Amp: sin + 1 would reach 2, the edge of Q30.
  out.texture_Nm = fx::mul<QTorque>(s.amp_Nm, sin_turns(phase.texture)) + s.amp_Nm;
  // Roughness load: eq. 19 in the seed's joint coordinates, or the normal force.
  if (s.load == RoughnessLoad::kScripted) {
    const QJac seed_q2 = e.J_phi[1] - e.J_phi[2];  // ∂φ/∂q2 at fixed absolute q3
    const QJac seed_norm =
        fx::sqrt(fx::mul<QJac>(e.J_phi[0], e.J_phi[0]) + fx::mul<QJac>(seed_q2, seed_q2) +
                 fx::mul<QJac>(e.J_phi[2], e.J_phi[2]));
    // The direction cosine of (J_φ,1, J_φ,3) in J_φ, from the normalised components (Q30): the
    // squares of small Q28 entries would lose their relative precision.
    fx::Q<30> cosine = fx::Q<30>::zero();
    if (seed_norm.raw != 0) {
      const fx::Q<30> c1 = fx::div<fx::Q<30>>(e.J_phi[0], seed_norm);
      const fx::Q<30> c3 = fx::div<fx::Q<30>>(e.J_phi[2], seed_norm);
      cosine = fx::sqrt(fx::mul<fx::Q<30>>(c1, c1) + fx::mul<fx::Q<30>>(c3, c3));
    }
    out.load_N =
        fx::abs(fx::mul<QForce>(fx::mul<QForce>(s.R_N, sin_turns(phase.roughness)), cosine));
  } else {
    out.load_N = fx::max(lambda_N, QForce::zero());
  }
  const QViscous c = fx::mul<QViscous>(s.mu, out.load_N);
  // Ẋ_t = (1 − n nᵀ) J q̇ and f_T = −c Ẋ_t.
  fx::Vec<3, QSpeed> v;
  for (std::size_t a = 0; a < kAxes; ++a) {
    fx::Accum<QJac::kFracBits + QJointVel::kFracBits> acc;
    for (std::size_t j = 0; j < kPhantomJoints; ++j) {
      acc.add_product(data.J_base_tool(a, j), data.qd[j]);
    }
    v[a] = fx::round<QSpeed>(acc);
  }
  const QSpeed v_n = fx::dot<QSpeed>(e.n_base, v);
  fx::Vec<3, QForce> f_t;
  for (std::size_t a = 0; a < kAxes; ++a) {
    const QSpeed v_t = v[a] - fx::mul<QSpeed>(e.n_base[a], v_n);
    f_t[a] = -fx::mul<QForce>(c, v_t);
  }
  // |f_T| correctly rounded (fx::norm): sqrt(norm_sq<QForce>) squares in QForce, whose 1.9e-6 N²
  // step zeroes every |f_T| under 1 mN — Table 1's μ = 0.015 gives tenths of a mN (session 6).
  out.tangential_N = fx::norm(f_t);
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    fx::Accum<QJac::kFracBits + QForce::kFracBits> acc;
    for (std::size_t a = 0; a < kAxes; ++a) {
      acc.add_product(data.J_base_tool(a, j), f_t[a]);
    }
    const QTorque texture =
        grad_norm.raw == 0
            ? QTorque::zero()
            : fx::mul<QTorque>(out.texture_Nm, fx::div<fx::Q<30>>(e.J_phi[j], grad_norm));
    out.tau_Nm[j] = fx::round<QTorque>(acc) + texture;
  }
  return out;
}

}  // namespace haptos::tools::phantom
