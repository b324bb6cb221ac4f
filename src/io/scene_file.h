#pragma once
// Scene files: TOML (toml++) -> the typed Scene of model/scene.h. The schema and every key's
// allowed range are listed in README.md ("Scene files"). Bad input throws SceneError, whose
// message names the file, line and column, the key, the value and what is allowed, e.g.
//   scene.toml:3:11: [rotor] inertia = [1.0, 1.0, 3.0]: the moments violate the triangle
//   inequality (A + B >= C); allowed: A, B, C > 0 with each at most the sum of the other two

#include <optional>
#include <string>
#include <string_view>

#include "model/error.h"
#include "model/scene.h"

namespace gyrophase {

class SceneError : public InputError {
 public:
  using InputError::InputError;
};

// The built-in default scene (assets/scenes/default.toml, embedded at build time).
std::string_view DefaultSceneText();

// Parses scene text; `source_name` is the path used in messages (Scene::source; its file name
// is Scene::name).
Scene ParseScene(std::string_view text, const std::string& source_name);

// Reads and parses a scene file; no path means the built-in default scene.
Scene LoadScene(const std::optional<std::string>& path);

}  // namespace gyrophase
