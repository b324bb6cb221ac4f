// gyrophase simulate [SCENE] --t-end T [--dt DT] [--csv FILE|-] [--json FILE|-]
//                    [--rtol R] [--atol A] [--method adams|bdf] [--stationary-tol TOL]
// Time history of the averaged equations (docs/model.md §3) from the scene's [spin] state.

#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli/command.h"
#include "cli/provenance.h"
#include "cli/scene_options.h"
#include "cli/validity_guard.h"
#include "dynamics/simulation.h"
#include "io/atomic_output.h"
#include "io/trajectory_output.h"
#include "io/validity_json.h"
#include "model/error.h"
#include "pipeline/scene_problem.h"
#include "pipeline/scene_validity.h"

namespace gyrophase::cli {
namespace {

// Rows of a --json run (all kept in memory, about 0.5 kB each with the JSON tree).
constexpr long kMaxJsonRows = 1'000'000;

struct SimulateArguments {
  std::unique_ptr<SceneCliOptions> scene;
  double t_end = 0.0;
  std::optional<double> dt;
  std::optional<std::string> csv;
  std::optional<std::string> json;
  double rtol = SimulationOptions{}.rtol;
  double atol = SimulationOptions{}.atol;
  std::string method = "adams";
  double stationary_tolerance = 1e-6;
  std::unique_ptr<ValidityGuard> validity;
};

std::string Summary(const Scene& scene, const SceneProblem& problem, const Trajectory& t,
                    const SimulationOptions& options, const Validity& validity) {
  const AveragedObservables& first = t.samples.front().observed;
  const AveragedObservables& last = t.samples.back().observed;
  std::ostringstream out;
  out << std::setprecision(10) << ValidityHeader(validity);
  out << "Simulation of scene '" << scene.name << "' (averaged equations, "
      << IntegratorLibrary(options.method) << " " << ToString(options.method) << ")\n"
      << "  start: Ω = " << problem.omega << " rad/s, L = " << first.L
      << " N·m·s, rho = " << first.rho << " rad, sigma = " << first.sigma << " rad\n"
      << "  end:   t = " << t.end_time << " s (" << ToString(t.termination);
  if (t.stationary_speed) out << " " << *t.stationary_speed << " rad/s";
  out << "), Ω = " << last.omega << " rad/s, rho = " << last.rho << " rad, sigma = " << last.sigma
      << " rad, U2 = " << last.U2 << " J\n"
      << "  " << t.row_count << " rows, " << t.statistics.steps << " steps, "
      << t.statistics.rhs_evaluations << " right-hand side evaluations\n\n"
      << ValidityReport(validity);
  return out.str();
}

}  // namespace

void RegisterSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArguments>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Time history of the averaged equations (docs/model.md §3; kinetic moment in suspension "
      "axes, direction n "
      "of L in body axes) with SUNDIALS (CVODE or ARKODE). Rows: t, L, omega, rho, sigma, nx, "
      "ny, nz, h, "
      "U2; angles in radians.");
  args->scene = std::make_unique<SceneCliOptions>(*cmd);
  cmd->add_option("--t-end", args->t_end, "End time T, s (> 0, at most 1e9)")->required();
  cmd->add_option("--dt", args->dt,
                  "Output interval, s (> 0); default T/1000; at most 1e7 rows (T/DT)");
  cmd->add_option("--csv", args->csv,
                  "Write the rows as CSV to FILE ('-': stdout), as they are computed");
  cmd->add_option("--json", args->json,
                  "Write the run as JSON to FILE ('-': stdout); at most 1e6 rows");
  cmd->add_option("--rtol", args->rtol, "Relative tolerance, in [1e-14, 1e-2]")
      ->capture_default_str();
  cmd->add_option("--atol", args->atol,
                  "Absolute tolerance (> 0) of n; scaled by the initial L for K")
      ->capture_default_str();
  cmd->add_option("--method", args->method,
                  "Integrator: adams (CVODE Adams–Moulton, non-stiff, default), bdf (CVODE BDF, "
                  "stiff) or verner98 (ARKODE explicit Runge–Kutta, Verner 9(8): non-stiff, "
                  "fastest at tight tolerances)")
      ->check(CLI::IsMember({"adams", "bdf", "verner98"}))
      ->capture_default_str();
  cmd->add_option("--stationary-tol", args->stationary_tolerance,
                  "Stop when Ω comes within this relative distance of a stationary speed "
                  "(0: run to T)")
      ->capture_default_str();
  args->validity = std::make_unique<ValidityGuard>(*cmd, ValidityGuard::Policy::kRefuseInvalid);
  cmd->callback([args] {
    if (args->csv && args->json && *args->csv == "-" && *args->json == "-")
      throw InputError(
          "--csv - and --json - both write to stdout; allowed: at most one of "
          "them is '-'");
    RequireDistinctOutputs({{"--csv", args->csv}, {"--json", args->json}});
    const Scene scene = args->scene->Load();
    const Validity validity = ValidityOfScene(scene, ValidityScope::kRotor);
    args->validity->Check(validity);
    const SceneProblem problem = MakeSceneProblem(scene);
    SimulationOptions options;
    options.t_end = args->t_end;
    options.dt = args->dt;
    options.rtol = args->rtol;
    options.atol = args->atol;
    options.method = ParseIntegrationMethod(args->method).value();  // checked by IsMember
    options.stationary_tolerance = args->stationary_tolerance;
    options.stationary_speeds = StationarySpeedValues(problem.analysis);
    ValidateSimulationOptions(options);
    // JSON is column-major: every row is kept until the end, so its row count is bounded.
    const double rows = options.t_end / options.dt.value_or(options.t_end / 1000.0);
    if (args->json && rows > static_cast<double>(kMaxJsonRows))
      throw InputError("--json with --dt " + std::to_string(*options.dt) + " and --t-end " +
                       std::to_string(options.t_end) + ": about " +
                       std::to_string(static_cast<long>(rows)) + " rows; allowed: at most " +
                       std::to_string(kMaxJsonRows) + " rows with --json (--csv streams up to " +
                       std::to_string(kMaxRows) + ")");
    // CSV rows are written as they are computed (memory stays flat); JSON rows are kept.
    std::optional<TrajectoryCsvStream> csv;
    if (args->csv) csv.emplace(*args->csv);
    std::vector<TrajectorySample> kept;
    Trajectory trajectory =
        Simulate(problem.equations, problem.initial, options, [&](const TrajectorySample& row) {
          if (csv) csv->Append(row);
          if (args->json) kept.push_back(row);
        });
    if (csv) csv->Finish();
    if (args->csv && *args->csv != "-")
      WriteTextOutput(io::CsvSidecarPath(*args->csv),
                      io::CsvSidecar(*args->csv, TrajectoryCsvFields(),
                                     Provenance(scene, nlohmann::json::object())));
    if (args->json) {
      const std::size_t row_count = trajectory.row_count;
      std::swap(trajectory.samples, kept);
      nlohmann::json json = TrajectoryJson(trajectory, options, scene.name);
      json["validity"] = ToJson(validity);
      json["provenance"] = Provenance(scene, json.value("units", nlohmann::json::object()));
      WriteTextOutput(*args->json, json.dump() + "\n");
      std::swap(trajectory.samples, kept);
      trajectory.row_count = row_count;
    }
    if (args->csv != "-" && args->json != "-")
      std::cout << Summary(scene, problem, trajectory, options, validity);
    args->validity->Finish(validity);
  });
}

}  // namespace gyrophase::cli
