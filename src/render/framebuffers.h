#pragma once
// The framebuffers of one FramebufferLayout (render_budget.h): the multisampled colour and
// depth-stencil of one band that the items are drawn into, the occluder depth texture of the
// whole target (the opaque surfaces' depth, read by the line and marker shaders; one texel
// when the figure has no mesh), the band's resolved colour and, when supersampling, its
// down-sampled colour at the page's resolution. FramebufferBytes counts what they take.

#include "render/gl_resources.h"
#include "render/render_budget.h"

namespace gyrophase::render {

// A rectangle of target pixels: [x0, x1) × [y0, y1), origin bottom left.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Empty() const { return x1 <= x0 || y1 <= y0; }
};

// A framebuffer with multisampled RGBA8 colour and a depth-stencil renderbuffer. The colour is
// a multisample texture (GL_TEXTURE_2D_MULTISAMPLE) where there are several samples, so that
// the resolve reads its samples in a shader (readback.h); with one sample, a renderbuffer.
struct MultisampledTarget {
  GlName framebuffer, color, depth_stencil;
  bool color_is_texture = false;
  // The samples per pixel the GL made (GL_SAMPLES), which the resolve averages: llvmpipe
  // offers 1 and 4 and makes 4 where 2 are asked for.
  int samples = 1;
};

// A MultisampledTarget of width × height px with `samples` samples per pixel (1: not
// multisampled); left bound as GL_FRAMEBUFFER, its completeness unchecked.
MultisampledTarget MakeMultisampled(const GlApi& gl, int samples, int width, int height);

// Throws std::runtime_error("the <what> framebuffer is incomplete") unless `framebuffer` is
// complete; leaves it bound as GL_FRAMEBUFFER.
void RequireComplete(const GlApi& gl, const GlName& framebuffer, const char* what);

struct Framebuffers {
  FramebufferLayout layout;         // its static_layer is not used: the cache keeps that pair
  MultisampledTarget msaa;          // target width × band rows
  GlName occluder, occluder_depth;  // GL_DEPTH_COMPONENT32F texture, no colour
  GlName resolved, resolved_color;  // RGBA8 texture, target width × band rows
  GlName reduced, reduced_color;    // RGBA8 texture, page width × band rows / factor (factor > 1)

  int factor() const { return layout.factor; }
  int target_width() const { return layout.target_width(); }
  int target_height() const { return layout.target_height(); }
  int band_rows() const { return layout.band_rows; }
  bool Fit(const FramebufferLayout& l) const {
    return layout.page.width == l.page.width && layout.page.height == l.page.height &&
           layout.samples == l.samples && layout.factor == l.factor &&
           layout.band_rows == l.band_rows && layout.occluder == l.occluder;
  }
};

// Every framebuffer of `layout`, each complete. Throws InputError where the target
// (page · factor) exceeds the GL's GL_MAX_RENDERBUFFER_SIZE, GL_MAX_TEXTURE_SIZE or
// GL_MAX_VIEWPORT_DIMS (a band's viewport spans the whole target), std::runtime_error where a
// framebuffer is incomplete or GL reports an error. Release the previous set first: both would
// be in memory.
Framebuffers MakeFramebuffers(const GlApi& gl, const FramebufferLayout& layout);

}  // namespace gyrophase::render
