// The double-precision twin of the torus tool (firmware/tools/torus, torus.hpp): the same
// geometry, closest point, Jacobians, null-space filter and controller in double, for the tests
// and the sim board's checks. Formulas and conventions are the firmware's (seed 000 §3.3, §4.2,
// §5, eq. 3.114-3.143, 4.9-4.21, 5.6, 5.64); see torus.hpp and torus_control.cpp for their
// derivation. Angles in rad, lengths in m, forces in N, torques in N·m.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "haptos/model/robot_data.hpp"
#include "haptos/model/robot_model.hpp"
#include "haptos/model/types.hpp"

namespace haptos::twins::torus {

struct TorusGeometryD {
  double L1_m = 0.0;
  double L2_m = 0.0;
  Eigen::Vector3d C_m = Eigen::Vector3d::Zero();
};

struct TorusPointD {
  Eigen::Vector3d E_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d t1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d t2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_v = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 3, 2> J_E = Eigen::Matrix<double, 3, 2>::Zero();
};

// Same flag values and threshold as the firmware (torus.hpp).
inline constexpr std::uint32_t kOnAxis = 1U;
inline constexpr std::uint32_t kOnCentreCircle = 2U;
inline constexpr double kDegenerate_m = 1e-3;

struct TorusClosestD {
  Eigen::Vector2d theta_rad = Eigen::Vector2d::Zero();
  std::uint32_t flags = 0;
  double distance_m = 0.0;  // signed, > 0 outside the tube
};

[[nodiscard]] TorusPointD torus_point(const TorusGeometryD& g, const Eigen::Vector2d& theta_rad);
[[nodiscard]] TorusClosestD torus_closest(const TorusGeometryD& g, const Eigen::Vector3d& p_m,
                                          const Eigen::Vector2d& fallback_rad = Eigen::Vector2d::Zero());
[[nodiscard]] Eigen::Matrix<double, 2, 3> torus_angle_jacobian(const TorusGeometryD& g,
                                                               const Eigen::Vector3d& p_m,
                                                               const TorusClosestD& c);
[[nodiscard]] Eigen::Matrix<double, 6, 2> torus_virtual_jacobian(const TorusGeometryD& g,
                                                                 const Eigen::Vector2d& theta_rad);
[[nodiscard]] Eigen::Matrix<double, 6, 6> null_space_filter(const Eigen::Matrix<double, 6, 2>& J_v);

struct TorusParamsD {
  double stiffness_N_per_m = 0.0;
  double damping_N_s_per_m = 0.0;
  TorusGeometryD geometry;
  double orient_kp_Nm_per_rad = 0.0;
  double orient_kd_Nm_s_per_rad = 0.0;
  double force_gain = 0.0;   // G of the tangential force loop
  double force_max_N = 0.0;  // its cap
};

// Same deadband as the firmware (torus.hpp kForceDeadband_N).
inline constexpr double kForceDeadband_N = 0.25;

// The tangential force loop's added force along (t1, t2) of pt for the hand force f_hand_N (base
// axes): G (|f_t| - deadband) f_t / |f_t|, capped at force_max; zero inside the deadband.
[[nodiscard]] Eigen::Vector2d torus_force_assist(const TorusParamsD& p, const TorusPointD& pt,
                                                 const Eigen::Vector3d& f_hand_N);

struct TorusMemoryD {
  bool initialized = false;
  Eigen::Vector2d theta_prev_rad = Eigen::Vector2d::Zero();
  Eigen::Matrix3d R_v_handle = Eigen::Matrix3d::Identity();
};

struct TorusOutD {
  TorusClosestD closest;
  Eigen::Vector2d theta_rate_rad_per_s = Eigen::Vector2d::Zero();
  TorusPointD desired;
  Eigen::Vector3d error_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_base_N = Eigen::Vector3d::Zero();
  double force_normal_N = 0.0;
  Eigen::Vector2d force_t_N = Eigen::Vector2d::Zero();
};

// The torus tool's torque without the gravity/friction compensation, from the twin's FK and
// Jacobians at (q, q̇): J_baseᵀ [R_v S (K e + D ė); 0] + the wrist PD (six-joint arms). With
// zero bias (the torus tool). Same caps as the firmware (error 0.1 m, rate 8 m/s, 1000 N).
[[nodiscard]] model::JointVector torus_torque(const TorusParamsD& p, const model::RobotModelD& m,
                                              const model::JointVector& q,
                                              const model::JointVector& qd, TorusMemoryD& memory,
                                              TorusOutD& out);

}  // namespace haptos::twins::torus
