// The stationary-regime motion with the portrait's coefficients (dynamics/stationary_regime.h)
// against the portrait solver: after one period of the traced orbit n is back at its start,
// U2 is conserved, and σ has advanced by period × the orbit's mean drift rate.

#include <gtest/gtest.h>

#include "dynamics/stationary_regime.h"
#include "model/error.h"
#include "portrait/portrait.h"

namespace gyrophase {
namespace {

Energy MiddleAxis() {
  EnergyCoefficients c;  // the paper's Fig. 2 case: A, B, C = 1, 1.05, 1.1, d along y
  c.kinetic_moment = 10.0;
  c.gravity_moment = 2.0;
  c.cos_rho = 0.5;
  c.suspension_term = 0.4;
  c.unbalance_direction = {0.08, 1.0, 0.05};
  return MakeEnergy(c);
}

TEST(PortraitMotion, ClosesAfterOnePeriodAndDriftsAtTheMeanRate) {
  const Energy energy = MiddleAxis();
  const Portrait p = TracePortrait(energy, {});
  int seams = 0;
  for (const Orbit& orbit : p.orbits) {
    const Eigen::Vector3d start = orbit.points.front();
    const auto samples =
        SimulateStationaryRegime(energy, start, 0.3, {0.0, 0.5 * orbit.period, orbit.period});
    ASSERT_EQ(samples.size(), 3u);
    // rtol 1e-11 over one period: the closing error and the drift error are a few 1e-10
    // (the period itself is from the portrait's Taylor tracer, good to ~1e-13).
    EXPECT_LT((samples[2].n - start).norm(), 2e-9) << "U = " << orbit.U;
    EXPECT_NEAR(energy.U(samples[1].n.normalized()), orbit.U, 1e-9 * std::abs(orbit.U));
    const double drift = samples[2].sigma - 0.3;
    EXPECT_NEAR(drift, orbit.mean_sigma_rate * orbit.period,
                1e-8 * std::abs(orbit.mean_sigma_rate * orbit.period) + 1e-11)
        << "U = " << orbit.U;
    seams += orbit.orbit_class == OrbitClass::kSeam;
  }
  EXPECT_GT(seams, 0);
}

TEST(PortraitMotion, BadInput) {
  const Energy energy = MiddleAxis();
  EXPECT_THROW(SimulateStationaryRegime(energy, Eigen::Vector3d::Zero(), 0.0, {1.0}), InputError);
  EXPECT_THROW(SimulateStationaryRegime(energy, Eigen::Vector3d::UnitX(), 0.0, {2.0, 1.0}),
               InputError);
}

}  // namespace
}  // namespace gyrophase
