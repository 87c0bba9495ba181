#include "tool_scenes.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "haptos/tools/coupling/coupling_tool.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/constraint.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/phantom/stroke_path.hpp"
#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/twins/shift/pattern_twin.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "scenes.hpp"

namespace haptos::viz::snapshot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMicro = 1e6;  // µm per m, µrad per rad, µN·m per N·m
constexpr double kMilli = 1e3;  // mN per N, mm per m
constexpr std::uint64_t kFrameTime_ns = 3'200'000'000;
constexpr std::uint64_t kTrailPeriod_ns = 20'000'000;  // trail frames 20 ms apart
constexpr std::uint8_t kStateActive = 3;               // safety::SafetyState::kActive

std::int32_t micro(double v) { return static_cast<std::int32_t>(std::lround(v * kMicro)); }
std::int32_t milli(double v) { return static_cast<std::int32_t>(std::lround(v * kMilli)); }

void set3(wire::TelemetryFrame& f, std::size_t first, const Eigen::Vector3d& v, double scale) {
  for (int a = 0; a < 3; ++a) f.tool_state[first + a] = static_cast<std::int32_t>(std::lround(v[a] * scale));
}

wire::TelemetryFrame frame_of(const std::vector<double>& q_rad, std::uint16_t tool,
                              std::uint64_t t_ns) {
  wire::TelemetryFrame f;
  f.t_ns = t_ns;
  f.seq = static_cast<std::uint32_t>(t_ns / kTrailPeriod_ns);
  f.tool_id = tool;
  f.safety_state = kStateActive;
  f.ft_status = wire::FtStatus::kOk;
  f.n_joints = static_cast<std::uint8_t>(q_rad.size());
  for (std::size_t k = 0; k < q_rad.size(); ++k) f.q_urad[k] = micro(q_rad[k]);
  return f;
}

Eigen::Vector3d tip(const RobotModel& robot, const std::vector<double>& q) {
  return link_poses(robot, q).back().translation();
}

// Joint angles that put the handle at p_m: damped least squares on the position with a
// finite-difference Jacobian, from q0 (the wrist's angles stay near q0's). Throws when it does
// not converge to kIkTolerance_m: the state would not be what the golden's name says.
std::vector<double> handle_ik(const RobotModel& robot, std::vector<double> q,
                              const Eigen::Vector3d& p_m) {
  constexpr int kIterations = 100;
  constexpr double kStep_rad = 1e-6;
  constexpr double kDamping = 1e-3;
  constexpr double kIkTolerance_m = 1e-6;
  for (int it = 0; it < kIterations; ++it) {
    const Eigen::Vector3d e = p_m - tip(robot, q);
    if (e.norm() < kIkTolerance_m) return q;
    Eigen::MatrixXd J(3, q.size());
    for (std::size_t k = 0; k < q.size(); ++k) {
      std::vector<double> dq = q;
      dq[k] += kStep_rad;
      J.col(static_cast<Eigen::Index>(k)) = (tip(robot, dq) - tip(robot, q)) / kStep_rad;
    }
    const Eigen::MatrixXd JJt = J * J.transpose() + kDamping * kDamping * Eigen::Matrix3d::Identity();
    const Eigen::VectorXd step = J.transpose() * JJt.ldlt().solve(e);
    for (std::size_t k = 0; k < q.size(); ++k) q[k] += step[static_cast<Eigen::Index>(k)];
  }
  throw std::runtime_error("tool_scenes: the handle cannot reach the state's point");
}

ToolState state_with(const std::filesystem::path& urdf, const char* golden) {
  ToolState s{golden, TelemetrySceneModel{load_urdf(urdf), {}}, {}, {}};
  return s;
}

// The PUMA's torus pose (torus.hpp: the handle at E(0, 0) for the default torus).
const std::vector<double> kPumaTorusPose_rad = {0.55, 0.0, -0.1, -0.5, -1.15, 0.0};

