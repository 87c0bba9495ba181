// The UR5e scenario format (sim/devices/rtde ur_scenario.hpp, sim/scenarios/ur5e/README.md):
// every shipped scenario parses; a bad one is one line FILE:LINE:COL: key: reason.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "haptos/devices/rtde/ur_scenario.hpp"

namespace rt = haptos::sim::devices::rtde;

namespace {

const char* kGood = R"(
[scenario]
name = "t"
duration_s = 3.0
[robot]
q0_rad = [0.0, -1.9, 1.4, -1.07, -0.785, 0.0]
[firmware]
tool = "coupling"
[firmware.params]
wall_stiffness_N_per_m = 6000
[hand]
[[hand.path]]
t_s = 1.0
dp_m = [0.1, 0.0, 0.0]
[[hand.path]]
t_s = 2.0
dq_rad = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0]
[[fault]]
kind = "packet-loss"
t_s = 1.5
packets = 4
[expect]
fault = "sequence-gap"
[[expect.track]]
name = "w"
t0_s = 1.0
t1_s = 2.0
ep_rms_max_mm = 2.0
)";

std::string error_of(const std::string& text) {
  try {
    static_cast<void>(rt::parse_ur_scenario(text, "s.toml"));
  } catch (const rt::UrScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST(UrScenario, ReadsEverySection) {
  const rt::UrScenario s = rt::parse_ur_scenario(kGood, "s.toml");
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.duration_s, 3.0);
  EXPECT_DOUBLE_EQ(s.q0_rad[1], -1.9);
  EXPECT_EQ(s.rate_Hz, 500U);
  EXPECT_EQ(s.params.at("wall_stiffness_N_per_m"), 6000);
  ASSERT_EQ(s.path.size(), 2U);
  EXPECT_FALSE(s.path[0].joint);
  EXPECT_DOUBLE_EQ(s.path[0].dp_m.x(), 0.1);
  EXPECT_TRUE(s.path[1].joint);
  EXPECT_DOUBLE_EQ(s.path[1].dq_rad[4], 1.0);
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].kind, rt::UrFaultKind::kPacketLoss);
  EXPECT_EQ(s.faults[0].packets, 4U);
  EXPECT_EQ(s.expect.fault.value_or(""), "sequence-gap");
  const rt::UrScenario late =
      rt::parse_ur_scenario(replace(kGood, "kind = \"packet-loss\"", "kind = \"late-packets\""), "s.toml");
  ASSERT_EQ(late.faults.size(), 1U);
  EXPECT_EQ(late.faults[0].kind, rt::UrFaultKind::kLatePackets);
  EXPECT_EQ(late.faults[0].packets, 4U);
  ASSERT_EQ(s.expect.track.size(), 1U);
  EXPECT_DOUBLE_EQ(s.expect.track[0].ep_rms_max_mm.value_or(0.0), 2.0);
}

TEST(UrScenario, EachBadInputNamesItsPlace) {
  EXPECT_EQ(error_of(replace(kGood, "duration_s = 3.0", "duration_s = 3.0\nseeed = 3")),
            "s.toml:5:9: scenario.seeed: unknown key");
  EXPECT_EQ(error_of(replace(kGood, "duration_s = 3.0", "duration_ms = 3.0")),
            "s.toml:2:1: scenario.duration_s: missing");
  EXPECT_EQ(error_of(replace(kGood, "packets = 4", "packets = 0")),
            "s.toml:21:11: fault[0].packets: 0 is outside [1, 1000]");
  EXPECT_EQ(error_of(replace(kGood, "kind = \"packet-loss\"", "kind = \"meteor\"")),
            "s.toml:19:8: fault[0].kind: unknown fault 'meteor' (known: packet-loss, "
            "late-packets, protective-stop, deadman-release)");
  EXPECT_EQ(error_of(replace(replace(kGood, "kind = \"packet-loss\"", "kind = \"late-packets\""),
                             "packets = 4", "packets = 51")),
            "s.toml:21:11: fault[0].packets: 51 is outside [1, 50]");
  EXPECT_EQ(error_of(replace(kGood, "t_s = 2.0", "t_s = 0.5")),
            "s.toml:16:7: hand.path[1].t_s: waypoint times must increase");
  EXPECT_EQ(error_of(replace(kGood, "q0_rad = [0.0, -1.9, 1.4, -1.07, -0.785, 0.0]",
                             "q0_rad = [0.0, -1.9]")),
            "s.toml:6:10: robot.q0_rad: expected an array of 6 numbers");
  EXPECT_EQ(error_of(replace(kGood, "tool = \"coupling\"", "rate_Hz = 750")),
            "s.toml:8:11: firmware.rate_Hz: must be a multiple of the robot's 500 Hz");
  EXPECT_NE(error_of(replace(kGood, "[robot]", "[robot")).find("s.toml:5:"), std::string::npos);
  EXPECT_EQ(error_of(replace(kGood, "fault = \"sequence-gap\"", "fault = \"sequence_gap\"")),
            "s.toml:23:9: expect.fault: unknown fault 'sequence_gap' (fault_codes.hpp names in "
            "kebab-case, or none)");
}

// The names are the supervisor's own (fault_codes.hpp via sim/scenario), in kebab-case, both ways,
// for every code, the PHANToM's device-overload included.
TEST(UrScenario, FaultNamesAreTheSupervisorsInKebabCase) {
  EXPECT_EQ(rt::ur_fault_code("sequence-gap"), std::optional<std::uint16_t>(5));
  EXPECT_EQ(rt::ur_fault_code("ft-overload-force"), std::optional<std::uint16_t>(6));
  EXPECT_EQ(rt::ur_fault_code("device-overload"), std::optional<std::uint16_t>(18));
  EXPECT_FALSE(rt::ur_fault_code("sequence_gap"));
  EXPECT_FALSE(rt::ur_fault_code("meteor"));
  for (std::uint16_t code = 1; code <= 18; ++code) {
    EXPECT_EQ(rt::ur_fault_code(rt::ur_fault_name(code)), std::optional<std::uint16_t>(code))
        << rt::ur_fault_name(code);
  }
}

TEST(UrScenario, EveryShippedScenarioParses) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(HAPTOS_UR_SCENARIOS_DIR)) {
    if (e.path().extension() != ".toml") {
      continue;
    }
    EXPECT_NO_THROW(static_cast<void>(rt::load_ur_scenario(e.path().string()))) << e.path();
    ++n;
  }
  EXPECT_GE(n, 8);
}
