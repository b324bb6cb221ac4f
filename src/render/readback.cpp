#include "render/readback.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace gyrophase::render {

SampleResolver::SampleResolver(const GlApi& gl)
    : gl_(gl),
      resolve_(gl, "fullscreen_vertex.glsl", "", "resolve_fragment.glsl"),
      downsample_(gl, "fullscreen_vertex.glsl", "", "downsample_fragment.glsl"),
      vertex_array_(MakeVertexArray(gl)) {}

void SampleResolver::Resolve(const Framebuffers& buffers) const {
  Resolve(buffers, {0, 0, buffers.target_width(), buffers.band_rows()});
}

void SampleResolver::Resolve(const Framebuffers& buffers, const PixelRect& r) const {
  gl_.Disable(GL_SCISSOR_TEST);
  if (buffers.msaa.color_is_texture) {
    // One triangle over the band, cut to `r` by the scissor, through the resolve program.
    gl_.BindFramebuffer(GL_FRAMEBUFFER, buffers.resolved.get());
    gl_.Viewport(0, 0, buffers.target_width(), buffers.band_rows());
    gl_.Disable(GL_BLEND);
    gl_.Disable(GL_DEPTH_TEST);
    gl_.Disable(GL_STENCIL_TEST);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Scissor(r.x0, r.y0, std::max(0, r.x1 - r.x0), std::max(0, r.y1 - r.y0));
    resolve_.Use();
    gl_.BindTexture(GL_TEXTURE_2D_MULTISAMPLE, buffers.msaa.color.get());
    gl_.Uniform1i(resolve_.Uniform("u_samples"), 0);
    gl_.Uniform1i(resolve_.Uniform("u_sample_count"), buffers.msaa.samples);
    gl_.BindVertexArray(vertex_array_.get());
    if (!r.Empty()) gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    gl_.Disable(GL_SCISSOR_TEST);
  } else {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, buffers.msaa.framebuffer.get());
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, buffers.resolved.get());
    if (!r.Empty())
      gl_.BlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
  }
  if (buffers.factor() > 1) {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, buffers.reduced.get());
    gl_.Viewport(0, 0, buffers.layout.page.width, buffers.band_rows() / buffers.factor());
    downsample_.Use();
    gl_.BindTexture(GL_TEXTURE_2D, buffers.resolved_color.get());
    gl_.Uniform1i(downsample_.Uniform("u_source"), 0);
    gl_.Uniform1i(downsample_.Uniform("u_factor"), buffers.factor());
    gl_.BindVertexArray(vertex_array_.get());
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  }
}

void ReadBack(const GlApi& gl, const Framebuffers& buffers, int width, int rows,
              std::uint8_t* out) {
  const std::size_t row = 4 * static_cast<std::size_t>(width);
  // Read in GL order (bottom-up), then flipped in place (no second band-sized buffer).
  std::uint8_t* band = out;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER,
                     buffers.factor() > 1 ? buffers.reduced.get() : buffers.resolved.get());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, rows, GL_RGBA, GL_UNSIGNED_BYTE, band);
  gl.Check("reading the pixels back");
  for (int y = 0, z = rows - 1; y < z; ++y, --z)
    std::swap_ranges(band + row * static_cast<std::size_t>(y),
                     band + row * static_cast<std::size_t>(y + 1),
                     band + row * static_cast<std::size_t>(z));
  // The framebuffer holds premultiplied colour; images hold straight alpha.
  const std::size_t size = row * static_cast<std::size_t>(rows);
  for (std::size_t i = 0; i < size; i += 4) {
    const unsigned alpha = band[i + 3];
    if (alpha == 255 || alpha == 0) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      band[i + c] =
          static_cast<std::uint8_t>(std::min(255u, (band[i + c] * 255u + alpha / 2) / alpha));
    }
  }
}

}  // namespace gyrophase::render
