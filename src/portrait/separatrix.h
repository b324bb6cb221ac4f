#pragma once
// Separatrices of the portrait (docs/model.md §4): the level curve U2 = U_s through each saddle s.
// Near s the level set is the cross ξᵀ(Q − λI)ξ = 0 in the tangent plane; its four branches leave
// along ±(e1 cosθ ± e0 sinθ), tanθ = sqrt(μ1 / −μ0) (μ0 < 0 < μ1 the tangent-Hessian eigenvalues
// with eigenvectors e0, e1). Each branch is traced in arc length (RK4 on the unit tangent, each
// step projected onto both surfaces, steps limited by the curvature and by half the distance to
// the nearest equilibrium, so that no step can cross to another branch near a saddle) until it
// comes within `end_distance` of a saddle at the same level: itself (homoclinic, the
// figure-eight "1" of the paper's Fig. 2) or another (heteroclinic).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "model/energy.h"
#include "portrait/equilibria.h"

namespace gyrophase {

struct SeparatrixOptions {
  double start_distance = 1e-3;  // rad from the saddle where a branch starts
  double end_distance = 1e-3;    // rad from a saddle where a branch ends (at that saddle)
  // Saddles are at the same level (a branch may end at the other one) when their levels U2 −
  // offset differ by at most this · energy.Scale() or by the sum of their rounding errors
  // (DeviationRoundingError, a few ulps of |U|), whichever is larger. U is conserved along a
  // branch, so a gap above the rounding is a real band of seam orbits; the branch tracer does not
  // resolve bands narrower than ~1e-10 · scale (it can cross to the neighbouring branch where it
  // passes the other saddle at ~sqrt(gap) rad), so such saddles' branches are merged and the
  // merge is recorded (Separatrix::level_gap). This shapes the drawn branches only: the Reeb
  // graph and the orbits' families are decided from the levels (reeb_graph.h), where such a band
  // is the seam family unless the gap is within the rounding.
  double level_tolerance = 1e-10;
  double max_point_spacing = 0.03;  // rad
  double max_point_turn = 0.05;     // rad per step at the local curvature
  int max_steps = 200000;
  // The tracer's honest limit: a portrait with saddles where some equilibrium's tangent-Hessian
  // eigenvalues have |k_small / k_large| below this is an InputError naming it. There the
  // equilibria nearly form a circle (a nearly axisymmetric rotor, docs/model.md §4), the level
  // set's branches near it lie ~sqrt(ratio) rad apart and the critical levels ~ratio·|U| apart,
  // and the branches (RK4 steps of ≤ 0.03 rad) can cross to a neighbouring branch. Measured: the
  // near-symmetric rotors A = B, d = (0.6ε, 0.8ε, 1) trace correctly at ε = 1e-5 (ratio 1.03e-6)
  // and fail at ε = 1e-6 (ratio 1.03e-7).
  double min_curvature_ratio = 1e-6;
};

// A branch that does not reach a saddle within max_steps where some equilibrium's curvature
// ratio is below kNearBifurcationRatio · min_curvature_ratio is the same limit, reported as an
// InputError naming it (seed 7976 of the property test: ratio 3.7e-6); elsewhere an internal
// error.
inline constexpr double kNearBifurcationRatio = 100.0;

struct SeparatrixBranch {
  // From the saddle to the saddle where the branch ends (both included), on both surfaces.
  std::vector<Eigen::Vector3d> points;
  int end = -1;          // index (into the sorted equilibria) of the saddle where it ends
  bool outgoing = true;  // the flow runs along the polyline (unstable branch) or against it
};

struct Separatrix {
  int saddle = -1;  // index into the sorted equilibria
  double U = 0.0;
  std::array<SeparatrixBranch, 4> branches;
  bool homoclinic = true;  // every branch returns to the saddle
  int to = -1;             // heteroclinic: the other saddle reached (-1 when homoclinic)
  // Heteroclinic: the gap |ΔU| between the two saddles' levels (0 when they agree exactly, as
  // by symmetry), and whether it is within their rounding errors ("the saddle levels coincide to
  // working precision": a seam band that narrow cannot be excluded). A gap above the rounding but
  // within level_tolerance is a real, unresolved seam band.
  double level_gap = 0.0;
  bool levels_coincide_to_working_precision = false;
};

// |(U2 − offset)(a) − (U2 − offset)(b)|, the gap between two equilibria's levels.
double LevelGap(const Energy& energy, const Equilibrium& a, const Equilibrium& b);

// Throws InputError naming the option unless the distances, the spacing and the turn are
// positive and finite (the distances below 0.5 rad), level_tolerance >= 0 and max_steps >= 1.
void Validate(const SeparatrixOptions& options);

// One Separatrix per saddle of `equilibria`, in the order of the saddles. Throws InputError for
// an equilibrium below min_curvature_ratio (above) and std::runtime_error if a branch does not
// end within max_steps.
std::vector<Separatrix> TraceSeparatrices(const Energy& energy, const EquilibriumSet& equilibria,
                                          const SeparatrixOptions& options = {});

}  // namespace gyrophase
