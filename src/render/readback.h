#pragma once
// From the drawn samples to an Image: MSAA resolve, box-filter down-sampling to the page size
// (when supersampling) and read-back.

#include <cstdint>

#include "figure/image.h"
#include "render/framebuffers.h"
#include "render/gl_resources.h"

namespace gyrophase::render {

// The resolve pass: the resolve program (shaders/resolve_fragment.glsl: the mean of a pixel's
// samples, with the arithmetic of Mesa's own glBlitFramebuffer resolve, so the same pixels,
// without the blitter's shaders to compile on a render's first resolve), the down-sampling
// program (shaders/downsample_fragment.glsl) and an empty vertex array for their one triangle
// over the whole target (shaders/fullscreen_vertex.glsl).
class SampleResolver {
 public:
  // Compiles the program in `gl`'s context (which must stay alive and current).
  explicit SampleResolver(const GlApi& gl);

  // Resolves the band in buffers.msaa into buffers.resolved (a copy with one sample);
  // when the factor is above 1, then averages each factor × factor block of it into
  // buffers.reduced, leaving the viewport at the band's page size and the resolved colour
  // bound to the active texture unit.
  void Resolve(const Framebuffers& buffers) const;
  // The same for the pixels inside `region` (band pixels) alone (the rest of buffers.resolved
  // is kept).
  void Resolve(const Framebuffers& buffers, const PixelRect& region) const;

 private:
  const GlApi& gl_;
  Program resolve_;
  Program downsample_;
  GlName vertex_array_;
};

// The band's page-resolution colour (buffers.reduced when supersampling, else
// buffers.resolved), its first `rows` rows, into `rows` rows of `width` RGBA8 pixels at `out`,
// top row first, in straight alpha: the framebuffer holds premultiplied colour, so a pixel of
// alpha a (0 < a < 255) has each channel c turned into min(255, round(255 · c / a)). Throws
// std::runtime_error if GL reports an error.
void ReadBack(const GlApi& gl, const Framebuffers& buffers, int width, int rows, std::uint8_t* out);

}  // namespace gyrophase::render
