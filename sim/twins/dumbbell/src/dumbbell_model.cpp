// The dumbbell's dynamics in double precision: free flight, one wheel on the plane, rolling, the
// impacts between them and the workspace box (the equations: the firmware's dumbbell_model.hpp).
#include "haptos/twins/dumbbell/dumbbell_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace haptos::twins::dumbbell {
namespace {

constexpr double kHalf = 0.5;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// A wheel in contact stays in contact while its lowest point is within this height of the plane.
constexpr double kTouch_m = 1e-6;
const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

double wrap(double angle_rad) {
  double a = std::fmod(angle_rad + std::numbers::pi, kTwoPi);
  if (a <= 0.0) {
    a += kTwoPi;
  }
  return a - std::numbers::pi;
}

// Wheel k's position along x_D from the CM: +L/2 - e (wheel 1), -L/2 - e (wheel 2).
double wheel_offset(const Params& p, int k) {
  return (k == 0 ? p.half_length_m : -p.half_length_m) - p.e_m;
}

// Keep u7 = u8 = u1 for locked wheels.
void lock_wheels(const Params& p, State& s) {
  if (!p.wheels_free) {
    s.wheel_spin_rad_per_s = {s.omega_D_rad_per_s.x(), s.omega_D_rad_per_s.x()};
  }
}

double axial_momentum(const Params& p, const State& s) {
  return p.I1_shaft * s.omega_D_rad_per_s.x() + p.I1_wheel[0] * s.wheel_spin_rad_per_s[0] +
         p.I1_wheel[1] * s.wheel_spin_rad_per_s[1];
}

// The rolling speeds (u1, u7, u8) → every speed of the state (β = 0: n_D = (0, sγ, cγ)).
struct RollingRates {
  double V;      // midpoint speed along f
  double Omega;  // yaw rate
};

RollingRates rolling_rates(const Params& p, const State& s) {
  const double R = p.wheel_radius_m;
  if (!p.wheels_free) {
    return {-R * s.omega_D_rad_per_s.x(), 0.0};
  }
  const double u7 = s.wheel_spin_rad_per_s[0];
  const double u8 = s.wheel_spin_rad_per_s[1];
  return {-kHalf * R * (u7 + u8), -R * (u7 - u8) / (2.0 * p.half_length_m)};
}

void set_rolling_velocities(const Params& p, State& s) {
  lock_wheels(p, s);
  const RollingRates r = rolling_rates(p, s);
  const double alpha = s.euler_rad.x();
  const double gamma = s.euler_rad.z();
  const Eigen::Vector3d f(-std::sin(alpha), std::cos(alpha), 0.0);
  s.omega_D_rad_per_s.y() = r.Omega * std::sin(gamma);
  s.omega_D_rad_per_s.z() = r.Omega * std::cos(gamma);
  s.v_cm_m_per_s = (r.V + p.e_m * r.Omega) * f;
}

// The plastic, sticking impact into rolling: conserve the generalised momenta Bᵀ M u of the
// rolling speeds (impulses act only at the contact points, on the contact line).
void impact_into_rolling(const Params& p, State& s) {
  s.euler_rad.y() = 0.0;
  s.p_cm_m.z() = p.surface_z_m + p.wheel_radius_m;
  const Eigen::Matrix3d R = axle_rotation(s);
  const Eigen::Vector3d a = R.col(0);
  const Eigen::Vector3d f = kUp.cross(a);
  const double omega_n = (R.transpose() * kUp).dot(s.omega_D_rad_per_s);
  const double v_f = s.v_cm_m_per_s.dot(f);
  const double Rw = p.wheel_radius_m;
  if (p.wheels_free) {
    const double c_omega[2] = {-Rw / (2.0 * p.half_length_m), Rw / (2.0 * p.half_length_m)};
    Eigen::Vector2d mom;
    for (int k = 0; k < 2; ++k) {
      const double c_cm = -kHalf * Rw + p.e_m * c_omega[k];
      mom[k] = p.I1_wheel[k] * s.wheel_spin_rad_per_s[k] + p.m_kg * c_cm * v_f +
               p.It * c_omega[k] * omega_n;
    }
    const Eigen::Vector2d w = p.Mr_inv * mom;
    s.wheel_spin_rad_per_s = {w[0], w[1]};
  } else {
    const double mom = p.I1_locked * s.omega_D_rad_per_s.x() - p.m_kg * Rw * v_f;
    s.omega_D_rad_per_s.x() = p.Mr_inv(0, 0) * mom;
  }
  s.contact = DumbbellContact::kRolling;
  set_rolling_velocities(p, s);
}

// The plane's normal forces on the wheels while rolling (vertical balance and the moment balance
// about f through the CM, with the lateral friction T = -m V_cm Ω - F·a and the gyroscopic Hx Ω).
std::array<double, 2> rolling_normal_forces(const Params& p, const State& s, const Wrench& w,
                                            const Eigen::Vector3d& a) {
  const Eigen::Vector3d f = kUp.cross(a);
  const RollingRates r = rolling_rates(p, s);
  const double v_cm = r.V + p.e_m * r.Omega;
  const double S = p.m_kg * p.gravity_m_per_s2 - w.f_N.dot(kUp);
  const double T_lat = -p.m_kg * v_cm * r.Omega - w.f_N.dot(a);
  const double K = axial_momentum(p, s) * r.Omega + p.wheel_radius_m * T_lat - w.m_Nm.dot(f) -
                   p.e_m * w.f_N.dot(kUp);
  const double L = 2.0 * p.half_length_m;
  const double N1 = ((p.half_length_m + p.e_m) * S - K) / L;
  return {N1, S - N1};
}

void rolling_substep(const Params& p, const Wrench& w, double h, const Eigen::Vector3d& a,
                     State& s) {
  const Eigen::Vector3d f = kUp.cross(a);
  const double Rw = p.wheel_radius_m;
  const double m_a = w.m_Nm.dot(a);
  const double f_f = w.f_N.dot(f);
  const Twist before = handle_twist(p, s);
  if (p.wheels_free) {
    const double c_omega[2] = {-Rw / (2.0 * p.half_length_m), Rw / (2.0 * p.half_length_m)};
    const double m_n = w.m_Nm.dot(kUp);
    const Eigen::Vector2d Q(-kHalf * Rw * f_f + c_omega[0] * m_n,
                            -kHalf * Rw * f_f + c_omega[1] * m_n);
    const Eigen::Vector2d dw = h * (p.Mr_inv * Q);
    s.wheel_spin_rad_per_s[0] += dw[0];
    s.wheel_spin_rad_per_s[1] += dw[1];
    s.omega_D_rad_per_s.x() += h * m_a / p.I1_shaft;
  } else {
    s.omega_D_rad_per_s.x() += h * p.Mr_inv(0, 0) * (m_a - Rw * f_f);
  }
  set_rolling_velocities(p, s);
  // Coordinates from the new speeds; the midpoint moves along f at the step's mean yaw.
  const RollingRates r = rolling_rates(p, s);
  const double alpha_mid = s.euler_rad.x() + kHalf * h * r.Omega;
  const Eigen::Vector3d f_mid(-std::sin(alpha_mid), std::cos(alpha_mid), 0.0);
  const Eigen::Vector3d p_mid = s.p_cm_m - p.e_m * a + h * r.V * f_mid;
  s.euler_rad.x() = wrap(s.euler_rad.x() + h * r.Omega);
  s.euler_rad.z() = wrap(s.euler_rad.z() + h * s.omega_D_rad_per_s.x());
  const Eigen::Vector3d a_new = axle_rotation(s).col(0);
  s.p_cm_m = p_mid + p.e_m * a_new;
  s.p_cm_m.z() = p.surface_z_m + Rw;
  for (int k = 0; k < 2; ++k) {
    s.wheel_rad[k] =
        wrap(s.wheel_rad[k] + h * (s.wheel_spin_rad_per_s[k] - s.omega_D_rad_per_s.x()));
  }
  set_rolling_velocities(p, s);  // the speeds at the new configuration: u = B(q) (u1, u7, u8)
  // Over the whole step, so that the turn of f (the centripetal V Ω) is in it.
  const Twist after = handle_twist(p, s);
  s.a_handle_m_per_s2 = (after.v_m_per_s - before.v_m_per_s) / h;
  s.alpha_rad_per_s2 = (after.w_rad_per_s - before.w_rad_per_s) / h;
  // Box walls on the plane: a face stops the rolling (plastic impact, V_cm → 0 in the M_r metric).
  bool hit = false;
  for (int i = 0; i < 2; ++i) {
    const double d = s.p_cm_m[i] - s.box_centre_m[i];
    if (std::abs(d) > p.box_half_m) {
      s.p_cm_m[i] = s.box_centre_m[i] + std::copysign(p.box_half_m, d);
      hit = hit || s.v_cm_m_per_s[i] * d > 0.0;
    }
  }
  if (hit) {
    if (p.wheels_free) {
      const double c_omega[2] = {-Rw / (2.0 * p.half_length_m), Rw / (2.0 * p.half_length_m)};
      const Eigen::Vector2d c(-kHalf * Rw + p.e_m * c_omega[0], -kHalf * Rw + p.e_m * c_omega[1]);
      Eigen::Vector2d u(s.wheel_spin_rad_per_s[0], s.wheel_spin_rad_per_s[1]);
      u -= p.Mr_inv * c * (c.dot(u) / c.dot(p.Mr_inv * c));
      s.wheel_spin_rad_per_s = {u[0], u[1]};
    } else {
      s.omega_D_rad_per_s.x() = 0.0;
    }
    set_rolling_velocities(p, s);
  }
}

// Free-flight speeds over h: Strang splitting, half kick / exact force-free motion / half kick.
void free_speeds(const Params& p, const Wrench& w, double h, const Eigen::Matrix3d& R, State& s) {
  const Eigen::Vector3d a = R.col(0);
  const Eigen::Vector3d m_cm = w.m_Nm + (-p.e_m * a).cross(w.f_N);
  const Eigen::Vector3d m_D = R.transpose() * m_cm;
  const Eigen::Vector3d f = w.f_N - p.m_kg * p.gravity_m_per_s2 * kUp;
  const double I1 = p.wheels_free ? p.I1_shaft : p.I1_locked;
  const auto kick = [&](double t) {
    s.omega_D_rad_per_s.x() += t * m_D.x() / I1;
    s.omega_D_rad_per_s.y() += t * m_D.y() / p.It;
    s.omega_D_rad_per_s.z() += t * m_D.z() / p.It;
    s.v_cm_m_per_s += (t / p.m_kg) * f;
    lock_wheels(p, s);
  };
  kick(kHalf * h);
  const double lambda = (axial_momentum(p, s) - p.It * s.omega_D_rad_per_s.x()) / p.It;
  const double c = std::cos(lambda * h);
  const double sn = std::sin(lambda * h);
  const double u2 = s.omega_D_rad_per_s.y();
  const double u3 = s.omega_D_rad_per_s.z();
  s.omega_D_rad_per_s.y() = c * u2 - sn * u3;
  s.omega_D_rad_per_s.z() = sn * u2 + c * u3;
  kick(kHalf * h);
}

// Wheel k's contact row: normal velocity of its lowest point = v_z + h_k ω·(a × n),
// (a × n)_D = (0, -cβ cγ, cβ sγ), h_k = offset_k - R tan β.
struct ContactRow {
  double h;
  Eigen::Vector3d axn_D;
};

ContactRow contact_row(const Params& p, const State& s, int k) {
  const double beta = s.euler_rad.y();
  const double gamma = s.euler_rad.z();
  const double cb = std::cos(beta);
  return {wheel_offset(p, k) - p.wheel_radius_m * std::tan(beta),
          Eigen::Vector3d(0.0, -cb * std::cos(gamma), cb * std::sin(gamma))};
}

// A plastic normal impulse on wheel k when its contact point approaches the plane; returns the
// impulse (N·s, >= 0).
double normal_impulse(const Params& p, State& s, int k) {
  const ContactRow row = contact_row(p, s, k);
  const double vn = s.v_cm_m_per_s.z() + row.h * row.axn_D.dot(s.omega_D_rad_per_s);
  if (vn >= 0.0) {
    return 0.0;
  }
  const double G = 1.0 / p.m_kg + row.h * row.h * row.axn_D.squaredNorm() / p.It;
  const double lambda = -vn / G;
  s.v_cm_m_per_s.z() += lambda / p.m_kg;
  s.omega_D_rad_per_s += (lambda * row.h / p.It) * row.axn_D;
  return lambda;
}

void free_substep(const Params& p, const Wrench& w, double h, State& s) {
  const Eigen::Matrix3d R = axle_rotation(s);
  const Twist before = handle_twist(p, s);
  free_speeds(p, w, h, R, s);
  const Twist after = handle_twist(p, s);
  s.a_handle_m_per_s2 = (after.v_m_per_s - before.v_m_per_s) / h;
  s.alpha_rad_per_s2 = (after.w_rad_per_s - before.w_rad_per_s) / h;
  s.normal_force_N = {0.0, 0.0};
  if (s.contact == DumbbellContact::kWheel1 || s.contact == DumbbellContact::kWheel2) {
    const int k = s.contact == DumbbellContact::kWheel1 ? 0 : 1;
    const double lambda = normal_impulse(p, s, k);
    s.normal_force_N[k] = lambda / h;
    if (lambda == 0.0) {
      s.contact = DumbbellContact::kFree;
    }
  }
  // Coordinates from the new speeds (eq. 3.44), then the box.
  const double beta = s.euler_rad.y();
  const double gamma = s.euler_rad.z();
  const double u1 = s.omega_D_rad_per_s.x();
  const double u2 = s.omega_D_rad_per_s.y();
  const double u3 = s.omega_D_rad_per_s.z();
  const double yaw_part = (std::sin(gamma) * u2 + std::cos(gamma) * u3) / std::cos(beta);
  s.euler_rad.x() = wrap(s.euler_rad.x() + h * yaw_part);
  s.euler_rad.y() = beta + h * (std::cos(gamma) * u2 - std::sin(gamma) * u3);
  s.euler_rad.z() = wrap(gamma + h * (u1 + std::sin(beta) * yaw_part));
  s.p_cm_m += h * s.v_cm_m_per_s;
  for (int k = 0; k < 2; ++k) {
    s.wheel_rad[k] = wrap(s.wheel_rad[k] + h * (s.wheel_spin_rad_per_s[k] - u1));
  }
  for (int i = 0; i < 3; ++i) {
    const double d = s.p_cm_m[i] - s.box_centre_m[i];
    if (std::abs(d) > p.box_half_m) {
      s.p_cm_m[i] = s.box_centre_m[i] + std::copysign(p.box_half_m, d);
      if (s.v_cm_m_per_s[i] * d > 0.0) {
        s.v_cm_m_per_s[i] = 0.0;
      }
    }
  }
  if (std::abs(s.euler_rad.y()) > p.beta_max_rad) {
    const double b = s.euler_rad.y();
    s.euler_rad.y() = std::copysign(p.beta_max_rad, b);
    const double cg = std::cos(s.euler_rad.z());
    const double sg = std::sin(s.euler_rad.z());
    const double beta_rate = cg * s.omega_D_rad_per_s.y() - sg * s.omega_D_rad_per_s.z();
    if (beta_rate * b > 0.0) {
      s.omega_D_rad_per_s.y() -= beta_rate * cg;
      s.omega_D_rad_per_s.z() += beta_rate * sg;
    }
  }
  // Contacts at the new configuration: both wheels down → rolling; a new one → impulse. A wheel
  // in contact stays so while its gap is below kTouch_m (the rotation of a step lifts it by O(h²)).
  const double gap[2] = {wheel_gap_m(p, s, 0), wheel_gap_m(p, s, 1)};
  const bool was[2] = {s.contact == DumbbellContact::kWheel1,
                       s.contact == DumbbellContact::kWheel2};
  const bool down[2] = {gap[0] <= 0.0 || (was[0] && gap[0] <= kTouch_m),
                        gap[1] <= 0.0 || (was[1] && gap[1] <= kTouch_m)};
  if (down[0] && down[1]) {
    impact_into_rolling(p, s);
    return;
  }
  for (int k = 0; k < 2; ++k) {
    if (was[k] && !down[k]) {
      s.contact = DumbbellContact::kFree;
    }
  }
  for (int k = 0; k < 2; ++k) {
    if (gap[k] < 0.0) {
      s.p_cm_m.z() -= gap[k];
      const double lambda = normal_impulse(p, s, k);
      s.normal_force_N[k] += lambda / h;
      s.contact = k == 0 ? DumbbellContact::kWheel1 : DumbbellContact::kWheel2;
    }
  }
  lock_wheels(p, s);
}

void substep(const Params& p, const Wrench& w, double h, State& s) {
  if (s.contact == DumbbellContact::kRolling) {
    const Eigen::Vector3d a = axle_rotation(s).col(0);
    const std::array<double, 2> N = rolling_normal_forces(p, s, w, a);
    if (N[0] >= 0.0 && N[1] >= 0.0) {
      s.normal_force_N = N;
      rolling_substep(p, w, h, a, s);
      return;
    }
    // Lift-off: every speed carries over; the wheel still pressed stays in contact.
    s.contact = N[0] >= 0.0 ? DumbbellContact::kWheel1
                            : (N[1] >= 0.0 ? DumbbellContact::kWheel2 : DumbbellContact::kFree);
  }
  free_substep(p, w, h, s);
}

}  // namespace

