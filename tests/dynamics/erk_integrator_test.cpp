// The ARKODE ERKStep wrapper with Verner 9(8) (dynamics/erk_integrator.h) on problems with
// exact solutions, and its bounded work and failures.

#include "dynamics/erk_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <stdexcept>

namespace gyrophase {
namespace {

// y = (cos t, −sin t): y0' = y1, y1' = −y0.
void Oscillator(double, const double* y, double* ydot) {
  ydot[0] = y[1];
  ydot[1] = -y[0];
}

ErkOptions Tight() {
  ErkOptions o;
  o.rtol = 1e-11;
  o.atol = {1e-13, 1e-13};
  return o;
}

TEST(ErkIntegrator, StepsAndStopTimesFollowTheExactSolution) {
  // Stops at t = 1, 2, ..., 20 (as the simulation sets them at its output times): each returns
  // kStopTime at exactly that time with the state of a step that ends there.
  ErkIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, Tight());
  // Global error of a tolerance-1e-11 run over ~3 periods: 1e-9 absolute.
  const double kGlobalError = 1e-9;
  int stops = 0;
  for (int k = 1; k <= 20; ++k) {
    integrator.SetStopTime(k);
    while (true) {
      const StepResult step = integrator.Step();
      const std::vector<double>& y = integrator.State();
      EXPECT_NEAR(y[0], std::cos(step.t), kGlobalError) << step.t;
      EXPECT_NEAR(y[1], -std::sin(step.t), kGlobalError) << step.t;
      if (step.kind == StepKind::kStopTime) {
        EXPECT_EQ(step.t, static_cast<double>(k));
        ++stops;
        break;
      }
    }
  }
  EXPECT_EQ(stops, 20);
  const CvodeStatistics s = integrator.Statistics();
  EXPECT_EQ(s.last_order, 9);
  EXPECT_GT(s.steps, 20);
  EXPECT_GE(s.rhs_evaluations, 15 * s.steps);  // 16 stages, the first shared with the last step
}

TEST(ErkIntegrator, ValuesBetweenStepsHaveTheMethodsAccuracy) {
  // Interpolate(t) is one fixed step of the pair from the start of the last step: as accurate
  // as the steps themselves. At rtol 1e-8 the steps here are long (about 0.3 s, checked), so
  // that ARKODE's degree-5 interpolant, with an error of about h⁶/720 · |y⁽⁶⁾| ≈ 1e-6, would
  // fail the bound: the worst error at the step ends, twice over (the shorter step to t has
  // its own, smaller local error). Each value costs the pair's 16 stages and ARKODE's
  // own evaluations at the start and the end of the step (5 here), counted in the statistics.
  ErkOptions options;
  options.rtol = 1e-8;
  options.atol = {1e-10, 1e-10};
  ErkIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, options);
  integrator.SetStopTime(20.0);
  double t_previous = 0.0, longest = 0.0, worst_step = 0.0, worst_value = 0.0;
  long values = 0;
  while (true) {
    const StepResult step = integrator.Step();
    longest = std::max(longest, step.t - t_previous);
    const std::vector<double>& y_end = integrator.State();
    worst_step =
        std::max(worst_step, std::hypot(y_end[0] - std::cos(step.t), y_end[1] + std::sin(step.t)));
    for (double f : {0.25, 0.5, 0.75}) {
      const double t = t_previous + f * (step.t - t_previous);
      const std::vector<double> y = integrator.Interpolate(t);
      ++values;
      worst_value = std::max(worst_value, std::hypot(y[0] - std::cos(t), y[1] + std::sin(t)));
    }
    EXPECT_EQ(integrator.Interpolate(step.t), integrator.State());
    // A time within rounding of the step's start is the start (ARKODE refuses so short a step).
    const std::vector<double> y_start = integrator.Interpolate(std::nextafter(t_previous, 1e9));
    EXPECT_NEAR(y_start[0], std::cos(t_previous), 2.0 * worst_step + 1e-15);
    t_previous = step.t;
    if (step.kind == StepKind::kStopTime) break;
  }
  std::cout << "[ measured ] longest step " << longest << " s, worst error at step ends "
            << worst_step << ", between steps " << worst_value << "\n";
  EXPECT_GT(longest, 0.25);
  EXPECT_LE(worst_value, 2.0 * worst_step);
  const CvodeStatistics s = integrator.Statistics();
  EXPECT_GE(s.rhs_evaluations, 15 * s.steps + 16 * values);
  EXPECT_LE(s.rhs_evaluations, 16 * s.steps + 22 * values + 2);
}

