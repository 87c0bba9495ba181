// The few 3D products the kernels need, on fx::Accum: the same results as fx's rotate /
// rotate_inverse / cross / compose / mul (one rounding of the exact sum, ties away from zero,
// saturating with Status::kOverflow), written for 3-vectors and Q30 rotations only.
#pragma once

#include <cstddef>

#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/fx/accum.hpp"

namespace haptos::robot::detail {

inline constexpr std::size_t kDims = 3;
inline constexpr int kRotBits = 30;  // fx::Rot3 entries, sines and cosines are Q30

template <int kF>
using V3 = fx::Vec<3, fx::Q<kF>>;

// a b in QOut.
template <fx::QFormat QOut, int kFa, int kFb>
[[nodiscard]] constexpr QOut product(fx::Q<kFa> a, fx::Q<kFb> b) noexcept {
  fx::Accum<kFa + kFb> s;
  s.add_product(a, b);
  return fx::round<QOut>(s);
}

// R x.
template <int kF>
[[nodiscard]] constexpr V3<kF> rotate(const fx::Rot3& R, const V3<kF>& x) noexcept {
  V3<kF> y;
  for (std::size_t r = 0; r < kDims; ++r) {
    fx::Accum<kRotBits + kF> s;
    for (std::size_t c = 0; c < kDims; ++c) {
      s.add_product(R(r, c), x[c]);
    }
    y[r] = fx::round<fx::Q<kF>>(s);
  }
  return y;
}

// Rᵀ x.
template <int kF>
[[nodiscard]] constexpr V3<kF> rotate_inverse(const fx::Rot3& R, const V3<kF>& x) noexcept {
  V3<kF> y;
  for (std::size_t r = 0; r < kDims; ++r) {
    fx::Accum<kRotBits + kF> s;
    for (std::size_t c = 0; c < kDims; ++c) {
      s.add_product(R(c, r), x[c]);
    }
    y[r] = fx::round<fx::Q<kF>>(s);
  }
  return y;
}

// a x b in QOut.
template <fx::QFormat QOut, int kFa, int kFb>
[[nodiscard]] constexpr fx::Vec<3, QOut> cross(const V3<kFa>& a, const V3<kFb>& b) noexcept {
  fx::Vec<3, QOut> out;
  for (std::size_t r = 0; r < kDims; ++r) {
    const std::size_t s = (r + 1U) % kDims;
    const std::size_t t = (r + 2U) % kDims;
    fx::Accum<kFa + kFb> sum;
    sum.add_product(a[s], b[t]);
    sum.sub_product(a[t], b[s]);
    out[r] = fx::round<QOut>(sum);
  }
  return out;
}

// R_a_b R_b_c.
[[nodiscard]] constexpr fx::Rot3 compose(const fx::Rot3& R_a_b, const fx::Rot3& R_b_c) noexcept {
  fx::Rot3 out;
  for (std::size_t r = 0; r < kDims; ++r) {
    for (std::size_t c = 0; c < kDims; ++c) {
      fx::Accum<2 * kRotBits> s;
      for (std::size_t k = 0; k < kDims; ++k) {
        s.add_product(R_a_b(r, k), R_b_c(k, c));
      }
      out(r, c) = fx::round<fx::Q30>(s);
    }
  }
  return out;
}

}  // namespace haptos::robot::detail
