// Texture and roughness in closed loop (phantom_rig.hpp): the spectrum of the normal force the
// motors apply shows the texture frequency f (seed 003 eq. 14); the tangential force is
// μ λ |Ẋ_t| (003 eq. 13 with the normal force as the load); the four experiments of 003 Table 1
// on the circle of §6.1, which lies on the seed plane φ = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/surface.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"
#include "phantom_rig.hpp"

namespace haptos::test::phantom {
namespace {

namespace tp = tools::phantom;
namespace tw = twins::phantom;
constexpr double kPlaneZ_m = 0.020 - tw::kL2_m;
constexpr double kTwoPi = 6.283185307179586;

Eigen::Vector3d ik(const Eigen::Vector3d& p) {
  Eigen::Vector3d q;
  EXPECT_TRUE(tw::phantom_ik(p, q));
  return q;
}

// The force the motors' torques exert at the tip, base axes: J_lin⁻ᵀ τ (J from the closed form of
// 003 eq. 18 by differences of phantom_fk).
Eigen::Vector3d tip_force(const Eigen::Vector3d& q, const Eigen::Vector3d& tau) {
  constexpr double kStep = 1e-7;
  Eigen::Matrix3d J;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d dq = Eigen::Vector3d::Zero();
    dq[j] = kStep;
    J.col(j) = (tw::phantom_fk(q + dq) - tw::phantom_fk(q - dq)) / (2.0 * kStep);
  }
  return J.transpose().fullPivLu().solve(tau);
}

// |DFT| of x (sampled every dt) at frequency f, mean removed.
double amplitude_at(const std::vector<double>& x, double dt, double f) {
  double mean = 0.0;
  for (const double v : x) mean += v;
  mean /= x.size();
  std::complex<double> acc = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    acc += (x[k] - mean) * std::polar(1.0, -kTwoPi * f * k * dt);
  }
  return 2.0 * std::abs(acc) / x.size();
}

double peak_frequency(const std::vector<double>& x, double dt, double f_max) {
  const double resolution = 1.0 / (x.size() * dt);
  double best_f = 0.0, best_a = 0.0;
  for (double f = resolution; f <= f_max; f += resolution / 4.0) {
    const double a = amplitude_at(x, dt, f);
    if (a > best_a) {
      best_a = a;
      best_f = f;
    }
  }
  return best_f;
}

struct TextureRun {
  double peak_Hz = 0.0;
  double amplitude_N = 0.0;
};

TextureRun press_with_texture(std::int32_t preset, double f_Hz) {
  RigOptions o;
  o.tool_id = tp::kPhantomContactToolId;
  const Eigen::Vector3d p0(0.14, 0.0, kPlaneZ_m + 0.003);
  o.q0_rad = ik(p0);
  o.params = {{tp::kParamStiffness_N_per_m, 800},
              {tp::kParamDamping_mN_s_per_m, 2000},
              {tp::kParamSurfacePreset, preset}};
  PhantomRig rig(o);
  // Pressing with ~2.5 N: more than the texture's 2 Amp / |J_φ| ≈ 1.9 N push, so the tip stays
  // on the object through every texture period.
  const HandFn hand = spring_hand(
      [&](double) { return Eigen::Vector3d(p0[0], p0[1], kPlaneZ_m - 0.012); }, 250.0, 1.0, 3.0);
  std::vector<double> fz;
  std::int32_t changes_after_contact = -1;
  rig.run(5.0, hand, [&](const RigSample& s) {
    if (s.t_s < 1.0) {
      changes_after_contact = s.words[tp::kContactPhaseChanges];
      return;
    }
    fz.push_back(tip_force(s.q_rad, s.tau_applied_Nm)[2]);
    EXPECT_NE(s.words[tp::kContactPhase], static_cast<std::int32_t>(tp::Phase::kFree)) << s.t_s;
  });
  TextureRun r;
  r.peak_Hz = peak_frequency(fz, 1e-3, 5.0);
  r.amplitude_N = amplitude_at(fz, 1e-3, f_Hz);
  return r;
}

