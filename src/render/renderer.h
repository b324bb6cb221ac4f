#pragma once
// Draws a figure description (figure/figure.h) into pixels. The renderer computes no physics:
// it projects, tessellates and rasterises what the figure says.
//
// Pipeline (OpenGL 3.3 core, all off-screen):
//   1. opaque surfaces of the views -> a depth texture over the whole target (which parts of
//      lines and markers are behind them is decided per vertex from it, so a curve passes
//      behind a silhouette with a clean cut across its width);
//   2. every item in order into a framebuffer with 4x MSAA (lines: screen-space quads with
//      mitred joins and analytic edge coverage; markers: signed-distance shapes; surfaces:
//      Lambert shading; text: FreeType glyph atlas), optionally at `supersample` times the
//      resolution;
//   3. MSAA resolve, box-filter down-sampling, read-back to an RGBA8 Image (top row first).
// Steps 2 and 3 run once per band of the target (render_budget.h, Bands): the items are
// recorded once (vertex streams uploaded, item_painter.h DrawList) and replayed into each
// band's multisampled buffers, which are then resolved and read back into the band's rows of
// the image. A small target is one band.
//
// A figure with a static layer (figure.h StaticLayer) is drawn in one band, in two layers,
// each with its own glyph atlas: the layer's items, whose samples (colour, depth, stencil) are
// kept, then the rest. When the next figure has the same layer key and the same framebuffers,
// its layer's samples are copied back instead of drawn (an animation draws its background
// once), and only under the moving items of this figure and the last (their layout-audit
// boxes, padded): the copy and the resolve then cost the moving items' area, not the target's;
// the pixels are those of the figure drawn in one band without a layer, since the copy is
// exact. The kept samples take a second multisampled colour and depth-stencil pair; where that
// would exceed max_framebuffer_mib the figure is drawn in one layer, in bands, as without a key
// (the same choice for every figure of a size).
//
// Render() conducts; each concept has its file: the options, the supersampling factor and the
// framebuffer memory budget (and whether a static layer fits it), decided before any GL call
// (render_budget.h); the framebuffers (framebuffers.h); drawing per item kind, steps 1 and 2
// (item_painter.h); the kept static layer (static_layer_cache.h); resolve and read-back, step 3
// (readback.h).
//
// Failure: InputError for a figure that cannot be drawn (ValidateFigure) or that needs more
// framebuffer memory than RenderOptions::max_framebuffer_mib or a larger framebuffer than the
// GL allows; std::runtime_error for GL errors.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>

#include "figure/figure.h"
#include "figure/image.h"
#include "figure/text_layout.h"
#include "render/context.h"
#include "render/render_budget.h"

namespace gyrophase::render {

// Where the time of one render went (seconds, steady clock, GL work finished in each phase).
struct RenderTimings {
  double draw_s = 0.0;               // upload, rasterisation, MSAA resolve and down-sampling
  double readback_s = 0.0;           // glReadPixels and row flip
  int supersample = 1;               // the factor used
  bool static_layer_reused = false;  // the static layer's samples were copied, not drawn
  int width_px = 0;
  int height_px = 0;
};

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

  // The same pixels as Render's, handed to `sink` row by row, top row first, as each band is
  // read back: only a band of rows is held (a one-shot PNG need not touch a page-sized image
  // first). sink(y, rgba): page row y, `width` RGBA8 pixels in straight alpha, valid during
  // the call. What the sink throws ends the render and propagates.
  using RowSink = std::function<void(int y, const std::uint8_t* rgba)>;
  void RenderRows(const figure::Figure& figure, const RenderOptions& options, const RowSink& sink,
                  RenderTimings* timings = nullptr);

  const figure::FontSet& fonts() const;

 private:
  // Where a render's rows go, a band at a time: Place(top, rows) gives the memory for page rows
  // [top, top + rows) (top first, the page's width of RGBA8 pixels each), Done(top, rows) is
  // called when they are there. Bands come top band first.
  struct BandOutput {
    virtual std::uint8_t* Place(int top, int rows) = 0;
    virtual void Done(int top, int rows) = 0;

   protected:
    ~BandOutput() = default;
  };
  void Draw(const figure::Figure& figure, const RenderOptions& options, RenderTimings* timings,
            BandOutput& output);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrophase::render
