#pragma once
// The spin Ω a scene asks for: its [spin] omega, or for omega = "stationary" the stable
// stationary speed of the spin-up analysis at the scene's (ρ, σ) (the one nearest omega_near
// when there are several).

#include "model/scene.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {

// The suspension of a scene (its three channels and the rotor mass).
Suspension MakeSuspension(const Scene& scene);

// Throws InputError when omega = "stationary" and there is no stable stationary speed; the
// message lists the stationary speeds found and their stability.
double ResolveSpinSpeed(const Scene& scene);

// The same, from an analysis already made.
double ResolveSpinSpeed(const Scene& scene, const SpinUpAnalysis& analysis);

}  // namespace gyrophase
