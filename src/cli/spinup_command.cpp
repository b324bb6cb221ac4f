// gyrophase spinup [SCENE] [--json FILE|-] [-o FILE.png [figure options]]: the spin-up
// analysis of a scene (paper §2, §4), as a report, JSON, and a plot of Im N1(jΩ).

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/command.h"
#include "cli/figure_options.h"
#include "cli/provenance.h"
#include "cli/scene_options.h"
#include "cli/validity_guard.h"
#include "io/atomic_output.h"
#include "io/spinup_json.h"
#include "pipeline/scene_figures.h"
#include "pipeline/scene_suspension.h"
#include "pipeline/scene_validity.h"

namespace gyrophase::cli {
namespace {

struct SpinupArguments {
  std::unique_ptr<SceneCliOptions> scene;
  std::optional<std::string> json;
  std::optional<std::string> output;
  std::unique_ptr<FigureCliOptions> figure;
  std::unique_ptr<ValidityGuard> validity;
};

std::string Report(const Scene& scene, const SpinUpAnalysis& a, const Validity& validity) {
  std::ostringstream out;
  out << std::setprecision(10) << ValidityHeader(validity);
  out << "Spin-up analysis of scene '" << scene.name << "' ("
      << (a.isotropic ? "isotropic" : "anisotropic") << " suspension), L at rho = " << a.options.rho
      << " rad, sigma = " << a.options.sigma << " rad\n\n";
  out << "Closed loop (poles of (1 + T0²p²)P + κG):\n";
  const char* axes[] = {"x", "y", "z"};
  for (size_t i = 0; i < 3; ++i) {
    const auto& s = a.closed_loop[i];
    out << "  " << axes[i] << ": " << ToString(s.verdict) << ", margin (largest Re) "
        << std::setprecision(6) << s.margin << " 1/s, " << s.poles.size() << " poles\n"
        << std::setprecision(10);
  }
  out << "\nStationary speeds (positive zeros of Im N1(jΩ), certified isolation):\n";
  if (a.torque_vanishes)
    out << "  none: Im N1(jΩ) vanishes identically (no spin torque)\n";
  else if (a.speeds.empty())
    out << "  none: Im N1(jΩ) keeps one sign for all Ω > 0\n";
  for (const auto& s : a.speeds) {
    out << "  Ω = " << std::setprecision(16) << s.omega << std::setprecision(10) << " rad/s  ";
    if (validity.SuspensionHolds())
      out << ToString(s.stability);
    else
      out << "invalid (the suspension does not hold the rotor)";
    if (s.multiplicity > 1) out << " (multiplicity " << s.multiplicity << ")";
    out << "\n";
  }
  out << "\nBands:\n";
  for (const auto& b : a.bands) {
    out << "  " << std::setw(12) << b.from << " .. ";
    if (std::isinf(b.to))
      out << std::setw(12) << "inf";
    else
      out << std::setw(12) << b.to;
    out << " rad/s  " << ToString(b.effect) << "\n";
  }
  if (!a.closed_forms.empty()) {
    out << "\nClosed forms of the paper (corrected, docs/model.md §2):\n";
    for (const auto& c : a.closed_forms)
      out << "  " << c.formula << ": Ω " << (c.approximate ? "≈ " : "= ") << c.omega << " rad/s\n";
  }
  out << "\n" << ValidityReport(validity);
  return out.str();
}

}  // namespace

void RegisterSpinupCommand(CLI::App& app) {
  auto args = std::make_shared<SpinupArguments>();
  CLI::App* cmd = app.add_subcommand(
      "spinup",
      "Spin-up analysis: closed-loop stability per axis, stationary speeds and their "
      "stability, spin-up and braking bands (docs/model.md §2).");
  args->scene = std::make_unique<SceneCliOptions>(*cmd);
  cmd->add_option("--json", args->json, "Write the analysis as JSON to FILE ('-': stdout)");
  cmd->add_option("-o,--output", args->output,
                  "Write the spin-up figure (Im N1 against Omega) as PNG to FILE.png");
  args->figure = std::make_unique<FigureCliOptions>(*cmd, FigureCommand::kSpinUp);
  args->validity = std::make_unique<ValidityGuard>(*cmd, ValidityGuard::Policy::kWarn);
  cmd->callback([args] {
    if (!args->output)
      args->figure->RequireNoneGiven("only with -o FILE.png (without it spinup draws no figure)");
    const FigureRequest request = args->figure->Request();
    RequireDistinctOutputs({{"-o", args->output},
                            {"--json", args->json},
                            {"--layout-report", args->figure->LayoutReport()}});
    std::optional<FigureOutput> png;
    if (args->output)
      png.emplace(*args->output, request,
                  args->figure->LayoutReport());  // a bad path fails before the analysis
    const Scene scene = args->scene->Load();
    const Validity validity = ValidityOfScene(scene, ValidityScope::kRotor);
    args->validity->Check(validity);
    const SpinUpAnalysis analysis = SpinUpOfScene(scene);
    if (png) {
      plot::SpinUpFigureOptions options = SpinUpFigureOptionsOf(request);
      options.invalid_regime = !validity.SuspensionHolds();
      png->Write(plot::SpinUpFigure(analysis, options), FigureProvenance(scene, request));
    }
    if (args->json) {
      nlohmann::json json = ToJson(analysis, validity);
      json["provenance"] = Provenance(scene, {{"omega", "rad/s"},
                                              {"lower", "rad/s"},
                                              {"upper", "rad/s"},
                                              {"from", "rad/s"},
                                              {"to", "rad/s"},
                                              {"slope", "N/m per rad/s"},
                                              {"margin", "1/s"},
                                              {"poles", "1/s"},
                                              {"rho", "rad"},
                                              {"sigma", "rad"}});
      WriteTextOutput(*args->json, json.dump(2) + "\n");
    }
    if (args->json != "-") {
      std::cout << Report(scene, analysis, validity);
      if (png) std::cout << "\n" << png->Written();
    }
    args->validity->Finish(validity);
  });
}

}  // namespace gyrophase::cli
