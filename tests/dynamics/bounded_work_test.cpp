// Bounded work on hostile input (issue 11 §2): every integration has a step budget and stops
// early when its mean step projects far past it, as an InputError about the scene; t_end has a
// documented bound; rows can be streamed with the same numbers as the kept ones.

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "dynamics/stationary_regime.h"
#include "io/trajectory_output.h"
#include "pipeline/scene_energy.h"
#include "test_scenes.h"

namespace gyrophase {
namespace {

using testing::InputErrorOf;

// [rotor] unbalance = 1e12 with [suspension] gain = 1e-12: the suspension term e² N1 makes n turn
// on time scales far below the span; before the budget this ran for minutes.
TEST(BoundedWork, TooStiffSceneIsAnInputErrorNamingTheBudget) {
  // Outside the scene domain (the unbalance exceeds the rotor's radius of gyration, so a scene
  // file cannot state it: io/scene_domain.h), but the equations themselves must still stop.
  Scene scene = ParseScene("[spin]\nn = [0.6, 0.3, 0.74]\n", "stiff.toml");
  scene.rotor.unbalance = 1e12;
  for (ChannelParameters& axis : scene.suspension) axis.gain = 1e-12;
  const SceneProblem problem = MakeSceneProblem(scene);
  SimulationOptions o;
  o.t_end = 0.5;
  o.stationary_speeds = StationarySpeedValues(problem.analysis);
  o.stationary_tolerance = 1e-6;
  const std::string message =
      InputErrorOf([&] { Simulate(problem.equations, problem.initial, o); });
  EXPECT_NE(message.find("too stiff for t_end = 0.5 s"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed: at most 10000000 steps"), std::string::npos) << message;
}

TEST(BoundedWork, TheStepBudgetIsTheCallers) {
  const SceneProblem problem = MakeSceneProblem(testing::DefaultScene());
  SimulationOptions o;
  o.t_end = 100.0;
  o.max_steps = 50;
  const std::string message =
      InputErrorOf([&] { Simulate(problem.equations, problem.initial, o); });
  EXPECT_NE(message.find("50 steps of SUNDIALS CVODE reached only t = "), std::string::npos)
      << message;
  EXPECT_NE(message.find("allowed: at most 50 steps"), std::string::npos) << message;
}

TEST(BoundedWork, StationaryRegimeHasAStepBudget) {
  const Scene scene = testing::DefaultScene();
  const Energy energy = EnergyFromScene(scene);
  // A span of 1e7 s of nutation: the projection from the first 10^4 steps refuses it at once.
  const std::string message = InputErrorOf([&] {
    SimulateStationaryRegime(energy, *scene.spin.n, 0.0, {0.0, 1e7});
  });
  EXPECT_NE(message.find("the stationary regime is too fast for a span of 1e+07 s"),
            std::string::npos)
      << message;
}

TEST(BoundedWork, EndTimeIsBounded) {
  const SceneProblem problem = MakeSceneProblem(testing::DefaultScene());
  SimulationOptions o;
  o.t_end = 1e308;  // was a CVODE failure (an internal error): h = 2e138 at t = 0
  const std::string message =
      InputErrorOf([&] { Simulate(problem.equations, problem.initial, o); });
  EXPECT_NE(message.find("t_end = 1"), std::string::npos) << message;
  EXPECT_NE(message.find("at most 1e9"), std::string::npos) << message;
}

TEST(BoundedWork, StreamedRowsAreTheKeptRowsAndTheCsvIsTheSame) {
  const SceneProblem problem = MakeSceneProblem(testing::DefaultScene());
  SimulationOptions o;
  o.t_end = 2.0;
  o.dt = 0.01;
  const Trajectory kept = Simulate(problem.equations, problem.initial, o);
  std::vector<TrajectorySample> streamed;
  const Trajectory summary =
      Simulate(problem.equations, problem.initial, o,
               [&](const TrajectorySample& row) { streamed.push_back(row); });
  ASSERT_EQ(streamed.size(), kept.samples.size());
  EXPECT_EQ(summary.row_count, kept.samples.size());
  EXPECT_EQ(kept.row_count, kept.samples.size());
  ASSERT_EQ(summary.samples.size(), 2u);  // the first and the last row only
  EXPECT_EQ(summary.samples.back().t, kept.samples.back().t);
  EXPECT_EQ(summary.samples.back().observed.U2, kept.samples.back().observed.U2);
  Trajectory rebuilt = summary;
  rebuilt.samples = streamed;
  EXPECT_EQ(TrajectoryCsv(rebuilt), TrajectoryCsv(kept));

  const std::string path = ::testing::TempDir() + "/streamed.csv";
  {
    TrajectoryCsvStream csv(path);
    for (const TrajectorySample& row : streamed) csv.Append(row);
    csv.Finish();
  }
  std::ifstream in(path, std::ios::binary);
  const std::string written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(written, TrajectoryCsv(kept));
}

}  // namespace
}  // namespace gyrophase
