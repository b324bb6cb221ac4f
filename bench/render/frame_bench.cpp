// One 1280 × 720 nutation frame of the default scene (the animation's static layer reused from
// the previous frame), split: the whole frame; the static layer restored with nothing drawn
// over it (the moving items left out); and the frame drawn without reuse.
#include <benchmark/benchmark.h>

#include "io/scene_file.h"
#include "pipeline/animation.h"
#include "render/renderer.h"

namespace gyrophase {
namespace {

void BM_NutationFrame(benchmark::State& state) {
  const auto context = render::MakeContext(render::Backend::kOsmesa);
  render::Renderer renderer(*context);
  AnimationOptions options;
  const Animation animation = MakeAnimation(LoadScene(std::nullopt), options);
  figure::Figure frame = animation.Frame(150, renderer.fonts());
  if (state.range(0) == 1) frame.items.resize(frame.static_layer.items);
  render::RenderOptions render_options;
  render_options.supersample = 1;
  if (state.range(0) == 2) frame.static_layer.key = 0;
  renderer.Render(frame, render_options);  // keeps the layer
  double draw = 0, readback = 0;
  for (auto _ : state) {
    render::RenderTimings t;
    benchmark::DoNotOptimize(renderer.Render(frame, render_options, &t).rgba.data());
    draw += t.draw_s;
    readback += t.readback_s;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["draw_ms"] = 1e3 * draw / n;
  state.counters["readback_ms"] = 1e3 * readback / n;
  state.counters["items"] = static_cast<double>(frame.items.size());
}
BENCHMARK(BM_NutationFrame)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrophase
