// README.md tables the byte layout of every frame; this test reads those tables and holds the code
// to them: field order, names, offsets, sizes and types, then the bytes the encoder writes there.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "haptos/wire/wire.hpp"

namespace haptos::wire {
namespace {

struct Row {
  std::size_t offset_B = 0;
  std::size_t size_B = 0;
  std::string type;
  std::string name;
  bool operator==(const Row&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Row& r) {
  return os << "{" << r.offset_B << ", " << r.size_B << ", " << r.type << ", " << r.name << "}";
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" `");
  const auto last = s.find_last_not_of(" `");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line.substr(1));
  std::string cell;
  while (std::getline(ss, cell, '|')) {
    out.push_back(trim(cell));
  }
  return out;
}

struct Section {
  std::string title;  // the heading after "## "
  std::vector<Row> rows;
};

// Layout tables by the first word of their section heading ("Header", "SensorFrame", ...).
std::map<std::string, Section> read_layout_tables() {
  std::ifstream in(HAPTOS_WIRE_README);
  EXPECT_TRUE(in) << "cannot open " << HAPTOS_WIRE_README;
  std::map<std::string, Section> tables;
  std::string line;
  std::string heading;
  std::string title;
  bool in_layout = false;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      title = line.substr(3);
      heading = title.substr(0, title.find(' '));
      in_layout = false;
      continue;
    }
    if (line.empty() || line[0] != '|') {
      in_layout = false;
      continue;
    }
    const std::vector<std::string> c = cells(line);
    if (c.size() >= 4 && c[0] == "offset" && c[1] == "size" && c[2] == "type" && c[3] == "field") {
      in_layout = true;
      tables[heading].title = title;
      continue;
    }
    if (in_layout && !c.empty() && !c[0].empty() &&
        std::isdigit(static_cast<unsigned char>(c[0][0])) != 0) {
      tables[heading].rows.push_back({std::stoul(c[0]), std::stoul(c[1]), c[2], c[3]});
    }
  }
  return tables;
}

template <class T>
std::string scalar_type() {
  if constexpr (std::is_same_v<T, char>) {
    return "char";
  } else if constexpr (std::is_enum_v<T>) {
    return scalar_type<std::underlying_type_t<T>>();
  } else {
    return std::string(std::is_signed_v<T> ? "i" : "u") + std::to_string(8 * sizeof(T));
  }
}

// Records what the code puts where: runs the same field list as the codecs.
struct LayoutProbe {
  std::size_t offset_B;
  std::vector<Row> rows;

  template <class T>
  void operator()(const char* name, const T& /*field*/) {
    using V = std::remove_const_t<T>;
    std::string type;
    if constexpr (WireScalar<V>) {
      type = scalar_type<V>();
    } else {
      type =
          scalar_type<typename V::value_type>() + "[" + std::to_string(std::tuple_size_v<V>) + "]";
    }
    rows.push_back({offset_B, wire_size_B<V>(), type, name});
    offset_B += wire_size_B<V>();
  }
};

template <class F>
std::vector<Row> code_rows(std::size_t first_offset_B, bool with_crc) {
  LayoutProbe probe{first_offset_B, {}};
  const F f{};
  fields(probe, f);
  if (with_crc) {
    probe.rows.push_back({probe.offset_B, kCrc_B, "u32", "crc32c"});
  }
  return probe.rows;
}

std::size_t readme_offset(const std::map<std::string, Section>& tables, const std::string& section,
                          const std::string& field) {
  for (const Row& r : tables.at(section).rows) {
    if (r.name == field) {
      return r.offset_B;
    }
  }
  ADD_FAILURE() << section << "." << field << " is not in README.md";
  return 0;
}

TEST(WireLayout, HeaderTableMatchesCode) {
  const auto tables = read_layout_tables();
  ASSERT_TRUE(tables.count("Header"));
  EXPECT_EQ(tables.at("Header").rows, code_rows<FrameHeader>(0, false));
}

template <class F>
void expect_kind_table(const std::map<std::string, Section>& tables, const std::string& name) {
  ASSERT_TRUE(tables.count(name)) << name << " has no layout table in README.md";
  const Section& s = tables.at(name);
  EXPECT_EQ(s.rows, code_rows<F>(kHeader_B, true)) << name;
  // The heading states kind value and total size: "SensorFrame (kind 1, 166 B)".
  const std::string stated = "(kind " + std::to_string(static_cast<int>(F::kKind)) + ", " +
                             std::to_string(kFrameSize_B<F>) + " B)";
  EXPECT_NE(s.title.find(stated), std::string::npos)
      << "heading '" << s.title << "' should say " << stated;
}

