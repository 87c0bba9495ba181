// fit_decay against an exact damped oscillation, and its refusal of a signal that does not oscillate.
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
  // The half cycles down to a tenth of the first: ln 10 / (π ζ / √(1 − ζ²)) + 1 = 8.3.
  EXPECT_GE(f.half_cycles, 8);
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
  EXPECT_GE(f.half_cycles, 8);
  EXPECT_NEAR(f.zeta, kZeta, 0.01 * kZeta);
  EXPECT_NEAR(f.omega_n_rad_per_s, kOmega_rad_per_s, 0.005 * kOmega_rad_per_s);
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
