// A scripted RTDE controller for the board's tests: it answers the setup requests from a policy
// (version, types to return) and then streams the data packages the test asks for, so that
// missed, late and corrupted packages can be produced exactly.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "haptos/boards/ur5e/rtde_codec.hpp"

namespace haptos::boards::ur5e::testing {

struct FakePolicy {
  ControllerVersion version{5, 23, 0, 0};
  bool accept_protocol = true;
  std::map<std::string, VarType> type_override;  // names answered with this type
};

// One state sample the fake streams (in the board's output recipe).
struct FakeSample {
  double t_s = 100.0;
  std::array<double, 6> q_rad{};
  std::array<double, 6> qd_rad_per_s{};
  std::int32_t robot_mode = 7;   // RUNNING
  std::int32_t safety_mode = 1;  // NORMAL
  std::uint32_t runtime_state = 2;  // PLAYING
  std::uint64_t digital_inputs = 1;  // DI0: dead-man held
  std::int32_t echo = 0;
};

class FakeController {
 public:
  explicit FakeController(FakePolicy policy);
  ~FakeController();
  FakeController(const FakeController&) = delete;
  FakeController& operator=(const FakeController&) = delete;

  [[nodiscard]] std::uint16_t port() const { return port_; }
  // Waits (up to 5 s) until the client sent S and the fake answered; false otherwise.
  bool wait_started();
  // Sends one data package of the negotiated output recipe.
  void send(const FakeSample& s);
  // Sends the packages in one write: they arrive together (a held-back burst).
  void send_burst(const std::vector<FakeSample>& samples);
  // Input packages received so far (their payloads after the recipe id).
  [[nodiscard]] std::vector<std::vector<std::uint8_t>> inputs();
  [[nodiscard]] std::vector<std::string> input_names() const { return input_names_; }

 private:
  void serve();
  [[nodiscard]] std::vector<std::uint8_t> encode(const FakeSample& s) const;
  bool read_package(std::vector<std::uint8_t>& out, int timeout_ms);

  FakePolicy policy_;
  int listen_fd_ = -1;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::thread thread_;
  std::atomic<bool> started_{false};
  std::atomic<bool> stop_{false};
  std::vector<std::string> output_names_;
  std::vector<VarType> output_types_;
  std::vector<std::string> input_names_;
  std::vector<std::vector<std::uint8_t>> inputs_;
  std::vector<std::uint8_t> rx_;
  std::mutex mutex_;
};

}  // namespace haptos::boards::ur5e::testing
