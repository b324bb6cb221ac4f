#pragma once
// The framebuffers of one render-target size: the multisampled colour and depth-stencil the
// items are drawn into, the occluder depth texture (the opaque surfaces' depth, read by the
// line and marker shaders), the resolved colour and, when supersampling, the down-sampled
// page-size colour. FramebufferBytes (render_budget.h) counts what they take.

#include "render/gl_resources.h"
#include "render/render_budget.h"

namespace gyrophase::render {

// A rectangle of target pixels: [x0, x1) × [y0, y1), origin bottom left.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Empty() const { return x1 <= x0 || y1 <= y0; }
};

// A framebuffer with multisampled RGBA8 colour and depth-stencil renderbuffers.
struct MultisampledTarget {
  GlName framebuffer, color, depth_stencil;
};

// A MultisampledTarget of width × height px with `samples` samples per pixel (1: not
// multisampled); left bound as GL_FRAMEBUFFER, its completeness unchecked.
MultisampledTarget MakeMultisampled(const GlApi& gl, int samples, int width, int height);

// Throws std::runtime_error("the <what> framebuffer is incomplete") unless `framebuffer` is
// complete; leaves it bound as GL_FRAMEBUFFER.
void RequireComplete(const GlApi& gl, const GlName& framebuffer, const char* what);

struct Framebuffers {
  PixelSize page;   // the page (read-back) size
  int samples = 0;  // MSAA samples per pixel
  int factor = 0;   // supersampling factor: the target is page · factor
  MultisampledTarget msaa;
  GlName occluder, occluder_depth;  // GL_DEPTH_COMPONENT32F texture, no colour
  GlName resolved, resolved_color;  // RGBA8 texture of the target size
  GlName reduced, reduced_color;    // RGBA8 texture of the page size (factor > 1 only)

  int target_width() const { return page.width * factor; }
  int target_height() const { return page.height * factor; }
  bool Fit(PixelSize size, int samples_per_pixel, int supersample) const {
    return page.width == size.width && page.height == size.height && samples == samples_per_pixel &&
           factor == supersample;
  }
};

// Every framebuffer for a page of `page` px at `samples` MSAA samples and supersampling factor
// `factor`, each complete. Throws InputError where the target (page · factor) exceeds the GL's
// GL_MAX_RENDERBUFFER_SIZE or GL_MAX_TEXTURE_SIZE, std::runtime_error where a framebuffer is
// incomplete or GL reports an error. Release the previous set first: both would be in memory.
Framebuffers MakeFramebuffers(const GlApi& gl, PixelSize page, int samples, int factor);

}  // namespace gyrophase::render
