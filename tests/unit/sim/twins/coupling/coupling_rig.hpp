// The coupling tool in closed loop with the double UR5e plant (sim/plant, the same URDF and drive
// file) at 500 Hz, as servo_step runs it: each cycle the plant's joint angles and velocities come
// in as RTDE delivers them (µrad, µrad/s: the wire's resolution), the hand's wrench as the F/T
// sensor measures it (sensing frame, after the OptoForce driver's compensation), FK, Jacobians
// and g(q) are computed, the fixed-point tool runs and its torque drives the plant for 2 ms (ZOH),
// the hand's wrench held. The hand is scripted: a spring-damper toward a reference pose plus an
// optional constant force, on the handle (tool point).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "haptos/fx/status.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/load_robot.hpp"
#include "haptos/model/rotation_error.hpp"
#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"
#include "haptos/plant/plant_step.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/tools/coupling/coupling_tool.hpp"

namespace haptos::tools::testing {

inline constexpr std::uint32_t kRate_Hz = 500;  // the UR5e's RTDE rate (seed 002 §5.2)
inline constexpr double kPeriod_s = 1.0 / kRate_Hz;
inline constexpr double kMicro = 1e-6;
inline constexpr double kMilli = 1e-3;
// Hand updates per servo period: 10 kHz, the plant's own integration rate.
inline constexpr int kHandSubsteps = 20;

// A hand: wrench on the handle = K (x_ref - x) + B (v_ref - v) in position and orientation
// (base axes), plus a constant force. Gains of a relaxed grip (human arm impedance of the order of
// 100-1000 N/m, 10-30 N·s/m): 300 N/m with 20 N·s/m; 2 N·m/rad with 0.05 N·m·s/rad, whose time
// constant on the UR5e's last link (2.6e-4 kg·m² about its axis) is 5 ms, so the hand does not
// move the wrist faster than the 500 Hz loop can see.
struct Hand {
  double k_N_per_m = 300.0;
  double b_N_s_per_m = 20.0;
  double k_Nm_per_rad = 2.0;
  double b_Nm_s_per_rad = 0.05;
  Eigen::Vector3d f_const_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_const_Nm = Eigen::Vector3d::Zero();
};

struct Reference {
  model::PoseD T;
  model::Vector6 V = model::Vector6::Zero();  // [v; ω] base axes
};

// One integrator substep per plant_step call: the rig calls it at 10 kHz itself.
inline plant::PlantOptions one_substep(const model::RobotModelD& robot) {
  plant::PlantOptions o = plant::default_plant_options(robot);
  o.substeps = 1;
  return o;
}

struct CouplingRig {
  model::RobotModelD twin;
  plant::PlantModel plant;
  plant::PlantState state;
  const robot::RobotModel& fixed = robot::models::kUr5e;
  std::unique_ptr<runtime::ToolState> tool = std::make_unique<runtime::ToolState>();
  runtime::EstimatorData est{};
  robot::RobotData rd{};
  Hand hand;
  model::Vector6 wrench_base = model::Vector6::Zero();
  runtime::JointArray<runtime::QTorque> tau{};
  double t_s = 0.0;
  int flagged_cycles = 0;  // cycles whose tool step raised an fx flag
  // The supervisor's repelling fields (safety::field_torque), evaluated at the measured state as
  // servo_step does; empty: none. Their torque drives the plant on top of the tool's command, and
  // the tool is told of them (ToolInput::tau_field_Nm) when field_known.
  std::function<runtime::JointArray<runtime::QTorque>(const runtime::EstimatorData&)> field;
  bool field_known = true;
  runtime::JointArray<runtime::QTorque> tau_field{};

  CouplingRig(const model::JointVector& q0, const std::function<void(runtime::ToolState&)>& params)
      : twin(model::load_robot(std::string(HAPTOS_MODELS_DIR) + "/ur5e.drive.toml")),
        plant(plant::make_plant_model(twin, one_substep(twin))),
        state(plant::make_plant_state(plant, q0)) {
    runtime::reset_tool_state(kCouplingTool, *tool);
    params(*tool);
    cycle(Reference{plant::handle_pose(state)}, false);  // selected with the torque off: anchors
  }

  model::Vector6 hand_wrench(const Reference& ref) const {
    const model::PoseD& T = plant::handle_pose(state);
    const model::Vector6& V = plant::handle_twist(state);
    model::Vector6 w;
    w.head<3>() = hand.k_N_per_m * (ref.T.p - T.p) + hand.b_N_s_per_m * (ref.V.head<3>() - V.head<3>()) +
                  hand.f_const_N;
    // 2 vec(quat(R_ref Rᵀ)) ≈ θ k: the rotation that turns the handle toward the reference.
    const Eigen::Vector3d rot = 2.0 * model::rotation_error(model::quaternion_from_rotation(ref.T.R),
                                                            model::quaternion_from_rotation(T.R));
    w.tail<3>() = hand.k_Nm_per_rad * rot + hand.b_Nm_s_per_rad * (ref.V.tail<3>() - V.tail<3>()) +
                  hand.m_const_Nm;
    return w;
  }

