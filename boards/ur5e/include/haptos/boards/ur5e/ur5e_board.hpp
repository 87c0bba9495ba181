// Ur5eBoard: a UR5e e-Series controller over RTDE (boards/ur5e/README.md), behind board.hpp.
//
// open() negotiates protocol v2, checks the controller version (direct_torque needs PolyScope
// >= 5.23), sets up the output recipe (kOutputNames, 500 Hz) and the input recipe (six torque
// registers, a counter and an enable flag), refuses with one line when a variable comes back
// NOT_FOUND or IN_USE, starts the stream and optionally hands the URScript program to the
// primary/secondary interface.
//
// The robot owns the clock (as in libfranka): read() blocks on the controller's next data
// package. The firmware runs at rate_Hz = s · 500 Hz (s = 2 at 1 kHz): each 2 ms package yields
// s SensorFrames — the package itself, then s − 1 frames extrapolated by q̇ over 1/rate_Hz (real
// time: released 1/rate_Hz apart) — and the mean of the s commands goes out as one input package
// after the last of them, within the robot's 2 ms cycle. seq and t_ns come from the controller's
// `timestamp`: a package the controller skipped shows as a seq gap of s per package (the
// supervisor's sequence check). A package is late when a newer one has already arrived by the
// time it is read (rtde_receive_newest: the robot's clock decides, not ours); the board uses the
// newest and counts the rest as late. In real time a read that sees nothing within kLateTimeout
// returns kTimeout (a stale cycle for the communication watchdog, counted as a timeout); in
// lockstep, where no wall time passes, each late package becomes s stale reads (kTimeout) before
// the newest package's frames, so the supervisor's watchdog sees the same stale cycles.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/board.hpp"
#include "haptos/boards/ur5e/rtde_client.hpp"
#include "haptos/boards/ur5e/opto_link.hpp"
#include "haptos/boards/ur5e/rtde_codec.hpp"

namespace haptos::boards::ur5e {

inline constexpr std::uint32_t kRobotRate_Hz = 500;  // rtde.md §5: e-Series control loop
inline constexpr std::uint32_t kRobotPeriod_ns = 2'000'000;
inline constexpr std::size_t kUr5eJoints = 6;
// Registers 24..47 are the external clients' (rtde.md §3.5: fieldbuses reserve 0..23).
inline constexpr std::uint32_t kDefaultRegisterBase = 24;
inline constexpr std::uint32_t kMaxRegisterBase = 40;  // base + 7 registers must stay <= 47
// A real-time read waits this long for a package (1.5 robot periods) before calling it late.
inline constexpr std::uint32_t kLateTimeout_ms = 3;
// Lockstep: the emulator steps only after our input; this long without a package = gone.
inline constexpr std::uint32_t kLockstepTimeout_ms = 10'000;
inline constexpr std::uint32_t kConnectTimeout_ms = 2000;
inline constexpr int kSetupReplyTimeout_ms = 1000;  // rtde.md §7: the Python client's 1 s
// The script echoes our counter; more than this many packages behind = not applying our torques.
inline constexpr std::uint32_t kMaxEchoLag_packages = 10;
// last_error(): a prefix plus the client's message.
inline constexpr std::size_t kBoardError_B = 2 * kClientError_B;

// Output recipe field positions (the order of kOutputNames in ur5e_board.cpp).
enum OutputField : std::size_t {
  kOutTimestamp = 0,
  kOutActualQ,
  kOutActualQd,
  kOutActualTcpPose,
  kOutRobotMode,
  kOutSafetyMode,
  kOutRuntimeState,
  kOutDigitalInputs,
  kOutEcho,  // output_int_register_<base>: the counter the script last applied
  kOutputFieldCount,
};
// Input recipe: input_double_register_<base>..<base+5> torques in N·m, input_int_register_<base>
// the counter (the script's RTDE watchdog watches it), input_int_register_<base+1> enable (1).
inline constexpr std::size_t kInputTorque0 = 0;
inline constexpr std::size_t kInputCounter = kUr5eJoints;
inline constexpr std::size_t kInputEnable = kUr5eJoints + 1;
inline constexpr std::size_t kInputFieldCount = kUr5eJoints + 2;

struct Ur5eBoardConfig {
  std::uint32_t ipv4 = 0;  // host byte order
  std::uint16_t port = kRtdePort;
  bool lockstep = false;         // the emulator in lockstep: no real-time waits, long timeouts
  std::uint32_t rate_Hz = 1000;  // the firmware's rate, a multiple of kRobotRate_Hz
  std::uint32_t register_base = kDefaultRegisterBase;
  std::uint16_t upload_port = 0;      // 30001/30002: send the URScript program there; 0: do not
  std::uint32_t deadman_input = 0;    // actual_digital_input_bits bit of the handle's dead-man
  std::uint16_t opto_port = 0;        // the OptoForce DAQ's UDP port on HOST (opto_link.hpp); 0: none
  std::array<char, kOptoDevice_B> opto_device{};  // or its serial device; empty: none
};

// Parses "HOST[:PORT][,upload=PORT][,base=N][,deadman=BIT][,opto=PORT|/dev/PATH]" (after
// "ur5e@"); opto= takes a UDP port or, starting with '/', a serial device.
// false with a one-line error otherwise.
[[nodiscard]] bool parse_ur5e_spec(const char* spec, Ur5eBoardConfig& out,
                                   std::array<char, kClientError_B>& error) noexcept;

// What the board counted (tests, the statistics line).
struct Ur5eBoardStats {
  std::uint64_t packages = 0;     // data packages received
  std::uint64_t missed = 0;       // packages the controller's timestamp says never came
  std::uint64_t late = 0;         // packages read after a newer one had arrived (timestamps)
  std::uint64_t timeouts = 0;     // reads that saw no package within kLateTimeout (real time)
  std::uint64_t inputs_sent = 0;  // input packages sent
  std::uint32_t echo_lag = 0;     // packages since the script last echoed our counter
  ControllerVersion version{};
};

class Ur5eBoard final : public Board {
 public:
  explicit Ur5eBoard(const Ur5eBoardConfig& config) noexcept;
  ~Ur5eBoard();

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] IoResult read(wire::SensorFrame& out) noexcept override;
  [[nodiscard]] IoResult write(const wire::CommandFrame& cmd) noexcept override;
  void close() noexcept override;
  [[nodiscard]] std::uint64_t now_ns() noexcept override;
  // The robot owns the clock: read() paces the loop, in lockstep and in real time alike.
  [[nodiscard]] bool lockstep() const noexcept override { return true; }
  [[nodiscard]] const char* last_error() const noexcept override { return error_.data(); }

