#include "cli/provenance.h"

#include "sweep/sweep_emit.h"

namespace gyrophase::cli {
namespace {

std::string& Stored() {
  static std::string command_line = "gyrophase";
  return command_line;
}

}  // namespace

void SetCommandLine(int argc, char** argv) {
  std::string line = "gyrophase";
  for (int i = 1; i < argc; ++i) line += " " + sweep::ShellQuote(argv[i]);
  Stored() = line;
}

const std::string& CommandLine() { return Stored(); }

nlohmann::json Provenance(const Scene& scene, nlohmann::json units) {
  nlohmann::json p;
  p["gyrophase"] = GYROPHASE_VERSION;
  p["command_line"] = CommandLine();
  p["scene"] = scene.name;
  p["scene_sha256"] = scene.sha256;
  p["set"] = scene.overrides;
  p["units"] = std::move(units);
  return p;
}

nlohmann::json PortraitUnits() {
  return {{"U", "J"},
          {"U_min", "J"},
          {"U_max", "J"},
          {"lambda", "J"},
          {"period", "s"},
          {"mean_sigma_rate", "rad/s"},
          {"mean_h", "1"},
          {"h", "1"},
          {"nx", "1"},
          {"ny", "1"},
          {"nz", "1"},
          {"kinetic_moment", "N m s"},
          {"gravity_moment", "N m"},
          {"suspension_term", "N m"}};
}

}  // namespace gyrophase::cli
