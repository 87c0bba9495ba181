// The null-space filter S = I - J_v (J_vᵀ J_v)⁻¹ J_vᵀ (seed 000 eq. 5.6) and its four properties
// (idempotent, symmetric, positive semi-definite, bounded; the seed's list after eq. 5.6), plus
// S J_v = 0: the filtered wrench does no work on the virtual manipulator's motion.
// Tolerance: S's entries are Q30 (9.3e-10) after a Q28 Gram matrix, its determinant and a Q30
// inverse (relative 2^-28 = 3.7e-9 each) and Q28 products: a few 1e-9 per entry; 6-term sums of
// products of two such entries: 1e-8. Bound 5e-8.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "haptos/tools/torus/torus.hpp"

namespace haptos::tools::torus {
namespace {

constexpr double kTol = 5e-8;
constexpr int kCases = 3000;
constexpr double kPi = 3.14159265358979323846;
using M6 = std::array<std::array<double, 6>, 6>;

M6 to_double(const NullSpaceFilter& S) {
  M6 m{};
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j) {
      m[i][j] = S(i, j).to_double();
    }
  }
  return m;
}

TEST(NullSpaceFilter, IdempotentSymmetricPsdBoundedAndAnnihilatesJv) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ua(-kPi, kPi);
  std::uniform_real_distribution<double> uL1(0.05, 1.0);
  std::uniform_real_distribution<double> uv(-1.0, 1.0);
  double worst_idem = 0.0;
  double worst_sym = 0.0;
  double worst_null = 0.0;
  double min_quad = 0.0;
  double max_gain = 0.0;
  for (int c = 0; c < kCases; ++c) {
    TorusGeometry g;
    const double L1 = uL1(rng);
    g.L1_m = QPos::from_double(L1);
    g.L2_m = QPos::from_double(L1 * (0.05 + 0.9 * (uv(rng) + 1.0) / 2.0));
    const TorusAngles th{QTheta::from_double(ua(rng)), QTheta::from_double(ua(rng))};
    const fx::Mat<6, 2, QJac> J = torus_virtual_jacobian(g, th);
    const M6 S = to_double(null_space_filter(J));
    for (std::size_t i = 0; i < 6; ++i) {
      for (std::size_t j = 0; j < 6; ++j) {
        double ss = 0.0;
        for (std::size_t k = 0; k < 6; ++k) {
          ss += S[i][k] * S[k][j];
        }
        worst_idem = std::max(worst_idem, std::fabs(ss - S[i][j]));
        worst_sym = std::max(worst_sym, std::fabs(S[i][j] - S[j][i]));
      }
      for (std::size_t col = 0; col < 2; ++col) {
        double sj = 0.0;
        for (std::size_t k = 0; k < 6; ++k) {
          sj += S[i][k] * J(k, col).to_double();
        }
        worst_null = std::max(worst_null, std::fabs(sj));
      }
    }
    // PSD and bounded on random vectors: vᵀ S v >= 0 and |S v| <= |v|.
    for (int r = 0; r < 4; ++r) {
      std::array<double, 6> v{};
      double vv = 0.0;
      for (double& x : v) {
        x = uv(rng);
        vv += x * x;
      }
      double quad = 0.0;
      double sv2 = 0.0;
      for (std::size_t i = 0; i < 6; ++i) {
        double svi = 0.0;
        for (std::size_t k = 0; k < 6; ++k) {
          svi += S[i][k] * v[k];
        }
        quad += v[i] * svi;
        sv2 += svi * svi;
      }
      min_quad = std::min(min_quad, quad / vv);
      max_gain = std::max(max_gain, std::sqrt(sv2 / vv));
    }
  }
  EXPECT_LE(worst_idem, kTol);
  EXPECT_LE(worst_sym, kTol);
  EXPECT_LE(worst_null, kTol);  // |S J_v| relative to |J_v| <= 1.5
  EXPECT_GE(min_quad, -kTol);
  EXPECT_LE(max_gain, 1.0 + kTol);
}

// S keeps the normal direction whole (J_v has no z-linear row) and removes the part of a
// tangential force that drives the virtual joints: (J_vᵀ S w) = 0 for any w.
TEST(NullSpaceFilter, NormalForcePassesTangentialIsReduced) {
  TorusGeometry g;
  g.L1_m = QPos::from_double(0.2);
  g.L2_m = QPos::from_double(0.1);
  const TorusAngles th{QTheta::from_double(0.3), QTheta::from_double(-0.5)};
  const M6 S = to_double(null_space_filter(torus_virtual_jacobian(g, th)));
  EXPECT_NEAR(S[2][2], 1.0, kTol);
  const double r = 0.2 + 0.1 * std::cos(-0.5);
  // Along t1 a force keeps 1 / (1 + r²) of itself (column 1 of J_v is (r, 0, 0, 0, c, -s)).
  EXPECT_NEAR(S[0][0], 1.0 / (1.0 + r * r), kTol);
  EXPECT_NEAR(S[1][1], 1.0 / (1.0 + 0.01), kTol);
}

}  // namespace
}  // namespace haptos::tools::torus
