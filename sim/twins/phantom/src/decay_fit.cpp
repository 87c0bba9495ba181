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
  if (crossings.size() < 3 || extrema.size() < 2) {
    return f;
  }
  constexpr double kPi = std::numbers::pi;
  const double half_period_s =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  double log_dec = 0.0;
  for (std::size_t k = 1; k < extrema.size(); ++k) {
    log_dec += std::log(extrema[k - 1] / extrema[k]);
  }
  log_dec /= static_cast<double>(extrema.size() - 1);
  f.zeta = log_dec / std::sqrt(kPi * kPi + log_dec * log_dec);
  f.omega_n_rad_per_s = kPi / half_period_s / std::sqrt(1.0 - f.zeta * f.zeta);
  f.half_cycles = static_cast<int>(crossings.size()) - 1;
  return f;
}

}  // namespace haptos::twins::phantom
