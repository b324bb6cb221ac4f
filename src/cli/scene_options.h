#pragma once
// The scene of a command that reads one (spinup, portrait, orbit, drift, simulate, validate,
// animate): the positional SCENE (a scene file; '-': standard input; none: the built-in
// scene) and --set KEY=VALUE, repeatable, set over it in the order given
// (io/scene_file.h, io/toml_reader.h). Usage in a command:
//   auto scene = std::make_unique<SceneCliOptions>(*cmd);
//   ... in the callback:  const Scene s = scene->Load();   // SceneError (exit 2) on bad input

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/scene.h"

namespace gyrophase::cli {

class SceneCliOptions {
 public:
  // Registers SCENE and --set on `command`.
  explicit SceneCliOptions(CLI::App& command);
  SceneCliOptions(const SceneCliOptions&) = delete;
  SceneCliOptions& operator=(const SceneCliOptions&) = delete;

  // After CLI11 has parsed: the scene with the overrides applied.
  Scene Load() const;
  // The positional SCENE (none: the built-in scene) and the --set overrides, as given.
  const std::optional<std::string>& Path() const { return path_; }
  const std::vector<std::string>& Overrides() const { return overrides_; }

 private:
  std::optional<std::string> path_;
  std::vector<std::string> overrides_;
};

}  // namespace gyrophase::cli
