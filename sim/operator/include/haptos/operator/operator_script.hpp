// The operator (the user's hand) as plain data: a scripted reference path the hand pulls the handle
// toward through a task-space spring-damper, timed segments that replace the spring by a scripted
// wrench or by no contact at all, and the dead-man switch timeline. sim/scenario fills these
// structs from the scenario TOML; make_operator_model() checks them.
//
// Hand impedance (numbers the defaults and the accepted ranges come from):
// - Translational stiffness: postural hand stiffness of seated subjects 300–800 N/m along the major
//   axis of the stiffness ellipse, relaxed (Mussa-Ivaldi, Hogan & Bizzi 1985, J. Neurosci. 5:2732);
//   Hogan (1985, "Impedance control", ASME JDSMC 107) gives the same order; co-contraction raises
//   it several-fold (Gomi & Osu 1998, J. Neurosci. 18:8965: up to ~2000 N/m). Default 300 N/m
//   (a relaxed grip), accepted 0–kMaxHandStiffness_N_per_m.
// - Translational damping: hand viscosity 5–20 N·s/m relaxed (Tsuji, Morasso, Goto & Ito 1995,
//   Biol. Cybern. 72:475). Default 10 N·s/m, accepted 0–kMaxHandDamping_N_s_per_m.
// - Rotational (wrist/grip) stiffness and damping: ASSUMPTION, no source in the seeds; order of
//   magnitude of a relaxed wrist, 1–10 N·m/rad and 0.02–0.2 N·m·s/rad. Default 2 N·m/rad,
//   0.05 N·m·s/rad; off unless `orientation` is set.
// - Force limit: a hand pulls only so hard; the spring's force is clipped to max_force_N (default
//   60 N, ASSUMPTION: a firm sustained push, below the 133 N F/T range of seed 000 §6.3) and the
//   moment to max_moment_Nm (default 3 N·m, ASSUMPTION).
#pragma once

#include <cstdint>
#include <vector>

#include "haptos/model/types.hpp"

namespace haptos::hand {

using model::PoseD;
using model::Vector6;

inline constexpr double kDefaultHandStiffness_N_per_m = 300.0;
inline constexpr double kDefaultHandDamping_N_s_per_m = 10.0;
inline constexpr double kMaxHandStiffness_N_per_m = 5000.0;
inline constexpr double kMaxHandDamping_N_s_per_m = 100.0;
inline constexpr double kDefaultHandRotStiffness_Nm_per_rad = 2.0;
inline constexpr double kDefaultHandRotDamping_Nm_s_per_rad = 0.05;
inline constexpr double kMaxHandRotStiffness_Nm_per_rad = 50.0;
inline constexpr double kMaxHandRotDamping_Nm_s_per_rad = 2.0;
inline constexpr double kDefaultHandMaxForce_N = 60.0;
inline constexpr double kDefaultHandMaxMoment_Nm = 3.0;

enum class Interpolation : std::uint8_t {
  kLinear,   // constant velocity between waypoints
  kMinJerk,  // s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ per leg, rest to rest (Flash & Hogan 1985)
};

// One reference pose of the handle at time t_s (base frame). Before the first waypoint the
// reference is the first one; after the last, the last.
struct Waypoint {
  double t_s = 0.0;
  Eigen::Vector3d p_base_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_base = Eigen::Matrix3d::Identity();  // used when orientation is on
};

struct HandImpedance {
  double stiffness_N_per_m = kDefaultHandStiffness_N_per_m;
  double damping_N_s_per_m = kDefaultHandDamping_N_s_per_m;
  bool orientation = false;  // also pull the handle's rotation toward the reference
  double rot_stiffness_Nm_per_rad = kDefaultHandRotStiffness_Nm_per_rad;
  double rot_damping_Nm_s_per_rad = kDefaultHandRotDamping_Nm_s_per_rad;
  double max_force_N = kDefaultHandMaxForce_N;
  double max_moment_Nm = kDefaultHandMaxMoment_Nm;
};

enum class HandMode : std::uint8_t {
  kSpring,          // spring-damper toward the reference path
  kForce,           // the scripted wrench only, whatever the handle does
  kSpringAndForce,  // both added (a hand following a path while pushing)
  kOff,             // hand off the handle: zero wrench
};

// [t_begin_s, t_end_s): the mode in force. For kForce / kSpringAndForce the scripted wrench
// (on the handle, base axes, at the handle origin, [f N; m N·m]) ramps linearly from wrench_begin
// to wrench_end over the segment (equal values: constant).
struct HandSegment {
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
  HandMode mode = HandMode::kSpring;
  Vector6 wrench_begin = Vector6::Zero();
  Vector6 wrench_end = Vector6::Zero();
};

// [t_begin_s, t_end_s): the operator holds the dead-man switch.
struct DeadmanInterval {
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
};

struct OperatorScript {
  std::vector<Waypoint> path;  // strictly increasing t_s; may be empty only if no spring is used
  Interpolation interpolation = Interpolation::kMinJerk;
  HandImpedance impedance;
  HandMode default_mode = HandMode::kSpring;  // outside every segment: kSpring or kOff
  std::vector<HandSegment> segments;          // sorted, non-overlapping
  std::vector<DeadmanInterval> deadman_held;  // sorted, non-overlapping; empty: never held
};

}  // namespace haptos::hand
