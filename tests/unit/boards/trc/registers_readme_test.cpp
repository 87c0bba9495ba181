// boards/trc/README.md tables the register map, the STATUS/DISCRETE bits and the conversion
// constants; this test reads the tables and holds the code to them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "haptos/boards/trc/puma_tables.hpp"
#include "haptos/boards/trc/registers.hpp"

namespace haptos::boards::trc {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" `");
  const auto last = s.find_last_not_of(" `");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

std::vector<std::vector<std::string>> table_rows() {
  std::ifstream in(HAPTOS_TRC_README);
  EXPECT_TRUE(in) << "cannot open " << HAPTOS_TRC_README;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '|') {
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) {
      cells.push_back(trim(cell));
    }
    rows.push_back(cells);
  }
  return rows;
}

// name -> first cell, for rows whose second cell is a code name.
std::map<std::string, std::string> named_values() {
  std::map<std::string, std::string> out;
  for (const auto& r : table_rows()) {
    if (r.size() >= 2 && r[1].size() > 1 && r[1][0] == 'k') {
      out[r[1]] = r[0];
    }
  }
  return out;
}

unsigned long hex(const std::string& s) {
  return std::stoul(s, nullptr, 16);
}

// The README writes minus as U+2212; numbers are parsed up to the first space.
std::string ascii_number(const std::string& cell) {
  std::string s = cell.substr(0, cell.find(' '));
  const std::string minus = "\u2212";
  if (s.rfind(minus, 0) == 0) {
    s = "-" + s.substr(minus.size());
  }
  return s;
}

TEST(TrcRegistersReadme, RegisterMapMatches) {
  const auto v = named_values();
  const std::map<std::string, unsigned> code = {{"kEncIndexBase", kEncIndexBase},
                                                {"kStatusReg", kStatusReg},
                                                {"kEncCountBase", kEncCountBase},
                                                {"kAdcValue", kAdcValue},
                                                {"kAdcStart", kAdcStart},
                                                {"kEncLoadBase", kEncLoadBase},
                                                {"kAdcMuxSelect", kAdcMuxSelect},
                                                {"kDiscreteReg", kDiscreteReg},
                                                {"kDacBase", kDacBase},
                                                {"kStatusCalib", kStatusCalib},
                                                {"kStatusAdcBusy", kStatusAdcBusy},
                                                {"kStatusPowerOn", kStatusPowerOn},
                                                {"kDiscretePower", kDiscretePower},
                                                {"kDiscreteHandOpen", kDiscreteHandOpen},
                                                {"kDiscreteHandClosed", kDiscreteHandClosed},
                                                {"kDiscreteCalib", kDiscreteCalib},
                                                {"kDiscreteJt6Overflow", kDiscreteJt6Overflow},
                                                {"kDiscreteAdcMask", kDiscreteAdcMask}};
  for (const auto& [name, value] : code) {
    ASSERT_TRUE(v.count(name)) << name << " missing from README.md";
    EXPECT_EQ(hex(v.at(name)), value) << name;
  }
  // Per-joint bit banks: "0x0100 << j".
  EXPECT_EQ(v.at("kStatusIndexFlagShift"), "0x0100 << j");
  EXPECT_EQ(1U << kStatusIndexFlagShift, 0x0100U);
  EXPECT_EQ(v.at("kDiscreteIndexEnableShift"), "0x0100 << j");
  EXPECT_EQ(1U << kDiscreteIndexEnableShift, 0x0100U);
}

TEST(TrcRegistersReadme, EncoderAndDacTablesMatch) {
  int joints_seen = 0;
  for (const auto& r : table_rows()) {
    // | joint | scale | Q16 | offset | cpr |   and   | joint | motorScale | saturation |
    if (r.size() < 3 || r[0].size() != 1 || r[0][0] < '1' || r[0][0] > '6') {
      continue;
    }
    const std::size_t j = static_cast<std::size_t>(r[0][0] - '1');
    if (r.size() == 5) {
      EXPECT_EQ(std::stol(ascii_number(r[2])), kEncScaleRevE_Q16_urad_per_count[j])
          << "Q16 scale J" << j + 1;
      EXPECT_EQ(std::stol(r[3]), kEncOffset_counts[j]) << "offset J" << j + 1;
      EXPECT_EQ(std::stol(ascii_number(r[4])), kCountsPerMotorRev[j]) << "cpr J" << j + 1;
      ++joints_seen;
    } else if (r.size() == 3) {
      const std::string scale = ascii_number(r[1]);
      EXPECT_EQ(static_cast<long>(std::lround(std::stod(scale) * kMotorScaleDen)),
                kMotorScale_ccounts_per_Nm[j])
          << "motorScale J" << j + 1;
      ++joints_seen;
    }
  }
  EXPECT_EQ(joints_seen, 12) << "six encoder rows and six DAC rows";
}

}  // namespace
}  // namespace haptos::boards::trc
