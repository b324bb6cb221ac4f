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
  // Saddles whose levels differ by at most this · energy.Scale() are at the same level (a
  // narrower band of orbits between them is below the tracer's resolution).
  double level_tolerance = 1e-10;
  double max_point_spacing = 0.03;  // rad
  double max_point_turn = 0.05;     // rad per step at the local curvature
  int max_steps = 200000;
};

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
};

// Throws InputError naming the option unless the distances, the spacing and the turn are
// positive and finite (the distances below 0.5 rad), level_tolerance >= 0 and max_steps >= 1.
void Validate(const SeparatrixOptions& options);

// One Separatrix per saddle of `equilibria`, in the order of the saddles. Throws
// std::runtime_error if a branch does not end within max_steps.
std::vector<Separatrix> TraceSeparatrices(const Energy& energy, const EquilibriumSet& equilibria,
                                          const SeparatrixOptions& options = {});

}  // namespace gyrophase
