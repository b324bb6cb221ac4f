// gyrophase orbit [SCENE] (--from x,y,z | --level U [--family K]) [--json FILE|-] [--points]:
// one closed orbit of the portrait (docs/model.md §4): its class, family, period, ⟨h⟩ and σ drift.

#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "cli/command.h"
#include "cli/provenance.h"
#include "cli/scene_options.h"
#include "cli/validity_guard.h"
#include "io/atomic_output.h"
#include "io/portrait_json.h"
#include "io/validity_json.h"
#include "model/error.h"
#include "pipeline/scene_energy.h"
#include "pipeline/scene_validity.h"
#include "portrait/portrait.h"

namespace gyrophase::cli {
namespace {

struct OrbitArguments {
  std::unique_ptr<SceneCliOptions> scene;
  std::optional<std::string> json;
  std::vector<double> from;
  std::optional<double> level;
  std::optional<int> family;
  bool points = false;
  std::unique_ptr<ValidityGuard> validity;
};

// The family for --level: the one given, or the only one holding the level.
int FamilyOf(const ReebGraph& graph, double U, const std::optional<int>& family) {
  if (family) return *family;
  std::vector<int> holding;
  for (size_t i = 0; i < graph.families.size(); ++i)
    if (U > graph.families[i].U_min && U < graph.families[i].U_max)
      holding.push_back(static_cast<int>(i));
  if (holding.size() == 1) return holding[0];
  std::ostringstream message;
  message.precision(17);
  message << "orbit: --level " << U << " lies in " << holding.size() << " families";
  if (!holding.empty()) {
    message << " (";
    for (size_t i = 0; i < holding.size(); ++i) message << (i ? ", " : "") << holding[i];
    message << "); choose one with --family";
  } else {
    message << "; allowed: a level inside some family's (U_min, U_max), between the minimum "
            << graph.critical_levels.front() << " and the maximum " << graph.critical_levels.back()
            << " of U2";
  }
  throw InputError(message.str());
}

std::string Report(const Orbit& o, const Validity& validity) {
  std::ostringstream out;
  out << ValidityHeader(validity) << std::setprecision(12);
  out << "Orbit at U = " << o.U << " J: class " << ToString(o.orbit_class) << ", family "
      << o.family << ", around";
  for (int c : o.around) out << " " << c;
  out << "\n  period T = " << o.period << " s\n  <h> = " << o.mean_h << " (1)"
      << "\n  mean sigma rate = " << o.mean_sigma_rate
      << " rad/s\n  h changes sign: " << (o.h_changes_sign ? "yes" : "no") << " (h in [" << o.h_min
      << ", " << o.h_max << "])\n\n"
      << ValidityReport(validity);
  return out.str();
}

}  // namespace

void RegisterOrbitCommand(CLI::App& app) {
  auto args = std::make_shared<OrbitArguments>();
  CLI::App* cmd = app.add_subcommand(
      "orbit",
      "One closed orbit of the portrait, through a point or at a level: its class, "
      "family, period, <h> and mean sigma drift rate (docs/model.md §4).");
  args->scene = std::make_unique<SceneCliOptions>(*cmd);
  auto* from = cmd->add_option("--from", args->from, "Start point x,y,z in body axes (normalised)")
                   ->delimiter(',')
                   ->expected(3);
  auto* level = cmd->add_option("--level", args->level, "Level U of the orbit");
  cmd->add_option("--family", args->family, "Family index for --level (see `portrait`)")
      ->needs(level);
  from->excludes(level);
  cmd->add_option("--json", args->json, "Write the orbit as JSON to FILE ('-': stdout)");
  cmd->add_flag("--points", args->points, "Include the polyline in the JSON output");
  args->validity = std::make_unique<ValidityGuard>(*cmd, ValidityGuard::Policy::kWarn);
  cmd->callback([args] {
    if (args->from.empty() && !args->level) {
      throw InputError("orbit: give the orbit by --from x,y,z or by --level U");
    }
    const Scene scene = args->scene->Load();
    const Validity validity = ValidityOfScene(scene, ValidityScope::kPortrait);
    args->validity->Check(validity);
    const Energy energy = EnergyFromScene(scene);
    PortraitOptions options;
    options.orbits_per_family = 0;
    const Portrait portrait = TracePortrait(energy, options);
    const Orbit orbit =
        args->level
            ? OrbitAtLevel(energy, portrait.equilibria, portrait.reeb_graph,
                           FamilyOf(portrait.reeb_graph, *args->level, args->family), *args->level)
            : OrbitThrough(energy, portrait.equilibria, portrait.reeb_graph,
                           Eigen::Vector3d(args->from[0], args->from[1], args->from[2]));
    if (args->json) {
      nlohmann::json json = ToJson(orbit, args->points);
      json["validity"] = ToJson(validity);
      json["provenance"] = Provenance(scene, PortraitUnits());
      WriteTextOutput(*args->json, json.dump(2) + "\n");
    }
    if (args->json != "-") std::cout << Report(orbit, validity);
    args->validity->Finish(validity);
  });
}

}  // namespace gyrophase::cli
