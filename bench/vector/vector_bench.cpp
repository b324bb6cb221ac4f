// The default portrait's figure written as PDF, SVG and EPS (vector/vector_writer.h): the
// writer alone, from the figure description to the file's bytes in memory (no GL context).
// The figure is built once, as `gyrophase portrait -o FILE.pdf` builds it.
#include <benchmark/benchmark.h>

#include "io/scene_file.h"
#include "pipeline/scene_figures.h"
#include "plot/portrait_figure.h"
#include "vector/vector_writer.h"

namespace gyrophase {
namespace {

const figure::Figure& DefaultFigure() {
  static const figure::Figure figure = [] {
    const FigureRequest request = DefaultFigureRequest(FigureCommand::kPortrait);
    return plot::PortraitFigure(
        PortraitOfScene(LoadScene(std::nullopt), PortraitOptionsOf(request)),
        PortraitFigureOptionsOf(request));
  }();
  return figure;
}

void BM_DefaultPortraitVector(benchmark::State& state, vector::VectorFormat format) {
  const figure::Figure& figure = DefaultFigure();
  const figure::FontSet fonts;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string out = vector::WriteVector(figure, format, {"bench", "bench", ""}, fonts);
    bytes = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["kB"] = static_cast<double>(bytes) / 1024.0;
}

BENCHMARK_CAPTURE(BM_DefaultPortraitVector, pdf, vector::VectorFormat::kPdf)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DefaultPortraitVector, svg, vector::VectorFormat::kSvg)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DefaultPortraitVector, eps, vector::VectorFormat::kEps)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrophase

BENCHMARK_MAIN();
