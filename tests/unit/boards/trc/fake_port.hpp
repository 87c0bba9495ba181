// A TrcPort for tests: a settable read view, every write recorded in order.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "haptos/boards/trc/registers.hpp"
#include "haptos/boards/trc/trc_port.hpp"

namespace haptos::boards::trc::testing {

class FakePort final : public TrcPort {
 public:
  std::array<std::uint16_t, kTrcWindow_B / kTrcWord_B> regs{};
  std::vector<std::pair<std::uint8_t, std::uint16_t>> writes;
  IoResult next_begin = IoResult::kOk;
  int begins = 0;
  int ends = 0;
  bool closed = false;
  bool lock = true;
  TrcAuxInputs aux{};

  void set(std::uint8_t offset, std::uint16_t v) { regs[offset / kTrcWord_B] = v; }
  [[nodiscard]] std::uint16_t last_write(std::uint8_t offset) const {
    for (auto it = writes.rbegin(); it != writes.rend(); ++it) {
      if (it->first == offset) {
        return it->second;
      }
    }
    return 0xDEAD;
  }

  IoResult open() noexcept override { return IoResult::kOk; }
  IoResult begin_cycle() noexcept override {
    ++begins;
    return next_begin;
  }
  std::uint16_t read16(std::uint8_t offset) noexcept override { return regs[offset / kTrcWord_B]; }
  void write16(std::uint8_t offset, std::uint16_t value) noexcept override {
    writes.emplace_back(offset, value);
  }
  IoResult end_cycle() noexcept override {
    ++ends;
    return IoResult::kOk;
  }
  void close() noexcept override { closed = true; }
  bool io_failed() const noexcept override { return false; }
  bool lockstep() const noexcept override { return lock; }
  void aux_inputs(TrcAuxInputs& out) const noexcept override { out = aux; }
  std::uint64_t monotonic_ns() const noexcept override { return 42; }
  const char* last_error() const noexcept override { return "fake"; }
};

}  // namespace haptos::boards::trc::testing
