// fit_decay against an exact damped oscillation, and its refusal of a signal that does not oscillate.
#include "haptos/twins/phantom/decay_fit.hpp"

#include <gtest/gtest.h>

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
  EXPECT_GE(f.half_cycles, 10);
  // The zero crossings are interpolated linearly between 1 ms samples and the extrema are the
  // largest samples (within ω_d T / 2 of the true peak): both are good to a fraction of a percent.
  EXPECT_NEAR(f.omega_n_rad_per_s, kOmega_rad_per_s, 0.005 * kOmega_rad_per_s);
  EXPECT_NEAR(f.zeta, kZeta, 0.01 * kZeta);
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
