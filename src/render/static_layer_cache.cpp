#include "render/static_layer_cache.h"

#include <utility>

namespace gyrophase::render {
namespace {

// Every sample (colour, depth, stencil) of one multisampled framebuffer into another of the
// target's size and format: an exact copy. Leaves `to` bound as GL_FRAMEBUFFER.
void CopySamples(const GlApi& gl, const Framebuffers& buffers, const GlName& from,
                 const GlName& to) {
  const int width = buffers.target_width(), height = buffers.target_height();
  gl.Disable(GL_SCISSOR_TEST);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, from.get());
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, to.get());
  gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                     GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, to.get());
}

}  // namespace

void StaticLayerCache::Keep(const GlApi& gl, const Framebuffers& buffers,
                            const figure::StaticLayer& layer, int stencil_ref) {
  Forget();
  if (samples_.framebuffer.get() == 0) {
    MultisampledTarget made =
        MakeMultisampled(gl, buffers.samples, buffers.target_width(), buffers.target_height());
    RequireComplete(gl, made.framebuffer, "static-layer");
    samples_ = std::move(made);
  }
  CopySamples(gl, buffers, buffers.msaa.framebuffer, samples_.framebuffer);
  gl.BindFramebuffer(GL_FRAMEBUFFER, buffers.msaa.framebuffer.get());
  gl.Check("keeping the static layer");
  key_ = layer.key;
  items_ = layer.items;
  stencil_ref_ = stencil_ref;
}

int StaticLayerCache::Restore(const GlApi& gl, const Framebuffers& buffers) const {
  CopySamples(gl, buffers, samples_.framebuffer, buffers.msaa.framebuffer);
  gl.Check("restoring the static layer");
  return stencil_ref_;
}

}  // namespace gyrophase::render
