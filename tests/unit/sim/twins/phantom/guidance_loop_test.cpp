// Guidance in closed loop (phantom_rig.hpp): a trainee of limited skill draws the teacher's circle
// (seed 003 §6.1) unguided (the free tool) and guided (the sliding PID of 003 eq. 15); the
// training path's potential field whose error allowance follows the handicap score (001 §IV, §VI);
// and the circle on the plane with a pressing teacher (003 eq. 16–17).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "haptos/model/load_robot.hpp"

#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/phantom/handicap.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"
#include "haptos/twins/phantom/guidance_twin.hpp"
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

// The rig started with the tip at the teacher's first point.
RigOptions circle_rig_options(std::uint16_t tool,
                              std::vector<std::pair<std::uint16_t, std::int32_t>> params) {
  RigOptions o;
  o.tool_id = tool;
  Eigen::Vector3d q0;
  EXPECT_TRUE(tw::phantom_ik(teacher(0.0), q0));
  o.q0_rad = q0;
  o.params = std::move(params);
  return o;
}

// The trainee's hand on the circle, his reference lowered by depth_m(t) (0: in the air).
constexpr double kHandMax_N = 4.0;
HandFn trainee_hand(const Trainee& trainee, std::function<double(double)> depth_m = {}) {
  return spring_hand(
      [trainee, depth_m](double t) -> Eigen::Vector3d {
        Eigen::Vector3d ref = trainee.reference(t, tp::kCircleRadius_m, tp::kCirclePeriod_s,
                                                tp::kCircleDuration_s);
        if (depth_m) ref.z() -= depth_m(t);
        return ref;
      },
      trainee.K_N_per_m, trainee.D_N_s_per_m, kHandMax_N);
}

