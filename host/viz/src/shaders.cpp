#include "shaders.hpp"

#include <string>
#include <vector>

#include "haptos/viz/error.hpp"

namespace haptos::viz::gl {
namespace {

constexpr const char* kVersion = "#version 330 core\n";

// Colour handling shared by every program: scene colours are sRGB; lighting and filtering happen
// in linear light. Gamma 2 (square, square root) stands in for the sRGB curve: within 0.03 of it
// everywhere, and a fraction of the cost of pow() on a software rasteriser.
constexpr const char* kColour = R"(
vec3 to_linear(vec3 c) { return c * c; }
vec3 to_srgb(vec3 c) { return sqrt(clamp(c, 0.0, 1.0)); }
)";

// The shadow map of light 0 (the renderer puts the shadow-casting light first), sampled once with
// bilinear comparison: a 2 × 2-texel percentage-closer filter, the softening a software rasteriser
// affords (each further lookup costs as much as the rest of the ground's shading). The map's
// border is at the far plane, so whatever lies outside it is lit.
constexpr const char* kShadow = R"(
uniform bool u_shadow_on;
uniform mat4 u_shadow_matrix;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_offset;

float shadow_visibility(vec3 p_world, vec3 n) {
  if (!u_shadow_on) return 1.0;
  vec3 s = (u_shadow_matrix * vec4(p_world + n * u_shadow_offset, 1.0)).xyz;
  return textureLod(u_shadow_map, vec3(s.xy, min(s.z, 1.0)), 0.0);
}
)";

// Blinn-Phong with a hemisphere ambient; kLights lights (declared ahead of this: one program per
// light count, so a scene with three lights does not pay a fourth light's specular power per
// pixel), light 0 possibly shadowed.
constexpr const char* kLighting = R"(
uniform vec3 u_eye_world;
uniform vec3 u_light_dir[kLights];
uniform vec3 u_light_color[kLights];
uniform vec3 u_ambient_sky;
uniform vec3 u_ambient_ground;

vec3 shade(vec3 albedo, float specular, float shininess, vec3 p_world, vec3 n) {
  vec3 v = normalize(u_eye_world - p_world);
  vec3 c = albedo * mix(u_ambient_ground, u_ambient_sky, 0.5 + 0.5 * n.z);
  float visible = shadow_visibility(p_world, n);
  // A constant trip count, so that the loop unrolls and the light uniforms are read directly (an
  // index only known at run time makes a software rasteriser gather them per pixel, which
  // doubled the cost of a frame).
  for (int i = 0; i < kLights; ++i) {
    vec3 l = -u_light_dir[i];
    float n_dot_l = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    float highlight = n_dot_l > 0.0 ? specular * pow(max(dot(n, h), 0.0), shininess) : 0.0;
    c += u_light_color[i] * (albedo * n_dot_l + vec3(highlight)) * (i == 0 ? visible : 1.0);
  }
  return to_srgb(c);
}
)";

constexpr const char* kMeshVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
out vec3 v_position_world;
out vec3 v_normal_world;
void main() {
  vec4 p = u_model * vec4(a_position, 1.0);
  v_position_world = p.xyz;
  v_normal_world = u_normal_matrix * a_normal;
  gl_Position = u_view_proj * p;
}
)";

constexpr const char* kMeshFragment = R"(
in vec3 v_position_world;
in vec3 v_normal_world;
uniform vec4 u_color;  // linear RGB and alpha
uniform float u_specular;
uniform float u_shininess;
uniform bool u_flip_facing;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal_world);
  // Both sides are lit: the back of an open surface patch faces the other way.
  if (gl_FrontFacing == u_flip_facing) n = -n;
  o_color = vec4(shade(u_color.rgb, u_specular, u_shininess, v_position_world, n), u_color.a);
}
)";

// The ground is one quad spanning centre ± half extent, made from the vertex index.
constexpr const char* kGroundVertex = R"(
uniform vec2 u_centre;
uniform float u_half_extent;
uniform float u_height;
uniform mat4 u_view_proj;
out vec3 v_position_world;
void main() {
  const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));
  v_position_world = vec3(u_centre + u_half_extent * corners[gl_VertexID], u_height);
  gl_Position = u_view_proj * vec4(v_position_world, 1.0);
}
)";

