#include "haptos/twins/phantom/decay_fit.hpp"

#include <cmath>
#include <cstddef>
#include <numbers>

namespace haptos::twins::phantom {

DecayFit fit_decay(const std::vector<double>& t_s, const std::vector<double>& x) {
  std::vector<double> crossings;
  std::vector<double> extrema;  // |x| at its extreme within each complete half cycle
  double extreme = 0.0;
  for (std::size_t k = 1; k < x.size() && k < t_s.size(); ++k) {
    if ((x[k - 1] < 0.0) != (x[k] < 0.0)) {
      const double frac = x[k - 1] / (x[k - 1] - x[k]);
      crossings.push_back(t_s[k - 1] + frac * (t_s[k] - t_s[k - 1]));
      if (crossings.size() > 1) {
        extrema.push_back(std::abs(extreme));
      }
      extreme = 0.0;
    }
    if (!crossings.empty() && std::abs(x[k]) > std::abs(extreme)) {
      extreme = x[k];
    }
  }
  DecayFit f;
  // The leading half cycles down to kDecayFloor of the first extremum (decay_fit.hpp).
  std::size_t used = 0;
  while (used < extrema.size() && !extrema.empty() && extrema[used] >= kDecayFloor * extrema[0]) {
    ++used;
  }
  if (crossings.size() < 3 || used < 2) {
    return f;
  }
  constexpr double kPi = std::numbers::pi;
  // Half cycle k lies between crossings k and k + 1: `used` of them span crossings 0 .. used.
  const double half_period_s = (crossings[used] - crossings.front()) / static_cast<double>(used);
  // A_{n+1} = r A_n − (1 + r) x_c by least squares over the successive pairs (decay_fit.hpp).
  double mean_a = 0.0;
  double mean_b = 0.0;
  const auto pairs = static_cast<double>(used - 1);
  for (std::size_t n = 0; n + 1 < used; ++n) {
    mean_a += extrema[n] / pairs;
    mean_b += extrema[n + 1] / pairs;
  }
  double cov = 0.0;
  double var = 0.0;
  for (std::size_t n = 0; n + 1 < used; ++n) {
    cov += (extrema[n] - mean_a) * (extrema[n + 1] - mean_b);
    var += (extrema[n] - mean_a) * (extrema[n] - mean_a);
  }
  // Two half cycles give one pair: no slope, the plain ratio (x_c = 0).
  const double ratio = used < 3 || var <= 0.0 ? extrema[1] / extrema[0] : cov / var;
  if (!(ratio > 0.0)) {
    return f;
  }
  const double log_dec = -std::log(ratio);
  f.coulomb_offset = used < 3 || var <= 0.0 ? 0.0 : -(mean_b - ratio * mean_a) / (1.0 + ratio);
  f.zeta = log_dec / std::sqrt(kPi * kPi + log_dec * log_dec);
  f.omega_n_rad_per_s = kPi / half_period_s / std::sqrt(1.0 - f.zeta * f.zeta);
  f.half_cycles = static_cast<int>(used);
  return f;
}

}  // namespace haptos::twins::phantom
