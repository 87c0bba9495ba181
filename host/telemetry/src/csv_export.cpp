// CSV tables of recorded frames (csv_export.hpp), built from the wire codec's own field lists so a
// new field or kind needs no change here beyond the kind's name.
#include "haptos/telemetry/csv_export.hpp"

#include <array>
#include <type_traits>

#include "haptos/wire/byte_io.hpp"
#include "haptos/wire/event_frame.hpp"

namespace haptos::telemetry {
namespace {

struct KindName {
  wire::FrameKind kind;
  const char* name;
};

constexpr std::array<KindName, 7> kKindNames = {{
    {wire::FrameKind::kTelemetry, "telemetry"},
    {wire::FrameKind::kEvent, "event"},
    {wire::FrameKind::kSensor, "sensor"},
    {wire::FrameKind::kCommand, "command"},
    {wire::FrameKind::kControl, "control"},
    {wire::FrameKind::kPortSnapshot, "port_snapshot"},
    {wire::FrameKind::kPortWrite, "port_write"},
}};

template <class T>
inline constexpr bool kIsCharArray = false;
template <std::size_t N>
inline constexpr bool kIsCharArray<std::array<char, N>> = true;

template <class T>
inline constexpr bool kIsUnitArray = false;
template <std::size_t N>
inline constexpr bool kIsUnitArray<std::array<wire::WireUnit, N>> = true;

// Appends one column name per scalar (arrays: name[i]; text: one column).
struct HeaderWriter {
  std::string line;

  template <class T>
  void operator()(const char* name, const T& field) {
    using F = std::remove_const_t<T>;
    if constexpr (wire::WireScalar<F> || kIsCharArray<F>) {
      line += ',';
      line += name;
    } else {
      for (std::size_t i = 0; i < field.size(); ++i) {
        line += ',';
        line += name;
        line += '[' + std::to_string(i) + ']';
      }
    }
  }
};

template <class S>
std::string scalar_text(S value) {
  if constexpr (std::is_enum_v<S>) {
    return std::to_string(static_cast<long long>(value));
  } else if constexpr (std::is_signed_v<S>) {
    return std::to_string(static_cast<long long>(value));
  } else {
    return std::to_string(static_cast<unsigned long long>(value));
  }
}

// RFC 4180 quoting: the text in double quotes, inner quotes doubled.
template <std::size_t N>
std::string quoted(const std::array<char, N>& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '\0') {
      break;
    }
    if (c == '"') {
      out += '"';
    }
    out += c;
  }
  return out + '"';
}

struct RowWriter {
  std::string line;

  template <class T>
  void operator()(const char* /*name*/, const T& field) {
    using F = std::remove_const_t<T>;
    if constexpr (wire::WireScalar<F>) {
      line += ',' + scalar_text(field);
    } else if constexpr (kIsCharArray<F>) {
      line += ',' + quoted(field);
    } else if constexpr (kIsUnitArray<F>) {
      for (const wire::WireUnit unit : field) {
        line += ',';
        line += wire::unit_name(unit);
      }
    } else {
      for (const auto& element : field) {
        line += ',' + scalar_text(element);
      }
    }
  }
};

// Calls fn with the active member of a.
template <class Fn>
void visit(const wire::AnyFrame& a, Fn&& fn) {
  switch (a.kind) {
    case wire::FrameKind::kSensor:
      return fn(a.sensor);
    case wire::FrameKind::kCommand:
      return fn(a.command);
    case wire::FrameKind::kTelemetry:
      return fn(a.telemetry);
    case wire::FrameKind::kEvent:
      return fn(a.event);
    case wire::FrameKind::kControl:
      return fn(a.control);
    case wire::FrameKind::kPortSnapshot:
      return fn(a.port_snapshot);
    case wire::FrameKind::kPortWrite:
      return fn(a.port_write);
  }
}

// A zero frame of `kind`, for its column names.
wire::AnyFrame blank(wire::FrameKind kind) {
  wire::AnyFrame a{};
  switch (kind) {
    case wire::FrameKind::kSensor:
      wire::store(a, wire::SensorFrame{});
      break;
    case wire::FrameKind::kCommand:
      wire::store(a, wire::CommandFrame{});
      break;
    case wire::FrameKind::kTelemetry:
      wire::store(a, wire::TelemetryFrame{});
      break;
    case wire::FrameKind::kEvent:
      wire::store(a, wire::EventFrame{});
      break;
    case wire::FrameKind::kControl:
      wire::store(a, wire::ControlFrame{});
      break;
    case wire::FrameKind::kPortSnapshot:
      wire::store(a, wire::PortSnapshotFrame{});
      break;
    case wire::FrameKind::kPortWrite:
      wire::store(a, wire::PortWriteFrame{});
      break;
  }
  return a;
}

}  // namespace

const char* kind_name(wire::FrameKind kind) noexcept {
  for (const KindName& k : kKindNames) {
    if (k.kind == kind) {
      return k.name;
    }
  }
  return "unknown";
}

std::optional<wire::FrameKind> kind_from_name(std::string_view name) noexcept {
  for (const KindName& k : kKindNames) {
    if (name == k.name) {
      return k.kind;
    }
  }
  return std::nullopt;
}

std::string kind_names() {
  std::string names;
  for (const KindName& k : kKindNames) {
    names += names.empty() ? "" : ", ";
    names += k.name;
  }
  return names;
}

std::string csv_header(wire::FrameKind kind) {
  HeaderWriter header{"t_rx_ns,seq,t_ns"};
  visit(blank(kind), [&](const auto& f) { fields(header, f); });
  return header.line;
}

std::string csv_row(const RecordedFrame& frame) {
  RowWriter row{std::to_string(frame.t_rx_ns)};
  visit(frame.frame, [&](const auto& f) {
    row.line += ',' + std::to_string(f.seq) + ',' + std::to_string(f.t_ns);
    fields(row, f);
  });
  return row.line;
}

std::size_t export_csv(RecordingReader& reader, wire::FrameKind kind, std::ostream& out) {
  out << csv_header(kind) << '\n';
  std::size_t rows = 0;
  RecordedFrame frame;
  while (reader.next(frame)) {
    if (frame.frame.kind == kind) {
      out << csv_row(frame) << '\n';
      ++rows;
    }
  }
  return rows;
}

}  // namespace haptos::telemetry
