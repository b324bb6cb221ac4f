// The stationary regime of an isotropic suspension (docs/model.md §4): at the stable
// stationary speed Im N1 = 0, L and ρ stay put and n moves on a level curve of U2, with
// Adams and with BDF. The orbit itself is checked against the portrait solver in
// portrait_cross_test.cpp.

#include <gtest/gtest.h>

#include <iostream>

#include "test_scenes.h"

namespace gyrophase {
namespace {

struct StationaryRun {
  SceneProblem problem;
  Trajectory trajectory;
};

StationaryRun RunAtStationarySpeed(IntegrationMethod method, double rtol, double t_end) {
  Scene scene = testing::DefaultScene();
  scene.spin.omega.reset();  // "stationary"
  StationaryRun run{MakeSceneProblem(scene), {}};
  SimulationOptions options;
  options.t_end = t_end;
  options.dt = 0.5;  // s, ~7 rows per nutation period
  options.method = method;
  options.rtol = rtol;
  options.atol = rtol * 1e-2;
  options.section_normal = Eigen::Vector3d::UnitX();  // once per nutation period
  run.trajectory = Simulate(run.problem.equations, run.problem.initial, options);
  return run;
}

class StationaryRegime : public ::testing::TestWithParam<std::pair<IntegrationMethod, double>> {};

TEST_P(StationaryRegime, ConservesU2AndTheUnitSphereOverAThousandNutationPeriods) {
  const auto [method, rtol] = GetParam();
  // The nutation period here is 3.3678 s; 3400 s hold more than 1000 of them.
  const StationaryRun run = RunAtStationarySpeed(method, rtol, 3400.0);
  EXPECT_NEAR(run.problem.omega, testing::kFilterStableSpeed, 1e-12 * run.problem.omega);
  ASSERT_GE(run.trajectory.section_crossings.size(), 1001u);
  const auto& samples = run.trajectory.samples;
  const double u0 = samples.front().observed.U2;
  double u2_drift = 0.0, norm_error = 0.0, L_drift = 0.0;
  for (const TrajectorySample& s : samples) {
    u2_drift = std::max(u2_drift, testing::RelativeError(s.observed.U2, u0));
    norm_error = std::max(norm_error, std::abs(s.state.n.norm() - 1.0));
    L_drift = std::max(L_drift, testing::RelativeError(s.observed.L, samples.front().observed.L));
  }
  std::cout << "[ measured ] " << (method == IntegrationMethod::kAdams ? "Adams" : "BDF")
            << " rtol " << rtol << ": U2 drift " << u2_drift << ", max ||n| − 1| " << norm_error
            << ", L drift " << L_drift << ", " << run.trajectory.statistics.steps << " steps\n";
  const double kConservation = 1e-9;  // the requirement, relative for U2
  EXPECT_LT(u2_drift, kConservation);
  EXPECT_LT(norm_error, kConservation);
  EXPECT_LT(L_drift, kConservation);
}

// Adams at the tolerance a user would pick for this; BDF (orders <= 5) needs a tighter one.
INSTANTIATE_TEST_SUITE_P(Methods, StationaryRegime,
                         ::testing::Values(std::make_pair(IntegrationMethod::kAdams, 1e-12),
                                           std::make_pair(IntegrationMethod::kBdf, 1e-13)));

}  // namespace
}  // namespace gyrophase