TEST(ErkIntegrator, RootsAreFoundInTheirDirection) {
  ErkIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, Tight());
  integrator.SetStopTime(12.0);
  // g = y0 = cos t; increasing zeros at 3π/2 + 2πk.
  integrator.SetRootFunctions(1, [](double, const double* y, double* g) { g[0] = y[0]; }, {+1});
  std::vector<double> roots;
  while (true) {
    const StepResult step = integrator.Step();
    if (step.kind == StepKind::kRoot) {
      EXPECT_EQ(step.roots[0], 1);
      roots.push_back(step.t);
    }
    if (step.kind == StepKind::kStopTime) break;
  }
  ASSERT_EQ(roots.size(), 2u);
  // Located on the interpolant (above: 1e-6 at worst inside a step; near the step ends,
  // where ARKODE's root search ends, far less): 1e-8 s, |g'| = 1.
  const double kRootError = 1e-8;
  EXPECT_NEAR(roots[0], 1.5 * std::numbers::pi, kRootError);
  EXPECT_NEAR(roots[1], 3.5 * std::numbers::pi, kRootError);
}

TEST(ErkIntegrator, StepBudgetIsBounded) {
  ErkOptions options = Tight();
  options.max_steps = 5;
  ErkIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, options);
  integrator.SetStopTime(100.0);
  for (int i = 0; i < 5; ++i) integrator.Step();
  try {
    integrator.Step();
    FAIL() << "expected StepBudgetError";
  } catch (const StepBudgetError& e) {
    EXPECT_EQ(e.Steps(), 5);
    EXPECT_GT(e.T(), 0.0);
    EXPECT_NE(std::string(e.what()).find("step budget of 5 steps"), std::string::npos) << e.what();
  }
}

TEST(ErkIntegrator, FailuresBecomeReadableErrors) {
  ErkIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, Tight());
  integrator.SetStopTime(2.0);
  const StepResult step = integrator.Step();
  try {
    integrator.SetStopTime(-1.0);  // behind the current time
    FAIL() << "expected CvodeError";
  } catch (const CvodeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ARKODE ERKStepSetStopTime failed with ARK_ILL_INPUT"), std::string::npos)
        << what;
    EXPECT_NE(what.find("at t = "), std::string::npos) << what;
  }
  try {
    integrator.Interpolate(50.0);  // far outside the last step
    FAIL() << "expected CvodeError";
  } catch (const CvodeError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t = 50 s lies outside the last step [0, "), std::string::npos) << what;
    EXPECT_GT(step.t, 0.0);
  }
  EXPECT_THROW(ErkIntegrator(Oscillator, 0.0, {1.0, 0.0}, ErkOptions{}), std::invalid_argument);
}

TEST(ErkIntegrator, CallbackExceptionsPassThroughUnchanged) {
  ErkIntegrator integrator(
      [](double t, const double* y, double* ydot) {
        if (t > 0.5) throw std::domain_error("rhs outside its domain");
        Oscillator(t, y, ydot);
      },
      0.0, {1.0, 0.0}, Tight());
  integrator.SetStopTime(2.0);
  EXPECT_THROW(while (integrator.Step().kind != StepKind::kStopTime){}, std::domain_error);
}

}  // namespace
}  // namespace gyrophase
