// The resolve program (render/readback.h, shaders/resolve_fragment.glsl) gives the pixels of
// the GL's own multisample resolve. Oracle: glBlitFramebuffer from the same multisampled band
// into the same resolved texture (Mesa's resolve), compared byte for byte. The band is drawn
// as the renderer draws it (render/item_painter.h), with edges at every sub-pixel phase (a
// circle, a translucent stroke, markers), so most edge pixels mix samples of different colours.
// At 2 and 4 samples asked for: llvmpipe makes 4 of 2, and the resolve must average the samples
// the GL made (an average of the first 2 differs by up to 3 levels).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "figure/text_layout.h"
#include "render/context.h"
#include "render/framebuffers.h"
#include "render/item_painter.h"
#include "render/readback.h"
#include "render/target_geometry.h"

namespace gyrophase::render {
namespace {

using figure::Point;

figure::Figure EdgeFigure() {
  figure::Figure figure;
  figure.page = {97 / 72.0, 61 / 72.0, 72.0, figure::kWhite};
  figure.views.push_back(
      {figure::Camera{30.0, 20.0, Point::Zero(), 1.25}, figure::Rect{0.0, 0.0, 97.0, 61.0}});
  figure::Sphere sphere;
  sphere.radius = 0.7;
  sphere.fill = figure::Rgb8(60, 90, 200);
  sphere.shading = {0.7, 0.3, Eigen::Vector3d(-0.4, 0.55, 0.73)};
  figure.items.emplace_back(sphere);
  figure::Polyline stroke;
  for (int k = 0; k <= 50; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 50.0;
    stroke.points.push_back(Point(48.0 + 40.0 * std::cos(a), 30.0 + 25.0 * std::sin(1.5 * a), 0.0));
  }
  stroke.stroke = {figure::Rgba{0.8, 0.1, 0.1, 0.6}, 2.3, {}, 0.0};
  figure.items.emplace_back(stroke);
  figure::MarkerSet markers;
  markers.positions = {Point(12.3, 9.7, 0.0), Point(80.6, 50.2, 0.0)};
  figure.items.emplace_back(markers);
  return figure;
}

figure::Image Read(const GlApi& gl, const Framebuffers& buffers) {
  figure::Image image;
  image.width = buffers.layout.page.width;
  image.height = buffers.layout.page.height;
  image.rgba.resize(4 * static_cast<std::size_t>(image.width) * image.height);
  ReadBack(gl, buffers, image.width, image.height, image.rgba.data());
  return image;
}

TEST(SampleResolve, TheResolveProgramGivesTheGlResolvesPixels) {
  const auto context = MakeContext(Backend::kOsmesa);
  const GlApi gl(*context);
  const figure::FontSet fonts;
  ItemPainter painter(gl, fonts);
  const SampleResolver resolver(gl);
  const figure::Figure figure = EdgeFigure();
  const TargetFrame frame(figure, figure.page.PixelsPerPoint());
  for (const int samples : {2, 4}) {
    const FramebufferLayout layout{{97, 61}, samples, 1, 61, false, false};
    const Framebuffers buffers = MakeFramebuffers(gl, layout);
    ASSERT_TRUE(buffers.msaa.color_is_texture);
    painter.SetTarget(97, 61);
    gl.BindFramebuffer(GL_FRAMEBUFFER, buffers.msaa.framebuffer.get());
    gl.Viewport(0, 0, 97, 61);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, buffers.occluder_depth.get());
    gl.ClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    gl.ClearDepth(1.0);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    painter.set_stencil_ref(0);
    painter.Replay(painter.Record(figure, frame, 0, figure.items.size()), Band{0, 61});
    gl.Check("drawing");

    resolver.Resolve(buffers);
    const figure::Image program = Read(gl, buffers);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, buffers.msaa.framebuffer.get());
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, buffers.resolved.get());
    gl.BlitFramebuffer(0, 0, 97, 61, 0, 0, 97, 61, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    const figure::Image blit = Read(gl, buffers);
    gl.Check("resolving");

    // The comparison means something only where samples differ: count the pixels whose value
    // is none of the colours drawn (a mix of samples).
    int mixed = 0;
    for (int y = 0; y < blit.height; ++y)
      for (int x = 0; x < blit.width; ++x) {
        const std::uint8_t* p = blit.Pixel(x, y);
        if (p[0] != 255 && p[0] != p[2] && p[1] != p[2]) ++mixed;
      }
    EXPECT_GT(mixed, 100) << samples;
    EXPECT_TRUE(program == blit) << samples << " samples";
  }
}

}  // namespace
}  // namespace gyrophase::render