// Grid lines are drawn by distance to the nearest line in pixels, so they keep their width on
// screen at any distance, and fade where the cells get smaller than a few pixels. Both grids come
// from one derivative: the major cells are u_major_every minor ones, so their coordinate and its
// pixel rate are the minor ones scaled (one fwidth and one reciprocal a pixel instead of two
// each; the ground is most of the picture, and its shader was the largest share of a frame on
// llvmpipe, measured). A line covers a pixel by its nearer axis (max of the two axes' coverage
// is the coverage of the smaller distance). The ground is flat and matte, so its lighting is two
// constants from the CPU: what every point gets (ambient and the unshadowed lights) and what
// light 0 adds where it is not in shadow. Its rim fades into the background gradient, computed
// here, so the ground is opaque and the background is drawn only where nothing else is.
constexpr const char* kGroundFragment = R"(
in vec3 v_position_world;
uniform vec2 u_centre;
uniform float u_half_extent;
uniform float u_cell;
uniform float u_major_every;
uniform vec4 u_color;       // linear
uniform vec4 u_line_color;  // linear
uniform float u_px_scale;
uniform vec3 u_light_base;
uniform vec3 u_light_key;
uniform vec4 u_background_top;     // sRGB
uniform vec4 u_background_bottom;  // sRGB
uniform float u_viewport_height_px;
out vec4 o_color;

// Coverage of the line nearest to coord (in cells), half_width_px wide each side, given the
// pixels a cell spans (px_per_cell), faded out as the cells get dense (cells_per_px).
float grid(vec2 coord, vec2 px_per_cell, float cells_per_px, float half_width_px) {
  vec2 distance_px = abs(fract(coord - 0.5) - 0.5) * px_per_cell;
  float cover = clamp(half_width_px + 0.5 - min(distance_px.x, distance_px.y), 0.0, 1.0);
  return cover * (1.0 - smoothstep(0.12, 0.3, cells_per_px));
}

void main() {
  vec2 p = v_position_world.xy;
  vec2 coord = p / u_cell;
  vec2 per_px = max(fwidth(coord), vec2(1e-6));
  vec2 px_per_cell = 1.0 / per_px;
  float dense = max(per_px.x, per_px.y);
  float minor = grid(coord, px_per_cell, dense, 0.5 * u_px_scale);
  float major = grid(coord / u_major_every, px_per_cell * u_major_every, dense / u_major_every,
                     0.8 * u_px_scale);
  vec3 albedo = mix(u_color.rgb, u_line_color.rgb, max(0.35 * minor, 0.8 * major));
  float visible = shadow_visibility(v_position_world, vec3(0.0, 0.0, 1.0));
  vec3 c = to_srgb(albedo * (u_light_base + u_light_key * visible));
  float fade = 1.0 - smoothstep(0.55 * u_half_extent, u_half_extent, length(p - u_centre));
  vec3 background = mix(u_background_bottom.rgb, u_background_top.rgb,
                        gl_FragCoord.y / u_viewport_height_px);
  o_color = vec4(mix(background, c, fade * u_color.a), 1.0);
}
)";

constexpr const char* kDepthVertex = R"(
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_light_view_proj;
void main() { gl_Position = u_light_view_proj * u_model * vec4(a_position, 1.0); }
)";

constexpr const char* kDepthFragment = R"(
void main() {}
)";

constexpr const char* kLineVertex = R"(
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * vec4(a_position, 1.0); }
)";

// Each segment becomes a screen-aligned quad u_width_px wide, extended by half the width at both
// ends so consecutive segments overlap at the joints.
constexpr const char* kLineGeometry = R"(
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 u_viewport_px;
uniform float u_width_px;
void emit(vec4 p, vec2 offset_px) {
  gl_Position = vec4(p.xy + offset_px / (0.5 * u_viewport_px) * p.w, p.zw);
  EmitVertex();
}
void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) return;
  vec2 a_px = a.xy / a.w * 0.5 * u_viewport_px;
  vec2 b_px = b.xy / b.w * 0.5 * u_viewport_px;
  vec2 d = b_px - a_px;
  vec2 along = length(d) > 1e-4 ? normalize(d) : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x) * 0.5 * u_width_px;
  vec2 ext = along * 0.5 * u_width_px;
  emit(a, -ext + across);
  emit(a, -ext - across);
  emit(b, ext + across);
  emit(b, ext - across);
  EndPrimitive();
}
)";

constexpr const char* kLineFragment = R"(
uniform vec4 u_color;
out vec4 o_color;
void main() { o_color = u_color; }
)";

