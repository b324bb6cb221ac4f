#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "figure/layout_audit.h"
#include "render/framebuffers.h"
#include "render/huge_pages.h"
#include "render/item_painter.h"
#include "render/readback.h"
#include "render/static_layer_cache.h"
#include "render/target_geometry.h"

namespace gyrophase::render {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Where the items after the static layer draw, in target pixels: per item, the union of its
// layout audit's boxes (figure/layout_audit.h: page points, as the renderer places them, every
// part counted as visible since the layer's spheres are left out), grown by twice the widest
// stroke (a mitre reaches at most one stroke width past a joint: the line shader bevels turns
// beyond 120°) and 2 pt, then by 2 px for the anti-aliased fringe, clamped to the target.
std::vector<PixelRect> MovingItemRects(const figure::Figure& figure, const figure::FontSet& fonts,
                                       double px_per_pt, int width, int height) {
  figure::Figure moving;
  moving.page = figure.page;
  moving.views = figure.views;
  const auto first = static_cast<int>(figure.static_layer.items);
  moving.items.assign(figure.items.begin() + first, figure.items.end());
  double widest_pt = 0.0;
  for (const figure::Item& item : moving.items)
    if (const auto* line = std::get_if<figure::Polyline>(&item)) {
      widest_pt = std::max(widest_pt, line->stroke.width_pt);
      if (line->behind) widest_pt = std::max(widest_pt, line->behind->width_pt);
    }
  const double pad_pt = 2.0 * widest_pt + 2.0;
  std::vector<PixelRect> rects(moving.items.size());
  for (const figure::AuditEntry& e : figure::AuditLayout(moving, fonts).entries) {
    if (e.item < 0 || e.item >= static_cast<int>(rects.size())) continue;
    const PixelRect box{
        std::clamp(static_cast<int>(std::floor((e.box.x - pad_pt) * px_per_pt)) - 2, 0, width),
        std::clamp(static_cast<int>(std::floor((e.box.y - pad_pt) * px_per_pt)) - 2, 0, height),
        std::clamp(static_cast<int>(std::ceil((e.box.x + e.box.width + pad_pt) * px_per_pt)) + 2, 0,
                   width),
        std::clamp(static_cast<int>(std::ceil((e.box.y + e.box.height + pad_pt) * px_per_pt)) + 2,
                   0, height)};
    PixelRect& r = rects[static_cast<std::size_t>(e.item)];
    r = r.Empty() ? box
                  : PixelRect{std::min(r.x0, box.x0), std::min(r.y0, box.y0),
                              std::max(r.x1, box.x1), std::max(r.y1, box.y1)};
  }
  return rects;
}

// Rectangles covering `rects` with no two overlapping: overlapping ones are merged into their
// bounding box until none overlap (so no sample is copied twice), empty ones dropped.
std::vector<PixelRect> Disjoint(std::vector<PixelRect> rects) {
  rects.erase(
      std::remove_if(rects.begin(), rects.end(), [](const PixelRect& r) { return r.Empty(); }),
      rects.end());
  const auto overlap = [](const PixelRect& a, const PixelRect& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < rects.size() && !merged; ++j)
        if (overlap(rects[i], rects[j])) {
          rects[i] = {std::min(rects[i].x0, rects[j].x0), std::min(rects[i].y0, rects[j].y0),
                      std::max(rects[i].x1, rects[j].x1), std::max(rects[i].y1, rects[j].y1)};
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
  }
  return rects;
}

}  // namespace

struct Renderer::Impl {
  Impl(RenderContext& ctx, const std::filesystem::path& font_directory)
      : context(ctx), gl(ctx), fonts(font_directory), painter(gl, fonts), resolver(gl) {
    gl.Check("compiling the shader programs");
  }

  // Makes the framebuffers anew (and drops the kept static layer) unless they fit.
  void EnsureFramebuffers(const FramebufferLayout& layout) {
    if (buffers.Fit(layout)) return;
    buffers = {};  // before the new set: both would be in memory
    layer_cache.Release();
    buffers = MakeFramebuffers(gl, layout);
  }

