#include "haptos/tools/phantom/compensation.hpp"

#include "haptos/robot/mass_inverse.hpp"

namespace haptos::tools::phantom {
namespace {

// The drive's joint acceleration, rad/s²: ±131072, 7.6e-6. M⁻¹ τ of a saturated command on the
// PHANToM's light joints reaches ~1e4 rad/s² (1.4 N·m on joint 3's 1.3e-4 kg·m² of armature),
// beyond the robot library's QJointAcc design range (±2048).
using QDriveAcc = fx::Q<15>;

runtime::QFraction permille(std::int32_t value) {
  return fx::div<runtime::QFraction>(fx::Q<0>::from_raw(value), fx::Q<0>::from_raw(kPermille));
}

}  // namespace

void add_constrained_compensation(const ToolInput& in, const Compensation& c,
                                  const JointArray<runtime::QJointVel>& qd_rad_per_s, bool factored,
                                  JointArray<QTorque>& tau_Nm) noexcept {
  if (in.robot == nullptr || in.robot_data == nullptr) {
    return;
  }
  const robot::RobotData& rd = *in.robot_data;
  JointArray<QTorque> drive = tau_Nm;
  if (factored) {
    JointArray<QDriveAcc> qdd{};
    if (robot::mass_solve(*in.robot, rd, tau_Nm, qdd) == fx::SolveStatus::kOk) {
      for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
        drive[j] = fx::mul<QTorque>(rd.M_kg_m2(j, j), qdd[j]);
      }
    }
  }
  const runtime::QFraction s_g = permille(c.gravity_permille);
  const runtime::QFraction s_f = permille(c.friction_permille);
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= in.robot->n_joints) {
      break;
    }
    tau_Nm[j] += fx::mul<QTorque>(s_g, rd.tau_gravity_Nm[j]) +
                 friction_compensation(in.robot->drives[j], qd_rad_per_s[j],
                                       c.coulomb_band_urad_per_s, drive[j], s_f);
  }
}

}  // namespace haptos::tools::phantom
