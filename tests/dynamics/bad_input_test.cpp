// Bad input is an InputError whose message names the option or key, the value and what is
// allowed.

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

#include "test_scenes.h"

namespace gyrophase {
namespace {

using testing::InputErrorOf;

void ExpectMentions(const std::string& message, std::initializer_list<std::string> parts) {
  for (const auto& part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

class BadInput : public ::testing::Test {
 protected:
  std::string SimulateWith(const SimulationOptions& options, const AveragedState& initial) const {
    return InputErrorOf([&] { Simulate(problem_.equations, initial, options); });
  }
  std::string SimulateWith(const SimulationOptions& options) const {
    return SimulateWith(options, problem_.initial);
  }
  static SimulationOptions Valid() {
    SimulationOptions o;
    o.t_end = 1.0;
    return o;
  }
  SceneProblem problem_ = MakeSceneProblem(testing::DefaultScene());
};

TEST_F(BadInput, EndTimeMustBePositive) {
  for (double t_end : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    SimulationOptions o = Valid();
    o.t_end = t_end;
    ExpectMentions(SimulateWith(o), {"t_end", "allowed", "> 0"});
  }
}

TEST_F(BadInput, OutputIntervalMustBePositive) {
  SimulationOptions o = Valid();
  o.dt = 0.0;
  ExpectMentions(SimulateWith(o), {"dt = 0", "> 0"});
  o.dt = 1e-9;  // 1e9 rows
  ExpectMentions(SimulateWith(o), {"dt", "rows"});
}

TEST_F(BadInput, TolerancesMustBePositive) {
  for (double rtol : {0.0, -1e-8}) {
    SimulationOptions o = Valid();
    o.rtol = rtol;
    ExpectMentions(SimulateWith(o), {"rtol", "allowed"});
  }
  for (double atol : {0.0, -1e-8}) {
    SimulationOptions o = Valid();
    o.atol = atol;
    ExpectMentions(SimulateWith(o), {"atol", "allowed", "> 0"});
  }
}

TEST_F(BadInput, InitialDirectionMustBeNonZero) {
  AveragedState initial = problem_.initial;
  initial.n = Eigen::Vector3d::Zero();
  ExpectMentions(SimulateWith(Valid(), initial), {"initial n", "[0, 0, 0]", "non-zero"});
  // Through a scene file, the parser rejects it with its position.
  const std::string text = std::string(DefaultSceneText()) + "";
  std::string scene_text = text;
  const std::string key = "n = [0.6, 0.3, 0.74]";
  scene_text.replace(scene_text.find(key), key.size(), "n = [0, 0, 0]");
  ExpectMentions(InputErrorOf([&] { ParseScene(scene_text, "zero_n.toml"); }),
                 {"zero_n.toml:", "n", "zero"});
}

TEST_F(BadInput, MissingInitialDirection) {
  Scene scene = testing::DefaultScene();
  scene.spin.n.reset();
  ExpectMentions(InputErrorOf([&] { MakeSceneProblem(scene); }), {"[spin] n", "allowed"});
}

TEST_F(BadInput, StationaryWithoutAStableStationarySpeed) {
  Scene scene = testing::DefaultScene();
  for (auto& axis : scene.suspension) axis = testing::StaticChannel();  // no filter
  scene.spin.omega.reset();                                             // "stationary"
  const SpinUpAnalysis analysis =
      AnalyzeSpinUp(MakeSuspension(scene), {scene.spin.rho, scene.spin.sigma});
  ASSERT_EQ(analysis.speeds.size(), 1u);
  std::ostringstream speed;
  speed.precision(10);
  speed << analysis.speeds[0].omega;
  ExpectMentions(InputErrorOf([&] { MakeSceneProblem(scene); }),
                 {"stationary", "no stable stationary speed", speed.str() + " rad/s (unstable)"});
}

}  // namespace
}  // namespace gyrophase
