// The long-run σ drift predicted from the orbit (pipeline/scene_drift.h, portrait/orbit_drift.h)
// against the averaged equations integrated with CVODE (dynamics/simulation.h, the `simulate`
// command's integrator) over 10⁴ nutation periods at the stable stationary speed: σ(t_end) and
// n(t_end) at a t_end that is not a whole number of periods, so the periodic part counts.

#include <gtest/gtest.h>

#include <iostream>

#include "pipeline/scene_drift.h"
#include "portrait/orbit_drift.h"
#include "portrait/portrait.h"
#include "test_scenes.h"

namespace gyrophase {
namespace {

constexpr double kPeriods = 1e4 + 0.37;

// The default scene at its stable stationary speed (50.138 rad/s), without the [portrait]
// overrides: the drift and the simulation then both use the rotor's own L, Mge and e² Re N1.
Scene StationaryScene() {
  Scene scene = testing::DefaultScene();
  scene.spin.omega.reset();  // "stationary"
  scene.portrait = {};
  return scene;
}

// A nearly spherical rotor whose gravity term competes with its inertia splitting; from a start
// between the two saddle levels the orbit is a seam orbit (h changes sign, ⟨h⟩ is small).
Scene SeamScene() {
  Scene scene = StationaryScene();
  scene.rotor.inertia = {1.0, 1.0002, 1.0004};  // kg·m²
  scene.rotor.mean_inertia = scene.rotor.inertia.sum() / 3.0;
  scene.rotor.unbalance = 0.024;  // m
  return scene;
}

struct Comparison {
  double predicted = 0.0, integrated = 0.0;  // σ(t_end), rad
  double n_error = 0.0;                      // |n_predicted − n_integrated| at t_end
  OrbitClass orbit_class = OrbitClass::kCenter;
};

Comparison Compare(const Scene& scene, const std::optional<Eigen::Vector3d>& from, double rtol) {
  const SceneDrift problem = SceneDriftProblem(scene, from);
  PortraitOptions topology;
  topology.orbits_per_family = 0;
  const Portrait portrait = TracePortrait(problem.energy, topology);
  const OrbitDrift drift =
      DriftAlongOrbit(problem.energy, portrait.equilibria, portrait.reeb_graph, problem.n0);
  EXPECT_EQ(drift.start, DriftStart::kOrbit);
  const double t_end = kPeriods * drift.orbit->period;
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
            << " s, t_end = " << t_end << " s (" << kPeriods << " periods), rtol " << rtol
            << ": sigma predicted " << std::setprecision(15) << c.predicted << " rad, integrated "
            << c.integrated << " rad, relative difference " << std::setprecision(3)
            << testing::RelativeError(c.predicted - problem.sigma0, c.integrated - problem.sigma0)
            << "; |n difference| " << c.n_error << "; " << trajectory.statistics.steps
            << " CVODE steps\n";
  return c;
}

// The bound the issue asks for. What limits the agreement is the integration, not the
// prediction: the prediction's error is the period's and ⟨h⟩'s (~1e-13 relative, times 10⁴
// periods in the phase: ~1e-9 T of phase, whose effect on σ is bounded by the periodic part's
// slope), while CVODE's global error in σ = ∫σ' grows like rtol × the number of steps.
constexpr double kRelativeTolerance = 1e-6;

TEST(OrbitDriftSimulation, CentreOrbitOverTenThousandPeriods) {
  const Comparison c = Compare(StationaryScene(), std::nullopt, 1e-12);
  EXPECT_EQ(c.orbit_class, OrbitClass::kCenter);
  EXPECT_LT(testing::RelativeError(c.predicted, c.integrated), kRelativeTolerance);
  EXPECT_LT(c.n_error, 1e-4);
}

TEST(OrbitDriftSimulation, SeamOrbitOverTenThousandPeriods) {
  const Comparison c = Compare(SeamScene(), Eigen::Vector3d(1.0, 0.02, 0.0), 1e-12);
  EXPECT_EQ(c.orbit_class, OrbitClass::kSeam);
  EXPECT_LT(testing::RelativeError(c.predicted, c.integrated), kRelativeTolerance);
  EXPECT_LT(c.n_error, 1e-4);
}

}  // namespace
}  // namespace gyrophase
