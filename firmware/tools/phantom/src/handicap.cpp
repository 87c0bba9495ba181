#include "haptos/tools/phantom/handicap.hpp"

namespace haptos::tools::phantom {

using robot::QPos;
using safety::QFraction;

void handicap_reset(HandicapScore& s, QPos e_max_m) noexcept {
  s.mean_error_m = e_max_m;
  s.primed = true;
}

QFraction handicap_of(QPos mean_error_m, QPos e_max_m) noexcept {
  if (e_max_m.raw <= 0 || mean_error_m >= e_max_m) {
    return QFraction::one();
  }
  if (mean_error_m.raw <= 0) {
    return QFraction::zero();
  }
  return fx::div<QFraction>(mean_error_m, e_max_m);
}

QFraction handicap_update(HandicapScore& s, QPos error_m, QPos e_max_m,
                          QFraction alpha) noexcept {
  if (!s.primed) {
    handicap_reset(s, e_max_m);
  }
  s.mean_error_m += fx::mul<QPos>(alpha, fx::abs(error_m) - s.mean_error_m);
  return handicap_of(s.mean_error_m, e_max_m);
}

}  // namespace haptos::tools::phantom
