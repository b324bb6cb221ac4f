#include "cli/scene_options.h"

#include "io/scene_file.h"

namespace gyrophase::cli {

SceneCliOptions::SceneCliOptions(CLI::App& command) {
  command.add_option("scene", path_,
                     "Scene file (TOML); '-': standard input; default: the built-in scene");
  command
      .add_option("--set", overrides_,
                  "Set a scene value over the file: KEY is its dotted TOML key, VALUE a TOML "
                  "value (suspension.x.kappa=80, 'spin.omega=\"stationary\"'); repeatable, "
                  "applied in order")
      ->type_name("KEY=VALUE")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

Scene SceneCliOptions::Load() const { return LoadScene(path_, overrides_); }

}  // namespace gyrophase::cli