// One triangle covering the viewport, from the vertex index, on the far plane (so that with
// depth test LEQUAL it fills only what nothing else covers); uv runs 0..1 over the viewport.
constexpr const char* kFullscreenVertex = R"(
out vec2 v_uv;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_uv = 0.5 * (p + 1.0);
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

constexpr const char* kBackgroundFragment = R"(
in vec2 v_uv;
uniform vec4 u_top;
uniform vec4 u_bottom;
out vec4 o_color;
void main() { o_color = vec4(mix(u_bottom.rgb, u_top.rgb, v_uv.y), 1.0); }
)";

// Box filter over u_factor × u_factor samples, averaged in linear light.
constexpr const char* kDownsampleFragment = R"(
uniform sampler2D u_source;
uniform int u_factor;
out vec4 o_color;
void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * u_factor;
  vec3 sum = vec3(0.0);
  for (int j = 0; j < u_factor; ++j) {
    for (int i = 0; i < u_factor; ++i) sum += to_linear(texelFetch(u_source, base + ivec2(i, j), 0).rgb);
  }
  o_color = vec4(to_srgb(sum / float(u_factor * u_factor)), 1.0);
}
)";

// Fast approximate anti-aliasing (FXAA, T. Lottes, NVIDIA 2009/2011, the compact "FXAA PC 1"
// variant) on the output-size picture: where the luma of a pixel's four diagonal neighbours
// shows an edge, blend along the edge's direction with two bilinear taps a sixth of the span
// either side (the source is sampled with linear filtering). Flat areas (luma contrast below the
// threshold) pass through unchanged, so the ground's grid and the shading stay as drawn. The five
// neighbourhood lookups are texelFetch: on llvmpipe a filtered lookup costs about three
// unfiltered ones (measured), and a branch does not skip work (every pixel pays for both sides).
// A copy of the picture followed by a pass that discards flat pixels (so that whole flat blocks
// skip the edge taps) was tried in session 6: no gain beyond the noise (host/viz/README.md).
// So FXAA 1's second, wider pair of taps (its "four-tap" result, kept where its luma stays in the
// neighbourhood's range) is left out: it smoothed long, nearly horizontal edges a little more,
// and leaving it out took the pass's CPU time a 640 × 480 frame from about 7–8 ms to about
// 5 ms (host/viz/README.md, Session 5).
constexpr const char* kFxaaFragment = R"(
uniform sampler2D u_source;
uniform vec2 u_texel;  // 1 / source size
out vec4 o_color;
const float kSpanMax = 8.0;            // pixels the blend may reach along an edge
const float kReduceMul = 1.0 / 8.0;    // how much a bright neighbourhood shortens it
const float kReduceMin = 1.0 / 128.0;  // floor of that, against division by zero
const float kContrastMin = 1.0 / 24.0; // luma range below which a pixel is not on an edge
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_source, 0) - 1;
  vec3 m = texelFetch(u_source, px, 0).rgb;
  float l_nw = luma(texelFetch(u_source, clamp(px + ivec2(-1, -1), ivec2(0), last), 0).rgb);
  float l_ne = luma(texelFetch(u_source, clamp(px + ivec2(1, -1), ivec2(0), last), 0).rgb);
  float l_sw = luma(texelFetch(u_source, clamp(px + ivec2(-1, 1), ivec2(0), last), 0).rgb);
  float l_se = luma(texelFetch(u_source, clamp(px + ivec2(1, 1), ivec2(0), last), 0).rgb);
  float l_m = luma(m);
  float l_min = min(l_m, min(min(l_nw, l_ne), min(l_sw, l_se)));
  float l_max = max(l_m, max(max(l_nw, l_ne), max(l_sw, l_se)));
  if (l_max - l_min < kContrastMin) {
    o_color = vec4(m, 1.0);
    return;
  }
  vec2 uv = gl_FragCoord.xy * u_texel;
  vec2 dir = vec2(-((l_nw + l_ne) - (l_sw + l_se)), (l_nw + l_sw) - (l_ne + l_se));
  float reduce = max((l_nw + l_ne + l_sw + l_se) * 0.25 * kReduceMul, kReduceMin);
  float scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
  dir = clamp(dir * scale, vec2(-kSpanMax), vec2(kSpanMax)) * u_texel;
  o_color = vec4(0.5 * (textureLod(u_source, uv + dir * (1.0 / 3.0 - 0.5), 0.0).rgb +
                        textureLod(u_source, uv + dir * (2.0 / 3.0 - 0.5), 0.0).rgb), 1.0);
}
)";

