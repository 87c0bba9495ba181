// The stick-slip solve of plant_internal.hpp (Karnopp stick band with the coupled holding
// torques solved exactly, see plant_step.hpp).
#include <Eigen/Cholesky>
#include <array>
#include <cmath>

#include "plant_internal.hpp"

namespace haptos::plant::detail {
namespace {

enum class Phase : std::uint8_t { kStuck, kSlipPos, kSlipNeg, kFree };

// The friction acting on a joint that moves (or is about to move) in the phase's direction.
double slip_torque(const JointFriction& f, Phase phase) {
  if (phase == Phase::kSlipPos) {
    return -f.slip_pos_Nm;
  }
  if (phase == Phase::kSlipNeg) {
    return f.slip_neg_Nm;
  }
  return 0.0;
}

}  // namespace

std::uint32_t solve_with_stiction(const JointMatrix& M_kg_m2, const JointVector& tau_known_Nm,
                                  const JointVector& qd_rad_per_s,
                                  const std::array<JointFriction, kMaxJoints>& friction,
                                  double band_rad_per_s, double h_s, JointVector& qdd_rad_per_s2,
                                  JointVector& tau_hold_Nm) {
  const int n = static_cast<int>(M_kg_m2.rows());
  std::array<Phase, kMaxJoints> phase{};
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const JointFriction& f = friction[k];
    const double qd = qd_rad_per_s(j);
    const bool can_hold = f.hold_pos_Nm > 0.0 || f.hold_neg_Nm > 0.0;
    if (can_hold && std::abs(qd) <= band_rad_per_s) {
      phase[k] = Phase::kStuck;
    } else if (qd > 0.0) {
      phase[k] = Phase::kSlipPos;
    } else if (qd < 0.0) {
      phase[k] = Phase::kSlipNeg;
    } else {
      phase[k] = Phase::kFree;
    }
  }

  // Each round releases at most one stuck joint, so n + 1 rounds always end with a consistent set.
  for (int round = 0; round <= n; ++round) {
    std::array<int, kMaxJoints> free_idx{};
    std::array<int, kMaxJoints> stuck_idx{};
    int n_free = 0;
    int n_stuck = 0;
    for (int j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      if (phase[k] == Phase::kStuck) {
        stuck_idx[static_cast<std::size_t>(n_stuck++)] = j;
        qdd_rad_per_s2(j) = -qd_rad_per_s(j) / h_s;
        tau_hold_Nm(j) = 0.0;
      } else {
        free_idx[static_cast<std::size_t>(n_free++)] = j;
        tau_hold_Nm(j) = slip_torque(friction[k], phase[k]);
      }
    }
    // M_FF q̈_F = τ_F + τ_hold,F − M_FS q̈_S.
    if (n_free > 0) {
      JointMatrix M_FF(n_free, n_free);
      JointVector rhs(n_free);
      for (int a = 0; a < n_free; ++a) {
        const int ja = free_idx[static_cast<std::size_t>(a)];
        rhs(a) = tau_known_Nm(ja) + tau_hold_Nm(ja);
        for (int b = 0; b < n_free; ++b) {
          M_FF(a, b) = M_kg_m2(ja, free_idx[static_cast<std::size_t>(b)]);
        }
        for (int s = 0; s < n_stuck; ++s) {
          const int js = stuck_idx[static_cast<std::size_t>(s)];
          rhs(a) -= M_kg_m2(ja, js) * qdd_rad_per_s2(js);
        }
      }
      const JointVector qdd_F = M_FF.ldlt().solve(rhs);
      for (int a = 0; a < n_free; ++a) {
        qdd_rad_per_s2(free_idx[static_cast<std::size_t>(a)]) = qdd_F(a);
      }
    }
    // τ_hold,S = (M q̈)_S − τ_S; find the stuck joint that exceeds its limit the most.
    int worst = -1;
    double worst_excess_Nm = 0.0;
    Phase worst_phase = Phase::kStuck;
    for (int s = 0; s < n_stuck; ++s) {
      const int js = stuck_idx[static_cast<std::size_t>(s)];
      const JointFriction& f = friction[static_cast<std::size_t>(js)];
      const double hold_Nm = M_kg_m2.row(js).head(n).dot(qdd_rad_per_s2.head(n)) - tau_known_Nm(js);
      tau_hold_Nm(js) = hold_Nm;
      // A negative holding torque resists a push toward +q: it slips toward +q beyond the limit.
      const double excess_pos_Nm = -hold_Nm - f.hold_pos_Nm;
      const double excess_neg_Nm = hold_Nm - f.hold_neg_Nm;
      if (excess_pos_Nm > worst_excess_Nm) {
        worst = js;
        worst_excess_Nm = excess_pos_Nm;
        worst_phase = Phase::kSlipPos;
      }
      if (excess_neg_Nm > worst_excess_Nm) {
        worst = js;
        worst_excess_Nm = excess_neg_Nm;
        worst_phase = Phase::kSlipNeg;
      }
    }
    if (worst < 0) {
      break;
    }
    phase[static_cast<std::size_t>(worst)] = worst_phase;
  }

  std::uint32_t stuck = 0;
  for (int j = 0; j < n; ++j) {
    if (phase[static_cast<std::size_t>(j)] == Phase::kStuck) {
      stuck |= 1U << static_cast<unsigned>(j);
    }
  }
  return stuck;
}

}  // namespace haptos::plant::detail
