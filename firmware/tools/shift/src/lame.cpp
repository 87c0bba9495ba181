// The Lamé curve's gauge, push-back point and normal (seed 000 eq. 4.23-4.29), fixed point.
#include "haptos/tools/shift/lame.hpp"

namespace haptos::tools::shift {

namespace {

constexpr QLen kCoordLimit = QLen::from_double(kCoordLimit_m);
// Absolute coordinates are clamped to twice the limit first, so x - x0 cannot leave Q28's ±8 m.
constexpr QLen kAbsCoordLimit = QLen::from_double(2.0 * kCoordLimit_m);
constexpr QLen kHalfSizeMin = QLen::from_double(kHalfSizeMin_m);
constexpr QLen kHalfSizeMax = QLen::from_double(kHalfSizeMax_m);
// Exponents below 2^6 = 64 (n - 1 <= 39): six bits of binary exponentiation.
constexpr int kPowBits = 6;
// Newton steps of w^(1/n): from 1 + (w - 1)/n the error after five is below Q28's LSB for every
// n in [2, 40] and w in [1, 2] (n = 2, w = 2: 8.6e-2, 2.5e-3, 2.1e-6, 1.6e-12).
constexpr int kNewtonSteps = 5;

[[nodiscard]] QLen clamp_rel(QLen v, QLen origin) noexcept {
  const QLen d = fx::clamp(v, -kAbsCoordLimit, kAbsCoordLimit) - origin;
  return fx::clamp(d, -kCoordLimit, kCoordLimit);
}

// x / k for a positive integer k, rounded to nearest (ties away from zero); never overflows.
[[nodiscard]] QLen div_int(QLen x, std::int32_t k) noexcept {
  const std::int64_t half = k / 2;
  const std::int64_t r = x.raw;
  return QLen::from_raw(static_cast<std::int32_t>(r >= 0 ? (r + half) / k : (r - half) / k));
}

// min(p, q) / max(p, q) in Q30 for the exact products p = |X| b, q = |Y| a (Q56, < 2^62), so the
// ratio keeps 30 bits however close P is to the origin (through |X|/a in Q20 it would keep
// 20 bits minus the gauge's magnitude). Both are shifted right until the larger fits 32 bits.
[[nodiscard]] QUnit ratio_of(std::uint64_t p, std::uint64_t q) noexcept {
  constexpr int kQ30 = 30;
  constexpr std::uint64_t kDenLimit = std::uint64_t{1} << 32U;
  const std::uint64_t hi = p > q ? p : q;
  std::uint64_t lo = p > q ? q : p;
  std::uint64_t den = hi;
  constexpr int kMaxShift = 32;  // products are below 2^62: 30 shifts at most
  for (int i = 0; i < kMaxShift && den >= kDenLimit; ++i) {
    den >>= 1U;
    lo >>= 1U;
  }
  if (den == 0) {
    return QUnit::zero();
  }
  return QUnit::from_raw(static_cast<std::int32_t>(((lo << kQ30) + den / 2U) / den));
}

[[nodiscard]] QLen with_sign(QLen magnitude, bool negative) noexcept {
  return negative ? -magnitude : magnitude;
}

}  // namespace

bool lame_valid(const LameCurve& c) noexcept {
  const bool n_ok = c.n >= kLameExponentMin && c.n <= kLameExponentMax && (c.n % 2) == 0;
  const bool a_ok = c.a_m >= kHalfSizeMin && c.a_m <= kHalfSizeMax;
  const bool b_ok = c.b_m >= kHalfSizeMin && c.b_m <= kHalfSizeMax;
  const bool o_ok = fx::abs(c.x0_m) <= kCoordLimit && fx::abs(c.y0_m) <= kCoordLimit;
  return n_ok && a_ok && b_ok && o_ok;
}

QUnit pow_unit(QUnit x, std::int32_t k) noexcept {
  QUnit result = QUnit::one();
  QUnit base = x;
  for (int bit = 0; bit < kPowBits; ++bit) {
    if ((k & 1) != 0) {
      result = result * base;
    }
    base = base * base;
    k >>= 1;
  }
  return result;
}

QLen pow_q28(QLen x, std::int32_t k) noexcept {
  QLen result = QLen::one();
  QLen base = x;
  for (int bit = 0; bit < kPowBits; ++bit) {
    if ((k & 1) != 0) {
      result = result * base;
    }
    k >>= 1;
    if (k == 0) {
      break;  // the next square would be unused, and above 2.9^2 it would leave Q28
    }
    base = base * base;
  }
  return result;
}

QLen root_n(QLen w, std::int32_t n) noexcept {
  QLen y = QLen::one() + div_int(w - QLen::one(), n);
  for (int step = 0; step < kNewtonSteps; ++step) {
    // y <- y - (y - w / y^(n-1)) / n: Newton on y^n - w, monotone from above (convex); in this
    // form no intermediate exceeds 2.9 (the first iterate's y^(n-1) <= e).
    const QLen p = pow_q28(y, n - 1);
    y = y - div_int(y - w / p, n);
  }
  return y;
}

LameProjection lame_project(const LameCurve& c, QLen x_m, QLen y_m) noexcept {
  LameProjection out;
  const QLen X = clamp_rel(x_m, c.x0_m);
  const QLen Y = clamp_rel(y_m, c.y0_m);
  // ru = (|X|/a) / M and rv = (|Y|/b) / M with M = max(|X|/a, |Y|/b), from the exact products
  // |X| b and |Y| a: one of them is exactly 1.
  const std::uint64_t xb = static_cast<std::uint64_t>(fx::abs(X).raw) *
                           static_cast<std::uint64_t>(c.b_m.raw);
  const std::uint64_t ya = static_cast<std::uint64_t>(fx::abs(Y).raw) *
                           static_cast<std::uint64_t>(c.a_m.raw);
  if (xb == 0U && ya == 0U) {
    out.p_d_m = fx::Vec<2, QLen>{{c.x0_m, c.y0_m}};
    return out;  // the origin: every direction is as good as any other
  }
  const QUnit ru = xb >= ya ? QUnit::one() : ratio_of(xb, ya);
  const QUnit rv = ya >= xb ? QUnit::one() : ratio_of(xb, ya);
  const QGauge m = xb >= ya ? fx::div<QGauge>(fx::abs(X), c.a_m) : fx::div<QGauge>(fx::abs(Y), c.b_m);
  const QUnit pu = pow_unit(ru, c.n - 1);
  const QUnit pv = pow_unit(rv, c.n - 1);
  // w = ρ^n / M^n = ru^n + rv^n in [1, 2]: one of the ratios is exactly 1.
  const QLen w = fx::convert<QLen>(ru * pu) + fx::convert<QLen>(rv * pv);
  const QLen root = root_n(w, c.n);
  out.rho = fx::mul<QGauge>(m, root);
  // P_d - origin = (X, Y) / ρ = (sgn X a ru, sgn Y b rv) / w^(1/n): on L, within (a, b).
  const QLen xd = with_sign(fx::mul<QLen>(c.a_m, ru) / root, X.raw < 0);
  const QLen yd = with_sign(fx::mul<QLen>(c.b_m, rv) / root, Y.raw < 0);
  out.p_d_m = fx::Vec<2, QLen>{{c.x0_m + xd, c.y0_m + yd}};
  const fx::Vec<2, QLen> g{{with_sign(fx::mul<QLen>(c.b_m, pu), X.raw < 0),
                            with_sign(fx::mul<QLen>(c.a_m, pv), Y.raw < 0)}};
  const QLen g_norm = fx::norm(g);  // >= min(a, b): the larger ratio's term is a or b itself
  out.n = fx::Vec<2, QUnit>{{fx::div<QUnit>(g.e[0], g_norm), fx::div<QUnit>(g.e[1], g_norm)}};
  const fx::Vec<2, QLen> d{{xd - X, yd - Y}};
  out.depth_m = fx::dot<QLen>(d, out.n);
  out.valid = true;
  return out;
}

}  // namespace haptos::tools::shift
