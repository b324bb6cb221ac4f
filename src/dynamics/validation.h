#pragma once
// How far the averaged equations are from the rotor they approximate: the un-averaged motion
// (dynamics/full_rotor.h) and the averaged one (dynamics/simulation.h) side by side.
//
//   1. The un-averaged rotor starts at t = 0 from the slow state (K, n) with the spin phase
//      given, each axis at its static equilibrium and the regulators at rest, and is integrated
//      with CVODE. Its transient (the regulators taking up the unbalance's rotating force)
//      decays by exp(−10) in the default settle time 10/r, r the closed loops' slowest decay.
//   2. Its slow state is estimated at the row times t = settle, settle + dt, …, t_end from
//      windows of `window` spin periods centred on them (dynamics/slow_estimate.h).
//   3. The averaged equations start at t = settle from the un-averaged slow state estimated
//      there, and are integrated to t_end with rows at the same times.
// So each row's difference is what the averaged model gets wrong about the evolution from a
// common slow state, and the changes over [settle, t_end] are compared directly.
//
// Method of the un-averaged run: Adams–Moulton when the suspension's fastest pole is within
// kAdamsPoleRatio spin rates, else BDF. The step that resolves the spin to rtol ~1e-10 is about
// 1 % of a spin period, h ≈ 0.06/Ω; Adams' stability region at its higher orders is |hλ| ≲ 1,
// so poles up to ~10 Ω are resolved by that step at no cost; faster poles make the problem
// stiff, where BDF steps past them.
//
// Bounded work: the un-averaged run has a step budget (max_steps); spending it is an InputError
// naming the time reached. Options out of range: InputError naming the option, its value and
// what is allowed.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "dynamics/averaged_equations.h"
#include "dynamics/cvode_integrator.h"
#include "dynamics/full_rotor.h"
#include "dynamics/slow_estimate.h"

namespace gyrophase {

inline constexpr double kAdamsPoleRatio = 10.0;
inline constexpr int kMinWindow = 3;  // spin periods: see ValidationOptions
inline constexpr long kMaxValidationRows = 1'000'000;
inline constexpr double kSettleDecays = 10.0;  // default settle: this many decay times

struct ValidationOptions {
  double t_end = 0.0;            // s, > settle
  std::optional<double> settle;  // s, ≥ half a window; default kSettleDecays / slowest decay
  int window = 4;                // spin periods per estimation window, 1..64
  std::optional<double> dt;      // s, row interval; default (t_end − settle) / 200
  double spin_phase = 0.0;       // rad
  double rtol = 1e-10;           // of the un-averaged run, in [1e-13, 1e-4]
  std::optional<IntegrationMethod> method;  // default: by stiffness (above)
  long max_steps = kDefaultMaxSteps;        // of the un-averaged run
  int samples_per_period = 32;              // of the spin, for the estimator, ≥ 8
  SlowEstimateOptions estimator;
};

// Throws InputError for an option out of range (settle needs the spin period to check).
void ValidateValidationOptions(const ValidationOptions& options);

struct SlowObservation {
  double L = 0.0;      // |K|, N·m·s
  double rho = 0.0;    // rad
  double sigma = 0.0;  // rad, continuous along the rows
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
};

struct ValidationRow {
  double t = 0.0;  // s
  SlowObservation full, averaged;
};

// Changes over [settle, t_end].
struct ModelChanges {
  double delta_L = 0.0;      // N·m·s
  double delta_rho = 0.0;    // rad
  double delta_sigma = 0.0;  // rad
};

struct ValidationResult {
  std::vector<ValidationRow> rows;  // at settle, settle + dt, …, t_end
  ModelChanges full, averaged;
  double max_rel_error_L = 0.0;  // max |L_full − L_avg| / L_avg over the rows
  double max_error_rho = 0.0;    // rad
  double max_error_sigma = 0.0;  // rad
  double max_error_n = 0.0;      // rad, the angle between the two n
  double settle = 0.0;           // s, as used
  double spin_period = 0.0;      // s, 2π/Ω at the start
  IntegrationMethod method = IntegrationMethod::kAdams;  // of the un-averaged run
  CvodeStatistics full_statistics, averaged_statistics;
};

ValidationResult Validate(const FullRotorEquations& full, const AveragedEquations& averaged,
                          const SlowState& initial, const ValidationOptions& options);

}  // namespace gyrophase
