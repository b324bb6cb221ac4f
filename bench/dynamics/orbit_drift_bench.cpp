// The long-run σ drift from the orbit (portrait/orbit_drift.h) on the default scene at its
// stable stationary speed without the [portrait] overrides (the scene BM_LongRun integrates for
// 10⁴ nutation periods, in this executable): the one-time setup (the scene's stationary regime
// with its spin-up analysis, the portrait's topology, the orbit traced once) and the prediction
// of σ(t_end) per query, at times spread over [0, 1e9] s.

#include <benchmark/benchmark.h>

#include "io/scene_file.h"
#include "pipeline/scene_drift.h"

namespace gyrophase {
namespace {

Scene StationaryScene() {
  Scene scene = ParseScene(DefaultSceneText(), "default");
  scene.spin.omega.reset();  // "stationary"
  scene.portrait = {};
  return scene;
}

// Everything before the first prediction, as `gyrophase drift` does it.
void BM_DriftSetup(benchmark::State& state) {
  const Scene scene = StationaryScene();
  for (auto _ : state) {
    const SceneDrift problem = DriftOfScene(scene, std::nullopt);
    benchmark::DoNotOptimize(problem.drift.mean_sigma_rate);
  }
}
BENCHMARK(BM_DriftSetup)->Unit(benchmark::kMillisecond);

// The orbit alone (its trace, the step expansions and the extremes of the periodic part).
void BM_DriftAlongOrbit(benchmark::State& state) {
  const SceneDrift problem = DriftOfScene(StationaryScene(), std::nullopt);
  const Portrait& portrait = problem.portrait;
  for (auto _ : state) {
    const OrbitDrift drift =
        DriftAlongOrbit(problem.energy, portrait.equilibria, portrait.reeb_graph, problem.n0);
    benchmark::DoNotOptimize(drift.mean_sigma_rate);
  }
}
BENCHMARK(BM_DriftAlongOrbit)->Unit(benchmark::kMicrosecond);

// One prediction σ(t_end), n(t_end); t_end cycles through 1024 times up to 1e9 s.
void BM_DriftPredict(benchmark::State& state) {
  const SceneDrift problem = DriftOfScene(StationaryScene(), std::nullopt);
  const OrbitDrift& drift = problem.drift;
  std::vector<double> times(1024);
  for (size_t i = 0; i < times.size(); ++i)
    times[i] = 1e9 * std::pow(0.987, static_cast<double>(i));
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(drift.Predict(problem.sigma0, times[i++ & 1023])->sigma);
  }
  state.counters["taylor_steps"] = static_cast<double>(drift.orbit->steps);
}
BENCHMARK(BM_DriftPredict)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace gyrophase
