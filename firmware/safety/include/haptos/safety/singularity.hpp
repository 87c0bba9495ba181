// Singularity proximity measures the supervisor keeps away from (seed 000 §6.4: "impedance fields
// keep the robot away from singular configurations"). Each measure σ is computed by the caller for
// its robot each cycle, with its gradient ∂σ/∂q_j; the supervisor applies a repelling field below
// the measure's soft margin and latches kSingularity below its hard margin (the fault's first value
// is the measure's SingularityMeasureId). Formats: σ and ∂σ/∂q in QSingularity (Q24), the unit
// each measure states (rad or m; the gradient per rad of each joint).
//
// The PUMA 560's three singularities, from its DH lengths (a2 = 0.4318 m, a3 = 0.0203 m,
// d3 = 0.15005 m, d4 = 0.4318 m; ref robot-models.md §1.4) in the URDF's joint convention, checked
// against the generated model's FK (tests/unit/firmware/app): the wrist centre lies at in-plane
// radius r = a2 c2 + a3 c23 - d4 s23 from the joint-1 axis and at a2 + a3 c3 - d4 s3 (along link
// 2), a3 s3 + d4 c3 (across) from the shoulder. The arm Jacobian's determinant factors as
// s5 (d4 c3 + a3 s3) r (Corke's d4 c3 - a3 s3 with this URDF's sign of q3):
//   wrist     s5 = 0: joints 4 and 6 aligned.                     σ = |q5| (rad)
//   elbow     d4 c3 + a3 s3 = 0: the arm stretched (the shoulder-to-wrist distance at its maximum
//             a2 + sqrt(a3² + d4²) = 0.8641 m), q3_s = -atan2(d4, a3) = -1.5238 rad; the folded
//             branch q3_s + π lies outside the joint range.
//                                                                 σ = |q3 - q3_s| wrapped to [0, π/2] (rad)
//   shoulder  r = 0: the wrist centre in the vertical plane through the joint-1 axis parallel to
//             the shoulder offset; its distance ρ from that axis is then the offset d3
//             (ρ² = r² + d3²).                                    σ = r = sqrt(ρ² - d3²) (m)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/fx/vec.hpp"
#include "haptos/safety/formats.hpp"

namespace haptos::safety {

enum class SingularityMeasureId : std::uint8_t { kWrist = 0, kElbow = 1, kShoulder = 2 };
inline constexpr std::size_t kSingularityMeasures = 3;

struct SingularityMeasure {
  bool enabled = false;
  QSingularity value{};
  JointArray<QSingularity> gradient_per_rad{};
};

// Every measure of one cycle, indexed by SingularityMeasureId.
struct SingularityInput {
  std::array<SingularityMeasure, kSingularityMeasures> measures{};
};

// The margins and field gain of one measure, in the measure's unit.
struct SingularityLimit {
  QSingularity soft{};                // the repelling field starts below this
  QSingularity hard{};                // fault below this
  QSingularityGain gain_Nm{};         // field: τ_j = gain (soft - σ) ∂σ/∂q_j
};

[[nodiscard]] constexpr std::size_t index_of(SingularityMeasureId id) noexcept {
  return static_cast<std::size_t>(id);
}

// |q_j| with the gradient sign(q_j) on joint j (the PUMA wrist: joint 5, index 4).
[[nodiscard]] SingularityMeasure wrist_singularity(const JointArray<QJointPos>& q_rad,
                                                   std::size_t joint) noexcept;

// The angular distance of q_j from the nearest of q_stretched + kπ: |q_j - q_stretched| reduced to
// [0, π/2], with gradient ±1 on joint j. Valid for |q_j - q_stretched| < 3π/2 (the PUMA's q3
// stroke minus q3_s stays within [-2.41, 2.31] rad).
[[nodiscard]] SingularityMeasure elbow_singularity(const JointArray<QJointPos>& q_rad,
                                                   std::size_t joint,
                                                   QJointPos q_stretched_rad) noexcept;

// The in-plane radius r = sqrt(ρ² - d²) of a point (the wrist centre) whose distance from the
// base z axis is ρ, for a shoulder offset d, and its gradient from the point's linear Jacobian
// (∂p/∂q_j, base axes): ∂r/∂q_j = (x ∂x/∂q_j + y ∂y/∂q_j) / r. Below kShoulderGradientMin_m the
// gradient is left zero (the hard margin lies far above it, so the fault has tripped already).
inline constexpr double kShoulderGradientMin_m = 1e-3;
[[nodiscard]] SingularityMeasure shoulder_singularity(
    const fx::Vec<3, QPos>& p_base_point_m,
    const std::array<fx::Vec<3, QPos>, kMaxJoints>& dp_dq_m_per_rad, std::size_t n_joints,
    QPos offset_m) noexcept;

}  // namespace haptos::safety
