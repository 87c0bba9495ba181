// The double-precision twin of the firmware's dumbbell model
// (firmware/tools/dumbbell/include/haptos/tools/dumbbell/dumbbell_model.hpp: the physics, the
// coordinates, the contact modes and the integrator are documented there and are the same here,
// operation for operation, in double precision with Eigen). It is the reference the fixed-point
// model is tested against and what the sim board's checks integrate from a measured wrench.
#pragma once

#include <array>

#include <Eigen/Dense>

#include "haptos/tools/dumbbell/dumbbell_model.hpp"

namespace haptos::twins::dumbbell {

using tools::dumbbell::DumbbellContact;
using tools::dumbbell::DumbbellWire;

struct Params {
  double m_kg = 0.0;
  double e_m = 0.0;             // CM offset from the midpoint along x_D (towards wheel 1)
  double half_length_m = 0.0;   // L / 2
  double wheel_radius_m = 0.0;  // R
  double I1_shaft = 0.0;        // kg·m²
  std::array<double, 2> I1_wheel{};
  double It = 0.0;  // transverse, about the CM
  double I1_locked = 0.0;
  double gravity_m_per_s2 = 0.0;
  double surface_z_m = 0.0;
  bool wheels_free = true;
  Eigen::Matrix3d R_handle_D = Eigen::Matrix3d::Identity();
  double box_half_m = 0.0;
  double beta_max_rad = 0.0;
  int substeps = 1;
  Eigen::Matrix2d Mr_inv = Eigen::Matrix2d::Zero();  // locked wheels: entry (0, 0) only
};

// Throws std::invalid_argument (one line naming the field) when dumbbell_wire_ok would refuse.
[[nodiscard]] Params params_from_wire(const DumbbellWire& w);

struct State {
  Eigen::Vector3d euler_rad = Eigen::Vector3d::Zero();  // (α, β, γ)
  Eigen::Vector3d p_cm_m = Eigen::Vector3d::Zero();
  std::array<double, 2> wheel_rad{};
  Eigen::Vector3d omega_D_rad_per_s = Eigen::Vector3d::Zero();  // u1..u3
  Eigen::Vector3d v_cm_m_per_s = Eigen::Vector3d::Zero();       // u4..u6
  std::array<double, 2> wheel_spin_rad_per_s{};                 // u7, u8
  DumbbellContact contact = DumbbellContact::kFree;
  std::array<double, 2> normal_force_N{};
  Eigen::Vector3d box_centre_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_handle_m_per_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_rad_per_s2 = Eigen::Vector3d::Zero();
};

struct Wrench {
  Eigen::Vector3d f_N = Eigen::Vector3d::Zero();  // base axes, at the handle point
  Eigen::Vector3d m_Nm = Eigen::Vector3d::Zero();
};

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // R_base_handle
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();    // the handle point (axle midpoint)
};

struct Twist {
  Eigen::Vector3d v_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_rad_per_s = Eigen::Vector3d::Zero();
};

struct Accel {
  Eigen::Vector3d a_m_per_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_rad_per_s2 = Eigen::Vector3d::Zero();
};

void init(const Params& params, const Pose& T_base_handle, State& state);
void step(const Params& params, const Wrench& wrench, double dt_s, State& state);

[[nodiscard]] Pose handle_pose(const Params& params, const State& state);
[[nodiscard]] Twist handle_twist(const Params& params, const State& state);
[[nodiscard]] Accel handle_accel(const Params& params, const State& state);
[[nodiscard]] Eigen::Matrix3d axle_rotation(const State& state);
// ZYX Euler angles (eq. 3.10) of a rotation with cβ != 0.
[[nodiscard]] Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R_base_D);

// T + m g z_cm, J.
[[nodiscard]] double energy_J(const Params& params, const State& state);
// The system's angular momentum about the line through `point` along the unit `axis` (base).
[[nodiscard]] double angular_momentum_about_line(const Params& params, const State& state,
                                                 const Eigen::Vector3d& point,
                                                 const Eigen::Vector3d& axis);
// Height of wheel k's lowest point above the plane, m (k = 0: wheel 1, 1: wheel 2).
[[nodiscard]] double wheel_gap_m(const Params& params, const State& state, int k);
// Wheel k's lowest point, base frame.
[[nodiscard]] Eigen::Vector3d wheel_contact_point(const Params& params, const State& state, int k);

}  // namespace haptos::twins::dumbbell
