// The long-run σ drift predicted from the orbit (pipeline/scene_drift.h, portrait/orbit_drift.h)
// against the averaged equations integrated with CVODE (dynamics/simulation.h, the `simulate`
// command's integrator) over 10⁴ nutation periods at the stable stationary speed: σ(t_end) and
// n(t_end) at a t_end that is not a whole number of periods, so the periodic part counts.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>

#include "pipeline/scene_drift.h"
#include "portrait/orbit_drift.h"
#include "portrait/portrait.h"
#include "test_scenes.h"

namespace gyrophase {
namespace {

using testing::SeamScene;
using testing::StationaryScene;

struct Comparison {
  double predicted = 0.0, integrated = 0.0;  // σ(t_end), rad
  double n_error = 0.0;                      // |n_predicted − n_integrated| at t_end
  OrbitClass orbit_class = OrbitClass::kCenter;
};

// A point of the seam family's middle level.
Eigen::Vector3d SeamStart(const SceneDrift& problem) {
  const Portrait& portrait = problem.portrait;
  const auto& families = portrait.reeb_graph.families;
  const auto family = std::find_if(families.begin(), families.end(), [](const OrbitFamily& f) {
    return f.orbit_class == OrbitClass::kSeam;
  });
  EXPECT_NE(family, families.end()) << "the portrait of this scene has no seam family";
  if (family == families.end()) return problem.n0;
  return OrbitAtLevel(problem.energy, portrait.equilibria, portrait.reeb_graph,
                      static_cast<int>(family - families.begin()),
                      0.5 * (family->U_min + family->U_max))
      .points.front();
}

// The start: the scene's [spin] n, or (seam) a point of the seam family's middle level.
Comparison Compare(const Scene& scene, bool seam, double periods, double rtol) {
  SceneDrift problem = DriftOfScene(scene, std::nullopt);
  if (seam) problem = DriftOfScene(scene, SeamStart(problem));
  const OrbitDrift& drift = problem.drift;
  EXPECT_EQ(drift.start, DriftStart::kOrbit);
  if (!drift.orbit) return {};
  const double t_end = periods * drift.orbit->period;
  const DriftPrediction predicted = *drift.Predict(problem.sigma0, t_end);

  SceneProblem simulation = MakeSceneProblem(scene);
  simulation.initial.n = drift.n0;
  SimulationOptions options;
  options.t_end = t_end;
  options.dt = t_end;
  options.rtol = rtol;
  options.atol = rtol;
  const Trajectory trajectory = Simulate(simulation.equations, simulation.initial, options);
  const TrajectorySample& end = trajectory.samples.back();
  Comparison c{predicted.sigma, end.observed.sigma, (predicted.n - end.state.n.normalized()).norm(),
               drift.orbit->orbit_class};
  std::cout << "[ measured ] " << ToString(c.orbit_class) << " orbit, T = " << drift.orbit->period
            << " s, t_end = " << t_end << " s (" << periods << " periods), rtol " << rtol
            << ": sigma predicted " << std::setprecision(15) << c.predicted << " rad, integrated "
            << c.integrated << " rad, relative difference " << std::setprecision(3)
            << testing::RelativeError(c.predicted - problem.sigma0, c.integrated - problem.sigma0)
            << "; |n difference| " << c.n_error << "; " << trajectory.statistics.steps
            << " CVODE steps\n";
  return c;
}

// The bound the issue asks for. What limits the agreement is the integration, not the
// prediction: the prediction's error is that of the period and ⟨h⟩ (~1e-13 relative; over 10⁴
// periods ~1e-9 T of phase), while CVODE's phase error grows with the number of steps. The
// difference converges to the prediction as rtol falls (measured, docs/model.md §4): centre
// 8.7e-6, 7.1e-7, 2.8e-7, 1.7e-8 and seam 1.0e-5, 4.0e-7, 2.0e-9, 1.1e-9 for rtol = 1e-10 … 1e-13,
// with |Δn(t_end)| falling alike (centre 2.6e-2 … 5.2e-5). At rtol 1e-12 (as here) the σ
// difference is the phase error times the periodic part's slope (Mge/L)|h − ⟨h⟩|.
constexpr double kRelativeTolerance = 1e-6;

// GYROPHASE_DRIFT_PERIODS (the asan preset: 1000) shortens the run for the sanitizers' time; the
// README's test command runs the 10⁴ periods.
double CentrePeriods() {
  const char* periods = std::getenv("GYROPHASE_DRIFT_PERIODS");
  return (periods != nullptr ? std::atof(periods) : 1e4) + 0.37;
}

TEST(OrbitDriftSimulation, CentreOrbitOverTenThousandPeriods) {
  const Comparison c = Compare(StationaryScene(), false, CentrePeriods(), 1e-12);
  EXPECT_EQ(c.orbit_class, OrbitClass::kCenter);
  EXPECT_LT(testing::RelativeError(c.predicted, c.integrated), kRelativeTolerance);  // 2.8e-7
  EXPECT_LT(c.n_error, 2e-3);  // CVODE's phase error at rtol 1e-12 (8.6e-4 measured)
}

// 10³ periods (5e5 CVODE steps, ~1.5 s; over 10⁴ periods, 5e6 steps and ~13 s, the difference
// is 2.0e-9 and |Δn| 5.8e-5, docs/model.md §4).
TEST(OrbitDriftSimulation, SeamOrbitOverAThousandPeriods) {
  const Comparison c = Compare(SeamScene(), true, 1e3 + 0.37, 1e-12);
  EXPECT_EQ(c.orbit_class, OrbitClass::kSeam);
  EXPECT_LT(testing::RelativeError(c.predicted, c.integrated), kRelativeTolerance);
  EXPECT_LT(c.n_error, 2e-4);  // CVODE's phase error at rtol 1e-12
}

}  // namespace
}  // namespace gyrophase
