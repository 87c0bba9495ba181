#include "haptos/safety/singularity.hpp"

#include "haptos/fx/q.hpp"
#include "haptos/fx/sqrt.hpp"

namespace haptos::safety {
namespace {

inline constexpr double kPi = 3.141592653589793;
inline constexpr QJointPos kPi_rad = QJointPos::from_double(kPi);
inline constexpr QJointPos kHalfPi_rad = QJointPos::from_double(kPi / 2.0);
// ρ² and r² in m²: ±8 m², 3.7e-9 m² (the PUMA's ρ stays below 1 m).
using QArea = fx::Q<28>;
inline constexpr QSingularity kGradientMin_m = QSingularity::from_double(kShoulderGradientMin_m);

QSingularity sign_of(QJointPos x) {
  return x.raw < 0 ? -QSingularity::one() : QSingularity::one();
}

}  // namespace

SingularityMeasure wrist_singularity(const JointArray<QJointPos>& q_rad,
                                     std::size_t joint) noexcept {
  SingularityMeasure s;
  s.enabled = joint < kMaxJoints;
  if (!s.enabled) {
    return s;
  }
  s.value = fx::convert<QSingularity>(fx::abs(q_rad[joint]));
  s.gradient_per_rad[joint] = sign_of(q_rad[joint]);
  return s;
}

SingularityMeasure elbow_singularity(const JointArray<QJointPos>& q_rad, std::size_t joint,
                                     QJointPos q_stretched_rad) noexcept {
  SingularityMeasure s;
  s.enabled = joint < kMaxJoints;
  if (!s.enabled) {
    return s;
  }
  // The singular set is q_stretched + kπ: one shift by π brings the offset into [-π/2, π/2].
  QJointPos d = q_rad[joint] - q_stretched_rad;
  if (d > kHalfPi_rad) {
    d = d - kPi_rad;
  } else if (d < -kHalfPi_rad) {
    d = d + kPi_rad;
  }
  s.value = fx::convert<QSingularity>(fx::abs(d));
  s.gradient_per_rad[joint] = sign_of(d);
  return s;
}

SingularityMeasure shoulder_singularity(
    const fx::Vec<3, QPos>& p_base_point_m,
    const std::array<fx::Vec<3, QPos>, kMaxJoints>& dp_dq_m_per_rad, std::size_t n_joints,
    QPos offset_m) noexcept {
  SingularityMeasure s;
  s.enabled = true;
  const QPos x = p_base_point_m[0];
  const QPos y = p_base_point_m[1];
  const QArea rho2 = fx::mul<QArea>(x, x) + fx::mul<QArea>(y, y);
  const QArea r2 = fx::max(QArea::zero(), rho2 - fx::mul<QArea>(offset_m, offset_m));
  s.value = fx::sqrt<QSingularity>(r2);
  if (s.value < kGradientMin_m) {
    return s;
  }
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= n_joints) {
      break;
    }
    const QArea half_dr2 = fx::mul<QArea>(x, dp_dq_m_per_rad[j][0]) +
                           fx::mul<QArea>(y, dp_dq_m_per_rad[j][1]);
    s.gradient_per_rad[j] = fx::div<QSingularity>(half_dr2, s.value);
  }
  return s;
}

}  // namespace haptos::safety