Tracking draw_circle(std::uint16_t tool, const Trainee& trainee,
                     std::vector<std::pair<std::uint16_t, std::int32_t>> params = {}) {
  PhantomRig rig(circle_rig_options(tool, std::move(params)));
  const HandFn hand = trainee_hand(trainee);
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

// The handicap score drives the training path's field (mode 1, handicap_permille = −1): two
// trainees of different skill earn two different scores, and the allowance and the field's
// strength follow (001 §IV, §VI; handicap.hpp). The score is checked against the plant: the same
// low-pass of the true tip's distance from the circle, in double (guidance_twin.hpp).
constexpr double kRigPeriod_s = 1e-3;     // RigOptions' 1 kHz
constexpr double kAllowanceMax_m = 0.010; // the tool's default e_max
constexpr double kScoreWindow_s = 2.0;    // the last 2 s of the run: the score has settled

struct Scored {
  double H = 0.0;           // mean of the firmware's H over the last kScoreWindow_s
  double allowance_m = 0.0; // mean e_a over the same
  double H_plant = 0.0;     // the twin's score of the plant's tip, same window
  double field_N = 0.0;     // mean |F_field|
};

Scored score_trainee(const Trainee& trainee) {
  PhantomRig rig(circle_rig_options(tp::kPhantomGuidanceToolId,
                                    {{tp::kParamMode, tp::kGuidanceModeField},
                                     {tp::kParamHandicap_permille, tp::kHandicapFromScore},
                                     {tp::kParamAllowanceMax_um, 10'000}}));
  const HandFn hand = trainee_hand(trainee);
  const double alpha = 1.0 - std::exp(-kRigPeriod_s / tp::kHandicapWindow_s);
  double mean_plant = kAllowanceMax_m;  // a novice until measured, as the firmware starts
  Scored r;
  int n = 0;
  rig.run(tp::kCircleDuration_s, hand, [&](const RigSample& s) {
    const Eigen::Vector3d d = s.p_m - tw::circle_centre_m();
    const double e = std::hypot(std::hypot(d[0], d[1]) - tp::kCircleRadius_m, d[2]);
    const double H_plant = tw::handicap_update(mean_plant, e, kAllowanceMax_m, alpha);
    if (s.t_s < tp::kCircleDuration_s - kScoreWindow_s) return;
    r.H += s.words[tp::kGuidanceHandicap_permille] / 1000.0;
    r.allowance_m += s.words[tp::kGuidanceAllowance_um] * 1e-6;
    r.field_N += s.words[tp::kGuidanceFieldForce_mN] * 1e-3;
    r.H_plant += H_plant;
    ++n;
  });
  r.H /= n;
  r.allowance_m /= n;
  r.H_plant /= n;
  r.field_N /= n;
  return r;
}

TEST(PhantomGuidanceLoop, ErrorAllowanceFollowsTheHandicapScore) {
  Trainee novice;  // skill 0.3: 8.4 ± 4.2 mm off the radius
  Trainee better = novice;
  better.skill = 0.8;  // 2.4 ± 1.2 mm
  const Scored a = score_trainee(novice);
  const Scored b = score_trainee(better);
  RecordProperty("H_novice", std::to_string(a.H));
  RecordProperty("H_better", std::to_string(b.H));
  RecordProperty("allowance_novice_mm", std::to_string(a.allowance_m * 1e3));
  RecordProperty("allowance_better_mm", std::to_string(b.allowance_m * 1e3));
  // Two skills, two scores, the allowance and the strength monotone with them.
  EXPECT_GT(a.H, b.H + 0.2);
  EXPECT_GT(a.allowance_m, b.allowance_m);
  EXPECT_NEAR(a.allowance_m, a.H * kAllowanceMax_m, 1e-5);  // e_a = H e_max to the µm words
  EXPECT_NEAR(b.allowance_m, b.H * kAllowanceMax_m, 1e-5);
  // The firmware's score is the plant's: its tip from the encoders (1.4e-4 rad, 20 µm at the
  // tip) against the true tip — 0.02 in H (0.2 mm of ē).
  EXPECT_NEAR(a.H, a.H_plant, 0.02);
  EXPECT_NEAR(b.H, b.H_plant, 0.02);
}

// The circle ON the plane (mode 3): a trainee presses 0.5 ± 0.3 N at his own rhythm, the
// teacher 1.0 ± 0.4 N once per turn (stroke_path.hpp). Unguided (H = 0) the plane is rendered
// alone; guided (H = 1) eq. 15 in the tangent plane and eq. 16–17's force loop.
constexpr double kTwoPi = 6.283185307179586;
constexpr double kTraineePress_N = 0.5;
constexpr double kTraineePressAmp_N = 0.3;
constexpr double kTraineePress_Hz = 0.7;

struct PlaneRun {
  double rms_track_m = 0.0;
  double rms_force_N = 0.0;  // |λ (twin, plant state) − λ_d|
  int phase_changes = 0;
};

PlaneRun draw_on_plane(std::int32_t handicap_permille) {
  const model::RobotModelD robot =
      model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) / "phantom10a.drive.toml");
  model::RobotDataD data = model::make_data(robot);
  PhantomRig rig(circle_rig_options(tp::kPhantomGuidanceToolId,
                                    {{tp::kParamMode, tp::kGuidanceModePlaneCircle},
                                     {tp::kParamHandicap_permille, handicap_permille}}));
  const Trainee trainee;
  const double k = tp::kGuidancePlaneStiffness_N_per_m;
  // His press F(t) through the hand spring in series with the plane: F / K_hand (1 + K_hand / k).
  const HandFn hand = trainee_hand(trainee, [&trainee, k](double t) {
    const double press_N =
        kTraineePress_N + kTraineePressAmp_N * std::sin(kTwoPi * kTraineePress_Hz * t);
    return press_N / trainee.K_N_per_m * (1.0 + trainee.K_N_per_m / k);
  });
  tw::ConstraintD plane;
  plane.level_m = tp::kCircleY0_m;
  tw::ObjectD obj;
  obj.k_N_per_m = k;
  obj.b_N_s_per_m = tp::kGuidancePlaneDamping_N_s_per_m;
  PlaneRun r;
  double sq = 0.0, sq_f = 0.0;
  int n = 0;
  rig.run(tp::kCircleDuration_s, hand, [&](const RigSample& s) {
    EXPECT_EQ(s.safety, safety::SafetyState::kActive) << s.t_s;
    r.phase_changes = s.words[tp::kGuidancePhaseChanges];
    if (s.t_s < 0.5) return;
    const Eigen::Vector3d e3 = s.p_m - teacher(s.t_s);
    sq += e3.head<2>().squaredNorm();
    const model::JointVector q = s.q_rad, qd = s.qd_rad_per_s;
    const tw::ConstraintEvalD e = tw::evaluate_constraint(robot, data, plane, q, qd);
    const double lambda = tw::constrained_lagrangian(robot, data, e, obj, q, qd).lambda_N;
    const double phase = std::min(s.t_s, tp::kCircleDuration_s) / tp::kCirclePeriod_s;
    const double lambda_d = tw::circle_pen(tp::kCircleRadius_m, phase - std::floor(phase)).press_N;
    sq_f += (lambda - lambda_d) * (lambda - lambda_d);
    ++n;
  });
  r.rms_track_m = std::sqrt(sq / n);
  r.rms_force_N = std::sqrt(sq_f / n);
  return r;
}

TEST(PhantomGuidanceLoop, ForcePositionGuidanceOnThePlaneTracksPathAndPress) {
  const PlaneRun unguided = draw_on_plane(0);
  const PlaneRun guided = draw_on_plane(1000);
  RecordProperty("plane_rms_unguided_mm", std::to_string(unguided.rms_track_m * 1e3));
  RecordProperty("plane_rms_guided_mm", std::to_string(guided.rms_track_m * 1e3));
  RecordProperty("plane_force_unguided_mN", std::to_string(unguided.rms_force_N * 1e3));
  RecordProperty("plane_force_guided_mN", std::to_string(guided.rms_force_N * 1e3));
  EXPECT_GT(unguided.rms_track_m, 3.0 * guided.rms_track_m);
  // The force loop: λ follows λ_d to 0.1 N RMS (a tenth of the teacher's mean press; the loop's
  // 0.054 s lag on the 0.25 Hz profile costs 0.4 N × 2π 0.25 × 0.054 / √2 = 24 mN, the 0.7 Hz
  // hand about as much again), and far better than the trainee's own press (0.5 ± 0.3 N against
  // 1.0 ± 0.4 N: 0.61 N RMS).
  EXPECT_LT(guided.rms_force_N, 0.1);
  EXPECT_GT(unguided.rms_force_N, 3.0 * guided.rms_force_N);
  // The tip stays in contact: at most one phase change (none when it starts on the plane).
  EXPECT_LE(guided.phase_changes, 1);
}

}  // namespace
}  // namespace haptos::test::phantom
