// The PHANToM contact tool's HIL checks (issue 9; seed 003 §5.3, eq. 9, 13, 14; seed 001 eq. 12),
// from the plant's true joint state and the firmware's telemetry words (contact_tool.hpp), over the
// [expect] window unless a key says otherwise:
//   phi_max_um                  max |φ(q)| of the plant (the tool's object, sim/twins/phantom)  <=
//   phase_changes_max           phase changes since selection (word 9) at the end of the run    <=
//   phi_drift_um                |mean φ over the window's last fifth − over its first fifth|    <=
//   lambda_twin_max_mN          max |λ (word 2) − the double twin's constrained Lagrangian at the
//                               plant's (q, q̇) of the step the cycle answered|, contact phases  <=
//   release_s                   (input) the hand lets go: the dynamic object's free decay starts
//   omega_error_percent         |ω_n fitted to φ(t) after release_s − √(k/m)| / √(k/m)           <=
//   zeta_error_percent          |ζ fitted − b / (2√(km))| / ζ, ζ from the slope of successive
//                               half-cycle extrema with the device's constant friction separated
//                               (twins/phantom/decay_fit.hpp)                                   <=
//   texture_peak_error_percent  |the peak of the spectrum of the card's joint-2 torque in
//                               [f/2, 2f] − f| / f, f the preset's texture frequency            <=
//   roughness_error_percent     |Σ|f_T| / Σ μ·load·|Ẋ_t| − 1| over the cycles sliding faster than
//                               5 mm/s (words 8, 7; Ẋ_t the plant tip's speed in the tangent
//                               plane; μ the preset's or mu_ppm) — 003 eq. 13's proportionality  <=
//   roughness_split_s           (input) the roughness check twice, before and after this time
//                               (two loads in one run), each phase within the bound
//   motor_theta0, thermal_limiting, fault_code, thermal_derate_max, dock_idle: the device's
//                               faults and limits (checks_phantom.hpp)
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "checks_phantom.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/surface.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"
#include "haptos/twins/phantom/decay_fit.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {
namespace {

namespace tp = tools::phantom;
namespace tw = twins::phantom;
using namespace phantom_checks;

constexpr double kMicro = 1e-6;
constexpr double kMilli = 1e-3;
constexpr double kPercent = 100.0;
constexpr double kPi = 3.141592653589793;
constexpr double kSlideMin_m_per_s = 0.005;
constexpr double kEdgeFraction = 0.2;  // phi_drift_um: the window's first and last fifth
constexpr int kMinHalfCycles = 4;
constexpr int kSpectrumPoints = 400;

double contact_param(const scenario::Scenario& s, std::uint16_t id) {
  return param(s, tp::kContactToolParams, tp::kContactParams, id);
}

tw::ConstraintD constraint_of(const scenario::Scenario& s) {
  tw::ConstraintD c;
  c.shape = static_cast<tw::Shape>(static_cast<int>(contact_param(s, tp::kParamShape)));
  c.level_m = contact_param(s, tp::kParamLevel_um) * kMicro;
  const Eigen::Vector3d v(contact_param(s, tp::kParamVecX), contact_param(s, tp::kParamVecY),
                          contact_param(s, tp::kParamVecZ));
  c.normal = v.norm() > 0.0 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitZ();
  c.centre_m = v * kMicro;
  return c;
}

tw::ObjectD object_of(const scenario::Scenario& s) {
  tw::ObjectD o;
  o.kind = static_cast<tw::ObjectKind>(static_cast<int>(contact_param(s, tp::kParamObject)));
  o.m_kg = contact_param(s, tp::kParamMass_mg) * kMicro;
  o.b_N_s_per_m = contact_param(s, tp::kParamDamping_mN_s_per_m) * kMilli;
  o.k_N_per_m = contact_param(s, tp::kParamStiffness_N_per_m);
  o.lead_s = 0.5 / static_cast<double>(s.run.rate_Hz);  // the firmware's hold lead, T / 2
  return o;
}

// The frequency in [f_lo, f_hi] where the Hann-windowed, mean-removed signal's spectrum peaks
// (a fine scan of the DTFT: the window is a few periods long, far too short for FFT bins).
double spectrum_peak_Hz(const std::vector<double>& x, double dt_s, double f_lo, double f_hi) {
  if (x.size() < 2) {
    return 0.0;
  }
  double mean = 0.0;
  for (const double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  const double n = static_cast<double>(x.size());
  double best_f = f_lo;
  double best = -1.0;
  for (int i = 0; i <= kSpectrumPoints; ++i) {
    const double f = f_lo + (f_hi - f_lo) * i / kSpectrumPoints;
    std::complex<double> acc(0.0, 0.0);
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double w = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(k) / (n - 1.0));
      acc += w * (x[k] - mean) * std::polar(1.0, -2.0 * kPi * f * static_cast<double>(k) * dt_s);
    }
    if (std::abs(acc) > best) {
      best = std::abs(acc);
      best_f = f;
    }
  }
  return best_f;
}

