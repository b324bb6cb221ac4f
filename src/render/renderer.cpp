#include "render/renderer.h"

#include <chrono>

#include "render/framebuffers.h"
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

}  // namespace

struct Renderer::Impl {
  Impl(RenderContext& ctx, const std::filesystem::path& font_directory)
      : context(ctx), gl(ctx), fonts(font_directory), painter(gl, fonts), resolver(gl) {
    gl.Check("compiling the shader programs");
  }

  // Makes the framebuffers anew (and drops the kept static layer) unless they fit.
  void EnsureFramebuffers(PixelSize page, int samples, int factor) {
    if (buffers.Fit(page, samples, factor)) return;
    buffers = {};  // before the new set: both would be in memory
    layer_cache.Release();
    buffers = MakeFramebuffers(gl, page, samples, factor);
  }

  RenderContext& context;
  GlApi gl;
  figure::FontSet fonts;
  ItemPainter painter;
  SampleResolver resolver;
  Framebuffers buffers;
  StaticLayerCache layer_cache;
};

Renderer::Renderer(RenderContext& context, const std::filesystem::path& font_directory)
    : impl_(std::make_unique<Impl>(context, font_directory)) {}

Renderer::~Renderer() = default;

const figure::FontSet& Renderer::fonts() const { return impl_->fonts; }

figure::Image Renderer::Render(const figure::Figure& figure, const RenderOptions& options,
                               RenderTimings* timings) {
  figure::ValidateFigure(figure);
  const RenderPlan plan = PlanRender(figure, options);
  const PixelSize page = plan.page;
  const int factor = plan.supersample;
  const bool layered = plan.static_layer;
  Impl& r = *impl_;
  r.context.MakeCurrent();
  const Clock::time_point start = Clock::now();
  r.EnsureFramebuffers(page, options.msaa_samples, factor);
  const TargetFrame frame(figure, figure.page.PixelsPerPoint() * factor);
  r.painter.SetTarget(r.buffers.target_width(), r.buffers.target_height());
  GlApi& gl = r.gl;
  gl.Viewport(0, 0, page.width * factor, page.height * factor);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_SCISSOR_TEST);
  gl.Disable(GL_STENCIL_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  const figure::StaticLayer& layer = figure.static_layer;
  const bool reuse_layer = layered && r.layer_cache.Holds(layer);
  if (!layered) r.layer_cache.Release();  // its memory is not counted for this render
  if (!reuse_layer) {
    r.layer_cache.Forget();
    // The items after a static layer add no occluders (ValidateFigure): a kept layer's
    // occluder depth is this figure's.
    r.painter.DrawOccluders(figure, frame, r.buffers.occluder);
    gl.Check("drawing the occluders");
  }

  gl.BindFramebuffer(GL_FRAMEBUFFER, r.buffers.msaa.framebuffer.get());
  if (reuse_layer) {
    r.painter.set_stencil_ref(r.layer_cache.Restore(gl, r.buffers));
  } else {
    const figure::Rgba& bg = figure.page.background;
    gl.ClearColor(static_cast<float>(bg.r * bg.a), static_cast<float>(bg.g * bg.a),
                  static_cast<float>(bg.b * bg.a), static_cast<float>(bg.a));
    gl.ClearDepth(1.0);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    r.painter.set_stencil_ref(0);
  }
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, r.buffers.occluder_depth.get());
  if (!layered) {
    r.painter.DrawItems(figure, frame, 0, figure.items.size());
  } else {
    if (!reuse_layer) {
      r.painter.DrawItems(figure, frame, 0, layer.items);
      r.layer_cache.Keep(gl, r.buffers, layer, r.painter.stencil_ref());
    }
    r.painter.DrawItems(figure, frame, layer.items, figure.items.size());
  }
  gl.Check("drawing the figure");

  r.resolver.Resolve(r.buffers);
  gl.Finish();
  gl.Check("resolving the samples");
  const Clock::time_point drawn = Clock::now();
  figure::Image image = ReadBack(gl, r.buffers);
  const Clock::time_point read = Clock::now();
  if (timings != nullptr) {
    *timings = {Seconds(start, drawn), Seconds(drawn, read), factor,
                reuse_layer,           page.width,           page.height};
  }
  return image;
}

}  // namespace gyrophase::render
