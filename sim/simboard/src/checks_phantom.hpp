// Helpers the PHANToM tools' HIL checkers share (checks_phantom_contact.cpp,
// checks_phantom_guidance.cpp): the scenario's tool parameters with the tool's defaults, the
// [expect] window, the plant's tip and the double robot model of the PHANToM 1.0A.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Dense>

#include "haptos/model/robot_data.hpp"
#include "haptos/model/robot_model.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/scenario/scenario.hpp"
#include "trace.hpp"

namespace haptos::simboard::phantom_checks {

// The value the firmware runs with: the scenario's [tool.params] NAME, else the default of the
// parameter of that id in `params` (the tool's table).
[[nodiscard]] double param(const scenario::Scenario& s, const runtime::ToolParam* params,
                           std::size_t n_params, std::uint16_t id);

[[nodiscard]] bool in_window(const scenario::Scenario& s, double t_s);

[[nodiscard]] Eigen::Vector3d eig(const Vec3& v);
[[nodiscard]] Eigen::Vector3d joints3(const Joints& q);

// The phantom10a model from the drive file (HAPTOS_MODELS_DIR), loaded once.
[[nodiscard]] const model::RobotModelD& robot();

// [expect.tool] key or a default.
[[nodiscard]] double expect_or(const scenario::Scenario& s, const std::string& key, double fallback);

}  // namespace haptos::simboard::phantom_checks
