// Guidance in closed loop (phantom_rig.hpp): a trainee of limited skill draws the teacher's circle
// (seed 003 §6.1) unguided (the free tool) and guided (the sliding PID of 003 eq. 15); and the
// training path's potential field whose error allowance follows the handicap score (001 §IV, §VI).
#include <gtest/gtest.h>

#include <cmath>

#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"
#include "phantom_rig.hpp"

namespace haptos::test::phantom {
namespace {

namespace tp = tools::phantom;
namespace tw = twins::phantom;

// The teacher's point at rig time t: the tool started its clock at the rig's first cycle.
Eigen::Vector3d teacher(double t) {
  return tw::circle_point_m(tp::kCircleRadius_m,
                            std::min(t, tp::kCircleDuration_s) / tp::kCirclePeriod_s);
}

struct Tracking {
  double rms_track_m = 0.0;  // |p − p_teacher(t)|
  double mean_path_m = 0.0;  // distance to the circle
};

Tracking draw_circle(std::uint16_t tool, const Trainee& trainee,
                     std::vector<std::pair<std::uint16_t, std::int32_t>> params = {}) {
  RigOptions o;
  o.tool_id = tool;
  Eigen::Vector3d q0;
  EXPECT_TRUE(tw::phantom_ik(teacher(0.0), q0));
  o.q0_rad = q0;
  o.params = std::move(params);
  PhantomRig rig(o);
  const HandFn hand = spring_hand(
      [&](double t) -> Eigen::Vector3d {
        return trainee.reference(t, tp::kCircleRadius_m, tp::kCirclePeriod_s,
                                 tp::kCircleDuration_s);
      },
      trainee.K_N_per_m, trainee.D_N_s_per_m, 4.0);
  Tracking r;
  double sq = 0.0, path = 0.0;
  int n = 0;
  rig.run(tp::kCircleDuration_s, hand, [&](const RigSample& s) {
    EXPECT_EQ(s.safety, safety::SafetyState::kActive) << s.t_s;
    if (s.t_s < 0.5) {
      return;  // the trainee's lag settles
    }
    sq += (s.p_m - teacher(s.t_s)).squaredNorm();
    const Eigen::Vector3d d = s.p_m - tw::circle_centre_m();
    path += std::hypot(std::hypot(d[0], d[1]) - tp::kCircleRadius_m, d[2]);
    ++n;
  });
  r.rms_track_m = std::sqrt(sq / n);
  r.mean_path_m = path / n;
  return r;
}

TEST(PhantomGuidanceLoop, GuidedTraineeTracksTheCircleAtLeastThreeTimesBetter) {
  Trainee trainee;  // skill 0.3: 0.25 s late, 8.4 mm off the radius with a 4.2 mm wobble
  const Tracking unguided = draw_circle(tp::kPhantomFreeToolId, trainee);
  const Tracking guided = draw_circle(tp::kPhantomGuidanceToolId, trainee);
  EXPECT_GT(unguided.rms_track_m, 3.0 * guided.rms_track_m);
  // A better trainee needs less help and gets closer unguided too.
  Trainee better = trainee;
  better.skill = 0.8;
  better.lag_s = 0.08;
  const Tracking better_unguided = draw_circle(tp::kPhantomFreeToolId, better);
  EXPECT_LT(better_unguided.rms_track_m, unguided.rms_track_m);
  RecordProperty("rms_unguided_mm", std::to_string(unguided.rms_track_m * 1e3));
  RecordProperty("rms_guided_mm", std::to_string(guided.rms_track_m * 1e3));
  RecordProperty("ratio", std::to_string(unguided.rms_track_m / guided.rms_track_m));
  RecordProperty("rms_better_unguided_mm", std::to_string(better_unguided.rms_track_m * 1e3));
}

TEST(PhantomGuidanceLoop, ErrorAllowanceFollowsTheHandicapScore) {
  // The training path alone (mode 1: no timing), e_max = 10 mm, K_f = 400 N/m: allowance
  // e_a = (1 − H) e_max. The trainee is 8.4 ± 4.2 mm off the radius (and late, which the path
  // field does not see).
  Trainee trainee;
  std::vector<double> errors;
  std::vector<double> allowances;
  for (const std::int32_t h : {1000, 500, 0}) {
    const Tracking t = draw_circle(tp::kPhantomGuidanceToolId, trainee,
                                   {{tp::kParamMode, tp::kGuidanceModeField},
                                    {tp::kParamHandicap_permille, h},
                                    {tp::kParamAllowanceMax_um, 10'000}});
    errors.push_back(t.mean_path_m);
    allowances.push_back((1.0 - h / 1000.0) * 0.010);
    RecordProperty("path_error_mm_H" + std::to_string(h), std::to_string(t.mean_path_m * 1e3));
  }
  // A novice (H = 1) is held on the path: the field (400 N/m) against the hand (150 N/m) leaves
  // 150 / 550 of the trainee's error; at H = 0.5 the field starts 5 mm out and is half as stiff;
  // at H = 0 there is no field at all: the error grows with the allowance.
  EXPECT_LT(errors[0], errors[1]);
  EXPECT_LT(errors[1], errors[2]);
  EXPECT_LT(errors[0], 0.5 * errors[2]);
  // Inside its allowance the trainee is not corrected: at H = 0.5 the error stays near e_a or
  // beyond, never pulled far inside it.
  EXPECT_GT(errors[1], 0.7 * allowances[1]);
}

}  // namespace
}  // namespace haptos::test::phantom
