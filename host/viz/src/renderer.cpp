#include "haptos/viz/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <unordered_map>
#include <vector>

#include "draw_list.hpp"
#include "frame_setup.hpp"
#include "gl_api.hpp"
#include "gpu.hpp"
#include "haptos/viz/camera.hpp"
#include "haptos/viz/error.hpp"
#include "haptos/viz/tessellate.hpp"
#include "osmesa_context.hpp"
#include "overlay.hpp"
#include "post_pass.hpp"
#include "shaders.hpp"

namespace haptos::viz {
namespace {

// Slope-scaled depth offset in the shadow pass (glPolygonOffset factor, units): keeps lit faces
// from shadowing themselves at grazing light.
constexpr float kShadowOffsetFactor = 2.0f;
constexpr float kShadowOffsetUnits = 4.0f;

}  // namespace

struct Renderer::Impl {
  struct CachedMesh {
    std::shared_ptr<const TriangleMesh> keep;  // holds the address, so it cannot be reused
    gl::GpuMesh gpu;
    bool used = false;
  };

  RendererOptions options;
  OsMesaContext context;
  gl::Api gl;
  RendererInfo info;
  gl::Programs programs{};
  gl::GpuMesh box;
  // Cylinder, sphere and cone at each level of detail (kLodSegments).
  std::array<std::array<gl::GpuMesh, kLodSegments.size()>, 3> round_meshes{};
  std::vector<std::uint8_t> readback;  // reused: a fresh 1 MB buffer a frame costs page faults
  std::unordered_map<const TriangleMesh*, CachedMesh> meshes;
  GLuint empty_vao = 0;  // core profile draws need a bound vertex array, even with no attributes
  GLuint line_vao = 0;
  GLuint line_vbo = 0;
  gl::RenderTarget scene_target;   // supersampled or multisampled; unused without anti-aliasing
  gl::RenderTarget output_target;  // output size, with depth for drawing into it directly
  const gl::RenderTarget* drawing = nullptr;  // where this frame's scene is drawn
  gl::RenderTarget shadow_target;
  // What the shadow map in shadow_target was drawn from (map side, light matrix, and per caster
  // its mesh and model matrix); the map is drawn again only when this changes (shadow_key).
  std::vector<float> shadow_drawn_from;
  Overlay overlay;

