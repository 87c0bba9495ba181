// Scene → pixels: draws any Scene offscreen with OSMesa (OpenGL 3.3 core, llvmpipe) into an RGB
// image. The output depends only on the scene and the size (no clocks, no randomness), so a scene
// renders to the same pixels every time on the same machine.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "haptos/viz/image.hpp"
#include "haptos/viz/scene.hpp"
#include "haptos/viz/text.hpp"

namespace haptos::viz {

// Anti-aliasing comes in one of three kinds.
//  Supersampling draws the scene at `supersample` times the output size in each direction and
//  box-filters it down in linear light: edges, thin lines and shading are all averaged over
//  supersample² samples. The quality for pictures and snapshots; it multiplies the shading work
//  by supersample², which a software rasteriser feels (2 is the default).
//  Multisampling (`multisample` samples a pixel) resolves only where triangles cut a pixel and
//  shades each pixel once: smooth outlines for about half the frame rate of none on llvmpipe.
//  FXAA (`fxaa`) draws the picture once at the output size and blends along the edges a luma
//  filter finds (one post pass): about 1.5× the CPU of a frame without anti-aliasing against
//  1.9× for multisampling on llvmpipe (measured), the choice for live views and videos; edges a
//  little softer and less exact than 4× multisampling.
struct RendererOptions {
  int supersample = 2;       // 1..kMaxSupersample; 1 is off
  int multisample = 0;       // 0 (off) or 2..the driver's GL_MAX_SAMPLES (4 on llvmpipe); only with
                             // supersample = 1
  bool fxaa = false;         // only with supersample = 1 and multisample = 0
  int shadow_map_px = 1024;  // at most; about the drawn picture's side (shadow_map_side_px)
  std::filesystem::path font_path = kDejaVuSansPath;
};

inline constexpr int kMaxSupersample = 4;
inline constexpr int kMaxImageSide_px = 4096;

struct RendererInfo {
  std::string gl_version;   // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string gl_renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
};

// Owns an OpenGL context and the GPU resources made in it (as MuJoCo's mjrContext does), hence a
// class with a lifetime rather than a plain struct. One renderer draws from one thread at a time.
class Renderer {
 public:
  // Throws VizError naming what is missing (OSMesa's core profile, an entry point, the font) or
  // what is wrong with the options.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the scene into a width × height image. Throws VizError on a size outside
  // [1, kMaxImageSide_px] or a malformed mesh.
  Image render(const Scene& scene, int width_px, int height_px);

  const RendererInfo& info() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace haptos::viz
