// A long run of the averaged equations: the default scene at its stable stationary speed
// (50.138 rad/s, nutation period 3.3678 s) for 10⁴ nutation periods (33 678 s of motion),
// with the output every 10 s. Counters: internal steps, right-hand side evaluations, and
// the nutation periods actually traced (section crossings of n_x = 0).

#include <benchmark/benchmark.h>

#include "dynamics/simulation.h"
#include "io/scene_file.h"
#include "pipeline/scene_problem.h"

namespace gyrophase {
namespace {

constexpr double kNutationPeriod = 3.3678;  // s, at the stationary speed (tests/dynamics)
constexpr double kPeriods = 1e4;

void BM_LongRun(benchmark::State& state) {
  Scene scene = ParseScene(DefaultSceneText(), "default");
  scene.spin.omega.reset();  // "stationary"
  const SceneProblem problem = MakeSceneProblem(scene);
  SimulationOptions options;
  options.t_end = kPeriods * kNutationPeriod;
  options.dt = 10.0;
  options.method = state.range(0) == 0 ? IntegrationMethod::kAdams : IntegrationMethod::kBdf;
  options.rtol = std::pow(10.0, -static_cast<double>(state.range(1)));
  options.atol = options.rtol;
  options.section_normal = Eigen::Vector3d::UnitX();
  Trajectory trajectory;
  for (auto _ : state) {
    trajectory = Simulate(problem.equations, problem.initial, options);
    benchmark::DoNotOptimize(trajectory.samples.back().observed.U2);
  }
  state.counters["steps"] = static_cast<double>(trajectory.statistics.steps);
  state.counters["rhs"] = static_cast<double>(trajectory.statistics.rhs_evaluations);
  state.counters["periods"] = static_cast<double>(trajectory.section_crossings.size());
  state.SetLabel((state.range(0) == 0 ? "adams rtol 1e-" : "bdf rtol 1e-") +
                 std::to_string(state.range(1)));
}

// Adams at the default and a tight tolerance; BDF at the default.
BENCHMARK(BM_LongRun)
    ->Args({0, 10})
    ->Args({0, 12})
    ->Args({1, 10})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace gyrophase