// The default torus of torus.hpp, in double.
struct Torus {
  double L1 = tools::torus::kTorusL1Default_mm / kMilli;
  double L2 = tools::torus::kTorusL2Default_mm / kMilli;
  Eigen::Vector3d C = Eigen::Vector3d(tools::torus::kTorusCentreDefaultX_mm,
                                      tools::torus::kTorusCentreDefaultY_mm,
                                      tools::torus::kTorusCentreDefaultZ_mm) / kMilli;
  Eigen::Vector3d E(double t1, double t2) const {
    const double r = L1 + L2 * std::cos(t2);
    return C + Eigen::Vector3d(std::sin(t1) * r, -L2 * std::sin(t2), std::cos(t1) * r);
  }
  Eigen::Vector3d n(double t1, double t2) const {
    return {std::sin(t1) * std::cos(t2), -std::sin(t2), std::cos(t1) * std::cos(t2)};
  }
  Eigen::Vector3d t1v(double t1) const { return {std::cos(t1), 0.0, -std::sin(t1)}; }
  Eigen::Vector3d t2v(double t1, double t2) const {
    return {std::sin(t1) * std::sin(t2), std::cos(t2), std::cos(t1) * std::sin(t2)};
  }
};

}  // namespace

// θ = (0.25, −0.35) rad, the handle 2 mm outside the tube there; the torus pulls it back with
// K·2 mm along −n, and the damper adds a tangential drag.
ToolState torus_state(const std::filesystem::path& models_dir) {
  namespace tt = tools::torus;
  ToolState s = state_with(models_dir / "puma560.urdf", "tool_torus");
  const Torus torus;
  const double th1 = 0.25, th2 = -0.35, out_m = 0.002;
  const Eigen::Vector3d E = torus.E(th1, th2), n = torus.n(th1, th2);
  const std::vector<double> q = handle_ik(s.model.robot, kPumaTorusPose_rad, E + out_m * n);
  s.frame = frame_of(q, tt::kTorusToolId, kFrameTime_ns);
  const Eigen::Vector3d R = tip(s.model.robot, q);
  const Eigen::Vector3d f_N = tt::kTorusStiffnessDefault_N_per_m * (E - R) +
                              3.0 * torus.t1v(th1) - 1.5 * torus.t2v(th1, th2);
  auto& w = s.frame.tool_state;
  w[tt::kTorusStateTheta1_urad] = micro(th1);
  w[tt::kTorusStateTheta2_urad] = micro(th2);
  set3(s.frame, tt::kTorusStateDesired_um, E, kMicro);
  set3(s.frame, tt::kTorusStateError_um, E - R, kMicro);
  w[tt::kTorusStateForceNormal_mN] = milli(f_N.dot(n));
  w[tt::kTorusStateForceT1_mN] = milli(f_N.dot(torus.t1v(th1)));
  w[tt::kTorusStateForceT2_mN] = milli(f_N.dot(torus.t2v(th1, th2)));
  w[tt::kTorusStateForceTangential_mN] =
      milli(std::hypot(f_N.dot(torus.t1v(th1)), f_N.dot(torus.t2v(th1, th2))));
  w[tt::kTorusStateDistance_um] = micro(out_m);
  s.frame.force_sensor_mN = {milli(-f_N.x()), milli(-f_N.y()), milli(-f_N.z())};
  return s;
}

