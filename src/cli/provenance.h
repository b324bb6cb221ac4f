#pragma once
// The "provenance" object of every JSON output of a scene command (spinup, portrait, orbit,
// drift, simulate, validate): what made the file, with no timestamp and no host name, so that
// the same request gives the same bytes:
//   {"gyrophase": VERSION, "command_line": "gyrophase portrait scene.toml --json -",
//    "scene": NAME, "scene_sha256": SHA-256 of the scene text (before --set),
//    "set": ["KEY=VALUE", ...], "units": {QUANTITY: UNIT, ...}}
// The command line is main()'s argv, each argument quoted for a POSIX shell where it needs
// it, the program's path replaced by "gyrophase". (A sweep's outputs carry its canonical
// request instead: their bytes must not depend on --shard, sweep/sweep_output.h.)

#include <nlohmann/json.hpp>
#include <string>

#include "model/scene.h"

namespace gyrophase::cli {

// Called once by main().
void SetCommandLine(int argc, char** argv);
const std::string& CommandLine();

nlohmann::json Provenance(const Scene& scene, nlohmann::json units);

// The units of the portrait's quantities (portrait --json, orbit --json).
nlohmann::json PortraitUnits();

}  // namespace gyrophase::cli
