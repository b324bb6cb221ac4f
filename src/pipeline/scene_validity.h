#pragma once
// The validity assessment (model/validity.h) of what a command computes from a scene.
//
//   kRotor     the rotor and its suspension at the scene's spin (simulate, spinup, the
//              animation's spinup view): Ω = [spin] omega, or for "stationary" the stable
//              stationary speed (pipeline/scene_suspension.h); L = I0 Ω, Mge = M g e.
//              With "stationary" and no stable speed, no Ω: the closed loop alone.
//   kPortrait  the portrait's coefficients (portrait, orbit, the animation's portrait views;
//              pipeline/scene_energy.h): L, Mge from [portrait] kinetic_moment, gravity_moment
//              when given (Ω = L / I0); with [portrait] suspension_term the suspension is not
//              used (no closed-loop verdict). Throws InputError where the portrait would
//              (omega = "stationary" without a stable speed, when L needs it).

#include "model/scene.h"
#include "model/suspension.h"
#include "model/validity.h"

namespace gyrophase {

enum class ValidityScope { kRotor, kPortrait };

Validity ValidityOfScene(const Scene& scene, ValidityScope scope);

// The kRotor assessment at the spin Ω = `omega` instead of the scene's (a stationary speed of
// the spin-up analysis: the regime validity of each speed a sweep reports), with the scene's
// suspension already made (MakeSuspension).
Validity ValidityAtSpeed(const Scene& scene, const Suspension& suspension, double omega);

}  // namespace gyrophase
