#pragma once
// What a render may draw and allocate, decided on the CPU before any GL call (no GL context
// needed): the render options, the page's pixel size, the supersampling factor and whether a
// static layer's samples are kept, under the framebuffer memory limit.
//
// Rules (PlanRender applies them in this order; each failure is an InputError):
//   1. options: msaa_samples is 1, 2 or 4; supersample is 0 (auto) or 1..kMaxSupersample;
//      max_framebuffer_mib is positive. The limit is max_framebuffer_mib · 2^20 bytes.
//   2. page: PagePixels(figure.page) is at least 1 px each way.
//   3. supersample factor: an explicit factor is used as given. Auto: with t the thinnest
//      stroke in page pixels (ThinnestStrokePx), the factor is clamp(ceil(kAutoSupersampleStrokePx
//      / t), 1, kMaxSupersample) — the smallest that draws t at least kAutoSupersampleStrokePx
//      wide — or 1 when the figure has no stroke; then it is lowered by one while it is above 1
//      and FramebufferBytes (one layer) exceeds the limit. The factor never depends on the
//      static layer, so neither do the pixels of anything but the text's atlas split.
//   4. memory: FramebufferBytes at that factor (one layer) must not exceed the limit.
//   5. static layer: a figure with a nonzero static-layer key (figure.h StaticLayer) is drawn
//      in two layers, its first layer's samples kept, when FramebufferBytes with the layer's
//      extra pair also fits the limit; otherwise it is drawn in one layer, as without a key.

#include <cstddef>
#include <string>

#include "figure/figure.h"

namespace gyrophase::render {

struct RenderOptions {
  // Multisample anti-aliasing samples per pixel: 1, 2 or 4 (llvmpipe's maximum is 4).
  int msaa_samples = 4;
  // Render at this many times the page resolution and box-filter down: 1..4; 0 chooses the
  // smallest factor that makes the thinnest stroke at least kAutoSupersampleStrokePx wide,
  // lowered until the framebuffers fit max_framebuffer_mib.
  int supersample = 0;
  // Limit on the framebuffer memory one render may allocate (MiB). At the defaults a
  // 7 in × 600 dpi square figure (4200 px², supersample 1) needs about 810 MiB. Raise it for
  // larger figures (the CLI's --max-framebuffer-mib).
  std::size_t max_framebuffer_mib = 1024;

  // "msaa=4 supersample=auto max_framebuffer_mib=1024": for PNG text chunks.
  std::string Describe() const;
};

inline constexpr double kAutoSupersampleStrokePx = 2.0;
inline constexpr int kMaxSupersample = 4;

// Pixel size of a page: round(width_in · dpi) × round(height_in · dpi), halves away from zero.
struct PixelSize {
  int width = 0;
  int height = 0;
};
PixelSize PagePixels(const figure::Page& page);

// Framebuffer bytes for a render of `size` at the given MSAA and supersampling factors; a
// figure with a static layer (figure.h) keeps one more multisampled colour and depth-stencil
// pair, the layer's samples. With P = width · height and T = P · supersample²:
//   T · (8 · samples · pairs + 8) + P · (supersample > 1 ? 12 : 8),   pairs = 2 with the layer
// (per target pixel: 4 + 4 bytes of colour and depth-stencil per sample and pair, the occluder
// depth and the resolved colour; per page pixel: the down-sampled colour when supersampling,
// the read-back buffer and the flipped image).
std::size_t FramebufferBytes(PixelSize size, int msaa_samples, int supersample,
                             bool static_layer = false);

// Thinnest stroke of the figure in page pixels (width_pt · dpi / 72), over the strokes that
// have a positive width: polyline strokes and their `behind` strokes, sphere outlines and the
// edges of marker sets' main style (not their `behind` style, not marker sizes, not text).
// Infinity when there is none.
double ThinnestStrokePx(const figure::Figure& figure);

struct RenderPlan {
  PixelSize page;
  int supersample = 1;        // the factor: the render target is page · supersample
  bool static_layer = false;  // drawn in two layers, the first one's samples kept
};

// Rules 1–5 above. Throws InputError naming the option, the page size or the memory needed
// (with the limit and RenderOptions::max_framebuffer_mib) for a render that cannot be made.
RenderPlan PlanRender(const figure::Figure& figure, const RenderOptions& options);

}  // namespace gyrophase::render
