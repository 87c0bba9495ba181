#include "checks_phantom.hpp"

#include <filesystem>

#include "haptos/model/load_robot.hpp"

namespace haptos::simboard::phantom_checks {

double param(const scenario::Scenario& s, const runtime::ToolParam* params, std::size_t n_params,
             std::uint16_t id) {
  for (std::size_t i = 0; i < n_params; ++i) {
    if (params[i].id != id) {
      continue;
    }
    for (const scenario::ToolParam& p : s.tool.params) {
      if (p.name == params[i].name) {
        return static_cast<double>(p.value);
      }
    }
    return static_cast<double>(params[i].default_value);
  }
  return 0.0;
}

bool in_window(const scenario::Scenario& s, double t_s) {
  return t_s >= s.expect.window_t0_s && (!s.expect.window_t1_s || t_s <= *s.expect.window_t1_s);
}

Eigen::Vector3d eig(const Vec3& v) { return {v[0], v[1], v[2]}; }
Eigen::Vector3d joints3(const Joints& q) { return {q[0], q[1], q[2]}; }

const model::RobotModelD& robot() {
  static const model::RobotModelD r =
      model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) / "phantom10a.drive.toml");
  return r;
}

double expect_or(const scenario::Scenario& s, const std::string& key, double fallback) {
  const std::optional<double> v = scenario::tool_expect(s, key);
  return v ? *v : fallback;
}

}  // namespace haptos::simboard::phantom_checks
