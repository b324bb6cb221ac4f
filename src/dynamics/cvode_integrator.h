#pragma once
// A small RAII wrapper of SUNDIALS CVODE (6.4) for y' = f(t, y), y ∈ Rᴺ, serial vectors.
//
// It owns the SUNContext, the N_Vectors, the nonlinear solver (fixed-point iteration for
// Adams, Newton with a dense linear solver and difference-quotient Jacobian for BDF) and the
// CVODE memory, and frees them in reverse order. It steps in CV_ONE_STEP mode; values between
// steps come from CVODE's own dense output (CVodeGetDky), never from restarts.
//
// Options: Adams–Moulton (orders 1..12, for non-stiff problems) or BDF (orders 1..5);
// relative tolerance rtol and per-component absolute tolerances atol (CVodeSVtolerances);
// an optional stop time; root functions g(t, y) with directions (CVodeRootInit,
// CVodeSetRootDirection); for BDF an optional projection onto a constraint manifold
// (CVodeSetProjFn; CVODE supports projection only with BDF).
//
// Bounded work: every integrator has a total step budget (options.max_steps calls of Step(),
// i.e. internal steps and root returns; Step() throws StepBudgetError beyond it), CVODE's per-call limit (CVodeSetMaxNumSteps,
// options.max_steps_per_call, for calls that take several steps) and an optional minimum
// step size (CVodeSetMinStep, options.min_step, s; 0: none). The callers (dynamics/simulation.h,
// dynamics/stationary_regime.h) turn a spent budget into an InputError about the scene.
//
// Failure behaviour: every CVODE flag other than success becomes a CvodeError (StepFailureError
// for CV_ERR_FAILURE and CV_CONV_FAILURE) whose message
// names the CVODE function, the flag (CVodeGetReturnFlagName), the time reached and the text
// CVODE reported through its error handler (nothing is printed to stderr). An exception
// thrown by a user callback stops the step (the callback returns an unrecoverable failure to
// CVODE) and is rethrown unchanged by the wrapper call that ran it.

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gyrophase {

class CvodeError : public std::runtime_error {
 public:
  CvodeError(const std::string& message, int flag) : std::runtime_error(message), flag_(flag) {}
  int Flag() const { return flag_; }

 private:
  int flag_;
};

// The integrator gave up on a step: repeated error-test or corrector-convergence failures
// down to the smallest step it can take (CVODE's and ARKODE's ERR_FAILURE and CONV_FAILURE).
// On a correct right-hand side this is the problem's stiffness, not a bug.
class StepFailureError : public CvodeError {
 public:
  using CvodeError::CvodeError;
};

// The total step budget exceeded: steps() internal steps reached t() (s), short of the goal.
class StepBudgetError : public CvodeError {
 public:
  StepBudgetError(const std::string& message, long steps, double t)
      : CvodeError(message, -1), steps_(steps), t_(t) {}
  long Steps() const { return steps_; }
  double T() const { return t_; }

 private:
  long steps_;
  double t_;
};

// The time integrators of the averaged equations: CVODE's Adams–Moulton (non-stiff, the
// default) and BDF (stiff), and Verner's 9(8) explicit Runge–Kutta pair in ARKODE's ERKStep
// (dynamics/erk_integrator.h; non-stiff, fewer and cheaper steps at tight tolerances).
enum class IntegrationMethod { kAdams, kBdf, kVerner98 };

// "adams", "bdf", "verner98": the names of the command line and the outputs.
std::string_view ToString(IntegrationMethod method);
// The method of one of those names; none for any other text.
std::optional<IntegrationMethod> ParseIntegrationMethod(std::string_view name);
// The library that integrates with it: "SUNDIALS CVODE" or "SUNDIALS ARKODE (ERKStep)".
std::string_view IntegratorLibrary(IntegrationMethod method);

// Default total step budget of one integration: 10^7 internal steps (some tens of seconds of
// work for the averaged equations). A long run of gyrophase's scenes takes 10^4..10^5.
inline constexpr long kDefaultMaxSteps = 10'000'000;

struct CvodeOptions {
  IntegrationMethod method = IntegrationMethod::kAdams;
  double rtol = 1e-10;
  std::vector<double> atol;           // one per component, > 0
  long max_steps = kDefaultMaxSteps;  // total internal steps, > 0
  long max_steps_per_call = 500;      // CVodeSetMaxNumSteps (CVODE's default), > 0
  double min_step = 0.0;              // s, CVodeSetMinStep; 0: no minimum
};

// ydot = f(t, y); y and ydot have N components.
using OdeRightHandSide = std::function<void(double t, const double* y, double* ydot)>;
// g[i](t, y), i = 0 .. count−1.
using OdeRootFunctions = std::function<void(double t, const double* y, double* g)>;
// The correction c with y + c on the constraint manifold; err (may be null) is the local
// error estimate, to be replaced by its projection onto the manifold's tangent space.
using OdeProjection =
    std::function<void(double t, const double* y, double* correction, double* err)>;

struct CvodeStatistics {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_convergence_failures = 0;
  long root_evaluations = 0;
  long projections = 0;
  int last_order = 0;
  double last_step = 0.0;
};

// What one Step() of an integrator returned (CvodeIntegrator, ErkIntegrator).
enum class StepKind { kStep, kRoot, kStopTime };
struct StepResult {
  StepKind kind = StepKind::kStep;
  double t = 0.0;          // the time returned (the root's time for kRoot)
  std::vector<int> roots;  // for kRoot: which g[i] vanished (±1: direction), else 0
};

class CvodeIntegrator {
 public:
  using StepKind = gyrophase::StepKind;
  using StepResult = gyrophase::StepResult;
  CvodeIntegrator(OdeRightHandSide f, double t0, const std::vector<double>& y0,
                  const CvodeOptions& options);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  int Size() const;
  void SetStopTime(double t_stop);
  // `directions[i]`: +1 only roots where g[i] increases, −1 where it decreases, 0 both.
  void SetRootFunctions(int count, OdeRootFunctions g, const std::vector<int>& directions);
  // BDF only (CvodeError otherwise).
  void SetProjection(OdeProjection projection);

  // One internal step (or the return of a root found in the last step). State() then holds
  // y(t) at the returned time. Throws StepBudgetError once max_steps calls are spent.
  StepResult Step();
  // Step() calls so far (internal steps, and the returns of roots: few).
  long StepsTaken() const;

  const std::vector<double>& State() const;
  // y(t) from the dense output, for t in the last step [t_n − h_n, t_n].
  std::vector<double> Interpolate(double t) const;

  CvodeStatistics Statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrophase
