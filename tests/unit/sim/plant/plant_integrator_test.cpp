// Convergence of the semi-implicit Euler integrator with the substep count.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "plant_test_support.hpp"

namespace haptos::plant {
namespace {

using test::kServoPeriod_s;
using test::puma;
using test::puma_options;
using test::q_test;
using test::zero_input;

// Joint positions after a free fall of kDuration_s (gravity, no friction, no stops) with the given
// substeps per 1 ms servo period.
JointVector fall(int substeps) {
  PlantOptions o = puma_options(true, false, false);
  o.substeps = substeps;
  const PlantModel m = make_plant_model(puma(), o);
  JointVector qd0(6);
  qd0 << 0.2, -0.3, 0.4, 0.5, -0.6, 0.7;
  PlantState s = make_plant_state(m, q_test(), qd0);
  constexpr int kSteps = 300;  // 0.3 s
  for (int i = 0; i < kSteps; ++i) {
    plant_step(m, s, zero_input(), kServoPeriod_s);
  }
  return s.q_rad;
}

// Semi-implicit Euler is first order: halving h halves the error. Without a reference solution
// the order is estimated from successive differences (Richardson): p = log2(|q_h − q_h/2| /
// |q_h/2 − q_h/4|). Measured p ≈ 1.00 for 10 → 20 → 40 substeps (and the same for 20 → 40 → 80);
// accepted 0.9 … 1.1. The error at the default 10 kHz is reported, and bounded: the 10-substep
// result is within 1 mrad of the 80-substep one.
TEST(PlantIntegrator, FirstOrderConvergenceWithSubsteps) {
  const std::array<int, 4> substeps{10, 20, 40, 80};
  std::array<JointVector, 4> q;
  for (std::size_t i = 0; i < substeps.size(); ++i) {
    q[i] = fall(substeps[i]);
  }
  for (std::size_t i = 0; i + 2 < substeps.size(); ++i) {
    const double d_coarse = (q[i] - q[i + 1]).norm();
    const double d_fine = (q[i + 1] - q[i + 2]).norm();
    const double order = std::log2(d_coarse / d_fine);
    RecordProperty("order_" + std::to_string(substeps[i]), std::to_string(order));
    EXPECT_NEAR(order, 1.0, 0.1) << substeps[i] << " → " << substeps[i + 2] << " substeps";
  }
  const double err_10kHz_rad = (q[0] - q[3]).cwiseAbs().maxCoeff();
  RecordProperty("error_10kHz_vs_80kHz_rad", std::to_string(err_10kHz_rad));
  EXPECT_LT(err_10kHz_rad, 1e-3);
  EXPECT_GT(err_10kHz_rad, 0.0);
}

}  // namespace
}  // namespace haptos::plant
