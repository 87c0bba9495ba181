// haptos-dumbbell-sweep: the smallest dumbbell mass and inertia the admittance loop renders stably
// (seed 000 §7.1: "simulation of small masses and inertias cause stability problems"; issue 6).
//
// One run is the closed loop the HIL scenarios exercise, in one process: the PUMA 560 in double
// precision (sim/model: M(q) q̈ + C q̇ + g + friction = τ + Jᵀ F_hand, semi-implicit Euler with
// ⌈10 kHz / rate⌉ substeps like sim/plant), the estimator's signals (encoder angles quantised to
// each drive's count, velocity by backward difference through the 20 Hz first-order low-pass, the
// F/T wrench through the 5 ms low-pass: servo_config.cpp's constants) and the firmware's dumbbell
// tool itself (fixed point, dumbbell_tool_step) at the servo rate, its command shaped as the
// supervisor shapes it on the way out: saturated at each drive's torque limit and rate limited to
// the full range in kTorqueRiseTime_s (safety::saturate_and_rate_limit with the limits
// app::build_servo_model gives the PUMA at that rate). The hand is the sim operator's
// spring-damper (300 N/m, 10 N·s/m; rotational 5 N·m/rad, 0.3 N·m·s/rad, ASSUMPTION: a relaxed
// wrist, damping ratio 0.18 on the 10 kg dumbbell, so its own oscillation decays within the run)
// holding the handle; its reference steps by 20 mm along Y (translation test) or 0.1 rad
// about the vertical (rotation test, transverse to the axle) at 0.2 s.
//
// Stable means: the model accepts the dumbbell (dumbbell_wire_ok), no fixed-point overflow, no
// joint above its URDF speed limit or beyond its hard limit (the supervisor's faults: a run ends
// there), the handle within 5 mm of
// the dumbbell all run, and the motion dying out — the peak handle speed over the last 0.5 s of
// the 3 s run below half of the peak over the first 0.5 s after the step. Two bisections on a log
// scale per setting: (1) on the total mass, the geometry fixed (r 20, L 300, R 100 mm), so It and
// I1 follow the mass, between 10 kg and 21 g (the lightest dumbbell of this geometry whose locked
// rolling M_r⁻¹ fits its 4096 1/(kg·m²)); (2) on the inertia alone, the mass fixed at 10 kg and
// every length scaled by s in [0.05, 1] (It ∝ s²). The table gives, per rate, tracking bandwidth
// (the coupling: tracking_mHz) and integrator substeps, the smallest stable mass with its It and
// the smallest stable It, each with what fails just below it.
//
// Two variants, options of the sweep only (the firmware is unchanged by them):
// --rise-time-ms scales the supervisor's torque-rate limit to the full range in that time (the
// shipped kTorqueRiseTime_s is 100 ms); --jerk-m-per-s3 shapes the admittance's input to what
// the rate-limited arm can follow: the wrench the tool sees changes by at most m j T per period
// (|Δf|, the dumbbell's jerk bounded by j) and It (j / kJerkLever_m) T (|Δm|), 0 = off. It is a
// prototype of a reference shaped to the torque-rate limit: the tool's - Jᵀ F feed-forward sees the
// shaped wrench too, so while the shaping is active the hand's unshaped remainder pushes the arm.
//
//   haptos-dumbbell-sweep [--rate 1000,4000] [--tracking-mHz 4000,6000,8000] [--substeps 1,4]
//                         [--rise-time-ms 100,50,25] [--jerk-m-per-s3 0,450]
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "dumbbell_sweep.hpp"

