// The long-run σ drift along an orbit (portrait/orbit_drift.h) against closed forms: the
// axisymmetric rotor's uniform precession (h(t), ⟨h⟩, the periodic part and σ(t) exactly), the
// triaxial free body's ⟨n_z⟩ (Landau & Lifshitz §37, oracles.h); equilibrium and separatrix
// starts reported without NaN; bad times refused.

#include "portrait/orbit_drift.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "model/error.h"
#include "oracles.h"
#include "portrait/portrait.h"
#include "test_energies.h"

namespace gyrophase {
namespace {

PortraitOptions TopologyOnly() {
  PortraitOptions options;
  options.orbits_per_family = 0;
  return options;
}

OrbitDrift DriftFrom(const Energy& energy, const Eigen::Vector3d& n0) {
  const Portrait portrait = TracePortrait(energy, TopologyOnly());
  return DriftAlongOrbit(energy, portrait.equilibria, portrait.reeb_graph, n0);
}

// ρ = 90° (cosρ = 0: no gravity term in U2, b = 0) and no suspension term: the body moves as the
// free body, while σ' = −(M g e / L) h still drifts (the σ line of (1.12)).
Energy FreeBodyWithDrift(const Eigen::Vector3d& inertia, const Eigen::Vector3d& d) {
  EnergyCoefficients c;
  c.inertia = inertia;      // kg·m²
  c.kinetic_moment = 10.0;  // N·m·s
  c.gravity_moment = 2.0;   // N·m
  c.cos_rho = 0.0;          // ρ = 90°
  c.suspension_term = 0.0;  // N·m
  c.unbalance_direction = d;
  return MakeEnergy(c);
}

// The axisymmetric rotor A = B: n precesses uniformly about z at ω = L cosβ (1/C − 1/A) (the
// flow n' = (1/L) n × L² J⁻¹ n), so with d = (sinχ, 0, cosχ) and n0 = (sinβ, 0, cosβ)
//   h(t) = sinχ sinβ cos ωt + cosχ cosβ,   T = 2π/|ω| = 2πAC / (L (C − A) cosβ),
//   σ(t) = σ0 − (M g e / L) [cosχ cosβ t + sinχ sinβ sin(ωt)/ω],
//   P(t) = −(M g e / L) sinχ sinβ sin(ωt)/ω,   peak to peak 2 (M g e / L) sinχ sinβ / |ω|.
TEST(OrbitDrift, AxisymmetricPrecessionInClosedForm) {
  const double A = 1.0, C = 1.1, L = 10.0, Mge = 2.0;  // kg·m², N·m·s, N·m
  const double chi = 0.7, beta = 0.5, sigma0 = 0.25;   // rad
  const Energy energy = FreeBodyWithDrift({A, A, C}, {std::sin(chi), 0.0, std::cos(chi)});
  const OrbitDrift drift = DriftFrom(energy, {std::sin(beta), 0.0, std::cos(beta)});
  ASSERT_EQ(drift.start, DriftStart::kOrbit);
  ASSERT_TRUE(drift.orbit);
  EXPECT_EQ(drift.orbit->orbit_class, OrbitClass::kCenter);

  const double omega = L * std::cos(beta) * (1.0 / C - 1.0 / A);  // rad/s
  const double period = 2.0 * std::numbers::pi / std::abs(omega);
  const double rate = -Mge / L * std::cos(chi) * std::cos(beta);
  const double amplitude = 2.0 * Mge / L * std::sin(chi) * std::sin(beta) / std::abs(omega);
  // The tracer's period and ⟨h⟩ are good to ~1e-13 (Taylor steps at 1e-17 local error, the
  // section crossing by Newton); the extremes of P sit at roots of h − ⟨h⟩, where P is flat.
  const double kTolerance = 1e-12;  // relative
  EXPECT_NEAR(drift.orbit->period, period, kTolerance * period);
  EXPECT_NEAR(*drift.mean_sigma_rate, rate, kTolerance * std::abs(rate));
  EXPECT_NEAR(drift.PeriodicAmplitude(), amplitude, kTolerance * amplitude);
  EXPECT_NEAR(drift.periodic_max, -drift.periodic_min, kTolerance * amplitude);
  std::cout << "[ measured ] axisymmetric: relative errors of T "
            << std::abs(drift.orbit->period / period - 1.0) << ", <sigma'> "
            << std::abs(*drift.mean_sigma_rate / rate - 1.0) << ", peak to peak "
            << std::abs(drift.PeriodicAmplitude() / amplitude - 1.0) << "\n";

  auto exact = [&](double t) {
    return sigma0 - Mge / L *
                        (std::cos(chi) * std::cos(beta) * t +
                         std::sin(chi) * std::sin(beta) * std::sin(omega * t) / omega);
  };
  // Within the first period, P(t) to the dense output's accuracy.
  for (double fraction : {0.0, 0.1, 0.25, 0.5, 0.77, 0.999}) {
    const double t = fraction * period;
    const DriftPrediction p = *drift.Predict(sigma0, t);
    EXPECT_NEAR(p.sigma, exact(t), 1e-13) << "t = " << t;
    const Eigen::Vector3d n(std::sin(beta) * std::cos(omega * t),
                            -std::sin(beta) * std::sin(omega * t), std::cos(beta));
    EXPECT_LT((p.n - n).norm(), 1e-12) << "t = " << t;
  }
  // Far out (10⁶ periods and a fraction), the error is the period's relative error times the
  // number of periods in the phase (ω·t ~ 1e-13 · 2π·10⁶, times |P|'s slope) plus the rate's
  // relative error times |σ|: ≤ ~1e-6 absolute of |σ| ~ 1e5 rad, i.e. 1e-11 relative.
  for (double periods : {1e3 + 0.3, 1e6 + 0.61}) {
    const double t = periods * period;
    const DriftPrediction p = *drift.Predict(sigma0, t);
    EXPECT_NEAR(p.sigma, exact(t), 1e-11 * std::abs(exact(t))) << "t = " << t;
    std::cout << "[ measured ] axisymmetric: sigma after " << periods << " periods, relative error "
              << std::abs(p.sigma / exact(t) - 1.0) << "\n";
    EXPECT_NEAR(p.phase, (periods - std::floor(periods)) * period, 1e-6 * period);
  }
}

// The triaxial free body with d along z: ⟨h⟩ = ⟨n_z⟩ = (C/L) sqrt((L² − 2EA)/(C(C − A))) π/(2K)
// (oracles.h), and after whole periods P vanishes: σ(kT) = σ0 + ⟨σ'⟩ kT.
TEST(OrbitDrift, TriaxialFreeBodyMeanRate) {
  const Energy energy = FreeBodyWithDrift({1.0, 1.05, 1.1}, {0.0, 0.0, 1.0});
  const Eigen::Vector3d n0(std::sin(0.5), 0.0, std::cos(0.5));
  const OrbitDrift drift = DriftFrom(energy, n0);
  ASSERT_EQ(drift.start, DriftStart::kOrbit);
  const testing::FreeBodyOrbit oracle = testing::LandauLifshitz(energy.Q.diagonal(), n0, 10.0);
  const double rate = -2.0 / 10.0 * oracle.mean_nz;  // −(M g e / L)⟨n_z⟩, rad/s
  const double kTolerance = 1e-12;                   // relative, as above
  EXPECT_NEAR(drift.orbit->period, oracle.period, kTolerance * oracle.period);
  EXPECT_NEAR(*drift.mean_sigma_rate, rate, kTolerance * std::abs(rate));
  std::cout << "[ measured ] triaxial free body: relative errors of T "
            << std::abs(drift.orbit->period / oracle.period - 1.0) << ", <sigma'> "
            << std::abs(*drift.mean_sigma_rate / rate - 1.0) << "\n";
  EXPECT_GT(drift.PeriodicAmplitude(), 0.0);
  const DriftPrediction p = *drift.Predict(0.0, 100.0 * drift.orbit->period);
  EXPECT_NEAR(p.periodic, 0.0, 1e-12 * drift.PeriodicAmplitude());
  EXPECT_LT((p.n - n0).norm(), 1e-10);
}

// Every equilibrium of the paper's Fig. 2 setting (centres and saddles): n stays, σ drifts at
// exactly −(M g e / L) h, with no period and a zero periodic part, at any time.
TEST(OrbitDrift, EquilibriumStartDriftsAtAConstantRate) {
  const Energy energy = testing::MakeScene({0.08, 1.0, 0.05});
  const Portrait portrait = TracePortrait(energy, TopologyOnly());
  ASSERT_EQ(portrait.equilibria.equilibria.size(), 6u);
  for (const Equilibrium& e : portrait.equilibria.equilibria) {
    const OrbitDrift drift = DriftAlongOrbit(energy, portrait.equilibria, portrait.reeb_graph, e.n);
    ASSERT_EQ(drift.start, DriftStart::kEquilibrium) << ToString(e.type);
    EXPECT_FALSE(drift.orbit);
    const double rate = -energy.gravity_moment / energy.L * e.n.dot(energy.d);
    // n0 = e.n / |e.n| may differ from e.n by an ulp.
    EXPECT_DOUBLE_EQ(*drift.mean_sigma_rate, rate);
    EXPECT_EQ(drift.PeriodicAmplitude(), 0.0);
    const DriftPrediction p = *drift.Predict(0.1, 1e9);
    EXPECT_DOUBLE_EQ(p.sigma, 0.1 + rate * 1e9);
    EXPECT_LT((p.n - e.n).norm(), 1e-15);
  }
}

// Starts ever closer to each centre, from 1e-3 to 1e-13 rad along its tangent: an orbit while
// the tracer resolves it, then the centre itself (kCentre: its level cannot be told from the
// centre's) or an equilibrium — never a refusal. Next to the centre the mean rate is −(M g e /
// L) h_c to O(r²) (at an "equilibrium" n0 itself, h0 = h_c + O(r)) and the period the small-orbit
// limit 2πL/√(μ0 μ1), which the traced orbits approach to O(r²) — down to those whose level lies
// a few rounding errors from the centre's (r ~ 1e-7), whose period the poorly resolved level
// leaves good to ~1e-10.
TEST(OrbitDrift, StartsNextToACentreAreNeverRefused) {
  const Energy energy = testing::MakeScene({0.08, 1.0, 0.05});
  const Portrait portrait = TracePortrait(energy, TopologyOnly());
  int centres = 0;
  for (size_t i = 0; i < portrait.equilibria.equilibria.size(); ++i) {
    const Equilibrium& c = portrait.equilibria.equilibria[i];
    if (c.type == EquilibriumType::kSaddle) continue;
    const double rate = -energy.gravity_moment / energy.L * c.n.dot(energy.d);
    const double limit = 2.0 * std::numbers::pi * energy.L / std::sqrt(c.curvature.prod());
    for (double r = 1e-3; r > 1e-13; r /= 10.0) {
      const Eigen::Vector3d n0 = c.n * std::cos(r) + c.tangent[0] * std::sin(r);
      const OrbitDrift drift =
          DriftAlongOrbit(energy, portrait.equilibria, portrait.reeb_graph, n0);
      ASSERT_NE(drift.start, DriftStart::kSeparatrix) << "r = " << r;
      const double kSecondOrder = 10.0 * r * r + 1e-12;  // relative, O(r²) with room
      // At an "equilibrium" n0 itself: |h0 − h_c| ≤ |n0 − c| = r.
      const double rate_tolerance = drift.start == DriftStart::kEquilibrium
                                        ? 1.01 * energy.gravity_moment / energy.L * r
                                        : kSecondOrder * std::abs(rate);
      EXPECT_NEAR(*drift.mean_sigma_rate, rate, rate_tolerance) << "r = " << r;
      if (drift.start == DriftStart::kCentre) {
        ++centres;
        EXPECT_EQ(drift.centre, static_cast<int>(i));
        EXPECT_DOUBLE_EQ(*drift.period, limit);
      }
      if (drift.start == DriftStart::kOrbit) {
        EXPECT_NEAR(*drift.period, limit, (kSecondOrder + 1e-9) * limit) << "r = " << r;
      }
      EXPECT_TRUE(std::isfinite(drift.Predict(0.0, 1e6)->sigma));
    }
  }
  EXPECT_GT(centres, 0);  // the case is reached
}

// Starts ever closer to each saddle, across its separatrix (along its ascending direction), from
// 1e-2 to 1e-14 rad: an orbit, its period growing like log(1/r), until the level is on the
// separatrix's to 1e-13 · scale, and at last the saddle itself to working precision
// (an equilibrium, r ≤ 1e-12) — never a refusal, a hang or a NaN.
TEST(OrbitDrift, StartsNextToASaddleAreNeverRefused) {
  const Energy energy = testing::MakeScene({0.08, 1.0, 0.05});
  const Portrait portrait = TracePortrait(energy, TopologyOnly());
  int separatrices = 0;
  for (const Equilibrium& s : portrait.equilibria.equilibria) {
    if (s.type != EquilibriumType::kSaddle) continue;
    double previous_period = 0.0;
    for (double r = 1e-2; r > 1e-14; r /= 10.0) {
      const Eigen::Vector3d n0 = s.n * std::cos(r) + s.tangent[1] * std::sin(r);
      const OrbitDrift drift =
          DriftAlongOrbit(energy, portrait.equilibria, portrait.reeb_graph, n0);
      if (drift.start == DriftStart::kSeparatrix) {
        ++separatrices;
        continue;
      }
      if (drift.start == DriftStart::kEquilibrium) {
        EXPECT_LT(r, 1e-11);
        continue;
      }
      ASSERT_EQ(drift.start, DriftStart::kOrbit) << "r = " << r;
      EXPECT_GT(*drift.period, previous_period) << "r = " << r;
      previous_period = *drift.period;
      EXPECT_TRUE(std::isfinite(drift.Predict(0.0, 1e6)->sigma));
    }
  }
  EXPECT_GT(separatrices, 0);
}

// A point of a traced separatrix branch (on the saddle's level to ~1e-15): reported as a
// separatrix with its saddle, no mean rate and no prediction — no hang, no NaN.
TEST(OrbitDrift, SeparatrixStartIsReported) {
  const Energy energy = testing::MakeScene({0.08, 1.0, 0.05});
  const Portrait portrait = TracePortrait(energy, TopologyOnly());
  ASSERT_FALSE(portrait.separatrices.empty());
  for (const Separatrix& s : portrait.separatrices) {
    const std::vector<Eigen::Vector3d>& points = s.branches[0].points;
    const Eigen::Vector3d n0 = points[points.size() / 2];
    const OrbitDrift drift = DriftAlongOrbit(energy, portrait.equilibria, portrait.reeb_graph, n0);
    ASSERT_EQ(drift.start, DriftStart::kSeparatrix);
    const auto limit =
        std::find_if(drift.saddles.begin(), drift.saddles.end(),
                     [&](const OrbitDrift::SaddleLimit& l) { return l.index == s.saddle; });
    ASSERT_NE(limit, drift.saddles.end());
    EXPECT_DOUBLE_EQ(limit->sigma_rate, -energy.gravity_moment / energy.L * limit->h);
    EXPECT_TRUE(std::isfinite(limit->h));
    EXPECT_FALSE(drift.mean_sigma_rate);
    EXPECT_FALSE(drift.orbit);
    EXPECT_FALSE(drift.Predict(0.0, 10.0));
    EXPECT_TRUE(std::isfinite(drift.h0));
  }
}

// Seam and centre orbits of the Fig. 2 setting: the mean rate is the orbit tracer's, P returns
// to 0 after one period, and P stays within its reported extremes at any phase.
TEST(OrbitDrift, PeriodicPartStaysWithinItsExtremes) {
  const Energy energy = testing::MakeScene({0.08, 1.0, 0.05});
  const Portrait portrait = TracePortrait(energy, {});
  for (const Orbit& orbit : portrait.orbits) {
    const OrbitDrift drift =
        DriftAlongOrbit(energy, portrait.equilibria, portrait.reeb_graph, orbit.points.front());
    ASSERT_EQ(drift.start, DriftStart::kOrbit);
    EXPECT_EQ(drift.orbit->orbit_class, orbit.orbit_class);
    EXPECT_NEAR(*drift.mean_sigma_rate, orbit.mean_sigma_rate,
                1e-12 * std::abs(orbit.mean_sigma_rate) + 1e-15);
    const double slack = 1e-12 * drift.PeriodicAmplitude() + 1e-15;
    for (int k = 0; k <= 200; ++k) {
      const DriftPrediction p = *drift.Predict(0.0, orbit.period * k / 200.0);
      EXPECT_GE(p.periodic, drift.periodic_min - slack);
      EXPECT_LE(p.periodic, drift.periodic_max + slack);
      if (k == 0 || k == 200) {
        EXPECT_NEAR(p.periodic, 0.0, slack);
      }
    }
  }
}

TEST(OrbitDrift, BadTimesAreRefused) {
  const Energy energy = testing::MakeScene({0.08, 1.0, 0.05});
  const OrbitDrift drift = DriftFrom(energy, {0.6, 0.3, 0.74});
  EXPECT_THROW(drift.Predict(0.0, -1.0), InputError);
  EXPECT_THROW(drift.Predict(0.0, INFINITY), InputError);
  EXPECT_THROW(drift.Predict(0.0, NAN), InputError);
  EXPECT_THROW(DriftFrom(energy, Eigen::Vector3d::Zero()), InputError);
}

}  // namespace
}  // namespace gyrophase
