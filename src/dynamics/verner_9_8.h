#pragma once
// Verner's efficient 9(8) explicit Runge–Kutta pair: 16 stages, a solution of order 9 and an
// embedded solution of order 8 for the error estimate (J. H. Verner, "Explicit Runge–Kutta
// pairs with lower stage-order", Numer. Algorithms 65 (2014) 555–577; the coefficients as
// Verner publishes them, rounded to double). SUNDIALS 6.4 (Debian 12) has no table of order
// 9; this one is handed to ARKODE's ERKStep as a user table (dynamics/erk_integrator.h).
//
// The arrays are the Butcher tableau: c (nodes), a (strictly lower triangular, row-major,
// kStages × kStages), b (weights of the order-9 solution), b_hat (weights of the order-8
// embedding). tests/dynamics/verner_9_8_test.cpp checks the order conditions on them (the
// row sums c_i = Σ_j a_ij, the quadrature conditions Σ b_i c_i^k = 1/(k+1) for k < 9 and
// Σ b̂_i c_i^k = 1/(k+1) for k < 8, and a selection of the tree conditions), so a misprinted
// digit fails a test.

#include <array>

namespace gyrophase::verner_9_8 {

inline constexpr int kStages = 16;
inline constexpr int kOrder = 9;
inline constexpr int kEmbeddedOrder = 8;

// The tableau; a[i][j] for j < i, zero elsewhere.
struct Tableau {
  std::array<double, kStages> c{};
  std::array<std::array<double, kStages>, kStages> a{};
  std::array<double, kStages> b{};
  std::array<double, kStages> b_hat{};
};

const Tableau& Coefficients();

}  // namespace gyrophase::verner_9_8