namespace {

namespace tdb = haptos::tools::dumbbell;
using namespace haptos::twins::dumbbell::sweep;

constexpr int kBisections = 7;       // (10 kg / 21 g) ^ (1/2^7): the threshold to 4.9 %
constexpr int kScaleBisections = 6;  // 20 ^ (1/2^6): s to 4.8 %, It to 9.8 %
constexpr std::int32_t kRiseMin_ms = 10;
constexpr std::int32_t kRiseMax_ms = 100;

struct Boundary {
  double value = std::nan("");     // the smallest stable mass (kg) or scale found
  Failure below = Failure::kNone;  // what the largest unstable value tried failed by
};

// Bisects log(x) between a stable hi and an unstable lo, x the mass (kg) or the length scale;
// the dumbbell of x is make(x). NaN when hi itself is unstable; lo when lo is stable.
template <class Make>
Boundary bisect(const haptos::model::RobotModelD& twin, const Config& cfg, Test test, double lo_x,
                double hi_x, int steps, Make make) {
  Boundary b;
  const Outcome top = run(twin, cfg, test, make(hi_x));
  if (!top.stable) {
    b.below = top.failure;
    return b;
  }
  const Outcome bottom = run(twin, cfg, test, make(lo_x));
  if (bottom.stable) {
    b.value = lo_x;
    return b;
  }
  b.below = bottom.failure;
  double lo = std::log(lo_x);  // unstable
  double hi = std::log(hi_x);  // stable
  for (int i = 0; i < steps; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Outcome o = run(twin, cfg, test, make(std::exp(mid)));
    if (o.stable) {
      hi = mid;
    } else {
      lo = mid;
      b.below = o.failure;
    }
  }
  b.value = std::exp(hi);
  return b;
}

template <class T>
std::vector<T> parse_list(const std::string& text, const char* what) {
  std::vector<T> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string item =
        text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) {
      throw std::runtime_error(std::string("--") + what + ": '" + item + "' is not an integer");
    }
    out.push_back(static_cast<T>(v));
    if (comma == std::string::npos) {
      break;
    }
    pos = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Smallest stable dumbbell mass and inertia of the admittance loop (issue 6)"};
  std::string rates = "1000,4000";
  std::string tracking = "4000,6000,8000";
  std::string substeps = "1";
  std::string rise = "100";
  std::string jerk = "0";
  std::string models = HAPTOS_MODELS_DIR;
  app.add_option("--rate", rates, "servo rates, Hz (1000..4000), comma separated");
  app.add_option("--tracking-mHz", tracking, "tracking bandwidths, mHz, comma separated");
  app.add_option("--substeps", substeps, "dumbbell integrator substeps, comma separated");
  app.add_option("--rise-time-ms", rise,
                 "torque rise times of the rate limit, ms (10..100; shipped 100), comma separated");
  app.add_option("--jerk-m-per-s3", jerk,
                 "jerk bound of the shaped admittance input, m/s^3 (0 = off), comma separated");
  app.add_option("--models-dir", models, "directory of puma560.drive.toml");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "haptos-dumbbell-sweep: %s\n", e.what());
    return 2;
  }
  try {
    const auto rate_list = parse_list<std::uint32_t>(rates, "rate");
    const auto tracking_list = parse_list<std::int32_t>(tracking, "tracking-mHz");
    const auto substep_list = parse_list<std::int32_t>(substeps, "substeps");
    const auto rise_list = parse_list<std::int32_t>(rise, "rise-time-ms");
    const auto jerk_list = parse_list<std::int32_t>(jerk, "jerk-m-per-s3");
    for (const std::int32_t r : rise_list) {
      if (r < kRiseMin_ms || r > kRiseMax_ms) {
        throw std::runtime_error("--rise-time-ms: " + std::to_string(r) + " is outside 10..100");
      }
    }
    for (const std::int32_t j : jerk_list) {
      if (j < 0) {
        throw std::runtime_error("--jerk-m-per-s3: " + std::to_string(j) + " is negative");
      }
    }
    for (const std::uint32_t r : rate_list) {
      if (r < 1000 || r > 4000) {
        throw std::runtime_error("--rate: " + std::to_string(r) + " Hz is outside 1000..4000");
      }
    }
    for (const std::int32_t f : tracking_list) {
      if (f < tdb::kTrackingMin_mHz || f > tdb::kTrackingMax_mHz) {
        throw std::runtime_error("--tracking-mHz: " + std::to_string(f) + " is outside " +
                                 std::to_string(tdb::kTrackingMin_mHz) + ".." +
                                 std::to_string(tdb::kTrackingMax_mHz));
      }
    }
    for (const std::int32_t n : substep_list) {
      if (n < 1 || n > tdb::kSubstepsMax) {
        throw std::runtime_error("--substeps: " + std::to_string(n) + " is outside 1.." +
                                 std::to_string(tdb::kSubstepsMax));
      }
    }
    const haptos::model::RobotModelD twin =
        haptos::model::load_robot(models + "/puma560.drive.toml");
    std::printf(
        "| rate Hz | tracking Hz | substeps | rise ms | jerk m/s³ | test | smallest stable mass kg "
        "| its It "
        "kg·m² | fails below by | smallest stable It kg·m² (10 kg) | fails below by |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    const auto by_mass = [](double m) { return Dumbbell{m, kScaleMax}; };
    const auto by_scale = [](double sc) { return Dumbbell{kInertiaMass_kg, sc}; };
    for (const std::uint32_t r : rate_list) {
      for (const std::int32_t f : tracking_list) {
        for (const std::int32_t n : substep_list) {
          for (const std::int32_t rt_ms : rise_list) {
            for (const std::int32_t jk : jerk_list) {
              const Config cfg{r, f, n, static_cast<double>(rt_ms), static_cast<double>(jk)};
              for (const Test test : {Test::kTranslation, Test::kRotation}) {
                const Boundary m =
                    bisect(twin, cfg, test, kMassMin_kg, kMassMax_kg, kBisections, by_mass);
                const Boundary sc =
                    bisect(twin, cfg, test, kScaleMin, kScaleMax, kScaleBisections, by_scale);
                std::printf("| %u | %.1f | %d | %d | %d | %s | %.3g | %.3g | %s | %.3g | %s |\n", r,
                            f * 1e-3, n, rt_ms, jk,
                            test == Test::kTranslation ? "20 mm step" : "0.1 rad yaw step", m.value,
                            transverse_inertia(by_mass(m.value)), failure_name(m.below),
                            transverse_inertia(by_scale(sc.value)), failure_name(sc.below));
                std::fflush(stdout);
              }
            }
          }
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptos-dumbbell-sweep: %s\n", e.what());
    return 2;
  }
  return 0;
}
