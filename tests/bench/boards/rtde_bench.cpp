// The RTDE round trip in lockstep over loopback TCP: Ur5eBoard (boards/ur5e) against the emulated
// UR5e controller (sim/devices/rtde) on another thread. One iteration = one robot cycle: the data
// package in, two 1 kHz firmware sub-cycles (read + write, no servo compute), the input package
// out, and the controller's step of the plant (2 ms simulated) before the next package.
// BM_Ur5eControllerStep times the controller's step alone, so the transport's share is the
// difference. BM_DecodeBoardPackage is the board's own share per package: framing, recipe check and
// the integer conversion of 19 doubles and 5 integers.
#include <benchmark/benchmark.h>

#include <atomic>
#include <thread>

#include "haptos/boards/ur5e/ieee754.hpp"
#include "haptos/boards/ur5e/ur5e_board.hpp"
#include "haptos/devices/rtde/rtde_server.hpp"

namespace {

namespace rt = haptos::sim::devices::rtde;
namespace ur = haptos::boards::ur5e;
namespace wire = haptos::wire;

void BM_RtdeLockstepRoundTrip(benchmark::State& state) {
  rt::ServerOptions options{.port = 0};
  options.lockstep = true;
  rt::RtdeServer server(options, rt::make_controller(HAPTOS_MODELS_DIR, {}));
  std::atomic<bool> stop{false};
  std::thread thread([&] { server.run(stop); });
  ur::Ur5eBoardConfig config{};
  config.ipv4 = 0x7F000001;
  config.port = server.port();
  config.lockstep = true;
  config.rate_Hz = 1000;
  ur::Ur5eBoard board(config);
  if (board.open() != haptos::boards::IoResult::kOk) {
    state.SkipWithError(board.last_error());
  } else {
    wire::SensorFrame f{};
    wire::CommandFrame c{};
    c.n_joints = 6;
    for (auto _ : state) {
      for (int k = 0; k < 2; ++k) {
        benchmark::DoNotOptimize(board.read(f));
        benchmark::DoNotOptimize(board.write(c));
      }
    }
    state.counters["packages"] = static_cast<double>(board.stats().packages);
    board.close();
  }
  stop = true;
  thread.join();
}
BENCHMARK(BM_RtdeLockstepRoundTrip)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

void BM_Ur5eControllerStep(benchmark::State& state) {
  rt::Ur5eController c = rt::make_controller(HAPTOS_MODELS_DIR, {});
  for (auto _ : state) {
    rt::controller_step(c);
  }
}
BENCHMARK(BM_Ur5eControllerStep)->Unit(benchmark::kMicrosecond);

void BM_DecodeBoardPackage(benchmark::State& state) {
  ur::Recipe r{};
  r.id = 1;
  r.count = ur::kOutputFieldCount;
  r.types = {ur::VarType::kDouble, ur::VarType::kVector6d, ur::VarType::kVector6d,
             ur::VarType::kVector6d, ur::VarType::kInt32, ur::VarType::kInt32,
             ur::VarType::kUint32, ur::VarType::kUint64, ur::VarType::kInt32};
  ur::PackageBuffer b{};
  ur::PackageWriter w = ur::begin_data_package(b, 1);
  ur::put_u64(w, ur::binary64_from_scaled(100'002'000'000, ur::kNanoPerUnit));
  for (int i = 0; i < 18; ++i) {
    ur::put_u64(w, ur::binary64_from_scaled(-1'570'796 + 1000 * i, ur::kMicroPerUnit));
  }
  ur::put_i32(w, 7);
  ur::put_i32(w, 1);
  ur::put_u32(w, 2);
  ur::put_u64(w, 1);
  ur::put_i32(w, 42);
  const std::size_t n = ur::finish_package(w);
  for (auto _ : state) {
    ur::PackageView v{};
    benchmark::DoNotOptimize(ur::frame_package(b.data(), n, v));
    std::size_t index = 0;
    benchmark::DoNotOptimize(ur::decode_data_package(v, &r, 1, index));
    const ur::DataReader d{&v, &r};
    std::int64_t t_ns = 0;
    std::int64_t mode = 0;
    std::int32_t q[6] = {};
    benchmark::DoNotOptimize(ur::read_scaled64(d, ur::kOutTimestamp, ur::kNanoPerUnit, t_ns));
    for (std::size_t f = ur::kOutActualQ; f <= ur::kOutActualTcpPose; ++f) {
      benchmark::DoNotOptimize(ur::read_scaled(d, f, ur::kMicroPerUnit, q, 6));
    }
    for (std::size_t f = ur::kOutRobotMode; f <= ur::kOutEcho; ++f) {
      benchmark::DoNotOptimize(ur::read_integer(d, f, mode));
    }
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_DecodeBoardPackage)->Unit(benchmark::kNanosecond);

}  // namespace
