// Which scene a tool id gets, and the overlay's line for it. A tool whose library this build does
// not have (HAPTOS_VIZ_TOOL_<X> 0: the folder exists but the tool does not build yet) is drawn as
// the plain telemetry scene, and its words are not interpreted.
#include "haptos/viz/tool_scene.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tool_draw.hpp"
#if HAPTOS_VIZ_TOOL_TORUS
#include "haptos/tools/torus/torus_tool.hpp"
#endif
#if HAPTOS_VIZ_TOOL_SHIFT
#include "haptos/tools/shift/shift_tool.hpp"
#endif
#if HAPTOS_VIZ_TOOL_DUMBBELL
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#endif
#if HAPTOS_VIZ_TOOL_COUPLING
#include "haptos/tools/coupling/coupling_tool.hpp"
#endif
#if HAPTOS_VIZ_TOOL_PHANTOM
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#endif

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

[[maybe_unused]] double norm3(const std::array<std::int32_t, wire::kToolStateWords>& w,
                              std::size_t first) {
  return draw::words3(w, first, 1.0).norm();
}

}  // namespace

bool tool_has_scene(std::uint16_t tool_id) {
  switch (tool_id) {
#if HAPTOS_VIZ_TOOL_TORUS
    case tools::torus::kTorusToolId: return true;
#endif
#if HAPTOS_VIZ_TOOL_SHIFT
    case tools::shift::kShiftToolId: return true;
#endif
#if HAPTOS_VIZ_TOOL_DUMBBELL
    case tools::dumbbell::kDumbbellToolId: return true;
#endif
#if HAPTOS_VIZ_TOOL_COUPLING
    case tools::kCouplingToolId: return true;
#endif
#if HAPTOS_VIZ_TOOL_PHANTOM
    case tools::phantom::kPhantomFreeToolId:
    case tools::phantom::kPhantomContactToolId:
    case tools::phantom::kPhantomGuidanceToolId: return true;
#endif
    default: return false;
  }
}

ToolSceneOut add_tool_scene(Scene& scene, const ToolSceneInput& in) {
  switch (in.frame.tool_id) {
#if HAPTOS_VIZ_TOOL_TORUS
    case tools::torus::kTorusToolId: return add_torus_scene(scene, in);
#endif
#if HAPTOS_VIZ_TOOL_SHIFT
    case tools::shift::kShiftToolId: return add_shift_scene(scene, in);
#endif
#if HAPTOS_VIZ_TOOL_DUMBBELL
    case tools::dumbbell::kDumbbellToolId: return add_dumbbell_scene(scene, in);
#endif
#if HAPTOS_VIZ_TOOL_COUPLING
    case tools::kCouplingToolId: return add_coupling_scene(scene, in);
#endif
#if HAPTOS_VIZ_TOOL_PHANTOM
    case tools::phantom::kPhantomFreeToolId:
    case tools::phantom::kPhantomContactToolId:
    case tools::phantom::kPhantomGuidanceToolId: return add_phantom_scene(scene, in);
#endif
    default: return {};
  }
}

std::string tool_entry_name(std::uint16_t tool_id) {
  switch (tool_id) {
#if HAPTOS_VIZ_TOOL_TORUS
    case tools::torus::kTorusToolId: return tools::torus::kTorusTool.name;
#endif
#if HAPTOS_VIZ_TOOL_SHIFT
    case tools::shift::kShiftToolId: return tools::shift::kShiftTool.name;
#endif
#if HAPTOS_VIZ_TOOL_DUMBBELL
    case tools::dumbbell::kDumbbellToolId: return tools::dumbbell::kDumbbellTool.name;
#endif
#if HAPTOS_VIZ_TOOL_COUPLING
    case tools::kCouplingToolId: return tools::kCouplingTool.name;
#endif
#if HAPTOS_VIZ_TOOL_PHANTOM
    case tools::phantom::kPhantomFreeToolId: return tools::phantom::kPhantomFreeTool.name;
    case tools::phantom::kPhantomContactToolId: return tools::phantom::kPhantomContactTool.name;
    case tools::phantom::kPhantomGuidanceToolId: return tools::phantom::kPhantomGuidanceTool.name;
#endif
    default: return "";
  }
}

