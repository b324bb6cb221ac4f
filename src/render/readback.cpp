#include "render/readback.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace gyrophase::render {

SampleResolver::SampleResolver(const GlApi& gl)
    : gl_(gl),
      downsample_(gl, "downsample_vertex.glsl", "", "downsample_fragment.glsl"),
      vertex_array_(MakeVertexArray(gl)) {}

void SampleResolver::Resolve(const Framebuffers& buffers) const {
  Resolve(buffers, {0, 0, buffers.target_width(), buffers.target_height()});
}

void SampleResolver::Resolve(const Framebuffers& buffers, const PixelRect& r) const {
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, buffers.msaa.framebuffer.get());
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, buffers.resolved.get());
  if (!r.Empty())
    gl_.BlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
  if (buffers.factor > 1) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, buffers.reduced.get());
    gl_.Viewport(0, 0, buffers.page.width, buffers.page.height);
    downsample_.Use();
    gl_.BindTexture(GL_TEXTURE_2D, buffers.resolved_color.get());
    gl_.Uniform1i(downsample_.Uniform("u_source"), 0);
    gl_.Uniform1i(downsample_.Uniform("u_factor"), buffers.factor);
    gl_.BindVertexArray(vertex_array_.get());
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  }
}

figure::Image ReadBack(const GlApi& gl, const Framebuffers& buffers) {
  figure::Image image;
  image.width = buffers.page.width;
  image.height = buffers.page.height;
  const std::size_t row = 4 * static_cast<std::size_t>(image.width);
  image.rgba.resize(row * static_cast<std::size_t>(image.height));
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER,
                     buffers.factor > 1 ? buffers.reduced.get() : buffers.resolved.get());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  gl.Check("reading the pixels back");
  // GL rows run bottom-up; images top-down: flip in place (no second frame-sized buffer).
  for (int y = 0, z = image.height - 1; y < z; ++y, --z)
    std::swap_ranges(image.rgba.data() + row * static_cast<std::size_t>(y),
                     image.rgba.data() + row * static_cast<std::size_t>(y + 1),
                     image.rgba.data() + row * static_cast<std::size_t>(z));
  // The framebuffer holds premultiplied colour; images hold straight alpha.
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const unsigned alpha = image.rgba[i + 3];
    if (alpha == 255 || alpha == 0) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      image.rgba[i + c] =
          static_cast<std::uint8_t>(std::min(255u, (image.rgba[i + c] * 255u + alpha / 2) / alpha));
    }
  }
  return image;
}

}  // namespace gyrophase::render
