#include "pipeline/scene_suspension.h"

#include <cmath>
#include <sstream>

#include "model/error.h"

namespace gyrophase {

Suspension MakeSuspension(const Scene& scene) {
  return Suspension(scene.suspension, scene.rotor.mass);
}

double ResolveSpinSpeed(const Scene& scene) {
  if (scene.spin.omega) return *scene.spin.omega;
  const Suspension suspension = MakeSuspension(scene);
  return ResolveSpinSpeed(scene, AnalyzeSpinUp(suspension, {scene.spin.rho, scene.spin.sigma}));
}

double ResolveSpinSpeed(const Scene& scene, const SpinUpAnalysis& analysis) {
  if (scene.spin.omega) return *scene.spin.omega;
  const auto stable = analysis.StableSpeeds();
  if (stable.empty()) {
    std::ostringstream msg;
    msg.precision(10);
    msg << scene.Where("[spin] omega")
        << ": [spin] omega = \"stationary\", but the suspension has no stable "
        << "stationary speed at rho = " << analysis.options.rho
        << " rad, sigma = " << analysis.options.sigma << " rad; ";
    if (analysis.torque_vanishes)
      msg << "Im N1(jΩ) vanishes identically (no spin torque at all)";
    else if (analysis.speeds.empty())
      msg << "Im N1(jΩ) has no positive zero";
    else {
      msg << "stationary speeds found:";
      for (const auto& s : analysis.speeds)
        msg << " " << s.omega << " rad/s (" << ToString(s.stability) << ")";
    }
    msg << "; allowed: a positive number, or \"stationary\" with a regulator that has a stable "
           "stationary speed (e.g. a selective filter, [suspension.filter])";
    throw InputError(msg.str());
  }
  const double target = scene.spin.omega_near.value_or(stable.front()->omega);
  const StationarySpeed* best = stable.front();
  for (const auto* s : stable)
    if (std::abs(s->omega - target) < std::abs(best->omega - target)) best = s;
  return best->omega;
}

}  // namespace gyrophase
