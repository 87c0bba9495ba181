// dumbbell_step per contact mode, fixed point (the firmware) beside the double twin: one servo
// period (1 kHz, one substep) from a prepared state of that mode, under wrenches cycled from a
// fixed-seed table. Names are step/<implementation>/<mode>:
//   free8     free flight, wheels free (8 DOF)
//   free6     free flight, wheels locked (6 DOF)
//   wheel     one wheel on the plane (a normal impulse each step)
//   rolling   both wheels rolling (3 DOF, normal forces included)
// The state is restored before each step, so every iteration is one step of that mode.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>

#include "haptos/tools/dumbbell/dumbbell_model.hpp"
#include "haptos/twins/dumbbell/dumbbell_model.hpp"

namespace {

namespace fw = haptos::tools::dumbbell;
namespace tw = haptos::twins::dumbbell;
namespace fx = haptos::fx;

constexpr std::size_t kWrenches = 64;  // a power of two: the index wraps with a mask
constexpr std::uint64_t kSeed = 20261213;
constexpr double kDt_s = 1e-3;
constexpr double kForce_N = 20.0;
constexpr double kMoment_Nm = 0.5;
constexpr double kPrepareLimit = 5'000;

enum class Mode { kFree8, kFree6, kWheel, kRolling };

struct Case {
  fw::DumbbellParams pf;
  tw::Params pt;
  fw::DumbbellState sf;
  tw::State st;
  std::array<fw::DumbbellWrench, kWrenches> wf{};
  std::array<tw::Wrench, kWrenches> wt{};
};

Case make_case(Mode mode) {
  fw::DumbbellWire w;
  w.wheels_free = mode == Mode::kFree6 ? 0 : 1;
  w.gravity_mm_per_s2 = mode == Mode::kWheel || mode == Mode::kRolling ? 9'810 : 0;
  Case c{fw::dumbbell_params(w), tw::params_from_wire(w), {}, {}, {}, {}};
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t i = 0; i < kWrenches; ++i) {
    for (std::size_t a = 0; a < 3; ++a) {
      // Rolling and one-wheel cases press down (-z) so that they stay in their mode.
      const double down =
          (mode == Mode::kWheel || mode == Mode::kRolling) && a == 2 ? -kForce_N : 0;
      c.wf[i].f_N[a] = fw::QForceN::from_double(kForce_N * 0.5 * unit(rng) + down);
      c.wf[i].m_Nm[a] = fw::QMomentNm::from_double(kMoment_Nm * 0.1 * unit(rng));
      c.wt[i].f_N[static_cast<int>(a)] = c.wf[i].f_N[a].to_double();
      c.wt[i].m_Nm[static_cast<int>(a)] = c.wf[i].m_Nm[a].to_double();
    }
  }
  const double z = mode == Mode::kFree8 || mode == Mode::kFree6 ? 0.6 : 0.3105;
  haptos::robot::Pose T;
  T.R = fx::Rot3{};
  T.R(0, 2) = fx::Q30::one();
  T.R(1, 0) = fx::Q30::one();
  T.R(2, 1) = fx::Q30::one();
  T.p_m[2] = haptos::robot::QPos::from_double(z);
  fw::dumbbell_init(c.pf, T, c.sf);
  tw::Pose Tt;
  Tt.R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Tt.p_m = Eigen::Vector3d(0.0, 0.0, z);
  tw::init(c.pt, Tt, c.st);
  c.sf.omega_D_rad_per_s = {{fw::QAngVel::from_double(1.0), fw::QAngVel::from_double(0.2),
                             fw::QAngVel::from_double(-0.1)}};
  c.st.omega_D_rad_per_s = Eigen::Vector3d(1.0, 0.2, -0.1);
  if (mode == Mode::kWheel) {
    c.sf.euler_rad[1] = fw::QAngle::from_double(0.05);
    c.st.euler_rad.y() = 0.05;
    c.sf.omega_D_rad_per_s = {};
    c.st.omega_D_rad_per_s.setZero();
  }
  const fw::DumbbellContact target = mode == Mode::kWheel     ? fw::DumbbellContact::kWheel1
                                     : mode == Mode::kRolling ? fw::DumbbellContact::kRolling
                                                              : fw::DumbbellContact::kFree;
  for (int i = 0; i < kPrepareLimit && (c.sf.contact != target || c.st.contact != target); ++i) {
    if (c.sf.contact != target) {
      fw::dumbbell_step(c.pf, fw::DumbbellWrench{}, fw::QSeconds::from_double(kDt_s), c.sf);
    }
    if (c.st.contact != target) {
      tw::step(c.pt, tw::Wrench{}, kDt_s, c.st);
    }
  }
  return c;
}

void step_fixed(benchmark::State& bs, Mode mode) {
  const Case c = make_case(mode);
  const fw::QSeconds dt = fw::QSeconds::from_double(kDt_s);
  std::size_t i = 0;
  fw::DumbbellState s = c.sf;
  for (auto _ : bs) {
    s = c.sf;
    fw::dumbbell_step(c.pf, c.wf[i], dt, s);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & (kWrenches - 1);
  }
  bs.counters["in_mode"] = c.sf.contact == s.contact ? 1 : 0;
}

void step_twin(benchmark::State& bs, Mode mode) {
  const Case c = make_case(mode);
  std::size_t i = 0;
  tw::State s = c.st;
  for (auto _ : bs) {
    s = c.st;
    tw::step(c.pt, c.wt[i], kDt_s, s);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & (kWrenches - 1);
  }
  bs.counters["in_mode"] = c.st.contact == s.contact ? 1 : 0;
}

BENCHMARK_CAPTURE(step_fixed, free8, Mode::kFree8)->Name("step/fixed/free8");
BENCHMARK_CAPTURE(step_fixed, free6, Mode::kFree6)->Name("step/fixed/free6");
BENCHMARK_CAPTURE(step_fixed, wheel, Mode::kWheel)->Name("step/fixed/wheel");
BENCHMARK_CAPTURE(step_fixed, rolling, Mode::kRolling)->Name("step/fixed/rolling");
BENCHMARK_CAPTURE(step_twin, free8, Mode::kFree8)->Name("step/twin/free8");
BENCHMARK_CAPTURE(step_twin, free6, Mode::kFree6)->Name("step/twin/free6");
BENCHMARK_CAPTURE(step_twin, wheel, Mode::kWheel)->Name("step/twin/wheel");
BENCHMARK_CAPTURE(step_twin, rolling, Mode::kRolling)->Name("step/twin/rolling");

}  // namespace
