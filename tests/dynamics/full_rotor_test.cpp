// The un-averaged rotor (dynamics/full_rotor.h): each axis's realisation against the closed
// loop of model/channel.h, and the slow-part estimator (dynamics/slow_estimate.h) on signals
// with a known slow part.

#include "dynamics/full_rotor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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
  c.gain = 1.7;
  channels.push_back({"rational, gain 1.7", c});
  for (const auto& [name, parameters] : channels) {
    SCOPED_TRACE(name);
    const FullRotorEquations full(scene.rotor, {parameters, parameters, parameters});
    const Channel channel(parameters, scene.rotor.mass);
    for (double omega = 0.1; omega <= 1000.0; omega *= 1.25) {
      const std::complex<double> p(0.0, omega);
      const std::complex<double> expected = channel.W(p) / parameters.gain;
      const std::complex<double> got = full.Axis(0).W(p);
      EXPECT_LE(std::abs(got - expected), 1e-12 * std::abs(expected)) << "Ω = " << omega;
    }
  }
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
  EXPECT_LE(std::abs(estimate - truth), 2e-5);
  const double mean = values.mean();
  EXPECT_GT(std::abs(mean - truth), 0.1 * std::abs(truth));  // the plain mean's bias
}

}  // namespace
}  // namespace gyrophase
