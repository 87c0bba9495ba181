// The passes after the scene is drawn: the anti-aliasing resolve into the output target (box
// filter of a supersampled picture, the multisample resolve, or FXAA on an output-size picture)
// and the read-back of the output into an RGB image.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu.hpp"
#include "haptos/viz/image.hpp"
#include "shaders.hpp"

namespace haptos::viz::gl {

// Box-filters the ss × ss supersampled colour of `source` down into `output`, in linear light.
void downsample(const Api& gl, const Programs& programs, GLuint empty_vao,
                const RenderTarget& source, const RenderTarget& output, int ss);

// Averages each pixel's samples of the multisampled `source` into `output`.
void resolve_samples(const Api& gl, const RenderTarget& source, const RenderTarget& output);

// FXAA from the output-size colour of `source` into `output` (source filtered linearly).
void fxaa(const Api& gl, const Programs& programs, GLuint empty_vao, const RenderTarget& source,
          const RenderTarget& output);

// The output's pixels, top row first. `rgba` is the caller's scratch buffer, reused across frames.
Image read_pixels(const Api& gl, const RenderTarget& output, std::vector<std::uint8_t>& rgba);

}  // namespace haptos::viz::gl