  explicit Impl(const RendererOptions& o)
      : options(o), context(), gl(gl::load_api()), overlay(gl, o.font_path) {
    check_version();
    check_antialiasing();
    programs = gl::make_programs(gl);
    box = gl::upload_mesh(gl, unit_box());
    for (std::size_t lod = 0; lod < kLodSegments.size(); ++lod) {
      const int n = kLodSegments[lod];
      round_meshes[kCylinderRow][lod] = gl::upload_mesh(gl, unit_cylinder(n));
      round_meshes[kSphereRow][lod] = gl::upload_mesh(gl, unit_sphere(n / 2, n));
      round_meshes[kConeRow][lod] = gl::upload_mesh(gl, unit_cone(n));
    }
    gl.GenVertexArrays(1, &empty_vao);
    gl.GenVertexArrays(1, &line_vao);
    gl.GenBuffers(1, &line_vbo);
    gl.BindVertexArray(line_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    gl.BindVertexArray(0);
  }

  ~Impl() {
    // Destroying the context frees whatever it holds; without it current there is nothing to do.
    if (!context.try_make_current()) return;
    overlay.release(gl);
    for (auto& [key, cached] : meshes) gl::free_mesh(gl, cached.gpu);
    gl::free_mesh(gl, box);
    for (auto& row : round_meshes) {
      for (gl::GpuMesh& m : row) gl::free_mesh(gl, m);
    }
    gl.DeleteBuffers(1, &line_vbo);
    gl.DeleteVertexArrays(1, &line_vao);
    gl.DeleteVertexArrays(1, &empty_vao);
    gl::free_target(gl, scene_target);
    gl::free_target(gl, output_target);
    gl::free_target(gl, shadow_target);
    gl::delete_programs(gl, programs);
  }

  void check_version() {
    GLint major = 0;
    GLint minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    const auto text = [&](GLenum name) {
      const GLubyte* s = gl.GetString(name);
      return s == nullptr ? std::string("?") : std::string(reinterpret_cast<const char*>(s));
    };
    info.gl_version = text(GL_VERSION);
    info.gl_renderer = text(GL_RENDERER);
    if (major < kRequiredGlMajor || (major == kRequiredGlMajor && minor < kRequiredGlMinor)) {
      throw VizError("OpenGL: OSMesa gives version " + info.gl_version + " (" + info.gl_renderer +
                     "); the renderer needs 3.3 core");
    }
  }

  void check_antialiasing() const {
    const int ss = options.supersample;
    const int ms = options.multisample;
    if (ss < 1 || ss > kMaxSupersample) {
      throw VizError("renderer: supersample " + std::to_string(ss) + " is outside 1.." +
                     std::to_string(kMaxSupersample));
    }
    if (ms < 0 || ms == 1) {
      throw VizError("renderer: multisample " + std::to_string(ms) +
                     " is neither 0 (off) nor 2 or more samples");
    }
    if ((ss > 1 ? 1 : 0) + (ms > 0 ? 1 : 0) + (options.fxaa ? 1 : 0) > 1) {
      throw VizError(
          "renderer: supersampling, multisampling and FXAA exclude each other; choose one");
    }
    GLint max_samples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (ms > max_samples) {
      throw VizError("OpenGL: " + std::to_string(ms) + " samples a pixel asked for, this OSMesa (" +
                     info.gl_renderer + ") offers at most " + std::to_string(max_samples));
    }
  }

  void ensure_target(gl::RenderTarget& t, int w, int h, bool color, bool depth) {
    if (t.fbo != 0 && t.width_px == w && t.height_px == h && t.samples == 0) return;
    gl::free_target(gl, t);
    t = gl::make_target(gl, w, h, color, depth);
  }

  void ensure_multisample_target(gl::RenderTarget& t, int w, int h, int samples) {
    if (t.fbo != 0 && t.width_px == w && t.height_px == h && t.samples == samples) return;
    gl::free_target(gl, t);
    t = gl::make_multisample_target(gl, w, h, samples);
  }

  static constexpr std::size_t kCylinderRow = 0;
  static constexpr std::size_t kSphereRow = 1;
  static constexpr std::size_t kConeRow = 2;

  // The mesh to draw an item with; round shapes at the level of detail their size on screen needs
  // (px_per_m_at_1m: pixels a metre spans at one metre from the eye).
  const gl::GpuMesh& mesh_of(const DrawItem& item, const Eigen::Vector3d& eye_m,
                             double px_per_m_at_1m) const {
    std::size_t row = kCylinderRow;
    switch (item.mesh) {
      case UnitMesh::kCustom:
        return meshes.at(item.custom).gpu;
      case UnitMesh::kBox:
        return box;
      case UnitMesh::kCylinder:
        row = kCylinderRow;
        break;
      case UnitMesh::kSphere:
        row = kSphereRow;
        break;
      case UnitMesh::kCone:
        row = kConeRow;
        break;
    }
    const double distance_m = (item.centre_world_m - eye_m).norm();
    // Closer than its own radius the shape fills the view: the finest level.
    const double radius_px = distance_m > item.round_radius_m
                                 ? item.round_radius_m * px_per_m_at_1m / distance_m
                                 : std::numeric_limits<double>::infinity();
    return round_meshes[row][static_cast<std::size_t>(lod_for_radius(radius_px))];
  }

  void cache_meshes(const Scene& scene) {
    for (const Shape& shape : scene.shapes) {
      const auto* ref = std::get_if<MeshRef>(&shape.geometry);
      if (ref == nullptr || !ref->mesh || ref->mesh->triangles.empty()) continue;
      auto [it, inserted] = meshes.try_emplace(ref->mesh.get());
      if (inserted) {
        it->second.keep = ref->mesh;
        it->second.gpu = gl::upload_mesh(gl, *ref->mesh);
      }
      it->second.used = true;
    }
  }

  // A mesh not drawn in this frame is dropped, so the cache holds only what the scenes use.
  void evict_unused_meshes() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (!it->second.used) {
        gl::free_mesh(gl, it->second.gpu);
        it = meshes.erase(it);
      } else {
        it->second.used = false;
        ++it;
      }
    }
  }

