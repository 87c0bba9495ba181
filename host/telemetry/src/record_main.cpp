// haptos-record: listens on a UDP address and writes every wire frame that decodes into a .htrec
// recording (README.md here). The file appears only when the recording ends (SIGINT, SIGTERM or
// --duration), via a temp file and a rename, so nothing half-written is ever left behind.
#include <signal.h>
#include <time.h>

#include <CLI/CLI.hpp>
#include <array>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/telemetry/recording.hpp"

namespace {

namespace sl = haptos::boards::sim_link;
namespace wire = haptos::wire;

constexpr int kExitUsage = 2;
constexpr int kExitIo = 1;
constexpr std::uint64_t kNsPerS = 1'000'000'000ULL;
constexpr std::uint64_t kProgressPeriod_ns = kNsPerS;     // one progress line a second
constexpr std::uint64_t kPollPeriod_ns = 100'000'000ULL;  // how often the stop flag is looked at

volatile sig_atomic_t g_stop = 0;

void on_stop_signal(int /*signal*/) {
  g_stop = 1;
}

std::uint64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * kNsPerS + static_cast<std::uint64_t>(ts.tv_nsec);
}

void install_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the receive wakes up
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// Frames lost on the link: gaps in each kind's seq.
struct GapCounter {
  std::array<bool, wire::kFrameKindLast + 1> seen{};
  std::array<std::uint32_t, wire::kFrameKindLast + 1> last_seq{};
  std::uint64_t lost = 0;

  void add(const wire::AnyFrame& frame, std::uint32_t seq) {
    const auto k = static_cast<std::size_t>(frame.kind);
    if (seen[k] && seq > last_seq[k] + 1) {
      lost += seq - last_seq[k] - 1;
    }
    seen[k] = true;
    last_seq[k] = seq;
  }
};

std::uint32_t seq_of(const wire::AnyFrame& a) {
  switch (a.kind) {
    case wire::FrameKind::kSensor:
      return a.sensor.seq;
    case wire::FrameKind::kCommand:
      return a.command.seq;
    case wire::FrameKind::kTelemetry:
      return a.telemetry.seq;
    case wire::FrameKind::kEvent:
      return a.event.seq;
    case wire::FrameKind::kControl:
      return a.control.seq;
    case wire::FrameKind::kPortSnapshot:
      return a.port_snapshot.seq;
    case wire::FrameKind::kPortWrite:
      return a.port_write.seq;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "haptos-record: records the wire frames arriving on a UDP address into a .htrec file"};
  std::string listen_url;
  std::string out_path;
  double duration_s = 0.0;
  bool quiet = false;
  app.add_option("--listen", listen_url, "udp://HOST:PORT to bind (port 0: any free port)")
      ->required();
  app.add_option("--out", out_path, "recording file to write (.htrec)")->required();
  app.add_option("--duration", duration_s, "stop after this many seconds (default: until SIGINT)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--quiet", quiet, "no progress line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "haptos-record: %s\n", e.what());
    return kExitUsage;
  }

  sl::UdpAddress address{};
  sl::ErrorText error{};
  if (!sl::parse_udp_url(listen_url.c_str(), true, address, error)) {
    std::fprintf(stderr, "haptos-record: --listen: %s\n", error.c_str());
    return kExitUsage;
  }
  sl::UdpSocket sock{};
  if (sl::udp_bind(sock, address) != sl::UdpResult::kOk) {
    std::fprintf(stderr, "haptos-record: %s\n", sock.error.c_str());
    return kExitIo;
  }
  install_signals();
  try {
    haptos::telemetry::RecordingWriter writer(out_path);
    std::fprintf(stderr, "haptos-record: listening on udp://%s:%u, writing %s\n",
                 address.host.data(), static_cast<unsigned>(sock.local.port), out_path.c_str());
    GapCounter gaps;
    std::uint64_t rejected = 0;
    const std::uint64_t start_ns = monotonic_ns();
    const std::uint64_t end_ns =
        duration_s > 0.0 ? start_ns + static_cast<std::uint64_t>(duration_s * kNsPerS) : 0;
    std::uint64_t last_progress_ns = start_ns;
    std::uint64_t frames_at_progress = 0;
    std::array<std::uint8_t, sl::kRecvBuffer_B> buf{};
    while (g_stop == 0 && (end_ns == 0 || monotonic_ns() < end_ns)) {
      wire::AnyFrame frame{};
      const sl::FrameRecv r =
          sl::recv_any_frame_bytes(sock, kPollPeriod_ns, buf.data(), buf.size(), frame);
      const std::uint64_t now_ns = monotonic_ns();
      if (r.io == sl::UdpResult::kError) {
        std::fprintf(stderr, "haptos-record: %s\n", sock.error.c_str());
        break;
      }
      if (r.io == sl::UdpResult::kOk) {
        if (r.decode == wire::DecodeReason::kOk && writer.append(now_ns, buf.data(), r.n_B)) {
          gaps.add(frame, seq_of(frame));
        } else {
          ++rejected;
        }
      }
      if (!quiet && now_ns - last_progress_ns >= kProgressPeriod_ns) {
        const double rate = static_cast<double>(writer.frames() - frames_at_progress) *
                            static_cast<double>(kNsPerS) /
                            static_cast<double>(now_ns - last_progress_ns);
        std::fprintf(
            stderr, "haptos-record: %llu frames, %.1f frames/s, %llu lost, %llu rejected\n",
            static_cast<unsigned long long>(writer.frames()), rate,
            static_cast<unsigned long long>(gaps.lost), static_cast<unsigned long long>(rejected));
        frames_at_progress = writer.frames();
        last_progress_ns = now_ns;
      }
    }
    writer.commit();
    std::fprintf(stderr, "haptos-record: wrote %s: %llu frames, %llu lost, %llu rejected\n",
                 out_path.c_str(), static_cast<unsigned long long>(writer.frames()),
                 static_cast<unsigned long long>(gaps.lost),
                 static_cast<unsigned long long>(rejected));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptos-record: %s\n", e.what());
    sl::udp_close(sock);
    return kExitIo;
  }
  sl::udp_close(sock);
  return 0;
}
