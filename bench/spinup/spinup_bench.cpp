// Spin-up analysis timings: the filtered static regulator of the default scene (isotropic,
// torque numerator of degree 13 after the origin factor), and an anisotropic suspension with
// three distinct channel dynamics (degree ~40).

#include <benchmark/benchmark.h>

#include "spinup/spinup_analysis.h"

namespace gyrophase {
namespace {

ChannelParameters Filtered() {
  ChannelParameters c;
  c.regulator.filter = SelectiveFilter{10.0, 0.02, 0.1};
  return c;
}

void BM_SpinUpFilteredIsotropic(benchmark::State& state) {
  const ChannelParameters c = Filtered();
  const Suspension s({c, c, c}, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(AnalyzeSpinUp(s, {1.0, 0.0}));
}
BENCHMARK(BM_SpinUpFilteredIsotropic)->Unit(benchmark::kMicrosecond);

void BM_SpinUpFilteredAnisotropic(benchmark::State& state) {
  std::array<ChannelParameters, 3> axes{Filtered(), Filtered(), Filtered()};
  axes[1].regulator.tau = 0.25;
  axes[2].regulator.filter->T4 = 0.021;
  const Suspension s(axes, 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(AnalyzeSpinUp(s, {1.0, 0.3}));
}
BENCHMARK(BM_SpinUpFilteredAnisotropic)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrophase
