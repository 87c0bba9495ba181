// haptos-fw --config: the accepted TOML, and FILE:LINE errors for each kind of bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "haptos/app/servo_config.hpp"
#include "haptos/boards/linux/fw_config.hpp"
#include "haptos/boards/linux/fw_options.hpp"

namespace haptos::boards::linux_platform {
namespace {

std::string write_config(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The one-line message load/apply throws for `text`, or "" if none.
std::string error_of(const std::string& text) {
  const std::string path = write_config("bad.toml", text);
  try {
    const FwConfig config = load_fw_config(path);
    runtime::ServoModel model{};
    app::AppOptions options{};
    EXPECT_TRUE(app::build_servo_model(options, model));
    apply_config_limits(config, model.limits);
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":", 0), 0U) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what.substr(path.size());
  }
  return "";
}

TEST(FwConfig, ToolAndLimitsAreRead) {
  const std::string path = write_config("good.toml",
                                        "[tool]\nname = \"gravity\"\n"
                                        "[limits]\ncompute_max_ns = 300000\n"
                                        "stale_cycles_max = 4\nft_checked = false\n");
  const FwConfig config = load_fw_config(path);
  ASSERT_TRUE(config.tool_name);
  EXPECT_EQ(*config.tool_name, "gravity");
  runtime::ServoModel model{};
  ASSERT_TRUE(app::build_servo_model(app::AppOptions{}, model));
  apply_config_limits(config, model.limits);
  EXPECT_EQ(model.limits.compute_max_ns, 300000U);
  EXPECT_EQ(model.limits.stale_cycles_max, 4U);
  EXPECT_FALSE(model.limits.ft_checked);
}

TEST(FwConfig, TorqueLimitsMayOnlyBeLowered) {
  runtime::ServoModel model{};
  ASSERT_TRUE(app::build_servo_model(app::AppOptions{}, model));
  ASSERT_EQ(model.limits.n_joints, 6U);
  const double own_Nm = model.limits.joints[0].tau_max_Nm.to_double();
  const std::string lower = std::to_string(own_Nm / 2);
  const std::string path =
      write_config("tau.toml", "[limits]\ntau_max_Nm = [" + lower + ", 1, 1, 1, 1, 1]\n");
  apply_config_limits(load_fw_config(path), model.limits);
  // Tolerance: one LSB of the torque format (Q19: 2^-19 N·m, safety/formats.hpp).
  EXPECT_NEAR(model.limits.joints[0].tau_max_Nm.to_double(), own_Nm / 2, 1.0 / (1 << 19));

  EXPECT_NE(error_of("[limits]\ntau_max_Nm = [" + std::to_string(own_Nm * 2) + ", 1, 1, 1, 1, 1]\n")
                .find(":2: [limits] tau_max_Nm[0]"),
            std::string::npos);
  EXPECT_NE(
      error_of("[limits]\ntau_max_Nm = [1, 1]\n").find("has 2 values; the robot has 6 joints"),
      std::string::npos);
}

TEST(FwConfig, EachBadInputNamesItsLine) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"[tool]\nname = \"torus9\"\n",
       ":2: [tool] unknown tool 'torus9' (known: idle, gravity, wall"},
      {"[tool]\nname = 3\n", ":2: [tool] name must be a string"},
      {"[tool]\ncolour = 1\n", ":2: [tool] unknown key 'colour'"},
      {"\n[limits]\nspeed = 1\n", ":3: [limits] unknown key 'speed'"},
      {"[limits]\ncompute_max_ns = -5\n", ":2: [limits] compute_max_ns must be an integer"},
      {"[limits]\ncompute_max_ns = 1.5\n", ":2: [limits] compute_max_ns must be an integer"},
      {"[limits]\nft_checked = 1\n", ":2: [limits] ft_checked must be true or false"},
      {"[plant]\nx = 1\n", ":1: unknown table or key 'plant'"},
      {"[tool.params]\nk = 1.5\n", ":2: [tool.params] k must be an integer"},
      {"[tool\n", ":1: "},
  };
  for (const Case& c : cases) {
    const std::string error = error_of(c.text);
    EXPECT_NE(error.find(c.message), std::string::npos) << c.text << " -> " << error;
  }
}

TEST(FwConfig, UnknownToolParameterIsRejected) {
  const std::string path = write_config("param.toml", "[tool.params]\nno_such_param = 1\n");
  const FwConfig config = load_fw_config(path);
  const runtime::ToolTable& tools = app::tool_table();
  ASSERT_GT(tools.count, 0U);
  try {
    static_cast<void>(config_param_controls(config, tools.entries[0]));
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: [tool.params] tool '"), std::string::npos)
        << e.what();
  }
}

TEST(FwConfig, ToolParametersBecomeSetParamControls) {
  const runtime::ToolTable& tools = app::tool_table();
  const runtime::ToolEntry* with_params = nullptr;
  for (std::size_t i = 0; i < tools.count; ++i) {
    with_params =
        tools.entries[i].n_params > 0 && with_params == nullptr ? &tools.entries[i] : with_params;
  }
  ASSERT_NE(with_params, nullptr) << "some tool has parameters";
  const runtime::ToolParam& p = with_params->params[0];
  const std::string path =
      write_config("param_ok.toml", std::string("[tool.params]\n") + p.name + " = " +
                                        std::to_string(p.max_value) + "\n");
  const std::vector<wire::ControlFrame> controls =
      config_param_controls(load_fw_config(path), *with_params);
  ASSERT_EQ(controls.size(), 1U);
  EXPECT_EQ(controls[0].command, wire::ControlCommand::kSetParam);
  EXPECT_EQ(controls[0].param_id, p.id);
  EXPECT_EQ(controls[0].param_value, p.max_value);

  const std::string above = write_config(
      "param_above.toml", std::string("[tool.params]\n") + p.name + " = " +
                              std::to_string(static_cast<std::int64_t>(p.max_value) + 1) + "\n");
  EXPECT_THROW(static_cast<void>(config_param_controls(load_fw_config(above), *with_params)),
               UsageError);
}

}  // namespace
}  // namespace haptos::boards::linux_platform
