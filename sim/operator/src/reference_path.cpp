// The reference pose of the hand along the scripted waypoints (operator_model.hpp reference_at).
#include <algorithm>
#include <cstddef>

#include "haptos/operator/operator_model.hpp"

namespace haptos::hand {
namespace {

struct Blend {
  double s = 0.0;  // path parameter on the leg, 0..1
  double ds_dt_per_s = 0.0;
};

// Minimum-jerk rest-to-rest profile (Flash & Hogan 1985, J. Neurosci. 5:1688):
// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, ds/dτ = 30τ² − 60τ³ + 30τ⁴, τ = (t − t0) / T.
Blend blend(Interpolation interpolation, double tau, double T_s) {
  if (interpolation == Interpolation::kLinear) {
    return Blend{tau, 1.0 / T_s};
  }
  const double tau2 = tau * tau;
  const double tau3 = tau2 * tau;
  const double s = tau3 * (10.0 - 15.0 * tau + 6.0 * tau2);
  const double ds_dtau = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2);
  return Blend{s, ds_dtau / T_s};
}

PoseD pose_of(const Waypoint& w) {
  return PoseD{w.R_base, w.p_base_m};
}

}  // namespace

Reference reference_at(const OperatorModel& model, double t_s) {
  const std::vector<Waypoint>& path = model.script.path;
  Reference ref;
  if (path.empty()) {
    return ref;
  }
  if (t_s <= path.front().t_s) {
    ref.T_base_ref = pose_of(path.front());
    return ref;
  }
  if (t_s >= path.back().t_s) {
    ref.T_base_ref = pose_of(path.back());
    return ref;
  }
  // The leg [a, b) that contains t: the first waypoint later than t is b.
  const auto it_b = std::upper_bound(path.begin(), path.end(), t_s,
                                     [](double t, const Waypoint& w) { return t < w.t_s; });
  const Waypoint& b = *it_b;
  const Waypoint& a = *(it_b - 1);
  const double T_s = b.t_s - a.t_s;
  const Blend bl = blend(model.script.interpolation, (t_s - a.t_s) / T_s, T_s);

  const Eigen::Vector3d dp_m = b.p_base_m - a.p_base_m;
  ref.T_base_ref.p = a.p_base_m + bl.s * dp_m;
  ref.V_base_ref.head<3>() = bl.ds_dt_per_s * dp_m;

  // Orientation: rotate from R_a about the fixed axis k of R_b R_aᵀ = Rot(k, θ) by s θ (slerp),
  // angular velocity ṡ θ k in base axes.
  const Eigen::AngleAxisd leg(b.R_base * a.R_base.transpose());
  const Eigen::AngleAxisd partial(bl.s * leg.angle(), leg.axis());
  ref.T_base_ref.R = partial.toRotationMatrix() * a.R_base;
  ref.V_base_ref.tail<3>() = bl.ds_dt_per_s * leg.angle() * leg.axis();
  return ref;
}

HandMode mode_at(const OperatorModel& model, double t_s) {
  for (const HandSegment& seg : model.script.segments) {
    if (t_s >= seg.t_begin_s && t_s < seg.t_end_s) {
      return seg.mode;
    }
  }
  return model.script.default_mode;
}

bool deadman_held(const OperatorModel& model, double t_s) {
  return std::any_of(
      model.script.deadman_held.begin(), model.script.deadman_held.end(),
      [t_s](const DeadmanInterval& iv) { return t_s >= iv.t_begin_s && t_s < iv.t_end_s; });
}

}  // namespace haptos::hand
