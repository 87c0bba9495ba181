// Writes a small synthetic recording for the haptos-viz script tests (viz_cli_test.sh): 1.5 s of
// 6-joint telemetry at 200 Hz on the wall tool (joint 2 sweeping, the hand pushing 0..20 N), the
// supervisor going IDLE → ACTIVE → FAULT at 1.0 s with an F/T overload fault event. With
// --bad-frame, the frame at 0.7 s claims 5 joints: a state no robot draws, mid-run (a sequence
// must fail there and leave nothing behind).
// Usage: viz_make_test_recording OUT.htrec [--bad-frame]
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <string_view>

#include "haptos/telemetry/recording.hpp"

namespace {

constexpr int kFrames = 300;
constexpr std::uint64_t kPeriod_ns = 5'000'000;  // 200 Hz
constexpr int kFaultFrame = 200;                 // 1.0 s
constexpr int kActiveFrame = 20;
constexpr int kBadFrame = 140;                   // 0.7 s: a frame the 10 fps test sequence draws
constexpr std::uint8_t kBadJointCount = 5;
constexpr std::uint8_t kIdle = 1, kActive = 3, kFault = 4;  // safety::SafetyState
constexpr std::uint16_t kWallTool = 3;
constexpr std::uint16_t kFtOverloadForce = 6;  // safety::FaultCode
constexpr double kQ0_urad[6] = {0, 785'398, 3'141'593, 0, 785'398, 0};  // qn
constexpr double kSweep_urad = 300'000;
constexpr double kPushMax_mN = 20'000;

}  // namespace

int main(int argc, char** argv) {
  const bool bad_frame = argc == 3 && std::string_view(argv[2]) == "--bad-frame";
  if (argc != 2 && !bad_frame) {
    std::fprintf(stderr, "usage: viz_make_test_recording OUT.htrec [--bad-frame]\n");
    return 2;
  }
  try {
    haptos::telemetry::RecordingWriter writer(argv[1]);
    for (int i = 0; i < kFrames; ++i) {
      haptos::wire::TelemetryFrame f;
      f.seq = static_cast<std::uint32_t>(i);
      f.t_ns = static_cast<std::uint64_t>(i) * kPeriod_ns;
      f.cycle = static_cast<std::uint64_t>(i);
      f.n_joints = 6;
      f.tool_id = kWallTool;
      f.ft_status = haptos::wire::FtStatus::kOk;
      f.safety_state = i < kActiveFrame ? kIdle : (i < kFaultFrame ? kActive : kFault);
      const double s = static_cast<double>(i) / kFrames;
      for (int k = 0; k < 6; ++k) f.q_urad[k] = static_cast<std::int32_t>(kQ0_urad[k]);
      f.q_urad[1] += static_cast<std::int32_t>(kSweep_urad * std::sin(2.0 * std::numbers::pi * s));
      f.tau_cmd_uNm[1] = static_cast<std::int32_t>(1e7 * std::cos(2.0 * std::numbers::pi * s));
      f.force_sensor_mN[2] = static_cast<std::int32_t>(-kPushMax_mN * s);
      if (i >= kFaultFrame) f.last_fault_code = kFtOverloadForce;
      if (bad_frame && i == kBadFrame) f.n_joints = kBadJointCount;
      if (!writer.append_frame(f.t_ns, f)) return 1;
      if (i == kFaultFrame) {
        haptos::wire::EventFrame e;
        e.seq = 1;
        e.t_ns = f.t_ns;
        e.cycle = f.cycle;
        e.code = kFtOverloadForce;
        e.severity = haptos::wire::Severity::kFault;
        haptos::wire::set_event_text(e, "F/T force overload");
        if (!writer.append_frame(f.t_ns, e)) return 1;
      }
    }
    writer.commit();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viz_make_test_recording: %s\n", e.what());
    return 1;
  }
  return 0;
}
