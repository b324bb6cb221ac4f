// `gyrophase validate` on the default scene for 100 nutation periods (337 s of motion, 2680
// spin periods at Ω = 50 rad/s; the nutation period 3.3678 s as in long_run_bench.cpp): the
// un-averaged rotor with the spin resolved, the slow-state estimate every (T − settle)/200, and
// the averaged run beside it. Counters: the un-averaged run's CVODE steps and rhs evaluations.

#include <benchmark/benchmark.h>

#include "dynamics/validation.h"
#include "io/scene_file.h"
#include "pipeline/scene_problem.h"

namespace gyrophase {
namespace {

void BM_Validate100NutationPeriods(benchmark::State& state) {
  const Scene scene = ParseScene(DefaultSceneText(), "default");
  const SceneProblem problem = MakeSceneProblem(scene);
  ValidationOptions options;
  options.t_end = 100 * 3.3678;
  ValidationResult result;
  for (auto _ : state) {
    const FullRotorEquations full(scene.rotor, scene.suspension);
    result = Validate(full, problem.equations, {problem.initial.K, problem.initial.n}, options);
    benchmark::DoNotOptimize(result.max_error_n);
  }
  state.counters["steps"] = static_cast<double>(result.full_statistics.steps);
  state.counters["rhs"] = static_cast<double>(result.full_statistics.rhs_evaluations);
}

BENCHMARK(BM_Validate100NutationPeriods)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace gyrophase
