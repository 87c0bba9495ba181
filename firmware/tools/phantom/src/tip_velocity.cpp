#include "haptos/tools/phantom/tip_velocity.hpp"

namespace haptos::tools::phantom {
namespace {

constexpr std::uint32_t kNsPerS = 1'000'000'000;

}  // namespace

void update_velocity(const runtime::ToolInput& in, VelocityFilter& f) noexcept {
  const std::size_t n = in.robot != nullptr ? in.robot->n_joints : 0U;
  const std::uint32_t rate = in.rate_Hz == 0U ? 1U : in.rate_Hz;
  if (!f.primed) {
    f.alpha = runtime::lowpass_alpha_cutoff(kNsPerS / rate, kVelocityCutoff_mHz);
    f.q_prev_rad = in.state->q_rad;
    f.qd_rad_per_s = {};
    f.primed = true;
    return;
  }
  if (!in.state->fresh) {
    return;
  }
  for (std::size_t j = 0; j < runtime::kMaxJoints; ++j) {
    if (j >= n) {
      break;
    }
    // (q − q_prev) / T in Q24 rad/s: the step is below 8 rad, its product with the rate exact.
    const runtime::QJointPos step = in.state->q_rad[j] - f.q_prev_rad[j];
    const runtime::QJointVel v =
        fx::mul_int(fx::convert<runtime::QJointVel>(step), static_cast<std::int32_t>(rate));
    f.qd_rad_per_s[j] = runtime::lowpass_step(f.qd_rad_per_s[j], v, f.alpha);
    f.q_prev_rad[j] = in.state->q_rad[j];
  }
}

}  // namespace haptos::tools::phantom
