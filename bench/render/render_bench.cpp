// A 2048 × 2048 px figure (the demo figure, 6.83 in at 300 dpi), timed in three phases:
// render (upload, rasterisation, MSAA resolve), read-back, PNG encoding. Supersampling is
// pinned to 1 so that the numbers describe the 2048² pipeline itself.
#include <benchmark/benchmark.h>

#include "figure/demo_figure.h"
#include "io/png.h"
#include "render/renderer.h"

namespace gyrophase::render {
namespace {

void BM_Render2048(benchmark::State& state, Backend backend) {
  const auto context = MakeContext(backend);
  Renderer renderer(*context);
  const figure::Figure figure = figure::DemoFigure(2048.0 / 300.0, 2048.0 / 300.0, 300.0);
  RenderOptions options;
  options.supersample = 1;
  double draw = 0.0, readback = 0.0, encode = 0.0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    RenderTimings timings;
    const figure::Image image = renderer.Render(figure, options, &timings);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<std::uint8_t> png = io::EncodePng(image, {{"Software", "gyrophase"}});
    encode += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    draw += timings.draw_s;
    readback += timings.readback_s;
    bytes = png.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["render_ms"] = 1e3 * draw / n;
  state.counters["readback_ms"] = 1e3 * readback / n;
  state.counters["png_ms"] = 1e3 * encode / n;
  state.counters["png_kib"] = static_cast<double>(bytes) / 1024.0;
}

BENCHMARK_CAPTURE(BM_Render2048, osmesa, Backend::kOsmesa)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_Render2048, egl, Backend::kEgl)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace gyrophase::render

BENCHMARK_MAIN();
