#pragma once
// The long-run σ drift of a scene (portrait/orbit_drift.h, docs/model.md §4), as `gyrophase
// drift` computes it: the stationary regime the scene states, the portrait's topology (no
// orbits) and the drift along the orbit of the start. The regime: U2 with the coefficients of EnergyCoefficientsFromScene (those of
// `portrait` and `orbit`: a scene's [portrait] overrides apply), at the spin speed
//   Ω = the stable stationary speed for [spin] omega = "stationary" (ResolveSpinSpeed), or
//   Ω = [spin] omega where that is a stationary speed: within kStationarySpeedTolerance
//       (relative) of a stable one, or any Ω when the suspension has no spin torque (Im N1 ≡ 0).
// Ω is needed only when L or e² Re N1 is not overridden; otherwise the [portrait] keys state the
// regime (as papers do). The start is `from` or [spin] n; σ0 = [spin] sigma.
//
// Throws InputError: an anisotropic suspension (N2, N3 ≠ 0 couple ρ and σ to the body motion;
// the drift of the orbit holds only for an isotropic one), a numeric [spin] omega that is no
// stable stationary speed, "stationary" without one, no start point.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "model/energy.h"
#include "model/scene.h"
#include "portrait/orbit_drift.h"
#include "portrait/portrait.h"

namespace gyrophase {

inline constexpr double kStationarySpeedTolerance = 1e-9;

struct SceneDrift {
  EnergyCoefficients coefficients;
  Energy energy;
  std::optional<double> omega;                    // rad/s, the stationary speed used (when needed)
  std::vector<std::string> overrides;             // the [portrait] keys that set coefficients
  Eigen::Vector3d n0 = Eigen::Vector3d::UnitZ();  // body axes (not normalised)
  double sigma0 = 0.0;                            // rad
  Portrait portrait;                              // equilibria, separatrices, Reeb graph
  OrbitDrift drift;                               // from n0
};

SceneDrift DriftOfScene(const Scene& scene, const std::optional<Eigen::Vector3d>& from);

}  // namespace gyrophase
