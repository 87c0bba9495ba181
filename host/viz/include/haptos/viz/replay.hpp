// A recording (.htrec, host/telemetry) loaded for the viewer: its telemetry frames in time order
// and its events. Damage is counted, never fatal past the file's header: a record that does not
// decode (bad CRC, another wire version inside, an unknown kind) or a truncated tail is skipped and
// counted, frames that arrived out of order are sorted by the firmware's t_ns, and repeats of a
// frame (same seq and t_ns) are dropped.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "haptos/wire/event_frame.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::viz {

struct ReplayStats {
  std::uint64_t records = 0;     // records that decoded, of any kind
  std::uint64_t telemetry = 0;   // telemetry frames kept
  std::uint64_t events = 0;
  std::uint64_t other = 0;       // frames of other kinds (sensor, command, ...), ignored
  std::uint64_t damaged = 0;     // records skipped: did not decode, or truncated
  std::uint64_t reordered = 0;   // telemetry frames older than one before them in the file
  std::uint64_t duplicates = 0;  // telemetry frames seen twice
  std::string first_damage;      // the reader's message for the first damaged record
};

struct Replay {
  std::vector<wire::TelemetryFrame> telemetry;  // sorted by t_ns, unique
  std::vector<wire::EventFrame> events;         // sorted by t_ns
  ReplayStats stats;

  std::uint64_t t0_ns() const { return telemetry.empty() ? 0 : telemetry.front().t_ns; }
  std::uint64_t duration_ns() const {
    return telemetry.empty() ? 0 : telemetry.back().t_ns - telemetry.front().t_ns;
  }
};

// Reads the file. Throws telemetry::RecordingError when the file cannot be opened or its header
// is not a recording this build reads (magic, format or wire version): nothing in it is usable.
Replay load_replay(const std::filesystem::path& path);

// The last telemetry frame at or before t0 + t_since_start_ns (the first one for earlier times);
// nullptr for a recording without telemetry.
const wire::TelemetryFrame* telemetry_at(const Replay& replay, std::uint64_t t_since_start_ns);

// The text of the last fault event at or before t_ns ("" when there is none).
std::string last_fault_event(const Replay& replay, std::uint64_t t_ns);

// One line: "N telemetry frames over T s, E events; D damaged records skipped (first: ...), ...".
std::string replay_summary(const Replay& replay);

}  // namespace haptos::viz
