// The portrait's topology (docs/model.md §4, the paper's Fig. 2): separatrices, the Reeb graph of
// orbit families, orbit classes, periods near a separatrix, bad levels.

#include "portrait/portrait.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/error.h"
#include "test_energies.h"

namespace gyrophase {
namespace {

using testing::MakeScene;

PortraitOptions Orbits(int per_family) {
  PortraitOptions options;
  options.orbits_per_family = per_family;
  return options;
}

int CountClass(const ReebGraph& graph, OrbitClass c) {
  int count = 0;
  for (const OrbitFamily& f : graph.families) count += f.orbit_class == c ? 1 : 0;
  return count;
}

void ExpectHeteroclinicPair(const Portrait& p) {
  ASSERT_EQ(p.separatrices.size(), 2u);
  const Separatrix& a = p.separatrices[0];
  const Separatrix& b = p.separatrices[1];
  EXPECT_FALSE(a.homoclinic);
  EXPECT_FALSE(b.homoclinic);
  EXPECT_EQ(a.to, b.saddle);
  EXPECT_EQ(b.to, a.saddle);
  // Saddle levels agree to the rounding of U (~1e-14 of |U|).
  EXPECT_NEAR(a.U, b.U, 1e-13 * std::abs(a.U));
  for (const Separatrix& s : p.separatrices)
    for (const SeparatrixBranch& branch : s.branches) EXPECT_EQ(branch.end, s.to);
  // Four families, each around one centre, all of class center.
  ASSERT_EQ(p.reeb_graph.families.size(), 4u);
  EXPECT_EQ(CountClass(p.reeb_graph, OrbitClass::kCenter), 4);
}

TEST(Portrait, FreeBodyIsHeteroclinic) {
  const Portrait p = TracePortrait(MakeScene({0, 1, 0}, 0.0, 0.0), Orbits(2));
  ExpectHeteroclinicPair(p);
  EXPECT_EQ(p.orbits.size(), 8u);
}

// d along the major (z, largest moment) or minor (x) axis: two saddles at equal U, heteroclinic.
TEST(Portrait, DAlongTheMajorOrMinorAxisIsHeteroclinic) {
  for (const Eigen::Vector3d& d :
       std::vector<Eigen::Vector3d>{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()}) {
    const Portrait p = TracePortrait(MakeScene(d), Orbits(2));
    ExpectHeteroclinicPair(p);
  }
}

// d along the middle axis: the saddles ±y at U = q_y ∓ M g e cosρ are two figure-eights, with the
// seam family between their levels; on every seam orbit x, y, z and h change sign.
TEST(Portrait, DAlongTheMiddleAxisHasTwoFigureEightsAndASeam) {
  const Portrait p = TracePortrait(MakeScene({0, 1, 0}), Orbits(6));
  ASSERT_EQ(p.separatrices.size(), 2u);
  for (const Separatrix& s : p.separatrices) {
    EXPECT_TRUE(s.homoclinic);
    EXPECT_EQ(s.to, -1);
  }
  const double q_y = 50.0 / 1.05 - 0.2;
  EXPECT_NEAR(p.separatrices[0].U, q_y - 1.0, 1e-12);  // the 46.419
  EXPECT_NEAR(p.separatrices[1].U, q_y + 1.0, 1e-12);
  ASSERT_EQ(p.reeb_graph.families.size(), 5u);
  ASSERT_EQ(CountClass(p.reeb_graph, OrbitClass::kSeam), 1);
  const OrbitFamily& seam = p.reeb_graph.families[2];
  EXPECT_EQ(seam.orbit_class, OrbitClass::kSeam);
  EXPECT_DOUBLE_EQ(seam.U_min, p.separatrices[0].U);
  EXPECT_DOUBLE_EQ(seam.U_max, p.separatrices[1].U);
  EXPECT_EQ(seam.around, (std::vector<int>{0, 1}));  // the two minima, below the seam
  int seam_orbits = 0;
  for (const Orbit& o : p.orbits) {
    if (o.orbit_class != OrbitClass::kSeam) continue;
    ++seam_orbits;
    EXPECT_EQ(o.family, 2);
    EXPECT_TRUE(o.h_changes_sign);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LT(o.n_min[axis], 0.0) << "axis " << axis << " U " << o.U;
      EXPECT_GT(o.n_max[axis], 0.0) << "axis " << axis << " U " << o.U;
    }
  }
  EXPECT_EQ(seam_orbits, 6);
}

// The orbit through a point lands in the family it was traced in, with the same period.
TEST(Portrait, OrbitThroughAPointFindsItsFamily) {
  const Energy energy = MakeScene({0.3, 0.5, 0.8});
  const Portrait p = TracePortrait(energy, Orbits(3));
  for (const Orbit& o : p.orbits) {
    const Orbit again =
        OrbitThrough(energy, p.equilibria, p.reeb_graph, o.points[o.points.size() / 3]);
    EXPECT_EQ(again.family, o.family);
    EXPECT_EQ(again.orbit_class, o.orbit_class);
    EXPECT_EQ(again.around, o.around);
    // The same closed curve from another start: the same period to the integration error.
    EXPECT_NEAR(again.period / o.period, 1.0, 1e-11);
    EXPECT_NEAR(again.mean_h, o.mean_h, 1e-11);
  }
}

// Near a separatrix the period grows like (passes / ν) log(1/|U − U_s|), ν = sqrt(−μ0 μ1)/L the
// saddle's exponent (μ the tangent-Hessian eigenvalues), passes = how often the orbit passes the
// saddle: once inside a loop of the figure-eight, twice around it. The slope between
// |U − U_s| = 1e-7·|U| and 1e-8·|U| matches to O(|U − U_s|^0) corrections that vanish like
// 1/log: 1e-3 relative.
TEST(Portrait, PeriodsGrowLogarithmicallyNearASeparatrix) {
  const Energy energy = MakeScene({0, 1, 0});
  const Portrait p = TracePortrait(energy, Orbits(0));
  const Separatrix& s = p.separatrices[0];  // the lower figure-eight
  const Equilibrium& saddle = p.equilibria.equilibria[static_cast<size_t>(s.saddle)];
  const double nu = std::sqrt(-saddle.curvature[0] * saddle.curvature[1]) / energy.L;
  for (size_t f = 0; f < p.reeb_graph.families.size(); ++f) {
    const OrbitFamily& family = p.reeb_graph.families[f];
    const bool below = family.U_max == s.U, above = family.U_min == s.U;
    if (!below && !above) continue;
    const double passes = family.orbit_class == OrbitClass::kSeam ? 2.0 : 1.0;
    double period[2];
    for (int k = 0; k < 2; ++k) {
      const double offset = (k == 0 ? 1e-7 : 1e-8) * std::abs(s.U);
      period[k] = OrbitAtLevel(energy, p.equilibria, p.reeb_graph, static_cast<int>(f),
                               below ? s.U - offset : s.U + offset)
                      .period;
      EXPECT_TRUE(std::isfinite(period[k]));
    }
    const double slope = (period[1] - period[0]) / std::log(10.0);
    EXPECT_NEAR(slope * nu / passes, 1.0, 1e-3) << "family " << f;
  }
}

TEST(Portrait, BadLevelsAreInputErrors) {
  const Energy energy = MakeScene({0, 1, 0});
  const Portrait p = TracePortrait(energy, Orbits(0));
  const OrbitFamily& f = p.reeb_graph.families[0];
  EXPECT_THROW(OrbitAtLevel(energy, p.equilibria, p.reeb_graph, 0, f.U_max + 1e-3), InputError);
  EXPECT_THROW(OrbitAtLevel(energy, p.equilibria, p.reeb_graph, 0, f.U_min), InputError);
  EXPECT_THROW(OrbitAtLevel(energy, p.equilibria, p.reeb_graph, 0, NAN), InputError);
  EXPECT_THROW(OrbitAtLevel(energy, p.equilibria, p.reeb_graph, 7, f.U_min + 1e-3), InputError);
  PortraitOptions options;
  options.levels = {p.reeb_graph.critical_levels.back() + 1.0};
  EXPECT_THROW(TracePortrait(energy, options), InputError);
  options.levels = {INFINITY};
  EXPECT_THROW(TracePortrait(energy, options), InputError);
  options.levels.clear();
  options.orbits_per_family = -1;
  EXPECT_THROW(TracePortrait(energy, options), InputError);
  // A point on a separatrix level has an infinite period.
  const Equilibrium& saddle = p.equilibria.equilibria[2];
  ASSERT_EQ(saddle.type, EquilibriumType::kSaddle);
  EXPECT_THROW(
      OrbitThrough(energy, p.equilibria, p.reeb_graph, p.separatrices[0].branches[0].points[20]),
      InputError);
  EXPECT_THROW(OrbitThrough(energy, p.equilibria, p.reeb_graph, Eigen::Vector3d::Zero()),
               InputError);
}

// Explicit levels: an orbit in every family holding the level.
TEST(Portrait, ExplicitLevels) {
  const Portrait p = TracePortrait(MakeScene({0, 1, 0}), [] {
    PortraitOptions options;
    options.levels = {45.5, 47.7};
    return options;
  }());
  // 45.5 lies in both minima's families, 47.7 in the seam.
  ASSERT_EQ(p.orbits.size(), 3u);
  EXPECT_EQ(p.orbits[2].orbit_class, OrbitClass::kSeam);
  EXPECT_NEAR(p.orbits[2].U, 47.7, 1e-13);
}

}  // namespace
}  // namespace gyrophase
