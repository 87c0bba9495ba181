// Which scene a tool id gets, and the overlay's line for it. A tool id without a scene (idle,
// gravity, wall, or one this viewer does not know) is drawn as the plain telemetry scene, and its
// words are not interpreted here.
#include "haptos/viz/tool_scene.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tool_draw.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/tools/coupling/coupling_tool.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"

namespace haptos::viz {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kMmPerUm = 1e-3;
constexpr double kNPerMn = 1e-3;
constexpr double kPercentPerPermille = 0.1;

template <class... A>
std::string format(const char* fmt, A... a) {
  char text[200];
  std::snprintf(text, sizeof text, fmt, a...);
  return text;
}

double norm3(const std::array<std::int32_t, wire::kToolStateWords>& w, std::size_t first) {
  return draw::words3(w, first, 1.0).norm();
}

}  // namespace

bool tool_has_scene(std::uint16_t tool_id) {
  switch (tool_id) {
    case tools::torus::kTorusToolId: return true;
    case tools::shift::kShiftToolId: return true;
    case tools::dumbbell::kDumbbellToolId: return true;
    case tools::kCouplingToolId: return true;
    case tools::phantom::kPhantomFreeToolId:
    case tools::phantom::kPhantomContactToolId:
    case tools::phantom::kPhantomGuidanceToolId: return true;
    default: return false;
  }
}

ToolSceneOut add_tool_scene(Scene& scene, const ToolSceneInput& in) {
  switch (in.frame.tool_id) {
    case tools::torus::kTorusToolId: return add_torus_scene(scene, in);
    case tools::shift::kShiftToolId: return add_shift_scene(scene, in);
    case tools::dumbbell::kDumbbellToolId: return add_dumbbell_scene(scene, in);
    case tools::kCouplingToolId: return add_coupling_scene(scene, in);
    case tools::phantom::kPhantomFreeToolId:
    case tools::phantom::kPhantomContactToolId:
    case tools::phantom::kPhantomGuidanceToolId: return add_phantom_scene(scene, in);
    default: return {};
  }
}

std::string tool_entry_name(std::uint16_t tool_id) {
  switch (tool_id) {
    case tools::torus::kTorusToolId: return tools::torus::kTorusTool.name;
    case tools::shift::kShiftToolId: return tools::shift::kShiftTool.name;
    case tools::dumbbell::kDumbbellToolId: return tools::dumbbell::kDumbbellTool.name;
    case tools::kCouplingToolId: return tools::kCouplingTool.name;
    case tools::phantom::kPhantomFreeToolId: return tools::phantom::kPhantomFreeTool.name;
    case tools::phantom::kPhantomContactToolId: return tools::phantom::kPhantomContactTool.name;
    case tools::phantom::kPhantomGuidanceToolId: return tools::phantom::kPhantomGuidanceTool.name;
    default: return "";
  }
}

std::string tool_robot_name(std::uint16_t tool_id) {
  if (tool_id == tools::kCouplingToolId) return "ur5e";
  return "";
}

