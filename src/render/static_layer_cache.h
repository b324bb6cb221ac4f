#pragma once
// The static-layer cache (figure.h StaticLayer): the samples (colour, depth, stencil) of the
// static layer drawn last, kept in a multisampled pair of the render target's size, so that
// the next figure with the same key and the same item count has them copied back instead of
// drawn (an animation draws its background once). A copy is a nearest-sample blit between
// framebuffers of one size and format: exact, so the pixels are the same either way.
//
// Only the samples under the moving items are copied back (a dirty rectangle, renderer.cpp):
// the union of where the items after the layer are drawn in this figure and in the previous
// one, which is all that differs from the layer in the multisampled target and in the
// resolved colour; the rest of both still holds the layer (a frame of an animation then costs
// its moving items' area, not the whole target's samples).
//
// The kept pair has the size and samples of the Framebuffers it was kept from: Release the
// cache whenever those are made anew.

#include <cstddef>
#include <cstdint>

#include "figure/figure.h"
#include "render/framebuffers.h"

namespace gyrophase::render {

class StaticLayerCache {
 public:
  // The kept samples are those of `layer`: its key (nonzero) and its item count.
  bool Holds(const figure::StaticLayer& layer) const {
    return key_ != 0 && key_ == layer.key && items_ == layer.items;
  }
  // Copies every sample of buffers.msaa into the kept pair (made on first use) and remembers
  // `layer` with `stencil_ref`, the stencil reference after drawing it; leaves buffers.msaa
  // bound as GL_FRAMEBUFFER. Throws std::runtime_error, keeping nothing, where the pair is
  // incomplete or GL reports an error.
  void Keep(const GlApi& gl, const Framebuffers& buffers, const figure::StaticLayer& layer,
            int stencil_ref);
  // Copies the kept samples inside `dirty` (target pixels) into buffers.msaa (left bound as
  // GL_FRAMEBUFFER) and returns the stencil reference kept with them. Only where Holds(the
  // layer).
  int Restore(const GlApi& gl, const Framebuffers& buffers, const PixelRect& dirty) const;
  // Holds no layer from now on; keeps the pair's memory for the next Keep.
  void Forget() {
    key_ = 0;
    items_ = 0;
    stencil_ref_ = 0;
  }
  // Holds no layer and frees the pair.
  void Release() {
    Forget();
    samples_ = {};
  }

 private:
  std::uint64_t key_ = 0;
  std::size_t items_ = 0;
  int stencil_ref_ = 0;
  MultisampledTarget samples_;
};

}  // namespace gyrophase::render
