// Which SUNDIALS integrator wins on the 10⁴-period long run of BM_LongRun (the default scene at
// its stable stationary speed, 33 678 s).
//
// BM_Simulate: the product's methods through Simulate (with its radial relaxation of |n|),
// CVODE Adams and Verner 9(8) in ARKODE's ERKStep, at rtol = atol = 10^(−arg/10). Counters:
// steps, right-hand sides, and the accuracy a long run actually delivers against a reference
// run (Adams at rtol 1e-13; BM_Simulate/2/130 is Verner at 1e-13, the reference's check):
// n_error, the distance of the final n (the phase error accumulated over 10⁴ periods);
// Lcosrho_error, the relative error of the final K_z = L cosρ; period_error, the relative
// error of the mean nutation period from the section crossings n_x = 0.
//
// BM_ArkodeErk: ARKODE's built-in explicit tables of order 5 (Dormand–Prince 7_4_5), 6 (Verner
// 8_5_6) and 8 (Fehlberg 13_7_8) on the bare Rates (no radial relaxation: |n| drifts by the
// counters' norm_error, which alone shifts the phase), at rtol 1e-10 and 1e-9.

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

struct LongRun {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // final n
  double Kz = 0.0;                              // final L cosρ, N·m·s
  double period = 0.0;                          // mean time between crossings of n_x = 0, s
  CvodeStatistics statistics;
};

LongRun Run(IntegrationMethod method, double rtol) {
  SimulationOptions options;
  options.t_end = kTEnd;
  options.dt = kTEnd;
  options.rtol = rtol;
  options.atol = rtol;
  options.method = method;
  options.section_normal = Eigen::Vector3d::UnitX();
  const Trajectory t = Simulate(Problem().equations, Problem().initial, options);
  LongRun r;
  r.n = t.samples.back().state.n;
  r.Kz = t.samples.back().state.K.z();
  const auto& c = t.section_crossings;
  r.period = (c.back().t - c.front().t) / static_cast<double>(c.size() - 1);
  r.statistics = t.statistics;
  return r;
}

const LongRun& Reference() {
  static const LongRun r = Run(IntegrationMethod::kAdams, 1e-13);
  return r;
}

const Eigen::Vector3d& ReferenceN() { return Reference().n; }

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
  const Eigen::Vector3d reference = ReferenceN();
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

void BM_Simulate(benchmark::State& state) {
  const auto method = static_cast<IntegrationMethod>(state.range(0));
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(1)) / 10.0);
  const LongRun& reference = Reference();
  LongRun r;
  for (auto _ : state) r = Run(method, rtol);
  state.counters["steps"] = static_cast<double>(r.statistics.steps);
  state.counters["rhs"] = static_cast<double>(r.statistics.rhs_evaluations);
  state.counters["n_error"] = (r.n - reference.n).norm();
  state.counters["Lcosrho_error"] = std::abs(r.Kz / reference.Kz - 1.0);
  state.counters["period_error"] = std::abs(r.period / reference.period - 1.0);
  state.SetLabel(std::string(ToString(method)));
}

constexpr auto kAdams = static_cast<int64_t>(IntegrationMethod::kAdams);
constexpr auto kVerner = static_cast<int64_t>(IntegrationMethod::kVerner98);
BENCHMARK(BM_Simulate)
    ->Args({kAdams, 100})
    ->Args({kAdams, 110})
    ->Args({kVerner, 100})
    ->Args({kVerner, 105})
    ->Args({kVerner, 107})
    ->Args({kVerner, 108})
    ->Args({kVerner, 109})
    ->Args({kVerner, 110})
    ->Args({kVerner, 130})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_ArkodeErk)
    ->Args({ARKODE_DORMAND_PRINCE_7_4_5, 10})
    ->Args({ARKODE_VERNER_8_5_6, 10})
    ->Args({ARKODE_FEHLBERG_13_7_8, 10})
    ->Args({ARKODE_FEHLBERG_13_7_8, 9})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace gyrophase
