// Double-precision twins of the PHANToM guidance tool's kernels (firmware/tools/phantom): the
// simultaneous force–position control of seed 003 eq. 16–17 (force_position.hpp), the handicap
// score of 001 §IV, §VI (handicap.hpp) and the teacher's pen — the pressing circle and the
// calligraphy stroke (stroke_path.hpp). Each function is the formula of the fixed-point header of
// the same name, in double, with no rounding; the unit tests bound the firmware's difference.
#pragma once

#include <Eigen/Dense>

namespace haptos::twins::phantom {

// 003 eq. 16–17's position and force terms (force_position.hpp).
struct ForcePositionD {
  Eigen::Vector3d tau_p_Nm = Eigen::Vector3d::Zero();  // Q(q) τ_pid
  Eigen::Vector3d tau_f_Nm = Eigen::Vector3d::Zero();  // J_φᵀ f_n
  double f_n_N = 0.0;
};

inline constexpr double kForceIntegralMaxD_N_s = 0.075;

// Q(q) τ = τ − J_φᵀ (J_φ·τ) / (J_φ·J_φ).
[[nodiscard]] Eigen::Vector3d tangent_projection(const Eigen::Vector3d& J_phi,
                                                 const Eigen::Vector3d& tau_Nm);
// One cycle: ΔF += (λ − λ_d) dt (clamped), f_n = K_λ (λ − λ_d) + K_F ΔF.
[[nodiscard]] ForcePositionD force_position_torque(const Eigen::Vector3d& J_phi,
                                                   const Eigen::Vector3d& tau_pid_Nm,
                                                   double lambda_N, double lambda_d_N,
                                                   double k_lambda, double k_F_per_s, double dt_s,
                                                   double& dF_N_s);

// H = min(1, ē / e_max) (handicap.hpp), and one low-pass step of ē with weight α.
[[nodiscard]] double handicap_of(double mean_error_m, double e_max_m);
[[nodiscard]] double handicap_update(double& mean_error_m, double error_m, double e_max_m,
                                     double alpha);

// The teacher's pen (stroke_path.hpp): base-frame point, λ_d and the progress s.
struct PenPointD {
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();
  double press_N = 0.0;
  double s = 0.0;
};

[[nodiscard]] double min_jerk(double tau);
[[nodiscard]] PenPointD circle_pen(double radius_m, double phase_turns);
[[nodiscard]] PenPointD stroke_pen(double phase_turns);

}  // namespace haptos::twins::phantom
