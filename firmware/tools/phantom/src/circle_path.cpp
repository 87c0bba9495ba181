#include "haptos/tools/phantom/circle_path.hpp"

#include "haptos/fx/atan2.hpp"
#include "haptos/fx/sqrt.hpp"
#include "haptos/fx/trig.hpp"
#include "haptos/tools/phantom/constraint.hpp"

namespace haptos::tools::phantom {
namespace {

constexpr fx::Q<28> kTwoPi = fx::Q<28>::from_double(6.283185307179586);
constexpr QJointPos kHalfPi = QJointPos::from_double(1.5707963267948966);
constexpr QPos kTwoL = QPos::from_double(2.0 * kL1_m);
using QRatio = fx::Q<30>;

}  // namespace

fx::Vec<3, QPos> circle_centre_m() noexcept {
  static constexpr fx::Vec<3, QPos> kCentre{{QPos::from_double(kL1_m + kCircleK_m),
                                             QPos::from_double(kCircleH_m),
                                             QPos::from_double(kCircleY0_m - kL2_m)}};
  return kCentre;
}

fx::Vec<3, QPos> circle_point_m(QPos radius_m, fx::Q<30> phase_turns) noexcept {
  const fx::SinCos sc = fx::sincos(fx::mul<fx::Q<28>>(kTwoPi, phase_turns));
  fx::Vec<3, QPos> p = circle_centre_m();
  p[0] += fx::mul<QPos>(radius_m, sc.sin);
  p[1] += fx::mul<QPos>(radius_m, sc.cos);
  return p;
}

bool phantom_ik(const fx::Vec<3, QPos>& p_m, JointArray<QJointPos>& q_rad) noexcept {
  const QPos rho = fx::sqrt(fx::mul<QPos>(p_m[0], p_m[0]) + fx::mul<QPos>(p_m[1], p_m[1]));
  const QPos d = fx::sqrt(fx::mul<QPos>(rho, rho) + fx::mul<QPos>(p_m[2], p_m[2]));
  if (d >= kTwoL || d.raw == 0) {
    return false;
  }
  const QRatio c_gamma = fx::div<QRatio>(d, kTwoL);
  const QRatio s_gamma = fx::sqrt(QRatio::one() - fx::mul<QRatio>(c_gamma, c_gamma));
  const QJointPos gamma = fx::atan2<QJointPos>(s_gamma, c_gamma);
  const QJointPos beta = fx::atan2<QJointPos>(p_m[2], rho);
  const QJointPos q2 = beta + gamma;
  const QJointPos q3 = beta - gamma + kHalfPi;
  q_rad[0] = rho.raw == 0 ? QJointPos::zero() : fx::atan2<QJointPos>(p_m[1], p_m[0]);
  q_rad[1] = q2;
  q_rad[2] = q3 - q2;
  return true;
}

}  // namespace haptos::tools::phantom
