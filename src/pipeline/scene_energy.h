#pragma once
// The coefficients of U2 (portrait/energy.h) from a scene (docs/model.md §4): at the spin Ω of
// [spin] omega (for "stationary": the stable stationary speed, spinup/resolve_spin.h),
//   L = I0·Ω,   M g e = M·g·e,   e² Re N1(jΩ) from the suspension model at (Ω, ρ, σ),
// each overridden by the [portrait] keys kinetic_moment, gravity_moment, suspension_term. The
// gravity term of U2 is M g e cosρ with ρ from [spin]. Ω is resolved only when a coefficient
// needs it. Throws InputError (no stable stationary speed, invalid coefficients).

#include "model/energy.h"
#include "model/scene.h"

namespace gyrophase {

EnergyCoefficients EnergyCoefficientsFromScene(const Scene& scene);
Energy EnergyFromScene(const Scene& scene);

}  // namespace gyrophase
