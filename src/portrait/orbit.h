#pragma once
// One closed orbit of n' = (1/L) n × ∇U2 on the sphere (docs/model.md §4): the level curve through
// a start point, traced in time by the Taylor integrator (portrait/taylor_flow.h), each step
// projected back onto both surfaces |n| = 1 and U2 = U2(start), the level difference formed
// relative to the start point without cancellation (level_set.h, ProjectOntoLevelOf). The orbit
// is closed exactly by the Poincaré section through the start point normal to the velocity there, its crossing solved by
// Newton on the dense output. Along with the curve the tracer integrates
//
//   T = ∮ dl / |n'|   (the time itself)   and   ∫ h dt, h = n·d,   so ⟨h⟩ = (1/T) ∫_0^T h dt,
//
// and the mean σ drift rate is −(M g e / L)⟨h⟩. Time steps follow the Taylor coefficients (they
// stay O(1/|saddle eigenvalue|) near a saddle, where the projection keeps the orbit on its own
// branch: its correction is ~1e-16, the gap to the other branch ~sqrt(|U − U_saddle|)).

#include <Eigen/Core>
#include <vector>

#include "model/energy.h"

namespace gyrophase {

struct OrbitOptions {
  // Local truncation error of a Taylor step, relative to |n| = 1.
  double step_tolerance = 1e-17;
  // Polyline: spacing at most this arc length (rad), and at most max_point_turn / curvature.
  double max_point_spacing = 0.03;
  double max_point_turn = 0.05;
  bool keep_points = true;
  // Keep the start of every Taylor step (ClosedOrbit::taylor_steps): the orbit's dense output.
  bool keep_taylor_steps = false;
  int max_steps = 1000000;
};

// The start of one Taylor step of the tracer: time t since the orbit's start point, the point
// n(t) the step is expanded about (after the projection onto the level), and ∫_0^t h dt. The
// step runs to the next one's t (the last to the period); TaylorFlow::Expand(energy, n) gives
// its dense output, exactly as the tracer used it.
struct TaylorStepStart {
  double t = 0.0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double h_integral = 0.0;
};

struct ClosedOrbit {
  double U = 0.0;
  double period = 0.0;           // T, in the time unit of L (s for SI coefficients)
  double mean_h = 0.0;           // ⟨h⟩ over one period
  double mean_sigma_rate = 0.0;  // −(M g e / L)⟨h⟩, rad per time unit
  // Extrema of h = n·d along the orbit: at the roots of dh/dt = d·n' of the Taylor dense output
  // (not at polyline vertices), so to ~1e-15; h_changes_sign = h_min < 0 < h_max.
  double h_min = 0.0, h_max = 0.0;
  Eigen::Vector3d n_min = Eigen::Vector3d::Zero(), n_max = Eigen::Vector3d::Zero();  // per axis
  bool h_changes_sign = false;
  // On both surfaces to ~1e-15; first = the start point, last = the closing point (they agree to
  // the integration error). Kept even if !keep_points when the caller needs it (see OrbitThrough).
  std::vector<Eigen::Vector3d> points;
  int steps = 0;
  std::vector<TaylorStepStart> taylor_steps;  // with OrbitOptions::keep_taylor_steps, ascending t
  double closing_error = 0.0;                 // |n(T) − n(0)| before closing
};

// start / |start|; throws InputError for a start point of zero or non-finite length.
Eigen::Vector3d NormalizedStartPoint(const Eigen::Vector3d& start);

// Throws InputError naming the option unless step_tolerance, max_point_spacing and
// max_point_turn are positive and finite (the last two below 1 rad) and max_steps >= 1.
void Validate(const OrbitOptions& options);

// Whether the unit vector n is an equilibrium of the flow to working precision:
// |n'| ≤ 1e-12 · scale / L (Energy::Scale).
bool IsEquilibrium(const Energy& energy, const Eigen::Vector3d& n);

// Throws InputError for a start point of zero or non-finite length, and for a start point at an
// equilibrium (no orbit: IsEquilibrium). Throws std::runtime_error if the orbit does
// not close within max_steps.
ClosedOrbit TraceClosedOrbit(const Energy& energy, const Eigen::Vector3d& start,
                             const OrbitOptions& options = {});

}  // namespace gyrophase
