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

}  // namespace gyrophase::cli
