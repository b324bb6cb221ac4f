// The README's main job at 2048 × 2048 px: the built-in default scene -> portrait -> figure ->
// pixels -> PNG file on disk, timed per phase (steady clock):
//   solve_ms     scene to energy and TracePortrait (equilibria, separatrices, Reeb graph, orbits)
//   figure_ms    PortraitFigure (the figure description, legend text measured with FreeType)
//   render_ms    upload, rasterisation, MSAA resolve, down-sampling (RenderTimings::draw_s)
//   readback_ms  glReadPixels and the row flip (RenderTimings::readback_s)
//   png_ms       libpng encoding
//   write_ms     the atomic write of the file (temporary file beside the target, rename)
// The page is the default 3.5 in square at 2048/3.5 dpi, so the layout is the default one.
// Context creation and shader compilation happen once, before the timed loop (context_ms);
// so does a first render of the same figure (first_render_ms), which a one-shot process such
// as the CLI pays on top of render_ms: llvmpipe compiles its shader variants (about 18 LLVM
// modules, even when Mesa's disk cache has their machine code) and the framebuffers' pages are
// touched for the first time. Two styles: paper (the CLI's default: grey, one-byte PNG rows)
// and color.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "io/atomic_output.h"
#include "io/png.h"
#include "io/scene_file.h"
#include "pipeline/scene_energy.h"
#include "plot/portrait_figure.h"
#include "render/renderer.h"

namespace gyrophase {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

plot::PortraitFigureOptions FigureOptions(figure::StyleName style) {
  plot::PortraitFigureOptions options;
  options.dpi = 2048.0 / options.width_in;
  options.style = figure::MakeStyle(style);
  return options;
}

void BM_DefaultPortraitToPng2048(benchmark::State& state, render::Backend backend,
                                 figure::StyleName style) {
  auto start = Clock::now();
  const auto context = render::MakeContext(backend);
  render::Renderer renderer(*context);
  const double context_s = Since(start);
  {
    PortraitOptions portrait_options;
    portrait_options.orbits_per_family = plot::kFigureOrbitsPerFamily;
    const Portrait portrait =
        TracePortrait(EnergyFromScene(LoadScene(std::nullopt)), portrait_options);
    const figure::Figure figure = plot::PortraitFigure(portrait, FigureOptions(style));
    start = Clock::now();
    renderer.Render(figure);
    state.counters["first_render_ms"] = 1e3 * Since(start);
  }
  const std::string path =
      (std::filesystem::temp_directory_path() / "gyrophase_bench_portrait.png").string();
  double solve = 0.0, build = 0.0, draw = 0.0, readback = 0.0, encode = 0.0, write = 0.0;
  std::size_t bytes = 0;
  int supersample = 0;
  for (auto _ : state) {
    start = Clock::now();
    const Scene scene = LoadScene(std::nullopt);
    PortraitOptions portrait_options;
    portrait_options.orbits_per_family = plot::kFigureOrbitsPerFamily;
    const Portrait portrait = TracePortrait(EnergyFromScene(scene), portrait_options);
    solve += Since(start);

    start = Clock::now();
    const figure::Figure figure = plot::PortraitFigure(portrait, FigureOptions(style));
    build += Since(start);

    render::RenderTimings timings;
    const figure::Image image = renderer.Render(figure, {}, &timings);
    draw += timings.draw_s;
    readback += timings.readback_s;
    supersample = timings.supersample;

    start = Clock::now();
    const std::vector<std::uint8_t> png = io::EncodePng(image, {{"Software", "gyrophase"}});
    encode += Since(start);

    start = Clock::now();
    AtomicFile file(path);
    std::ofstream(file.TemporaryPath(), std::ios::binary)
        .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    file.Commit();
    write += Since(start);
    bytes = png.size();
  }
  std::filesystem::remove(path);
  const double n = static_cast<double>(state.iterations());
  state.counters["context_ms"] = 1e3 * context_s;
  state.counters["solve_ms"] = 1e3 * solve / n;
  state.counters["figure_ms"] = 1e3 * build / n;
  state.counters["render_ms"] = 1e3 * draw / n;
  state.counters["readback_ms"] = 1e3 * readback / n;
  state.counters["png_ms"] = 1e3 * encode / n;
  state.counters["write_ms"] = 1e3 * write / n;
  state.counters["png_kib"] = static_cast<double>(bytes) / 1024.0;
  state.counters["supersample"] = supersample;
}

BENCHMARK_CAPTURE(BM_DefaultPortraitToPng2048, osmesa_paper, render::Backend::kOsmesa,
                  figure::StyleName::kPaper)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_DefaultPortraitToPng2048, osmesa_color, render::Backend::kOsmesa,
                  figure::StyleName::kColor)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace gyrophase

BENCHMARK_MAIN();
