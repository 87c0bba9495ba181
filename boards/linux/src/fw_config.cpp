// haptos-fw --config (fw_config.hpp) with toml++.
#include "haptos/boards/linux/fw_config.hpp"

#include <toml++/toml.h>

#include <array>
#include <cstddef>
#include <limits>
#include <string_view>

#include "haptos/boards/linux/fw_options.hpp"

namespace haptos::boards::linux_platform {
namespace {

enum class LimitType : std::uint8_t { kU32, kBool, kJointNm };

struct LimitKey {
  const char* name;
  LimitType type;
};

// The SafetyLimits fields a config may override (safety_limits.hpp names them the same way).
constexpr std::array<LimitKey, 7> kLimitKeys = {{
    {"period_jitter_max_ns", LimitType::kU32},
    {"compute_max_ns", LimitType::kU32},
    {"stale_cycles_max", LimitType::kU32},
    {"lost_frames_max", LimitType::kU32},
    {"arm_ramp_ns", LimitType::kU32},
    {"ft_checked", LimitType::kBool},
    {"tau_max_Nm", LimitType::kJointNm},
}};

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw UsageError(path + ":" + std::to_string(line) + ": " + what);
}

int line_of(const toml::node& node) {
  return static_cast<int>(node.source().begin.line);
}

const LimitKey* find_limit(std::string_view name) {
  for (const LimitKey& k : kLimitKeys) {
    if (name == k.name) {
      return &k;
    }
  }
  return nullptr;
}

std::string limit_names() {
  std::string names;
  for (const LimitKey& k : kLimitKeys) {
    names += names.empty() ? "" : ", ";
    names += k.name;
  }
  return names;
}

ConfigValue read_limit(const std::string& path, const std::string& key, const toml::node& node) {
  const LimitKey* limit = find_limit(key);
  const int line = line_of(node);
  if (limit == nullptr) {
    fail(path, line, "[limits] unknown key '" + key + "' (known: " + limit_names() + ")");
  }
  ConfigValue v{key, line, 0, {}, false};
  switch (limit->type) {
    case LimitType::kU32: {
      const auto value = node.value<std::int64_t>();
      if (!node.is_integer() || !value || *value <= 0 ||
          *value > std::numeric_limits<std::uint32_t>::max()) {
        fail(path, line, "[limits] " + key + " must be an integer 1..4294967295");
      }
      v.integer = *value;
      break;
    }
    case LimitType::kBool:
      if (!node.is_boolean()) {
        fail(path, line, "[limits] " + key + " must be true or false");
      }
      v.boolean = *node.value<bool>();
      break;
    case LimitType::kJointNm: {
      const toml::array* array = node.as_array();
      if (array == nullptr || array->empty()) {
        fail(path, line, "[limits] " + key + " must be an array of N·m values, one per joint");
      }
      for (const toml::node& element : *array) {
        const auto value = element.value<double>();
        if (!element.is_number() || !value || !(*value > 0.0)) {
          fail(path, line_of(element), "[limits] " + key + " entries must be numbers > 0 (N·m)");
        }
        v.reals.push_back(*value);
      }
      break;
    }
  }
  return v;
}

}  // namespace

