#include "fuzz/scene_workload.h"

#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io/drift_json.h"
#include "io/portrait_json.h"
#include "io/scene_file.h"
#include "io/spinup_json.h"
#include "io/trajectory_output.h"
#include "io/validity_json.h"
#include "model/error.h"
#include "pipeline/animation.h"
#include "pipeline/scene_drift.h"
#include "pipeline/scene_energy.h"
#include "pipeline/scene_figures.h"
#include "pipeline/scene_problem.h"
#include "pipeline/scene_validity.h"
#include "portrait/portrait.h"

namespace gyrophase::fuzz {
namespace {

using nlohmann::json;

// A JSON value the README does not allow: thrown from inside a command, reported as status 1.
class BrokenPromise : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The JSON paths (array indices written as *) where README.md documents a `null`; a
// non-finite double is written as `null` by the JSON writer, so it counts as one.
using NullPaths = std::vector<std::string>;
const NullPaths kSpinupNulls = {"/bands/*/to", "/stationary_speeds/*/slope",
                                "/validity/averaging/suspension_bandwidth/value"};
const NullPaths kValidityNulls = {"/averaging/suspension_bandwidth/value"};
const NullPaths kPortraitNulls = {"/separatrices/*/to", "/families/*/lower", "/families/*/upper"};
const NullPaths kDriftNulls = {"/regime/omega", "/orbit",           "/period",
                               "/centre",       "/mean_sigma_rate", "/prediction"};
const NullPaths kNoNulls = {};

void CheckJson(const json& j, const std::string& path, const NullPaths& allowed) {
  const bool is_null = j.is_null() || (j.is_number_float() && !std::isfinite(j.get<double>()));
  if (is_null) {
    for (const std::string& p : allowed)
      if (p == path) return;
    throw BrokenPromise("undocumented null (or non-finite number) at " + path);
  }
  if (j.is_array()) {
    for (const json& e : j) CheckJson(e, path + "/*", allowed);
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      CheckJson(it.value(), path + "/" + it.key(), allowed);
  }
}

// One command as the CLI runs it: the exit status its exception would give.
CommandOutcome Run(const std::function<void()>& command) {
  try {
    command();
    return {0, ""};
  } catch (const InputError& e) {
    return {2, e.what()};
  } catch (const std::exception& e) {
    return {1, e.what()};
  }
}

// A start point for `orbit`, fixed by the text (FNV-1a), spread over the sphere.
Eigen::Vector3d StartPoint(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  const double u = static_cast<double>(h >> 11) / 9007199254740992.0;  // [0, 1)
  const double v = static_cast<double>((h * 2654435761ull) >> 11) / 9007199254740992.0;
  const double z = 2.0 * u - 1.0, phi = 2.0 * M_PI * v, r = std::sqrt(1.0 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace

bool WorkloadResult::AnyInternalError() const {
  for (const CommandOutcome& c : commands)
    if (c.status == 1) return true;
  return false;
}

std::string WorkloadResult::Describe() const {
  std::ostringstream out;
  for (size_t i = 0; i < commands.size(); ++i)
    out << kCommands[i] << ": exit " << commands[i].status
        << (commands[i].message.empty() ? "" : " (" + commands[i].message + ")") << "\n";
  return out.str();
}

WorkloadResult RunSceneWorkload(std::string_view scene_text) {
  WorkloadResult result;
  std::optional<Scene> scene;
  const CommandOutcome parse = Run([&] { scene.emplace(ParseScene(scene_text, "fuzz.toml")); });
  result.parsed = parse.status == 0;
  if (!result.parsed) {
    result.commands.fill(parse);
    return result;
  }
  result.commands[0] = Run([&] {
    CheckJson(ToJson(SpinUpOfScene(*scene), ValidityOfScene(*scene, ValidityScope::kRotor)), "",
              kSpinupNulls);
  });
  result.commands[1] = Run([&] {
    PortraitOptions options;
    options.orbits_per_family = 2;
    CheckJson(ToJson(TracePortrait(EnergyFromScene(*scene), options)), "", kPortraitNulls);
    CheckJson(ToJson(ValidityOfScene(*scene, ValidityScope::kPortrait)), "", kValidityNulls);
  });
  result.commands[2] = Run([&] {
    const Energy energy = EnergyFromScene(*scene);
    PortraitOptions options;
    options.orbits_per_family = 0;
    const Portrait p = TracePortrait(energy, options);
    const Orbit orbit = OrbitThrough(energy, p.equilibria, p.reeb_graph, StartPoint(scene_text));
    CheckJson(ToJson(orbit, false), "", kNoNulls);
  });
  result.commands[3] = Run([&] {
    const SceneProblem problem = MakeSceneProblem(*scene);
    SimulationOptions options;
    options.t_end = 1.0;
    options.max_steps = 20000;
    options.stationary_speeds = StationarySpeedValues(problem.analysis);
    ValidateSimulationOptions(options);
    const Trajectory trajectory = Simulate(problem.equations, problem.initial, options);
    CheckJson(TrajectoryJson(trajectory, options, scene->name), "", kNoNulls);
  });
  result.commands[4] = Run([&] {
    AnimationOptions options;
    options.view = AnimationView::kNutation;
    options.fps = 4;
    options.duration_s = 1.0;
    options.periods = 1.0;
    const Animation animation = MakeAnimation(*scene, options);
    if (animation.FrameCount() != 4) throw BrokenPromise("animation: not 4 frames");
    for (int k = 0; k < animation.FrameCount(); ++k)
      if (!std::isfinite(animation.FrameTime(k))) throw BrokenPromise("animation: non-finite time");
  });
  result.commands[5] = Run([&] {
    const SceneDrift d = DriftOfScene(*scene, StartPoint(scene_text));
    const auto prediction = d.drift.Predict(d.sigma0, 1e6);
    CheckJson(ToJson(d.drift, d.sigma0, prediction, d.coefficients, d.omega, d.overrides), "",
              kDriftNulls);
  });
  return result;
}

}  // namespace gyrophase::fuzz
