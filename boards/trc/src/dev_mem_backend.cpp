// DevMemBackend: the TRC window mmap'ed from /dev/mem (see dev_mem_backend.hpp).
#include "haptos/boards/trc/dev_mem_backend.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include "haptos/boards/trc/registers.hpp"
#include "haptos/boards/trc/spec.hpp"
#include "posix_util.hpp"

namespace haptos::boards::trc {
namespace {

constexpr const char* kMemPrivilege = "root or CAP_SYS_RAWIO";

}  // namespace

DevMemBackend::DevMemBackend(std::uint64_t phys_base, const char* path) noexcept
    : phys_base_(phys_base), path_(path) {}

DevMemBackend::~DevMemBackend() {
  close();
}

IoResult DevMemBackend::open() noexcept {
  if (window_ != nullptr) {
    return IoResult::kOk;
  }
  if (phys_base_ % kPageSize_B != 0U) {
    detail::set_error(error_, "trc: /dev/mem base 0x%llX is not page aligned",
                      static_cast<unsigned long long>(phys_base_));
    return IoResult::kError;
  }
  fd_ = ::open(path_, O_RDWR | O_SYNC | O_CLOEXEC);
  if (fd_ < 0) {
    detail::set_open_error(error_, path_, errno, kMemPrivilege);
    return IoResult::kError;
  }
  void* p = ::mmap(nullptr, kPageSize_B, PROT_READ | PROT_WRITE, MAP_SHARED, fd_,
                   static_cast<off_t>(phys_base_));
  if (p == MAP_FAILED) {
    detail::set_error(error_, "trc: cannot map %s at 0x%llX: %s", path_,
                      static_cast<unsigned long long>(phys_base_), std::strerror(errno));
    ::close(fd_);
    fd_ = -1;
    return IoResult::kError;
  }
  window_ = static_cast<volatile std::uint16_t*>(p);
  return IoResult::kOk;
}

IoResult DevMemBackend::begin_cycle() noexcept {
  failed_ = window_ == nullptr;
  return failed_ ? IoResult::kError : IoResult::kOk;
}

std::uint16_t DevMemBackend::read16(std::uint8_t offset) noexcept {
  if (window_ == nullptr || offset >= kTrcWindow_B) {
    failed_ = true;
    return 0;
  }
  return window_[offset / kTrcWord_B];
}

void DevMemBackend::write16(std::uint8_t offset, std::uint16_t value) noexcept {
  if (window_ == nullptr || offset >= kTrcWindow_B) {
    failed_ = true;
    return;
  }
  window_[offset / kTrcWord_B] = value;
}

IoResult DevMemBackend::end_cycle() noexcept {
  return failed_ ? IoResult::kError : IoResult::kOk;
}

void DevMemBackend::close() noexcept {
  if (window_ != nullptr) {
    ::munmap(const_cast<std::uint16_t*>(window_), kPageSize_B);
    window_ = nullptr;
  }
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void DevMemBackend::aux_inputs(TrcAuxInputs& out) const noexcept {
  out = TrcAuxInputs{};
}

std::uint64_t DevMemBackend::monotonic_ns() const noexcept {
  return detail::monotonic_now_ns();
}

}  // namespace haptos::boards::trc