TEST(PhantomSurfaceLoop, ForceSpectrumShowsTheTextureFrequency) {
  // Table 1's experiments 2 (f = 0.5 Hz) and 3 (1.5 Hz), pressed at rest; 4 s of force give a
  // 0.25 Hz resolution.
  const TextureRun slow = press_with_texture(2, 0.5);
  const TextureRun fast = press_with_texture(3, 1.5);
  EXPECT_NEAR(slow.peak_Hz, 0.5, 0.125);
  EXPECT_NEAR(fast.peak_Hz, 1.5, 0.125);
  // The texture torque Amp sin(2πft) along J_φ / |J_φ| is a normal force of F = Amp / |J_φ|
  // (|J_φ| ≈ 0.16 m/rad here: ~0.9 N). It lifts the tip against the hand (250 N/m) and the
  // object (800 N/m), whose spring gives back k / (k + K_hand) of it: the motors' net normal
  // force varies by F K_hand / (k + K_hand) ≈ 0.22 N (measured 0.29 N).
  EXPECT_GT(slow.amplitude_N, 0.15);
  EXPECT_GT(fast.amplitude_N, 0.15);
  RecordProperty("peak_Hz_exp2", std::to_string(slow.peak_Hz));
  RecordProperty("peak_Hz_exp3", std::to_string(fast.peak_Hz));
  RecordProperty("amplitude_N_exp2", std::to_string(slow.amplitude_N));
  RecordProperty("amplitude_N_exp3", std::to_string(fast.amplitude_N));
}

// One slide along y at 20 mm/s with roughness only (preset 1: no texture; μ set), the load the
// contact's normal force; returns mean f_T / (λ |Ẋ_t|) over the slide, and λ.
std::pair<double, double> slide_coefficient(std::int32_t mu_ppm, double hand_K_N_per_m) {
  RigOptions o;
  o.tool_id = tp::kPhantomContactToolId;
  const Eigen::Vector3d p0(0.14, 0.0, kPlaneZ_m + 0.003);
  o.q0_rad = ik(p0);
  o.params = {
      {tp::kParamStiffness_N_per_m, 800},
      {tp::kParamDamping_mN_s_per_m, 2000},
      {tp::kParamSurfacePreset, 1},
      {tp::kParamMu_ppm, mu_ppm},
      {tp::kParamRoughnessLoad, static_cast<std::int32_t>(tp::RoughnessLoad::kNormalForce)}};
  PhantomRig rig(o);
  const HandFn hand = spring_hand(
      [&](double t) {
        return Eigen::Vector3d(p0[0], std::clamp((t - 0.5) / 2.0, 0.0, 1.0) * -0.04,
                               kPlaneZ_m - 0.008);
      },
      hand_K_N_per_m, 1.0, 3.0);
  double ratio = 0.0, lambda = 0.0;
  int n = 0;
  rig.run(2.5, hand, [&](const RigSample& s) {
    if (s.t_s < 1.0 || s.t_s > 2.3) {
      return;
    }
    const double v_t = std::hypot(s.v_m_per_s[0], s.v_m_per_s[1]);
    const double l = s.words[tp::kContactLambda_mN] / 1e3;
    ratio += (s.words[tp::kContactTangential_uN] / 1e6) / (l * v_t);
    lambda += l;
    ++n;
  });
  return {ratio / n, lambda / n};
}