// The knob in gear 3 (right gate, up) of the wide pattern, with its trail from neutral along the
// bar and up the gate.
ToolState shift_state(const std::filesystem::path& models_dir) {
  namespace st = tools::shift;
  namespace tw = twins::shift;
  ToolState s = state_with(models_dir / "puma560.urdf", "tool_shift");
  const Torus torus;
  const double rho1 = torus.L1 + torus.L2;
  const tw::PatternGeometry g = tw::pattern_preset(tw::PatternPreset::kWide);
  tw::DetentParams detent;
  detent.depth_m = st::kDetentDepthDefault_um / kMicro;
  const tw::Vec2 gear3 = tw::gear_point(g, detent, 3);
  constexpr int kTrail = 60;
  for (int k = 0; k <= kTrail; ++k) {
    // Along the bar to the gate's line for the first half, then up the gate.
    const double a = std::min(1.0, 2.0 * k / kTrail), b = std::max(0.0, 2.0 * k / kTrail - 1.0);
    const tw::Vec2 p(a * gear3.x(), b * gear3.y());
    wire::TelemetryFrame f = frame_of(kPumaTorusPose_rad, st::kShiftToolId,
                                      kFrameTime_ns - (kTrail - k) * kTrailPeriod_ns);
    f.tool_state[st::kShiftStateTheta1_urad] = micro(p.x() / rho1);
    f.tool_state[st::kShiftStateTheta2_urad] = micro(p.y() / torus.L2);
    f.tool_state[st::kShiftStateX_um] = micro(p.x());
    f.tool_state[st::kShiftStateY_um] = micro(p.y());
    if (k < kTrail) s.context.trail.push_back(f);
    else s.frame = f;
  }
  const double th1 = gear3.x() / rho1, th2 = gear3.y() / torus.L2;
  const std::vector<double> q =
      handle_ik(s.model.robot, kPumaTorusPose_rad, torus.E(th1, th2) + 0.0015 * torus.n(th1, th2));
  for (std::size_t k = 0; k < q.size(); ++k) s.frame.q_urad[k] = micro(q[k]);
  auto& w = s.frame.tool_state;
  w[st::kShiftStateGear] = 3;
  w[st::kShiftStateDetentForce_mN] = -1'200;
  w[st::kShiftStateTorusDistance_um] = 1'500;
  w[st::kShiftStateNormalForce_mN] = -6'000;
  w[st::kShiftStateTangentialForce_mN] = 800;
  w[st::kShiftStateInside] = 1;
  return s;
}

