// The UR5e scenario format (ur_scenario.hpp, sim/scenarios/ur5e/README.md).
#include "haptos/devices/rtde/ur_scenario.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "haptos/scenario/parse.hpp"

namespace haptos::sim::devices::rtde {
namespace {

constexpr std::uint32_t kRateMin_Hz = 500;   // the UR5e's RTDE rate (app::kUr5eRateMin_Hz)
constexpr std::uint32_t kRateMax_Hz = 4000;  // app::kRateMax_Hz, multiples of 500 Hz
constexpr std::uint32_t kRobotRate_Hz = 500;
constexpr std::uint32_t kMaxLostPackets = 1000;
// Held-back packages arrive in one burst; the board's receive buffer (kRxBuffer_B, 16 KiB) holds
// this many of its output packages (under 200 bytes each) with room to spare.
constexpr std::uint32_t kMaxLatePackets = 50;
constexpr double kMaxHandForce_N = 1000.0;

// One table of the file: typed reads with positions, and unknown keys reported on finish().
class Reader {
 public:
  Reader(const toml::table& t, std::string file, std::string prefix, toml::source_region where)
      : t_(t), file_(std::move(file)), prefix_(std::move(prefix)), where_(where) {}

  [[noreturn]] void fail(const std::string& key, const std::string& why,
                         const toml::node* node = nullptr) const {
    const toml::source_region& r = node != nullptr ? node->source() : where_;
    throw UrScenarioError(file_ + ":" + std::to_string(r.begin.line) + ":" +
                          std::to_string(r.begin.column) + ": " + prefix_ + key + ": " + why);
  }
  const toml::node* node(const std::string& key) {
    used_.insert(key);
    return t_.get(key);
  }
  bool has(const std::string& key) const { return t_.contains(key); }

