#include "fault_injector.hpp"

#include <algorithm>
#include <cmath>

namespace haptos::simboard {
namespace {

constexpr double kNsPerUs = 1000.0;

}  // namespace

bool StepInjection::any() const noexcept {
  bool glitch = false;
  for (const std::int32_t c : glitch_counts) {
    glitch = glitch || c != 0;
  }
  return drop || corrupt || late_ns != 0 || stall || deadman_release || amp_fault || glitch;
}

std::uint64_t step_of(double t_s, std::uint32_t rate_Hz) {
  return static_cast<std::uint64_t>(std::llround(t_s * static_cast<double>(rate_Hz)));
}

FaultSchedule make_fault_schedule(const scenario::Scenario& s) {
  using scenario::FaultKind;
  FaultSchedule schedule;
  for (const scenario::FaultEvent& f : s.faults) {
    ScheduledFault sf;
    sf.event = f;
    sf.first_step = step_of(f.t_s, s.run.rate_Hz);
    switch (f.kind) {
      case FaultKind::kLostFrames:
      case FaultKind::kLateFrame:
      case FaultKind::kCorruptFrame:
      case FaultKind::kEncoderGlitch:
      case FaultKind::kFtSpike:
        sf.steps = f.count;
        break;
      case FaultKind::kFtOverload:
      case FaultKind::kDeadmanRelease:
      case FaultKind::kFirmwareStall:
      case FaultKind::kAmpFault:
        sf.steps = std::max<std::uint64_t>(1, step_of(f.duration_s, s.run.rate_Hz));
        break;
    }
    schedule.faults.push_back(sf);
  }
  return schedule;
}

StepInjection injection_at(const FaultSchedule& schedule, std::uint64_t step) {
  using scenario::FaultKind;
  StepInjection in;
  for (const ScheduledFault& sf : schedule.faults) {
    if (step < sf.first_step || step >= sf.first_step + sf.steps) {
      continue;
    }
    const scenario::FaultEvent& f = sf.event;
    switch (f.kind) {
      case FaultKind::kLostFrames:
        in.drop = true;
        break;
      case FaultKind::kLateFrame:
        in.late_ns = static_cast<std::uint32_t>(f.delay_us * kNsPerUs);
        break;
      case FaultKind::kCorruptFrame:
        in.corrupt = true;
        break;
      case FaultKind::kEncoderGlitch:
        in.glitch_counts[f.joint - 1] += f.counts;
        break;
      case FaultKind::kFtSpike:
      case FaultKind::kFtOverload:
        // Applied by the ATI model's own injection list (lockstep.cpp), timed the same way.
        break;
      case FaultKind::kDeadmanRelease:
        in.deadman_release = true;
        break;
      case FaultKind::kFirmwareStall:
        in.stall = true;
        break;
      case FaultKind::kAmpFault:
        in.amp_fault = true;
        break;
    }
  }
  return in;
}

}  // namespace haptos::simboard
