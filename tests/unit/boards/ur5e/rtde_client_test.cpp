// rtde_receive_newest over a socketpair (rtde_client.hpp): the robot owns the clock, so a data
// package is late when a newer one has already arrived by the time it is read. The feeder holds
// packages back with wall-clock delays, but the verdict (which package is the newest, how many
// were passed over) depends only on what arrived together, checked through the packages'
// `timestamp` field.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "haptos/boards/ur5e/rtde_client.hpp"

namespace ur = haptos::boards::ur5e;
using ur::ClientResult;

namespace {

constexpr std::uint8_t kRecipeId = 1;
constexpr double kPeriod_s = 0.002;    // rtde.md §5: 500 Hz
constexpr int kWait_ms = 1000;         // far beyond every hold below
constexpr int kHold_ms = 10;           // five robot periods
constexpr std::size_t kPartial_B = 10;  // a package cut inside its timestamp

// A data package of the recipe (timestamp) at t_s.
std::vector<std::uint8_t> data_package(double t_s) {
  ur::PackageBuffer b{};
  ur::PackageWriter w = ur::begin_data_package(b, kRecipeId);
  ur::put_u64(w, std::bit_cast<std::uint64_t>(t_s));
  const std::size_t n = ur::finish_package(w);
  return {b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n)};
}

std::vector<std::uint8_t> text_package() {
  ur::PackageBuffer b{};
  const std::size_t n = ur::encode_text_message(b, "busy", "test", ur::MessageLevel::kInfo);
  return {b.begin(), b.begin() + static_cast<std::ptrdiff_t>(n)};
}

double timestamp_of(const ur::PackageView& p) {
  return std::bit_cast<double>(ur::load_u64(p.payload + 1));
}

class NewestPackage : public ::testing::Test {
 protected:
  void SetUp() override {
    int sv[2] = {-1, -1};
    ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
    client_.fd = sv[0];
    feeder_ = sv[1];
  }
  void TearDown() override {
    ur::rtde_close(client_);
    ::close(feeder_);
  }
  void feed(const std::vector<std::vector<std::uint8_t>>& packages, std::size_t cut_B = 0) {
    std::vector<std::uint8_t> bytes;
    for (const auto& p : packages) {
      bytes.insert(bytes.end(), p.begin(), p.end());
    }
    const std::size_t n = cut_B == 0 ? bytes.size() : cut_B;
    ASSERT_EQ(::write(feeder_, bytes.data(), n), static_cast<ssize_t>(n));
  }
  ur::RtdeClient client_{};
  int feeder_ = -1;
};

TEST_F(NewestPackage, OnePackageOnTimeIsNotLate) {
  feed({data_package(1.0)});
  ur::PackageView p{};
  std::uint32_t superseded = 7;
  ASSERT_EQ(ur::rtde_receive_newest(client_, kWait_ms, p, superseded), ClientResult::kOk);
  EXPECT_EQ(superseded, 0U);
  EXPECT_DOUBLE_EQ(timestamp_of(p), 1.0);
}

TEST_F(NewestPackage, NothingWithinTheTimeoutIsATimeout) {
  ur::PackageView p{};
  std::uint32_t superseded = 7;
  EXPECT_EQ(ur::rtde_receive_newest(client_, 1, p, superseded), ClientResult::kTimeout);
  EXPECT_EQ(superseded, 0U);
}

// Three packages held back 10 ms arrive in one write: the first two are late, the third is used.
TEST_F(NewestPackage, PackagesHeldBackAndSentTogetherAreLate) {
  feed({data_package(1.0)});
  ur::PackageView p{};
  std::uint32_t superseded = 0;
  ASSERT_EQ(ur::rtde_receive_newest(client_, kWait_ms, p, superseded), ClientResult::kOk);
  std::thread feeder([this] {
    std::this_thread::sleep_for(std::chrono::milliseconds(kHold_ms));
    feed({data_package(1.0 + kPeriod_s), data_package(1.0 + 2 * kPeriod_s),
          data_package(1.0 + 3 * kPeriod_s)});
  });
  const ClientResult r = ur::rtde_receive_newest(client_, kWait_ms, p, superseded);
  feeder.join();
  ASSERT_EQ(r, ClientResult::kOk);
  EXPECT_EQ(superseded, 2U);
  EXPECT_DOUBLE_EQ(timestamp_of(p), 1.0 + 3 * kPeriod_s);
}

// A text message between two data packages is recorded and skipped; it is not a data package.
TEST_F(NewestPackage, TextMessagesAreSkippedAndNotCounted) {
  const std::uint64_t seen = client_.messages_seen;
  feed({data_package(2.0), text_package(), data_package(2.0 + kPeriod_s), text_package()});
  ur::PackageView p{};
  std::uint32_t superseded = 0;
  ASSERT_EQ(ur::rtde_receive_newest(client_, kWait_ms, p, superseded), ClientResult::kOk);
  EXPECT_EQ(superseded, 1U);
  EXPECT_DOUBLE_EQ(timestamp_of(p), 2.0 + kPeriod_s);
  EXPECT_EQ(client_.messages_seen, seen + 2U);
}

// Half of the next package has arrived: it supersedes nothing yet, and the view of the whole one
// stays intact; once the rest comes it is read normally.
TEST_F(NewestPackage, APartialNextPackageDoesNotSupersede) {
  const std::vector<std::uint8_t> first = data_package(3.0);
  const std::vector<std::uint8_t> second = data_package(3.0 + kPeriod_s);
  feed({first, second}, first.size() + kPartial_B);
  ur::PackageView p{};
  std::uint32_t superseded = 0;
  ASSERT_EQ(ur::rtde_receive_newest(client_, kWait_ms, p, superseded), ClientResult::kOk);
  EXPECT_EQ(superseded, 0U);
  EXPECT_DOUBLE_EQ(timestamp_of(p), 3.0);
  const std::size_t rest = second.size() - kPartial_B;
  ASSERT_EQ(::write(feeder_, second.data() + kPartial_B, rest), static_cast<ssize_t>(rest));
  ASSERT_EQ(ur::rtde_receive_newest(client_, kWait_ms, p, superseded), ClientResult::kOk);
  EXPECT_EQ(superseded, 0U);
  EXPECT_DOUBLE_EQ(timestamp_of(p), 3.0 + kPeriod_s);
}

}  // namespace
