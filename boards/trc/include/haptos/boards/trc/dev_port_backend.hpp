// DevPortBackend: the TRC004 by x86 port I/O through /dev/port (pread/pwrite of 2 bytes at
// base + offset), the card's real access method (trc.md §1; base e.g. 0x2BC = 700, the value in
// Trident's Simulink template). Needs root or CAP_SYS_RAWIO; open() refuses with a clear line
// otherwise. An optional dead-man input is read from another I/O port of the same file.
#pragma once

#include <cstdint>

#include "haptos/boards/trc/spec.hpp"
#include "haptos/boards/trc/trc_port.hpp"

namespace haptos::boards::trc {

inline constexpr const char* kDevPortPath = "/dev/port";
inline constexpr std::size_t kBackendError_chars = 160;

class DevPortBackend final : public TrcPort {
 public:
  // path: the port device (tests pass a path that does not exist to check the refusal).
  DevPortBackend(std::uint16_t base, const DeadmanSpec& deadman,
                 const char* path = kDevPortPath) noexcept;
  ~DevPortBackend();

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] IoResult begin_cycle() noexcept override;
  [[nodiscard]] std::uint16_t read16(std::uint8_t offset) noexcept override;
  void write16(std::uint8_t offset, std::uint16_t value) noexcept override;
  [[nodiscard]] IoResult end_cycle() noexcept override;
  void close() noexcept override;
  [[nodiscard]] bool io_failed() const noexcept override { return failed_; }
  [[nodiscard]] bool lockstep() const noexcept override { return false; }
  void aux_inputs(TrcAuxInputs& out) const noexcept override;
  [[nodiscard]] std::uint64_t monotonic_ns() const noexcept override;
  [[nodiscard]] const char* last_error() const noexcept override { return error_; }

 private:
  std::uint16_t base_;
  DeadmanSpec deadman_;
  const char* path_;
  int fd_ = -1;
  bool failed_ = false;
  std::uint32_t din_ = 0;
  char error_[kBackendError_chars] = {};
};

}  // namespace haptos::boards::trc
