#include "pipeline/scene_energy.h"

#include <cmath>
#include <optional>

#include "model/suspension.h"
#include "pipeline/scene_suspension.h"

namespace gyrophase {

EnergyCoefficients EnergyCoefficientsFromScene(const Scene& scene) {
  const PortraitOverrides& overrides = scene.portrait;
  std::optional<double> omega;
  auto spin = [&] {
    if (!omega) omega = ResolveSpinSpeed(scene);
    return *omega;
  };
  EnergyCoefficients c;
  c.inertia = scene.rotor.inertia;
  c.unbalance_direction = scene.rotor.unbalance_direction;
  c.cos_rho = std::cos(scene.spin.rho);
  c.kinetic_moment =
      overrides.kinetic_moment ? *overrides.kinetic_moment : scene.rotor.mean_inertia * spin();
  c.gravity_moment = overrides.gravity_moment
                         ? *overrides.gravity_moment
                         : scene.rotor.mass * scene.rotor.gravity * scene.rotor.unbalance;
  if (overrides.suspension_term) {
    c.suspension_term = *overrides.suspension_term;
  } else {
    const Suspension suspension = MakeSuspension(scene);
    const double e = scene.rotor.unbalance;
    c.suspension_term = e * e * suspension.N(spin(), scene.spin.rho, scene.spin.sigma).N1.real();
  }
  return c;
}

Energy EnergyFromScene(const Scene& scene) {
  return MakeEnergy(EnergyCoefficientsFromScene(scene));
}

}  // namespace gyrophase