constexpr const char* kOverlayVertex = R"(
layout(location = 0) in vec2 a_position_px;
layout(location = 1) in vec2 a_uv;
uniform vec2 u_viewport_px;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  gl_Position = vec4(a_position_px.x / u_viewport_px.x * 2.0 - 1.0,
                     1.0 - a_position_px.y / u_viewport_px.y * 2.0, 0.0, 1.0);
}
)";

constexpr const char* kOverlayFragment = R"(
in vec2 v_uv;
uniform sampler2D u_atlas;
uniform vec4 u_color;
uniform bool u_solid;
out vec4 o_color;
void main() {
  float coverage = u_solid ? 1.0 : texture(u_atlas, v_uv).r;
  o_color = vec4(u_color.rgb, u_color.a * coverage);
}
)";

GLuint compile(const Api& gl, GLenum kind, const std::vector<const char*>& parts,
               const char* program_name) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, static_cast<GLsizei>(parts.size()), parts.data(), nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    gl.GetShaderInfoLog(shader, length, nullptr, log.data());
    gl.DeleteShader(shader);
    throw VizError(std::string("OpenGL: the ") + program_name +
                   " shader does not compile: " + log.c_str());
  }
  return shader;
}

struct Stage {
  GLenum kind;
  std::vector<const char*> parts;
};

GLuint link(const Api& gl, const char* name, const std::vector<Stage>& stages) {
  const GLuint program = gl.CreateProgram();
  std::vector<GLuint> shaders;
  for (const Stage& stage : stages) {
    std::vector<const char*> parts{kVersion};
    parts.insert(parts.end(), stage.parts.begin(), stage.parts.end());
    shaders.push_back(compile(gl, stage.kind, parts, name));
    gl.AttachShader(program, shaders.back());
  }
  gl.LinkProgram(program);
  for (const GLuint s : shaders) gl.DeleteShader(s);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    gl.GetProgramInfoLog(program, length, nullptr, log.data());
    gl.DeleteProgram(program);
    throw VizError(std::string("OpenGL: the ") + name + " program does not link: " + log.c_str());
  }
  return program;
}

ShadowUniforms shadow_uniforms(const Api& gl, GLuint p) {
  return {gl.GetUniformLocation(p, "u_shadow_on"), gl.GetUniformLocation(p, "u_shadow_matrix"),
          gl.GetUniformLocation(p, "u_shadow_map"), gl.GetUniformLocation(p, "u_shadow_offset")};
}

}  // namespace

