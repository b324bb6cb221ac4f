// Section 4 integrals (docs/model.md §3, paper (4.1), (4.2)) over long runs in which the
// control system changes L by more than 10 %.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

#include "test_scenes.h"

namespace gyrophase {
namespace {

struct IntegralRun {
  double max_relative_drift = 0.0;  // of the integral, over all rows
  double L_change = 0.0;            // |L_end / L_0 − 1|
};

IntegralRun RunAndMeasure(const Scene& scene, double omega0, double t_end,
                          const std::function<double(const AveragedObservables&)>& integral) {
  const SceneProblem problem = MakeSceneProblem(scene);
  SimulationOptions options;
  options.t_end = t_end;
  options.dt = 1.0;  // s
  options.rtol = 1e-12;
  options.atol = 1e-14;
  const Trajectory trajectory =
      Simulate(problem.equations, testing::StateAt(scene, omega0), options);
  IntegralRun run;
  const double reference = integral(trajectory.samples.front().observed);
  for (const TrajectorySample& s : trajectory.samples)
    run.max_relative_drift =
        std::max(run.max_relative_drift, testing::RelativeError(integral(s.observed), reference));
  run.L_change =
      std::abs(trajectory.samples.back().observed.L / trajectory.samples.front().observed.L - 1.0);
  return run;
}

// The integrals hold to the integration error; the issue asks for 1e-8 relative.
constexpr double kIntegralTolerance = 1e-8;
constexpr double kRequiredLChange = 0.10;  // the run must really change L

Scene SceneWithAxes(const ChannelParameters& xy, const ChannelParameters& z) {
  Scene scene = testing::DefaultScene();
  scene.rotor.unbalance = 0.03;  // m: spin-up time ~100 s
  scene.suspension = {xy, xy, z};
  return scene;
}

TEST(SectionFourIntegrals, ControlOnXi3OnlyKeepsLCosRho) {
  // ξ1, ξ2 passive (W1 = W2 real), ξ3 the filtered static regulator; Ω0 = 30 rad/s lies in
  // its spin-up band (25.68, 50.14) rad/s.
  const Scene scene =
      SceneWithAxes(testing::PassiveChannel(), testing::DefaultScene().suspension[2]);
  const IntegralRun run = RunAndMeasure(scene, 30.0, 600.0, [](const AveragedObservables& o) {
    return o.L * std::cos(o.rho);  // (4.1)
  });
  std::cout << "[ measured ] L cos(rho): max relative drift " << run.max_relative_drift
            << ", L changed by " << run.L_change * 100 << " %\n";
  EXPECT_LT(run.max_relative_drift, kIntegralTolerance);
  EXPECT_GT(run.L_change, kRequiredLChange);
}

TEST(SectionFourIntegrals, EqualControlOnXi1Xi2WithoutXi3KeepsLTanRhoSinRho) {
  // W1 = W2 (the filtered static regulator), ξ3 passive (Im W3 = 0).
  const Scene scene =
      SceneWithAxes(testing::DefaultScene().suspension[0], testing::PassiveChannel());
  const IntegralRun run = RunAndMeasure(scene, 30.0, 600.0, [](const AveragedObservables& o) {
    return o.L * std::tan(o.rho) * std::sin(o.rho);  // (4.2)
  });
  std::cout << "[ measured ] L tan(rho) sin(rho): max relative drift " << run.max_relative_drift
            << ", L changed by " << run.L_change * 100 << " %\n";
  EXPECT_LT(run.max_relative_drift, kIntegralTolerance);
  EXPECT_GT(run.L_change, kRequiredLChange);
}

}  // namespace
}  // namespace gyrophase
