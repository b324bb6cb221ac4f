#pragma once
// What a render may draw and allocate, decided on the CPU before any GL call (no GL context
// needed): the render options, the page's pixel size, the supersampling factor, the bands the
// target is drawn in and whether a static layer's samples are kept, under the framebuffer
// memory limit.
//
// Bands: a target whose multisampled colour and depth-stencil would take more than
// band_mib · 2^20 bytes is drawn in horizontal bands, top to bottom, each the whole width and
// at most that much (BandRows): every item is drawn into the band's multisampled buffers, which
// are resolved, down-sampled and read back before the next band. The memory of a render then
// grows with its page (the image, the occluder depth), not with its samples; what each band
// draws is the same geometry through a viewport offset by the band, so a pixel's samples see
// the same primitives in the same order. Only the rounding of vertex positions to the
// rasteriser's sub-pixel grid can differ, by one step of 1/256 px in a position
// (tests/render: at most 1/255 in a channel, on few pixels).
//
// Rules (PlanRender applies them in this order; each failure is an InputError):
//   1. options: msaa_samples is 1, 2 or 4; supersample is 0 (auto) or 1..kMaxSupersample;
//      max_framebuffer_mib and band_mib are positive. The limit is max_framebuffer_mib · 2^20
//      bytes.
//   2. page: PagePixels(figure.page) is at least 1 px each way.
//   3. supersample factor: an explicit factor is used as given. Auto: with t the thinnest
//      stroke in page pixels (ThinnestStrokePx), the factor is clamp(ceil(kAutoSupersampleStrokePx
//      / t), 1, kMaxSupersample) — the smallest that draws t at least kAutoSupersampleStrokePx
//      wide — or 1 when the figure has no stroke; then it is lowered by one while it is above 1
//      and FramebufferBytes (one layer, in bands) exceeds the limit. The factor never depends
//      on the static layer, so neither do the pixels of anything but the text's atlas split.
//   4. memory: FramebufferBytes at that factor (one layer, in bands) must not exceed the limit.
//   5. static layer: a figure with a nonzero static-layer key (figure.h StaticLayer) is drawn
//      in two layers in one band, its first layer's samples kept, when FramebufferBytes with
//      the layer's extra pair and one band also fits the limit; otherwise it is drawn in one
//      layer, in bands, as without a key.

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
  // 7 in × 600 dpi square figure (4200 px², supersample 1) with meshes needs about 155 MiB
  // (drawn in 34 bands), most of it the image and the occluder depth. Raise it for larger
  // figures (the CLI's --max-framebuffer-mib).
  std::size_t max_framebuffer_mib = 1024;
  // Most multisampled memory (colour and depth-stencil) of one band (MiB); see Bands above.
  std::size_t band_mib = kDefaultBandMib;

  // "msaa=4 supersample=auto max_framebuffer_mib=1024 band_mib=16": for PNG text chunks.
  std::string Describe() const;

  static constexpr std::size_t kDefaultBandMib = 16;
};

inline constexpr double kAutoSupersampleStrokePx = 2.0;
inline constexpr int kMaxSupersample = 4;

// Pixel size of a page: round(width_in · dpi) × round(height_in · dpi), halves away from zero.
struct PixelSize {
  int width = 0;
  int height = 0;
};
PixelSize PagePixels(const figure::Page& page);

// The framebuffers of one render: the page, the MSAA samples, the supersampling factor f (the
// target is page · f), the target rows of a band (a multiple of f, or the whole target), a
// static layer's extra multisampled pair, and whether the occluder depth covers the target
// (a figure with meshes) or is a single texel (nothing reads it).
struct FramebufferLayout {
  PixelSize page;
  int samples = 4;
  int factor = 1;
  int band_rows = 1;
  bool static_layer = false;
  bool occluder = true;

  int target_width() const { return page.width * factor; }
  int target_height() const { return page.height * factor; }
  int bands() const { return (target_height() + band_rows - 1) / band_rows; }
};

// Target rows of a band for a page of `page` px at `samples` MSAA and supersampling factor f:
// the whole target height H_t when its multisampled bytes W_t · H_t · samples · 8 (colour and
// depth-stencil) are at most band_mib · 2^20; else the most rows of W_t · samples · 8 bytes
// each that fit, rounded down to a multiple of f, at least f.
int BandRows(PixelSize page, int samples, int factor, std::size_t band_mib);

// The layout of a render in one layer, in bands (BandRows), at `options`' samples and band size.
FramebufferLayout BandedLayout(PixelSize page, const RenderOptions& options, int factor,
                               bool occluder);

// Framebuffer bytes of a layout. With W_t the target width, R the band rows, B = W_t · R the
// band's target pixels, T the target's, P the page's, p = 2 with a static layer else 1:
//   B · (8 · samples · p + 4) + 4 · (occluder ? T : 1) + 4 · B / f² · (f > 1 ? 2 : 1) + 4 · P
// (per band pixel: 4 + 4 bytes of colour and depth-stencil per sample and pair, the resolved
// colour; the occluder depth; per band page pixel the down-sampled colour when supersampling
// and the GL's read-back staging; the image).
std::size_t FramebufferBytes(const FramebufferLayout& layout);

// Thinnest stroke of the figure in page pixels (width_pt · dpi / 72), over the strokes that
// have a positive width: polyline strokes and their `behind` strokes, sphere outlines and the
// edges of marker sets' main style (not their `behind` style, not marker sizes, not text).
// Infinity when there is none.
double ThinnestStrokePx(const figure::Figure& figure);

struct RenderPlan {
  PixelSize page;
  int supersample = 1;        // the factor: the render target is page · supersample
  bool static_layer = false;  // drawn in two layers, the first one's samples kept
  int band_rows = 1;          // target rows of a band (the whole target with a static layer)
  bool occluder = false;      // the figure has meshes: the occluder depth covers the target

  FramebufferLayout Layout(int samples) const {
    return {page, samples, supersample, band_rows, static_layer, occluder};
  }
};

// Rules 1–5 above. Throws InputError naming the option, the page size or the memory needed
// (with the limit and RenderOptions::max_framebuffer_mib) for a render that cannot be made.
RenderPlan PlanRender(const figure::Figure& figure, const RenderOptions& options);

}  // namespace gyrophase::render