  // Clears the bound band framebuffer to the page's background, depth 1 and stencil 0.
  void ClearBand(const figure::Figure& figure) {
    const figure::Rgba& bg = figure.page.background;
    gl.ClearColor(static_cast<float>(bg.r * bg.a), static_cast<float>(bg.g * bg.a),
                  static_cast<float>(bg.b * bg.a), static_cast<float>(bg.a));
    gl.ClearDepth(1.0);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }

  RenderContext& context;
  GlApi gl;
  figure::FontSet fonts;
  ItemPainter painter;
  SampleResolver resolver;
  Framebuffers buffers;
  StaticLayerCache layer_cache;
  // Where the last layered figure's moving items drew (target pixels).
  std::vector<PixelRect> moving;
};

Renderer::Renderer(RenderContext& context, const std::filesystem::path& font_directory)
    : impl_(std::make_unique<Impl>(context, font_directory)) {}

Renderer::~Renderer() = default;

const figure::FontSet& Renderer::fonts() const { return impl_->fonts; }

void Renderer::Draw(const figure::Figure& figure, const RenderOptions& options,
                    RenderTimings* timings, BandOutput& output) {
  figure::ValidateFigure(figure);
  const RenderPlan plan = PlanRender(figure, options);
  const PixelSize page = plan.page;
  const int factor = plan.supersample;
  const bool layered = plan.static_layer;
  Impl& r = *impl_;
  r.context.MakeCurrent();
  const Clock::time_point start = Clock::now();
  r.EnsureFramebuffers(plan.Layout(options.msaa_samples));
  const TargetFrame frame(figure, figure.page.PixelsPerPoint() * factor);
  const int width = r.buffers.target_width(), height = r.buffers.target_height();
  r.painter.SetTarget(width, height);
  GlApi& gl = r.gl;
  gl.Disable(GL_BLEND);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_STENCIL_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  const Band whole{0, height};
  const figure::StaticLayer& layer = figure.static_layer;
  const bool reuse_layer = layered && r.layer_cache.Holds(layer);
  if (!layered) r.layer_cache.Release();  // its memory is not counted for this render
  if (!reuse_layer) {
    r.layer_cache.Forget();
    // The items after a static layer add no occluders (ValidateFigure): a kept layer's
    // occluder depth is this figure's.
    const DrawList occluders = r.painter.RecordOccluders(figure, frame);
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.buffers.occluder.get());
    gl.Viewport(0, 0, plan.occluder ? width : 1, plan.occluder ? height : 1);
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    r.painter.Replay(occluders, whole);
    gl.Check("drawing the occluders");
  }
  gl.Viewport(0, 0, width, r.buffers.band_rows());
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, r.buffers.occluder_depth.get());

  double draw_s = 0.0, readback_s = 0.0;
  Clock::time_point mark = start;
  const auto lap = [&mark](double& into) {
    const Clock::time_point now = Clock::now();
    into += Seconds(mark, now);
    mark = now;
  };

  if (!layered) {
    // Band by band: every item into the band's samples, resolved and read back.
    r.painter.set_stencil_ref(0);
    const DrawList items = r.painter.Record(figure, frame, 0, figure.items.size());
    // Top band first, so that the page's rows leave in order (the bands are independent:
    // each is cleared and drawn whole).
    const int band_rows = r.buffers.band_rows();
    for (int y0 = (height - 1) / band_rows * band_rows; y0 >= 0; y0 -= band_rows) {
      const Band band{y0, band_rows};
      gl.BindFramebuffer(GL_FRAMEBUFFER, r.buffers.msaa.framebuffer.get());
      gl.Viewport(0, 0, width, band.rows);
      // The down-sampling of the band before left its source on unit 0.
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, r.buffers.occluder_depth.get());
      r.ClearBand(figure);
      r.painter.Replay(items, band);
      gl.Check("drawing the figure");
      r.resolver.Resolve(r.buffers);
      gl.Finish();
      gl.Check("resolving the samples");
      const int rows = (std::min(height, y0 + band.rows) - y0) / factor;
      const int top = page.height - y0 / factor - rows;
      std::uint8_t* const into = output.Place(top, rows);  // its first touch counts as drawing
      lap(draw_s);
      ReadBack(gl, r.buffers, page.width, rows, into);
      lap(readback_s);
      output.Done(top, rows);
      mark = Clock::now();
    }
  } else {
    // One band with the static layer: its samples kept, or copied back under the moving
    // items of this figure and the last (static_layer_cache.h).
    std::vector<PixelRect> moving =
        MovingItemRects(figure, r.fonts, frame.px_per_pt(), width, height);
    std::vector<PixelRect> dirty = moving;
    dirty.insert(dirty.end(), r.moving.begin(), r.moving.end());
    dirty = Disjoint(std::move(dirty));
    r.moving = std::move(moving);
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.buffers.msaa.framebuffer.get());
    if (reuse_layer) {
      int stencil_ref = 0;
      for (const PixelRect& rect : dirty) stencil_ref = r.layer_cache.Restore(gl, r.buffers, rect);
      if (dirty.empty()) stencil_ref = r.layer_cache.Restore(gl, r.buffers, PixelRect{});
      r.painter.set_stencil_ref(stencil_ref);
    } else {
      r.ClearBand(figure);
      r.painter.set_stencil_ref(0);
      r.painter.Replay(r.painter.Record(figure, frame, 0, layer.items), whole);
      r.layer_cache.Keep(gl, r.buffers, layer, r.painter.stencil_ref());
    }
    r.painter.Replay(r.painter.Record(figure, frame, layer.items, figure.items.size()), whole);
    gl.Check("drawing the figure");
    if (reuse_layer)
      for (const PixelRect& rect : dirty) r.resolver.Resolve(r.buffers, rect);
    else
      r.resolver.Resolve(r.buffers);
    gl.Finish();
    gl.Check("resolving the samples");
    std::uint8_t* const into = output.Place(0, page.height);
    lap(draw_s);
    ReadBack(gl, r.buffers, page.width, page.height, into);
    lap(readback_s);
    output.Done(0, page.height);
  }
  if (timings != nullptr) {
    *timings = {draw_s, readback_s, factor, reuse_layer, page.width, page.height};
  }
}

