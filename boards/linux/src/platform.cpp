// The Linux platform of haptos-fw (platform.hpp).
#include "haptos/boards/linux/platform.hpp"

#include <sched.h>
#include <signal.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace haptos::boards::linux_platform {
namespace {

constexpr std::uint64_t kNsPerS = 1'000'000'000ULL;

volatile sig_atomic_t g_stop = 0;

void on_stop_signal(int /*signal*/) {
  g_stop = 1;
}

}  // namespace

std::uint64_t monotonic_ns() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * kNsPerS + static_cast<std::uint64_t>(ts.tv_nsec);
}

void sleep_until_ns(std::uint64_t deadline_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / kNsPerS);
  ts.tv_nsec = static_cast<long>(deadline_ns % kNsPerS);
  // EINTR: a stop signal; the loop looks at the flag and finishes its cycle.
  ::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

RealtimeResult setup_realtime(int priority) noexcept {
  RealtimeResult result{};
  sched_param param{};
  param.sched_priority = priority;
  if (::sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
    result.sched_fifo = true;
  }
  const int sched_errno = errno;
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    result.memory_locked = true;
  }
  const int lock_errno = errno;
  if (!result.sched_fifo || !result.memory_locked) {
    // One line, then run anyway: a development machine or a container is not a rig.
    constexpr std::size_t kPart_B = 96;
    char sched_part[kPart_B] = "";
    char lock_part[kPart_B] = "";
    if (!result.sched_fifo) {
      std::snprintf(sched_part, sizeof(sched_part), "SCHED_FIFO %d: %s%s", priority,
                    std::strerror(sched_errno), result.memory_locked ? "" : "; ");
    }
    if (!result.memory_locked) {
      std::snprintf(lock_part, sizeof(lock_part), "mlockall: %s", std::strerror(lock_errno));
    }
    std::fprintf(stderr,
                 "haptos-fw: warning: running without real-time guarantees (%s%s); "
                 "give it CAP_SYS_NICE and CAP_IPC_LOCK on a rig\n",
                 sched_part, lock_part);
  }
  return result;
}

void install_stop_signals() noexcept {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  ::sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking receive or sleep returns at once
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() noexcept {
  return g_stop != 0;
}

void request_stop() noexcept {
  g_stop = 1;
}

void histogram_add(ComputeHistogram& h, std::uint32_t compute_ns) noexcept {
  const std::uint32_t bin = compute_ns / kComputeBin_ns;
  ++h.counts[bin < kComputeBins ? bin : kComputeBins - 1];
  ++h.samples;
  if (compute_ns > h.max_ns) {
    h.max_ns = compute_ns;
  }
}

std::uint32_t histogram_quantile_ns(const ComputeHistogram& h, double quantile) noexcept {
  if (h.samples == 0) {
    return 0;
  }
  if (quantile >= 1.0) {
    return h.max_ns;
  }
  const auto rank = static_cast<std::uint64_t>(quantile * static_cast<double>(h.samples));
  std::uint64_t seen = 0;
  for (std::uint32_t bin = 0; bin < kComputeBins; ++bin) {
    seen += h.counts[bin];
    if (seen > rank) {
      // The last bin holds everything beyond the range: only the maximum bounds it.
      const std::uint32_t edge_ns = (bin + 1) * kComputeBin_ns;
      return edge_ns < h.max_ns && bin + 1 < kComputeBins ? edge_ns : h.max_ns;
    }
  }
  return h.max_ns;
}

}  // namespace haptos::boards::linux_platform