  void set_shadow_uniforms(const gl::ShadowUniforms& u, const ShadowSetup& shadow) {
    gl.Uniform1i(u.on, shadow.on ? 1 : 0);
    gl.UniformMatrix4fv(u.matrix, 1, GL_FALSE, shadow.texture_matrix.data());
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, shadow_target.depth);
    gl.Uniform1i(u.map, 1);
    gl.Uniform1f(u.offset, shadow.offset_m);
  }

  const gl::MeshProgram& mesh_program(const FrameSetup& frame) const {
    return gl::mesh_program(programs, frame.lights.size());
  }

  void set_mesh_frame_uniforms(const Scene& scene, const FrameSetup& frame) {
    const gl::MeshProgram& p = mesh_program(frame);
    gl.UniformMatrix4fv(p.view_proj, 1, GL_FALSE, frame.view_proj.data());
    const Eigen::Vector3f eye = scene.camera.position_m.cast<float>();
    gl.Uniform3f(p.eye_world, eye.x(), eye.y(), eye.z());
    constexpr std::size_t kFloats = 3 * static_cast<std::size_t>(gl::kMaxLights);
    std::array<float, kFloats> dirs{};
    std::array<float, kFloats> colors{};
    for (std::size_t i = 0; i < frame.lights.size(); ++i) {
      const Eigen::Vector3f d = frame.lights[i].direction.normalized().cast<float>();
      for (std::size_t k = 0; k < 3; ++k) {
        dirs[3 * i + k] = d[static_cast<Eigen::Index>(k)];
        colors[3 * i + k] = frame.lights[i].color[static_cast<Eigen::Index>(k)];
      }
    }
    gl.Uniform3fv(p.light_dir, p.lights, dirs.data());
    gl.Uniform3fv(p.light_color, p.lights, colors.data());
    const Ambient& a = scene.ambient;
    gl.Uniform3f(p.ambient_sky, a.sky.x(), a.sky.y(), a.sky.z());
    gl.Uniform3f(p.ambient_ground, a.ground.x(), a.ground.y(), a.ground.z());
    set_shadow_uniforms(p.shadow, frame.shadow);
  }

  // Everything the shadow map's depths depend on, exactly: the map's side, the light's camera
  // and each caster's mesh (its vertex array: a level of detail or a cached custom mesh, which
  // the cache keeps alive at least one frame after its last use, so a name is not reused while it
  // is in here) and model matrix.
  std::vector<float> shadow_key(const std::vector<DrawItem>& items, const FrameSetup& frame,
                                int shadow_px) const {
    std::vector<float> key;
    key.push_back(static_cast<float>(shadow_px));
    const Eigen::Matrix4f& light = frame.shadow.light_view_proj;
    key.insert(key.end(), light.data(), light.data() + light.size());
    for (const DrawItem& item : items) {
      if (item.translucent) continue;
      const gl::GpuMesh& m = mesh_of(item, frame.eye_m, frame.px_per_m_at_1m);
      key.push_back(static_cast<float>(m.vao));
      key.push_back(static_cast<float>(m.index_count));
      key.insert(key.end(), item.model.data(), item.model.data() + item.model.size());
    }
    return key;
  }

  void draw_shadow_map(const std::vector<DrawItem>& items, const FrameSetup& frame) {
    const ShadowSetup& shadow = frame.shadow;
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_target.fbo);
    gl.Viewport(0, 0, shadow_target.width_px, shadow_target.height_px);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(kShadowOffsetFactor, kShadowOffsetUnits);
    gl.UseProgram(programs.depth.id);
    gl.UniformMatrix4fv(programs.depth.light_view_proj, 1, GL_FALSE, shadow.light_view_proj.data());
    for (const DrawItem& item : items) {
      if (item.translucent) continue;  // glass casts no shadow here
      const gl::GpuMesh& m = mesh_of(item, frame.eye_m, frame.px_per_m_at_1m);
      gl.UniformMatrix4fv(programs.depth.model, 1, GL_FALSE, item.model.data());
      gl.BindVertexArray(m.vao);
      gl.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
    }
    gl.Disable(GL_POLYGON_OFFSET_FILL);
  }

  void draw_items(const std::vector<DrawItem>& items, const FrameSetup& frame, bool translucent) {
    const gl::MeshProgram& p = mesh_program(frame);
    for (const DrawItem& item : items) {
      if (item.translucent != translucent) continue;
      const Eigen::Matrix3f linear = item.model.topLeftCorner<3, 3>();
      const Eigen::Matrix3f normal_matrix = linear.inverse().transpose();
      const Material& mat = *item.material;
      gl.UniformMatrix4fv(p.model, 1, GL_FALSE, item.model.data());
      gl.UniformMatrix3fv(p.normal_matrix, 1, GL_FALSE, normal_matrix.data());
      // A closed translucent shape (every unit mesh: box, cylinder, sphere, cone) is one blended
      // layer, its near side, with the opacity its two sides had together, 1 − (1 − a)²: its far
      // side seen through it was a second full layer of shading and blending. Custom meshes may
      // be open (the torus patch, the PHANToM's object): both sides are drawn.
      const bool cull = translucent && item.mesh != UnitMesh::kCustom;
      const float alpha =
          cull ? 1.0f - (1.0f - mat.color.a) * (1.0f - mat.color.a) : mat.color.a;
      const Eigen::Vector3f albedo = to_linear(mat.color);
      gl.Uniform4f(p.color, albedo.x(), albedo.y(), albedo.z(), alpha);
      gl.Uniform1f(p.specular, mat.specular);
      gl.Uniform1f(p.shininess, mat.shininess);
      // A mirroring transform turns counter-clockwise triangles clockwise on screen.
      const bool mirrored = linear.determinant() < 0.0f;
      gl.Uniform1i(p.flip_facing, mirrored ? 1 : 0);
      if (cull) {
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_BACK);
        gl.FrontFace(mirrored ? GL_CW : GL_CCW);
      }
      const gl::GpuMesh& m = mesh_of(item, frame.eye_m, frame.px_per_m_at_1m);
      gl.BindVertexArray(m.vao);
      gl.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
      if (cull) gl.Disable(GL_CULL_FACE);
    }
  }

  // After everything opaque: the far-plane triangle fills only the pixels nothing covers.
  void draw_background(const Scene& scene) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_FALSE);
    gl.Disable(GL_BLEND);
    gl.UseProgram(programs.background.id);
    const Rgba& t = scene.background_top;
    const Rgba& b = scene.background_bottom;
    gl.Uniform4f(programs.background.top, t.r, t.g, t.b, 1.0f);
    gl.Uniform4f(programs.background.bottom, b.r, b.g, b.b, 1.0f);
    gl.BindVertexArray(empty_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
  }

  void draw_ground(const Scene& scene, const Bounds& bounds, const FrameSetup& frame, int ss) {
    const Ground& g = scene.ground;
    const gl::GroundProgram& p = programs.ground;
    gl.UseProgram(p.id);
    gl.UniformMatrix4fv(p.view_proj, 1, GL_FALSE, frame.view_proj.data());
    set_shadow_uniforms(p.shadow, frame.shadow);
    const GroundLight light = ground_light(scene, frame.lights, frame.shadow.on);
    gl.Uniform3f(p.light_base, light.base.x(), light.base.y(), light.base.z());
    gl.Uniform3f(p.light_key, light.key.x(), light.key.y(), light.key.z());
    const Eigen::Vector3d c = bounds.empty() ? Eigen::Vector3d::Zero() : bounds.center_m();
    gl.Uniform2f(p.centre, static_cast<float>(c.x()), static_cast<float>(c.y()));
    gl.Uniform1f(p.half_extent, static_cast<float>(g.half_extent_m));
    gl.Uniform1f(p.height, static_cast<float>(g.z_m));
    gl.Uniform1f(p.cell, static_cast<float>(g.cell_m));
    gl.Uniform1f(p.major_every, static_cast<float>(std::max(g.major_every, 1)));
    const Eigen::Vector3f base = to_linear(g.color);
    const Eigen::Vector3f line = to_linear(g.line_color);
    gl.Uniform4f(p.color, base.x(), base.y(), base.z(), g.color.a);
    gl.Uniform4f(p.line_color, line.x(), line.y(), line.z(), g.line_color.a);
    gl.Uniform1f(p.px_scale, static_cast<float>(ss));
    const Rgba& top = scene.background_top;
    const Rgba& bottom = scene.background_bottom;
    gl.Uniform4f(p.background_top, top.r, top.g, top.b, 1.0f);
    gl.Uniform4f(p.background_bottom, bottom.r, bottom.g, bottom.b, 1.0f);
    gl.Uniform1f(p.viewport_height, static_cast<float>(drawing->height_px));
    gl.BindVertexArray(empty_vao);
    gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }

  void draw_lines(const Scene& scene, const Eigen::Matrix4f& view_proj, int ss) {
    std::vector<float> points;
    for (const LineStrip& strip : scene.lines) {
      for (const Eigen::Vector3d& p : strip.points_world_m) {
        points.insert(points.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                     static_cast<float>(p.z())});
      }
    }
    if (points.empty()) return;
    const gl::LineProgram& p = programs.line;
    gl.UseProgram(p.id);
    gl.UniformMatrix4fv(p.view_proj, 1, GL_FALSE, view_proj.data());
    gl.Uniform2f(p.viewport_px, static_cast<float>(drawing->width_px),
                 static_cast<float>(drawing->height_px));
    gl.BindVertexArray(line_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, line_vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(float)),
                  points.data(), GL_STREAM_DRAW);
    GLint first = 0;
    for (const LineStrip& strip : scene.lines) {
      const auto count = static_cast<GLsizei>(strip.points_world_m.size());
      if (count >= 2) {
        gl.Uniform1f(p.width_px, strip.width_px * static_cast<float>(ss));
        gl.Uniform4f(p.color, strip.color.r, strip.color.g, strip.color.b, strip.color.a);
        gl.DrawArrays(GL_LINE_STRIP, first, count);
      }
      first += count;
    }
  }

  Image render(const Scene& scene, int w, int h) {
    if (w < 1 || h < 1 || w > kMaxImageSide_px || h > kMaxImageSide_px) {
      throw VizError("render: image size " + std::to_string(w) + "x" + std::to_string(h) +
                     " is outside 1.." + std::to_string(kMaxImageSide_px) + " pixels a side");
    }
    const int ss = options.supersample;
    const bool multisampled = options.multisample > 0;
    context.make_current();
    ensure_target(output_target, w, h, true, true);
    if (ss > 1) ensure_target(scene_target, w * ss, h * ss, true, true);
    if (multisampled) ensure_multisample_target(scene_target, w, h, options.multisample);
    if (options.fxaa) ensure_target(scene_target, w, h, true, true);
    drawing = ss > 1 || multisampled || options.fxaa ? &scene_target : &output_target;

    std::vector<DrawItem> items;
    for (const Shape& shape : scene.shapes) append_draw_items(shape, items);
    sort_for_drawing(items, scene.camera.position_m);
    cache_meshes(scene);

    const double aspect = static_cast<double>(w) / h;
    FrameSetup frame;
    frame.eye_m = scene.camera.position_m;
    frame.px_per_m_at_1m =
        0.5 * h * ss / std::tan(0.5 * scene.camera.fov_y_deg * std::numbers::pi / 180.0);
    frame.lights = shader_lights(scene);
    frame.view_proj =
        (projection_matrix(scene.camera, aspect) * view_matrix(scene.camera)).cast<float>();
    const Bounds bounds = scene_bounds(scene);
    const int shadow_px =
        shadow_map_side_px(options.shadow_map_px, drawing->width_px, drawing->height_px);
    frame.shadow = plan_shadow(frame.lights, bounds, shadow_px);
    if (frame.shadow.on) {
      // A live view's casters are often still (the robot held, the camera moving or not): the
      // map of the last frame is then this frame's, and its pass (a fifth of a frame) is skipped.
      if (shadow_target.width_px != shadow_px) shadow_drawn_from.clear();
      ensure_target(shadow_target, shadow_px, shadow_px, false, true);
      std::vector<float> key = shadow_key(items, frame, shadow_px);
      if (key != shadow_drawn_from) {
        draw_shadow_map(items, frame);
        shadow_drawn_from = std::move(key);
      }
    }

    gl.BindFramebuffer(GL_FRAMEBUFFER, drawing->fbo);
    gl.Viewport(0, 0, drawing->width_px, drawing->height_px);
    gl.DepthMask(GL_TRUE);
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    // Opaque shapes first, nearest first (sort_for_drawing), then the ground and the background:
    // llvmpipe tests depth before it shades, so whatever is hidden behind a nearer shape is not
    // shaded; blended things last.
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_BLEND);
    gl.UseProgram(mesh_program(frame).id);
    set_mesh_frame_uniforms(scene, frame);
    draw_items(items, frame, false);
    if (scene.ground.visible) draw_ground(scene, bounds, frame, ss);
    draw_background(scene);
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    draw_lines(scene, frame.view_proj, ss);
    gl.DepthMask(GL_FALSE);
    gl.UseProgram(mesh_program(frame).id);
    draw_items(items, frame, true);
    gl.DepthMask(GL_TRUE);

    if (ss > 1) gl::downsample(gl, programs, empty_vao, scene_target, output_target, ss);
    if (multisampled) gl::resolve_samples(gl, scene_target, output_target);
    if (options.fxaa) gl::fxaa(gl, programs, empty_vao, scene_target, output_target);
    overlay.draw(gl, programs.overlay, scene, w, h);
    Image image = gl::read_pixels(gl, output_target, readback);
    evict_unused_meshes();
    if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
      throw VizError("OpenGL: error " + std::to_string(error) + " while rendering a frame");
    }
    return image;
  }
};

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

Image Renderer::render(const Scene& scene, int width_px, int height_px) {
  return impl_->render(scene, width_px, height_px);
}

const RendererInfo& Renderer::info() const {
  return impl_->info;
}

}  // namespace haptos::viz
