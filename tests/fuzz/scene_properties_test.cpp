// Property test over generated scenes (scene_generator.h): every command that takes a scene
// (scene_workload.h) ends with exit status 0 or 2, never 1, and writes only finite numbers and
// the nulls README.md documents. GYROPHASE_PROPERTY_SCENES sets the count (default 3000),
// GYROPHASE_PROPERTY_FIRST the first seed (default 0).

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

#include "fuzz/scene_generator.h"
#include "fuzz/scene_workload.h"

namespace gyrophase::fuzz {
namespace {

int EnvInt(const char* name, int fallback) {
  const char* env = std::getenv(name);
  return env ? std::atoi(env) : fallback;
}

// "fuzz.toml:3:1: [rotor] mass = ...: ..." -> "[rotor] mass"; other messages -> "other".
std::string RefusedKey(const std::string& message) {
  const size_t open = message.find('[');
  if (open == std::string::npos) return "other";
  const size_t end = message.find_first_of("=:", message.find(']', open));
  if (end == std::string::npos) return "other";
  std::string key = message.substr(open, end - open);
  while (!key.empty() && key.back() == ' ') key.pop_back();
  return key;
}

TEST(SceneProperties, EveryCommandEndsWithStatusZeroOrTwo) {
  const int count = EnvInt("GYROPHASE_PROPERTY_SCENES", 3000);
  const int first = EnvInt("GYROPHASE_PROPERTY_FIRST", 0);  // to rerun one scene: its seed
  std::map<std::string, std::map<int, int>> tally;          // command -> status -> scenes
  std::map<std::string, int> refusals;                      // parse errors by key
  int parsed = 0, failures = 0;
  for (int i = first; i < first + count; ++i) {
    const std::string scene = GenerateScene(static_cast<std::uint64_t>(i));
    const WorkloadResult result = RunSceneWorkload(scene);
    parsed += result.parsed;
    if (!result.parsed) ++refusals[RefusedKey(result.commands[0].message)];
    for (size_t c = 0; c < kCommands.size(); ++c) ++tally[kCommands[c]][result.commands[c].status];
    if (result.AnyInternalError() && ++failures <= 20)
      ADD_FAILURE() << "scene " << i << ":\n" << scene << "\n" << result.Describe();
  }
  std::cout << count << " scenes, " << parsed << " within every key's domain\n";
  std::cout << "  scene refusals by key:";
  for (const auto& [key, n] : refusals) std::cout << " " << key << " " << n << ";";
  std::cout << "\n";
  for (const auto& [command, statuses] : tally) {
    std::cout << "  " << command << ":";
    for (const auto& [status, n] : statuses) std::cout << " exit " << status << ": " << n;
    std::cout << "\n";
  }
  EXPECT_EQ(failures, 0);
  // The generator must reach the numerics, not only the parser's refusals.
  EXPECT_GT(parsed, count / 5);
}

}  // namespace
}  // namespace gyrophase::fuzz

namespace gyrophase::fuzz {
namespace {

// Seed 7976 (beyond the default sweep): the default rotor with a gravity moment of −1.3e8 N·m
// and a suspension term of 8.4e7 N·m against an inertia splitting of ~1e2: U2 is nearly a
// function of h, the saddle's curvature ratio is 3.7e-6, and a separatrix branch crosses to
// its neighbour (exit 1 before). It is the separatrix tracer's limit, said as such: exit 2
// naming the ratio, for every command that traces the portrait.
TEST(SceneProperties, ABranchLostNearABifurcationIsTheTracersLimit) {
  const WorkloadResult result = RunSceneWorkload(GenerateScene(7976));
  ASSERT_TRUE(result.parsed);
  for (std::size_t c : {std::size_t{1}, std::size_t{2}, std::size_t{4}}) {
    EXPECT_EQ(result.commands[c].status, 2) << kCommands[c] << ": " << result.commands[c].message;
    EXPECT_NE(result.commands[c].message.find("eigenvalue ratio"), std::string::npos)
        << result.commands[c].message;
  }
}

// Seed 2128: a scene on which CVODE's Adams iteration fails to converge down to the smallest
// step (CV_CONV_FAILURE, exit 1 before): the scene's stiffness, not a bug. simulate ends with
// exit 2, naming the method and suggesting BDF. The scene reaches the failure since a
// rounding-level change of W(jΩ): should another such change move it off, the seeds whose
// message has "too stiff for --method" are the candidates for this test.
TEST(SceneProperties, AnAdamsConvergenceFailureIsTheScenesStiffness) {
  const WorkloadResult result = RunSceneWorkload(GenerateScene(2128));
  ASSERT_TRUE(result.parsed);
  const std::size_t simulate = 3;
  ASSERT_EQ(kCommands[simulate], std::string_view("simulate"));
  const std::string& message = result.commands[simulate].message;
  EXPECT_EQ(result.commands[simulate].status, 2) << message;
  EXPECT_NE(message.find("too stiff for --method adams"), std::string::npos) << message;
  EXPECT_NE(message.find("--method bdf"), std::string::npos) << message;
}

}  // namespace
}  // namespace gyrophase::fuzz