void check_contact(const scenario::Scenario& s, const RunTrace& trace,
                   std::vector<CheckResult>& out) {
  const model::RobotModelD& robot = phantom_checks::robot();
  model::RobotDataD data = model::make_data(robot);
  const tw::ConstraintD c = constraint_of(s);
  const tw::ObjectD obj = object_of(s);
  const auto phi_of = [&](const StepSample& st) {
    model::JointVector q = joints3(st.q_rad), qd = joints3(st.qd_rad_per_s);
    return tw::evaluate_constraint(robot, data, c, q, qd);
  };

  std::vector<double> t_win, phi_win;
  double phi_max = 0.0;
  for (const StepSample& st : trace.steps) {
    if (!in_window(s, st.t_s)) continue;
    const double phi = phi_of(st).phi_m;
    phi_max = std::max(phi_max, std::abs(phi));
    t_win.push_back(st.t_s);
    phi_win.push_back(phi);
  }
  if (const auto limit = scenario::tool_expect(s, "phi_max_um")) {
    out.push_back(bound("phantom_phi_max", phi_max / kMicro, *limit, "um"));
  }
  if (const auto limit = scenario::tool_expect(s, "phi_drift_um")) {
    const std::size_t edge = static_cast<std::size_t>(kEdgeFraction * phi_win.size());
    double first = 0.0, last = 0.0;
    for (std::size_t i = 0; i < edge; ++i) {
      first += phi_win[i];
      last += phi_win[phi_win.size() - 1 - i];
    }
    const double drift = edge > 0 ? std::abs(last - first) / static_cast<double>(edge) : 0.0;
    out.push_back(bound("phantom_phi_drift", drift / kMicro, *limit, "um"));
  }
  if (const auto limit = scenario::tool_expect(s, "phase_changes_max")) {
    const double changes =
        trace.telemetry.empty() ? 0.0 : trace.telemetry.back().tool_state[tp::kContactPhaseChanges];
    out.push_back(bound("phantom_phase_changes", changes, *limit, "changes"));
  }
  const auto lambda_limit = scenario::tool_expect(s, "lambda_twin_max_mN");
  const auto rough_limit = scenario::tool_expect(s, "roughness_error_percent");
  double lambda_worst = 0.0;
  // roughness_split_s: the sums before and after it, each phase its own check.
  const auto split_s = scenario::tool_expect(s, "roughness_split_s");
  std::array<double, 2> f_t_sum{}, model_sum{}, load_sum{};
  std::array<std::size_t, 2> n_slide{};
  const double mu_ppm = contact_param(s, tp::kParamMu_ppm);
  const auto preset = static_cast<std::size_t>(contact_param(s, tp::kParamSurfacePreset));
  const tp::SurfacePreset& table = tp::kSurfacePresets[std::min(preset, tp::kSurfacePresetCount - 1)];
  const double mu = (mu_ppm >= 0.0 ? mu_ppm : table.mu_ppm) * kMicro;
  for (const TelemetrySample& tm : trace.telemetry) {
    if (tm.step < 0 || static_cast<std::size_t>(tm.step) >= trace.steps.size()) continue;
    const StepSample& st = trace.steps[static_cast<std::size_t>(tm.step)];
    if (!in_window(s, st.t_s) || tm.tool_state[tp::kContactPhase] == 0) continue;
    const tw::ConstraintEvalD e = phi_of(st);
    if (lambda_limit) {
      model::JointVector q = joints3(st.q_rad), qd = joints3(st.qd_rad_per_s);
      const tw::ContactForceD f = tw::constrained_lagrangian(robot, data, e, obj, q, qd);
      lambda_worst =
          std::max(lambda_worst, std::abs(tm.tool_state[tp::kContactLambda_mN] * kMilli - f.lambda_N));
    }
    const Eigen::Vector3d v = eig(st.v_handle_m_per_s);
    const Eigen::Vector3d v_t = v - e.n_base * e.n_base.dot(v);
    if (rough_limit && v_t.norm() > kSlideMin_m_per_s) {
      const std::size_t ph = split_s && st.t_s >= *split_s ? 1 : 0;
      f_t_sum[ph] += tm.tool_state[tp::kContactTangential_uN] * kMicro;
      ++n_slide[ph];
      load_sum[ph] += tm.tool_state[tp::kContactLoad_mN] * kMilli;
      model_sum[ph] += mu * tm.tool_state[tp::kContactLoad_mN] * kMilli * v_t.norm();
    }
  }
  if (lambda_limit) {
    out.push_back(bound("phantom_lambda_vs_twin", lambda_worst / kMilli, *lambda_limit, "mN"));
  }
  for (std::size_t ph = 0; rough_limit && ph < (split_s ? 2U : 1U); ++ph) {
    const double err = model_sum[ph] > 0.0 ? std::abs(f_t_sum[ph] / model_sum[ph] - 1.0) * kPercent
                                           : kPercent;
    const std::string name = split_s ? "phantom_roughness_phase" + std::to_string(ph + 1)
                                     : std::string("phantom_roughness_mu_load_speed");
    CheckResult r = bound(name, err, *rough_limit, "%");
    const double n = static_cast<double>(std::max<std::size_t>(n_slide[ph], 1));
    r.detail += " (sum |f_T| " + std::to_string(f_t_sum[ph]) + " N, sum mu load |v_t| " +
                std::to_string(model_sum[ph]) + " N over " + std::to_string(n_slide[ph]) +
                " cycles; mean |f_T| " + std::to_string(f_t_sum[ph] / n * 1e3) + " mN, mean load " +
                std::to_string(load_sum[ph] / n) + " N, mu " + std::to_string(mu) + ")";
    r.pass = r.pass && n_slide[ph] > 0;
    out.push_back(r);
  }
  if (const auto limit = scenario::tool_expect(s, "texture_peak_error_percent")) {
    const double f_Hz = table.f_mHz * kMilli;
    std::vector<double> tau2;
    for (const StepSample& st : trace.steps) {
      if (in_window(s, st.t_s)) tau2.push_back(st.tau_dac_Nm[1]);
    }
    const double peak = f_Hz > 0.0 ? spectrum_peak_Hz(tau2, 1.0 / trace.rate_Hz, 0.5 * f_Hz, 2.0 * f_Hz)
                                   : 0.0;
    const double err = f_Hz > 0.0 ? std::abs(peak - f_Hz) / f_Hz * kPercent : kPercent;
    CheckResult r = bound("phantom_texture_peak", err, *limit, "%");
    r.detail += " (peak " + std::to_string(peak) + " Hz, texture f " + std::to_string(f_Hz) + " Hz)";
    out.push_back(r);
  }
  check_device_faults(s, trace, out);
  const auto omega_limit = scenario::tool_expect(s, "omega_error_percent");
  const auto zeta_limit = scenario::tool_expect(s, "zeta_error_percent");
  if (omega_limit || zeta_limit) {
    const double release_s = expect_or(s, "release_s", s.expect.window_t0_s);
    std::vector<double> t_free, phi_free;
    for (std::size_t i = 0; i < t_win.size(); ++i) {
      if (t_win[i] >= release_s) {
        t_free.push_back(t_win[i]);
        phi_free.push_back(phi_win[i]);
      }
    }
    const tw::DecayFit fit = tw::fit_decay(t_free, phi_free);
    const double omega_n = std::sqrt(obj.k_N_per_m / obj.m_kg);
    const double zeta = obj.b_N_s_per_m / (2.0 * std::sqrt(obj.k_N_per_m * obj.m_kg));
    const bool enough = fit.half_cycles >= kMinHalfCycles;
    if (omega_limit) {
      CheckResult r = bound("phantom_dynamic_omega_n",
                            enough ? std::abs(fit.omega_n_rad_per_s - omega_n) / omega_n * kPercent : kPercent,
                            *omega_limit, "%");
      r.detail += " (omega_n " + std::to_string(fit.omega_n_rad_per_s) + " vs " + std::to_string(omega_n) +
                  " rad/s, " + std::to_string(fit.half_cycles) + " half cycles)";
      out.push_back(r);
    }
    if (zeta_limit) {
      CheckResult r = bound("phantom_dynamic_zeta",
                            enough ? std::abs(fit.zeta - zeta) / zeta * kPercent : kPercent,
                            *zeta_limit, "%");
      // The device's residual friction the fit separated (decay_fit.hpp): x_c and k x_c.
      r.detail += " (zeta " + std::to_string(fit.zeta) + " vs " + std::to_string(zeta) +
                  "; friction offset x_c " + std::to_string(fit.coulomb_offset / kMicro) +
                  " um = " + std::to_string(fit.coulomb_offset * obj.k_N_per_m / kMilli) + " mN)";
      out.push_back(r);
    }
  }
}

}  // namespace

ToolChecker phantom_contact_checker() {
  return {"phantom-contact",
          {"phi_max_um", "phi_drift_um", "phase_changes_max", "lambda_twin_max_mN", "release_s",
           "omega_error_percent", "zeta_error_percent", "texture_peak_error_percent",
           "roughness_error_percent", "roughness_split_s", kDeviceFaultKeys[0], kDeviceFaultKeys[1],
           kDeviceFaultKeys[2], kDeviceFaultKeys[3], kDeviceFaultKeys[4]},
          &check_contact};
}

}  // namespace haptos::simboard
