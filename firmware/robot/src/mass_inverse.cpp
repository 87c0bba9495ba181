#include "haptos/robot/mass_inverse.hpp"

#include "haptos/fx/ldlt_shared.hpp"
#include "joint_frame.hpp"

namespace haptos::robot {

fx::SolveStatus mass_factor(const RobotModel& model, RobotData& data) {
  // Only the model's block is read: whatever a data block held past n_joints does not matter.
  const std::size_t n = detail::joint_count(model);
  switch (n) {
    case kArmJoints:
      return fx::ldlt_factor_with_l(data.M_kg_m2, fx::Dim<kArmJoints>{}, data.M_ldlt);
    case kPositionerJoints:
      return fx::ldlt_factor_with_l(data.M_kg_m2, fx::Dim<kPositionerJoints>{}, data.M_ldlt);
    default:
      return fx::ldlt_factor_leading(data.M_kg_m2, n, data.M_ldlt);
  }
}

}  // namespace haptos::robot
