#include "pipeline/scene_problem.h"

#include <cmath>

#include "model/error.h"
#include "pipeline/scene_suspension.h"

namespace gyrophase {
namespace {

AveragedState InitialState(const Scene& scene, double omega) {
  if (!scene.spin.n)
    throw InputError(scene.Where("[spin]") +
                     ": [spin] n is missing; a simulation starts from the direction of L in "
                     "body axes; allowed: n = [x, y, z], three finite numbers, not all zero");
  const double L = scene.rotor.mean_inertia * omega;
  const double rho = scene.spin.rho, sigma = scene.spin.sigma;
  AveragedState s;
  s.K = L * Eigen::Vector3d(std::sin(rho) * std::cos(sigma), std::sin(rho) * std::sin(sigma),
                            std::cos(rho));
  s.n = scene.spin.n->normalized();
  return s;
}

}  // namespace

SceneProblem MakeSceneProblem(const Scene& scene) {
  Suspension suspension = MakeSuspension(scene);
  SpinUpAnalysis analysis = AnalyzeSpinUp(suspension, {scene.spin.rho, scene.spin.sigma});
  const double omega = ResolveSpinSpeed(scene, analysis);
  AveragedEquations equations(scene.rotor, std::move(suspension));
  AveragedState initial = InitialState(scene, omega);
  return {std::move(equations), initial, omega, std::move(analysis)};
}

std::vector<double> StationarySpeedValues(const SpinUpAnalysis& analysis) {
  std::vector<double> speeds;
  for (const auto& s : analysis.speeds) speeds.push_back(s.omega);
  return speeds;
}

}  // namespace gyrophase
