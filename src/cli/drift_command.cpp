// gyrophase drift [SCENE] [--from x,y,z] [--t-end T] [--json FILE|-]: the long-run σ drift of
// the stationary regime from the orbit of n (docs/model.md §4, portrait/orbit_drift.h).

#include <cmath>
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
#include "io/drift_json.h"
#include "io/validity_json.h"
#include "model/error.h"
#include "pipeline/scene_drift.h"
#include "pipeline/scene_validity.h"

namespace gyrophase::cli {
namespace {

struct DriftArguments {
  std::unique_ptr<SceneCliOptions> scene;
  std::optional<std::string> json;
  std::vector<double> from;
  std::optional<double> t_end;
  std::unique_ptr<ValidityGuard> validity;
};

std::string Vector(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::setprecision(12) << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

std::string Report(const SceneDrift& problem, const std::optional<DriftPrediction>& prediction,
                   const Validity& validity) {
  const EnergyCoefficients& c = problem.coefficients;
  const OrbitDrift& drift = problem.drift;
  const EquilibriumSet& equilibria = problem.portrait.equilibria;
  std::ostringstream out;
  out << ValidityHeader(validity) << std::setprecision(12);
  out << "Stationary regime (isotropic suspension";
  if (problem.omega) out << ", stationary speed Omega = " << *problem.omega << " rad/s";
  out << "):\n  L = " << c.kinetic_moment << " N m s, Mge = " << c.gravity_moment
      << " N m, cos rho = " << c.cos_rho << ", e^2 Re N1 = " << c.suspension_term << " N m\n";
  if (problem.overrides.empty()) {
    out << "  coefficients from the scene's rotor and suspension (as `portrait`, `orbit` and "
           "`simulate`)\n";
  } else {
    out << "  coefficients from [portrait]";
    for (const std::string& key : problem.overrides) out << " " << key;
    out << " (as `portrait` and `orbit`; `simulate` uses the rotor's own)\n";
  }
  out << "Start n = " << Vector(drift.n0) << ", h = " << drift.h0 << ", sigma0 = " << problem.sigma0
      << " rad\n";
  switch (drift.start) {
    case DriftStart::kEquilibrium:
      out << "  n is an equilibrium: it stays there, no period; sigma drifts at the constant "
             "rate\n  sigma rate = -(Mge/L) h = "
          << *drift.mean_sigma_rate << " rad/s\n";
      break;
    case DriftStart::kCentre: {
      const Equilibrium& centre = equilibria.equilibria[static_cast<size_t>(drift.centre)];
      out << "  n lies next to centre " << drift.centre << " (" << ToString(centre.type) << ") at "
          << Vector(centre.n) << ", at a level double precision cannot tell from the centre's: its "
          << "orbit, " << (drift.n0 - centre.n).norm()
          << " rad from the centre, is too small to trace; taken as the centre\n  period T = "
          << *drift.period << " s (the small-orbit limit)\n  sigma rate = -(Mge/L) h_centre = "
          << *drift.mean_sigma_rate << " rad/s\n";
      break;
    }
    case DriftStart::kSeparatrix:
      out << "  n lies on a separatrix: the period is infinite and n tends to a saddle of its "
             "level, where sigma' = -(Mge/L) h_saddle; no prediction of sigma(t)\n";
      for (const OrbitDrift::SaddleLimit& s : drift.saddles)
        out << "  saddle " << s.index << " at " << Vector(s.n) << ": h = " << s.h
            << ", sigma rate = " << s.sigma_rate << " rad/s\n";
      break;
    case DriftStart::kOrbit: {
      const Orbit& o = *drift.orbit;
      out << "  orbit: class " << ToString(o.orbit_class) << ", family " << o.family << ", around";
      for (int centre : o.around)
        out << " " << centre << " ("
            << ToString(equilibria.equilibria[static_cast<size_t>(centre)].type) << ")";
      out << ", U = " << o.U << " J\n  period T = " << o.period << " s\n  <h> = " << o.mean_h
          << " (h in [" << o.h_min << ", " << o.h_max
          << "])\n  mean sigma rate = -(Mge/L)<h> = " << o.mean_sigma_rate
          << " rad/s\n  periodic part P(t) = sigma - sigma0 - rate t in [" << drift.periodic_min
          << ", " << drift.periodic_max << "] rad, peak to peak " << drift.PeriodicAmplitude()
          << " rad\n";
      break;
    }
  }
  if (prediction) {
    out << "sigma(t_end = " << prediction->t << " s) = " << std::setprecision(15)
        << prediction->sigma << std::setprecision(12) << " rad";
    if (drift.period)
      out << " (" << std::floor(prediction->t / *drift.period) << " periods + phase "
          << prediction->phase << " s; periodic part " << prediction->periodic << " rad)";
    out << "\nn(t_end) = " << Vector(prediction->n) << "\n";
  }
  out << "\n" << ValidityReport(validity);
  return out.str();
}

}  // namespace

void RegisterDriftCommand(CLI::App& app) {
  auto args = std::make_shared<DriftArguments>();
  CLI::App* cmd = app.add_subcommand(
      "drift",
      "The long-run sigma drift at the stationary regime from the orbit of n: its class, "
      "period, mean sigma rate, periodic part and sigma(t_end) (docs/model.md §4).");
  args->scene = std::make_unique<SceneCliOptions>(*cmd);
  cmd->add_option("--from", args->from,
                  "Start point x,y,z in body axes (normalised); default: [spin] n")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--t-end", args->t_end, "Predict sigma and n at this time T >= 0 (s)");
  cmd->add_option("--json", args->json, "Write the drift as JSON to FILE ('-': stdout)");
  args->validity = std::make_unique<ValidityGuard>(*cmd, ValidityGuard::Policy::kWarn);
  cmd->callback([args] {
    if (args->t_end && !(std::isfinite(*args->t_end) && *args->t_end >= 0.0)) {
      std::ostringstream message;
      message.precision(17);
      message << "drift: --t-end " << *args->t_end
              << " is not allowed; allowed: a finite time >= 0 s";
      throw InputError(message.str());
    }
    const Scene scene = args->scene->Load();
    const Validity validity = ValidityOfScene(scene, ValidityScope::kPortrait);
    args->validity->Check(validity);
    std::optional<Eigen::Vector3d> from;
    if (!args->from.empty()) from = Eigen::Vector3d(args->from[0], args->from[1], args->from[2]);
    const SceneDrift problem = DriftOfScene(scene, from);
    const OrbitDrift& drift = problem.drift;
    const std::optional<DriftPrediction> prediction =
        args->t_end ? drift.Predict(problem.sigma0, *args->t_end) : std::nullopt;
    if (args->json) {
      auto json = ToJson(drift, problem.sigma0, prediction, problem.coefficients, problem.omega,
                         problem.overrides);
      json["validity"] = ToJson(validity);
      json["provenance"] = Provenance(scene, {{"t", "s"},
                                              {"period", "s"},
                                              {"sigma", "rad"},
                                              {"sigma0", "rad"},
                                              {"mean_sigma_rate", "rad/s"},
                                              {"periodic", "rad"},
                                              {"omega", "rad/s"},
                                              {"U", "J"},
                                              {"h", "1"}});
      WriteTextOutput(*args->json, json.dump(2) + "\n");
    }
    if (args->json != "-") std::cout << Report(problem, prediction, validity);
    args->validity->Finish(validity);
  });
}

}  // namespace gyrophase::cli