std::string tool_overlay_line(const ToolParams& /*params*/, const wire::TelemetryFrame& frame) {
  const auto& w = frame.tool_state;
  switch (frame.tool_id) {
    case tools::torus::kTorusToolId: {
      namespace tt = tools::torus;
      return format("torus: θ₁ = %.1f°  θ₂ = %.1f°   |E − R| = %.1f mm   Fn = %.1f N  Ft = %.1f N",
                    w[tt::kTorusStateTheta1_urad] * draw::kPerMicro * kDegPerRad,
                    w[tt::kTorusStateTheta2_urad] * draw::kPerMicro * kDegPerRad,
                    norm3(w, tt::kTorusStateError_um) * kMmPerUm,
                    w[tt::kTorusStateForceNormal_mN] * kNPerMn,
                    w[tt::kTorusStateForceTangential_mN] * kNPerMn);
    }
    case tools::shift::kShiftToolId: {
      namespace st = tools::shift;
      const std::int32_t gear = w[st::kShiftStateGear];
      return (gear == 0 ? std::string("shift: neutral") : format("shift: gear %d", gear)) +
             format("   x = %.1f mm  y = %.1f mm\nshift wall %.1f mm, %.1f N   detent %.1f N",
                    w[st::kShiftStateX_um] * kMmPerUm, w[st::kShiftStateY_um] * kMmPerUm,
                    w[st::kShiftStatePenetration_um] * kMmPerUm,
                    w[st::kShiftStateWallForce_mN] * kNPerMn,
                    w[st::kShiftStateDetentForce_mN] * kNPerMn);
    }
    case tools::dumbbell::kDumbbellToolId: {
      namespace db = tools::dumbbell;
      // Two lines: at the overlay's 15 px one line of it is wider than a 640 px picture.
      return format("dumbbell: spin %.2f / %.2f rad/s   on plane %s / %s\n"
                    "wheels N = %.1f / %.1f N   hand |F| = %.1f N",
                    w[db::kWordWheelSpin_urad_per_s] * draw::kPerMicro,
                    w[db::kWordWheelSpin_urad_per_s + 1] * draw::kPerMicro,
                    w[db::kWordContact] != 0 ? "yes" : "no",
                    w[db::kWordContact + 1] != 0 ? "yes" : "no",
                    w[db::kWordNormalForce_mN] * kNPerMn, w[db::kWordNormalForce_mN + 1] * kNPerMn,
                    norm3(w, db::kWordForce_mN) * kNPerMn);
    }
    case tools::kCouplingToolId: {
      const std::int32_t flags = w[tools::kCouplingStateFlags];
      return format("coupling: |e_p| = %.1f mm  |e_o| = %.2f°   |u| = %.1f N   %s",
                    norm3(w, tools::kCouplingStateEp_um) * kMmPerUm,
                    norm3(w, tools::kCouplingStateEo_urad) * draw::kPerMicro * kDegPerRad,
                    norm3(w, tools::kCouplingStateForce_mN) * kNPerMn,
                    (flags & tools::kCouplingFlagWall) != 0
                        ? format("virtual wall: %.1f mm in",
                                 w[tools::kCouplingStatePenetration_um] * kMmPerUm)
                              .c_str()
                        : "virtual wall: free");
    }
    case tools::phantom::kPhantomContactToolId: {
      namespace ph = tools::phantom;
      static constexpr const char* kPhases[] = {"a (free)", "b (collision)", "c (deformation)"};
      const std::int32_t phase = w[ph::kContactPhase];
      return format("contact: phase %s   φ = %.1f mm   λ = %.2f N",
                    phase >= 0 && phase <= 2 ? kPhases[phase] : "?",
                    w[ph::kContactPhi_um] * kMmPerUm, w[ph::kContactLambda_mN] * kNPerMn);
    }
    case tools::phantom::kPhantomGuidanceToolId: {
      namespace ph = tools::phantom;
      const std::string line =
          format("guidance: teacher %.0f %%  |p − p_d| = %.1f mm  path %.1f mm  H = %.2f",
                 w[ph::kGuidanceProgress_permille] * kPercentPerPermille,
                 w[ph::kGuidanceTrackError_um] * kMmPerUm, w[ph::kGuidancePathError_um] * kMmPerUm,
                 w[ph::kGuidanceHandicap_permille] * draw::kPerMilli);
      // The teacher's press λ_d is set only in the plane modes 3 and 4 (at least F_thin = 0.3 N).
      if (w[ph::kGuidanceLambdaTarget_mN] == 0) return line;
      static constexpr const char* kPhases[] = {"a (free)", "b (collision)", "c (deformation)"};
      const std::int32_t phase = w[ph::kGuidancePhase];
      return line + format("\non the plane: phase %s   φ = %.1f mm   λ = %.2f N (teacher %.2f N)",
                           phase >= 0 && phase <= 2 ? kPhases[phase] : "?",
                           w[ph::kGuidancePhi_um] * kMmPerUm, w[ph::kGuidanceLambda_mN] * kNPerMn,
                           w[ph::kGuidanceLambdaTarget_mN] * kNPerMn);
    }
    default: return "";
  }
}

}  // namespace haptos::viz
