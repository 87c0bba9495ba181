// The fixed-point dumbbell (firmware) against its double twin over scripted wrench sequences:
// seed 000 §7.1's cases 1–3 in free flight (forces along X, Y, Z; then torques about X, Y, Z;
// then both), rolling on the plane with a push and a steering torque, and a roll / lift / move /
// touch-down sequence. Both integrate the same Q16-rounded wrench with the same scheme, so they
// differ only by the fixed point's roundings. The dominant one is the speeds' own: each step's
// increment rounds to the state format (½ LSB: 3.0e-8 rad/s in Q24, 7.5e-9 m/s in Q26), and under
// a steady push it rounds the same way every step, so the bound grows linearly with the steps:
// speeds <= n ½ LSB, positions and angles <= their integral, n t ½ LSB (times R or R/L when the
// error is a wheel spin's). Each test asserts that bound and prints what it measured: the model's
// error feedback (DumbbellState::residual) keeps the measured differences 10 to 100 times below.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>

#include "haptos/fx/status.hpp"
#include "haptos/tools/dumbbell/dumbbell_model.hpp"
#include "haptos/twins/dumbbell/dumbbell_model.hpp"

namespace haptos {
namespace {

namespace fw = tools::dumbbell;
namespace tw = twins::dumbbell;

constexpr double kDt_s = 1e-3;
constexpr double kPhase_s = 1.0;  // one push (a half sine) per axis
constexpr double kHalfLsbAngVel = 0.5 / (1 << fw::QAngVel::kFracBits);  // rad/s
constexpr double kHalfLsbLinVel = 0.5 / (1 << fw::QLinVel::kFracBits);  // m/s

// The linear-accumulation bounds over n steps of kDt_s (see the file comment).
struct Bounds {
  double spin;   // rad/s
  double v;      // m/s
  double p;      // m
  double angle;  // rad
};
Bounds accumulation_bounds(int n, double wheel_radius_m, double length_m) {
  const double t = n * kDt_s;
  const double spin = n * kHalfLsbAngVel;
  const double v = n * kHalfLsbLinVel + wheel_radius_m * spin;
  return {spin, v, v * t, (n * kHalfLsbAngVel + wheel_radius_m / length_m * spin) * t};
}

struct TwinRun {
  fw::DumbbellParams pf;
  tw::Params pt;
  fw::DumbbellState sf;
  tw::State st;
  double worst_p_m = 0.0;
  double worst_angle_rad = 0.0;
  double worst_spin_rad_per_s = 0.0;
  double worst_v_m_per_s = 0.0;
  int mode_mismatches = 0;
  double farthest_m = 0.0;  // the CM's largest excursion from the box centre, per axis (twin)

  TwinRun(const fw::DumbbellWire& w, double z_m)
      : pf(fw::dumbbell_params(w)), pt(tw::params_from_wire(w)) {
    robot::Pose T;
    T.R = fx::Rot3{};
    T.R(0, 2) = fx::Q30::one();  // axle (handle z) along base x
    T.R(1, 0) = fx::Q30::one();
    T.R(2, 1) = fx::Q30::one();
    T.p_m[0] = robot::QPos::from_double(0.5);
    T.p_m[2] = robot::QPos::from_double(z_m);
    fw::dumbbell_init(pf, T, sf);
    tw::Pose Tt;
    Tt.R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    Tt.p_m = Eigen::Vector3d(0.5, 0.0, z_m);
    tw::init(pt, Tt, st);
  }

  // One servo period under the wrench (N, N·m, base axes), rounded to the F/T formats first.
  void step(const Eigen::Vector3d& f_N, const Eigen::Vector3d& m_Nm) {
    fw::DumbbellWrench wf;
    tw::Wrench wt;
    for (int i = 0; i < 3; ++i) {
      wf.f_N[i] = fw::QForceN::from_double(f_N[i]);
      wf.m_Nm[i] = fw::QMomentNm::from_double(m_Nm[i]);
      wt.f_N[i] = wf.f_N[i].to_double();
      wt.m_Nm[i] = wf.m_Nm[i].to_double();
    }
    fw::dumbbell_step(pf, wf, fw::QSeconds::from_double(kDt_s), sf);
    tw::step(pt, wt, kDt_s, st);
    compare();
  }

