// Closed orbits: periods and ⟨h⟩ against the free body's closed forms (docs/model.md §4, Landau &
// Lifshitz §37), points on both surfaces, closing, bad start points.

#include "portrait/orbit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/energy.h"
#include "model/error.h"
#include "oracles.h"

namespace gyrophase {
namespace {

using testing::LandauLifshitz;

// The accuracy target against Landau–Lifshitz; the integrator's local error is 1e-17
// per step over ~10–40 steps, so 1e-10 leaves three orders of margin.
constexpr double kPeriodTolerance = 1e-10;
// Points on both surfaces: Taylor dense output and Newton projection are accurate to a few ulps.
constexpr double kSurfaceTolerance = 1e-12;

Energy FreeBody(const Eigen::Vector3d& inertia, double L, const Eigen::Vector3d& d = {0, 0, 1}) {
  EnergyCoefficients c;
  c.inertia = inertia;
  c.kinetic_moment = L;
  c.unbalance_direction = d;
  return MakeEnergy(c);
}

// The point of the x–z great circle at level U of the free body (U = (L²/2)(x²/A + z²/C)).
Eigen::Vector3d PointAtLevel(const Eigen::Vector3d& I, double L, double U) {
  const double s2 = (2.0 * U / (L * L) - 1.0 / I[2]) / (1.0 / I[0] - 1.0 / I[2]);
  return {std::sqrt(s2), 0.0, std::sqrt(1.0 - s2)};
}

// docs/model.md §4: A = 1, B = 1.05, C = 1.1, L = 10, n0 = (sin 0.5, 0, cos 0.5) → 12.57550716502.
TEST(Orbit, FreeBodyExampleOfThePhysicsNote) {
  const Energy energy = FreeBody({1.0, 1.05, 1.1}, 10.0);
  const Eigen::Vector3d n0(std::sin(0.5), 0.0, std::cos(0.5));
  const ClosedOrbit orbit = TraceClosedOrbit(energy, n0);
  // The note gives 13 significant digits.
  EXPECT_NEAR(orbit.period, 12.57550716502, 1e-11);
  EXPECT_NEAR(orbit.period, LandauLifshitz(energy.Q.diagonal(), n0, 10.0).period,
              kPeriodTolerance * orbit.period);
}

// Many levels on both sides of the separatrix U_s = L²/(2B), down to |U − U_s| = 1e-8·|U|, for
// several rotors; d = z, so ⟨h⟩ = ⟨n_z⟩ has the closed form (C/L) sqrt(...) π/(2K) around z and
// vanishes around x (the reflection z → −z maps such an orbit onto itself).
TEST(Orbit, FreeBodyPeriodsAndMeanHAgainstLandauLifshitz) {
  const Eigen::Vector3d rotors[] = {{1.0, 1.05, 1.1}, {0.95, 1.0, 1.08}, {1.0, 1.01, 1.1}};
  int checked = 0;
  for (const Eigen::Vector3d& I : rotors) {
    const double L = 10.0;
    const Energy energy = FreeBody(I, L);
    const double U_min = 0.5 * L * L / I[2], U_s = 0.5 * L * L / I[1], U_max = 0.5 * L * L / I[0];
    std::vector<double> levels;
    for (int k = 1; k < 12; ++k) {
      levels.push_back(U_min + (U_s - U_min) * k / 12.0);
      levels.push_back(U_s + (U_max - U_s) * k / 12.0);
    }
    for (double relative : {1e-4, 1e-6, 1e-8}) {
      levels.push_back(U_s * (1.0 - relative));
      levels.push_back(U_s * (1.0 + relative));
    }
    for (double U : levels) {
      const Eigen::Vector3d n0 = PointAtLevel(I, L, U);
      const ClosedOrbit orbit = TraceClosedOrbit(energy, n0);
      const testing::FreeBodyOrbit expected = LandauLifshitz(energy.Q.diagonal(), n0, L);
      EXPECT_NEAR(orbit.period / expected.period, 1.0, kPeriodTolerance) << "U = " << U;
      // ⟨h⟩ is O(1) around z; 1e-10 absolute is the same relative target.
      EXPECT_NEAR(orbit.mean_h, expected.mean_nz, 1e-10) << "U = " << U;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * 28);
}

// The flow is the same in any units: scaling the moments by s and L by l scales time by s/l.
// From a 1e-9 kg·m² MEMS rotor to a 1e4 kg·m² flywheel and L from 1e-6 to 1e7 (the scene
// domain of README.md), the period against Landau–Lifshitz holds kPeriodTolerance (the Taylor
// series in the flow's own time unit: in seconds its coefficients overflowed at 1e-9 kg·m²).
TEST(Orbit, FreeBodyPeriodsHoldInEveryUnitOfTheSceneDomain) {
  const Eigen::Vector3d shape(0.55512161318184731, 0.56381348874623529, 0.88905723263723552);
  int checked = 0;
  for (double s : {1e-9, 1e-6, 1.0, 1e4}) {
    for (double L : {1e-6, 1.0, 1e7}) {
      const Eigen::Vector3d I = s * shape;
      const Energy energy = FreeBody(I, L);
      for (const Eigen::Vector3d& start :
           {Eigen::Vector3d(-0.938, 0.346, 0.0), Eigen::Vector3d(0.2, 0.1, 0.97)}) {
        const Eigen::Vector3d n0 = start.normalized();
        const ClosedOrbit orbit = TraceClosedOrbit(energy, n0);
        const testing::FreeBodyOrbit expected = LandauLifshitz(energy.Q.diagonal(), n0, L);
        EXPECT_NEAR(orbit.period / expected.period, 1.0, kPeriodTolerance)
            << "inertia scale " << s << ", L " << L;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 24);
}

// The axisymmetric rotor A = B: T = 2πAC / (L (C − A) cos β), β the angle of n from z.
TEST(Orbit, AxisymmetricPeriodFormula) {
  const double A = 1.0, C = 1.1, L = 10.0;
  const Energy energy = FreeBody({A, A, C}, L);
  for (double beta : {0.01, 0.3, 0.7, 1.2, 1.5, 2.0, 2.9}) {
    const Eigen::Vector3d n0(std::sin(beta) * std::cos(0.4), std::sin(beta) * std::sin(0.4),
                             std::cos(beta));
    const ClosedOrbit orbit = TraceClosedOrbit(energy, n0);
    const double expected =
        2.0 * std::numbers::pi * A * C / (L * (C - A) * std::abs(std::cos(beta)));
    EXPECT_NEAR(orbit.period / expected, 1.0, kPeriodTolerance) << "beta = " << beta;
  }
}

TEST(Orbit, PointsLieOnBothSurfacesAndTheOrbitCloses) {
  EnergyCoefficients c;
  c.kinetic_moment = 10.0;
  c.gravity_moment = 2.0;
  c.cos_rho = 0.5;
  c.suspension_term = 0.4;
  c.unbalance_direction = {0.3, 0.5, 0.8};
  const Energy energy = MakeEnergy(c);
  for (const Eigen::Vector3d& start : {Eigen::Vector3d(0.1, 0.2, 1.0), Eigen::Vector3d(1, 1, 0.2),
                                       Eigen::Vector3d(-0.3, 1.0, 0.1)}) {
    const ClosedOrbit orbit = TraceClosedOrbit(energy, start);
    ASSERT_GT(orbit.points.size(), 50u);
    for (const Eigen::Vector3d& p : orbit.points) {
      EXPECT_NEAR(p.norm(), 1.0, kSurfaceTolerance);
      EXPECT_NEAR(energy.U(p), orbit.U, kSurfaceTolerance * std::abs(orbit.U));
    }
    // The first point is the start, the last the closing point of the Poincaré section.
    EXPECT_LT((orbit.points.front() - start.normalized()).norm(), 1e-15);
    EXPECT_LT((orbit.points.back() - orbit.points.front()).norm(), 1e-10);
    EXPECT_DOUBLE_EQ(orbit.mean_sigma_rate, -c.gravity_moment / c.kinetic_moment * orbit.mean_h);
    EXPECT_EQ(orbit.h_changes_sign, orbit.h_min < 0.0 && orbit.h_max > 0.0);
  }
}

// Tiny orbits around a centre: the period tends to the linearised one, 2πL / sqrt(μ0 μ1), with
// μ the tangent-Hessian eigenvalues: at the z pole of the free body μ = L²(1/A − 1/C),
// L²(1/B − 1/C); the relative correction is O(amplitude²) ~ 1e-8 here (amplitude 1e-4).
TEST(Orbit, SmallOrbitsTendToTheLinearisedPeriod) {
  const double A = 1.0, B = 1.05, C = 1.1, L = 10.0;
  const Energy energy = FreeBody({A, B, C}, L);
  const ClosedOrbit orbit = TraceClosedOrbit(energy, Eigen::Vector3d(1e-4, 0.0, 1.0));
  const double mu0 = L * L * (1 / A - 1 / C), mu1 = L * L * (1 / B - 1 / C);
  EXPECT_NEAR(orbit.period / (2.0 * std::numbers::pi * L / std::sqrt(mu0 * mu1)), 1.0, 1e-7);
}

TEST(Orbit, BadStartPointsAreInputErrors) {
  const Energy energy = FreeBody({1.0, 1.05, 1.1}, 10.0);
  EXPECT_THROW(TraceClosedOrbit(energy, Eigen::Vector3d::Zero()), InputError);
  EXPECT_THROW(TraceClosedOrbit(energy, Eigen::Vector3d(NAN, 0, 1)), InputError);
  EXPECT_THROW(TraceClosedOrbit(energy, Eigen::Vector3d(INFINITY, 0, 1)), InputError);
  // An equilibrium has no orbit.
  EXPECT_THROW(TraceClosedOrbit(energy, Eigen::Vector3d(0, 0, 2)), InputError);
}

}  // namespace
}  // namespace gyrophase
