// Which SUNDIALS integrator wins on the 10⁴-period long run of BM_LongRun (the default scene at
// its stable stationary speed, 33 678 s): CVODE's Adams (the product's method) against
// ARKODE's explicit Runge–Kutta tables of order 5 (Dormand–Prince 7_4_5), 6 (Verner 8_5_6) and
// 8 (Fehlberg 13_7_8), each at rtol = atol (scaled as in dynamics/simulation.cpp) 1e-10 and
// 1e-9. Counters: steps, right-hand sides, and n_error, the distance of the final n from a
// reference run (CVODE Adams at rtol 1e-13): the phase error accumulated over 10⁴ periods, the
// accuracy that a long run actually delivers. The right-hand side is the averaged equations'
// Rates (no radial relaxation: |n| drifts by at most the counters' norm_error).

#include <arkode/arkode_erkstep.h>
#include <benchmark/benchmark.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>

#include "dynamics/simulation.h"
#include "io/scene_file.h"
#include "pipeline/scene_problem.h"

namespace gyrophase {
namespace {

constexpr double kTEnd = 1e4 * 3.3678;  // s: 10⁴ nutation periods (long_run_bench.cpp)

const SceneProblem& Problem() {
  static const SceneProblem problem = [] {
    Scene scene = ParseScene(DefaultSceneText(), "default");
    scene.spin.omega.reset();  // "stationary"
    return MakeSceneProblem(scene);
  }();
  return problem;
}

Eigen::Vector3d CvodeFinal(double rtol, long* steps = nullptr) {
  SimulationOptions options;
  options.t_end = kTEnd;
  options.dt = kTEnd;
  options.rtol = rtol;
  options.atol = rtol;
  const Trajectory t = Simulate(Problem().equations, Problem().initial, options);
  if (steps) *steps = t.statistics.steps;
  return t.samples.back().state.n;
}

const Eigen::Vector3d& Reference() {
  static const Eigen::Vector3d n = CvodeFinal(1e-13);
  return n;
}

struct RhsData {
  const AveragedEquations* equations;
  long calls = 0;
};

int Rhs(sunrealtype, N_Vector y, N_Vector ydot, void* user) {
  auto* d = static_cast<RhsData*>(user);
  ++d->calls;
  const double* v = N_VGetArrayPointer(y);
  double* out = N_VGetArrayPointer(ydot);
  AveragedState s;
  s.K = Eigen::Vector3d(v[0], v[1], v[2]);
  s.n = Eigen::Vector3d(v[3], v[4], v[5]);
  const AveragedRates r = d->equations->Rates(s);
  for (int i = 0; i < 3; ++i) {
    out[i] = r.K_dot[i];
    out[3 + i] = r.n_dot[i];
  }
  return 0;
}

void BM_ArkodeErk(benchmark::State& state) {
  const auto table = static_cast<ARKODE_ERKTableID>(state.range(0));
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(1)));
  const Eigen::Vector3d reference = Reference();
  const AveragedState& s0 = Problem().initial;
  long steps = 0, calls = 0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (auto _ : state) {
    sundials::Context context;
    N_Vector y = N_VNew_Serial(6, context);
    N_Vector atol = N_VClone(y);
    double* v = N_VGetArrayPointer(y);
    double* a = N_VGetArrayPointer(atol);
    const Eigen::Vector3d n0 = s0.n.normalized();
    for (int i = 0; i < 3; ++i) {
      v[i] = s0.K[i];
      v[3 + i] = n0[i];
      a[i] = rtol * s0.K.norm();
      a[3 + i] = rtol;
    }
    RhsData data{&Problem().equations};
    void* memory = ERKStepCreate(Rhs, 0.0, y, context);
    ERKStepSetUserData(memory, &data);
    ERKStepSVtolerances(memory, rtol, atol);
    ERKStepSetTableNum(memory, table);
    ERKStepSetMaxNumSteps(memory, 100'000'000);
    ERKStepSetStopTime(memory, kTEnd);
    double t = 0.0;
    if (ERKStepEvolve(memory, kTEnd, y, &t, ARK_NORMAL) < 0) state.SkipWithError("ERKStepEvolve");
    ERKStepGetNumSteps(memory, &steps);
    calls = data.calls;
    n = Eigen::Vector3d(v[3], v[4], v[5]);
    ERKStepFree(&memory);
    N_VDestroy(atol);
    N_VDestroy(y);
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["rhs"] = static_cast<double>(calls);
  state.counters["n_error"] = (n - reference).norm();
  state.counters["norm_error"] = std::abs(n.norm() - 1.0);
}

void BM_CvodeAdams(benchmark::State& state) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  const Eigen::Vector3d reference = Reference();
  long steps = 0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (auto _ : state) n = CvodeFinal(rtol, &steps);
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["n_error"] = (n - reference).norm();
}

BENCHMARK(BM_CvodeAdams)->Arg(10)->Arg(11)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_ArkodeErk)
    ->Args({ARKODE_DORMAND_PRINCE_7_4_5, 10})
    ->Args({ARKODE_VERNER_8_5_6, 10})
    ->Args({ARKODE_FEHLBERG_13_7_8, 10})
    ->Args({ARKODE_FEHLBERG_13_7_8, 9})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace gyrophase
