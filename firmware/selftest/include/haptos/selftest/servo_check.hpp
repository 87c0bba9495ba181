// The servo check of the self-test: the whole command path of the firmware — the PUMA 560's servo
// model (firmware/app servo_config), estimator, gravity tool, safety supervisor — run for
// kServoCheckCycles servo_steps on a fixed SensorFrame at kServoCheckPose_urad (joint angles as
// the TRC board delivers them, dead-man held, armed at the second cycle). Once the arming ramp is
// over, every command must equal g(q) at that pose as the double twin (sim/model) computes it on
// the build machine, kServoCheckExpected_uNm, within issue 3's gravity bound of 0.01 N·m; the
// supervisor must stay active with nothing latched. One report line, "servo.puma560.gravity":
// vectors = compared commands × joints, error and bound in µN·m (the command's LSB), cycles per
// servo_step.
//
// The expected torques are constants here (q̇ = 0: no friction term), written from the twin; the
// host test tests/unit/firmware/app/servo_check_reference_test.cpp recomputes them with the twin
// from the URDF and drive file and fails when they drift from the model.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/selftest/check.hpp"

namespace haptos::selftest {

inline constexpr std::size_t kServoCheckJoints = 6;
// A pose inside every soft limit, away from each singularity (|q5| = 0.7 rad, elbow 1.18 rad from
// stretched, wrist centre 0.68 m from the shoulder plane) with the tool at (0.84, 0.01, 0.96) m.
inline constexpr std::array<std::int32_t, kServoCheckJoints> kServoCheckPose_urad = {
    200'000, 900'000, -2'700'000, 100'000, 700'000, 100'000};
// g(q) of the twin at that pose, µN·m.
inline constexpr std::array<std::int32_t, kServoCheckJoints> kServoCheckExpected_uNm = {
    0, 30'827'103, 8'483'874, -1'770, 25'074, 0};
inline constexpr std::uint32_t kServoCheckBound_uNm = 10'000;  // 0.01 N·m, issue 3
inline constexpr std::uint32_t kServoCheckRate_Hz = 1'000;
// 0.5 s of arming ramp at 1 kHz, then 100 compared cycles.
inline constexpr std::uint32_t kServoCheckCompareFrom = 600;
inline constexpr std::uint32_t kServoCheckCycles = 700;

inline constexpr std::size_t kServoCheckCount = 1;

// The servo checks run after the robot checks, each one report line.
[[nodiscard]] CheckResult run_servo_check(std::size_t index) noexcept;

}  // namespace haptos::selftest
