// CSV export: headers carry the wire's field names with their units, one column per array
// element, every row as wide as its header, event text quoted and units named.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>

#include "haptos/telemetry/csv_export.hpp"
#include "haptos/telemetry/recording.hpp"

namespace haptos::telemetry {
namespace {

std::size_t columns(const std::string& line) {
  // Quoted text holds no commas in these tests, so counting commas counts columns.
  return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

TEST(CsvExport, TelemetryHeaderNamesUnits) {
  const std::string header = csv_header(wire::FrameKind::kTelemetry);
  EXPECT_EQ(header.rfind("t_rx_ns,seq,t_ns,cycle,fault_latched,compute_ns,", 0), 0U) << header;
  for (const char* column : {"q_urad[0]", "qd_urad_per_s[7]", "tau_cmd_uNm[5]",
                             "force_sensor_mN[2]", "torque_sensor_uNm[0]", "tool_state[23]"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  // 3 leading columns + 9 scalars + 3 × 8 joint arrays + 2 × 3 axes + 24 tool words.
  EXPECT_EQ(columns(header), 3U + 9U + 24U + 6U + 24U);
}

TEST(CsvExport, RowsMatchTheirHeader) {
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / "csv.htrec";
  {
    RecordingWriter writer(path);
    wire::TelemetryFrame t{};
    t.seq = 3;
    t.t_ns = 3'000'000;
    t.cycle = 30;
    t.n_joints = 6;
    t.q_urad[0] = -1'000'000;
    ASSERT_TRUE(writer.append_frame(42, t));
    wire::EventFrame e{};
    e.seq = 1;
    e.code = 104;
    e.severity = wire::Severity::kInfo;
    e.n_values = 1;
    e.values[0] = 7;
    e.units[0] = wire::WireUnit::uNm;
    wire::set_event_text(e, "say \"hi\"");
    ASSERT_TRUE(writer.append_frame(43, e));
    writer.commit();
  }
  {
    RecordingReader reader(path);
    std::ostringstream out;
    EXPECT_EQ(export_csv(reader, wire::FrameKind::kTelemetry, out), 1U);
    std::istringstream lines(out.str());
    std::string header;
    std::string row;
    std::getline(lines, header);
    std::getline(lines, row);
    EXPECT_EQ(columns(row), columns(header));
    EXPECT_EQ(row.rfind("42,3,3000000,30,", 0), 0U) << row;
    EXPECT_NE(row.find(",-1000000,"), std::string::npos) << "signed values stay signed";
  }
  {
    RecordingReader reader(path);
    std::ostringstream out;
    EXPECT_EQ(export_csv(reader, wire::FrameKind::kEvent, out), 1U);
    const std::string text = out.str();
    EXPECT_NE(text.find("units[0],units[1],units[2],units[3],text\n"), std::string::npos) << text;
    EXPECT_NE(text.find(",uN.m,,,,\"say \"\"hi\"\"\"\n"), std::string::npos) << text;
  }
}

TEST(CsvExport, KindNames) {
  EXPECT_EQ(kind_from_name("telemetry"), wire::FrameKind::kTelemetry);
  EXPECT_EQ(kind_from_name("port_write"), wire::FrameKind::kPortWrite);
  EXPECT_FALSE(kind_from_name("Telemetry"));
  EXPECT_STREQ(kind_name(wire::FrameKind::kEvent), "event");
  EXPECT_EQ(kind_names().rfind("telemetry, event, sensor", 0), 0U);
}

}  // namespace
}  // namespace haptos::telemetry
