// Recording → CSV (haptos-export): one table per frame kind, one row per frame, one column per
// wire field in the field order of the wire codec, named as the wire names it (the name carries
// the unit: `q_urad[2]`, `compute_ns`, `force_sensor_mN[0]`; see
// shared/include/haptos/wire/README.md). The first three columns of every table are `t_rx_ns`
// (receive time from the recording), `seq` and `t_ns` (the frame header).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "haptos/telemetry/recording.hpp"
#include "haptos/wire/protocol.hpp"

namespace haptos::telemetry {

// CLI name of a kind ("telemetry", "event", "sensor", "command", "control", "port_snapshot",
// "port_write").
[[nodiscard]] const char* kind_name(wire::FrameKind kind) noexcept;
// The kind of a CLI name, or nullopt.
[[nodiscard]] std::optional<wire::FrameKind> kind_from_name(std::string_view name) noexcept;
// All CLI names, comma separated (for messages).
[[nodiscard]] std::string kind_names();

// The header line (without newline) of a kind's table.
[[nodiscard]] std::string csv_header(wire::FrameKind kind);
// The row (without newline) of one recorded frame, in the table of its own kind.
[[nodiscard]] std::string csv_row(const RecordedFrame& frame);

// Writes the header and one row per frame of `kind`; returns the number of rows.
std::size_t export_csv(RecordingReader& reader, wire::FrameKind kind, std::ostream& out);

}  // namespace haptos::telemetry
