// Spin-up and braking by the control system (docs/model.md §2, §3): the averaged equations
// against the stationary speeds of the spin-up analysis (spinup/spinup_analysis.h).

#include <gtest/gtest.h>

#include <iostream>

#include "test_scenes.h"

namespace gyrophase {
namespace {

Scene FastSpinUpScene() {
  Scene scene = testing::DefaultScene();
  scene.rotor.unbalance = 0.03;  // m: the spin relaxes with a time constant of ~100 s
  return scene;
}

SimulationOptions LongRun(double t_end) {
  SimulationOptions options;
  options.t_end = t_end;
  options.dt = 5.0;  // s
  options.rtol = 1e-11;
  options.atol = 1e-13;
  return options;
}

double StableSpeed(const SpinUpAnalysis& analysis) {
  const auto stable = analysis.StableSpeeds();
  EXPECT_EQ(stable.size(), 1u);
  return stable.front()->omega;
}

// Ω(t) moves monotonically (allowing rounding-size wiggles at the end) in `direction`.
void ExpectMonotone(const Trajectory& trajectory, double direction, double slack) {
  for (size_t i = 1; i < trajectory.samples.size(); ++i)
    ASSERT_GE(direction *
                  (trajectory.samples[i].observed.omega - trajectory.samples[i - 1].observed.omega),
              -slack)
        << "at t = " << trajectory.samples[i].t;
}

class FilterSpinUp : public ::testing::TestWithParam<double> {};

TEST_P(FilterSpinUp, ConvergesToTheStableStationarySpeed) {
  const Scene scene = FastSpinUpScene();
  const SceneProblem problem = MakeSceneProblem(scene);
  const double target = StableSpeed(problem.analysis);
  EXPECT_NEAR(target, testing::kFilterStableSpeed, 1e-12 * target);  // `gyrophase spinup`
  const double omega0 = GetParam();
  // ~25 time constants: the offset (10 %) shrinks below 1e-10; the check asks 1e-6.
  const Trajectory trajectory =
      Simulate(problem.equations, testing::StateAt(scene, omega0), LongRun(2500.0));
  const double omega_end = trajectory.samples.back().observed.omega;
  std::cout << "[ measured ] from " << omega0 << " rad/s: Ω(t_end) = " << omega_end
            << " rad/s, relative error " << testing::RelativeError(omega_end, target) << "\n";
  const double kConvergence = 1e-6;  // relative, the requirement
  EXPECT_LT(testing::RelativeError(omega_end, target), kConvergence);
  ExpectMonotone(trajectory, omega0 < target ? +1.0 : -1.0, 1e-9 * target);
  EXPECT_EQ(trajectory.termination, Termination::kEndTime);
}

// 45 rad/s lies in the spin-up band (25.68, 50.14), 55 rad/s in the braking band
// (50.14, 72.12) rad/s.
INSTANTIATE_TEST_SUITE_P(FromBelowAndAbove, FilterSpinUp, ::testing::Values(45.0, 55.0));

class StaticRegulator : public ::testing::TestWithParam<double> {};

TEST_P(StaticRegulator, DrivesTheSpinAwayFromItsUnstableSpeed) {
  Scene scene = FastSpinUpScene();
  for (auto& axis : scene.suspension) axis = testing::StaticChannel();
  const SceneProblem problem = MakeSceneProblem(scene);
  ASSERT_EQ(problem.analysis.speeds.size(), 1u);
  ASSERT_EQ(problem.analysis.speeds[0].stability, SpeedStability::kUnstable);
  const double unstable = problem.analysis.speeds[0].omega;  // Ω1 of (2.10), T1 = 0
  const double side = GetParam();                            // −1 below, +1 above
  const double offset0 = 1e-3;                               // relative start offset
  const Trajectory trajectory =
      Simulate(problem.equations, testing::StateAt(scene, unstable * (1.0 + side * offset0)),
               LongRun(900.0));
  const double offset_end = trajectory.samples.back().observed.omega / unstable - 1.0;
  std::cout << "[ measured ] static regulator, Ω1 = " << unstable << " rad/s, start offset "
            << side * offset0 << ", end offset " << offset_end << "\n";
  EXPECT_GT(side * offset_end, 10.0 * offset0);  // moved away by more than 10×, same side
  ExpectMonotone(trajectory, side, 0.0);
}

INSTANTIATE_TEST_SUITE_P(BelowAndAbove, StaticRegulator, ::testing::Values(-1.0, +1.0));

TEST(StationarySpeedEvent, StopsWhenTheSpinEntersTheTolerance) {
  const Scene scene = FastSpinUpScene();
  const SceneProblem problem = MakeSceneProblem(scene);
  SimulationOptions options = LongRun(5000.0);
  options.stationary_speeds = StationarySpeedValues(problem.analysis);
  options.stationary_tolerance = 1e-4;
  const Trajectory trajectory = Simulate(problem.equations, testing::StateAt(scene, 45.0), options);
  ASSERT_EQ(trajectory.termination, Termination::kStationarySpeed);
  const double target = StableSpeed(problem.analysis);
  EXPECT_DOUBLE_EQ(*trajectory.stationary_speed, target);
  EXPECT_LT(trajectory.end_time, options.t_end);
  EXPECT_DOUBLE_EQ(trajectory.samples.back().t, trajectory.end_time);
  // The root of ((Ω − Ωs)/Ωs)² − tol² is located to the integration error.
  const double offset = testing::RelativeError(trajectory.samples.back().observed.omega, target);
  EXPECT_NEAR(offset, options.stationary_tolerance, 1e-6 * options.stationary_tolerance);
  // Started inside the band: no stop.
  options.t_end = 50.0;
  const Trajectory inside = Simulate(problem.equations, testing::StateAt(scene, target), options);
  EXPECT_EQ(inside.termination, Termination::kEndTime);
  EXPECT_DOUBLE_EQ(inside.samples.back().t, 50.0);
}

}  // namespace
}  // namespace gyrophase
