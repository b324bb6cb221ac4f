#pragma once
// Draws a figure description (figure/figure.h) into pixels. The renderer computes no physics:
// it projects, tessellates and rasterises what the figure says.
//
// Pipeline (OpenGL 3.3 core, all off-screen):
//   1. opaque surfaces of the views -> a depth texture (which parts of lines and markers are
//      behind them is decided per vertex from it, so a curve passes behind a silhouette with a
//      clean cut across its width);
//   2. every item in order into a framebuffer with 4x MSAA (lines: screen-space quads with
//      mitred joins and analytic edge coverage; markers: signed-distance shapes; surfaces:
//      Lambert shading; text: FreeType glyph atlas), optionally at `supersample` times the
//      resolution;
//   3. MSAA resolve, box-filter down-sampling, read-back to an RGBA8 Image (top row first).
//
// A figure with a static layer (figure.h StaticLayer) is drawn in two layers, each with its own
// glyph atlas: the layer's items, whose samples (colour, depth, stencil) are kept, then the
// rest. When the next figure has the same layer key and the same framebuffers, its layer's
// samples are copied back instead of drawn (an animation draws its background once); the
// pixels are the same either way, since the copy is exact. The kept samples take a second
// multisampled colour and depth-stencil pair; where that would exceed max_framebuffer_mib the
// figure is drawn in one layer, as without a key (the same choice for every figure of a size).
//
// Failure: InputError for a figure that cannot be drawn (ValidateFigure) or that needs more
// framebuffer memory than RenderOptions::max_framebuffer_mib or a larger framebuffer than the
// GL allows; std::runtime_error for GL errors.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "figure/figure.h"
#include "figure/image.h"
#include "figure/text_layout.h"
#include "render/context.h"

namespace gyrophase::render {

struct RenderOptions {
  // Multisample anti-aliasing samples per pixel: 1, 2 or 4 (llvmpipe's maximum is 4).
  int msaa_samples = 4;
  // Render at this many times the page resolution and box-filter down: 1..4; 0 chooses the
  // smallest factor that makes the thinnest stroke at least kAutoSupersampleStrokePx wide,
  // lowered until the framebuffers fit max_framebuffer_mib.
  int supersample = 0;
  // Limit on the framebuffer memory one render may allocate (MiB). At the defaults a
  // 7 in × 600 dpi square figure (4200 px²) needs about 900 MiB. Raise it for larger figures
  // (the CLI's --max-framebuffer-mib).
  std::size_t max_framebuffer_mib = 1024;

  // "msaa=4 supersample=auto max_framebuffer_mib=1024": for PNG text chunks.
  std::string Describe() const;
};

inline constexpr double kAutoSupersampleStrokePx = 2.0;

// Where the time of one render went (seconds, steady clock, GL work finished in each phase).
struct RenderTimings {
  double draw_s = 0.0;               // upload, rasterisation, MSAA resolve and down-sampling
  double readback_s = 0.0;           // glReadPixels and row flip
  int supersample = 1;               // the factor used
  bool static_layer_reused = false;  // the static layer's samples were copied, not drawn
  int width_px = 0;
  int height_px = 0;
};

// Pixel size of a page: round(width_in · dpi) × round(height_in · dpi).
struct PixelSize {
  int width = 0;
  int height = 0;
};
PixelSize PagePixels(const figure::Page& page);

// Framebuffer bytes for a render of `size` at the given MSAA and supersampling factors; a
// figure with a static layer (figure.h) keeps one more multisampled colour and depth-stencil
// pair, the layer's samples.
std::size_t FramebufferBytes(PixelSize size, int msaa_samples, int supersample,
                             bool static_layer = false);

class Renderer {
 public:
  // Compiles the shader programs in `context` (which must stay alive and current).
  explicit Renderer(RenderContext& context,
                    const std::filesystem::path& font_directory = figure::kDejaVuDirectory);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  figure::Image Render(const figure::Figure& figure, const RenderOptions& options = {},
                       RenderTimings* timings = nullptr);

  const figure::FontSet& fonts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrophase::render
