#pragma once
// Independent oracles for the portrait tests: closed forms of the free rigid body
// (Landau & Lifshitz, Mechanics §37), computed without any code of the library under test.

#include <Eigen/Core>
#include <cmath>
#include <utility>
#include <vector>

namespace gyrophase::testing {

// The free body U2 = nᵀQn with Q = diag(q) = (L²/2) J⁻¹, i.e. moments I_i = L²/(2q_i),
// A < B < C, on the orbit through the unit vector n (2E = L² Σ n_i²/I_i). For L² > 2EB (LL §37):
//   T = 4K(k) sqrt(ABC / ((C − B)(L² − 2EA))),  k² = (B − A)(2EC − L²) / ((C − B)(L² − 2EA)),
// and for L² < 2EB the same with A and C swapped. Every factor is formed without cancellation:
// L² − 2E·I_j = L² Σ n_i² (1 − I_j/I_i), and 1 − k² = (C − A)(L² − 2EB) / ((C − B)(L² − 2EA)).
// The oracle takes Q's diagonal (the doubles the tracer integrates) rather than the moments:
// near a separatrix the period's condition number is ~1/(|δ| log(1/|δ|)), δ = (U − U_s)/U, so
// the rounding of L²/(2I) alone would move it by ~1e-9 at δ = 1e-8. It computes in long double.
struct FreeBodyOrbit {
  double period = 0.0;
  double mean_nz = 0.0;  // ⟨n_z⟩ (for L² > 2EB, orbits around the z axis); 0 otherwise
};

inline FreeBodyOrbit LandauLifshitz(const Eigen::Vector3d& q, const Eigen::Vector3d& unit_n,
                                    double kinetic_moment) {
  using R = long double;
  const R L = kinetic_moment;
  R I[3], n[3];
  for (int i = 0; i < 3; ++i) {
    I[i] = L * L / (2 * static_cast<R>(q[i]));
    n[i] = unit_n[i];
  }
  auto gap = [&](int j) {  // (L² − 2E I_j) / L² = Σ n_i² (1 − I_j/I_i) = Σ n_i² (q_j − q_i)/q_j
    R s = 0;
    for (int i = 0; i < 3; ++i) s += n[i] * n[i] * ((static_cast<R>(q[j]) - q[i]) / q[j]);
    return s;
  };
  const bool around_z = gap(1) > 0;
  if (!around_z) {
    std::swap(I[0], I[2]);
    std::swap(n[0], n[2]);
  }
  R gaps[3];
  for (int j = 0; j < 3; ++j) {
    R s = 0;
    for (int i = 0; i < 3; ++i) s += n[i] * n[i] * (1 - I[j] / I[i]);
    gaps[j] = s;
  }
  const R A = I[0], B = I[1], C = I[2];
  const R gap_A = L * L * gaps[0], gap_B = L * L * gaps[1];
  const R k_complement_squared = (C - A) * gap_B / ((C - B) * gap_A);
  // K(k) = π / (2 AGM(1, k')): the arithmetic-geometric mean converges quadratically.
  R a = 1, g = std::sqrt(k_complement_squared);
  for (int i = 0; i < 60 && std::abs(a - g) > 1e-19L * a; ++i) {
    const R next = (a + g) / 2;
    g = std::sqrt(a * g);
    a = next;
  }
  const R pi = 3.141592653589793238462643383279502884L;
  const R K = pi / (2 * a);
  FreeBodyOrbit orbit;
  orbit.period = static_cast<double>(4 * K * std::sqrt(A * B * C / ((C - B) * gap_A)));
  // L_z = C Ω3 = C sqrt((L² − 2EA)/(C(C − A))) dn τ and ⟨dn⟩ = π / (2K) over its period 2K.
  if (around_z) {
    orbit.mean_nz = static_cast<double>(C / L * std::sqrt(gap_A / (C * (C - A))) * pi / (2 * K));
    if (n[2] < 0) orbit.mean_nz = -orbit.mean_nz;
  }
  return orbit;
}

// The equilibria of U2 = nᵀ diag(q) n + b_j n_j with b along the axis j (the hard case of
// docs/model.md §4, in closed form): n = ±e_j, and for every other axis i with
// |n_j| = |b_j / (2(q_j − q_i))| < 1 the pair n_j = −b_j / (2(q_j − q_i)), n_i = ±sqrt(1 − n_j²).
inline std::vector<Eigen::Vector3d> AxisHardCaseEquilibria(const Eigen::Vector3d& q, double bj,
                                                           int j) {
  std::vector<Eigen::Vector3d> points = {Eigen::Vector3d::Unit(j), -Eigen::Vector3d::Unit(j)};
  for (int i = 0; i < 3; ++i) {
    if (i == j) continue;
    const double nj = -bj / (2.0 * (q[j] - q[i]));
    if (std::abs(nj) >= 1.0) continue;
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[j] = nj;
      n[i] = sign * std::sqrt(1.0 - nj * nj);
      points.push_back(n);
    }
  }
  return points;
}

}  // namespace gyrophase::testing
