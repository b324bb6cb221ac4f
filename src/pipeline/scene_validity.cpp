#include "pipeline/scene_validity.h"

#include "pipeline/scene_suspension.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {
namespace {

// The scene's Ω, or none when omega = "stationary" has no stable stationary speed.
std::optional<double> SpinIfAny(const Scene& scene, const Suspension& suspension) {
  if (scene.spin.omega) return scene.spin.omega;
  const SpinUpAnalysis analysis = AnalyzeSpinUp(suspension, {scene.spin.rho, scene.spin.sigma});
  if (analysis.StableSpeeds().empty()) return std::nullopt;
  return ResolveSpinSpeed(scene, analysis);
}

// The options of the scene's rotor and spin direction (no Ω).
ValidityOptions RotorOptions(const Scene& scene) {
  const RotorParameters& rotor = scene.rotor;
  ValidityOptions o;
  o.inertia = rotor.inertia;
  o.mean_inertia = rotor.mean_inertia;
  o.gravity_moment = rotor.mass * rotor.gravity * rotor.unbalance;
  o.unbalance = rotor.unbalance;
  o.rho = scene.spin.rho;
  o.sigma = scene.spin.sigma;
  return o;
}

}  // namespace

Validity ValidityAtSpeed(const Scene& scene, const Suspension& suspension, double omega) {
  ValidityOptions o = RotorOptions(scene);
  o.omega = omega;
  return AssessValidity(&suspension, o);
}

Validity ValidityOfScene(const Scene& scene, ValidityScope scope) {
  const Suspension suspension = MakeSuspension(scene);
  const RotorParameters& rotor = scene.rotor;
  ValidityOptions o = RotorOptions(scene);
  if (scope == ValidityScope::kRotor) {
    o.omega = SpinIfAny(scene, suspension);
    return AssessValidity(&suspension, o);
  }
  const PortraitOverrides& p = scene.portrait;
  o.omega = p.kinetic_moment ? *p.kinetic_moment / rotor.mean_inertia : ResolveSpinSpeed(scene);
  if (p.gravity_moment) o.gravity_moment = *p.gravity_moment;
  return AssessValidity(p.suspension_term ? nullptr : &suspension, o);
}

}  // namespace gyrophase
