// Faults in closed loop (phantom_rig.hpp), the PHANToM's own: the safety (stylus) switch let go,
// the stylus docked in its inkwell, an overload beyond the device's force, an amplifier fault and
// the motors' temperature — each must leave the motors without torque or within their limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"
#include "phantom_rig.hpp"

namespace haptos::test::phantom {
namespace {

namespace tp = tools::phantom;
namespace tw = twins::phantom;
constexpr double kPlaneZ_m = 0.020 - tw::kL2_m;
const Eigen::Vector3d kStart(0.14, 0.0, kPlaneZ_m + 0.003);

RigOptions pressing_options() {
  RigOptions o;
  o.tool_id = tp::kPhantomContactToolId;
  EXPECT_TRUE(tw::phantom_ik(kStart, o.q0_rad));
  o.params = {{tp::kParamStiffness_N_per_m, 800}, {tp::kParamDamping_mN_s_per_m, 2000}};
  return o;
}

// The same press with its reference lowered over 0.5 s: the force builds up instead of stepping
// in (a step of 8 N from 3 mm above hits the plane hard enough to hold the contact's command past
// the overload limit for more than its 10 ms).
HandFn press_gently(double force_N) {
  return spring_hand(
      [](double t) {
        return Eigen::Vector3d(kStart[0], kStart[1],
                               kPlaneZ_m + 0.003 - std::min(t / 0.5, 1.0) * 0.053);
      },
      1000.0, 1.0, force_N);
}

HandFn press(double force_N) {
  return spring_hand([](double) { return Eigen::Vector3d(kStart[0], kStart[1], kPlaneZ_m - 0.05); },
                     1000.0, 1.0, force_N);
}

TEST(PhantomFaultLoop, ReleasingTheSafetySwitchStopsTorqueAtOnce) {
  PhantomRig rig(pressing_options());
  rig.run(0.5, press(1.0));
  rig.safety_held = false;
  std::vector<RigSample> after;
  rig.run(0.05, press(1.0), [&](const RigSample& s) { after.push_back(s); });
  // The board reads the switch as the dead-man: the supervisor goes idle in that cycle and the
  // card's amplifiers are off from the next one.
  EXPECT_EQ(after.front().safety, safety::SafetyState::kIdle);
  for (std::size_t k = 1; k < after.size(); ++k) {
    EXPECT_EQ(after[k].tau_applied_Nm.norm(), 0.0) << k;
  }
}

TEST(PhantomFaultLoop, DockingInTheInkwellCutsTheMotors) {
  PhantomRig rig(pressing_options());
  rig.run(0.5, press(1.0));
  rig.inkwell = true;
  std::vector<RigSample> after;
  rig.run(0.05, press(1.0), [&](const RigSample& s) { after.push_back(s); });
  // The supervisor goes idle in the cycle it reads the switch (safety_limits.hpp inkwell_idles):
  // not a fault, so undocked the torque does not come back by itself — the operator re-arms.
  EXPECT_EQ(after.front().safety, safety::SafetyState::kIdle);
  for (std::size_t k = 1; k < after.size(); ++k) {
    EXPECT_EQ(after[k].tau_applied_Nm.norm(), 0.0) << k;
  }
  rig.inkwell = false;
  rig.run(0.05, press(1.0), [&](const RigSample& s) {
    EXPECT_EQ(s.safety, safety::SafetyState::kIdle) << s.t_s;
    EXPECT_EQ(s.tau_applied_Nm.norm(), 0.0) << s.t_s;
  });
}

TEST(PhantomFaultLoop, OverloadIsClippedAtTheDeviceLimitsThenLatched) {
  PhantomRig rig(pressing_options());
  double worst_excess = -1.0;
  bool deformation = false;
  bool latched = false;
  double t_fault_s = -1.0;
  const auto& limits = rig.servo_model().limits;
  rig.run(1.0, press(12.0), [&](const RigSample& s) {
    if (s.safety == safety::SafetyState::kFault) {
      if (!latched) t_fault_s = s.t_s;
      latched = true;
      EXPECT_EQ(s.last_fault, safety::FaultCode::kDeviceOverload);
      EXPECT_EQ(s.tau_applied_Nm.norm(), 0.0) << s.t_s;
      return;
    }
    for (int j = 0; j < 3; ++j) {
      const double limit = limits.joints[static_cast<std::size_t>(j)].tau_max_Nm.to_double();
      worst_excess = std::max(worst_excess, std::abs(s.tau_applied_Nm[j]) - limit);
    }
    deformation = deformation ||
                  s.words[tp::kContactPhase] == static_cast<std::int32_t>(tp::Phase::kDeformation);
  });
  // 12 N is twice the device's 6 N: the supervisor first clips every joint at min(drive,
  // 6 N × 0.28 m) and the object yields (phase c) — the motors never exceed their limits (DAC
  // codes round: 1e-4 N·m); the multiplier grows with the penetration the clipped device cannot
  // stop, and past twice the clip the supervisor latches the overload with the torque off.
  EXPECT_LT(worst_excess, 1e-4);
  EXPECT_TRUE(deformation);
  EXPECT_TRUE(latched);
  RecordProperty("overload_latched_at_s", std::to_string(t_fault_s));
  EXPECT_NEAR(limits.joints[0].tau_max_Nm.to_double(), tp::kPhantomMaxForce_N * 2.0 * tw::kL1_m,
              1e-5);
}

TEST(PhantomFaultLoop, APressTheDeviceHoldsIsNoOverload) {
  PhantomRig rig(pressing_options());
  rig.run(1.0, press(5.0), [&](const RigSample& s) {
    ASSERT_NE(s.safety, safety::SafetyState::kFault) << s.t_s << " fault "
                                                     << static_cast<int>(s.last_fault);
  });
}

TEST(PhantomFaultLoop, AmplifierFaultLatchesABoardFault) {
  PhantomRig rig(pressing_options());
  rig.run(0.5, press(1.0));
  rig.set_amp_fault(true);
  std::vector<RigSample> after;
  rig.run(0.05, press(1.0), [&](const RigSample& s) { after.push_back(s); });
  EXPECT_EQ(after.back().safety, safety::SafetyState::kFault);
  EXPECT_EQ(after.back().last_fault, safety::FaultCode::kBoardFault);
  EXPECT_EQ(after.back().tau_applied_Nm.norm(), 0.0);
}

TEST(PhantomFaultLoop, HotMotorsAreDeratedAsTheVendorDoes) {
  PhantomRig rig(pressing_options());
  double theta_max = 0.0;
  double ratio_end = 1.0;
  constexpr double kChunk_s = 0.1;
  constexpr int kChunksMax = 160;
  constexpr double kDerated = 0.99;
  constexpr double kHand_N = 8.0;
  // Until the limiting has begun (the scale under 0.99): with a constant hand force at joint 2's
  // clip the tip then sinks into the object as the force yields, and the contact's multiplier
  // grows on to the overload limit within a second or so (OverloadIsClippedAtTheDeviceLimits-
  // ThenLatched; 6.5 N, under the clip, reaches only θ 0.61 in 16 s).
  for (int c = 0; c < kChunksMax && ratio_end >= kDerated; ++c) {
    rig.run(kChunk_s, press_gently(kHand_N), [&](const RigSample& s) {
      theta_max = std::max(theta_max, rig.board().thermal().theta_max.to_double());
      ratio_end = std::min(ratio_end, rig.board().thermal().scale.to_double());
      EXPECT_NE(s.safety, safety::SafetyState::kFault)
          << s.t_s << " fault " << static_cast<int>(s.last_fault);
    });
  }
  // 8 N on the plane asks joint 2 for its stall torque (5.5 A): the winding passes θ = 0.7 after
  // ~10 s and the board ramps the torque down (0.999 per ms) — the device yields rather than
  // overheat; no fault until then.
  EXPECT_GT(theta_max, 0.7);
  EXPECT_LT(theta_max, 1.0);
  EXPECT_LT(ratio_end, kDerated);
  RecordProperty("theta_max", std::to_string(theta_max));
  RecordProperty("thermal_scale_end", std::to_string(ratio_end));
  RecordProperty("derated_at_s", std::to_string(rig.t_s()));
}

}  // namespace
}  // namespace haptos::test::phantom
