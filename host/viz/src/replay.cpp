#include "haptos/viz/replay.hpp"

#include <algorithm>
#include <cstdio>

#include "haptos/telemetry/recording.hpp"

namespace haptos::viz {
namespace {

constexpr double kNsPerS = 1e9;

// After a damaged record the reader stands at the next record when the damage was inside a frame
// (bad CRC, unknown version or kind), or at garbage when the length field itself was hit: each
// further call consumes at least a record header, and the file's end stops it. This bound only
// guards against a file that is one long run of garbage.
constexpr std::uint64_t kMaxDamagedRecords = 1'000'000;

}  // namespace

Replay load_replay(const std::filesystem::path& path) {
  telemetry::RecordingReader reader(path);
  Replay replay;
  ReplayStats& stats = replay.stats;
  std::uint64_t newest_t_ns = 0;
  telemetry::RecordedFrame record;
  while (stats.damaged < kMaxDamagedRecords) {
    try {
      if (!reader.next(record)) break;
    } catch (const telemetry::RecordingError& e) {
      if (stats.damaged == 0) stats.first_damage = e.what();
      ++stats.damaged;
      continue;
    }
    ++stats.records;
    switch (record.frame.kind) {
      case wire::FrameKind::kTelemetry:
        if (!replay.telemetry.empty() && record.frame.telemetry.t_ns < newest_t_ns) {
          ++stats.reordered;
        }
        newest_t_ns = std::max(newest_t_ns, record.frame.telemetry.t_ns);
        replay.telemetry.push_back(record.frame.telemetry);
        break;
      case wire::FrameKind::kEvent:
        replay.events.push_back(record.frame.event);
        break;
      default:
        ++stats.other;
        break;
    }
  }
  const auto by_time = [](const auto& a, const auto& b) {
    return a.t_ns < b.t_ns || (a.t_ns == b.t_ns && a.seq < b.seq);
  };
  std::stable_sort(replay.telemetry.begin(), replay.telemetry.end(), by_time);
  std::stable_sort(replay.events.begin(), replay.events.end(), by_time);
  const auto same = [](const wire::TelemetryFrame& a, const wire::TelemetryFrame& b) {
    return a.t_ns == b.t_ns && a.seq == b.seq;
  };
  const auto end = std::unique(replay.telemetry.begin(), replay.telemetry.end(), same);
  stats.duplicates = static_cast<std::uint64_t>(replay.telemetry.end() - end);
  replay.telemetry.erase(end, replay.telemetry.end());
  stats.telemetry = replay.telemetry.size();
  stats.events = replay.events.size();
  return replay;
}

const wire::TelemetryFrame* telemetry_at(const Replay& replay, std::uint64_t t_since_start_ns) {
  if (replay.telemetry.empty()) return nullptr;
  const std::uint64_t t_ns = replay.t0_ns() + t_since_start_ns;
  const auto after = std::upper_bound(
      replay.telemetry.begin(), replay.telemetry.end(), t_ns,
      [](std::uint64_t t, const wire::TelemetryFrame& f) { return t < f.t_ns; });
  return after == replay.telemetry.begin() ? &replay.telemetry.front() : &*(after - 1);
}

std::string last_fault_event(const Replay& replay, std::uint64_t t_ns) {
  std::string text;
  for (const wire::EventFrame& e : replay.events) {
    if (e.t_ns > t_ns) break;
    if (e.severity == wire::Severity::kFault) text = e.text.data();
  }
  return text;
}

std::string replay_summary(const Replay& replay) {
  const ReplayStats& s = replay.stats;
  char head[160];
  std::snprintf(head, sizeof head, "%llu telemetry frames over %.3f s, %llu events",
                static_cast<unsigned long long>(s.telemetry),
                static_cast<double>(replay.duration_ns()) / kNsPerS,
                static_cast<unsigned long long>(s.events));
  std::string line = head;
  if (s.damaged > 0) {
    line += "; " + std::to_string(s.damaged) + " damaged records skipped (first: " +
            s.first_damage + ")";
  }
  if (s.reordered > 0) line += "; " + std::to_string(s.reordered) + " out of order, sorted";
  if (s.duplicates > 0) line += "; " + std::to_string(s.duplicates) + " duplicates dropped";
  return line;
}

}  // namespace haptos::viz
