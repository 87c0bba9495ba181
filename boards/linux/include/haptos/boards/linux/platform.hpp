// The Linux platform of the firmware process (brief item 5): monotonic clock, absolute-deadline
// sleeps, real-time scheduling and memory locking when permitted, and the stop signals.
//
// Real time: the loop sleeps with clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) to the next
// deadline, so jitter does not accumulate. Lockstep: no sleep at all; the board's read() paces
// the loop. SIGINT/SIGTERM only set a flag: the loop finishes its cycle and stops safely.
#pragma once

#include <cstdint>

namespace haptos::boards::linux_platform {

inline constexpr int kDefaultRtPriority = 80;  // SCHED_FIFO priority (1..99)
inline constexpr int kMinRtPriority = 1;
inline constexpr int kMaxRtPriority = 99;

// CLOCK_MONOTONIC in ns.
[[nodiscard]] std::uint64_t monotonic_ns() noexcept;

// Sleeps until the monotonic clock reaches deadline_ns (returns at once if it has passed, early
// when a signal arrives).
void sleep_until_ns(std::uint64_t deadline_ns) noexcept;

// What real-time setup achieved.
struct RealtimeResult {
  bool sched_fifo = false;     // SCHED_FIFO at the requested priority
  bool memory_locked = false;  // mlockall(MCL_CURRENT | MCL_FUTURE)
};

// Tries SCHED_FIFO at `priority` and mlockall. When one is not permitted it prints one warning
// line on stderr ("haptos-fw: warning: ...") and the process continues without it.
RealtimeResult setup_realtime(int priority) noexcept;

// Installs SIGINT/SIGTERM handlers (without SA_RESTART, so a blocking receive returns) that set
// the stop flag.
void install_stop_signals() noexcept;
[[nodiscard]] bool stop_requested() noexcept;
// For tests and for --duration: request the stop as a signal would.
void request_stop() noexcept;

// The compute-time distribution of servo_step without allocating on the cycle: fixed bins of
// kComputeBin_ns up to kComputeBins * kComputeBin_ns (1 ms, four periods at the top rate); longer
// times land in the last bin, the maximum is kept exactly.
inline constexpr std::uint32_t kComputeBin_ns = 50;
inline constexpr std::uint32_t kComputeBins = 20'000;

struct ComputeHistogram {
  std::uint32_t counts[kComputeBins] = {};
  std::uint64_t samples = 0;
  std::uint32_t max_ns = 0;
};

void histogram_add(ComputeHistogram& h, std::uint32_t compute_ns) noexcept;
// The upper edge of the bin holding the given quantile (0..1), in ns; the exact maximum for 1.
[[nodiscard]] std::uint32_t histogram_quantile_ns(const ComputeHistogram& h,
                                                  double quantile) noexcept;

}  // namespace haptos::boards::linux_platform
