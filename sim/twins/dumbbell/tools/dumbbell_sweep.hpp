// haptos-dumbbell-sweep's closed-loop run (dumbbell_sweep_run.cpp: the PUMA 560 twin plant, the
// estimator's signals, the firmware's dumbbell tool and the supervisor's command shaping), shared
// with its driver (dumbbell_sweep_main.cpp: the bisections and the table). Issue 6, seed 000 §7.1.
#pragma once

#include <cstdint>

#include "haptos/model/load_robot.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"

namespace haptos::twins::dumbbell::sweep {

inline constexpr double kMassMax_kg = 10.0;
inline constexpr double kMassMin_kg = 0.021;  // dumbbell_model_test LightestLockedDumbbellFits...
// The inertia bisection: 10 kg, lengths scaled by s (s = 0.05: r 1, L 15, R 5 mm, the 1 mm grid).
inline constexpr double kInertiaMass_kg = 10.0;
inline constexpr double kScaleMin = 0.05;
inline constexpr double kScaleMax = 1.0;
// The shipped rise time (servo_config.cpp kTorqueRiseTime_s), the base of --rise-time-ms.
inline constexpr double kShippedRiseTime_ms = 100.0;

enum class Test { kTranslation, kRotation };

// Why a run is not stable (the table's "fails by" column).
enum class Failure { kNone, kRefused, kOverflow, kOverSpeed, kJointLimit, kTracking, kNoDecay };

[[nodiscard]] const char* failure_name(Failure f);

// The dumbbell of one run: total mass (0.6 / 0.2 / 0.2 split) and the length scale s.
struct Dumbbell {
  double m_kg = kMassMax_kg;
  double scale = kScaleMax;
};

struct Config {
  std::uint32_t rate_Hz = 1000;
  std::int32_t tracking_mHz = tools::dumbbell::kTrackingDefault_mHz;
  std::int32_t substeps = 1;
  double rise_time_ms = kShippedRiseTime_ms;
  double jerk_m_per_s3 = 0.0;  // 0: the measured wrench goes to the tool unshaped
};

struct Outcome {
  bool stable = false;
  Failure failure = Failure::kNone;
  double worst_tracking_m = 0.0;
};

// One closed-loop run with dumbbell db (the criteria: dumbbell_sweep_main.cpp's header).
[[nodiscard]] Outcome run(const model::RobotModelD& twin, const Config& cfg, Test test,
                          const Dumbbell& db);

// It of the dumbbell (dumbbell_model.hpp's formula via the twin), wheels locked as in the runs.
[[nodiscard]] double transverse_inertia(const Dumbbell& db);

}  // namespace haptos::twins::dumbbell::sweep
