#pragma once
// Scene files: TOML (toml++) -> the typed Scene of model/scene.h. The schema and every key's
// allowed range are listed in README.md ("Scene files"). Bad input throws SceneError, whose
// message names the file, line and column, the key, the value and what is allowed, e.g.
//   scene.toml:3:11: [rotor] inertia = [1.0, 1.0, 3.0]: the moments violate the triangle
//   inequality (A + B >= C); allowed: A, B, C > 0 with each at most the sum of the other two
// Overrides ("KEY=VALUE", the command line's --set: io/toml_reader.h) are applied to the TOML
// document before it is read, so every check applies to them; their values are at
// "(from --set)" in messages. Scene::overrides records them and Scene::name names them.

#include <optional>
#include <span>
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

// The name of standard input in messages (Scene::source and Scene::name).
inline constexpr std::string_view kStandardInputName = "<stdin>";

// Parses scene text with `overrides` applied; `source_name` is the path used in messages
// (Scene::source; its file name is Scene::name, followed by " with --set KEY=VALUE" per
// override, in their order). `overrides_option` names the option they came from in messages
// ("(from --set)"; a sweep's points: "--vary"). A top-level [sweep] table is the study of
// `gyrophase sweep` (sweep/sweep_table.h) and is not read here.
Scene ParseScene(std::string_view text, const std::string& source_name,
                 std::span<const std::string> overrides = {},
                 std::string_view overrides_option = "--set");

// The text of a scene and its name in messages: the built-in scene ("default") when no path,
// standard input for "-" (kStandardInputName), else the file (at most kMaxSceneFileBytes).
// Throws SceneError when it cannot be read.
struct SceneText {
  std::string text;
  std::string source;
};
SceneText ReadSceneText(const std::optional<std::string>& path);

// Reads and parses a scene file with `overrides` applied; no path means the built-in default
// scene, "-" standard input (at most kMaxSceneFileBytes, named kStandardInputName).
Scene LoadScene(const std::optional<std::string>& path,
                std::span<const std::string> overrides = {});

}  // namespace gyrophase
