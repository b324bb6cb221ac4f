#pragma once
// The scene workload shared by the fuzz target (scene_fuzzer.cpp) and the property test
// (scene_properties_test.cpp): one scene text through the computation of every command that
// takes a scene, each as the CLI runs it, and the promises of README.md checked on what each
// writes.
//
//   spinup    SpinUpOfScene + its JSON
//   portrait  TracePortrait (2 orbits per family) + its JSON
//   orbit     OrbitThrough a start point derived from the text (not an equilibrium)
//   simulate  MakeSceneProblem + Simulate over 1 s (at most 20,000 CVODE steps) + its JSON
//   animate   MakeAnimation, view nutation, 1 period in 4 frames (the physics, no pixels)
//   drift     DriftOfScene from the orbit's start point, predicted at 1e6 s + its JSON
//
// Each command's outcome is its CLI exit status: 0, 2 (InputError: the user's mistake or a
// documented limit) or 1 (any other exception: our bug). A command that returns normally but
// writes a non-finite number or a `null` that README.md does not document is a failure too
// (status 1, with the JSON path in the message). The scene is parsed once; a parse error is
// status 2 for every command.

#include <array>
#include <string>
#include <string_view>

namespace gyrophase::fuzz {

inline constexpr std::array<const char*, 6> kCommands = {"spinup",   "portrait", "orbit",
                                                         "simulate", "animate",  "drift"};

struct CommandOutcome {
  int status = 0;       // 0, 2 or 1, as the CLI's exit status
  std::string message;  // the error's text for 1 and 2
};

struct WorkloadResult {
  bool parsed = false;  // the scene parsed and passed its domain checks
  std::array<CommandOutcome, kCommands.size()> commands;
  bool AnyInternalError() const;
  std::string Describe() const;  // one line per command
};

WorkloadResult RunSceneWorkload(std::string_view scene_text);

}  // namespace gyrophase::fuzz
