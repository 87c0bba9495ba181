// The scenario's timeline: operator segments, dead-man intervals, Control frames and faults.
// Every entry lies inside the run; segments and intervals are sorted and do not overlap; Control
// frames and faults are listed in time order (ties keep file order), so a file reads as it runs.
#include <cmath>
#include <string>

#include "haptos/scenario/parse.hpp"
#include "sections.hpp"

namespace haptos::scenario::detail {
namespace {

// Human arm endpoint stiffness is a few hundred N/m relaxed and ~2 kN/m co-contracted
// (Mussa-Ivaldi, Hogan & Bizzi 1985); damping a few to tens of N·s/m. The ranges leave margin.
constexpr double kMaxHandStiffness_N_per_m = 5000.0;
constexpr double kMaxHandDamping_N_s_per_m = 100.0;
constexpr double kMaxOffset_m = 0.5;      // the PUMA handle's reach around a start pose
constexpr double kMaxHandForce_N = 300.0;  // beyond the ATI's 266 N z range: overload tests
constexpr double kMaxHandTorque_Nm = 20.0;
constexpr double kMaxInjectedForce_N = 600.0;  // spikes and overloads: up to 2x the hand's range
constexpr std::int64_t kMaxFaultCount = 100000;
constexpr std::int64_t kMaxGlitch_counts = 1'000'000;
constexpr std::int64_t kMaxDelay_us = 1'000'000;
constexpr std::uint32_t kAllFaults = 0xFFFFFFFFU;
constexpr double kMaxPathCoordinate_m = 3.0;  // a base-frame point within any shipped arm's reach
constexpr std::size_t kPathPointValues = 4;   // [t_s, x_m, y_m, z_m]
constexpr std::size_t kMaxPathPoints = 100000;

std::string item(std::string_view section, std::size_t index) {
  return std::string(section) + "[" + std::to_string(index) + "]";
}

// points = [[t_s, x_m, y_m, z_m], ...]: strictly increasing times inside [t0_s, t1_s].
std::vector<PathPoint> read_path_points(const TableReader& g, double t0_s, double t1_s) {
  const toml::node* node = g.node("points");
  const toml::array* rows = node != nullptr ? node->as_array() : nullptr;
  if (rows == nullptr || rows->empty()) {
    g.fail("points", "a path needs points = [[t_s, x_m, y_m, z_m], ...] (at least two)", node);
  }
  if (rows->size() < 2 || rows->size() > kMaxPathPoints) {
    g.fail("points", "has " + std::to_string(rows->size()) + " points; a path needs 2.." +
                         std::to_string(kMaxPathPoints), node);
  }
  std::vector<PathPoint> points;
  points.reserve(rows->size());
  for (const toml::node& row_node : *rows) {
    const toml::array* row = row_node.as_array();
    if (row == nullptr || row->size() != kPathPointValues) {
      g.fail("points", "each point is [t_s, x_m, y_m, z_m]", &row_node);
    }
    std::array<double, kPathPointValues> v{};
    for (std::size_t i = 0; i < kPathPointValues; ++i) {
      const toml::node* element = row->get(i);
      if (element == nullptr || !element->is_number()) {
        g.fail("points", "expected a number in each point", element != nullptr ? element : &row_node);
      }
      v[i] = element->value<double>().value_or(0.0);
    }
    if (v[0] < t0_s || v[0] > t1_s) {
      g.fail("points", "time " + format_number(v[0]) + " s lies outside the segment [" +
                           format_number(t0_s) + ", " + format_number(t1_s) + "] s", &row_node);
    }
    if (!points.empty() && v[0] <= points.back().t_s) {
      g.fail("points", "times must increase (" + format_number(v[0]) + " s after " +
                           format_number(points.back().t_s) + " s)", &row_node);
    }
    for (std::size_t i = 1; i < kPathPointValues; ++i) {
      if (!std::isfinite(v[i]) || std::abs(v[i]) > kMaxPathCoordinate_m) {
        g.fail("points", "coordinate " + format_number(v[i]) + " m is outside [-" +
                             format_number(kMaxPathCoordinate_m) + ", " +
                             format_number(kMaxPathCoordinate_m) + "] m", &row_node);
      }
    }
    points.push_back({v[0], {v[1], v[2], v[3]}});
  }
  return points;
}

void need_order(const TableReader& t, std::string_view key, double t_s, double previous_s,
                const char* what) {
  if (t_s < previous_s) {
    t.fail(key, std::string("is earlier than the previous ") + what + " (" +
                    format_number(previous_s) + " s); list them in time order",
           t.node(key));
  }
}

}  // namespace

void read_operator(const TableReader& root, Scenario& s) {
  const toml::table* table = root.table("operator", false);
  if (table == nullptr) {
    return;
  }
  const TableReader t(*table, root.file(), "operator");
  s.op.stiffness_N_per_m = t.number("stiffness_N_per_m", 0.0, kMaxHandStiffness_N_per_m, 300.0);
  s.op.damping_N_s_per_m = t.number("damping_N_s_per_m", 0.0, kMaxHandDamping_N_s_per_m, 10.0);
  double previous_end_s = 0.0;
  std::size_t index = 0;
  for (const toml::table* seg_table : t.tables("segment")) {
    const TableReader g(*seg_table, root.file(), item("operator.segment", index++));
    OperatorSegment seg;
    seg.line = static_cast<int>(seg_table->source().begin.line);
    read_interval(g, s, seg.t0_s, seg.t1_s);
    if (seg.t0_s < previous_end_s) {
      g.fail("t0_s", "overlaps the previous segment (ends at " + format_number(previous_end_s) +
                         " s)",
             g.node("t0_s"));
    }
    previous_end_s = seg.t1_s;
    const std::string kind = g.string("kind");
    if (kind == "off") {
      seg.kind = SegmentKind::kOff;
    } else if (kind == "pull") {
      seg.kind = SegmentKind::kPull;
      seg.offset_m = g.numbers<3>("offset_m", -kMaxOffset_m, kMaxOffset_m);
      seg.from_offset_m = g.numbers<3>("from_offset_m", -kMaxOffset_m, kMaxOffset_m, seg.offset_m);
    } else if (kind == "force") {
      seg.kind = SegmentKind::kForce;
      seg.force_N = g.numbers<3>("force_N", -kMaxHandForce_N, kMaxHandForce_N);
      seg.torque_Nm = g.numbers<3>("torque_Nm", -kMaxHandTorque_Nm, kMaxHandTorque_Nm, Vec3{});
    } else if (kind == "path") {
      seg.kind = SegmentKind::kPath;
      seg.points = read_path_points(g, seg.t0_s, seg.t1_s);
      seg.force_N = g.numbers<3>("force_N", -kMaxHandForce_N, kMaxHandForce_N, Vec3{});
      seg.torque_Nm = g.numbers<3>("torque_Nm", -kMaxHandTorque_Nm, kMaxHandTorque_Nm, Vec3{});
    } else {
      g.fail("kind", "'" + kind + "' is not a segment kind (off, pull, force, path)",
             g.node("kind"));
    }
    g.finish();
    s.op.segments.push_back(seg);
  }
  t.finish();
}

void read_deadman(const TableReader& root, Scenario& s) {
  double previous_end_s = 0.0;
  std::size_t index = 0;
  for (const toml::table* table : root.tables("deadman")) {
    const TableReader t(*table, root.file(), item("deadman", index++));
    Interval held;
    read_interval(t, s, held.t0_s, held.t1_s);
    if (index > 1 && held.t0_s <= previous_end_s) {
      t.fail("t0_s", "overlaps or touches the previous interval (ends at " +
                         format_number(previous_end_s) + " s)",
             t.node("t0_s"));
    }
    previous_end_s = held.t1_s;
    t.finish();
    s.deadman.push_back(held);
  }
}

void read_controls(const TableReader& root, Scenario& s) {
  double previous_s = 0.0;
  std::size_t index = 0;
  for (const toml::table* table : root.tables("control")) {
    const TableReader t(*table, root.file(), item("control", index++));
    ControlEvent c;
    c.line = static_cast<int>(table->source().begin.line);
    c.t_s = read_time(t, "t_s", s);
    need_order(t, "t_s", c.t_s, previous_s, "control");
    previous_s = c.t_s;
    const std::string command = t.string("command");
    const auto kind = control_from_name(command);
    if (!kind) {
      t.fail("command", "'" + command +
                            "' is not a command (arm, disarm, reset, select_tool, set_param, "
                            "safe_stop, ping)",
             t.node("command"));
    }
    c.command = *kind;
    if (c.command == ControlKind::kSelectTool) {
      c.tool = t.string("tool");
      if (!tool_id_from_name(c.tool)) {
        t.fail("tool", "'" + c.tool + "' is not a tool (" + tool_names() + ")", t.node("tool"));
      }
    } else if (c.command == ControlKind::kSetParam) {
      c.param_id = static_cast<std::uint16_t>(t.integer("param_id", 1, UINT16_MAX));
      c.value = static_cast<std::int32_t>(t.integer("value", INT32_MIN, INT32_MAX));
    } else if (c.command == ControlKind::kReset) {
      c.fault_mask = static_cast<std::uint32_t>(t.integer("fault_mask", 1, kAllFaults, kAllFaults));
    }
    t.finish();
    s.controls.push_back(c);
  }
}

void read_faults(const TableReader& root, Scenario& s) {
  const double period_s = 1.0 / s.run.rate_Hz;
  double previous_s = 0.0;
  std::size_t index = 0;
  for (const toml::table* table : root.tables("fault")) {
    const TableReader t(*table, root.file(), item("fault", index++));
    FaultEvent f;
    f.line = static_cast<int>(table->source().begin.line);
    f.t_s = read_time(t, "t_s", s);
    need_order(t, "t_s", f.t_s, previous_s, "fault");
    previous_s = f.t_s;
    const std::string kind = t.string("kind");
    const auto parsed = fault_kind_from_name(kind);
    if (!parsed) {
      t.fail("kind", "'" + kind +
                         "' is not a fault kind (lost_frames, late_frame, corrupt_frame, "
                         "encoder_glitch, ft_spike, ft_overload, deadman_release, "
                         "firmware_stall, amp_fault)",
             t.node("kind"));
    }
    f.kind = *parsed;
    // The PHANToM's card (boards/phantom): its counters are set from the plant every step with
    // no injection point, and it has no F/T sensor; three joints.
    const bool phantom = s.run.robot == kRobotPhantom10a;
    if (phantom && (f.kind == FaultKind::kEncoderGlitch || f.kind == FaultKind::kFtSpike ||
                    f.kind == FaultKind::kFtOverload)) {
      t.fail("kind", "'" + kind + "' is not emulated on the phantom10a's card", t.node("kind"));
    }
    const std::size_t n_joints = phantom ? kPhantomJoints : kPumaJoints;
    const double remaining_s = s.run.duration_s - f.t_s;
    const auto read_duration = [&] {
      f.duration_s = t.number("duration_s", period_s, remaining_s);
    };
    switch (f.kind) {
      case FaultKind::kLostFrames:
      case FaultKind::kCorruptFrame:
        f.count = static_cast<std::uint32_t>(t.integer("count", 1, kMaxFaultCount, 1));
        break;
      case FaultKind::kLateFrame:
        f.count = static_cast<std::uint32_t>(t.integer("count", 1, kMaxFaultCount, 1));
        f.delay_us = static_cast<std::uint32_t>(t.integer("delay_us", 1, kMaxDelay_us));
        break;
      case FaultKind::kEncoderGlitch:
        f.joint = static_cast<std::uint32_t>(t.integer("joint", 1, kPumaJoints));
        f.counts = static_cast<std::int32_t>(t.integer("counts", -kMaxGlitch_counts, kMaxGlitch_counts));
        if (f.counts == 0) {
          t.fail("counts", "a glitch of 0 counts is no glitch", t.node("counts"));
        }
        f.count = static_cast<std::uint32_t>(t.integer("count", 1, kMaxFaultCount, 1));
        break;
      case FaultKind::kFtSpike:
        f.force_N = t.numbers<3>("force_N", -kMaxInjectedForce_N, kMaxInjectedForce_N);
        f.count = static_cast<std::uint32_t>(t.integer("count", 1, kMaxFaultCount, 1));
        break;
      case FaultKind::kFtOverload:
        f.force_N = t.numbers<3>("force_N", -kMaxInjectedForce_N, kMaxInjectedForce_N);
        read_duration();
        break;
      case FaultKind::kDeadmanRelease:
      case FaultKind::kFirmwareStall:
        read_duration();
        break;
      case FaultKind::kAmpFault:
        f.joint = static_cast<std::uint32_t>(t.integer("joint", 1, static_cast<std::int64_t>(n_joints)));
        read_duration();
        break;
    }
    t.finish();
    s.faults.push_back(f);
  }
}

}  // namespace haptos::scenario::detail
