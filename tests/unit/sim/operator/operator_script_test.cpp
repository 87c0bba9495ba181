// make_operator_model() rejects every unusable script with a one-line message naming the entry.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "haptos/operator/operator_model.hpp"

namespace haptos::hand {
namespace {

OperatorScript good_script() {
  OperatorScript s;
  s.path = {Waypoint{0.0, Eigen::Vector3d(0.5, 0.0, 0.4), Eigen::Matrix3d::Identity()},
            Waypoint{1.0, Eigen::Vector3d(0.6, 0.0, 0.4), Eigen::Matrix3d::Identity()}};
  s.segments = {HandSegment{1.0, 2.0, HandMode::kOff, Vector6::Zero(), Vector6::Zero()}};
  s.deadman_held = {DeadmanInterval{0.0, 5.0}};
  return s;
}

// The error message of make_operator_model(s), "" if it accepts it.
std::string error_of(const OperatorScript& s) {
  try {
    static_cast<void>(make_operator_model(s));
  } catch (const OperatorScriptError& e) {
    return e.what();
  }
  return "";
}

TEST(OperatorScript, AcceptsGoodScript) {
  EXPECT_EQ(error_of(good_script()), "");
}

TEST(OperatorScript, RejectsBadScripts) {
  struct Case {
    const char* name;
    void (*mutate)(OperatorScript&);
    const char* expected;  // a part of the message
  };
  const Case cases[] = {
      {"time not increasing", [](OperatorScript& s) { s.path[1].t_s = 0.0; }, "waypoint 2"},
      {"non-finite position", [](OperatorScript& s) { s.path[0].p_base_m.x() = NAN; },
       "waypoint 1"},
      {"not a rotation",
       [](OperatorScript& s) { s.path[1].R_base = 2.0 * Eigen::Matrix3d::Identity(); },
       "not a rotation"},
      {"mirror", [](OperatorScript& s) { s.path[1].R_base = -Eigen::Matrix3d::Identity(); },
       "not a rotation"},
      {"stiffness too high", [](OperatorScript& s) { s.impedance.stiffness_N_per_m = 1e5; },
       "stiffness_N_per_m"},
      {"negative damping", [](OperatorScript& s) { s.impedance.damping_N_s_per_m = -1.0; },
       "damping_N_s_per_m"},
      {"zero force limit", [](OperatorScript& s) { s.impedance.max_force_N = 0.0; }, "max_force_N"},
      {"empty segment", [](OperatorScript& s) { s.segments[0].t_end_s = s.segments[0].t_begin_s; },
       "segment 1"},
      {"overlapping segments",
       [](OperatorScript& s) {
         s.segments.push_back(
             HandSegment{1.5, 3.0, HandMode::kOff, Vector6::Zero(), Vector6::Zero()});
       },
       "segment 2"},
      {"overlapping dead-man intervals",
       [](OperatorScript& s) {
         s.deadman_held.push_back(DeadmanInterval{4.0, 6.0});
       },
       "dead-man interval 2"},
      {"spring without path", [](OperatorScript& s) { s.path.clear(); }, "no waypoints"},
      {"force as default", [](OperatorScript& s) { s.default_mode = HandMode::kForce; },
       "default_mode"},
      {"non-finite wrench",
       [](OperatorScript& s) {
         s.segments[0].mode = HandMode::kForce;
         s.segments[0].wrench_end(2) = INFINITY;
       },
       "segment 1"},
  };
  for (const Case& c : cases) {
    OperatorScript s = good_script();
    c.mutate(s);
    const std::string msg = error_of(s);
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": '" << msg << "'";
    EXPECT_EQ(msg.find('\n'), std::string::npos) << c.name;
  }
}

// Hand off everywhere needs no path.
TEST(OperatorScript, HandOffNeedsNoPath) {
  OperatorScript s;
  s.default_mode = HandMode::kOff;
  const OperatorModel m = make_operator_model(s);
  EXPECT_EQ(operator_wrench(m, 1.0, PoseD{}, Vector6::Zero()), Vector6::Zero());
}

}  // namespace
}  // namespace haptos::hand
