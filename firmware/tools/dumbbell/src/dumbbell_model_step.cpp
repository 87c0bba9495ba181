// The dumbbell's dynamics in fixed point, one servo period per call: free flight, one wheel on the
// plane, rolling, the impacts between them and the workspace box. The equations, the integrator
// and the formats: dumbbell_model.hpp; the double twin (sim/twins/dumbbell) does the same steps.
#include <cstddef>
#include <cstdint>

#include "haptos/fx/accum.hpp"
#include "haptos/fx/trig.hpp"
#include "haptos/tools/dumbbell/dumbbell_model.hpp"

namespace haptos::tools::dumbbell {
namespace {

using robot::QPos;
using QCoef = fx::Q<28>;  // R/L and R/2 style coefficients (m or 1), ±8
using QMomentWide =
    fx::Q<24>;               // moments inside a step, N·m: ±128, 6.0e-8 (the ATI's range is 11.3)
using QRollAcc = fx::Q<20>;  // rolling accelerations and their coefficients: ±2048, 9.5e-7

// A wheel in contact stays in contact while its lowest point is within 1 µm of the plane (a step's
// rotation lifts the contact point by O(h²)); 268 LSB of Q28.
constexpr QPos kTouch = QPos::from_raw(268);
constexpr std::size_t kAxes = 3;
constexpr std::size_t kWheels = 2;
using detail::accumulate;
using detail::fine_product;
using detail::kick_fine;
using detail::kResEuler;
using detail::kResOmega;
using detail::kResPos;
using detail::kResSpin;
using detail::kResVel;
using detail::kResWheel;
using detail::wrap;

QPos wheel_offset(const DumbbellParams& p, std::size_t k) {
  return (k == 0 ? p.half_length_m : -p.half_length_m) - p.e_m;
}

void lock_wheels(const DumbbellParams& p, DumbbellState& s) {
  if (!p.wheels_free) {
    s.wheel_spin_rad_per_s = {s.omega_D_rad_per_s[0], s.omega_D_rad_per_s[0]};
  }
}

QMomentum axial_momentum(const DumbbellParams& p, const DumbbellState& s) {
  return fx::mul<QMomentum>(p.I1_shaft, s.omega_D_rad_per_s[0]) +
         fx::mul<QMomentum>(p.I1_wheel[0], s.wheel_spin_rad_per_s[0]) +
         fx::mul<QMomentum>(p.I1_wheel[1], s.wheel_spin_rad_per_s[1]);
}

// ∂Ω/∂u7 = -R/L, ∂Ω/∂u8 = +R/L.
QCoef omega_coef(const DumbbellParams& p, std::size_t k) {
  return k == 0 ? -p.wheel_over_length : p.wheel_over_length;
}

struct RollingRates {
  QLinVel V;      // midpoint speed along f
  QAngVel Omega;  // yaw rate
};

RollingRates rolling_rates(const DumbbellParams& p, const DumbbellState& s) {
  if (!p.wheels_free) {
    return {-fx::mul<QLinVel>(p.wheel_radius_m, s.omega_D_rad_per_s[0]), QAngVel{}};
  }
  const QPos half_R = fx::ldexp(p.wheel_radius_m, -1);
  fx::Accum<QPos::kFracBits + QAngVel::kFracBits> v;
  fx::Accum<QCoef::kFracBits + QAngVel::kFracBits> w;
  for (std::size_t k = 0; k < kWheels; ++k) {
    v.sub_product(half_R, s.wheel_spin_rad_per_s[k]);
    w.add_product(omega_coef(p, k), s.wheel_spin_rad_per_s[k]);
  }
  return {fx::round<QLinVel>(v), fx::round<QAngVel>(w)};
}

// Every speed from the rolling speeds at the current angles (β = 0: n_D = (0, sγ, cγ)).
void set_rolling_velocities(const DumbbellParams& p, DumbbellState& s) {
  lock_wheels(p, s);
  const RollingRates r = rolling_rates(p, s);
  const fx::SinCos a = fx::sincos(s.euler_rad[0]);
  const fx::SinCos g = fx::sincos(s.euler_rad[2]);
  s.omega_D_rad_per_s[1] = fx::mul<QAngVel>(r.Omega, g.sin);
  s.omega_D_rad_per_s[2] = fx::mul<QAngVel>(r.Omega, g.cos);
  const QLinVel v_cm = r.V + fx::mul<QLinVel>(p.e_m, r.Omega);
  s.v_cm_m_per_s[0] = -fx::mul<QLinVel>(v_cm, a.sin);
  s.v_cm_m_per_s[1] = fx::mul<QLinVel>(v_cm, a.cos);
  s.v_cm_m_per_s[2] = QLinVel{};
}

// CM speed per rolling speed: ∂(V + e Ω)/∂u_k = -R/2 + e ∂Ω/∂u_k.
QCoef cm_coef(const DumbbellParams& p, std::size_t k) {
  return -fx::ldexp(p.wheel_radius_m, -1) + fx::mul<QCoef>(p.e_m, omega_coef(p, k));
}

// The plastic, sticking impact into rolling: the generalised momenta Bᵀ M u of the rolling speeds
// are conserved (the impulses act at the contact points only, on the contact line).
void impact_into_rolling(const DumbbellParams& p, DumbbellState& s) {
  s.euler_rad[1] = QAngle{};
  s.p_cm_m[2] = p.surface_z_m + p.wheel_radius_m;
  const fx::SinCos a = fx::sincos(s.euler_rad[0]);
  const fx::SinCos g = fx::sincos(s.euler_rad[2]);
  fx::Accum<fx::Q30::kFracBits + QAngVel::kFracBits> wn;
  wn.add_product(g.sin, s.omega_D_rad_per_s[1]);
  wn.add_product(g.cos, s.omega_D_rad_per_s[2]);
  const QAngVel omega_n = fx::round<QAngVel>(wn);
  fx::Accum<fx::Q30::kFracBits + QLinVel::kFracBits> vf;
  vf.sub_product(a.sin, s.v_cm_m_per_s[0]);
  vf.add_product(a.cos, s.v_cm_m_per_s[1]);
  const QLinVel v_f = fx::round<QLinVel>(vf);
  if (p.wheels_free) {
    fx::Vec<2, QMomentum> mom;
    for (std::size_t k = 0; k < kWheels; ++k) {
      const QMomentum m_c = fx::mul<QMomentum>(p.m_kg, cm_coef(p, k));    // kg·m
      const QMomentum It_c = fx::mul<QMomentum>(p.It, omega_coef(p, k));  // kg·m²
      mom[k] = fx::mul<QMomentum>(p.I1_wheel[k], s.wheel_spin_rad_per_s[k]) +
               fx::mul<QMomentum>(m_c, v_f) + fx::mul<QMomentum>(It_c, omega_n);
    }
    const fx::Vec<2, QAngVel> w = fx::matvec<QAngVel>(p.Mr_inv, mom);
    s.wheel_spin_rad_per_s = {w[0], w[1]};
  } else {
    const QMomentum m_R = fx::mul<QMomentum>(p.m_kg, p.wheel_radius_m);
    const QMomentum mom =
        fx::mul<QMomentum>(p.I1_locked, s.omega_D_rad_per_s[0]) - fx::mul<QMomentum>(m_R, v_f);
    s.omega_D_rad_per_s[0] = fx::mul<QAngVel>(p.Mr_inv(0, 0), mom);
  }
  s.contact = DumbbellContact::kRolling;
  set_rolling_velocities(p, s);
}

// The plane's push on each wheel while rolling: vertical balance, and the moment balance about f
// through the CM with the lateral friction T = -m V_cm Ω - F·a and the gyroscopic Hx Ω.
std::array<QForceN, 2> rolling_normal_forces(const DumbbellParams& p, const DumbbellState& s,
                                             const DumbbellWrench& w, const fx::Vec<3, fx::Q30>& a,
                                             const fx::Vec<3, fx::Q30>& f) {
  const RollingRates r = rolling_rates(p, s);
  const QLinVel v_cm = r.V + fx::mul<QLinVel>(p.e_m, r.Omega);
  const QForceN f_z = w.f_N[2];
  const QForceN S = fx::mul<QForceN>(p.m_kg, p.gravity_m_per_s2) - f_z;
  const QForceN t_lat =
      -fx::mul<QForceN>(fx::mul<QMomentum>(p.m_kg, v_cm), r.Omega) - fx::dot<QForceN>(w.f_N, a);
  const QMomentNm K = fx::mul<QMomentNm>(axial_momentum(p, s), r.Omega) +
                      fx::mul<QMomentNm>(p.wheel_radius_m, t_lat) - fx::dot<QMomentNm>(w.m_Nm, f) -
                      fx::mul<QMomentNm>(p.e_m, f_z);
  const QMomentNm lever = fx::mul<QMomentNm>(p.half_length_m + p.e_m, S) - K;
  const QForceN n1 = fx::div<QForceN>(lever, fx::ldexp(p.half_length_m, 1));
  return {n1, S - n1};
}

void set_accel(const DumbbellTwist& before, const DumbbellTwist& after, QSeconds h,
               DumbbellState& s) {
  for (std::size_t i = 0; i < kAxes; ++i) {
    s.a_handle_m_per_s2[i] = fx::div<QAccel>(after.v_m_per_s[i] - before.v_m_per_s[i], h);
    s.alpha_rad_per_s2[i] = fx::div<QAccel>(after.w_rad_per_s[i] - before.w_rad_per_s[i], h);
  }
}

void rolling_substep(const DumbbellParams& p, const DumbbellWrench& w, QSeconds h,
                     DumbbellState& s) {
  const fx::SinCos yaw = fx::sincos(s.euler_rad[0]);
  const fx::Vec<3, fx::Q30> a{{yaw.cos, yaw.sin, fx::Q30{}}};
  // The moment on the shaft (Q24 N·m, so that its rounding stays below the speeds' LSB after the
  // division by the shaft's small I1D), the generalised forces Q_r (Q24 N·m, each one rounding of
  // its exact sum: Q_k = -R/2 (F·f) + ∂Ω/∂u_k M_z, or M·a - R (F·f) for locked wheels) and the
  // rolling accelerations ẇ = M_r⁻¹ Q_r (Q20 rad/s²).
  const QMomentWide m_a = fx::dot<QMomentWide>(w.m_Nm, a);
  const DumbbellTwist before = dumbbell_handle_twist(p, s);
  const QPos lever = p.wheels_free ? fx::ldexp(p.wheel_radius_m, -1) : p.wheel_radius_m;
  // -lever (F·f) = lever (sα F_x - cα F_y), products in Q28 · Q16 = Q44.
  const QCoef lever_x = fx::mul<QCoef>(lever, yaw.sin);
  const QCoef lever_y = fx::mul<QCoef>(lever, yaw.cos);
  const auto generalised_force = [&](QCoef moment_coef_x, QCoef moment_coef_y, QCoef coef_z) {
    fx::Accum<QCoef::kFracBits + QForceN::kFracBits> acc;
    acc.add_product(lever_x, w.f_N[0]);
    acc.sub_product(lever_y, w.f_N[1]);
    acc.add_product(moment_coef_x, w.m_Nm[0]);
    acc.add_product(moment_coef_y, w.m_Nm[1]);
    acc.add_product(coef_z, w.m_Nm[2]);
    return fx::round<QMomentWide>(acc);
  };
  if (p.wheels_free) {
    fx::Vec<2, QMomentWide> Q;
    for (std::size_t k = 0; k < kWheels; ++k) {
      Q[k] = generalised_force(QCoef{}, QCoef{}, omega_coef(p, k));
    }
    const fx::Vec<2, QRollAcc> w_dot = fx::matvec<QRollAcc>(p.Mr_inv, Q);
    for (std::size_t k = 0; k < kWheels; ++k) {
      accumulate(s.wheel_spin_rad_per_s[k], s.residual[kResSpin + k],
                 fine_product<QAngVel::kFracBits>(w_dot[k], h));
    }
    accumulate(s.omega_D_rad_per_s[0], s.residual[kResOmega],
               kick_fine<QAngVel>(m_a, h, p.I1_shaft));
  } else {
    const QMomentWide Q =
        generalised_force(fx::convert<QCoef>(a[0]), fx::convert<QCoef>(a[1]), QCoef{});
    accumulate(s.omega_D_rad_per_s[0], s.residual[kResOmega],
               fine_product<QAngVel::kFracBits>(fx::mul<QRollAcc>(p.Mr_inv(0, 0), Q), h));
  }
  set_rolling_velocities(p, s);
  // Coordinates from the updated speeds; the midpoint moves along f at the step's mean yaw.
  const RollingRates r = rolling_rates(p, s);
  const QAngle d_alpha = fx::mul<QAngle>(r.Omega, h);
  const fx::SinCos yaw_mid = fx::sincos(s.euler_rad[0] + fx::ldexp(d_alpha, -1));
  const QLinVel v_mid[2] = {-fx::mul<QLinVel>(r.V, yaw_mid.sin),
                            fx::mul<QLinVel>(r.V, yaw_mid.cos)};
  accumulate(s.euler_rad[0], s.residual[kResEuler], fine_product<QAngle::kFracBits>(r.Omega, h));
  s.euler_rad[0] = wrap(s.euler_rad[0]);
  accumulate(s.euler_rad[2], s.residual[kResEuler + 2],
             fine_product<QAngle::kFracBits>(s.omega_D_rad_per_s[0], h));
  s.euler_rad[2] = wrap(s.euler_rad[2]);
  const fx::SinCos yaw_next = fx::sincos(s.euler_rad[0]);
  // The CM follows the midpoint and the turn of its offset e a.
  s.p_cm_m[0] += fx::mul<QPos>(p.e_m, yaw_next.cos - yaw.cos);
  s.p_cm_m[1] += fx::mul<QPos>(p.e_m, yaw_next.sin - yaw.sin);
  for (std::size_t i = 0; i < 2; ++i) {
    accumulate(s.p_cm_m[i], s.residual[kResPos + i], fine_product<QPos::kFracBits>(v_mid[i], h));
  }
  s.p_cm_m[2] = p.surface_z_m + p.wheel_radius_m;
  for (std::size_t k = 0; k < kWheels; ++k) {
    accumulate(
        s.wheel_rad[k], s.residual[kResWheel + k],
        fine_product<QAngle::kFracBits>(s.wheel_spin_rad_per_s[k] - s.omega_D_rad_per_s[0], h));
    s.wheel_rad[k] = wrap(s.wheel_rad[k]);
  }
  set_rolling_velocities(p, s);  // the speeds at the updated configuration: u = B(q) (u1, u7, u8)
  // Over the whole step, so that the turn of f (the centripetal V Ω) is in it.
  set_accel(before, dumbbell_handle_twist(p, s), h, s);
  // Box walls on the plane: a face stops the rolling (plastic impact, V_cm → 0 in the M_r metric).
  bool hit = false;
  for (std::size_t i = 0; i < 2; ++i) {
    const QPos d = s.p_cm_m[i] - s.box_centre_m[i];
    if (fx::abs(d) > p.box_half_m) {
      s.p_cm_m[i] = s.box_centre_m[i] + (d.raw < 0 ? -p.box_half_m : p.box_half_m);
      hit = hit || (s.v_cm_m_per_s[i].raw > 0) == (d.raw > 0);
    }
  }
  if (hit) {
    if (p.wheels_free) {
      fx::Vec<2, QCoef> c{{cm_coef(p, 0), cm_coef(p, 1)}};
      const fx::Vec<2, QInvInertia> Mc = fx::matvec<QInvInertia>(p.Mr_inv, c);  // 1/(kg·m)
      const QInvInertia cMc = fx::dot<QInvInertia>(c, Mc);                      // 1/kg
      fx::Vec<2, QAngVel> u{{s.wheel_spin_rad_per_s[0], s.wheel_spin_rad_per_s[1]}};
      const QMomentum mom = fx::div<QMomentum>(fx::dot<QLinVel>(c, u), cMc);
      for (std::size_t k = 0; k < kWheels; ++k) {
        s.wheel_spin_rad_per_s[k] -= fx::mul<QAngVel>(Mc[k], mom);
      }
    } else {
      s.omega_D_rad_per_s[0] = QAngVel{};
    }
    set_rolling_velocities(p, s);
  }
}

// Free-flight speeds over h: Strang splitting, half kick / exact force-free motion / half kick.
void free_speeds(const DumbbellParams& p, const DumbbellWrench& w, QSeconds h, const fx::Rot3& R,
                 DumbbellState& s) {
  // The moment about the CM, M - e (a × F), and in D, in Q24 N·m (see kick_fine).
  const fx::Vec<3, fx::Q30> a = R.col(0);
  const fx::Vec<3, fx::Q<20>> a_x_f = fx::cross<fx::Q<20>>(a, w.f_N);
  fx::Vec<3, QMomentWide> m_cm;
  for (std::size_t i = 0; i < kAxes; ++i) {
    m_cm[i] = fx::convert<QMomentWide>(w.m_Nm[i]) - fx::mul<QMomentWide>(p.e_m, a_x_f[i]);
  }
  const fx::Vec<3, QMomentWide> m_D = fx::rotate_inverse(R, m_cm);
  fx::Vec<3, QForceN> force = w.f_N;
  force[2] -= fx::mul<QForceN>(p.m_kg, p.gravity_m_per_s2);
  const QInertiaKgm2 I1 = p.wheels_free ? p.I1_shaft : p.I1_locked;
  const QInertiaKgm2 inertia[kAxes] = {I1, p.It, p.It};
  const auto kick = [&](QSeconds t) {
    for (std::size_t i = 0; i < kAxes; ++i) {
      accumulate(s.omega_D_rad_per_s[i], s.residual[kResOmega + i],
                 kick_fine<QAngVel>(m_D[i], t, inertia[i]));
      accumulate(s.v_cm_m_per_s[i], s.residual[kResVel + i],
                 kick_fine<QLinVel>(force[i], t, p.m_kg));
    }
    lock_wheels(p, s);
  };
  const QSeconds first_half = fx::ldexp(h, -1);
  kick(first_half);
  // (u2, u3) rotate at Λ = (Hx - It u1) / It (eq. 3.68–3.69 with I2 = I3).
  const QMomentum excess = axial_momentum(p, s) - fx::mul<QMomentum>(p.It, s.omega_D_rad_per_s[0]);
  const QAngVel lambda = fx::div<QAngVel>(excess, p.It);
  const fx::SinCos turn = fx::sincos(fx::mul<QAngle>(lambda, h));
  const QAngVel u2 = s.omega_D_rad_per_s[1];
  const QAngVel u3 = s.omega_D_rad_per_s[2];
  fx::Accum<fx::Q30::kFracBits + QAngVel::kFracBits> n2;
  n2.add_product(turn.cos, u2);
  n2.sub_product(turn.sin, u3);
  fx::Accum<fx::Q30::kFracBits + QAngVel::kFracBits> n3;
  n3.add_product(turn.sin, u2);
  n3.add_product(turn.cos, u3);
  s.omega_D_rad_per_s[1] = fx::round<QAngVel>(n2);
  s.omega_D_rad_per_s[2] = fx::round<QAngVel>(n3);
  kick(h - first_half);
}

// A plastic normal impulse on wheel k when its lowest point approaches the plane: with
// hc = offset_k cβ - R sβ, the contact's normal speed is v_z + hc (-cγ u2 + sγ u3); the impulse
// λ = -v_n m It / D, D = It + m hc², changes v_z by -v_n It/D and (u2, u3) by -v_n m hc/D (-cγ,
// sγ). Returns λ, N·s (>= 0).
QImpulse normal_impulse(const DumbbellParams& p, DumbbellState& s, std::size_t k) {
  const fx::SinCos b = fx::sincos(s.euler_rad[1]);
  const fx::SinCos g = fx::sincos(s.euler_rad[2]);
  const QPos hc = fx::mul<QPos>(wheel_offset(p, k), b.cos) - fx::mul<QPos>(p.wheel_radius_m, b.sin);
  fx::Accum<fx::Q30::kFracBits + QAngVel::kFracBits> wd;
  wd.sub_product(g.cos, s.omega_D_rad_per_s[1]);
  wd.add_product(g.sin, s.omega_D_rad_per_s[2]);
  const QLinVel vn = s.v_cm_m_per_s[2] + fx::mul<QLinVel>(hc, fx::round<QAngVel>(wd));
  if (vn.raw >= 0) {
    return QImpulse{};
  }
  using QWide = fx::Q<24>;  // D and m hc: kg·m², kg·m, ±128
  const QWide D = fx::convert<QWide>(p.It) + fx::mul<QWide>(p.m_kg, fx::mul<QPos>(hc, hc));
  const fx::Q30 ratio = fx::div<fx::Q30>(p.It, D);
  const fx::Q<20> k_omega = fx::div<fx::Q<20>>(fx::mul<QWide>(p.m_kg, hc), D);
  const QAngVel d_omega = -fx::mul<QAngVel>(vn, k_omega);
  s.v_cm_m_per_s[2] -= fx::mul<QLinVel>(vn, ratio);
  s.omega_D_rad_per_s[1] -= fx::mul<QAngVel>(d_omega, g.cos);
  s.omega_D_rad_per_s[2] += fx::mul<QAngVel>(d_omega, g.sin);
  return -fx::mul<QImpulse>(fx::mul<QMomentum>(vn, p.m_kg), ratio);
}

// Coordinates from the updated speeds (eq. 3.44), semi-implicit.
void integrate_free_coordinates(QSeconds h, DumbbellState& s) {
  const fx::SinCos b = fx::sincos(s.euler_rad[1]);
  const fx::SinCos g = fx::sincos(s.euler_rad[2]);
  const QAngVel u1 = s.omega_D_rad_per_s[0];
  fx::Accum<fx::Q30::kFracBits + QAngVel::kFracBits> yaw;
  yaw.add_product(g.sin, s.omega_D_rad_per_s[1]);
  yaw.add_product(g.cos, s.omega_D_rad_per_s[2]);
  const QAngVel yaw_part = fx::div<QAngVel>(fx::round<QAngVel>(yaw), b.cos);
  fx::Accum<fx::Q30::kFracBits + QAngVel::kFracBits> pitch;
  pitch.add_product(g.cos, s.omega_D_rad_per_s[1]);
  pitch.sub_product(g.sin, s.omega_D_rad_per_s[2]);
  const QAngVel rates[kAxes] = {yaw_part, fx::round<QAngVel>(pitch),
                                u1 + fx::mul<QAngVel>(b.sin, yaw_part)};
  for (std::size_t i = 0; i < kAxes; ++i) {
    accumulate(s.euler_rad[i], s.residual[kResEuler + i],
               fine_product<QAngle::kFracBits>(rates[i], h));
    accumulate(s.p_cm_m[i], s.residual[kResPos + i],
               fine_product<QPos::kFracBits>(s.v_cm_m_per_s[i], h));
  }
  s.euler_rad[0] = wrap(s.euler_rad[0]);
  s.euler_rad[2] = wrap(s.euler_rad[2]);
  for (std::size_t k = 0; k < kWheels; ++k) {
    accumulate(s.wheel_rad[k], s.residual[kResWheel + k],
               fine_product<QAngle::kFracBits>(s.wheel_spin_rad_per_s[k] - u1, h));
    s.wheel_rad[k] = wrap(s.wheel_rad[k]);
  }
}

void free_box(const DumbbellParams& p, DumbbellState& s) {
  for (std::size_t i = 0; i < kAxes; ++i) {
    const QPos d = s.p_cm_m[i] - s.box_centre_m[i];
    if (fx::abs(d) > p.box_half_m) {
      s.p_cm_m[i] = s.box_centre_m[i] + (d.raw < 0 ? -p.box_half_m : p.box_half_m);
      if ((s.v_cm_m_per_s[i].raw > 0 && d.raw > 0) || (s.v_cm_m_per_s[i].raw < 0 && d.raw < 0)) {
        s.v_cm_m_per_s[i] = QLinVel{};
      }
    }
  }
  const QAngle beta = s.euler_rad[1];
  if (fx::abs(beta) > p.beta_max_rad) {
    s.euler_rad[1] = beta.raw < 0 ? -p.beta_max_rad : p.beta_max_rad;
    const fx::SinCos g = fx::sincos(s.euler_rad[2]);
    fx::Accum<fx::Q30::kFracBits + QAngVel::kFracBits> pitch;
    pitch.add_product(g.cos, s.omega_D_rad_per_s[1]);
    pitch.sub_product(g.sin, s.omega_D_rad_per_s[2]);
    const QAngVel beta_rate = fx::round<QAngVel>(pitch);
    if ((beta_rate.raw > 0 && beta.raw > 0) || (beta_rate.raw < 0 && beta.raw < 0)) {
      s.omega_D_rad_per_s[1] -= fx::mul<QAngVel>(beta_rate, g.cos);
      s.omega_D_rad_per_s[2] += fx::mul<QAngVel>(beta_rate, g.sin);
    }
  }
}

void free_substep(const DumbbellParams& p, const DumbbellWrench& w, QSeconds h, DumbbellState& s) {
  const fx::Rot3 R = dumbbell_axle_rotation(s);
  const DumbbellTwist before = dumbbell_handle_twist(p, s);
  free_speeds(p, w, h, R, s);
  set_accel(before, dumbbell_handle_twist(p, s), h, s);
  s.normal_force_N = {QForceN{}, QForceN{}};
  if (s.contact == DumbbellContact::kWheel1 || s.contact == DumbbellContact::kWheel2) {
    const std::size_t k = s.contact == DumbbellContact::kWheel1 ? 0 : 1;
    const QImpulse lambda = normal_impulse(p, s, k);
    s.normal_force_N[k] = fx::div<QForceN>(lambda, h);
    if (lambda.raw == 0) {
      s.contact = DumbbellContact::kFree;
    }
  }
  integrate_free_coordinates(h, s);
  free_box(p, s);
  // Contacts at the updated configuration: both wheels down → rolling; a newly touching one →
  // impulse.
  const QPos gap[kWheels] = {dumbbell_wheel_gap_m(p, s, 0), dumbbell_wheel_gap_m(p, s, 1)};
  const bool was[kWheels] = {s.contact == DumbbellContact::kWheel1,
                             s.contact == DumbbellContact::kWheel2};
  bool down[kWheels] = {};
  for (std::size_t k = 0; k < kWheels; ++k) {
    down[k] = gap[k].raw <= 0 || (was[k] && gap[k] <= kTouch);
  }
  if (down[0] && down[1]) {
    impact_into_rolling(p, s);
    return;
  }
  for (std::size_t k = 0; k < kWheels; ++k) {
    if (was[k] && !down[k]) {
      s.contact = DumbbellContact::kFree;
    }
  }
  for (std::size_t k = 0; k < kWheels; ++k) {
    if (gap[k].raw < 0) {
      s.p_cm_m[2] -= gap[k];
      const QImpulse lambda = normal_impulse(p, s, k);
      s.normal_force_N[k] += fx::div<QForceN>(lambda, h);
      s.contact = k == 0 ? DumbbellContact::kWheel1 : DumbbellContact::kWheel2;
    }
  }
  lock_wheels(p, s);
}

void substep(const DumbbellParams& p, const DumbbellWrench& w, QSeconds h, DumbbellState& s) {
  if (s.contact == DumbbellContact::kRolling) {
    const fx::SinCos yaw = fx::sincos(s.euler_rad[0]);
    const fx::Vec<3, fx::Q30> a{{yaw.cos, yaw.sin, fx::Q30{}}};
    const fx::Vec<3, fx::Q30> f{{-yaw.sin, yaw.cos, fx::Q30{}}};
    const std::array<QForceN, 2> N = rolling_normal_forces(p, s, w, a, f);
    if (N[0].raw >= 0 && N[1].raw >= 0) {
      s.normal_force_N = N;
      rolling_substep(p, w, h, s);
      return;
    }
    // Lift-off: every speed carries over; the wheel still pressed stays in contact.
    s.contact = N[0].raw >= 0 ? DumbbellContact::kWheel1
                              : (N[1].raw >= 0 ? DumbbellContact::kWheel2 : DumbbellContact::kFree);
  }
  free_substep(p, w, h, s);
}

}  // namespace

void dumbbell_step(const DumbbellParams& params, const DumbbellWrench& wrench, QSeconds dt_s,
                   DumbbellState& state) noexcept {
  const std::int32_t n = params.substeps;
  const QSeconds h = fx::div<QSeconds>(dt_s, fx::Q<0>::from_int(n));
  for (std::int32_t i = 0; i < kSubstepsMax; ++i) {
    if (i >= n) {
      break;
    }
    substep(params, wrench, h, state);
  }
}

}  // namespace haptos::tools::dumbbell
