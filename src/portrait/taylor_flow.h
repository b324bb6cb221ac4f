#pragma once
// The Taylor series of the flow n' = (1/L) n × (2Qn + b) (docs/model.md §3–§4) about a point, to a
// fixed high order: the time integrator of the orbit tracer. The right side is quadratic, so the
// coefficients follow from Cauchy products:
//
//   n(t0 + τ) = Σ_k a_k τ^k,   (k+1) a_{k+1} = (1/L) Σ_{j=0..k} a_j × (2Q' a_{k−j} + δ_{k−j,0} b),
//
// with Q' = Q − offset·I (the same flow on the sphere, without the cancellation of n × 2·offset·n).
//
// The series gives dense output, its derivative, and exact quadratures of linear functionals
// (∫ d·n dt for ⟨h⟩). Step sizes follow Jorba & Zou (2005): the radius of convergence is
// estimated from the last two coefficients.
//
// The series is kept in the scaled time s = τ / unit, unit = L / (2‖Q'‖ + |b|) (the flow's
// time scale), so that its coefficients are O(1) whatever the scene's units: in τ they grow
// like unit^−k, which overflows a double at k = 24 for a 1e-9 kg·m² rotor (unit ~ 1e-8 s).
// Every member takes and returns the scene's time τ.

#include <Eigen/Core>
#include <array>

#include "model/energy.h"

namespace gyrophase {

class TaylorFlow {
 public:
  static constexpr int kOrder = 24;

  // Expands the flow of `energy` about n.
  void Expand(const Energy& energy, const Eigen::Vector3d& n);

  Eigen::Vector3d Position(double tau) const;
  Eigen::Vector3d Derivative(double tau) const;
  // ∫_0^tau w·n(t0 + s) ds.
  double IntegralOf(const Eigen::Vector3d& w, double tau) const;
  // The step whose truncation term is about `tolerance` relative to |n|: ρ·tolerance^(1/p).
  double StepSize(double tolerance) const;

 private:
  std::array<Eigen::Vector3d, kOrder + 1> a_;  // coefficients in s = τ / unit_
  double unit_ = 1.0;
};

}  // namespace gyrophase
