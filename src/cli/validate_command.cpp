// gyrophase validate [SCENE] --t-end T [--window K] [--dt DT] [--settle S] [--spin-phase PHI]
//                    [--from x,y,z] [--rtol R] [--method auto|adams|bdf] [--max-steps N] [--json FILE|-]
//                    [--csv FILE|-] [--allow-invalid] [--strict]
// The averaged equations against the un-averaged rotor (dynamics/validation.h): both from the
// scene's slow state, side by side, and how far apart they are (docs/model.md §7).

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/provenance.h"
#include "cli/scene_options.h"
#include "cli/validity_guard.h"
#include "dynamics/validation.h"
#include "io/atomic_output.h"
#include "io/validation_output.h"
#include "io/validity_json.h"
#include "model/error.h"
#include "pipeline/scene_problem.h"
#include "pipeline/scene_validity.h"

namespace gyrophase::cli {
namespace {

struct ValidateArguments {
  std::unique_ptr<SceneCliOptions> scene;
  ValidationOptions options;
  std::string method = "auto";
  std::optional<std::string> csv;
  std::optional<std::string> json;
  std::vector<double> from;
  std::unique_ptr<ValidityGuard> validity;
};

std::string Report(const Scene& scene, const ValidationRun& run, const Validity& validity) {
  const ValidationResult& r = run.result;
  std::ostringstream out;
  out << ValidityHeader(validity) << std::setprecision(6);
  out << "Validation of scene '" << scene.name
      << "': the averaged equations against the un-averaged rotor (CVODE, "
      << (r.method == IntegrationMethod::kAdams ? "Adams" : "BDF") << ")\n"
      << "  spin period " << r.spin_period << " s; settle " << r.settle << " s; rows "
      << r.rows.size() << " from t = " << r.settle << " to " << run.options.t_end
      << " s; windows of " << run.options.window << " spin periods\n"
      << "  un-averaged: " << r.full_statistics.steps
      << " steps; averaged: " << r.averaged_statistics.steps << " steps; " << std::setprecision(3)
      << run.wall_seconds << " s wall\n"
      << std::setprecision(8) << "\n  change over [settle, t_end]   un-averaged       averaged\n"
      << "    delta L (N·m·s)          " << std::setw(16) << r.full.delta_L << " " << std::setw(16)
      << r.averaged.delta_L << "\n"
      << "    delta rho (rad)          " << std::setw(16) << r.full.delta_rho << " "
      << std::setw(16) << r.averaged.delta_rho << "\n"
      << "    delta sigma (rad)        " << std::setw(16) << r.full.delta_sigma << " "
      << std::setw(16) << r.averaged.delta_sigma << "\n"
      << std::setprecision(3) << "\n  largest difference over the rows: L " << r.max_rel_error_L
      << " (relative), rho " << r.max_error_rho << " rad, sigma " << r.max_error_sigma << " rad, n "
      << r.max_error_n << " rad\n\n"
      << ValidityReport(validity);
  return out.str();
}

}  // namespace

void RegisterValidateCommand(CLI::App& app) {
  auto args = std::make_shared<ValidateArguments>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "The averaged equations against the un-averaged rotor (translation, per-axis regulators, "
      "rigid-body attitude with the spin resolved; docs/model.md §7), from the scene's slow "
      "state: the changes of L, rho, sigma under both and their largest differences.");
  args->scene = std::make_unique<SceneCliOptions>(*cmd);
  cmd->add_option("--t-end", args->options.t_end, "End time T, s (after the settle time)")
      ->required();
  cmd->add_option("--window", args->options.window,
                  "Spin periods per window of the slow-state estimate (3..64)")
      ->capture_default_str();
  cmd->add_option("--dt", args->options.dt, "Row interval, s (> 0); default (T - settle)/200");
  cmd->add_option("--settle", args->options.settle,
                  "Time for the suspension's transient to decay, s (at least half a window); "
                  "default 10 decay times of its slowest pole");
  cmd->add_option("--spin-phase", args->options.spin_phase, "Initial spin phase about L, rad")
      ->capture_default_str();
  cmd->add_option("--rtol", args->options.rtol,
                  "Relative tolerance of the un-averaged run, in [1e-13, 1e-4]")
      ->capture_default_str();
  cmd->add_option("--method", args->method,
                  "Multistep method of the un-averaged run: auto (Adams unless the suspension's "
                  "poles are stiff against the spin, then BDF), adams or bdf")
      ->check(CLI::IsMember({"auto", "adams", "bdf"}))
      ->capture_default_str();
  cmd->add_option("--max-steps", args->options.max_steps,
                  "Step budget of the un-averaged run (CVODE steps, > 0)")
      ->capture_default_str();
  cmd->add_option("--from", args->from,
                  "Initial direction n of L in body axes, x,y,z (instead of the scene's [spin] n)")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--csv", args->csv, "Write the rows as CSV to FILE ('-': stdout)");
  cmd->add_option("--json", args->json, "Write the run as JSON to FILE ('-': stdout)");
  // An unstable axis lets the un-averaged rotor run away (e^(margin·t)) until the step budget
  // is spent: refused before the work, as for simulate.
  args->validity = std::make_unique<ValidityGuard>(*cmd, ValidityGuard::Policy::kRefuseInvalid);
  cmd->callback([args] {
    if (args->csv && args->json && *args->csv == "-" && *args->json == "-")
      throw InputError(
          "--csv - and --json - both write to stdout; allowed: at most one of them is '-'");
    RequireDistinctOutputs({{"--csv", args->csv}, {"--json", args->json}});
    ValidationOptions options = args->options;
    if (args->method != "auto")
      options.method = ParseIntegrationMethod(args->method).value();  // checked by IsMember
    ValidateValidationOptions(options);
    Scene scene = args->scene->Load();
    if (!args->from.empty()) {
      const Eigen::Vector3d n(args->from[0], args->from[1], args->from[2]);
      if (!std::isfinite(n.norm()) || !(n.norm() > 0.0))
        throw InputError("--from " + std::to_string(n.x()) + "," + std::to_string(n.y()) + "," +
                         std::to_string(n.z()) +
                         ": allowed: x,y,z, three finite numbers, not all zero (body axes)");
      scene.spin.n = n;
    }
    const Validity validity = ValidityOfScene(scene, ValidityScope::kRotor);
    args->validity->Check(validity);
    const SceneProblem problem = MakeSceneProblem(scene);
    const auto start = std::chrono::steady_clock::now();
    const FullRotorEquations full(scene.rotor, scene.suspension);
    ValidationRun run;
    run.scene = scene.name;
    run.options = options;
    run.unbalance_direction = problem.equations.Rotor().unbalance_direction.normalized();
    run.result = Validate(full, problem.equations, {problem.initial.K, problem.initial.n}, options);
    run.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (args->csv) WriteTextOutput(*args->csv, ValidationCsv(run));
    if (args->csv && *args->csv != "-")
      WriteTextOutput(io::CsvSidecarPath(*args->csv),
                      io::CsvSidecar(*args->csv, ValidationCsvFields(),
                                     Provenance(scene, nlohmann::json::object())));
    if (args->json) {
      nlohmann::json json = ValidationJson(run);
      json["validity"] = ToJson(validity);
      json["provenance"] = Provenance(scene, {{"t", "s"},
                                              {"L", "N m s"},
                                              {"rho", "rad"},
                                              {"sigma", "rad"},
                                              {"n", "1"},
                                              {"delta_L", "N m s"},
                                              {"delta_rho", "rad"},
                                              {"delta_sigma", "rad"},
                                              {"max_rel_error_L", "1"},
                                              {"max_error_rho", "rad"},
                                              {"max_error_sigma", "rad"},
                                              {"max_error_n", "rad"},
                                              {"settle", "s"},
                                              {"spin_period", "s"}});
      WriteTextOutput(*args->json, json.dump() + "\n");
    }
    if (args->csv != "-" && args->json != "-") std::cout << Report(scene, run, validity);
    args->validity->Finish(validity);
  });
}

}  // namespace gyrophase::cli
