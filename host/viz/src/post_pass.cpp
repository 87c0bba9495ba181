#include "post_pass.hpp"

namespace haptos::viz::gl {

void downsample(const Api& gl, const Programs& programs, GLuint empty_vao,
                const RenderTarget& source, const RenderTarget& output, int ss) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, output.fbo);
  gl.Viewport(0, 0, output.width_px, output.height_px);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_BLEND);
  gl.UseProgram(programs.downsample.id);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, source.color);
  gl.Uniform1i(programs.downsample.source, 0);
  gl.Uniform1i(programs.downsample.factor, ss);
  gl.BindVertexArray(empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

void resolve_samples(const Api& gl, const RenderTarget& source, const RenderTarget& output) {
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, source.fbo);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, output.fbo);
  gl.BlitFramebuffer(0, 0, source.width_px, source.height_px, 0, 0, output.width_px,
                     output.height_px, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, output.fbo);
  gl.Viewport(0, 0, output.width_px, output.height_px);
}

void fxaa(const Api& gl, const Programs& programs, GLuint empty_vao, const RenderTarget& source,
          const RenderTarget& output) {
  gl.BindFramebuffer(GL_FRAMEBUFFER, output.fbo);
  gl.Viewport(0, 0, output.width_px, output.height_px);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_BLEND);
  gl.UseProgram(programs.fxaa.id);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, source.color);
  // The edge taps fall between pixels; bilinear filtering blends the two they straddle.
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.Uniform1i(programs.fxaa.source, 0);
  gl.Uniform2f(programs.fxaa.texel, 1.0f / static_cast<float>(source.width_px),
               1.0f / static_cast<float>(source.height_px));
  gl.BindVertexArray(empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

Image read_pixels(const Api& gl, const RenderTarget& output, std::vector<std::uint8_t>& rgba) {
  const int w = output.width_px;
  const int h = output.height_px;
  // RGBA is the layout of the framebuffer, so the driver copies rather than converts.
  constexpr int kRgbaChannels = 4;
  rgba.resize(static_cast<std::size_t>(w) * h * kRgbaChannels);
  gl.BindFramebuffer(GL_FRAMEBUFFER, output.fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  Image image = make_image(w, h);
  for (int y = 0; y < h; ++y) {  // OpenGL's rows start at the bottom, the image's at the top
    const std::uint8_t* src = rgba.data() + static_cast<std::size_t>(h - 1 - y) * w * kRgbaChannels;
    std::uint8_t* dst = image.rgb.data() + image.offset(0, y);
    for (int x = 0; x < w; ++x, src += kRgbaChannels, dst += kRgbChannels) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
  return image;
}

}  // namespace haptos::viz::gl
