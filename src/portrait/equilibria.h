#pragma once
// Equilibria of the flow on the sphere, docs/model.md §4: the critical points of U2(n) = nᵀQn + bᵀn
// restricted to |n| = 1, i.e. the solutions of the Lagrange system
//
//   2Qn + b = 2λn,   |n| = 1.
//
// In the eigenbasis of Q (Q = V diag(q) Vᵀ, b̃ = Vᵀb) the multiplier solves the secular equation
// Σ b̃_i² / (4(q_i − λ)²) = 1, i.e. the degree-6 polynomial
//
//   Π_i (q_i − λ)² − Σ_i (b̃_i²/4) Π_{k≠i} (q_k − λ)² = 0,
//
// whose real roots are isolated by CGAL (model/real_roots.h). The same roots are also bracketed
// on the secular function itself, pole interval by pole interval (it is convex on each), which
// resolves roots within ~1e-5 of a pole and nearly equal q_i where the expanded polynomial's
// double coefficients cannot. The hard case b̃_i = 0 (and |b̃_i| tiny) adds the candidates
// λ = q_i, n_k = −b̃_k / (2(q_k − q_i)) (k ≠ i), n_i = ±sqrt(1 − Σ n_k²). Every candidate is
// polished by Newton on the Lagrange system and duplicates are merged. Equal q_i with b̃
// orthogonal to their eigenspace (an axisymmetric rotor with d on its axis, a spherical rotor
// with a suspension term) give a circle of equilibria, reported as such. "Equal" and
// "orthogonal" are to working precision: Q − offset·I carries the rounding of |offset| (which
// is L²/(2I) and may exceed the spread of Q by 1e11), so q_i closer than ~eps·|offset| are
// equal and b̃ components below what that rounding leaves of the eigenvectors are 0.
//
// Type: the Hessian of U2 on the tangent plane is 2(Q − λI) restricted to T_nS²; definite →
// centre (minimum or maximum of U2), indefinite → saddle. The Euler characteristic of the sphere
// requires #centres − #saddles = 2 (circles count 0); a violation is an internal error
// (std::logic_error), unless an equilibrium is flatter than 1e-6 of the scale of U2 (the
// portrait is at a bifurcation to working precision: an InputError naming it). A degenerate
// equilibrium (a bifurcation point of the portrait), a constant U2, and a variation of U2 below
// ten times the rounding of its constant part (nothing of the portrait is resolved) are
// InputErrors.

#include <Eigen/Core>
#include <vector>

#include "model/energy.h"

namespace gyrophase {

enum class EquilibriumType { kMinimum, kMaximum, kSaddle };
const char* ToString(EquilibriumType type);  // "min", "max", "saddle"
inline bool IsCentre(EquilibriumType type) { return type != EquilibriumType::kSaddle; }

struct Equilibrium {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // unit vector, body axes
  double U = 0.0;
  double lambda = 0.0;  // Lagrange multiplier: 2Qn + b = 2λn
  EquilibriumType type = EquilibriumType::kMinimum;
  // Eigen-pairs of the tangent Hessian 2(Q − λI)|T_nS², ascending eigenvalues; the eigenvectors
  // are unit tangent vectors (for a saddle: descending along tangent[0], ascending along
  // tangent[1]).
  Eigen::Vector2d curvature = Eigen::Vector2d::Zero();
  Eigen::Vector3d tangent[2] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  double residual = 0.0;  // |2Qn + b − 2λn| after polishing
};

// {n : n·axis = height, |n| = 1}: a circle of equilibria at one level and one multiplier.
struct EquilibriumCircle {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double height = 0.0;  // in (−1, 1)
  double U = 0.0;
  double lambda = 0.0;
  EquilibriumType type = EquilibriumType::kMaximum;  // minimum or maximum across the circle
  double curvature = 0.0;  // the non-zero tangent-Hessian eigenvalue across the circle
  Eigen::Vector3d Point(double angle) const;  // a point of the circle
};

struct EquilibriumOptions {
  // |b̃_i| ≤ hard_case_threshold · 2s (s: the scale of Q's spread and |b|) is treated as the hard
  // case: below ~1e-7 the degree-6 polynomial's double coefficients cannot resolve its roots
  // near q_i (the b̃_i² terms fall under the rounding of the others).
  double hard_case_threshold = 1e-7;
  // Newton on the Lagrange system stops at a relative step below this.
  double newton_step_tolerance = 1e-15;
  int max_newton_iterations = 40;
  // Two polished solutions closer than this are one equilibrium.
  double merge_distance = 1e-8;
  // |tangent-Hessian eigenvalue| ≤ this · scale is a degenerate equilibrium (InputError).
  double degeneracy_tolerance = 1e-10;
};

struct EquilibriumSet {
  std::vector<Equilibrium> equilibria;  // sorted by U (ties by the coordinates of n)
  std::vector<EquilibriumCircle> circles;
  int centres = 0;
  int saddles = 0;
  int secular_roots = 0;      // distinct real roots isolated by CGAL (all candidate polynomials)
  int hard_case_indices = 0;  // eigen-directions of Q treated as the hard case
  double max_residual = 0.0;  // max over equilibria of |2Qn + b − 2λn| / scale
};

// Throws InputError naming the option unless every tolerance is positive and finite (the hard-
// case threshold and the merge distance below 1) and max_newton_iterations >= 1.
void Validate(const EquilibriumOptions& options);

EquilibriumSet FindEquilibria(const Energy& energy, const EquilibriumOptions& options = {});

// The tangent Hessian 2(Q − λI)|T_nS² at n with multiplier λ = (n·∇U)/2: its eigenvalues
// (ascending) and unit eigenvectors. Exposed for the tracers and tests.
void TangentHessian(const Energy& energy, const Eigen::Vector3d& n, double lambda,
                    Eigen::Vector2d& curvature, Eigen::Vector3d tangent[2]);

}  // namespace gyrophase
