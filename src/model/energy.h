#pragma once
// The energy U2 of the averaged body motion at a stationary speed, docs/model.md §4 (paper (3.1),
// corrected as in errata 8–9), in true body axes (x, y, z = principal axes with moments A, B, C):
//
//   U2(n) = nᵀQn + bᵀn   on the unit sphere |n| = 1 (paper (3.2)),
//   Q = (L²/2) J⁻¹ − (e²/2) Re N1(jΩ) d dᵀ,   b = −M g e cosρ d,   J = diag(A, B, C),
//
// and the flow n' = (1/L) n × ∇U2, ∇U2 = 2Qn + b (docs/model.md §3 with Im N1 = 0). The σ drift
// rate is σ' = −(M g e / L) h with h = n·d (§4).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gyrophase {

// Plain coefficients of U2. Units: kg·m² (inertia), kg·m²/s (L), N·m (M g e, e² Re N1).
struct EnergyCoefficients {
  Eigen::Vector3d inertia{1.0, 1.05, 1.1};             // A, B, C > 0
  double kinetic_moment = 10.0;                        // L > 0
  double gravity_moment = 0.0;                         // M g e
  double cos_rho = 1.0;                                // cos ρ, ρ the polar angle of L from ξ3
  double suspension_term = 0.0;                        // e² Re N1(jΩ)
  Eigen::Vector3d unbalance_direction{0.0, 1.0, 0.0};  // d, any non-zero length (normalised)
};

// Built by MakeEnergy. Q = offset·I + Q_traceless: on the sphere U2 = offset + Deviation(n), and
// the tracers work with the deviation u = U2 − offset, which is ~|Q|/|Q − offset·I| times
// better resolved than U2 itself (levels near a separatrix are conditioned by it).
struct Energy {
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double L = 1.0;                                         // kinetic moment
  double gravity_moment = 0.0;                            // M g e, for the σ drift rate
  Eigen::Vector3d d{0.0, 1.0, 0.0};                       // unit unbalance direction
  double offset = 0.0;                                    // tr(Q)/3
  Eigen::Matrix3d Q_traceless = Eigen::Matrix3d::Zero();  // Q − offset·I

  // U2 at a unit vector n.
  double U(const Eigen::Vector3d& n) const { return offset + Deviation(n); }
  // U2(n) − offset = nᵀ(Q − offset·I)n + bᵀn at a unit vector n.
  double Deviation(const Eigen::Vector3d& n) const { return n.dot(Q_traceless * n) + b.dot(n); }
  // ∇U2 up to a multiple of n (which the flow and the tangent plane do not see):
  // 2(Q − offset·I)n + b.
  Eigen::Vector3d Gradient(const Eigen::Vector3d& n) const { return 2.0 * Q_traceless * n + b; }
  // n' = (1/L) n × ∇U2.
  Eigen::Vector3d Velocity(const Eigen::Vector3d& n) const { return n.cross(Gradient(n)) / L; }
  // σ' = −(M g e / L) h, h = n·d.
  double SigmaRate(double mean_h) const { return -gravity_moment / L * mean_h; }
  // A scale of U2's variation on the sphere: ‖Q − offset·I‖ + |b| (0 only when U2 is constant).
  double Scale() const { return Q_traceless.norm() + b.norm(); }
};

// Throws InputError (naming the coefficient and its value) for non-finite coefficients,
// non-positive moments or L, and a zero unbalance direction.
Energy MakeEnergy(const EnergyCoefficients& coefficients);

}  // namespace gyrophase