void init(const Params& params, const Pose& T_base_handle, State& state) {
  state = State{};
  const Eigen::Matrix3d R_base_D = T_base_handle.R * params.R_handle_D;
  state.euler_rad = euler_from_rotation(R_base_D);
  state.euler_rad.y() = std::clamp(state.euler_rad.y(), -params.beta_max_rad, params.beta_max_rad);
  state.p_cm_m = T_base_handle.p_m + params.e_m * axle_rotation(state).col(0);
  const double gap = std::min(wheel_gap_m(params, state, 0), wheel_gap_m(params, state, 1));
  if (gap < 0.0) {
    state.p_cm_m.z() -= gap;
  }
  state.box_centre_m = state.p_cm_m;
}

void step(const Params& params, const Wrench& wrench, double dt_s, State& state) {
  const double h = dt_s / params.substeps;
  for (int i = 0; i < params.substeps; ++i) {
    substep(params, wrench, h, state);
  }
}

Eigen::Matrix3d axle_rotation(const State& s) {
  return (Eigen::AngleAxisd(s.euler_rad.x(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(s.euler_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(s.euler_rad.z(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R) {
  const double beta = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  return {std::atan2(R(1, 0), R(0, 0)), beta, std::atan2(R(2, 1), R(2, 2))};
}

Pose handle_pose(const Params& params, const State& state) {
  const Eigen::Matrix3d R = axle_rotation(state);
  return {R * params.R_handle_D.transpose(), state.p_cm_m - params.e_m * R.col(0)};
}

Twist handle_twist(const Params& params, const State& state) {
  const Eigen::Matrix3d R = axle_rotation(state);
  const Eigen::Vector3d w = R * state.omega_D_rad_per_s;
  return {state.v_cm_m_per_s + w.cross(-params.e_m * R.col(0)), w};
}

Accel handle_accel(const Params&, const State& state) {
  return {state.a_handle_m_per_s2, state.alpha_rad_per_s2};
}

double energy_J(const Params& p, const State& s) {
  const Eigen::Vector3d& w = s.omega_D_rad_per_s;
  const double T = p.I1_shaft * w.x() * w.x() + p.It * (w.y() * w.y() + w.z() * w.z()) +
                   p.m_kg * s.v_cm_m_per_s.squaredNorm() +
                   p.I1_wheel[0] * s.wheel_spin_rad_per_s[0] * s.wheel_spin_rad_per_s[0] +
                   p.I1_wheel[1] * s.wheel_spin_rad_per_s[1] * s.wheel_spin_rad_per_s[1];
  return kHalf * T + p.m_kg * p.gravity_m_per_s2 * s.p_cm_m.z();
}

double angular_momentum_about_line(const Params& p, const State& s, const Eigen::Vector3d& point,
                                   const Eigen::Vector3d& axis) {
  const Eigen::Matrix3d R = axle_rotation(s);
  const Eigen::Vector3d H_D(axial_momentum(p, s), p.It * s.omega_D_rad_per_s.y(),
                            p.It * s.omega_D_rad_per_s.z());
  const Eigen::Vector3d H = R * H_D + (s.p_cm_m - point).cross(p.m_kg * s.v_cm_m_per_s);
  return axis.dot(H);
}

double wheel_gap_m(const Params& p, const State& s, int k) {
  const double beta = s.euler_rad.y();
  return s.p_cm_m.z() - wheel_offset(p, k) * std::sin(beta) - p.wheel_radius_m * std::cos(beta) -
         p.surface_z_m;
}

Eigen::Vector3d wheel_contact_point(const Params& p, const State& s, int k) {
  const Eigen::Matrix3d R = axle_rotation(s);
  const Eigen::Vector3d a = R.col(0);
  const Eigen::Vector3d radial = kUp - kUp.dot(a) * a;
  return s.p_cm_m + wheel_offset(p, k) * a - p.wheel_radius_m * radial.normalized();
}

}  // namespace haptos::twins::dumbbell