  [[nodiscard]] const Ur5eBoardStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const OptoLinkStats& opto_stats() const noexcept { return opto_.stats; }
  // The last package's TCP pose: x, y, z in µm, rotation vector in µrad (base frame).
  [[nodiscard]] const std::array<std::int32_t, kUr5eJoints>& tcp_pose() const noexcept {
    return tcp_pose_;
  }

 private:
  IoResult fail(const char* what) noexcept;
  IoResult setup() noexcept;
  IoResult wait_package() noexcept;
  IoResult send_inputs(bool enable, const std::array<std::int64_t, kUr5eJoints>& tau_uNm) noexcept;
  void fill(wire::SensorFrame& out) const noexcept;

  Ur5eBoardConfig config_;
  RtdeClient client_{};
  Recipe output_{};
  Recipe input_{};
  std::array<char, kBoardError_B> error_{};
  Ur5eBoardStats stats_{};
  std::uint32_t subcycles_ = 2;
  std::uint32_t subcycle_ = 0;  // of the next read
  std::uint32_t period_ns_ = 0;
  bool opened_ = false;
  bool have_package_ = false;
  bool echo_seen_ = false;
  bool read_ok_ = false;  // the last read() delivered a frame that write() may answer
  bool unread_ = false;   // a package is decoded whose first frame has not gone out yet
  std::uint32_t stale_pending_ = 0;  // lockstep: stale reads due before that frame (late packages)
  // The last package, converted.
  std::int64_t t0_ns_ = 0;
  std::int64_t t_ns_ = 0;
  std::uint64_t index_ = 0;  // packages since the first, from the timestamp
  std::uint64_t arrival_ns_ = 0;
  std::array<std::int32_t, kUr5eJoints> q_urad_{};
  std::array<std::int32_t, kUr5eJoints> qd_urad_per_s_{};
  std::array<std::int32_t, kUr5eJoints> tcp_pose_{};
  std::int32_t robot_mode_ = 0;
  std::int32_t safety_mode_ = 0;
  std::uint32_t runtime_state_ = 0;
  std::uint64_t digital_inputs_ = 0;
  std::int32_t echo_ = 0;
  // This period's commands.
  std::array<std::int64_t, kUr5eJoints> tau_sum_uNm_{};
  bool enable_ = false;
  std::int32_t counter_ = 0;
  // The OptoForce on the flange (config_.opto_port != 0): its reading at the last package.
  OptoLink opto_{};
  wire::SensorFrame ft_{};
};

}  // namespace haptos::boards::ur5e
