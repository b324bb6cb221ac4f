#pragma once
// Time histories of the averaged equations (dynamics/averaged_equations.h) with SUNDIALS.
//
//   Simulate(equations, initial, options) -> Trajectory
//
// Integration: CVODE (dynamics/cvode_integrator.h), Adams (default; the averaged equations
// are not stiff) or BDF, or Verner 9(8) in ARKODE's ERKStep (dynamics/erk_integrator.h), rtol
// and atol as given, where atol is absolute for n and is scaled by the initial L for the
// components of K. Rows are written at t = 0, dt, 2dt, ... and t_end, from the integrator's
// values between steps (CVODE's dense output; for Verner one fixed step of the pair), with no
// restarts.
//
// The unit sphere |n| = 1: the right-hand side is evaluated at n/|n| (both exact terms of n'
// are tangent to the sphere), plus the radial relaxation −γ(|n| − 1) n/|n| with γ the bound
//   γ = L (max 1/J − min 1/J) + (Mge + e² |Re N1|) / L
// on the angular speed of n, which makes the sphere attracting at the nutation rate and does
// not touch the motion on it. With BDF, CVODE's projection (CVodeSetProjFn) also puts n back
// on the sphere after every step. The rows report n as integrated (|n| − 1 is the error).
//
// Events (the integrator's root finding):
//   - stationary speed: with stationary_tolerance > 0, the run stops when Ω enters
//     |Ω − Ωs| < stationary_tolerance · Ωs for one of stationary_speeds (a start inside the
//     band does not stop); the stop time gets its own final row;
//   - section (optional): the times where n · section_normal crosses 0 upwards, e.g. once per
//     nutation period.
// Otherwise the run ends at t_end.
//
// σ in the rows is continuous (unwrapped at every internal step); ρ ∈ [0, π]. Near ρ = 0 the
// azimuth is ill-defined and may turn fast.
//
// Bounded work (documented limits): t_end ≤ kMaxSimulationTime (10^9 s, about 32 years);
// at most kMaxRows (10^7) output rows; at most max_steps integrator steps (default 10^7). A run
// whose mean step after kStepProjectionStart steps projects to more than 4 × max_steps steps
// for the whole span stops at once rather than spending the budget. Either case is the scene's
// physics out of the model's reach (time scales far below t_end: the averaged equations too
// stiff for the span), an InputError that names the scene's time scale and what is allowed.
// Rows can be streamed (the `sink` overload): memory then stays flat whatever the row count.
//
// Failure behaviour: options or an initial state out of range throw InputError naming the
// option, its value and what is allowed; so do a spent step budget (above) and a step the
// integrator gives up on (StepFailureError: the scene is too stiff for the method, an
// InputError naming the method and suggesting BDF); any other SUNDIALS failure throws
// CvodeError (an internal error).

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include "dynamics/averaged_equations.h"
#include "dynamics/cvode_integrator.h"

namespace gyrophase {

inline constexpr double kMaxSimulationTime = 1e9;  // s, the largest t_end
inline constexpr long kMaxRows = 10'000'000;       // output rows of one run
inline constexpr long kStepProjectionStart = 10'000;

struct SimulationOptions {
  double t_end = 0.0;        // s, in (0, kMaxSimulationTime]
  std::optional<double> dt;  // output interval, s, > 0; default t_end / 1000
  IntegrationMethod method = IntegrationMethod::kAdams;
  double rtol = 1e-10;  // relative tolerance, in [1e-14, 1e-2]
  double atol = 1e-10;  // absolute tolerance of n (a unit vector: ≈ rtol); ×L0 for K; > 0
  std::vector<double> stationary_speeds;          // rad/s; stop targets
  double stationary_tolerance = 0.0;              // relative; 0: no stationary-speed stop
  std::optional<Eigen::Vector3d> section_normal;  // body axes; non-zero
  long max_steps = kDefaultMaxSteps;  // integrator steps of the run (cvode_integrator.h), > 0
};

// `angle` (rad) plus the multiple of 2π that puts it within π of `reference`: an azimuth such
// as σ continued along a motion sampled finely enough.
inline double ContinuedAngle(double angle, double reference) {
  return reference + std::remainder(angle - reference, 2.0 * std::numbers::pi);
}

// Throws InputError for an option out of range.
void ValidateSimulationOptions(const SimulationOptions& options);

// The output times of a run: t_k = min(k dt, t_end), k = 0..count, then t_end (unless t_count
// is within 1e-12 of it, which becomes t_end), one at a time (no array of 10^7 times).
class OutputTimes {
 public:
  explicit OutputTimes(const SimulationOptions& options);
  std::size_t Size() const { return static_cast<std::size_t>(last_) + 1; }
  double operator[](std::size_t index) const;

 private:
  double dt_, t_end_;
  long count_, last_ = 0;
};

struct TrajectorySample {
  double t = 0.0;  // s
  AveragedState state;
  AveragedObservables observed;  // observed.sigma unwrapped (continuous in t)
};

struct SectionCrossing {
  double t = 0.0;     // s
  Eigen::Vector3d n;  // where, body axes
};

enum class Termination { kEndTime, kStationarySpeed };
std::string_view ToString(Termination termination);

struct Trajectory {
  std::vector<TrajectorySample> samples;  // ascending t, first at t = 0
  std::size_t row_count = 0;              // rows of the run (samples.size() unless streamed)
  Termination termination = Termination::kEndTime;
  double end_time = 0.0;                           // s
  std::optional<double> stationary_speed;          // rad/s, the speed reached (kStationarySpeed)
  std::vector<SectionCrossing> section_crossings;  // upward, of n · section_normal = 0
  CvodeStatistics statistics;
};

Trajectory Simulate(const AveragedEquations& equations, const AveragedState& initial,
                    const SimulationOptions& options);

// Streaming: every row goes to `sink` as soon as it is computed, in order, and is not kept;
// the returned trajectory's `samples` hold only the first and the last row, `row_count` all.
using TrajectorySink = std::function<void(const TrajectorySample&)>;
Trajectory Simulate(const AveragedEquations& equations, const AveragedState& initial,
                    const SimulationOptions& options, const TrajectorySink& sink);

}  // namespace gyrophase