FwConfig load_fw_config(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const int line = static_cast<int>(e.source().begin.line);
    fail(path, line, std::string(e.description()));
  }
  FwConfig config;
  config.path = path;
  for (const auto& [key, node] : root) {
    const std::string name(key.str());
    if (name == "tool") {
      const toml::table* tool = node.as_table();
      if (tool == nullptr) {
        fail(path, line_of(node), "'tool' must be a table ([tool])");
      }
      for (const auto& [tool_key, tool_node] : *tool) {
        const std::string tk(tool_key.str());
        if (tk == "name") {
          if (!tool_node.is_string()) {
            fail(path, line_of(tool_node), "[tool] name must be a string");
          }
          config.tool_name = *tool_node.value<std::string>();
          config.tool_line = line_of(tool_node);
          if (!tool_id_by_name(*config.tool_name)) {
            fail(path, config.tool_line,
                 "[tool] unknown tool '" + *config.tool_name + "' (known: " + tool_names() + ")");
          }
        } else if (tk == "params") {
          const toml::table* params = tool_node.as_table();
          if (params == nullptr) {
            fail(path, line_of(tool_node), "[tool.params] must be a table");
          }
          for (const auto& [param_key, param_node] : *params) {
            const auto value = param_node.value<std::int64_t>();
            if (!param_node.is_integer() || !value) {
              fail(path, line_of(param_node),
                   "[tool.params] " + std::string(param_key.str()) +
                       " must be an integer (in the parameter's wire unit)");
            }
            config.params.push_back(
                {std::string(param_key.str()), line_of(param_node), *value, {}, false});
          }
        } else {
          fail(path, line_of(tool_node), "[tool] unknown key '" + tk + "' (known: name, params)");
        }
      }
    } else if (name == "limits") {
      const toml::table* limits = node.as_table();
      if (limits == nullptr) {
        fail(path, line_of(node), "'limits' must be a table ([limits])");
      }
      for (const auto& [limit_key, limit_node] : *limits) {
        config.limits.push_back(read_limit(path, std::string(limit_key.str()), limit_node));
      }
    } else {
      fail(path, line_of(node), "unknown table or key '" + name + "' (known: tool, limits)");
    }
  }
  return config;
}

void apply_config_limits(const FwConfig& config, safety::SafetyLimits& limits) {
  for (const ConfigValue& v : config.limits) {
    const auto u32 = static_cast<std::uint32_t>(v.integer);
    if (v.key == "period_jitter_max_ns") {
      limits.period_jitter_max_ns = u32;
    } else if (v.key == "compute_max_ns") {
      limits.compute_max_ns = u32;
    } else if (v.key == "stale_cycles_max") {
      limits.stale_cycles_max = u32;
    } else if (v.key == "lost_frames_max") {
      limits.lost_frames_max = u32;
    } else if (v.key == "arm_ramp_ns") {
      limits.arm_ramp_ns = u32;
    } else if (v.key == "ft_checked") {
      limits.ft_checked = v.boolean;
    } else if (v.key == "tau_max_Nm") {
      if (v.reals.size() != limits.n_joints) {
        fail(config.path, v.line,
             "[limits] tau_max_Nm has " + std::to_string(v.reals.size()) +
                 " values; the robot has " + std::to_string(limits.n_joints) + " joints");
      }
      for (std::size_t j = 0; j < v.reals.size(); ++j) {
        const double own_Nm = limits.joints[j].tau_max_Nm.to_double();
        if (v.reals[j] > own_Nm) {
          fail(config.path, v.line,
               "[limits] tau_max_Nm[" + std::to_string(j) + "] = " + std::to_string(v.reals[j]) +
                   " N·m is above the robot's own limit " + std::to_string(own_Nm) +
                   " N·m (a config may only lower it)");
        }
        limits.joints[j].tau_max_Nm = safety::QTorque::from_double(v.reals[j]);
      }
    }
  }
}

std::vector<wire::ControlFrame> config_param_controls(const FwConfig& config,
                                                      const runtime::ToolEntry& tool) {
  std::vector<wire::ControlFrame> controls;
  for (const ConfigValue& v : config.params) {
    const runtime::ToolParam* param = nullptr;
    std::string known;
    for (std::size_t i = 0; i < tool.n_params; ++i) {
      known += i == 0 ? "" : ", ";
      known += tool.params[i].name;
      if (v.key == tool.params[i].name) {
        param = &tool.params[i];
      }
    }
    if (param == nullptr) {
      fail(config.path, v.line,
           "[tool.params] tool '" + std::string(tool.name) + "' has no parameter '" + v.key +
               "' (known: " + (known.empty() ? "none" : known) + ")");
    }
    if (v.integer < param->min_value || v.integer > param->max_value) {
      fail(config.path, v.line,
           "[tool.params] " + v.key + " = " + std::to_string(v.integer) + " is outside " +
               std::to_string(param->min_value) + ".." + std::to_string(param->max_value) + " " +
               wire::unit_name(param->unit));
    }
    wire::ControlFrame control{};
    control.seq = static_cast<std::uint32_t>(controls.size());
    control.command = wire::ControlCommand::kSetParam;
    control.param_id = param->id;
    control.param_value = static_cast<std::int32_t>(v.integer);
    controls.push_back(control);
  }
  return controls;
}

}  // namespace haptos::boards::linux_platform
