#pragma once
// Geometry of the level curves U2(n) = U on the unit sphere (docs/model.md §4: the intersection of
// the sphere (3.2) with the quadric (3.1)), shared by the orbit and separatrix tracers.

#include <Eigen/Core>

#include "model/energy.h"

namespace gyrophase {

// ∇U2 projected onto the tangent plane at n: G = ∇U − (n·∇U) n.
Eigen::Vector3d TangentGradient(const Energy& energy, const Eigen::Vector3d& n);

// The unit tangent of the level curve through n in the direction of the flow, n × G / |n × G|.
Eigen::Vector3d LevelTangent(const Energy& energy, const Eigen::Vector3d& n);

// Curvature (in R³) of the level curve through n: sqrt(1 + κ_g²), with the geodesic curvature
// κ_g = |tᵀ(2Q)t − n·∇U| / |G| (t the unit tangent). Infinite at an equilibrium.
double LevelCurvature(const Energy& energy, const Eigen::Vector3d& n);

// A bound on the rounding error of energy.Deviation(n) in double arithmetic: 8 units of roundoff
// (2^-53) of the sum of the magnitudes of its terms, Σ|n_i||Q'_ij||n_j| + Σ|b_i||n_i| (the
// standard bound γ_k·Σ|terms| for the k ≤ 6 operations behind each term, with a factor 2 to
// spare). Two levels closer than the sum of their bounds are equal to working precision
// (docs/model.md §4: coincident saddle levels; small orbits about a centre, whose offset from the
// centre's level is below it).
double DeviationRoundingError(const Energy& energy, const Eigen::Vector3d& n);

// Levels are given as u = U2 − energy.offset (Energy::Deviation), which resolves them better.
//
// Newton onto both surfaces |n| = 1 and U2(n) − offset = u from a nearby point p (corrections
// along the tangent gradient, renormalising each time). The result lies on the sphere to rounding
// and on the quadric to a few ulps of u; p must be near the level (a fraction of the distance to
// the nearest equilibrium), or the result may lie on a neighbouring branch.
Eigen::Vector3d ProjectOntoLevel(const Energy& energy, const Eigen::Vector3d& p, double u);

// The same onto the level of the unit vector `reference`, with the level difference formed without
// cancellation: for unit n and c, with g = 2Q'c + b, λ = c·g/2 and G = g − 2λc,
//   U(n) − U(c) = (n − c)ᵀ(Q' − λI)(n − c) + G·(n − c)   (since c·(n − c) = −|n − c|²/2),
// accurate to a few ulps of its own terms rather than of |U|: near c (a small orbit about a
// centre, docs/model.md §4) the level is resolved far below ulp(U).
Eigen::Vector3d ProjectOntoLevelOf(const Energy& energy, const Eigen::Vector3d& p,
                                   const Eigen::Vector3d& reference);

// The gradient line dn/dU = G/|G|² from `start` (|n| = 1, not an equilibrium) to the level u:
// a point on that level reached without crossing any other orbit twice. RK4 in U with steps
// limited to `max_step` (radians) and to a quarter of the distance from `start`'s equilibrium
// `origin` (pass start itself when there is none), then ProjectOntoLevel.
Eigen::Vector3d GradientLineToLevel(const Energy& energy, const Eigen::Vector3d& start,
                                    const Eigen::Vector3d& origin, double u,
                                    double max_step = 0.05);

}  // namespace gyrophase