std::string tool_robot_name(std::uint16_t tool_id) {
#if HAPTOS_VIZ_TOOL_COUPLING
  if (tool_id == tools::kCouplingToolId) return "ur5e";
#endif
  static_cast<void>(tool_id);
  return "";
}

std::string tool_overlay_line([[maybe_unused]] const ToolParams& params,
                              const wire::TelemetryFrame& frame) {
  [[maybe_unused]] const auto& w = frame.tool_state;
  switch (frame.tool_id) {
#if HAPTOS_VIZ_TOOL_TORUS
    case tools::torus::kTorusToolId: {
      namespace tt = tools::torus;
      return format("torus: θ₁ = %.1f°  θ₂ = %.1f°   |E − R| = %.1f mm   Fn = %.1f N  Ft = %.1f N",
                    w[tt::kTorusStateTheta1_urad] * draw::kPerMicro * kDegPerRad,
                    w[tt::kTorusStateTheta2_urad] * draw::kPerMicro * kDegPerRad,
                    norm3(w, tt::kTorusStateError_um) * kMmPerUm,
                    w[tt::kTorusStateForceNormal_mN] * kNPerMn,
                    w[tt::kTorusStateForceTangential_mN] * kNPerMn);
    }
#endif
#if HAPTOS_VIZ_TOOL_SHIFT
    case tools::shift::kShiftToolId: {
      namespace st = tools::shift;
      const std::int32_t gear = w[st::kShiftStateGear];
      return (gear == 0 ? std::string("shift: neutral") : format("shift: gear %d", gear)) +
             format("   x = %.1f mm  y = %.1f mm   wall %.1f mm, %.1f N   detent %.1f N",
                    w[st::kShiftStateX_um] * kMmPerUm, w[st::kShiftStateY_um] * kMmPerUm,
                    w[st::kShiftStatePenetration_um] * kMmPerUm,
                    w[st::kShiftStateWallForce_mN] * kNPerMn,
                    w[st::kShiftStateDetentForce_mN] * kNPerMn);
    }
#endif
#if HAPTOS_VIZ_TOOL_DUMBBELL
    case tools::dumbbell::kDumbbellToolId: {
      namespace db = tools::dumbbell;
      return format("dumbbell: spin %.2f / %.2f rad/s   on plane %s / %s   N = %.1f / %.1f N   "
                    "|F| = %.1f N",
                    w[db::kWordWheelSpin_urad_per_s] * draw::kPerMicro,
                    w[db::kWordWheelSpin_urad_per_s + 1] * draw::kPerMicro,
                    w[db::kWordContact] != 0 ? "yes" : "no",
                    w[db::kWordContact + 1] != 0 ? "yes" : "no",
                    w[db::kWordNormalForce_mN] * kNPerMn, w[db::kWordNormalForce_mN + 1] * kNPerMn,
                    norm3(w, db::kWordForce_mN) * kNPerMn);
    }
#endif
#if HAPTOS_VIZ_TOOL_COUPLING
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
#endif
#if HAPTOS_VIZ_TOOL_PHANTOM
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
      return format("guidance: teacher %.0f %%   |p − p_d| = %.1f mm   path %.1f mm   H = %.2f",
                    w[ph::kGuidanceProgress_permille] * kPercentPerPermille,
                    w[ph::kGuidanceTrackError_um] * kMmPerUm,
                    w[ph::kGuidancePathError_um] * kMmPerUm,
                    w[ph::kGuidanceHandicap_permille] * draw::kPerMilli);
    }
#endif
    default: return "";
  }
}

}  // namespace haptos::viz
