// The sizes and anti-aliasing modes every viewer benchmark runs (issue 7: ≥ 60 fps at 640 × 480
// with anti-aliasing): none, 2 × 2 supersampling, 4× and 2× multisampling, FXAA; at 640 × 480
// and 1280 × 720. Arguments w, h, ss, msaa, fxaa.
#pragma once

#include <benchmark/benchmark.h>

#include <array>

#include "haptos/viz/renderer.hpp"

namespace haptos::viz::bench {

struct AaMode {
  int supersample;
  int multisample;
  int fxaa;
};

inline constexpr int kMsaaSamples = 4;  // llvmpipe's GL_MAX_SAMPLES
inline constexpr std::array<AaMode, 5> kAaModes = {
    {{1, 0, 0}, {2, 0, 0}, {1, kMsaaSamples, 0}, {1, 2, 0}, {1, 0, 1}}};
inline constexpr std::array<std::array<int, 2>, 2> kSizes_px = {{{640, 480}, {1280, 720}}};

inline void sizes_and_modes(benchmark::internal::Benchmark* b) {
  for (const AaMode& m : kAaModes) {
    for (const auto& [w, h] : kSizes_px) b->Args({w, h, m.supersample, m.multisample, m.fxaa});
  }
  b->ArgNames({"w", "h", "ss", "msaa", "fxaa"})->UseRealTime()->Unit(benchmark::kMillisecond);
}

inline RendererOptions renderer_options(const benchmark::State& state) {
  RendererOptions options;
  options.supersample = static_cast<int>(state.range(2));
  options.multisample = static_cast<int>(state.range(3));
  options.fxaa = state.range(4) != 0;
  return options;
}

}  // namespace haptos::viz::bench
