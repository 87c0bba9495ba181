// Script checks, the hand's wrench and the dead-man bits (operator_model.hpp).
#include "haptos/operator/operator_model.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "haptos/model/rotation_error.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::hand {
namespace {

// A rotation matrix in a script must be orthonormal to this (a hand-typed 3-decimal matrix is not).
constexpr double kOrthonormalTolerance = 1e-6;

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw OperatorScriptError("operator script: " + what);
  }
}

void require_range(double value, double max, const std::string& name) {
  require(std::isfinite(value) && value >= 0.0 && value <= max,
          name + " = " + std::to_string(value) + " outside 0.." + std::to_string(max));
}

bool uses_spring(HandMode mode) {
  return mode == HandMode::kSpring || mode == HandMode::kSpringAndForce;
}

bool uses_force(HandMode mode) {
  return mode == HandMode::kForce || mode == HandMode::kSpringAndForce;
}

const HandSegment* segment_at(const OperatorModel& model, double t_s) {
  for (const HandSegment& seg : model.script.segments) {
    if (t_s >= seg.t_begin_s && t_s < seg.t_end_s) {
      return &seg;
    }
  }
  return nullptr;
}

template <class Interval>
void check_intervals(const std::vector<Interval>& intervals, const char* what) {
  double t_prev_end_s = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const Interval& iv = intervals[i];
    const std::string name = std::string(what) + " " + std::to_string(i + 1);
    require(std::isfinite(iv.t_begin_s) && std::isfinite(iv.t_end_s),
            name + ": times must be finite");
    require(iv.t_end_s > iv.t_begin_s, name + ": end " + std::to_string(iv.t_end_s) +
                                           " s not after begin " + std::to_string(iv.t_begin_s) +
                                           " s");
    require(iv.t_begin_s >= t_prev_end_s, name + ": begins at " + std::to_string(iv.t_begin_s) +
                                              " s, before the previous one ends (" +
                                              std::to_string(t_prev_end_s) + " s)");
    t_prev_end_s = iv.t_end_s;
  }
}

// Scales v down to at most max_norm (direction kept).
Eigen::Vector3d clip_norm(const Eigen::Vector3d& v, double max_norm) {
  const double norm = v.norm();
  return norm > max_norm ? Eigen::Vector3d(v * (max_norm / norm)) : v;
}

}  // namespace

OperatorModel make_operator_model(OperatorScript script) {
  const HandImpedance& imp = script.impedance;
  require_range(imp.stiffness_N_per_m, kMaxHandStiffness_N_per_m, "stiffness_N_per_m");
  require_range(imp.damping_N_s_per_m, kMaxHandDamping_N_s_per_m, "damping_N_s_per_m");
  require_range(imp.rot_stiffness_Nm_per_rad, kMaxHandRotStiffness_Nm_per_rad,
                "rot_stiffness_Nm_per_rad");
  require_range(imp.rot_damping_Nm_s_per_rad, kMaxHandRotDamping_Nm_s_per_rad,
                "rot_damping_Nm_s_per_rad");
  require(std::isfinite(imp.max_force_N) && imp.max_force_N > 0.0, "max_force_N must be > 0");
  require(std::isfinite(imp.max_moment_Nm) && imp.max_moment_Nm > 0.0, "max_moment_Nm must be > 0");

  for (std::size_t i = 0; i < script.path.size(); ++i) {
    const Waypoint& w = script.path[i];
    const std::string name = "waypoint " + std::to_string(i + 1);
    require(std::isfinite(w.t_s) && w.p_base_m.allFinite() && w.R_base.allFinite(),
            name + ": values must be finite");
    require(i == 0 || w.t_s > script.path[i - 1].t_s,
            name + ": t = " + std::to_string(w.t_s) + " s not after the previous waypoint");
    require((w.R_base.transpose() * w.R_base - Eigen::Matrix3d::Identity()).norm() <
                    kOrthonormalTolerance &&
                w.R_base.determinant() > 0.0,
            name + ": R_base is not a rotation matrix");
  }
  check_intervals(script.segments, "segment");
  check_intervals(script.deadman_held, "dead-man interval");

  require(!uses_force(script.default_mode),
          "default_mode must be spring or off (a scripted wrench needs a segment's times)");
  bool spring_used = uses_spring(script.default_mode);
  for (std::size_t i = 0; i < script.segments.size(); ++i) {
    const HandSegment& seg = script.segments[i];
    spring_used = spring_used || uses_spring(seg.mode);
    require(seg.wrench_begin.allFinite() && seg.wrench_end.allFinite(),
            "segment " + std::to_string(i + 1) + ": wrench must be finite");
  }
  require(!spring_used || !script.path.empty(),
          "a spring mode is used but the path has no waypoints");
  return OperatorModel{std::move(script)};
}

Vector6 operator_wrench(const OperatorModel& model, double t_s, const PoseD& T_base_handle,
                        const Vector6& V_base_handle) {
  Vector6 F = Vector6::Zero();
  const HandMode mode = mode_at(model, t_s);
  if (uses_spring(mode)) {
    const HandImpedance& imp = model.script.impedance;
    const Reference ref = reference_at(model, t_s);
    const Eigen::Vector3d f_N =
        imp.stiffness_N_per_m * (ref.T_base_ref.p - T_base_handle.p) +
        imp.damping_N_s_per_m * (ref.V_base_ref.head<3>() - V_base_handle.head<3>());
    F.head<3>() = clip_norm(f_N, imp.max_force_N);
    if (imp.orientation) {
      const Eigen::Vector3d e =
          model::rotation_error(model::quaternion_from_rotation(ref.T_base_ref.R),
                                model::quaternion_from_rotation(T_base_handle.R));
      const Eigen::Vector3d m_Nm =
          imp.rot_stiffness_Nm_per_rad * 2.0 * e +
          imp.rot_damping_Nm_s_per_rad * (ref.V_base_ref.tail<3>() - V_base_handle.tail<3>());
      F.tail<3>() = clip_norm(m_Nm, imp.max_moment_Nm);
    }
  }
  if (uses_force(mode)) {
    const HandSegment* seg = segment_at(model, t_s);
    if (seg != nullptr) {
      const double s = (t_s - seg->t_begin_s) / (seg->t_end_s - seg->t_begin_s);
      F += seg->wrench_begin + s * (seg->wrench_end - seg->wrench_begin);
    }
  }
  return F;
}

std::uint32_t operator_din(const OperatorModel& model, double t_s) {
  return deadman_held(model, t_s) ? wire::kDinDeadmanHeld : 0U;
}

}  // namespace haptos::hand
