// Portrait benchmarks (issue 3): all equilibria and the Reeb graph; one orbit with its period
// and ⟨h⟩; a full portrait with 40 orbits (target: well under 10 ms on one core). The scene is
// the issue's: A, B, C = 1, 1.05, 1.1, L = 10, M g e = 2, cosρ = ½, e² Re N1 = 0.4, with d along
// the middle axis (two figure-eights and a seam: 5 families × 8 orbits) or generic.

#include <benchmark/benchmark.h>

#include "portrait/portrait.h"

namespace gyrophase {
namespace {

Energy IssueScene(const Eigen::Vector3d& d) {
  EnergyCoefficients c;
  c.kinetic_moment = 10.0;
  c.gravity_moment = 2.0;
  c.cos_rho = 0.5;
  c.suspension_term = 0.4;
  c.unbalance_direction = d;
  return MakeEnergy(c);
}

const Eigen::Vector3d kMiddleAxis(0.0, 1.0, 0.0);
const Eigen::Vector3d kGeneric(0.3, 0.5, 0.8);

void EquilibriaAndReebGraph(benchmark::State& state, const Eigen::Vector3d& d) {
  const Energy energy = IssueScene(d);
  for (auto _ : state) {
    const EquilibriumSet set = FindEquilibria(energy);
    const ReebGraph graph = BuildReebGraph(energy, set, TraceSeparatrices(energy, set));
    benchmark::DoNotOptimize(graph.families.data());
  }
}
BENCHMARK_CAPTURE(EquilibriaAndReebGraph, middle_axis, kMiddleAxis)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(EquilibriaAndReebGraph, generic, kGeneric)->Unit(benchmark::kMicrosecond);

void EquilibriaOnly(benchmark::State& state, const Eigen::Vector3d& d) {
  const Energy energy = IssueScene(d);
  for (auto _ : state) benchmark::DoNotOptimize(FindEquilibria(energy).equilibria.data());
}
BENCHMARK_CAPTURE(EquilibriaOnly, middle_axis, kMiddleAxis)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(EquilibriaOnly, generic, kGeneric)->Unit(benchmark::kMicrosecond);

// One seam orbit through a point: period and ⟨h⟩, with and without the polyline.
void OneOrbit(benchmark::State& state) {
  const Energy energy = IssueScene(kMiddleAxis);
  OrbitOptions options;
  options.keep_points = state.range(0) != 0;
  const Eigen::Vector3d start(0.6, 0.0, 0.8);
  for (auto _ : state) benchmark::DoNotOptimize(TraceClosedOrbit(energy, start, options).period);
}
BENCHMARK(OneOrbit)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void FullPortrait(benchmark::State& state, const Eigen::Vector3d& d) {
  const Energy energy = IssueScene(d);
  PortraitOptions options;
  options.orbits_per_family = 8;  // 5 families: 40 orbits
  size_t orbits = 0;
  for (auto _ : state) {
    const Portrait portrait = TracePortrait(energy, options);
    orbits = portrait.orbits.size();
    benchmark::DoNotOptimize(portrait.orbits.data());
  }
  state.counters["orbits"] = static_cast<double>(orbits);
}
BENCHMARK_CAPTURE(FullPortrait, middle_axis, kMiddleAxis)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FullPortrait, generic, kGeneric)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrophase

namespace gyrophase {
namespace {

// Scaling law: the portrait's cost against its orbit count (orbits_per_family × 5 families of
// the middle-axis scene) and against the points per orbit (max_point_spacing halved); the
// fitted exponents (bench/run_all.sh) should be 1.
void PortraitScalingOrbits(benchmark::State& state) {
  const Energy energy = IssueScene(kMiddleAxis);
  PortraitOptions options;
  options.orbits_per_family = static_cast<int>(state.range(0));
  std::size_t orbits = 0;
  for (auto _ : state) orbits = TracePortrait(energy, options).orbits.size();
  state.counters["orbits"] = static_cast<double>(orbits);
}
BENCHMARK(PortraitScalingOrbits)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

void PortraitScalingPoints(benchmark::State& state) {
  const Energy energy = IssueScene(kMiddleAxis);
  PortraitOptions options;
  options.orbits_per_family = 8;
  options.orbits.max_point_spacing = 0.03 / static_cast<double>(state.range(0));
  options.orbits.max_point_turn = 0.05 / static_cast<double>(state.range(0));
  std::size_t points = 0;
  for (auto _ : state) {
    const Portrait p = TracePortrait(energy, options);
    points = 0;
    for (const Orbit& o : p.orbits) points += o.points.size();
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(PortraitScalingPoints)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrophase
