// fit_decay against an exact damped oscillation, one with a constant (Coulomb) friction added, and
// its refusal of a signal that does not oscillate.
#include "haptos/twins/phantom/decay_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace haptos::test::phantom {
namespace {

namespace tw = twins::phantom;

TEST(PhantomDecayFit, RecoversOmegaAndZetaOfAnExactFreeDecay) {
  // x = e^(−ζ ω t) cos(ω_d t + 0.3), sampled at 1 kHz for 1 s: 8 Hz, ζ = 0.1 like the HIL object.
  constexpr double kOmega_rad_per_s = 50.6;
  constexpr double kZeta = 0.1;
  constexpr double kRate_Hz = 1000.0;
  const double omega_d = kOmega_rad_per_s * std::sqrt(1.0 - kZeta * kZeta);
  std::vector<double> t;
  std::vector<double> x;
  for (int k = 0; k < 1000; ++k) {
    t.push_back(k / kRate_Hz);
    x.push_back(std::exp(-kZeta * kOmega_rad_per_s * t.back()) * std::cos(omega_d * t.back() + 0.3));
  }
  const tw::DecayFit f = tw::fit_decay(t, x);
  // The half cycles down to a quarter of the first: ln 4 / (π ζ / √(1 − ζ²)) + 1 = 5.4.
  EXPECT_GE(f.half_cycles, 5);
  // The zero crossings are interpolated linearly between 1 ms samples and the extrema are the
  // largest samples (within ω_d T / 2 of the true peak): both are good to a fraction of a percent.
  EXPECT_NEAR(f.omega_n_rad_per_s, kOmega_rad_per_s, 0.005 * kOmega_rad_per_s);
  EXPECT_NEAR(f.zeta, kZeta, 0.01 * kZeta);
}

TEST(PhantomDecayFit, AFrictionStopInTheTailDoesNotBiasZeta) {
  // The same decay, but once its envelope falls below 4 % of the start the swing dies within one
  // damped period (the amplitude scaled down linearly to zero), as the Coulomb friction the
  // compensation leaves stops a small swing in HIL: the stop must not enter ζ.
  constexpr double kOmega_rad_per_s = 50.6;
  constexpr double kZeta = 0.1;
  constexpr double kStick = 0.04;
  const double omega_d = kOmega_rad_per_s * std::sqrt(1.0 - kZeta * kZeta);
  const double period_s = 2.0 * 3.141592653589793 / omega_d;
  std::vector<double> t;
  std::vector<double> x;
  double t_stick_s = -1.0;
  for (int k = 0; k < 1000; ++k) {
    t.push_back(k * 1e-3);
    const double envelope = std::exp(-kZeta * kOmega_rad_per_s * t.back());
    if (t_stick_s < 0.0 && envelope < kStick) t_stick_s = t.back();
    const double fade =
        t_stick_s < 0.0 ? 1.0 : std::max(0.0, 1.0 - (t.back() - t_stick_s) / period_s);
    x.push_back(fade * envelope * std::cos(omega_d * t.back() + 0.3));
  }
  const tw::DecayFit f = tw::fit_decay(t, x);
  EXPECT_GE(f.half_cycles, 5);
  EXPECT_NEAR(f.zeta, kZeta, 0.01 * kZeta);
  EXPECT_NEAR(f.omega_n_rad_per_s, kOmega_rad_per_s, 0.005 * kOmega_rad_per_s);
}

TEST(PhantomDecayFit, SeparatesAConstantFrictionFromTheViscousDecay) {
  // m x'' + b x' + k x + F_c sgn(x') = 0: the 4 kHz object (m 50 g, k 128 N/m, ζ 0.1) released
  // from 10 mm with F_c = 10 mN (x_c = F_c / k = 78 µm), integrated by RK4 at 10 µs, sampled at
  // 4 kHz, up to the stop. The endpoint ratio over the half cycles down to a tenth (session 5's
  // fit) reads ζ 0.1195 here, +20 %.
  constexpr double kMass_kg = 0.05;
  constexpr double kStiffness_N_per_m = 128.0;
  constexpr double kZeta = 0.1;
  constexpr double kCoulomb_N = 0.010;
  constexpr double kX0_m = 0.010;
  constexpr double kStep_s = 1e-5;
  constexpr int kStepsPerSample = 25;  // 4 kHz
  constexpr int kSamples = 8000;       // 2 s
  const double omega = std::sqrt(kStiffness_N_per_m / kMass_kg);
  const double b = 2.0 * kZeta * std::sqrt(kStiffness_N_per_m * kMass_kg);
  double x = kX0_m;
  double v = 0.0;
  // Friction against the motion; at rest it holds the mass while the spring is below F_c.
  const auto accel = [&](double xs, double vs, double dir) {
    return (-kStiffness_N_per_m * xs - b * vs - kCoulomb_N * dir) / kMass_kg;
  };
  std::vector<double> t;
  std::vector<double> xs;
  for (int k = 0; k < kSamples; ++k) {
    t.push_back(k * kStep_s * kStepsPerSample);
    xs.push_back(x);
    for (int i = 0; i < kStepsPerSample; ++i) {
      // The direction of the half cycle: from the velocity, or at rest from the spring's pull.
      const double dir = v != 0.0 ? (v > 0.0 ? 1.0 : -1.0) : (x > 0.0 ? -1.0 : 1.0);
      if (v == 0.0 && std::abs(kStiffness_N_per_m * x) <= kCoulomb_N) break;  // stuck
      const double k1x = v, k1v = accel(x, v, dir);
      const double k2x = v + 0.5 * kStep_s * k1v, k2v = accel(x + 0.5 * kStep_s * k1x, k2x, dir);
      const double k3x = v + 0.5 * kStep_s * k2v, k3v = accel(x + 0.5 * kStep_s * k2x, k3x, dir);
      const double k4x = v + kStep_s * k3v, k4v = accel(x + kStep_s * k3x, k4x, dir);
      const double v_next = v + kStep_s / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      x += kStep_s / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      // A reversal ends the half cycle at rest: the next one starts with the other direction.
      v = (v_next > 0.0) != (v > 0.0) && v != 0.0 ? 0.0 : v_next;
    }
  }
  const tw::DecayFit f = tw::fit_decay(t, xs);
  // Down to a quarter of the first swing: 10, 7.1, 5.0, 3.5 mm (2.4 is below).
  EXPECT_GE(f.half_cycles, 4);
  // The extrema are the largest 4 kHz samples (within ω_d T / 2 = 0.36° of the peak: 2e-5 of A)
  // and the RK4 step's error is far below: 1 % of ζ and 10 µm of x_c hold with room.
  EXPECT_NEAR(f.zeta, kZeta, 0.01 * kZeta);
  EXPECT_NEAR(f.coulomb_offset, kCoulomb_N / kStiffness_N_per_m, 1e-5);
  // The swing about ±x_c crosses zero early or late by up to asin(x_c / A) / ω_d: 0.08 rad at the
  // last, 1 mm swing, against the 5π rad the crossings span: 1 %.
  EXPECT_NEAR(f.omega_n_rad_per_s, omega, 0.01 * omega);
}

TEST(PhantomDecayFit, NoOscillationGivesNoFit) {
  std::vector<double> t;
  std::vector<double> x;
  for (int k = 0; k < 500; ++k) {
    t.push_back(k * 1e-3);
    x.push_back(std::exp(-5.0 * t.back()));  // overdamped: never crosses zero
  }
  const tw::DecayFit f = tw::fit_decay(t, x);
  EXPECT_EQ(f.half_cycles, 0);
  EXPECT_EQ(f.omega_n_rad_per_s, 0.0);
}

}  // namespace
}  // namespace haptos::test::phantom
