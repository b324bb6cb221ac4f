// A long run of the averaged equations: the default scene at its stable stationary speed
// (50.138 rad/s, nutation period 3.3678 s) for 10⁴ nutation periods (33 678 s of motion),
// with the output every 10 s. Arguments: the method (IntegrationMethod: 0 Adams, 1 BDF,
// 2 Verner 9(8)) and rtol = atol = 10^(−arg/10). Counters: internal steps, right-hand side
// evaluations, and the nutation periods actually traced (section crossings of n_x = 0).
// Verner at rtol 10^−10.9 delivers the accuracy of Adams at 1e-10 (n and period errors no
// larger; erk_comparison_bench.cpp's BM_Simulate measures them).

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
  options.method = static_cast<IntegrationMethod>(state.range(0));
  options.rtol = std::pow(10.0, -static_cast<double>(state.range(1)) / 10.0);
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
  state.SetLabel(std::string(ToString(options.method)) + " rtol 10^-" +
                 std::to_string(state.range(1) / 10) + "." + std::to_string(state.range(1) % 10));
}

// Adams at the default and a tight tolerance; BDF at the default; Verner at the default and
// at Adams' accuracy.
BENCHMARK(BM_LongRun)
    ->Args({0, 100})
    ->Args({0, 120})
    ->Args({1, 100})
    ->Args({2, 100})
    ->Args({2, 109})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace gyrophase
