#pragma once
// The motion in the stable stationary regime of an isotropic suspension (docs/model.md §4, the
// paper's section 3), integrated with CVODE: Ω, L and ρ are constant (Im N1 = 0), the body
// part moves along a level curve of U2 and the kinetic moment drifts in σ:
//
//   n' = (1/L) n × ∇U2(n),   σ' = −(M g e / L) h,   h = n·d           (U2, Q, b: portrait/energy.h)
//
// This is the averaged system of dynamics/averaged_equations.h at Im N1 = 0, stated with the
// portrait's coefficients (so a scene's [portrait] overrides apply, and the motion is the one
// the portrait draws). Samples come at the requested times from CVODE's dense output; the
// marker of an animation therefore moves with the physical speed (slowly near a saddle).
//
// Bounded work: at most options.max_steps CVODE steps (default 10^7); a run whose mean step
// after kStationaryProjectionStart steps projects to more than 4 × max_steps for the span
// stops at once. Either is an InputError naming the span, the mean step and the budget.
//
// Failure behaviour: InputError for unsorted or negative times, a zero n0, tolerances out of
// range, a spent step budget (above); CvodeError for any other CVODE failure.

#include <Eigen/Core>
#include <vector>

#include "dynamics/cvode_integrator.h"
#include "model/energy.h"

namespace gyrophase {

inline constexpr long kStationaryProjectionStart = 10'000;

struct StationaryRegimeOptions {
  double rtol = 1e-11;
  double atol = 1e-13;                // for n (unit vector) and σ (rad)
  long max_steps = kDefaultMaxSteps;  // CVODE steps (cvode_integrator.h), > 0
};

struct StationarySample {
  double t = 0.0;      // s
  Eigen::Vector3d n;   // direction of L in body axes (unit up to the tolerance)
  double sigma = 0.0;  // rad, continuous (not wrapped)
  double h = 0.0;      // n·d
};

// Samples at `times` (ascending, >= 0), starting from n0 (normalised) and σ0 at t = 0.
std::vector<StationarySample> SimulateStationaryRegime(const Energy& energy,
                                                       const Eigen::Vector3d& n0, double sigma0,
                                                       const std::vector<double>& times,
                                                       const StationaryRegimeOptions& options = {});

}  // namespace gyrophase