TEST(WireLayout, KindTablesMatchCode) {
  const auto tables = read_layout_tables();
  expect_kind_table<SensorFrame>(tables, "SensorFrame");
  expect_kind_table<CommandFrame>(tables, "CommandFrame");
  expect_kind_table<TelemetryFrame>(tables, "TelemetryFrame");
  expect_kind_table<EventFrame>(tables, "EventFrame");
  expect_kind_table<ControlFrame>(tables, "ControlFrame");
  expect_kind_table<PortSnapshotFrame>(tables, "PortSnapshotFrame");
  expect_kind_table<PortWriteFrame>(tables, "PortWriteFrame");
}

// Sets field number `target` of the list to bytes 1, 2, 3, ... in wire order and leaves the rest
// zero.
struct MarkField {
  std::size_t target;
  std::size_t index = 0;

  template <WireScalar T>
  static T marker(std::size_t first_byte) {
    using U = typename detail::UnsignedOf<T>::type;
    U bits = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      bits = static_cast<U>(bits | static_cast<U>(static_cast<U>(first_byte + i + 1) << (8 * i)));
    }
    return static_cast<T>(bits);
  }

  template <class T>
  void operator()(const char* /*name*/, T& field) {
    if (index++ != target) {
      return;
    }
    if constexpr (WireScalar<T>) {
      field = marker<T>(0);
    } else {
      using E = typename T::value_type;
      for (std::size_t e = 0; e < field.size(); ++e) {
        field[e] = marker<E>(e * sizeof(E));
      }
    }
  }
};

// Every payload field lands at its README offset, little-endian, and touches no other byte.
template <class F>
void expect_marked_bytes(const std::map<std::string, Section>& tables, const std::string& name) {
  const std::vector<Row>& rows = tables.at(name).rows;
  ASSERT_GE(rows.size(), 1U);
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {  // the last row is the CRC
    F f{};
    MarkField mark{k};
    fields(mark, f);
    std::vector<std::uint8_t> payload(F::kPayload_B, 0);
    ByteWriter w{payload.data()};
    fields(w, f);
    for (std::size_t i = 0; i < payload.size(); ++i) {
      const std::size_t at = kHeader_B + i;
      const bool inside = at >= rows[k].offset_B && at < rows[k].offset_B + rows[k].size_B;
      const std::uint8_t expected =
          inside ? static_cast<std::uint8_t>(at - rows[k].offset_B + 1) : 0;
      ASSERT_EQ(payload[i], expected) << name << "." << rows[k].name << " byte " << at;
    }
  }
}

TEST(WireLayout, EachFieldIsWrittenAtItsTabledOffset) {
  const auto tables = read_layout_tables();
  expect_marked_bytes<SensorFrame>(tables, "SensorFrame");
  expect_marked_bytes<CommandFrame>(tables, "CommandFrame");
  expect_marked_bytes<TelemetryFrame>(tables, "TelemetryFrame");
  expect_marked_bytes<EventFrame>(tables, "EventFrame");
  expect_marked_bytes<ControlFrame>(tables, "ControlFrame");
  expect_marked_bytes<PortSnapshotFrame>(tables, "PortSnapshotFrame");
  expect_marked_bytes<PortWriteFrame>(tables, "PortWriteFrame");
}

std::uint64_t le_at(const std::vector<std::uint8_t>& b, std::size_t at, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v |= static_cast<std::uint64_t>(b[at + i]) << (8 * i);
  }
  return v;
}