TEST(PhantomSurfaceLoop, TangentialForceScalesWithMuAndNormalLoad) {
  // μ 0.5 and 1.0 (Table 1's 0.015 gives 0.2 mN at this speed: below what the test resolves), two
  // hand loads. Each run's f_T / (λ |Ẋ_t|) is its μ: the tool's velocity is its own 100 Hz
  // estimate, the plant's true tangential speed here, 20 mm/s ± the hand's wobble: 5 %.
  const auto [c1, l1] = slide_coefficient(500'000, 100.0);
  const auto [c2, l2] = slide_coefficient(1'000'000, 100.0);
  const auto [c3, l3] = slide_coefficient(500'000, 250.0);
  EXPECT_NEAR(c1, 0.5, 0.025);
  EXPECT_NEAR(c2, 1.0, 0.05);
  EXPECT_NEAR(c3, 0.5, 0.025);
  EXPECT_GT(l3, 1.5 * l1);  // the heavier press is a larger load, and f_T followed it
  RecordProperty("mu_0.5_load_N", std::to_string(l1));
  RecordProperty("mu_0.5_coefficient", std::to_string(c1));
  RecordProperty("mu_1.0_coefficient", std::to_string(c2));
  RecordProperty("mu_0.5_heavy_load_N", std::to_string(l3));
  RecordProperty("mu_0.5_heavy_coefficient", std::to_string(c3));
}

struct CircleRun {
  double texture_peak_Hz = 0.0;
  double tangential_max_N = 0.0;
  double texture_max_Nm = 0.0;
  double phi_min_m = 0.0;
  int frees_after_contact = 0;
  bool faulted = false;
};

// 003 §6.1: the hand draws the circle (r = 25 mm, 4 s period, 5 s) on the plane S_t with the
// surface of one Table-1 row; experiment 4 on a deforming (dynamic) object.
CircleRun table1_experiment(std::int32_t experiment) {
  RigOptions o;
  o.tool_id = tp::kPhantomContactToolId;
  const Eigen::Vector3d start = tw::circle_point_m(tp::kCircleRadius_m, 0.0);
  o.q0_rad = ik(start + Eigen::Vector3d(0.0, 0.0, 0.001));
  o.params = {{tp::kParamStiffness_N_per_m, 800},
              {tp::kParamDamping_mN_s_per_m, 2000},
              {tp::kParamSurfacePreset, experiment},
              {tp::kParamEpsilon_um, 2000}};
  if (experiment == 4) {
    o.params.insert(o.params.end(), {{tp::kParamObject, 1},
                                     {tp::kParamMass_mg, 50'000},
                                     {tp::kParamStiffness_N_per_m, 128},
                                     {tp::kParamDamping_mN_s_per_m, 1500},
                                     {tp::kParamEpsilon_um, 2000}});
  }
  PhantomRig rig(o);
  const HandFn hand = spring_hand(
      [&](double t) -> Eigen::Vector3d {
        return tw::circle_point_m(tp::kCircleRadius_m,
                                  std::min(t, tp::kCircleDuration_s) / tp::kCirclePeriod_s) +
               Eigen::Vector3d(0.0, 0.0, -0.012);
      },
      250.0, 2.0, 3.0);
  CircleRun r;
  std::vector<double> texture;
  bool touched = false;
  std::int32_t last_phase = 0;
  rig.run(tp::kCircleDuration_s, hand, [&](const RigSample& s) {
    const std::int32_t phase = s.words[tp::kContactPhase];
    touched = touched || phase != 0;
    if (touched && phase == 0 && last_phase != 0) {
      ++r.frees_after_contact;
    }
    last_phase = phase;
    r.faulted = r.faulted || s.safety == safety::SafetyState::kFault;
    r.phi_min_m = std::min(r.phi_min_m, s.words[tp::kContactPhi_um] / 1e6);
    r.tangential_max_N = std::max(r.tangential_max_N, s.words[tp::kContactTangential_uN] / 1e6);
    r.texture_max_Nm = std::max(r.texture_max_Nm, s.words[tp::kContactTexture_uNm] / 1e6);
    if (s.t_s >= 1.0) {
      texture.push_back(s.words[tp::kContactTexture_uNm] / 1e6);
    }
  });
  r.texture_peak_Hz = peak_frequency(texture, 1e-3, 5.0);
  return r;
}

TEST(PhantomSurfaceLoop, Table1ExperimentsOnTheCircle) {
  const CircleRun e1 = table1_experiment(1);
  const CircleRun e2 = table1_experiment(2);
  const CircleRun e3 = table1_experiment(3);
  const CircleRun e4 = table1_experiment(4);
  for (const CircleRun* r : {&e1, &e2, &e3, &e4}) {
    EXPECT_FALSE(r->faulted);
    EXPECT_EQ(r->frees_after_contact, 0);  // stable switching: once on the surface, it stays
  }
  EXPECT_EQ(e1.texture_max_Nm, 0.0);
  EXPECT_EQ(e1.tangential_max_N, 0.0);
  // Texture 2 Amp = 0.3 N·m peak; its frequency over the 4 s after contact (0.25 Hz resolution).
  EXPECT_NEAR(e2.texture_max_Nm, 0.3, 1e-3);
  EXPECT_NEAR(e2.texture_peak_Hz, 0.5, 0.125);
  EXPECT_NEAR(e3.texture_peak_Hz, 1.5, 0.125);
  EXPECT_GT(e2.tangential_max_N, 0.0);
  // Experiment 4: the deformable object yields well past ε (phase c) and holds the tip.
  EXPECT_LT(e4.phi_min_m, -0.002);
  EXPECT_LT(e4.phi_min_m, 2.0 * e2.phi_min_m);
  RecordProperty("exp4_deformation_mm", std::to_string(e4.phi_min_m * 1e3));
  RecordProperty("exp2_deformation_mm", std::to_string(e2.phi_min_m * 1e3));
  RecordProperty("exp2_tangential_max_mN", std::to_string(e2.tangential_max_N * 1e3));
}

}  // namespace
}  // namespace haptos::test::phantom
