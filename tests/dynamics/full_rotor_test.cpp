// The un-averaged rotor (dynamics/full_rotor.h): each axis's realisation against the closed
// loop of model/channel.h, and the slow-part estimator (dynamics/slow_estimate.h) on signals
// with a known slow part.

#include "dynamics/full_rotor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "dynamics/cvode_integrator.h"
#include "dynamics/slow_estimate.h"
#include "model/channel.h"
#include "test_scenes.h"

namespace gyrophase {
namespace {

using testing::DefaultScene;

// The transfer function from e_i to −F_i of the state-space axis equals W_i/g_i of the channel
// (paper (1.4), W = p²V/(p² + V/M)) to 1e-12 relative, on a log grid of 0.1..1000 rad/s,
// for every kind of regulator gyrophase has.
TEST(FullRotor, EachAxisReproducesTheClosedLoopW) {
  std::vector<std::pair<const char*, ChannelParameters>> channels;
  const Scene scene = DefaultScene();
  ChannelParameters c = scene.suspension[0];
  channels.push_back({"static + filter (default)", c});
  c.regulator.filter.reset();
  channels.push_back({"static T1 = 0", c});
  c.regulator.T1 = c.regulator.T;
  channels.push_back({"static T1 = T", c});
  c.regulator.T1 = 0.03;
  channels.push_back({"static general", c});
  c.regulator.kind = RegulatorKind::kAstatic;
  channels.push_back({"astatic", c});
  c.regulator.kind = RegulatorKind::kPassive;
  c.kappa = 0.0;
  channels.push_back({"passive", c});
  c.regulator.kind = RegulatorKind::kRational;
  c.kappa = 50.0;
  c.regulator.numerator = {1.0, 0.3};
  c.regulator.denominator = {1.0, 0.02, 1e-4};
  channels.push_back({"rational", c});
  for (const auto& [name, parameters] : channels) {
    SCOPED_TRACE(name);
    const FullRotorEquations full(scene.rotor, {parameters, parameters, parameters});
    const Channel channel(parameters, scene.rotor.mass);
    for (double omega = 0.1; omega <= 1000.0; omega *= 1.25) {
      const std::complex<double> p(0.0, omega);
      const std::complex<double> expected = channel.W(p);  // gain 1: the gain enters in Rates
      const std::complex<double> got = full.Axis(0).W(p);
      EXPECT_LE(std::abs(got - expected), 1e-12 * std::abs(expected)) << "Ω = " << omega;
    }
  }
}

// The free body (e = 0): no torque, so K stays, and n(t) in body axes is the Euler–Poinsot
// motion with the classical period (Landau–Lifshitz §37; docs/model.md §4): for A, B, C = 1,
// 1.05, 1.1, L = 10 and n0 = (sin 0.5, 0, cos 0.5), T = 12.57550716502 s. After one period the
// un-averaged rotor's n is back at n0 to 1e-7 (CVODE at rtol 1e-11 over 19 spin turns), and
// halfway it is not (so the check can fail: a wrong quaternion order or a missing Rotᵀ turns n
// the other way or not at all). The axes' states stay at their equilibrium at t = 0.
TEST(FullRotor, TheFreeBodyNutatesWithTheEulerPoinsotPeriod) {
  Scene scene = DefaultScene();
  scene.rotor.unbalance = 0.0;
  const FullRotorEquations full(scene.rotor, scene.suspension);
  const Eigen::Vector3d n0(std::sin(0.5), 0.0, std::cos(0.5));
  SlowState slow;
  slow.K = 10.0 * Eigen::Vector3d(0.3, -0.4, std::sqrt(1.0 - 0.25)).normalized();
  slow.n = n0;
  const std::vector<double> y0 = full.InitialState(slow, 0.7);
  std::vector<double> ydot(y0.size());
  full.Rates(y0.data(), ydot.data());
  for (std::size_t k = 7; k < y0.size(); ++k) EXPECT_NEAR(ydot[k], 0.0, 1e-12) << k;
  CvodeOptions options;
  options.rtol = 1e-11;
  options.atol.assign(y0.size(), 1e-12);
  CvodeIntegrator cvode([&](double, const double* y, double* d) { full.Rates(y, d); }, 0.0, y0,
                        options);
  constexpr double kPeriod = 12.57550716502;
  cvode.SetStopTime(kPeriod);
  std::optional<SlowState> halfway;
  for (;;) {
    const CvodeIntegrator::StepResult step = cvode.Step();
    if (!halfway && step.t >= 0.5 * kPeriod)
      halfway = full.Slow(cvode.Interpolate(0.5 * kPeriod).data());
    if (step.kind == CvodeIntegrator::StepKind::kStopTime || step.t >= kPeriod) break;
  }
  const SlowState end = full.Slow(cvode.Interpolate(kPeriod).data());
  EXPECT_LE((end.K - slow.K).norm(), 1e-9 * slow.K.norm());
  EXPECT_LE((end.n - n0).norm(), 1e-7) << end.n.transpose();
  ASSERT_TRUE(halfway);
  EXPECT_GE((halfway->n - n0).norm(), 0.1);
}

// A slow part that turns 2.5 rad over the window (a 5 % triaxial nutation over 4 spin periods),
// plus the spin's first two harmonics: the estimate recovers the slow part at the centre to
// the degree-8 polynomial's 2e-5 of the swing (dynamics/slow_estimate.h), where a plain mean
// is off by a quarter of it.
TEST(SlowEstimate, RecoversTheSlowPartThroughTheNutationsCurvature) {
  const double omega = 50.0, nu = 5.0;  // spin and nutation rates, rad/s
  const double period = 2.0 * std::numbers::pi / omega;
  const double tc = 3.0;
  std::vector<double> t;
  Eigen::MatrixXd values(129, 1);
  for (int k = 0; k <= 128; ++k) {
    const double tk = tc + (k - 64) * (4.0 * period / 128.0);
    t.push_back(tk);
    values(k, 0) = std::cos(nu * tk) + 1e-3 * std::cos(omega * (tk - tc) + 0.3) +
                   4e-4 * std::sin(2.0 * omega * (tk - tc));
  }
  const double truth = std::cos(nu * tc);
  const double estimate = SlowEstimate(t, values, tc, omega)(0);
  EXPECT_LE(std::abs(estimate - truth), 1e-7);  // 2.4e-9 measured, well inside the 2e-5 bound
  const double mean = values.mean();
  EXPECT_GT(std::abs(mean - truth), 0.1 * std::abs(truth));  // the plain mean's bias
}

}  // namespace
}  // namespace gyrophase
