// The GLSL 3.30 programs of the renderer and the uniform locations each one uses.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "frame_setup.hpp"
#include "gl_api.hpp"

namespace haptos::viz::gl {

inline constexpr int kMaxLights = kMaxShaderLights;

struct ShadowUniforms {  // shared by the mesh and the ground programs
  GLint on;
  GLint matrix;
  GLint map;
  GLint offset;  // normal offset against self-shadowing, metres
};

struct MeshProgram {
  GLuint id;
  int lights;  // the lights it shades, 1..kMaxLights
  ShadowUniforms shadow;
  GLint view_proj;
  GLint eye_world;
  GLint light_dir;
  GLint light_color;
  GLint ambient_sky;
  GLint ambient_ground;
  GLint model;
  GLint normal_matrix;
  GLint color;
  GLint specular;
  GLint shininess;
  GLint flip_facing;
};

struct GroundProgram {
  GLuint id;
  ShadowUniforms shadow;
  GLint view_proj;
  GLint centre;
  GLint half_extent;
  GLint height;
  GLint cell;
  GLint major_every;
  GLint color;
  GLint line_color;
  GLint px_scale;
  GLint light_base;
  GLint light_key;
  GLint background_top;
  GLint background_bottom;
  GLint viewport_height;
};

struct DepthProgram {
  GLuint id;
  GLint model;
  GLint light_view_proj;
};

struct LineProgram {
  GLuint id;
  GLint view_proj;
  GLint viewport_px;
  GLint width_px;
  GLint color;
};

struct BackgroundProgram {
  GLuint id;
  GLint top;
  GLint bottom;
};

struct DownsampleProgram {
  GLuint id;
  GLint source;
  GLint factor;
};

struct FxaaProgram {
  GLuint id;
  GLint source;
  GLint texel;
};

struct OverlayProgram {  // screen-space quads: text glyphs (atlas coverage) or solid panels
  GLuint id;
  GLint viewport_px;
  GLint atlas;
  GLint color;
  GLint solid;
};

struct Programs {
  std::array<MeshProgram, kMaxLights> mesh;  // mesh[n - 1] shades n lights
  GroundProgram ground;
  DepthProgram depth;
  LineProgram line;
  BackgroundProgram background;
  DownsampleProgram downsample;
  FxaaProgram fxaa;
  OverlayProgram overlay;
};

// The mesh program for a frame with `light_count` lights (none: the one-light program, its light
// given zero colour).
inline const MeshProgram& mesh_program(const Programs& p, std::size_t light_count) {
  return p.mesh[std::clamp<std::size_t>(light_count, 1, p.mesh.size()) - 1];
}

// Compiles and links all programs; throws VizError with the driver's log on failure.
Programs make_programs(const Api& gl);
void delete_programs(const Api& gl, const Programs& programs);

}  // namespace haptos::viz::gl
