// A TrcPort straight onto a Trc004Emulator (no UDP): the driver's register traffic applied as the
// card would see it, for round-trip tests.
#pragma once

#include "haptos/boards/trc/trc_port.hpp"
#include "haptos/sim/devices/trc/trc004_emulator.hpp"

namespace haptos::sim::devices::trc::testing {

class EmulatorPort final : public boards::trc::TrcPort {
 public:
  explicit EmulatorPort(Trc004Emulator& emulator) : emulator_(emulator) {}

  boards::IoResult open() noexcept override { return boards::IoResult::kOk; }
  boards::IoResult begin_cycle() noexcept override { return boards::IoResult::kOk; }
  std::uint16_t read16(std::uint8_t offset) noexcept override { return emulator_.read16(offset); }
  void write16(std::uint8_t offset, std::uint16_t value) noexcept override {
    emulator_.write16(offset, value);
  }
  boards::IoResult end_cycle() noexcept override {
    wire::PortWriteFrame eoc{};
    eoc.flags = wire::kPortWriteEndOfCycle;
    emulator_.apply(eoc);
    return boards::IoResult::kOk;
  }
  void close() noexcept override {}
  bool io_failed() const noexcept override { return false; }
  bool lockstep() const noexcept override { return true; }
  void aux_inputs(boards::trc::TrcAuxInputs& out) const noexcept override { out = {}; }
  std::uint64_t monotonic_ns() const noexcept override { return 0; }
  const char* last_error() const noexcept override { return ""; }

 private:
  Trc004Emulator& emulator_;
};

}  // namespace haptos::sim::devices::trc::testing
