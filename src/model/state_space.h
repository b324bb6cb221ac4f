#pragma once
// A proper rational transfer function as a linear system, for the un-averaged rotor
// (dynamics/full_rotor.h): the regulator v(p) = G(p)/P(p) of paper (2.1) (with the filter of
// (2.12), G' and P') realised as
//
//   z' = A z + B u,   y = C z + D u,      y(p) = v(p) u(p)
//
// in the controllable canonical form of the monic denominator, in a time scaled by s: with
// P̂(p) = P(p)/p_m = Σ a_k p^k and p = s q, the companion matrix of P̂(s q)/s^m has
// coefficients a_k s^(k−m), of order one when s is the geometric mean of the poles' moduli
// (the nonzero ones, for an astatic regulator's pole at the origin). Then A = s · companion,
// B = s · e_m, C_k = c_k s^(k−m) for the strictly proper part Σ c_k p^k / P̂ of v, D = g_m/p_m.
// Without the scaling a filter's denominator (degree 5, coefficients down to 1e-9 s⁵) gives a
// companion matrix with entries up to 1e9 and a badly conditioned frequency response.
//
// Failure behaviour: InputError for an improper v (deg G > deg P) or P = 0.

#include <Eigen/Core>
#include <complex>

#include "model/polynomial.h"

namespace gyrophase {

struct StateSpace {
  Eigen::MatrixXd A;     // m × m, 1/s
  Eigen::VectorXd B;     // m
  Eigen::RowVectorXd C;  // m
  double D = 0.0;        // the direct term
  int Order() const { return static_cast<int>(A.rows()); }
};

StateSpace Realise(const Polynomial& numerator, const Polynomial& denominator);

// C (pI − A)⁻¹ B + D.
std::complex<double> FrequencyResponse(const StateSpace& system, std::complex<double> p);

}  // namespace gyrophase