  std::optional<double> number(const std::string& key, double lo, double hi) {
    const toml::node* n = node(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    double v = 0.0;
    if (const auto* f = n->as_floating_point()) {
      v = f->get();
    } else if (const auto* i = n->as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      fail(key, "expected a number", n);
    }
    if (!(v >= lo && v <= hi)) {
      std::ostringstream s;
      s << v << " is outside [" << lo << ", " << hi << "]";
      fail(key, s.str(), n);
    }
    return v;
  }
  double number_or(const std::string& key, double lo, double hi, double fallback) {
    return number(key, lo, hi).value_or(fallback);
  }
  double required(const std::string& key, double lo, double hi) {
    const std::optional<double> v = number(key, lo, hi);
    if (!v) {
      fail(key, "missing");
    }
    return *v;
  }
  std::optional<std::int64_t> integer(const std::string& key, std::int64_t lo, std::int64_t hi) {
    const toml::node* n = node(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    const auto* i = n->as_integer();
    if (i == nullptr) {
      fail(key, "expected an integer", n);
    }
    if (i->get() < lo || i->get() > hi) {
      fail(key, std::to_string(i->get()) + " is outside [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]", n);
    }
    return i->get();
  }
  std::optional<bool> boolean(const std::string& key) {
    const toml::node* n = node(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    const auto* b = n->as_boolean();
    if (b == nullptr) {
      fail(key, "expected true or false", n);
    }
    return b->get();
  }
  std::optional<std::string> string(const std::string& key) {
    const toml::node* n = node(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    const auto* s = n->as_string();
    if (s == nullptr) {
      fail(key, "expected a string", n);
    }
    return s->get();
  }
  template <std::size_t N>
  std::optional<std::array<double, N>> vector(const std::string& key, double lo, double hi) {
    const toml::node* n = node(key);
    if (n == nullptr) {
      return std::nullopt;
    }
    const auto* a = n->as_array();
    if (a == nullptr || a->size() != N) {
      fail(key, "expected an array of " + std::to_string(N) + " numbers", n);
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      const toml::node* ep = a->get(i);
      if (ep == nullptr) {
        fail(key, "element " + std::to_string(i) + " is missing", n);
      }
      const toml::node& e = *ep;
      if (e.as_floating_point() != nullptr) {
        out[i] = e.as_floating_point()->get();
      } else if (e.as_integer() != nullptr) {
        out[i] = static_cast<double>(e.as_integer()->get());
      } else {
        fail(key, "element " + std::to_string(i) + " is not a number", &e);
      }
      if (!(out[i] >= lo && out[i] <= hi)) {
        fail(key, "element " + std::to_string(i) + " is outside [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]", &e);
      }
    }
    return out;
  }
  Reader table(const std::string& key) {
    const toml::node* n = node(key);
    if (n == nullptr || n->as_table() == nullptr) {
      if (n != nullptr) {
        fail(key, "expected a table", n);
      }
      static const toml::table kEmpty;
      return Reader(kEmpty, file_, prefix_ + key + ".", where_);
    }
    return Reader(*n->as_table(), file_, prefix_ + key + ".", n->source());
  }
  // The tables of an array of tables ([[key]]).
  std::vector<Reader> tables(const std::string& key) {
    std::vector<Reader> out;
    const toml::node* n = node(key);
    if (n == nullptr) {
      return out;
    }
    const auto* a = n->as_array();
    if (a == nullptr) {
      fail(key, "expected an array of tables ([[" + prefix_ + key + "]])", n);
    }
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node* ep = a->get(i);
      if (ep == nullptr) {
        fail(key, "element " + std::to_string(i) + " is missing", n);
      }
      const toml::node& e = *ep;
      if (e.as_table() == nullptr) {
        fail(key, "element " + std::to_string(i) + " is not a table", &e);
      }
      out.emplace_back(*e.as_table(), file_, prefix_ + key + "[" + std::to_string(i) + "].",
                       e.source());
    }
    return out;
  }
  const toml::table& raw() const { return t_; }
  void finish() const {
    for (const auto& [k, v] : t_) {
      const std::string key(k.str());
      if (used_.count(key) == 0U) {
        fail(key, "unknown key", &v);
      }
    }
  }

 private:
  const toml::table& t_;
  std::string file_;
  std::string prefix_;
  toml::source_region where_;
  std::set<std::string> used_;
};

void read_hand(Reader r, UrScenario& s) {
  s.grab_s = r.number_or("grab_s", 0.0, s.duration_s, s.grab_s);
  s.stiffness_N_per_m = r.number_or("stiffness_N_per_m", 0.0, 5000.0, s.stiffness_N_per_m);
  s.damping_N_s_per_m = r.number_or("damping_N_s_per_m", 0.0, 100.0, s.damping_N_s_per_m);
  s.orientation = r.boolean("orientation").value_or(s.orientation);
  s.rot_stiffness_Nm_per_rad = r.number_or("rot_stiffness_Nm_per_rad", 0.0, 50.0,
                                           s.rot_stiffness_Nm_per_rad);
  s.rot_damping_Nm_s_per_rad = r.number_or("rot_damping_Nm_s_per_rad", 0.0, 2.0,
                                           s.rot_damping_Nm_s_per_rad);
  s.max_force_N = r.number_or("max_force_N", 0.0, kMaxHandForce_N, s.max_force_N);
  double last_t = -1.0;
  for (Reader w : r.tables("path")) {
    UrWaypoint p;
    p.t_s = w.required("t_s", 0.0, s.duration_s);
    if (p.t_s <= last_t) {
      w.fail("t_s", "waypoint times must increase", w.node("t_s"));
    }
    last_t = p.t_s;
    const auto dp = w.vector<3>("dp_m", -2.0, 2.0);
    const auto dq = w.vector<kScenarioJoints>("dq_rad", -6.3, 6.3);
    if (dp && dq) {
      w.fail("dq_rad", "a waypoint is either dp_m or dq_rad", w.node("dq_rad"));
    }
    if (dp) {
      p.dp_m = Eigen::Vector3d((*dp)[0], (*dp)[1], (*dp)[2]);
    }
    if (dq) {
      p.dq_rad = *dq;
      p.joint = true;
    }
    w.finish();
    s.path.push_back(p);
  }
  for (Reader w : r.tables("push")) {
    UrPush p;
    p.t0_s = w.required("t0_s", 0.0, s.duration_s);
    p.t1_s = w.required("t1_s", p.t0_s, s.duration_s);
    const auto f = w.vector<3>("force_N", -kMaxHandForce_N, kMaxHandForce_N);
    if (!f) {
      w.fail("force_N", "missing");
    }
    p.force_N = Eigen::Vector3d((*f)[0], (*f)[1], (*f)[2]);
    p.spring = w.boolean("spring").value_or(true);
    w.finish();
    s.pushes.push_back(p);
  }
  r.finish();
}

void read_faults(Reader& root, UrScenario& s) {
  for (Reader f : root.tables("fault")) {
    UrFault x;
    const std::optional<std::string> kind = f.string("kind");
    if (!kind) {
      f.fail("kind", "missing (packet-loss, late-packets, protective-stop, deadman-release)");
    }
    if (*kind == "packet-loss") {
      x.kind = UrFaultKind::kPacketLoss;
      x.packets = static_cast<std::uint32_t>(f.integer("packets", 1, kMaxLostPackets).value_or(1));
    } else if (*kind == "late-packets") {
      x.kind = UrFaultKind::kLatePackets;
      x.packets = static_cast<std::uint32_t>(f.integer("packets", 1, kMaxLatePackets).value_or(1));
    } else if (*kind == "protective-stop") {
      x.kind = UrFaultKind::kProtectiveStop;
    } else if (*kind == "deadman-release") {
      x.kind = UrFaultKind::kDeadmanRelease;
      x.duration_s = f.required("duration_s", 0.0, s.duration_s);
    } else {
      f.fail("kind", "unknown fault '" + *kind +
                         "' (known: packet-loss, late-packets, protective-stop, deadman-release)", f.node("kind"));
    }
    x.t_s = f.required("t_s", 0.0, s.duration_s);
    f.finish();
    s.faults.push_back(x);
  }
}

void read_expect(Reader r, UrScenario& s) {
  UrExpect& e = s.expect;
  for (Reader t : r.tables("track")) {
    UrTrack k;
    k.name = t.string("name").value_or("window");
    k.t0_s = t.required("t0_s", 0.0, s.duration_s);
    k.t1_s = t.required("t1_s", k.t0_s, s.duration_s);
    k.ep_rms_max_mm = t.number("ep_rms_max_mm", 0.0, 1000.0);
    k.eo_rms_max_deg = t.number("eo_rms_max_deg", 0.0, 180.0);
    k.settle_t_s = t.number("settle_t_s", 0.0, s.duration_s);
    k.settle_until_s = t.number("settle_until_s", 0.0, s.duration_s);
    k.settle_max_mm = t.number("settle_max_mm", 0.0, 1000.0);
    if (k.settle_max_mm.has_value() != (k.settle_t_s.has_value() && k.settle_until_s.has_value())) {
      t.fail("settle_max_mm", "needs settle_t_s and settle_until_s (and they need it)");
    }
    t.finish();
    e.track.push_back(k);
  }
  Reader wall = r.table("wall");
  e.wall_t0_s = wall.number("t0_s", 0.0, s.duration_s);
  e.wall_t1_s = wall.number("t1_s", 0.0, s.duration_s);
  e.wall_rel_tol = wall.number("penetration_rel_tol", 0.0, 1.0);
  wall.finish();
  Reader reach = r.table("reach");
  e.reach_t0_s = reach.number("t0_s", 0.0, s.duration_s);
  e.reach_t1_s = reach.number("t1_s", 0.0, s.duration_s);
  e.reach_margin_mm = reach.number("margin_mm", 0.0, 1000.0);
  reach.finish();
  e.fault = r.string("fault");
  if (e.fault && *e.fault != "none" && !ur_fault_code(*e.fault)) {
    r.fail("fault", "unknown fault '" + *e.fault + "' (fault_codes.hpp names in kebab-case, or none)",
           r.node("fault"));
  }
  e.final_state = r.string("final_state");
  if (e.final_state && *e.final_state != "idle" && *e.final_state != "active" &&
      *e.final_state != "fault") {
    r.fail("final_state", "expected idle, active or fault", r.node("final_state"));
  }
  e.torque_off_within_ms = r.number("torque_off_within_ms", 0.0, 1000.0);
  e.fault_t_s = r.number("fault_t_s", 0.0, s.duration_s);
  if (const auto n = r.integer("protective_stops", 0, 1000)) {
    e.protective_stops = static_cast<std::uint32_t>(*n);
  }
  e.max_torque_Nm = r.number("max_torque_Nm", 0.0, 1000.0);
  e.no_fixed_point_flags = r.boolean("no_fixed_point_flags").value_or(true);
  r.finish();
}

}  // namespace

UrScenario parse_ur_scenario(const std::string& text, const std::string& file) {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw UrScenarioError(file + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                          ": " + std::string(e.description()));
  }
  UrScenario s;
  s.file = file;
  Reader r(root, file, "", root.source());
  Reader sc = r.table("scenario");
  s.name = sc.string("name").value_or("");
  if (s.name.empty()) {
    sc.fail("name", "missing");
  }
  s.description = sc.string("description").value_or("");
  s.duration_s = sc.required("duration_s", 0.1, kScenarioDurationMax_s);
  s.seed = static_cast<std::uint64_t>(sc.integer("seed", 0, INT64_MAX).value_or(1));
  sc.finish();

  Reader robot = r.table("robot");
  if (const auto q0 = robot.vector<kScenarioJoints>("q0_rad", -6.3, 6.3)) {
    s.q0_rad = *q0;
  } else {
    robot.fail("q0_rad", "missing");
  }
  s.controller_gravity = robot.boolean("controller_gravity").value_or(true);
  robot.finish();

  Reader fw = r.table("firmware");
  s.tool = fw.string("tool").value_or(s.tool);
  if (const auto rate = fw.integer("rate_Hz", kRateMin_Hz, kRateMax_Hz)) {
    if (*rate % kRobotRate_Hz != 0) {
      fw.fail("rate_Hz", "must be a multiple of the robot's 500 Hz", fw.node("rate_Hz"));
    }
    s.rate_Hz = static_cast<std::uint32_t>(*rate);
  }
  s.arm_s = fw.number_or("arm_s", 0.0, s.duration_s, s.arm_s);
  Reader params = fw.table("params");
  for (const auto& [k, v] : params.raw()) {
    const std::string key(k.str());
    if (const auto n = params.integer(key, INT32_MIN, INT32_MAX)) {
      s.params[key] = *n;
    }
  }
  params.finish();
  fw.finish();

  Reader sensor = r.table("sensor");
  s.sensor_noise_scale = sensor.number_or("noise_scale", 0.0, 10.0, s.sensor_noise_scale);
  s.sensor_drift_scale = sensor.number_or("drift_scale", 0.0, 10.0, s.sensor_drift_scale);
  sensor.finish();
  read_hand(r.table("hand"), s);
  read_faults(r, s);
  read_expect(r.table("expect"), s);
  r.finish();
  return s;
}

UrScenario load_ur_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw UrScenarioError(path + ": cannot read");
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_ur_scenario(text.str(), path);
}

std::optional<std::uint16_t> ur_fault_code(std::string_view kebab_name) {
  if (kebab_name.find('_') != std::string_view::npos) {
    return std::nullopt;  // the snake_case spelling is sim/scenario's, not this format's
  }
  std::string snake(kebab_name);
  std::replace(snake.begin(), snake.end(), '-', '_');
  return haptos::scenario::fault_code_from_name(snake);
}

std::string ur_fault_name(std::uint16_t code) {
  std::string kebab = haptos::scenario::fault_code_name(code);
  std::replace(kebab.begin(), kebab.end(), '_', '-');
  return kebab;
}

}  // namespace haptos::sim::devices::rtde
