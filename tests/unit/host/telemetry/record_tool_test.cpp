// haptos-record end to end: a child process listening on the loopback, frames with one seq gap
// and one garbage datagram, SIGINT → the recording appears (and no temp file), holding exactly
// the frames that decode, and the final line counts the gap and the rejected datagram.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/telemetry/recording.hpp"
#include "haptos/wire/telemetry_frame.hpp"

extern char** environ;

namespace haptos::telemetry {
namespace {

namespace sl = boards::sim_link;
namespace fs = std::filesystem;

constexpr int kPoll_ms = 10;
constexpr int kStartWait_ms = 10'000;  // generous: a loaded 2-core machine

void pause_ms(int ms) {
  const timespec t{0, ms * 1'000'000L};
  nanosleep(&t, nullptr);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint16_t free_port() {
  sl::UdpSocket sock{};
  sl::UdpAddress any{};
  sl::ErrorText error{};
  EXPECT_TRUE(sl::parse_host_port("127.0.0.1:0", true, any, error));
  EXPECT_EQ(sl::udp_bind(sock, any), sl::UdpResult::kOk);
  const std::uint16_t port = sock.local.port;
  sl::udp_close(sock);
  return port;
}

TEST(RecordTool, RecordsUntilSigint) {
  const std::uint16_t port = free_port();
  const std::string url = "udp://127.0.0.1:" + std::to_string(port);
  const fs::path out = fs::path(::testing::TempDir()) / "record_tool.htrec";
  fs::remove(out);
  const std::string err_path = (fs::path(::testing::TempDir()) / "record_tool.err").string();
  const int err_fd = ::open(err_path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
  ASSERT_GE(err_fd, 0);
  std::vector<std::string> args = {HAPTOS_RECORD_PATH, "--listen", url, "--out",
                                   out.string(),       "--quiet"};
  std::vector<char*> argv;
  for (std::string& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, HAPTOS_RECORD_PATH, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  ::close(err_fd);

  for (int waited = 0; slurp(err_path).find("listening on") == std::string::npos;
       waited += kPoll_ms) {
    ASSERT_LT(waited, kStartWait_ms) << slurp(err_path);
    pause_ms(kPoll_ms);
  }
  sl::UdpSocket sender{};
  sl::UdpAddress address{};
  sl::ErrorText error{};
  ASSERT_TRUE(sl::parse_udp_url(url.c_str(), false, address, error));
  ASSERT_EQ(sl::udp_connect(sender, address), sl::UdpResult::kOk);
  for (const std::uint32_t seq : {1U, 2U, 4U, 5U, 6U}) {  // seq 3 is lost on the way
    wire::TelemetryFrame t{};
    t.seq = seq;
    t.cycle = seq;
    ASSERT_EQ(sl::send_frame(sender, t), sl::UdpResult::kOk);
  }
  const std::uint8_t garbage[5] = {0x48, 0x54, 0, 0, 0};
  ASSERT_EQ(sl::udp_send(sender, garbage, sizeof(garbage)), sl::UdpResult::kOk);
  sl::udp_close(sender);
  pause_ms(100);  // let the recorder take them before the signal
  EXPECT_FALSE(fs::exists(out)) << "nothing before the recording ends";

  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(err_path);
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
  const std::vector<RecordedFrame> frames = read_recording(out);
  ASSERT_EQ(frames.size(), 5U);
  EXPECT_EQ(frames[2].frame.telemetry.seq, 4U);
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_GE(frames[i].t_rx_ns, frames[i - 1].t_rx_ns) << "receive times are monotonic";
  }
  EXPECT_NE(slurp(err_path).find(": 5 frames, 1 lost, 1 rejected"), std::string::npos)
      << slurp(err_path);
  fs::remove(err_path);
  fs::remove(out);
}

}  // namespace
}  // namespace haptos::telemetry