  void compare() {
    const robot::Pose Tf = fw::dumbbell_handle_pose(pf, sf);
    const tw::Pose Tt = tw::handle_pose(pt, st);
    Eigen::Matrix3d Rf;
    Eigen::Vector3d pf_m;
    for (int r = 0; r < 3; ++r) {
      pf_m[r] = Tf.p_m[r].to_double();
      for (int c = 0; c < 3; ++c) {
        Rf(r, c) = Tf.R(r, c).to_double();
      }
    }
    worst_p_m = std::max(worst_p_m, (pf_m - Tt.p_m).norm());
    // The rotation angle between the two from their chordal distance, ‖R1 - R2‖_F = 2√2 sin(θ/2)
    // (well conditioned at small θ, unlike acos of the trace).
    const double chord = (Rf - Tt.R).norm() / (2.0 * std::sqrt(2.0));
    worst_angle_rad = std::max(worst_angle_rad, 2.0 * std::asin(std::min(chord, 1.0)));
    for (int k = 0; k < 2; ++k) {
      worst_spin_rad_per_s =
          std::max(worst_spin_rad_per_s,
                   std::abs(sf.wheel_spin_rad_per_s[k].to_double() - st.wheel_spin_rad_per_s[k]));
    }
    const fw::DumbbellTwist vf = fw::dumbbell_handle_twist(pf, sf);
    const tw::Twist vt = tw::handle_twist(pt, st);
    for (int i = 0; i < 3; ++i) {
      worst_v_m_per_s =
          std::max(worst_v_m_per_s, std::abs(vf.v_m_per_s[i].to_double() - vt.v_m_per_s[i]));
    }
    mode_mismatches += sf.contact != st.contact ? 1 : 0;
    farthest_m = std::max(farthest_m, (st.p_cm_m - st.box_centre_m).cwiseAbs().maxCoeff());
  }

  void report(const char* name) const {
    std::cout << name << ": worst |Δp| " << worst_p_m << " m, angle " << worst_angle_rad
              << " rad, |Δv| " << worst_v_m_per_s << " m/s, spin " << worst_spin_rad_per_s
              << " rad/s, mode mismatches " << mode_mismatches << "\n";
  }
};

// A half-sine push of peak `peak` along `axis` during phase `k` of 1 s.
Eigen::Vector3d push(double t, int phase, int axis, double peak) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (t >= phase * kPhase_s && t < (phase + 1) * kPhase_s) {
    v[axis] = peak * std::sin(std::numbers::pi * (t - phase * kPhase_s) / kPhase_s);
  }
  return v;
}

// A full-sine twist (turn, then turn back to rest): the rotation stays bounded, as the thesis
// limits it to keep away from the singularities (§7.1, case 2).
Eigen::Vector3d twist(double t, int phase, int axis, double peak) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (t >= phase * kPhase_s && t < (phase + 1) * kPhase_s) {
    v[axis] = peak * std::sin(2.0 * std::numbers::pi * (t - phase * kPhase_s) / kPhase_s);
  }
  return v;
}

fw::DumbbellWire free_wire() {
  fw::DumbbellWire w;
  w.box_half_mm = fw::kBoxHalfMax_mm;
  return w;
}

void expect_within(const TwinRun& run, const Bounds& b) {
  EXPECT_LT(run.worst_spin_rad_per_s, b.spin);
  EXPECT_LT(run.worst_v_m_per_s, b.v);
  EXPECT_LT(run.worst_p_m, b.p);
  EXPECT_LT(run.worst_angle_rad, b.angle);
}

// Thesis case 1: 10 kg pushed along X, Y, Z in turn (10, 10, 5 N peaks; ~0.6 m/s, ~0.3 m travel).
TEST(DumbbellFixedVsTwin, Case1ForcesXYZ) {
  TwinRun run(free_wire(), 0.6);
  constexpr int kSteps = 3'000;
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * kDt_s;
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      f += push(t, axis, axis, axis == 2 ? 5.0 : 10.0);
    }
    run.step(f, Eigen::Vector3d::Zero());
  }
  run.report("case 1");
  EXPECT_EQ(run.st.contact, tw::DumbbellContact::kFree);
  EXPECT_GT((run.st.p_cm_m - run.st.box_centre_m).norm(), 0.2);
  expect_within(run, accumulation_bounds(kSteps, run.pt.wheel_radius_m, 2 * run.pt.half_length_m));
  EXPECT_EQ(run.mode_mismatches, 0);
}

// Four substeps per servo period, the whole roll / lift / touch-down path: the fixed point's
// h / 4 (a Q30 division by 4, exact) matches the twin's; the bounds count 4 n substeps.
TEST(DumbbellFixedVsTwin, SubstepsAgree) {
  fw::DumbbellWire w = free_wire();
  w.gravity_mm_per_s2 = 9'810;
  w.substeps = 4;
  TwinRun run(w, 0.32);
  constexpr int kSteps = 2'000;
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * kDt_s;
    const Eigen::Vector3d f(3.0, 10.0, t < 1.0 ? -20.0 : 110.0);
    run.step(f, Eigen::Vector3d(0.0, 0.0, 0.1));
  }
  run.report("substeps 4");
  EXPECT_EQ(run.st.contact, tw::DumbbellContact::kFree);
  expect_within(run,
                accumulation_bounds(4 * kSteps, run.pt.wheel_radius_m, 2 * run.pt.half_length_m));
  EXPECT_LE(run.mode_mismatches, 2);
}

