#pragma once
// The simulation problem a scene states (docs/model.md §3 with the scene's rotor, suspension
// and [spin]):
//   Ω0 = [spin] omega, or for "stationary" the stable stationary speed of the spin-up
//        analysis at the scene's (ρ, σ) (spinup/resolve_spin.h);
//   K0 = I0 Ω0 (sinρ cosσ, sinρ sinσ, cosρ) in the suspension axes;
//   n0 = [spin] n, the direction of L in body axes (normalised).
// The [portrait] overrides of a scene state a frozen portrait and are not used here: the
// simulation's L, Mge and N1 are those of the rotor and suspension.
//
// Failure behaviour (InputError): [spin] n missing; omega = "stationary" without a stable
// stationary speed (the message lists the stationary speeds found and their stability); a
// rotor the equations cannot take (dynamics/averaged_equations.h).

#include "dynamics/averaged_equations.h"
#include "model/scene.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {

struct SceneProblem {
  AveragedEquations equations;
  AveragedState initial;
  double omega = 0.0;       // Ω0, rad/s
  SpinUpAnalysis analysis;  // at the scene's (ρ, σ)
};

SceneProblem MakeSceneProblem(const Scene& scene);

// The speeds of the analysis (all of them, stable and unstable), rad/s: the stop targets of
// SimulationOptions::stationary_speeds.
std::vector<double> StationarySpeedValues(const SpinUpAnalysis& analysis);

}  // namespace gyrophase
