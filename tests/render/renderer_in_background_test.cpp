// RendererInBackground (render/renderer_in_background.h): the renderer made on a worker thread
// draws what one made on this thread draws, a failure to start reaches Get(), and one never
// asked for is freed without a word. The oracle is a Renderer made directly, the pixels
// compared exactly (the same context kind, the same figure: the same GL work).
#include "render/renderer_in_background.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "figure/demo_figure.h"

namespace gyrophase::render {
namespace {

TEST(RendererInBackground, DrawsThePixelsOfARendererMadeHere) {
  const figure::Figure figure = figure::DemoFigure(2.0, 1.5, 120.0);
  figure::Image direct;
  {
    const auto context = MakeContext(Backend::kOsmesa);
    Renderer renderer(*context);
    direct = renderer.Render(figure);
  }
  RendererInBackground background(Backend::kOsmesa);
  EXPECT_TRUE(background.Get().Render(figure) == direct);
  EXPECT_TRUE(background.Get().Render(figure) == direct);  // Get() again: the same renderer
}

TEST(RendererInBackground, OneNeverAskedForIsFreedQuietly) {
  EXPECT_NO_THROW({ RendererInBackground unused(Backend::kOsmesa); });
}

TEST(RendererInBackground, AFailureToStartIsThrownByGet) {
  ::setenv("GYROPHASE_UNAVAILABLE_GL_LIBRARIES", "1", 1);
  {
    RendererInBackground failing(Backend::kOsmesa);
    EXPECT_THROW(failing.Get(), BackendUnavailable);
    EXPECT_THROW(failing.Get(), BackendUnavailable);  // again, not a crash
  }
  {
    EXPECT_NO_THROW({ RendererInBackground failing_unused(Backend::kOsmesa); });
  }
  ::unsetenv("GYROPHASE_UNAVAILABLE_GL_LIBRARIES");
}

}  // namespace
}  // namespace gyrophase::render
