#pragma once
// The spin torque of the averaged equations, L' = −e²(1 − h²) Im N1(jΩ) (docs/model.md §3,
// paper (1.12)), reduced to a real polynomial in Ω so that its zeros can be isolated exactly.
//
// With W_i = g_i Num_i/Den_i (src/model/channel.h) and the N1 weights a_i(ρ, σ) of (1.10),
//
//   Im N1(jΩ) = Σ_i a_i g_i Im(Num_i Den̄_i) / |Den_i|²  =  TorqueNumerator(Ω) / Π_c |Den_c|²
//   Im(Num_i Den̄_i) = −k0 κ T0⁴ Ω⁴ Im(P_i Ḡ_i)      (docs/model.md §2)
//
// where the product runs over the distinct channel dynamics c (channels with identical
// polynomials share one denominator, so an isotropic suspension keeps the lowest degree).
// The denominator is positive for real Ω whenever no closed-loop pole lies on the imaginary
// axis, so sign Im N1 = sign TorqueNumerator.

#include <vector>

#include "model/polynomial.h"
#include "model/suspension.h"

namespace gyrophase {

struct SpinTorque {
  Polynomial numerator;                  // in Ω (rad/s)
  std::vector<Polynomial> denominators;  // |Den_c(jΩ)|², one per distinct channel dynamics
  double Denominator(double omega) const;
  double ImN1(double omega) const { return numerator(omega) / Denominator(omega); }
  // d Im N1 / dΩ at a zero of the numerator.
  double SlopeAtZero(double omega) const;
};

SpinTorque MakeSpinTorque(const Suspension& suspension, double rho, double sigma);

}  // namespace gyrophase
