// Double-precision twins of the PHANToM tools' kernels (firmware/tools/phantom), from sim/model's
// kinematics and dynamics (the KDL-checked twin of the firmware's robot library): the constraint
// φ(q) and its derivatives, the constrained Lagrangian of seed 003 eq. 9, the surface torques of
// 003 eq. 13–14 and 19, the teacher circle and its inverse kinematics. Each function is the
// formula of the fixed-point header of the same name, in double, with no rounding; the unit tests
// bound the firmware's difference from these.
#pragma once

#include <Eigen/Dense>

#include "haptos/model/robot_data.hpp"
#include "haptos/model/robot_model.hpp"
#include "haptos/model/types.hpp"

namespace haptos::twins::phantom {

using model::JointVector;

inline constexpr double kL1_m = 0.1397;
inline constexpr double kL2_m = 0.1397;

enum class Shape { kSeedPlane = 0, kPlane = 1, kSphere = 2 };
enum class ObjectKind { kStatic = 0, kDynamic = 1 };

struct ConstraintD {
  Shape shape = Shape::kSeedPlane;
  double level_m = 0.02;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
};

struct ConstraintEvalD {
  double phi_m = 0.0;
  Eigen::Vector3d J_phi = Eigen::Vector3d::Zero();
  double phi_dot_m_per_s = 0.0;
  double Jdot_phi_qd_m_per_s2 = 0.0;
  Eigen::Vector3d n_base = Eigen::Vector3d::UnitZ();
};

struct ObjectD {
  ObjectKind kind = ObjectKind::kStatic;
  double m_kg = 0.05;
  double b_N_s_per_m = 2.0;
  double k_N_per_m = 500.0;
  double lead_s = 0.0;  // dynamic: the spring acts on φ + φ̇ lead (the firmware's T/2 hold lead)
};

struct ContactForceD {
  double lambda_N = 0.0;
  double f_r = 0.0;
  double m_normal_kg = 0.0;
  Eigen::Vector3d tau_Nm = Eigen::Vector3d::Zero();
};

// φ, J_φ, φ̇ and J̇_φ q̇ at (q, q̇); sim/model's FK, Jacobian and J̇ q̇ (runs them on `data`).
[[nodiscard]] ConstraintEvalD evaluate_constraint(const model::RobotModelD& robot,
                                                  model::RobotDataD& data, const ConstraintD& c,
                                                  const JointVector& q, const JointVector& qd);
// 003 eq. 9 (constrained_lagrangian.hpp), M with armature and C q̇ from sim/model.
[[nodiscard]] ContactForceD constrained_lagrangian(const model::RobotModelD& robot,
                                                   model::RobotDataD& data,
                                                   const ConstraintEvalD& e, const ObjectD& obj,
                                                   const JointVector& q, const JointVector& qd);

struct SurfaceD {
  double amp_Nm = 0.0;
  double f_Hz = 0.0;
  double mu = 0.0;
  double R_N = 0.0;
  double fR_Hz = 0.0;
  bool load_from_normal_force = false;
};

struct SurfaceTorqueD {
  double texture_Nm = 0.0;
  double load_N = 0.0;
  double tangential_N = 0.0;
  Eigen::Vector3d tau_Nm = Eigen::Vector3d::Zero();
};

// 003 eq. 13, 14, 19 at time t (surface.hpp); `data` holds the Jacobian at q (evaluate_constraint).
[[nodiscard]] SurfaceTorqueD surface_torque(const SurfaceD& s, double t_s, const ConstraintEvalD& e,
                                            const model::RobotDataD& data, const JointVector& qd,
                                            double lambda_N);

// 003 §6.1's circle (circle_path.hpp) and the PHANToM's inverse kinematics (URDF joints).
[[nodiscard]] Eigen::Vector3d circle_centre_m();
[[nodiscard]] Eigen::Vector3d circle_point_m(double radius_m, double phase_turns);
[[nodiscard]] bool phantom_ik(const Eigen::Vector3d& p_m, Eigen::Vector3d& q_rad);
// The tip of the PHANToM from the URDF comment's closed form (checks the IK and the model).
[[nodiscard]] Eigen::Vector3d phantom_fk(const Eigen::Vector3d& q_rad);

}  // namespace haptos::twins::phantom
