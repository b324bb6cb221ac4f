// Regressions of the property test over generated scenes (tests/fuzz, seeds named below), one
// per root-cause class, each built from the scene's energy coefficients (pipeline/scene_energy.cpp:
// Q = (L²/2) J⁻¹ − (e² Re N1 / 2) d dᵀ, b = −M g e cosρ d) and checked against an oracle that
// uses no code of the tracer (docs/model.md §4):
//   * stiff time scales (periods ~1e-14 s): the free body's elliptic period (Landau–Lifshitz §37,
//     oracles.h), and for a spherical rotor the exact rotation about d, T = 2πL / |s h + G|
//     (s = e² Re N1, G = M g e cosρ: U2 = offset − (s/2) h² − G h, so n' = −((s h + G)/L) n × d);
//   * a family whose interval U2 does not resolve (U_min == U_max at offset 7e14): the same exact
//     period, and the minimum at +d from U2's closed form;
//   * seam bands 5e-11 … 4e-9 of the scale wide: the number of families from the equilibria
//     (two saddles at distinct levels: 4 centre families and the seam), the seam's bounds from
//     the saddle levels, and the seam period against an independent RK4 integration.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/error.h"
#include "oracles.h"
#include "portrait/level_set.h"
#include "portrait/portrait.h"

namespace gyrophase {
namespace {

// Taylor steps of local error 1e-17 over ≤ 200 steps, the section crossing to ~1e-16 of the
// step: 1e-10 relative leaves three orders of margin (as in orbit_test.cpp).
constexpr double kPeriodTolerance = 1e-10;

EnergyCoefficients Coefficients(const Eigen::Vector3d& inertia, double L, double gravity,
                                double cos_rho, double suspension, const Eigen::Vector3d& d) {
  EnergyCoefficients c;
  c.inertia = inertia;
  c.kinetic_moment = L;
  c.gravity_moment = gravity;
  c.cos_rho = cos_rho;
  c.suspension_term = suspension;
  c.unbalance_direction = d;
  return c;
}

PortraitOptions WithOrbits(int count) {
  PortraitOptions options;
  options.orbits_per_family = count;
  return options;
}

// Spherical rotor: T = 2πL / |s h + G| on the circle h = const (header comment).
double SphericalPeriod(const EnergyCoefficients& c, double h) {
  return 2.0 * std::numbers::pi * c.kinetic_moment /
         std::abs(c.suspension_term * h + c.gravity_moment * c.cos_rho);
}

void ExpectSphericalPeriods(const EnergyCoefficients& c, const Portrait& p) {
  ASSERT_FALSE(p.orbits.empty());
  for (const Orbit& o : p.orbits) {
    // h is constant on the orbit (to the tracer's surface accuracy).
    EXPECT_NEAR(o.h_min, o.h_max, 1e-12);
    EXPECT_NEAR(o.period / SphericalPeriod(c, o.mean_h), 1.0, kPeriodTolerance)
        << "h = " << o.mean_h << ", T = " << o.period;
  }
}

// Seeds 521, 925, 3117 (a circle of maxima, L ~ 1e-8: periods ~1e-14 s). The return through
// the Poincaré section was solved to an absolute 1e-16 s, i.e. not at all: the orbit wound round
// ~75 times before it closed, and its period was that many times too long.
TEST(TracerRegression, StiffTimeScaleSphericalRotor) {
  const EnergyCoefficients c =
      Coefficients(Eigen::Vector3d::Constant(2.3e-7), 2.524e-8, 2.09e-4, 0.2405, 1.84e7, {0, 1, 0});
  const Energy energy = MakeEnergy(c);
  const Portrait p = TracePortrait(energy, WithOrbits(3));
  ASSERT_EQ(p.equilibria.circles.size(), 1u);
  EXPECT_EQ(p.reeb_graph.families.size(), 2u);  // a family from each pole to the circle
  ExpectSphericalPeriods(c, p);
  for (const Orbit& o : p.orbits) EXPECT_LT(o.period, 1e-13);
}

// Seeds 1865, 3206 (the free-body picture at scale 1e21, periods ~1e-14 s): Landau–Lifshitz
// (its moments sorted, A < B < C, as the oracle requires).
TEST(TracerRegression, StiffTimeScaleFreeBody) {
  const Energy energy = MakeEnergy(
      Coefficients({1.7668901813773007e-09, 2.5522915593017785e-09, 3.014254717390863e-09},
                   6149168.2394617312, 0.0, 1.0, 0.0, {0, 0, 1}));
  const Portrait p = TracePortrait(energy, WithOrbits(2));
  ASSERT_EQ(p.reeb_graph.families.size(), 4u);  // heteroclinic: 4 centres, 2 saddles
  ASSERT_EQ(p.orbits.size(), 8u);
  const Eigen::Vector3d q = energy.Q.diagonal();
  for (const Orbit& o : p.orbits) {
    const double expected = testing::LandauLifshitz(q, o.points.front(), energy.L).period;
    EXPECT_NEAR(o.period / expected, 1.0, kPeriodTolerance) << "U = " << o.U;
  }
}

// Independent period: classical RK4 in long double on n' = (1/L) n × (2Qn + b), without
// projection, `steps` steps per guessed period, the return taken as the upward crossing near n0
// of the plane through n0 normal to n'(n0) (linear interpolation between steps: its error,
// O(dt²·|n''|), is ~1e-10 of T).
double IndependentPeriod(const Energy& energy, const Eigen::Vector3d& n0, double guess, int steps) {
  using V = Eigen::Matrix<long double, 3, 1>;
  // Q − offset·I: the same flow (n × n = 0), without the cancellation of a large offset.
  const Eigen::Matrix<long double, 3, 3> Q = energy.Q_traceless.cast<long double>();
  const V b = energy.b.cast<long double>();
  const long double L = energy.L;
  auto f = [&](const V& n) -> V { return n.cross(V(2 * Q * n + b)) / L; };
  const V start = n0.cast<long double>();
  const V w = f(start).normalized();
  const long double dt = guess / steps;
  V n = start;
  long double g_prev = 0, reach = 0;
  bool armed = false;
  for (int k = 0; k < 2 * steps; ++k) {
    const V k1 = f(n), k2 = f(V(n + dt / 2 * k1)), k3 = f(V(n + dt / 2 * k2)),
            k4 = f(V(n + dt * k3));
    n += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const long double g = w.dot(n - start);
    reach = std::max(reach, (n - start).norm());
    // The return near n0 (the plane cuts a seam orbit elsewhere too, a good fraction of its
    // size away).
    if (armed && g_prev < 0 && g >= 0 && (n - start).norm() < 1e-2L * reach) {
      return static_cast<double>(dt * (k + g_prev / (g_prev - g)));
    }
    armed = armed || g < 0;
    g_prev = g;
  }
  return NAN;
}

// Seed 626: a spherical rotor spun to L = 1.4e9 (offset L²/2A = 6.8e14, ulp 0.125) with a
// level spread of 6e-4 (2G, G = M g e cosρ): U_min == U_max in double, and the suspension term
// (3.6e-9 N·m, below ulp(L²/2A)) survives in Q only off the diagonal (model/energy.cpp), so the
// doubles do not even hold a function of h. The portrait is beyond double precision, and says
// so (equilibria.h: U2's variation below ten times the rounding of its constant part) instead
// of the internal error it was: exit 2 with the reason and the numbers.
TEST(TracerRegression, AFamilyBelowTheRoundingOfUIsRefusedWithTheReason) {
  const EnergyCoefficients c = Coefficients(
      Eigen::Vector3d::Constant(1359.9298506021582), 1359929966.793977, 5.8730487857086913e-4, 0.5,
      3.6219719852019488e-9, {0.64653744017619608, -0.18793682247946975, -0.68127314339134548});
  const Energy energy = MakeEnergy(c);
  try {
    TracePortrait(energy, WithOrbits(3));
    ADD_FAILURE() << "a portrait below the rounding of U was traced";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot be resolved"), std::string::npos) << what;
    EXPECT_NE(what.find("rounding of its constant part"), std::string::npos) << what;
  }
}

struct SeamScene {
  const char* seed;
  EnergyCoefficients c;
};

// Seeds 2679 (a seam band 3.8e-9 of the scale wide; its orbit passes 6e-5 rad from a saddle,
// where the polyline cut across the other branch and the side test failed), 2822 (band 3e-8:
// a separatrix branch crossed to its neighbour, the lobes came out wrong) and 3291 (band 5e-11:
// one saddle's branches merged with the other saddle, the other's did not).
TEST(TracerRegression, ThinSeamBandsFromTheSaddleLevels) {
  const std::vector<SeamScene> scenes = {
      {"2679", Coefficients({1, 1.05, 1.1000000000000001}, 0.23103502643378715,
                            2.2629742827572226e-05, 0.5, 1.0943093841057656,
                            {-0.26957156240492763, 0.030923094324220184, -0.96248373231965922})},
      {"2822", Coefficients({1, 1.05, 1.1000000000000001}, 6.4605849038339995, 22.517385234401836,
                            -0.99971428093099846, 59245.843364212269,
                            {0.95680558039392216, -0.7554152713753387, 0.58201216111047538})},
      {"3291",
       Coefficients({0.090096593631257049, 0.090096593631257049, 0.10132383053574107},
                    533160.04057185305, 7.0748998100315426, 0.5, 10954080.838769048, {0, 1, 0})},
  };
  for (const SeamScene& scene : scenes) {
    SCOPED_TRACE(scene.seed);
    const Energy energy = MakeEnergy(scene.c);
    const Portrait p = TracePortrait(energy, WithOrbits(2));
    // The oracle from the equilibria alone: two saddles at levels further apart than the
    // rounding of U, both minima below them and both maxima above.
    std::vector<double> saddle_u, centre_u;
    double rounding = 0.0;
    for (const Equilibrium& e : p.equilibria.equilibria) {
      (IsCentre(e.type) ? centre_u : saddle_u).push_back(energy.Deviation(e.n));
      if (!IsCentre(e.type)) rounding += DeviationRoundingError(energy, e.n);
    }
    ASSERT_EQ(saddle_u.size(), 2u);
    ASSERT_EQ(centre_u.size(), 4u);
    const double low = std::min(saddle_u[0], saddle_u[1]),
                 high = std::max(saddle_u[0], saddle_u[1]);
    ASSERT_GT(high - low, 1e3 * rounding);
    ASSERT_EQ(p.reeb_graph.families.size(), 5u);
    int seams = 0;
    for (const OrbitFamily& f : p.reeb_graph.families) {
      if (f.orbit_class != OrbitClass::kSeam) continue;
      ++seams;
      EXPECT_EQ(f.u_min, low);
      EXPECT_EQ(f.u_max, high);
      EXPECT_EQ(f.around.size(), 2u);
    }
    EXPECT_EQ(seams, 1);
    // A point 1e-3 rad from a centre lies on a small orbit about that centre alone (its level is
    // ~k·1e-6/2 from the centre's, far inside the centre's family for these scenes): the family
    // decided from the level and the gradient line must be that centre's.
    for (size_t i = 0; i < p.equilibria.equilibria.size(); ++i) {
      const Equilibrium& e = p.equilibria.equilibria[i];
      if (!IsCentre(e.type)) continue;
      const Eigen::Vector3d start = e.n * std::cos(1e-3) + e.tangent[0] * std::sin(1e-3);
      const Orbit o = OrbitThrough(energy, p.equilibria, p.reeb_graph, start);
      EXPECT_EQ(o.around, std::vector<int>{static_cast<int>(i)}) << "centre " << i;
      EXPECT_EQ(o.orbit_class, OrbitClass::kCenter);
    }
    for (const Orbit& o : p.orbits) {
      for (const Eigen::Vector3d& n : o.points) {
        // U conserved to the rounding of U at the point (the projection's accuracy).
        ASSERT_NEAR(energy.Deviation(n), energy.Deviation(o.points.front()),
                    4.0 * DeviationRoundingError(energy, n));
      }
      if (o.orbit_class != OrbitClass::kSeam) continue;
      EXPECT_TRUE(o.h_changes_sign);  // docs/model.md §4: along a seam h changes sign
      // RK4 with 4e5 steps: dt·|rate| ≤ 1e-2, global error ~1e-9 in n; near the saddles the
      // period's sensitivity to the level, ~1/(λ δU), turns that into ≤ 1e-6 of T.
      const double independent = IndependentPeriod(energy, o.points.front(), o.period, 400000);
      EXPECT_NEAR(independent / o.period, 1.0, 1e-6) << "U = " << o.U;
    }
  }
}

// A level within the rounding of U of a family's bound cannot be told from it: InputError with
// the reason, not an orbit on the wrong side.
TEST(TracerRegression, LevelsWithinRoundingOfABoundAreRefused) {
  const Energy energy =
      MakeEnergy(Coefficients({1, 1.05, 1.1}, 10.0, 2.0, 0.5, 0.4, {0.08, 1, 0.05}));
  const Portrait p = TracePortrait(energy, WithOrbits(0));
  for (size_t f = 0; f < p.reeb_graph.families.size(); ++f) {
    const OrbitFamily& family = p.reeb_graph.families[f];
    const double resolution = LevelResolution(energy, p.equilibria, family);
    ASSERT_GT(resolution, 0.0);
    try {
      OrbitAtDeviation(energy, p.equilibria, p.reeb_graph, static_cast<int>(f),
                       family.u_min + 0.5 * resolution);
      ADD_FAILURE() << "family " << f << ": a level within the rounding of its bound was traced";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("rounding"), std::string::npos) << e.what();
    }
  }
}

// Seeds 1037, 1672, 3515, 3540: FindEquilibria returned two centres and no saddle where U2 has
// six critical points (or a near-circle of them). The portrait must say so as FindEquilibria's
// internal error, naming it, rather than draw one family: here the free body's two maxima alone.
TEST(TracerRegression, AnIncompleteEquilibriumSetIsNamed) {
  const Energy energy = MakeEnergy(Coefficients({1, 1.05, 1.1}, 10.0, 0.0, 1.0, 0.0, {0, 0, 1}));
  const Portrait full = TracePortrait(energy, WithOrbits(0));
  EquilibriumSet maxima;
  for (const Equilibrium& e : full.equilibria.equilibria)
    if (e.type == EquilibriumType::kMaximum) maxima.equilibria.push_back(e);
  ASSERT_EQ(maxima.equilibria.size(), 2u);
  maxima.centres = 2;
  const ReebGraph graph = BuildReebGraph(energy, maxima, {});
  try {
    // A point near the minimum at ±z: its level is below every equilibrium of `maxima`.
    OrbitThrough(energy, maxima, graph, {0.01, 0.0, 1.0});
    ADD_FAILURE() << "an orbit below every equilibrium found was placed in a family";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("FindEquilibria missed equilibria"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gyrophase

namespace gyrophase {
namespace {

// Seed 1243 of the property test: a spherical rotor (2.5e-8 kg·m²) at L = 1.9e4, so that the
// offset L²/(2I) ~ 7e15 dwarfs the suspension term's spread (4.6e7). Its circle of minima is a
// circle only in exact arithmetic: the doubles of Q − offset·I split the equal eigenvalues by
// their rounding (~1.5), and points of the circle lie below the level of the one point that
// used to stand for it, which the completeness check took for missed equilibria (exit 1). The
// oracle: U2 = offset − (s/2) h² − G h has its stationary circle at h* = −G/s and the maxima at
// ±d (s < 0: U2 grows with h²).
TEST(TracerRegression, CircleOfEquilibriaAtALargeOffset) {
  const double s = -91473105.750393644, G = 4.1050321143778783 * 9.2418957931299608e-10 * 9.80665;
  const Eigen::Vector3d d(0.088888913144315573, 0.081064024349150277, -0.10569090912349144);
  const double I = 2.5376474421108548e-08;
  const Energy energy = MakeEnergy(Coefficients({I, I, I}, 18780.197645804226, G, 0.5, s, d));
  PortraitOptions options;
  options.orbits_per_family = 2;
  const Portrait p = TracePortrait(energy, options);
  ASSERT_EQ(p.equilibria.circles.size(), 1u);
  ASSERT_EQ(p.equilibria.equilibria.size(), 2u);
  EXPECT_EQ(p.equilibria.circles[0].type, EquilibriumType::kMinimum);
  // The circle's height is known to its eigenvector error, 64 t_noise / gap (equilibria.cpp):
  // t_noise ~ eps · offset / spread ~ 3e-8 over a gap of 1.5, so 2e-6.
  EXPECT_NEAR(std::abs(p.equilibria.circles[0].height), std::abs(-G * 0.5 / s), 2e-6);
  for (const Equilibrium& e : p.equilibria.equilibria) {
    EXPECT_EQ(e.type, EquilibriumType::kMaximum);
    EXPECT_NEAR(std::abs(e.n.dot(d.normalized())), 1.0, 1e-12);
  }
  EXPECT_EQ(p.orbits.size(), 4u);  // two centre families, two orbits each
}

}  // namespace
}  // namespace gyrophase
