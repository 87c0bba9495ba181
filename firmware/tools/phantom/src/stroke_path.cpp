#include "haptos/tools/phantom/stroke_path.hpp"

#include "haptos/fx/trig.hpp"
#include "haptos/tools/phantom/circle_path.hpp"

namespace haptos::tools::phantom {
namespace {

using robot::QForce;
using QS = fx::Q<30>;
using QPoly = fx::Q<26>;  // 10 − 15τ + 6τ² ∈ [1, 10]
using QShape = fx::Q<28>;
constexpr fx::Q<28> kTwoPi = fx::Q<28>::from_double(6.283185307179586);
constexpr QPoly kTen = QPoly::from_int(10);
constexpr QPoly kFifteen = QPoly::from_int(15);
constexpr QPoly kSix = QPoly::from_int(6);
constexpr QS kHalfTurn = QS::from_double(0.5);
constexpr QShape kHeadShape = QShape::from_double(kStrokeHeadShape);
constexpr QForce kPress = QForce::from_double(kCirclePress_N);
constexpr QForce kPressAmp = QForce::from_double(kCirclePressAmp_N);
constexpr QForce kThin = QForce::from_double(kStrokeThin_N);
constexpr QForce kThickMinusThin = QForce::from_double(kStrokeThick_N - kStrokeThin_N);
constexpr std::size_t kControlPoints = 4;

}  // namespace

QS min_jerk(QS tau) noexcept {
  const QS t = fx::clamp(tau, QS::zero(), QS::one());
  const QPoly poly = kTen - fx::mul<QPoly>(kFifteen, t) + fx::mul<QPoly>(kSix, fx::mul<QS>(t, t));
  const QS t3 = fx::mul<QS>(t, fx::mul<QS>(t, t));
  return fx::clamp(fx::mul<QS>(poly, t3), QS::zero(), QS::one());
}

PenPoint circle_pen(robot::QPos radius_m, QS phase_turns) noexcept {
  PenPoint out;
  out.p_m = circle_point_m(radius_m, phase_turns);
  const fx::SinCos sc = fx::sincos(fx::mul<fx::Q<28>>(kTwoPi, phase_turns));
  out.press_N = kPress + fx::mul<QForce>(kPressAmp, sc.sin);
  out.s = phase_turns;
  return out;
}

PenPoint stroke_pen(QS phase_turns) noexcept {
  // Forward in [0, ½), back in [½, 1): τ = 2·phase, then 2 − 2·phase.
  const QS half = phase_turns < kHalfTurn ? phase_turns : QS::one() - phase_turns;
  const QS tau = half >= kHalfTurn ? QS::one() : fx::ldexp(half, 1);
  const QS s = min_jerk(tau);
  const QS u = QS::one() - s;
  const QS u2 = fx::mul<QS>(u, u);
  const QS s2 = fx::mul<QS>(s, s);
  // Bernstein weights (1−s)³, 3(1−s)²s, 3(1−s)s², s³.
  const QS w[kControlPoints] = {fx::mul<QS>(u2, u), fx::mul_int(fx::mul<QS>(u2, s), 3),
                                fx::mul_int(fx::mul<QS>(u, s2), 3), fx::mul<QS>(s2, s)};
  static constexpr fx::Vec<2, robot::QPos> kP[kControlPoints] = {
      {{robot::QPos::from_double(kStrokeP_m[0][0]), robot::QPos::from_double(kStrokeP_m[0][1])}},
      {{robot::QPos::from_double(kStrokeP_m[1][0]), robot::QPos::from_double(kStrokeP_m[1][1])}},
      {{robot::QPos::from_double(kStrokeP_m[2][0]), robot::QPos::from_double(kStrokeP_m[2][1])}},
      {{robot::QPos::from_double(kStrokeP_m[3][0]), robot::QPos::from_double(kStrokeP_m[3][1])}}};
  PenPoint out;
  out.p_m = circle_centre_m();
  for (std::size_t i = 0; i < kControlPoints; ++i) {
    out.p_m[0] += fx::mul<robot::QPos>(w[i], kP[i][0]);
    out.p_m[1] += fx::mul<robot::QPos>(w[i], kP[i][1]);
  }
  const QS head = fx::mul<QS>(s, u2);
  out.press_N = kThin + fx::mul<QForce>(fx::mul<QShape>(kHeadShape, head), kThickMinusThin);
  out.s = s;
  return out;
}

}  // namespace haptos::tools::phantom
