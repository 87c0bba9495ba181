// DevMemBackend: the TRC register window memory-mapped from /dev/mem at a page-aligned physical
// base (DESIGN §4 "memory-mapped /dev/mem at a configured base"), accessed as volatile 16-bit
// words. For a TRC006 behind a bridge that decodes the window into memory space; the ISA card
// itself is port I/O (DevPortBackend).
#pragma once

#include <cstdint>

#include "haptos/boards/trc/dev_port_backend.hpp"
#include "haptos/boards/trc/trc_port.hpp"

namespace haptos::boards::trc {

inline constexpr const char* kDevMemPath = "/dev/mem";

class DevMemBackend final : public TrcPort {
 public:
  DevMemBackend(std::uint64_t phys_base, const char* path = kDevMemPath) noexcept;
  ~DevMemBackend();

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
  std::uint64_t phys_base_;
  const char* path_;
  int fd_ = -1;
  volatile std::uint16_t* window_ = nullptr;
  bool failed_ = false;
  char error_[kBackendError_chars] = {};
};

}  // namespace haptos::boards::trc