// Known values through the full encoder, read back at the offsets README.md states.
TEST(WireLayout, EncodedKnownValuesSitAtTabledOffsets) {
  constexpr std::size_t kI32_B = 4;  // stride of the i32 arrays
  const auto tables = read_layout_tables();
  std::vector<std::uint8_t> b(kWireMaxFrame_B);

  SensorFrame s{};
  s.seq = 0x01020304U;
  s.t_ns = 0x1122334455667788ULL;
  s.n_joints = 6;
  s.valid = kSensorValidPosition;
  s.q_urad[5] = -2;
  s.torque_sensor_uNm[2] = 123456;
  b.resize(kWireMaxFrame_B);
  b.resize(encode(s, b.data(), b.size()));
  ASSERT_EQ(b.size(), kFrameSize_B<SensorFrame>);
  EXPECT_EQ(le_at(b, readme_offset(tables, "Header", "magic"), 2), kWireMagic);
  EXPECT_EQ(b[0], 'H');
  EXPECT_EQ(b[1], 'T');
  EXPECT_EQ(le_at(b, readme_offset(tables, "Header", "version"), 1), kWireVersion);
  EXPECT_EQ(le_at(b, readme_offset(tables, "Header", "kind"), 1), 1U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "Header", "payload_len_B"), 2), 144U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "Header", "seq"), 4), 0x01020304U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "Header", "t_ns"), 8), 0x1122334455667788ULL);
  EXPECT_EQ(le_at(b, readme_offset(tables, "SensorFrame", "n_joints"), 1), 6U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "SensorFrame", "valid"), 1), 2U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "SensorFrame", "q_urad") + 5 * kI32_B, 4), 0xFFFFFFFEU);
  EXPECT_EQ(le_at(b, readme_offset(tables, "SensorFrame", "torque_sensor_uNm") + 2 * kI32_B, 4),
            123456U);
  const std::size_t crc_at = readme_offset(tables, "SensorFrame", "crc32c");
  EXPECT_EQ(le_at(b, crc_at, 4), crc32c(b.data(), crc_at));

  CommandFrame c{};
  c.sensor_seq = 77;
  c.mode = CommandMode::kTorque;
  c.n_joints = 3;
  c.amp_enable_mask = 0x05;
  c.tau_uNm[2] = -1500000;
  b.resize(kWireMaxFrame_B);
  b.resize(encode(c, b.data(), b.size()));
  EXPECT_EQ(le_at(b, readme_offset(tables, "CommandFrame", "sensor_seq"), 4), 77U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "CommandFrame", "mode"), 1), 1U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "CommandFrame", "amp_enable_mask"), 1), 5U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "CommandFrame", "tau_uNm") + 2 * kI32_B, 4),
            static_cast<std::uint32_t>(-1500000));

  TelemetryFrame t{};
  t.cycle = 1ULL << 40U;
  t.compute_ns = 250000;
  t.tool_state[23] = 42;
  b.resize(kWireMaxFrame_B);
  b.resize(encode(t, b.data(), b.size()));
  EXPECT_EQ(le_at(b, readme_offset(tables, "TelemetryFrame", "cycle"), 8), 1ULL << 40U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "TelemetryFrame", "compute_ns"), 4), 250000U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "TelemetryFrame", "tool_state") + 23 * kI32_B, 4), 42U);

  EventFrame e{};
  e.severity = Severity::kFault;
  e.n_values = 2;
  e.units = {WireUnit::urad_per_s, WireUnit::uNm, WireUnit::none, WireUnit::none};
  set_event_text(e, "over speed");
  b.resize(kWireMaxFrame_B);
  b.resize(encode(e, b.data(), b.size()));
  EXPECT_EQ(le_at(b, readme_offset(tables, "EventFrame", "severity"), 1), 3U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "EventFrame", "units") + 1, 1), 4U);
  EXPECT_EQ(b[readme_offset(tables, "EventFrame", "text")], 'o');

  ControlFrame k{};
  k.command = ControlCommand::kSetParam;
  k.param_id = 0x0102;
  k.param_value = -7;
  b.resize(kWireMaxFrame_B);
  b.resize(encode(k, b.data(), b.size()));
  EXPECT_EQ(le_at(b, readme_offset(tables, "ControlFrame", "command"), 1), 3U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "ControlFrame", "param_id"), 2), 0x0102U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "ControlFrame", "param_value"), 4), 0xFFFFFFF9U);

  constexpr std::size_t kU16_B = 2;  // stride of the u16 arrays
  PortSnapshotFrame p{};
  p.t_sim_ns = 5000000;
  p.trc_regs[6] = 0x8040;  // STATUS (offset 0x0C): power on, calibrated
  p.ft_valid = 1;
  p.ft_rdt[35] = 0x7F;
  p.inject = kInjectDropped;
  b.resize(kWireMaxFrame_B);
  b.resize(encode(p, b.data(), b.size()));
  EXPECT_EQ(le_at(b, readme_offset(tables, "Header", "kind"), 1), 6U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "PortSnapshotFrame", "t_sim_ns"), 8), 5000000U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "PortSnapshotFrame", "trc_regs") + 6 * kU16_B, 2),
            0x8040U);
  EXPECT_EQ(b[readme_offset(tables, "PortSnapshotFrame", "ft_rdt") + 35], 0x7F);
  EXPECT_EQ(le_at(b, readme_offset(tables, "PortSnapshotFrame", "inject"), 4), 1U);

  PortWriteFrame w{};
  w.cycle = 12;
  w.flags = kPortWriteEndOfCycle;
  ASSERT_TRUE(port_write_push(w, 0x30, 0x0800));
  ASSERT_TRUE(port_write_push(w, 0x2E, 0x0001));
  b.resize(kWireMaxFrame_B);
  b.resize(encode(w, b.data(), b.size()));
  EXPECT_EQ(le_at(b, readme_offset(tables, "PortWriteFrame", "n_writes"), 1), 2U);
  EXPECT_EQ(b[readme_offset(tables, "PortWriteFrame", "write_offset") + 1], 0x2E);
  EXPECT_EQ(le_at(b, readme_offset(tables, "PortWriteFrame", "write_value"), 2), 0x0800U);
  EXPECT_EQ(le_at(b, readme_offset(tables, "PortWriteFrame", "write_value") + kU16_B, 2), 1U);
}

}  // namespace
}  // namespace haptos::wire