// The dumbbell tilted 12° about the handle's axes, wheel 1 (the lower) resting on the plane,
// which the parameters put under it; the box centred 5 cm from where it is now.
ToolState dumbbell_state(const std::filesystem::path& models_dir) {
  namespace db = tools::dumbbell;
  ToolState s = state_with(models_dir / "puma560.urdf", "tool_dumbbell");
  const std::vector<double> q = {0.25, 0.35, 2.75, 0.3, -1.2, 0.4};
  s.frame = frame_of(q, db::kDumbbellToolId, kFrameTime_ns);
  const Eigen::Isometry3d T = link_poses(s.model.robot, q).back();
  // The axle is the handle's z axis (dumbbell_tool.hpp): R_base_D = R_handle Ry(−π/2).
  const Eigen::Matrix3d R_D =
      T.linear() * Eigen::AngleAxisd(-0.5 * kPi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d euler = R_D.eulerAngles(2, 1, 0);  // α, β, γ of Rz Ry Rx
  const Eigen::Vector3d p = T.translation();
  const double L = db::kShaftLengthDefault_mm / kMilli, R = db::kWheelRadiusDefault_mm / kMilli;
  const Eigen::Vector3d x_D = R_D.col(0);
  const int lower = x_D.z() < 0.0 ? 0 : 1;  // wheel 1 at +x_D
  const Eigen::Vector3d c = p + (lower == 0 ? 0.5 : -0.5) * L * x_D;
  const Eigen::Vector3d down = (-Eigen::Vector3d::UnitZ() + x_D.z() * x_D).normalized();
  s.model.params.by_tool[db::kDumbbellToolId][db::kParamSurfaceZ_mm] =
      static_cast<std::int32_t>(std::lround((c + R * down).z() * kMilli));
  auto& w = s.frame.tool_state;
  set3(s.frame, db::kWordHandle_um, p, kMicro);
  set3(s.frame, db::kWordEuler_urad, euler, kMicro);
  w[db::kWordWheelAngle_urad] = micro(0.7);
  w[db::kWordWheelAngle_urad + 1] = micro(-1.9);
  w[db::kWordWheelSpin_urad_per_s] = micro(3.1);
  w[db::kWordWheelSpin_urad_per_s + 1] = micro(2.4);
  w[db::kWordContact + lower] = 1;
  w[db::kWordNormalForce_mN + lower] = 9'500;
  set3(s.frame, db::kWordForce_mN, Eigen::Vector3d(6.0, -3.0, -12.0), kMilli);
  set3(s.frame, db::kWordMoment_uNm, Eigen::Vector3d(0.4, 0.2, -0.3), kMicro);
  s.context.run_start = s.frame;
  set3(*s.context.run_start, db::kWordHandle_um, p + Eigen::Vector3d(0.05, 0.0, 0.0), kMicro);
  return s;
}

// The real UR5e and the virtual one lagging it, the virtual tool point 8 mm into the wall.
ToolState coupling_state(const std::filesystem::path& models_dir) {
  ToolState s = state_with(models_dir / "ur5e.urdf", "tool_coupling_ur5e_pair");
  const std::vector<double> q1 = {0.3, -1.9, 1.6, -1.3, -1.57, 0.2};
  std::vector<double> q2 = {0.45, -1.75, 1.35, -1.2, -1.57, 0.2};
  s.frame = frame_of(q1, tools::kCouplingToolId, kFrameTime_ns);
  // The virtual arm reaching 8 mm past the wall plane x = kWallX_m (the elbow solves for it).
  Eigen::Vector3d p2 = tip(s.model.robot, q2);
  p2.x() = tools::coupling::kWallX_m + 0.008;
  q2 = handle_ik(s.model.robot, q2, p2);
  auto& w = s.frame.tool_state;
  // e = p2 − p1 − Δp (eq. 3.2's offsets from the start poses, which telemetry does not carry).
  set3(s.frame, tools::kCouplingStateEp_um, Eigen::Vector3d(0.012, -0.005, 0.008), kMicro);
  set3(s.frame, tools::kCouplingStateEo_urad, Eigen::Vector3d(0.02, -0.01, 0.03), kMicro);
  set3(s.frame, tools::kCouplingStateForce_mN, Eigen::Vector3d(-14.0, 5.0, 7.0), kMilli);
  for (std::size_t k = 0; k < q2.size(); ++k) w[tools::kCouplingStateQ2_urad + k] = micro(q2[k]);
  set3(s.frame, tools::kCouplingStateP2_um, p2, kMicro);
  w[tools::kCouplingStateFlags] = tools::kCouplingFlagWall;
  w[tools::kCouplingStatePenetration_um] = 8'000;
  return s;
}

// The tip 4 mm into the seed plane (phase c), coming down onto it over the trail.
ToolState phantom_contact_state(const std::filesystem::path& models_dir) {
  namespace ph = tools::phantom;
  ToolState s = state_with(models_dir / "phantom10a.urdf", "tool_phantom_contact");
  const std::vector<double> q = {0.3, 0.15, -0.45};
  const double depth_m = 0.004;
  const double y0_m = tip(s.model.robot, q).z() + ph::kL2_m + depth_m;
  s.model.params.by_tool[ph::kPhantomContactToolId][ph::kParamLevel_um] = micro(y0_m);
  constexpr int kTrail = 40;
  for (int k = 0; k < kTrail; ++k) {
    const double a = 1.0 - static_cast<double>(k) / kTrail;  // from above, a bit to the side
    s.context.trail.push_back(frame_of({q[0] - 0.3 * a, q[1] + 0.35 * a, q[2] + 0.05 * a},
                                       ph::kPhantomContactToolId,
                                       kFrameTime_ns - (kTrail - k) * kTrailPeriod_ns));
  }
  s.frame = frame_of(q, ph::kPhantomContactToolId, kFrameTime_ns);
  const double phi_m = tip(s.model.robot, q).z() + ph::kL2_m - micro(y0_m) / kMicro;
  auto& w = s.frame.tool_state;
  w[ph::kContactPhase] = static_cast<std::int32_t>(ph::Phase::kDeformation);
  w[ph::kContactPhi_um] = micro(phi_m);
  w[ph::kContactLambda_mN] = 2'100;
  return s;
}

// 30 % round the teacher's circle; the trainee 4 mm outside it and 0.03 turn behind. On the plane
// (mode 3) the trainee's tip is pressed kPlaneDepth_m into the plane the circle lies on (phase b,
// |φ| <= ε = 2 mm), λ = k·depth of the static plane (guidance_tool.hpp: k = 1000 N/m), the
// teacher's press λ_d from the firmware's circle_pen.
ToolState guidance_state(const std::filesystem::path& models_dir, const char* golden,
                         bool on_plane) {
  namespace ph = tools::phantom;
  constexpr double kPlaneDepth_m = 0.0012;
  ToolState s = state_with(models_dir / "phantom10a.urdf", golden);
  if (on_plane) {
    s.model.params.by_tool[ph::kPhantomGuidanceToolId][ph::kParamMode] =
        ph::kGuidanceModePlaneCircle;
  }
  const double depth_m = on_plane ? kPlaneDepth_m : 0.0;
  const auto radius = robot::QPos::from_double(ph::kCircleRadius_m);
  const Eigen::Vector3d centre(ph::circle_centre_m()[0].to_double(),
                               ph::circle_centre_m()[1].to_double(),
                               ph::circle_centre_m()[2].to_double());
  const auto at = [&](double turns) {
    const auto p = ph::circle_point_m(radius, fx::Q<30>::from_double(turns));
    return Eigen::Vector3d(p[0].to_double(), p[1].to_double(), p[2].to_double());
  };
  constexpr int kTrail = 60;
  constexpr double kTurns = 0.3, kLag = 0.03, kOutside_m = 0.004;
  std::vector<double> q = {0.0, 0.3, -0.3};
  for (int k = 0; k <= kTrail; ++k) {
    const double turns = kTurns * k / kTrail;
    const Eigen::Vector3d on = at(std::max(0.0, turns - kLag));
    const Eigen::Vector3d trainee = on + kOutside_m * (on - centre).normalized() -
                                    depth_m * Eigen::Vector3d::UnitZ();
    q = handle_ik(s.model.robot, q, trainee);
    wire::TelemetryFrame f = frame_of(q, ph::kPhantomGuidanceToolId,
                                      kFrameTime_ns - (kTrail - k) * kTrailPeriod_ns);
    set3(f, ph::kGuidanceTeacher_um, at(turns), kMicro);
    f.tool_state[ph::kGuidanceTrackError_um] = micro((at(turns) - trainee).norm());
    f.tool_state[ph::kGuidancePathError_um] = micro(kOutside_m);
    f.tool_state[ph::kGuidanceProgress_permille] = static_cast<std::int32_t>(
        std::lround(kMilli * turns * ph::kCirclePeriod_s / ph::kCircleDuration_s));
    f.tool_state[ph::kGuidanceHandicap_permille] = 1'000;
    if (on_plane) {
      f.tool_state[ph::kGuidancePhase] = static_cast<std::int32_t>(ph::Phase::kCollision);
      f.tool_state[ph::kGuidancePhi_um] = micro(-depth_m);
      f.tool_state[ph::kGuidanceLambda_mN] =
          milli(ph::kGuidancePlaneStiffness_N_per_m * depth_m);
      f.tool_state[ph::kGuidanceLambdaTarget_mN] = milli(
          ph::circle_pen(radius, fx::Q<30>::from_double(turns)).press_N.to_double());
    }
    if (k < kTrail) s.context.trail.push_back(f);
    else s.frame = f;
  }
  return s;
}

ToolState phantom_guidance_state(const std::filesystem::path& models_dir) {
  return guidance_state(models_dir, "tool_phantom_guidance", false);
}

ToolState phantom_guidance_plane_state(const std::filesystem::path& models_dir) {
  return guidance_state(models_dir, "tool_phantom_guidance_plane", true);
}

Scene tool_state_scene(const ToolState& state) {
  FrameView view;
  view.width_px = kWidth_px;
  view.height_px = kHeight_px;
  return telemetry_scene(state.model, state.frame, state.context, view);
}

}  // namespace haptos::viz::snapshot