  // The tool alone at a state: q, q̇ as RTDE delivers them (rounded to µrad and µrad/s when
  // `wire_resolution`), the hand's wrench h (base axes, at the tool point) as the F/T sensor
  // measures it (its sensing frame, mN and µN·m), FK, Jacobians and g(q) as servo_step computes.
  runtime::JointArray<runtime::QTorque> tool_cycle(const model::JointVector& q,
                                                   const model::JointVector& qd,
                                                   const model::Vector6& h, bool torque_on,
                                                   bool wire_resolution) {
    const auto quantise = [wire_resolution](double v, double lsb) {
      return wire_resolution ? std::round(v / lsb) * lsb : v;
    };
    for (std::size_t j = 0; j < fixed.n_joints; ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      est.q_rad[j] = robot::QJointPos::from_double(quantise(q[i], kMicro));
      est.qd_rad_per_s[j] = robot::QJointVel::from_double(quantise(qd[i], kMicro));
      rd.q[j] = est.q_rad[j];
      rd.qd[j] = est.qd_rad_per_s[j];
    }
    model::RobotDataD d = model::make_data(twin);
    model::forward_kinematics(twin, d, q);
    const model::PoseD& Ts = d.T_base_sensor;
    const model::PoseD& Tt = d.T_base_tool;
    const Eigen::Vector3d f_s = Ts.R.transpose() * h.head<3>();
    const Eigen::Vector3d m_s = Ts.R.transpose() * (h.tail<3>() + (Tt.p - Ts.p).cross(h.head<3>()));
    for (int a = 0; a < 3; ++a) {
      const auto k = static_cast<std::size_t>(a);
      est.force_N[k] = runtime::QForceN::from_double(quantise(f_s[a], kMilli));
      est.torque_Nm[k] = runtime::QMomentNm::from_double(quantise(m_s[a], kMicro));
    }
    robot::forward_kinematics(fixed, rd);
    robot::jacobians(fixed, rd);
    robot::gravity_torque(fixed, rd);
    runtime::ToolInput in;
    in.state = &est;
    in.ft_status = wire::FtStatus::kOk;
    in.robot = &fixed;
    in.robot_data = &rd;
    in.rate_Hz = kRate_Hz;
    in.torque_on = torque_on;
    tau_field = field ? field(est) : runtime::JointArray<runtime::QTorque>{};
    if (field_known) {
      in.tau_field_Nm = tau_field;
    }
    runtime::JointArray<runtime::QTorque> out{};
    // servo_step clears the sticky word before the tool and faults on any flag after it: the tool
    // must raise none (counted here over the run).
    fx::clear_sticky();
    coupling_tool_step(in, *tool, out);
    if (fx::any(fx::sticky())) {
      ++flagged_cycles;
    }
    return out;
  }

  // One 500 Hz cycle: measure, run the tool, drive the plant for one period.
  void cycle(const Reference& ref, bool torque_on) {
    wrench_base = hand_wrench(ref);
    tau = tool_cycle(state.q_rad, state.qd_rad_per_s, wrench_base, torque_on, true);
    plant::PlantInput pin;
    pin.tau_motor_Nm = model::JointVector::Zero(twin.n_joints);
    for (int j = 0; j < twin.n_joints; ++j) {
      const auto k = static_cast<std::size_t>(j);
      pin.tau_motor_Nm[j] = torque_on ? tau[k].to_double() + tau_field[k].to_double() : 0.0;
    }
    // The hand acts continuously (its damper on the UR5e's light wrist needs it): its wrench is
    // re-evaluated every kHandSubsteps-th of the period, the command held (ZOH) over all of them.
    if (torque_on) {
      for (int k = 0; k < kHandSubsteps; ++k) {
        pin.F_ext = k == 0 ? wrench_base : hand_wrench(ref);
        plant::plant_step(plant, state, pin, kPeriod_s / kHandSubsteps);
      }
    }
    t_s += kPeriod_s;
  }

  // The virtual arm's joint angles and its tool pose (double FK of the firmware's q2).
  model::JointVector q2() {
    const CouplingState& cs = coupling_state(*tool);
    model::JointVector q(twin.n_joints);
    for (int j = 0; j < twin.n_joints; ++j) {
      q[j] = cs.arm.q[static_cast<std::size_t>(j)].to_double();
    }
    return q;
  }
  model::JointVector qd2() {
    const CouplingState& cs = coupling_state(*tool);
    model::JointVector q(twin.n_joints);
    for (int j = 0; j < twin.n_joints; ++j) {
      q[j] = cs.arm.qd[static_cast<std::size_t>(j)].to_double();
    }
    return q;
  }
  model::PoseD virtual_pose() {
    model::RobotDataD d = model::make_data(twin);
    model::forward_kinematics(twin, d, q2());
    return d.T_base_tool;
  }
  // The firmware's e (state words): e_p m, e_o (2 ε ≈ θ k) rad.
  model::Vector6 error() const {
    model::Vector6 e;
    for (int r = 0; r < 3; ++r) {
      const auto k = static_cast<std::size_t>(r);
      e[r] = tool->words[kCouplingStateEp_um + k] * kMicro;
      e[3 + r] = tool->words[kCouplingStateEo_urad + k] * kMicro;
    }
    return e;
  }
  model::Vector6 u() const {
    model::Vector6 v;
    for (int r = 0; r < 3; ++r) {
      const auto k = static_cast<std::size_t>(r);
      v[r] = tool->words[kCouplingStateForce_mN + k] * kMilli;
      v[3 + r] = tool->words[kCouplingStateMoment_mNm + k] * kMilli;
    }
    return v;
  }
};

}  // namespace haptos::tools::testing