// Thesis case 2: torques about base X, Y, Z in turn, each a turn and back (0.002, 0.1, 0.1 N·m
// peaks: 0.27 rad about X (the light shaft), 0.11 rad about Y and Z), wheels spinning (5, -3 rad/s,
// so the gyroscopic coupling acts).
TEST(DumbbellFixedVsTwin, Case2TorquesXYZ) {
  TwinRun run(free_wire(), 0.6);
  run.sf.wheel_spin_rad_per_s = {fw::QAngVel::from_double(5.0), fw::QAngVel::from_double(-3.0)};
  run.st.wheel_spin_rad_per_s = {5.0, -3.0};
  constexpr int kSteps = 3'000;
  double turned = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * kDt_s;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      m += twist(t, axis, axis, axis == 0 ? 0.002 : 0.1);
    }
    run.step(Eigen::Vector3d::Zero(), m);
    turned = std::max(turned, std::abs(run.st.euler_rad.y()));
  }
  run.report("case 2");
  EXPECT_GT(turned, 0.05);
  EXPECT_LT(turned, run.pt.beta_max_rad);  // never at the guard
  expect_within(run, accumulation_bounds(kSteps, run.pt.wheel_radius_m, 2 * run.pt.half_length_m));
  EXPECT_EQ(run.mode_mismatches, 0);
}

// Thesis case 3: forces and torques together, unequal wheels (the CM off the handle couples them).
TEST(DumbbellFixedVsTwin, Case3ForcesAndTorques) {
  fw::DumbbellWire w = free_wire();
  w.wheel1_mass_g = 3'000;
  w.wheel2_mass_g = 1'000;
  TwinRun run(w, 0.6);
  constexpr int kSteps = 3'000;
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * kDt_s;
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      f += push(t, axis, (axis + 1) % 3, 8.0);
      m += twist(t, axis, axis, axis == 0 ? 0.002 : 0.1);
    }
    run.step(f, m);
  }
  run.report("case 3");
  expect_within(run, accumulation_bounds(kSteps, run.pt.wheel_radius_m, 2 * run.pt.half_length_m));
  EXPECT_EQ(run.mode_mismatches, 0);
}

// Pushed down onto the plane, rolled along +y, steered with a vertical torque, with gravity.
TEST(DumbbellFixedVsTwin, RollAndSteer) {
  fw::DumbbellWire w = free_wire();
  w.gravity_mm_per_s2 = 9'810;
  TwinRun run(w, 0.32);
  constexpr int kSteps = 4'000;
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * kDt_s;
    const Eigen::Vector3d f(0.0, t > 0.5 && t < 1.5 ? 3.0 : 0.0, -20.0);
    const Eigen::Vector3d m(0.0, 0.0, t > 2.0 && t < 3.0 ? 0.3 : 0.0);
    run.step(f, m);
  }
  run.report("roll and steer");
  EXPECT_EQ(run.st.contact, tw::DumbbellContact::kRolling);
  EXPECT_LT(run.farthest_m, run.pt.box_half_m);  // the box's walls are not part of this run
  EXPECT_GT(std::abs(run.st.euler_rad.x()), 0.1);
  expect_within(run, accumulation_bounds(kSteps, run.pt.wheel_radius_m, 2 * run.pt.half_length_m));
  EXPECT_EQ(run.mode_mismatches, 0);
}

// Roll, lift off, move, touch down again (seed 000 Fig. 7.20–7.23): the wheels keep their spin in
// the air and drive the dumbbell at re-contact.
TEST(DumbbellFixedVsTwin, LiftAndRecontact) {
  fw::DumbbellWire w = free_wire();
  w.gravity_mm_per_s2 = 9'810;
  TwinRun run(w, 0.3105);
  constexpr int kSteps = 5'000;
  bool lifted = false;
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * kDt_s;
    Eigen::Vector3d f(0.0, t < 1.0 ? 5.0 : 0.0, 0.0);
    if (t >= 1.5 && t < 2.0) {
      f.z() = 110.0;  // pull up against the 98.1 N weight
    } else if (t >= 2.0 && t < 2.5) {
      f = Eigen::Vector3d(5.0, -20.0, 98.1);  // carry it sideways
    } else if (t >= 3.0) {
      f.z() = 50.0;  // let it settle back down, lighter
    }
    run.step(f, Eigen::Vector3d::Zero());
    lifted = lifted || run.st.contact == tw::DumbbellContact::kFree;
  }
  run.report("lift and recontact");
  EXPECT_TRUE(lifted);
  EXPECT_LT(run.farthest_m, run.pt.box_half_m);
  EXPECT_EQ(run.st.contact, tw::DumbbellContact::kRolling);
  expect_within(run, accumulation_bounds(kSteps, run.pt.wheel_radius_m, 2 * run.pt.half_length_m));
  EXPECT_LE(run.mode_mismatches, 2);  // the touch-down step may differ by one sample
}

}  // namespace
}  // namespace haptos
