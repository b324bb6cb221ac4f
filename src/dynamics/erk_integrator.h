#pragma once
// A RAII wrapper of SUNDIALS ARKODE's explicit Runge–Kutta stepper ERKStep (ARKODE 5.4) with
// Verner's 9(8) pair (dynamics/verner_9_8.h) for y' = f(t, y), y ∈ Rᴺ, serial vectors: the
// same interface as CvodeIntegrator (dynamics/cvode_integrator.h), so that the simulation
// takes either.
//
// Why: on the smooth, non-stiff averaged equations at tight tolerances a high-order one-step
// method needs far fewer steps than Adams (the 10⁴-period long run at the accuracy of Adams
// at rtol 1e-10: about a quarter of the steps, each of 15 right-hand sides but with
// little of CVODE's per-step overhead; README, benchmarks).
//
// It owns the SUNContext, the N_Vectors (with the direct serial operations,
// dynamics/serial_vector_ops.h), the Butcher table and the ARKODE memory. It steps in
// ARK_ONE_STEP mode. A value between steps (Interpolate) is one fixed step of the same pair
// from the start of the last step to t, on a second ERKStep: of the method's order, where
// ARKODE's Hermite interpolant has degree 5 (a stop time at every output instead would cut
// the steps short there, and the step size would then take many steps to recover). Roots of
// g are located by ARKODE on its interpolant: their times are good to the interpolant's
// error (about 1e-10 of a period on this project's problems; tests/dynamics); the state
// returned at a root is again that fixed step's.
//
// Options, bounded work and failure behaviour as for CvodeIntegrator: rtol and per-component
// atol (ERKStepSVtolerances), a total step budget (StepBudgetError), ARKODE's per-call limit
// and minimum step, stop time, root functions with directions. Every ARKODE flag other than
// success becomes a CvodeError (the project's SUNDIALS error; StepFailureError for
// ARK_ERR_FAILURE and ARK_CONV_FAILURE) naming the ARKODE function, the
// flag, the time reached and ARKODE's message; a callback's exception is rethrown unchanged.
// A stop time, once reached, is cleared (ARKODE's rule): set the next one after it.

#include <memory>
#include <vector>

#include "dynamics/cvode_integrator.h"

namespace gyrophase {

struct ErkOptions {
  double rtol = 1e-10;
  std::vector<double> atol;           // one per component, > 0
  long max_steps = kDefaultMaxSteps;  // total Step() calls, > 0
  long max_steps_per_call = 500;      // ERKStepSetMaxNumSteps, > 0
  double min_step = 0.0;              // s, ERKStepSetMinStep; 0: no minimum
};

class ErkIntegrator {
 public:
  using StepKind = gyrophase::StepKind;
  using StepResult = gyrophase::StepResult;

  ErkIntegrator(OdeRightHandSide f, double t0, const std::vector<double>& y0,
                const ErkOptions& options);
  ~ErkIntegrator();
  ErkIntegrator(const ErkIntegrator&) = delete;
  ErkIntegrator& operator=(const ErkIntegrator&) = delete;

  int Size() const;
  void SetStopTime(double t_stop);
  // `directions[i]`: +1 only roots where g[i] increases, −1 where it decreases, 0 both.
  void SetRootFunctions(int count, OdeRootFunctions g, const std::vector<int>& directions);

  // One internal step (or the return of a root found in it, or of the stop time). State()
  // then holds y at the returned time. Throws StepBudgetError once max_steps calls are spent.
  StepResult Step();
  long StepsTaken() const;

  const std::vector<double>& State() const;
  // y(t) for t in the last step: one fixed step of the pair from its start (see above).
  std::vector<double> Interpolate(double t) const;

  // steps, right-hand sides (those of Interpolate included), error-test failures, root
  // evaluations; last_order is 9.
  CvodeStatistics Statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrophase
