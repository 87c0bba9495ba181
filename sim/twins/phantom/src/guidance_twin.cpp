#include "haptos/twins/phantom/guidance_twin.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "haptos/twins/phantom/contact_twin.hpp"

namespace haptos::twins::phantom {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// stroke_path.hpp's numbers: the pressing circle, the stroke's pen and its control points.
constexpr double kCirclePress_N = 1.0;
constexpr double kCirclePressAmp_N = 0.4;
constexpr double kStrokeThin_N = 0.3;
constexpr double kStrokeThick_N = 1.5;
constexpr double kStrokeHeadShape = 27.0 / 4.0;
constexpr std::array<std::array<double, 2>, 4> kStrokeP_m = {
    {{-0.020, 0.020}, {0.005, 0.030}, {0.010, -0.015}, {0.025, -0.020}}};

}  // namespace

Eigen::Vector3d tangent_projection(const Eigen::Vector3d& J_phi, const Eigen::Vector3d& tau_Nm) {
  const double jj = J_phi.squaredNorm();
  if (jj <= 0.0) {
    return tau_Nm;
  }
  return tau_Nm - J_phi * (J_phi.dot(tau_Nm) / jj);
}

ForcePositionD force_position_torque(const Eigen::Vector3d& J_phi,
                                     const Eigen::Vector3d& tau_pid_Nm, double lambda_N,
                                     double lambda_d_N, double k_lambda, double k_F_per_s,
                                     double dt_s, double& dF_N_s) {
  ForcePositionD out;
  if (J_phi.squaredNorm() <= 0.0) {
    return out;
  }
  const double d_lambda = lambda_N - lambda_d_N;
  dF_N_s = std::clamp(dF_N_s + d_lambda * dt_s, -kForceIntegralMaxD_N_s, kForceIntegralMaxD_N_s);
  out.f_n_N = k_lambda * d_lambda + k_F_per_s * dF_N_s;
  out.tau_p_Nm = tangent_projection(J_phi, tau_pid_Nm);
  out.tau_f_Nm = J_phi * out.f_n_N;
  return out;
}

double handicap_of(double mean_error_m, double e_max_m) {
  if (e_max_m <= 0.0) {
    return 1.0;
  }
  return std::clamp(mean_error_m / e_max_m, 0.0, 1.0);
}

double handicap_update(double& mean_error_m, double error_m, double e_max_m, double alpha) {
  mean_error_m += alpha * (std::abs(error_m) - mean_error_m);
  return handicap_of(mean_error_m, e_max_m);
}

double min_jerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
}

PenPointD circle_pen(double radius_m, double phase_turns) {
  PenPointD out;
  out.p_m = circle_point_m(radius_m, phase_turns);
  out.press_N = kCirclePress_N + kCirclePressAmp_N * std::sin(kTwoPi * phase_turns);
  out.s = phase_turns;
  return out;
}

PenPointD stroke_pen(double phase_turns) {
  const double tau = phase_turns < 0.5 ? 2.0 * phase_turns : 2.0 - 2.0 * phase_turns;
  const double s = min_jerk(tau);
  const double u = 1.0 - s;
  const std::array<double, 4> w = {u * u * u, 3.0 * u * u * s, 3.0 * u * s * s, s * s * s};
  PenPointD out;
  out.p_m = circle_centre_m();
  for (std::size_t i = 0; i < w.size(); ++i) {
    out.p_m.x() += w[i] * kStrokeP_m[i][0];
    out.p_m.y() += w[i] * kStrokeP_m[i][1];
  }
  out.press_N = kStrokeThin_N + (kStrokeThick_N - kStrokeThin_N) * kStrokeHeadShape * s * u * u;
  out.s = s;
  return out;
}

}  // namespace haptos::twins::phantom
