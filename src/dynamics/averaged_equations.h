#pragma once
// The averaged equations of motion of the unbalanced rotor (docs/model.md §3, the corrected form
// of paper (1.12)), written for integration in singularity-free vector variables.
//
// State (AveragedState):
//   K = L l  the kinetic-moment vector in the suspension axes ξ1, ξ2, ξ3 (ξ3 up), N·m·s;
//            L = |K|, l = (sinρ cosσ, sinρ sinσ, cosρ), Ω = L / I0
//   n        the unit vector of L in the body (principal) axes x, y, z
//
// Inertial part. With W̃ = diag(W1, W2, W3)(jΩ) (model/channel.h) and h = n·d, the lines of
// docs/model.md §3
//   L'  = −e²(1 − h²) Im N1
//   Lρ' = (e²/2)(1 − h²) sinρ [cosρ Im N2 − ½ sin2σ Re N3]
//   Lσ' = −Mge h + (e²/2)(1 − h²) [cosρ Re N2 + ½ sin2σ Im N3]
// with N1, N2, N3 of (1.10) (model/suspension.h) are exactly the components along l, e_ρ, e_σ
// of the vector equation
//   K' = (e²/2)(1 − h²) [ l × (Re W̃) l + (Im W̃ − tr(Im W̃)) l ] + Mge h (l × ξ3),
// the spin average of e × F with F = −Mg − W(p)e. It has no singularity at ρ = 0 (σ is not
// needed), and it is what Rates() integrates; tests/dynamics checks it against the lines.
// In particular Im N1 = ½ Σ_i Im W_i (1 − l_i²) and Re N1 likewise.
//
// Body part (vector form, not the angles β, γ):
//   n' = (1/L) n × ∇U2(n) + (e² Im N1 / L) h (d − h n)
//   U2(n) = (L²/2) nᵀ J⁻¹ n − Mge cosρ (n·d) − (e²/2) Re N1 (n·d)²
// Both terms of n' are tangent to the unit sphere, so |n| = 1 is an invariant. U2 at a state is
// the portrait's energy (portrait/energy.h) with the state's L, cosρ and e² Re N1 frozen
// (FrozenEnergy); Rates() writes its gradient out, since L, ρ and N1 change along the motion.
//
// Symbols: J = diag(A, B, C) = RotorParameters::inertia (kg·m²), I0 = mean_inertia, e = |e|
// (m), d = unbalance_direction (unit, body axes), Mge = mass · gravity · e (N·m). Angles in
// radians, time in seconds. The suspension enters only through W_i(jΩ) at the current Ω.
//
// Failure behaviour: the constructor throws InputError for a rotor the equations cannot take
// (non-positive moments, I0 <= 0, a zero unbalance direction, negative e or M). Rates() and
// the observables require L > 0 (the direction of L is undefined at L = 0) and n ≠ 0; they
// do not check it (the integrator's state never reaches L = 0 in the regimes of the model).

#include <Eigen/Core>
#include <array>
#include <complex>

#include "model/energy.h"
#include "model/scene.h"
#include "model/suspension.h"

namespace gyrophase {

struct AveragedState {
  Eigen::Vector3d K = Eigen::Vector3d::Zero();   // kinetic moment, suspension axes, N·m·s
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // direction of L, body axes (unit)
};

struct AveragedRates {
  Eigen::Vector3d K_dot = Eigen::Vector3d::Zero();  // N·m
  Eigen::Vector3d n_dot = Eigen::Vector3d::Zero();  // 1/s
  std::complex<double> N1;                          // the N1(jΩ) used, N/m
  double L = 0.0;                                   // |K| at the state, N·m·s
  double n_norm = 0.0;                              // |n| at the state (1 on the sphere)
};

// Quantities of the paper at one state, evaluated at n/|n|.
struct AveragedObservables {
  double L = 0.0;           // |K|, N·m·s
  double omega = 0.0;       // Ω = L / I0, rad/s
  double rho = 0.0;         // polar angle of L from ξ3, rad, in [0, π]
  double sigma = 0.0;       // azimuth of L about ξ3, rad, in (−π, π]
  double h = 0.0;           // n·d
  double U2 = 0.0;          // the body-part energy, N·m (J)
  std::complex<double> N1;  // N1(jΩ) at the current (ρ, σ), N/m
};

class AveragedEquations {
 public:
  AveragedEquations(const RotorParameters& rotor, Suspension suspension);

  const RotorParameters& Rotor() const { return rotor_; }
  const Suspension& SuspensionModel() const { return suspension_; }
  double GravityMoment() const { return gravity_moment_; }  // Mge, N·m

  // W_i(jΩ), i = ξ1, ξ2, ξ3 (evaluated once when the suspension is isotropic).
  std::array<std::complex<double>, 3> W(double omega) const;

  // The right-hand side at K and n/|n|.
  AveragedRates Rates(const AveragedState& state) const;

  AveragedObservables Observe(const AveragedState& state) const;

  // The coefficients of U2 (docs/model.md §4) with the state's L, cosρ and e² Re N1(jΩ).
  EnergyCoefficients FrozenEnergy(const AveragedState& state) const;

 private:
  EnergyCoefficients Coefficients(double L, double cos_rho, double re_n1) const;

  RotorParameters rotor_;
  Suspension suspension_;
  bool isotropic_;
  Eigen::Vector3d inverse_inertia_;
  double inverse_mean_inertia_;
  double gravity_moment_;
};

}  // namespace gyrophase
