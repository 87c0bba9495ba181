// The RTDE server of the emulated UR5e controller (sim/devices/rtde/README.md): TCP, any number
// of clients, protocol v1/v2 negotiation, controller version, output/input recipe setup with
// NOT_FOUND / IN_USE (rtde.md §3.4–3.5, §8), start/pause, data packages every floor(500 / f)
// control cycles (rtde.md §5), text messages both ways, and a client that stops reading is
// dropped once its send queue overflows (rtde.md §1).
//
// Clocks: real time — one controller_step() every 2 ms of wall time. Lockstep — the controller
// steps only when every started client with an input recipe has answered the last data package
// sent to it with an input package (so the plant advances one period per firmware cycle,
// deterministically); with no such client it steps in real time. Before any client has started
// no time passes, and run() returns once the client that drove the clock has disconnected.
//
// Optionally a primary/secondary-interface port: a URScript program sent there starts the
// program (rtde.md §11).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "haptos/boards/ur5e/rtde_codec.hpp"
#include "haptos/devices/rtde/ur5e_controller.hpp"

namespace haptos::sim::devices::rtde {

inline constexpr double kMaxFrequency_Hz = 500.0;  // rtde.md §5, e-Series
// Bytes queued for a client before it counts as not reading (about 1 s of a 60-byte recipe at
// 500 Hz on top of the kernel's socket buffer).
inline constexpr std::size_t kDefaultSendQueue_B = 32 * 1024;

struct ServerOptions {
  std::uint16_t port = ur::kRtdePort;  // 0: an ephemeral port (port() tells which)
  std::uint16_t primary_port = 0;      // 0: no script upload port; else listen there too
  bool lockstep = false;
  double duration_s = 0.0;             // simulated seconds to serve; 0: until stop
  std::size_t send_queue_B = kDefaultSendQueue_B;
  int socket_send_buffer_B = 0;        // SO_SNDBUF for client sockets; 0: the kernel's default
};

struct ServerStats {
  std::uint64_t steps = 0;
  std::uint64_t data_sent = 0;
  std::uint64_t data_held = 0;  // data packages sent late (Delivery::kHold)
  std::uint64_t inputs_received = 0;
  std::uint64_t connections = 0;
  std::uint64_t dropped_not_reading = 0;
  std::uint64_t bad_packages = 0;
  std::uint64_t scripts_received = 0;
};

// Called after every controller step (logging, tests); the controller is consistent then.
using StepHook = std::function<void(const Ur5eController&)>;
// What becomes of one cycle's data packages (the scenario runner's faults).
enum class Delivery : std::uint8_t {
  kSend,      // as usual
  kWithhold,  // lost: never sent, the clients see a gap in `timestamp`
  kHold,      // late: queued and sent just before the next package that is sent, in one burst
};
// Called after every controller step, before the data packages go out, with the controller to
// change (the scenario runner: the hand's wrench for the next cycle, the dead-man input, faults).
// Withheld and held cycles expect no input: in lockstep the next step follows at once.
using ScenarioHook = std::function<Delivery(Ur5eController&)>;

class RtdeServer {
 public:
  // Binds 127.0.0.1 (throws std::runtime_error with one line when it cannot).
  RtdeServer(const ServerOptions& options, Ur5eController controller);
  ~RtdeServer();
  RtdeServer(const RtdeServer&) = delete;
  RtdeServer& operator=(const RtdeServer&) = delete;

  [[nodiscard]] std::uint16_t port() const noexcept { return port_; }
  [[nodiscard]] std::uint16_t primary_port() const noexcept { return primary_port_; }
  // Serves until `stop` is set or the duration is reached (the calling thread does all I/O).
  void run(const std::atomic<bool>& stop);
  void set_step_hook(StepHook hook) { hook_ = std::move(hook); }
  void set_scenario_hook(ScenarioHook hook) { scenario_hook_ = std::move(hook); }

  [[nodiscard]] const Ur5eController& controller() const noexcept { return controller_; }
  [[nodiscard]] const ServerStats& stats() const noexcept { return stats_; }

 private:
  struct Session;
  void accept_clients();
  void accept_script();
  void read_session(Session& s);
  void handle(Session& s, const ur::PackageView& p);
  void handle_setup_outputs(Session& s, const ur::PackageView& p);
  void handle_setup_inputs(Session& s, const ur::PackageView& p);
  void handle_data(Session& s, const ur::PackageView& p);
  void send_package(Session& s, std::size_t n_B);
  void send_text(Session& s, const std::string& text, ur::MessageLevel level);
  void send_data(Session& s, bool hold = false);
  void flush(Session& s);
  void drop(Session& s, const std::string& why);
  void step();
  [[nodiscard]] bool lockstep_ready() const;

  ServerOptions options_;
  Ur5eController controller_;
  int listen_fd_ = -1;
  int primary_fd_ = -1;
  std::uint16_t port_ = 0;
  std::uint16_t primary_port_ = 0;
  std::vector<std::unique_ptr<Session>> sessions_;
  std::map<std::string, const Session*> input_owner_;
  ur::PackageBuffer tx_{};
  ServerStats stats_{};
  StepHook hook_;
  ScenarioHook scenario_hook_;
  std::uint64_t next_session_id_ = 1;
  bool driven_ = false;  // lockstep: a client has driven the clock
};

}  // namespace haptos::sim::devices::rtde
