// DevPortBackend: TRC004 registers by port I/O through /dev/port (see dev_port_backend.hpp).
//
// /dev/port moves bytes (the kernel does inb/outb per byte), so a 16-bit register is accessed low
// byte then high byte at base + offset and base + offset + 1. ROBOT.C uses 16-bit in16/out16; a
// card that latches 16-bit words only on word cycles needs ioperm() + inw/outw instead.
#include "haptos/boards/trc/dev_port_backend.hpp"

#include <fcntl.h>
#include <unistd.h>

#include "haptos/wire/sensor_frame.hpp"
#include "posix_util.hpp"

namespace haptos::boards::trc {
namespace {

constexpr const char* kPortPrivilege = "root or CAP_SYS_RAWIO";
constexpr unsigned kByte_bits = 8;

}  // namespace

DevPortBackend::DevPortBackend(std::uint16_t base, const DeadmanSpec& deadman,
                               const char* path) noexcept
    : base_(base), deadman_(deadman), path_(path) {}

DevPortBackend::~DevPortBackend() {
  close();
}

IoResult DevPortBackend::open() noexcept {
  if (fd_ >= 0) {
    return IoResult::kOk;
  }
  fd_ = ::open(path_, O_RDWR | O_CLOEXEC);
  if (fd_ < 0) {
    detail::set_open_error(error_, path_, errno, kPortPrivilege);
    return IoResult::kError;
  }
  return IoResult::kOk;
}

IoResult DevPortBackend::begin_cycle() noexcept {
  failed_ = false;
  din_ = 0;
  if (deadman_.present && fd_ >= 0) {
    std::uint8_t b = 0;
    if (::pread(fd_, &b, 1, deadman_.io_port) != 1) {
      failed_ = true;
      detail::set_error(error_, "trc: dead-man read at 0x%X failed: %s", deadman_.io_port,
                        std::strerror(errno));
    } else {
      const bool bit = ((b >> deadman_.bit) & 1U) != 0U;
      din_ = (bit != deadman_.active_low) ? wire::kDinDeadmanHeld : 0U;
    }
  }
  return fd_ >= 0 ? IoResult::kOk : IoResult::kError;
}

std::uint16_t DevPortBackend::read16(std::uint8_t offset) noexcept {
  std::uint8_t b[2] = {};
  if (fd_ < 0 || ::pread(fd_, b, sizeof b, base_ + offset) != static_cast<ssize_t>(sizeof b)) {
    failed_ = true;
    detail::set_error(error_, "trc: port read at 0x%X failed", base_ + offset);
    return 0;
  }
  return static_cast<std::uint16_t>(b[0] | (b[1] << kByte_bits));
}

void DevPortBackend::write16(std::uint8_t offset, std::uint16_t value) noexcept {
  const std::uint8_t b[2] = {static_cast<std::uint8_t>(value & 0xFFU),
                             static_cast<std::uint8_t>(value >> kByte_bits)};
  if (fd_ < 0 || ::pwrite(fd_, b, sizeof b, base_ + offset) != static_cast<ssize_t>(sizeof b)) {
    failed_ = true;
    detail::set_error(error_, "trc: port write at 0x%X failed", base_ + offset);
  }
}

IoResult DevPortBackend::end_cycle() noexcept {
  return failed_ ? IoResult::kError : IoResult::kOk;
}

void DevPortBackend::close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void DevPortBackend::aux_inputs(TrcAuxInputs& out) const noexcept {
  out = TrcAuxInputs{};
  out.have_din = deadman_.present;
  out.din = din_;
}

std::uint64_t DevPortBackend::monotonic_ns() const noexcept {
  return detail::monotonic_now_ns();
}

}  // namespace haptos::boards::trc
