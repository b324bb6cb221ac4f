#include "pipeline/scene_drift.h"

#include <cmath>
#include <sstream>

#include "model/error.h"
#include "pipeline/scene_energy.h"
#include "pipeline/scene_suspension.h"

namespace gyrophase {
namespace {

// The stationary speed of the scene (contract in the header).
double StationarySpeedOf(const Scene& scene, const Suspension& suspension) {
  const SpinUpAnalysis analysis = AnalyzeSpinUp(suspension, {scene.spin.rho, scene.spin.sigma});
  if (!scene.spin.omega) return ResolveSpinSpeed(scene, analysis);
  const double omega = *scene.spin.omega;
  if (analysis.torque_vanishes) return omega;
  for (const StationarySpeed* s : analysis.StableSpeeds())
    if (std::abs(omega - s->omega) <= kStationarySpeedTolerance * s->omega) return omega;
  std::ostringstream message;
  message.precision(16);
  message << scene.Where("[spin] omega") << ": drift: [spin] omega = " << omega
          << " rad/s is not a stable stationary speed (L and the orbit change there); the "
             "stationary speeds are:";
  for (const StationarySpeed& s : analysis.speeds)
    message << " " << s.omega << " rad/s (" << ToString(s.stability) << ")";
  if (analysis.speeds.empty()) message << " none";
  message << "; allowed: omega = \"stationary\" or a stable speed to within "
          << kStationarySpeedTolerance << " relative";
  throw InputError(message.str());
}

}  // namespace

SceneDrift DriftOfScene(const Scene& scene, const std::optional<Eigen::Vector3d>& from) {
  const Suspension suspension = MakeSuspension(scene);
  if (!suspension.IsIsotropic()) {
    throw InputError(
        scene.Where("[suspension]") +
        ": drift: the suspension is anisotropic (its channels differ, so N2, N3 != 0 and rho, "
        "sigma couple to the body motion, docs/model.md §3); the long-run drift of the orbit "
        "holds for an isotropic suspension only; allowed: channels alike in dynamics and gain "
        "(integrate the anisotropic motion with `gyrophase simulate`)");
  }
  SceneDrift drift;
  const PortraitOverrides& o = scene.portrait;
  if (o.kinetic_moment) drift.overrides.push_back("kinetic_moment");
  if (o.gravity_moment) drift.overrides.push_back("gravity_moment");
  if (o.suspension_term) drift.overrides.push_back("suspension_term");
  Scene resolved = scene;
  if (!o.kinetic_moment || !o.suspension_term) {
    drift.omega = StationarySpeedOf(scene, suspension);
    resolved.spin.omega = drift.omega;
  }
  drift.coefficients = EnergyCoefficientsFromScene(resolved);
  drift.energy = MakeEnergy(drift.coefficients);
  if (from) {
    drift.n0 = *from;
  } else if (scene.spin.n) {
    drift.n0 = *scene.spin.n;
  } else {
    throw InputError(scene.Where("[spin] n") +
                     ": drift: the scene has no [spin] n; allowed: give the start point with "
                     "--from x,y,z or [spin] n = [x, y, z]");
  }
  drift.sigma0 = scene.spin.sigma;
  PortraitOptions topology;
  topology.orbits_per_family = 0;
  drift.portrait = TracePortrait(drift.energy, topology);
  drift.drift =
      DriftAlongOrbit(drift.energy, drift.portrait.equilibria, drift.portrait.reeb_graph, drift.n0);
  return drift;
}

}  // namespace gyrophase
