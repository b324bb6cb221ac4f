// The CVODE wrapper on problems with exact solutions.

#include "dynamics/cvode_integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gyrophase {
namespace {

// y = (cos t, −sin t): y0' = y1, y1' = −y0; |y| = 1.
void Oscillator(double, const double* y, double* ydot) {
  ydot[0] = y[1];
  ydot[1] = -y[0];
}

CvodeOptions Tight(IntegrationMethod method) {
  CvodeOptions o;
  o.method = method;
  o.rtol = 1e-11;
  o.atol = {1e-13, 1e-13};
  return o;
}

class CvodeMethods : public ::testing::TestWithParam<IntegrationMethod> {};

TEST_P(CvodeMethods, DenseOutputMatchesTheExactSolution) {
  CvodeIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, Tight(GetParam()));
  integrator.SetStopTime(20.0);
  // Global error of a tolerance-1e-11 run over ~3 periods (Adams, BDF at order <= 5 with
  // more error growth): 1e-8 absolute.
  const double kGlobalError = 1e-8;
  double t_previous = 0.0;
  int checked = 0;
  while (true) {
    const auto step = integrator.Step();
    // Interior points of the last step, from the interpolating polynomial.
    for (double f : {0.25, 0.5, 0.75}) {
      const double t = t_previous + f * (step.t - t_previous);
      const std::vector<double> y = integrator.Interpolate(t);
      EXPECT_NEAR(y[0], std::cos(t), kGlobalError);
      EXPECT_NEAR(y[1], -std::sin(t), kGlobalError);
      ++checked;
    }
    t_previous = step.t;
    if (step.kind == CvodeIntegrator::StepKind::kStopTime) break;
  }
  EXPECT_DOUBLE_EQ(t_previous, 20.0);
  EXPECT_GT(checked, 30);
}

TEST_P(CvodeMethods, RootsAreFoundInTheirDirection) {
  CvodeIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, Tight(GetParam()));
  integrator.SetStopTime(12.0);
  // g = y0 = cos t; increasing zeros at 3π/2 + 2πk.
  integrator.SetRootFunctions(1, [](double, const double* y, double* g) { g[0] = y[0]; }, {+1});
  std::vector<double> roots;
  while (true) {
    const auto step = integrator.Step();
    if (step.kind == CvodeIntegrator::StepKind::kRoot) {
      EXPECT_EQ(step.roots[0], 1);
      roots.push_back(step.t);
    }
    if (step.kind == CvodeIntegrator::StepKind::kStopTime) break;
  }
  ASSERT_EQ(roots.size(), 2u);
  const double kRootError = 1e-8;  // the global error of y0 divided by |y0'| = 1
  EXPECT_NEAR(roots[0], 1.5 * std::numbers::pi, kRootError);
  EXPECT_NEAR(roots[1], 3.5 * std::numbers::pi, kRootError);
}

INSTANTIATE_TEST_SUITE_P(AdamsAndBdf, CvodeMethods,
                         ::testing::Values(IntegrationMethod::kAdams, IntegrationMethod::kBdf));

TEST(CvodeIntegrator, BdfProjectionKeepsTheCircle) {
  CvodeOptions options = Tight(IntegrationMethod::kBdf);
  options.rtol = 1e-6;  // loose: without projection |y| would drift by ~1e-5 here
  options.atol = {1e-8, 1e-8};
  CvodeIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, options);
  integrator.SetStopTime(100.0);
  integrator.SetProjection([](double, const double* y, double* correction, double* err) {
    const double r = std::hypot(y[0], y[1]);
    correction[0] = y[0] / r - y[0];
    correction[1] = y[1] / r - y[1];
    if (err) {
      const double radial = (err[0] * y[0] + err[1] * y[1]) / (r * r);
      err[0] -= radial * y[0];
      err[1] -= radial * y[1];
    }
  });
  double worst = 0.0;
  while (true) {
    const auto step = integrator.Step();
    const auto& y = integrator.State();
    worst = std::max(worst, std::abs(std::hypot(y[0], y[1]) - 1.0));
    if (step.kind == CvodeIntegrator::StepKind::kStopTime) break;
  }
  EXPECT_LT(worst, 1e-13);  // projected after every step: rounding only
  EXPECT_GT(integrator.Statistics().projections, 0);
}

TEST(CvodeIntegrator, ProjectionNeedsBdf) {
  CvodeIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, Tight(IntegrationMethod::kAdams));
  try {
    integrator.SetProjection([](double, const double*, double*, double*) {});
    FAIL() << "expected CvodeError";
  } catch (const CvodeError& e) {
    EXPECT_EQ(e.Flag(), -22);  // CV_ILL_INPUT
    EXPECT_NE(std::string(e.what()).find("CVodeSetProjFn failed with CV_ILL_INPUT"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("BDF"), std::string::npos) << e.what();
  }
}

TEST(CvodeIntegrator, FailuresBecomeReadableErrors) {
  CvodeIntegrator integrator(Oscillator, 0.0, {1.0, 0.0}, Tight(IntegrationMethod::kAdams));
  integrator.SetStopTime(2.0);
  integrator.Step();
  try {
    integrator.Interpolate(5.0);  // outside the last step
    FAIL() << "expected CvodeError";
  } catch (const CvodeError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.Flag(), -25);  // CV_BAD_T
    EXPECT_NE(what.find("CVODE CVodeGetDky failed with CV_BAD_T"), std::string::npos) << what;
    EXPECT_NE(what.find("at t = "), std::string::npos) << what;
  }
}

TEST(CvodeIntegrator, CallbackExceptionsPassThroughUnchanged) {
  CvodeIntegrator integrator(
      [](double t, const double* y, double* ydot) {
        if (t > 0.5) throw std::domain_error("rhs outside its domain");
        Oscillator(t, y, ydot);
      },
      0.0, {1.0, 0.0}, Tight(IntegrationMethod::kBdf));
  integrator.SetStopTime(2.0);
  EXPECT_THROW(while (integrator.Step().kind != CvodeIntegrator::StepKind::kStopTime){},
               std::domain_error);
}

}  // namespace
}  // namespace gyrophase