figure::Image Renderer::Render(const figure::Figure& figure, const RenderOptions& options,
                               RenderTimings* timings) {
  // The rows straight into the image (advised huge pages before its first touch), made at the
  // first band, once Draw has checked the page.
  struct IntoImage final : BandOutput {
    const figure::Page* page = nullptr;
    figure::Image image;
    std::uint8_t* Place(int top, int) override {
      if (image.rgba.empty()) {
        const PixelSize size = PagePixels(*page);
        image.width = size.width;
        image.height = size.height;
        const std::size_t bytes =
            4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
        image.rgba.reserve(bytes);
        AdviseHugePages(image.rgba.data(), bytes);
        image.rgba.resize(bytes);
      }
      return image.rgba.data() + 4 * static_cast<std::size_t>(image.width) * top;
    }
    void Done(int, int) override {}
  } output;
  output.page = &figure.page;
  Draw(figure, options, timings, output);
  return std::move(output.image);
}

void Renderer::RenderRows(const figure::Figure& figure, const RenderOptions& options,
                          const RowSink& sink, RenderTimings* timings) {
  // A band of rows at a time through one staging buffer.
  struct ThroughBand final : BandOutput {
    const figure::Page* page = nullptr;
    const RowSink* sink = nullptr;
    std::size_t row_bytes = 0;
    std::vector<std::uint8_t> rows;
    std::uint8_t* Place(int, int count) override {
      if (row_bytes == 0) row_bytes = 4 * static_cast<std::size_t>(PagePixels(*page).width);
      rows.resize(row_bytes * static_cast<std::size_t>(count));
      return rows.data();
    }
    void Done(int top, int count) override {
      for (int i = 0; i < count; ++i) (*sink)(top + i, rows.data() + row_bytes * i);
    }
  } output;
  output.page = &figure.page;
  output.sink = &sink;
  Draw(figure, options, timings, output);
}

}  // namespace gyrophase::render
