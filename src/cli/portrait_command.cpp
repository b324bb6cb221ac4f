// gyrophase portrait [SCENE] [-o FILE.png] [--json FILE|-] [--orbits N | --levels U,...]
// [figure options]: the phase portrait on the kinetic-moment sphere (docs/model.md §4, the paper's
// section 3) as a report, JSON and a figure (portrait.png by default, unless only --json).

#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "cli/command.h"
#include "cli/figure_options.h"
#include "cli/provenance.h"
#include "cli/scene_options.h"
#include "cli/validity_guard.h"
#include "io/atomic_output.h"
#include "io/orbit_csv.h"
#include "io/portrait_json.h"
#include "io/validity_json.h"
#include "pipeline/scene_figures.h"
#include "pipeline/scene_validity.h"
#include "portrait/portrait.h"

namespace gyrophase::cli {
namespace {

struct PortraitArguments {
  std::unique_ptr<SceneCliOptions> scene;
  std::optional<std::string> json;
  bool points = false;
  std::optional<std::string> csv;
  std::optional<std::string> output;
  std::unique_ptr<FigureCliOptions> figure;
  std::unique_ptr<ValidityGuard> validity;
};

std::string Report(const Scene& scene, const Portrait& p, const Validity& validity) {
  std::ostringstream out;
  out << std::setprecision(10) << ValidityHeader(validity);
  out << "Phase portrait of scene '" << scene.name << "': L = " << p.energy.L
      << " N·m·s, U2 = nᵀQn + bᵀn (J), |b| = " << p.energy.b.norm() << " J\n";
  // Which of U2's coefficients the scene's [portrait] table sets instead of its physics.
  std::vector<std::string> overridden;
  if (scene.portrait.kinetic_moment) overridden.push_back("kinetic_moment (L)");
  if (scene.portrait.gravity_moment) overridden.push_back("gravity_moment (M g e)");
  if (scene.portrait.suspension_term) overridden.push_back("suspension_term (e² Re N1)");
  if (!overridden.empty()) {
    out << "Note: the scene's [portrait] table sets";
    for (std::size_t i = 0; i < overridden.size(); ++i)
      out << (i == 0 ? " " : ", ") << overridden[i];
    out << " instead of the rotor and suspension; simulate, spinup and validate use their "
           "physics\n";
  }
  out << "\nEquilibria (sorted by U, J):\n";
  for (size_t i = 0; i < p.equilibria.equilibria.size(); ++i) {
    const Equilibrium& e = p.equilibria.equilibria[i];
    out << "  " << i << ": " << std::setw(6) << ToString(e.type) << "  U = " << e.U << "  n = ("
        << e.n.x() << ", " << e.n.y() << ", " << e.n.z() << ")\n";
  }
  for (const EquilibriumCircle& c : p.equilibria.circles)
    out << "  circle of equilibria (" << ToString(c.type) << "): U = " << c.U
        << ", n·axis = " << c.height << "\n";
  out << "\nSeparatrices:\n";
  if (p.separatrices.empty()) out << "  none\n";
  for (const Separatrix& s : p.separatrices) {
    out << "  saddle " << s.saddle << " at U = " << s.U << ": "
        << (s.homoclinic ? "homoclinic (figure-eight)" : "heteroclinic");
    if (!s.homoclinic) out << " to saddle " << s.to;
    out << "\n";
  }
  out << "\nOrbit families (Reeb graph):\n";
  for (const OrbitFamily& f : p.reeb_graph.families) {
    out << "  " << std::setw(6) << ToString(f.orbit_class) << "  U in (" << f.U_min << ", "
        << f.U_max << ")  around";
    for (int c : f.around) out << " " << c;
    out << "\n";
  }
  out << "\nOrbits: " << p.orbits.size() << " (U in J, period T in s, <h> (1), mean sigma rate)\n";
  for (const Orbit& o : p.orbits) {
    out << "  family " << o.family << "  U = " << o.U << " J  T = " << o.period
        << " s  <h> = " << o.mean_h << "  sigma' = " << o.mean_sigma_rate << " rad/s"
        << (o.h_changes_sign ? "  (h changes sign)" : "") << "\n";
  }
  out << "\n" << ValidityReport(validity);
  return out.str();
}

}  // namespace

void RegisterPortraitCommand(CLI::App& app) {
  auto args = std::make_shared<PortraitArguments>();
  CLI::App* cmd = app.add_subcommand(
      "portrait",
      "Phase portrait on the kinetic-moment sphere: equilibria, separatrices, orbit "
      "families (Reeb graph) and representative orbits with periods and sigma drift "
      "(docs/model.md §4).");
  args->scene = std::make_unique<SceneCliOptions>(*cmd);
  cmd->add_option("--json", args->json, "Write the portrait as JSON to FILE ('-': stdout)");
  cmd->add_option("--csv", args->csv,
                  "Write the orbits as a long-format CSV to FILE (orbit, family, class, s, t, nx, "
                  "ny, nz, h; '-': stdout), with FILE.csv.json describing the columns");
  cmd->add_flag("--points", args->points,
                "With --json: include the orbits' and separatrices' polylines (points, branches)");
  cmd->add_option(
      "-o,--output", args->output,
      "Write the figure as PNG to FILE.png (default: portrait.png, unless only --json)");
  args->figure = std::make_unique<FigureCliOptions>(*cmd, FigureCommand::kPortrait);
  args->validity = std::make_unique<ValidityGuard>(*cmd, ValidityGuard::Policy::kWarn);
  cmd->callback([args] {
    const FigureRequest request = args->figure->Request();
    std::optional<std::string> target = args->output;
    if (!target && !args->json && !args->csv) target = "portrait.png";
    if (!target)  // --json alone: no PNG
      args->figure->RequireNoneGiven(
          "only with -o FILE.png when --json is given (--json alone draws no figure)");
    if (args->csv && args->json && *args->csv == "-" && *args->json == "-")
      throw InputError(
          "--csv - and --json - both write to stdout; allowed: at most one of them is '-'");
    RequireDistinctOutputs({{"-o", target},
                            {"--json", args->json},
                            {"--csv", args->csv},
                            {"--layout-report", args->figure->LayoutReport()}});
    std::optional<FigureOutput> png;
    if (target)
      png.emplace(*target, request,
                  args->figure->LayoutReport());  // a bad path fails before the solve
    const Scene scene = args->scene->Load();
    const Validity validity = ValidityOfScene(scene, ValidityScope::kPortrait);
    args->validity->Check(validity);
    // With a figure, the orbits it draws (chosen by page spacing) are the ones reported.
    const Portrait traced = PortraitOfScene(scene, PortraitOptionsOf(request, png.has_value()));
    const Portrait portrait =
        png ? DrawnPortrait(traced, PortraitFigureOptionsOf(request)) : traced;
    if (png)
      png->Write(plot::PortraitFigure(traced, PortraitFigureOptionsOf(request)),
                 FigureProvenance(scene, request));
    if (args->csv) {
      WriteTextOutput(*args->csv, io::OrbitsCsv(portrait));
      if (*args->csv != "-")
        WriteTextOutput(io::CsvSidecarPath(*args->csv),
                        io::CsvSidecar(*args->csv, io::OrbitsCsvFields(),
                                       Provenance(scene, nlohmann::json::object())));
    }
    if (args->json) {
      nlohmann::json json = ToJson(portrait, args->points);
      json["validity"] = ToJson(validity);
      json["provenance"] = Provenance(scene, PortraitUnits());
      WriteTextOutput(*args->json, json.dump(2) + "\n");
    }
    if (args->json != "-" && args->csv != "-") {
      std::cout << Report(scene, portrait, validity);
      if (png) std::cout << "\n" << png->Written();
    }
    args->validity->Finish(validity);
  });
}

}  // namespace gyrophase::cli
