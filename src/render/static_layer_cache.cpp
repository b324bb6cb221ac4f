#include "render/static_layer_cache.h"

#include <utility>

namespace gyrophase::render {
namespace {

// Every sample (colour, depth, stencil) inside `r` of one multisampled framebuffer into another
// of the target's size and format: an exact copy. Leaves `to` bound as GL_FRAMEBUFFER.
void CopySamples(const GlApi& gl, const GlName& from, const GlName& to, const PixelRect& r) {
  gl.Disable(GL_SCISSOR_TEST);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, from.get());
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, to.get());
  if (!r.Empty())
    gl.BlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1,
                       GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT,
                       GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, to.get());
}

}  // namespace

void StaticLayerCache::Keep(const GlApi& gl, const Framebuffers& buffers,
                            const figure::StaticLayer& layer, int stencil_ref) {
  Forget();
  if (samples_.framebuffer.get() == 0) {
    MultisampledTarget made =
        MakeMultisampled(gl, buffers.layout.samples, buffers.target_width(), buffers.band_rows());
    RequireComplete(gl, made.framebuffer, "static-layer");
    samples_ = std::move(made);
  }
  CopySamples(gl, buffers.msaa.framebuffer, samples_.framebuffer,
              {0, 0, buffers.target_width(), buffers.band_rows()});
  gl.BindFramebuffer(GL_FRAMEBUFFER, buffers.msaa.framebuffer.get());
  gl.Check("keeping the static layer");
  key_ = layer.key;
  items_ = layer.items;
  stencil_ref_ = stencil_ref;
}

int StaticLayerCache::Restore(const GlApi& gl, const Framebuffers& buffers,
                              const PixelRect& dirty) const {
  CopySamples(gl, samples_.framebuffer, buffers.msaa.framebuffer, dirty);
  gl.Check("restoring the static layer");
  return stencil_ref_;
}

}  // namespace gyrophase::render
