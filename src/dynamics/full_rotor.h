#pragma once
// The un-averaged rotor (docs/model.md §7): the motion that the averaged equations
// (dynamics/averaged_equations.h) approximate, with the fast spin resolved.
//
//   M R'' = M g + F                      translation of the centre of mass O2 (suspension axes)
//   x = R + e                            the geometric centre O1 (e from O2 to O1, e = e·Rot d)
//   F_i = −k0 x_i − k1 y_i,  y_i = v_i(p) x_i        per axis, the regulator of (2.1)
//   K' = e × F_eff                       kinetic moment about O2, suspension axes
//   L_b = Rotᵀ K,  ω = J⁻¹ L_b,  q' = ½ q ⊗ ω       the attitude q (body → suspension axes)
//
// Each axis's regulator is its state-space realisation (model/state_space.h), so an axis is
// the linear system w' = A_w w + B_w e_i + (0, g_i, 0…), F_i = C_w w + D_w e_i in the state
// w = (R_i, R_i', z_i); its transfer function from e_i to F_i is −W_i(p)/gain_i of
// model/channel.h, W = p²V/(p² + V/M) (paper (1.4)), which tests/dynamics checks to 1e-12.
//
// A per-axis gain g_i (the gain-only anisotropy of §4) is an axis whose effective mass and
// suspension are both g_i times the rotor's: its translation is the unscaled one, and the force
// it puts on the rotor is F_eff,i = g_i F_i + (g_i − 1) M g_i-component, i.e.
// F_eff = −M g − g_i W_i e: the closed loop W_i, and not the weight, is multiplied by g_i.
//
// State vector (FullRotorLayout): K (3), q (4, unit; the right-hand side uses q/|q| and relaxes
// |q| to 1 at the spin rate), then per axis ξ1, ξ2, ξ3 its w (2 + order of its regulator).
//
// Failure behaviour: InputError for a rotor the averaged equations cannot take (non-positive
// moments, a zero unbalance direction), an improper regulator, or an axis without a static
// equilibrium (A_w singular: a pole at the origin of the closed loop). An unstable closed loop
// is integrated as it is (it diverges): the validity guards refuse it before.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "model/scene.h"
#include "model/state_space.h"

namespace gyrophase {

// One suspension axis: translation along it and its regulator, the system from e_i to F_i.
struct AxisLoop {
  StateSpace system;  // state (R_i, R_i', z_i), input e_i, output F_i (gravity aside)
  double gain = 1.0;  // g_i
  int offset = 0;     // where the state starts in the state vector

  int Size() const { return system.Order(); }
  // −F_i(p)/e_i(p): W_i/g_i of model/channel.h.
  std::complex<double> W(std::complex<double> p) const { return -FrequencyResponse(system, p); }
};

// The slow state both models share: what the averaged equations integrate.
struct SlowState {
  Eigen::Vector3d K = Eigen::Vector3d::Zero();   // kinetic moment, suspension axes, N·m·s
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // direction of L in body axes, unit
};

class FullRotorEquations {
 public:
  FullRotorEquations(const RotorParameters& rotor,
                     const std::array<ChannelParameters, 3>& suspension);

  int Size() const { return size_; }
  const RotorParameters& Rotor() const { return rotor_; }
  const AxisLoop& Axis(int i) const { return axes_[static_cast<std::size_t>(i)]; }
  // The largest |pole| of the three closed loops, 1/s (the stiffness of the suspension part).
  double FastestPole() const { return fastest_pole_; }
  // The slowest decay rate of the closed loops, −max Re(pole), 1/s (≤ 0 when one is not
  // stable): a transient of the suspension dies as exp(−rate · t).
  double SlowestDecay() const { return slowest_decay_; }

  // The state with the slow state `slow`, the spin phase `phase` (rad, about L: the body is
  // turned by `phase` about K from the attitude that takes n to K/|K| by the shortest
  // rotation), each axis at its static equilibrium for the unbalance as it then stands
  // (R'' = 0, regulator at rest).
  std::vector<double> InitialState(const SlowState& slow, double phase) const;

  void Rates(const double* y, double* ydot) const;

  // K and n of a state (n = Rotᵀ K/|K|, q normalised).
  SlowState Slow(const double* y) const;

 private:
  RotorParameters rotor_;
  Eigen::Vector3d inverse_inertia_;
  std::array<AxisLoop, 3> axes_;
  int size_ = 0;
  double fastest_pole_ = 0.0;
  double slowest_decay_ = 0.0;
};

}  // namespace gyrophase