Programs make_programs(const Api& gl) {
  Programs p{};
  for (int n = 1; n <= kMaxLights; ++n) {
    MeshProgram& m = p.mesh[static_cast<std::size_t>(n - 1)];
    const std::string lights = "const int kLights = " + std::to_string(n) + ";\n";
    const std::vector<const char*> fragment = {kColour, kShadow, lights.c_str(), kLighting,
                                               kMeshFragment};
    m.id = link(gl, "mesh", {{GL_VERTEX_SHADER, {kMeshVertex}}, {GL_FRAGMENT_SHADER, fragment}});
    m.lights = n;
    m.shadow = shadow_uniforms(gl, m.id);
    m.view_proj = gl.GetUniformLocation(m.id, "u_view_proj");
    m.eye_world = gl.GetUniformLocation(m.id, "u_eye_world");
    m.light_dir = gl.GetUniformLocation(m.id, "u_light_dir");
    m.light_color = gl.GetUniformLocation(m.id, "u_light_color");
    m.ambient_sky = gl.GetUniformLocation(m.id, "u_ambient_sky");
    m.ambient_ground = gl.GetUniformLocation(m.id, "u_ambient_ground");
    m.model = gl.GetUniformLocation(m.id, "u_model");
    m.normal_matrix = gl.GetUniformLocation(m.id, "u_normal_matrix");
    m.color = gl.GetUniformLocation(m.id, "u_color");
    m.specular = gl.GetUniformLocation(m.id, "u_specular");
    m.shininess = gl.GetUniformLocation(m.id, "u_shininess");
    m.flip_facing = gl.GetUniformLocation(m.id, "u_flip_facing");
  }

  p.ground.id = link(gl, "ground",
                     {{GL_VERTEX_SHADER, {kGroundVertex}},
                      {GL_FRAGMENT_SHADER, {kColour, kShadow, kGroundFragment}}});
  p.ground.shadow = shadow_uniforms(gl, p.ground.id);
  p.ground.view_proj = gl.GetUniformLocation(p.ground.id, "u_view_proj");
  p.ground.light_base = gl.GetUniformLocation(p.ground.id, "u_light_base");
  p.ground.light_key = gl.GetUniformLocation(p.ground.id, "u_light_key");
  p.ground.background_top = gl.GetUniformLocation(p.ground.id, "u_background_top");
  p.ground.background_bottom = gl.GetUniformLocation(p.ground.id, "u_background_bottom");
  p.ground.viewport_height = gl.GetUniformLocation(p.ground.id, "u_viewport_height_px");
  p.ground.centre = gl.GetUniformLocation(p.ground.id, "u_centre");
  p.ground.half_extent = gl.GetUniformLocation(p.ground.id, "u_half_extent");
  p.ground.height = gl.GetUniformLocation(p.ground.id, "u_height");
  p.ground.cell = gl.GetUniformLocation(p.ground.id, "u_cell");
  p.ground.major_every = gl.GetUniformLocation(p.ground.id, "u_major_every");
  p.ground.color = gl.GetUniformLocation(p.ground.id, "u_color");
  p.ground.line_color = gl.GetUniformLocation(p.ground.id, "u_line_color");
  p.ground.px_scale = gl.GetUniformLocation(p.ground.id, "u_px_scale");

  p.depth.id = link(gl, "shadow depth",
                    {{GL_VERTEX_SHADER, {kDepthVertex}}, {GL_FRAGMENT_SHADER, {kDepthFragment}}});
  p.depth.model = gl.GetUniformLocation(p.depth.id, "u_model");
  p.depth.light_view_proj = gl.GetUniformLocation(p.depth.id, "u_light_view_proj");

  p.line.id = link(gl, "line",
                   {{GL_VERTEX_SHADER, {kLineVertex}},
                    {GL_GEOMETRY_SHADER, {kLineGeometry}},
                    {GL_FRAGMENT_SHADER, {kLineFragment}}});
  p.line.view_proj = gl.GetUniformLocation(p.line.id, "u_view_proj");
  p.line.viewport_px = gl.GetUniformLocation(p.line.id, "u_viewport_px");
  p.line.width_px = gl.GetUniformLocation(p.line.id, "u_width_px");
  p.line.color = gl.GetUniformLocation(p.line.id, "u_color");

  p.background.id =
      link(gl, "background",
           {{GL_VERTEX_SHADER, {kFullscreenVertex}}, {GL_FRAGMENT_SHADER, {kBackgroundFragment}}});
  p.background.top = gl.GetUniformLocation(p.background.id, "u_top");
  p.background.bottom = gl.GetUniformLocation(p.background.id, "u_bottom");

  p.downsample.id = link(gl, "downsample",
                         {{GL_VERTEX_SHADER, {kFullscreenVertex}},
                          {GL_FRAGMENT_SHADER, {kColour, kDownsampleFragment}}});
  p.downsample.source = gl.GetUniformLocation(p.downsample.id, "u_source");
  p.downsample.factor = gl.GetUniformLocation(p.downsample.id, "u_factor");

  p.fxaa.id = link(gl, "fxaa",
                   {{GL_VERTEX_SHADER, {kFullscreenVertex}}, {GL_FRAGMENT_SHADER, {kFxaaFragment}}});
  p.fxaa.source = gl.GetUniformLocation(p.fxaa.id, "u_source");
  p.fxaa.texel = gl.GetUniformLocation(p.fxaa.id, "u_texel");

  p.overlay.id =
      link(gl, "overlay",
           {{GL_VERTEX_SHADER, {kOverlayVertex}}, {GL_FRAGMENT_SHADER, {kOverlayFragment}}});
  p.overlay.viewport_px = gl.GetUniformLocation(p.overlay.id, "u_viewport_px");
  p.overlay.atlas = gl.GetUniformLocation(p.overlay.id, "u_atlas");
  p.overlay.color = gl.GetUniformLocation(p.overlay.id, "u_color");
  p.overlay.solid = gl.GetUniformLocation(p.overlay.id, "u_solid");
  return p;
}

void delete_programs(const Api& gl, const Programs& p) {
  for (const MeshProgram& m : p.mesh) gl.DeleteProgram(m.id);
  for (const GLuint id : {p.ground.id, p.depth.id, p.line.id, p.background.id,
                          p.downsample.id, p.fxaa.id, p.overlay.id}) {
    gl.DeleteProgram(id);
  }
}

}  // namespace haptos::viz::gl
