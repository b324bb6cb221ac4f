// Property tests over thousands of random scenes (moments within 10% of each other, random d,
// gravity and suspension terms over several orders of magnitude, d with exactly zero and 1e-12
// components): the Euler check, no equilibrium missed (against Newton from a grid of starts),
// every traced point on both surfaces, every orbit closes, classes agree with the sign changes
// of h and with the Reeb graph, and periods are continuous in U inside a family.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <random>

#include "model/error.h"
#include "portrait/portrait.h"

namespace gyrophase {
namespace {

// Points on both surfaces: a few ulps of |n| = 1 and of |U| ~ 50.
constexpr double kSurfaceTolerance = 1e-12;

EnergyCoefficients RandomScene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), spread(0.9, 1.1);
  std::uniform_real_distribution<double> decades(-3.0, 0.5);
  EnergyCoefficients c;
  c.inertia = {spread(rng), spread(rng), spread(rng)};
  c.kinetic_moment = 10.0;
  c.gravity_moment = std::pow(10.0, decades(rng));
  c.cos_rho = unit(rng);
  c.suspension_term = (unit(rng) > 0 ? 1.0 : -1.0) * std::pow(10.0, decades(rng));
  Eigen::Vector3d d(unit(rng), unit(rng), unit(rng));
  // A third of the scenes put d on a principal axis or a principal plane, exactly or up to 1e-12.
  const int kind = static_cast<int>(rng() % 6);
  const int axis = static_cast<int>(rng() % 3);
  if (kind == 1) d[axis] = 0.0;
  if (kind == 2) d[axis] = 1e-12 * d.norm();
  if (kind == 3) d = Eigen::Vector3d::Unit(axis) + 1e-12 * Eigen::Vector3d(unit(rng), 0, unit(rng));
  if (kind == 4) d = Eigen::Vector3d::Unit(axis);
  c.unbalance_direction = d;
  return c;
}

// Independent count: Newton on the Lagrange system from a Fibonacci grid of starts, merged.
int NewtonGridCount(const Energy& energy) {
  std::vector<Eigen::Vector3d> found;
  const int starts = 120;
  for (int k = 0; k < starts; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / starts;
    const double phi = 2.399963229728653 * k;
    Eigen::Vector3d n(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi),
                      z);
    // Damped Newton on the tangent gradient G(n) = 0 (steps in the tangent plane).
    for (int it = 0; it < 60; ++it) {
      const Eigen::Vector3d g = 2.0 * energy.Q * n + energy.b;
      const double lambda = 0.5 * n.dot(g);
      const Eigen::Vector3d G = g - 2.0 * lambda * n;
      Eigen::Matrix4d J = Eigen::Matrix4d::Zero();
      J.topLeftCorner<3, 3>() = 2.0 * (energy.Q - lambda * Eigen::Matrix3d::Identity());
      J.topRightCorner<3, 1>() = -2.0 * n;
      J.bottomLeftCorner<1, 3>() = n.transpose();
      Eigen::Vector4d rhs;
      rhs << -G, 0.0;
      Eigen::Vector3d step = J.fullPivLu().solve(rhs).head<3>();
      if (step.norm() > 0.3) step *= 0.3 / step.norm();
      n = (n + step).normalized();
      if (step.norm() < 1e-14) break;
    }
    const Eigen::Vector3d g = 2.0 * energy.Q * n + energy.b;
    if ((g - g.dot(n) * n).norm() > 1e-10 * energy.Scale()) continue;
    bool known = false;
    for (const Eigen::Vector3d& m : found) known = known || (m - n).norm() < 1e-6;
    if (!known) found.push_back(n);
  }
  return static_cast<int>(found.size());
}

void ExpectOnSurfaces(const Energy& energy, const std::vector<Eigen::Vector3d>& points, double U,
                      const char* what) {
  for (const Eigen::Vector3d& p : points) {
    ASSERT_NEAR(p.norm(), 1.0, kSurfaceTolerance) << what;
    ASSERT_NEAR(energy.U(p), U, kSurfaceTolerance * std::abs(U)) << what;
  }
}

// GYROPHASE_PORTRAIT_TRIALS: how many random scenes (default 2000; the asan preset sets 500, the
// same code on a quarter of the scenes in CI's time).
int Trials() {
  const char* env = std::getenv("GYROPHASE_PORTRAIT_TRIALS");
  return env ? std::max(1, std::atoi(env)) : 2000;
}

TEST(Property, RandomScenes) {
  std::mt19937_64 rng(20250601);
  int scenes = 0, skipped_degenerate = 0, seams = 0, grid_checked = 0;
  const int trials = Trials();
  for (int trial = 0; trial < trials; ++trial) {
    const EnergyCoefficients c = RandomScene(rng);
    const Energy energy = MakeEnergy(c);
    SCOPED_TRACE(::testing::Message()
                 << "trial " << trial << " d = " << energy.d.transpose()
                 << " Mge = " << c.gravity_moment << " s = " << c.suspension_term);
    PortraitOptions options;
    options.orbits_per_family = 1;
    Portrait p;
    try {
      p = TracePortrait(energy, options);
    } catch (const InputError&) {
      ++skipped_degenerate;  // a bifurcation point (degenerate equilibrium) by chance
      continue;
    }
    ++scenes;
    const EquilibriumSet& set = p.equilibria;
    EXPECT_EQ(set.centres - set.saddles, 2);
    EXPECT_LT(set.max_residual, 1e-12);
    if (trial % 10 == 0) {
      EXPECT_EQ(NewtonGridCount(energy), static_cast<int>(set.equilibria.size()));
      ++grid_checked;
    }
    for (const Separatrix& s : p.separatrices)
      for (const SeparatrixBranch& branch : s.branches)
        ExpectOnSurfaces(energy, branch.points, s.U, "separatrix");
    for (const Orbit& o : p.orbits) {
      ExpectOnSurfaces(energy, o.points, o.U, "orbit");
      EXPECT_LT(o.closing_error, 1e-10);
      EXPECT_LT((o.points.back() - o.points.front()).norm(), 1e-10);
      const OrbitFamily& f = p.reeb_graph.families[static_cast<size_t>(o.family)];
      EXPECT_EQ(o.orbit_class, f.orbit_class);
      EXPECT_EQ(o.around, f.around);
      // Inside the family's interval in u = U2 − offset, which resolves what U may not (a seam
      // band narrower than ulp(U) when d is within 1e-12 of an axis, reeb_graph.h).
      const double u = energy.Deviation(o.points.front());
      EXPECT_GT(u, f.u_min);
      EXPECT_LT(u, f.u_max);
      EXPECT_GE(o.U, f.U_min);
      EXPECT_LE(o.U, f.U_max);
      // A seam separates two centres from two others; it must cross the great circle h = 0.
      if (o.orbit_class == OrbitClass::kSeam) {
        ++seams;
        EXPECT_TRUE(o.h_changes_sign);
      }
      EXPECT_EQ(o.h_changes_sign, o.h_min < 0.0 && o.h_max > 0.0);
    }
    // Continuity of T(U) in one family: T is analytic inside (U_min, U_max), so over steps of
    // 1e-4 of the family's width its two first differences agree to O(h / distance to the
    // nearest singularity of T) — 3e-4 for the log singularities at the family's ends, more for
    // a near-bifurcation nearby; 5% allows that. A jump to another branch changes T by O(1).
    if (trial % 4 == 0 && !p.reeb_graph.families.empty()) {
      const int f = static_cast<int>(rng() % p.reeb_graph.families.size());
      const OrbitFamily& family = p.reeb_graph.families[static_cast<size_t>(f)];
      // In u = U2 − offset; a seam band so thin that h would be within ~100 ulps of |U| (d within
      // 1e-12 of an axis) is skipped: its first differences are rounding noise.
      const double width = family.u_max - family.u_min;
      const double u = family.u_min + 0.37 * width, h = 1e-4 * width;
      if (h <= 1e-14 * energy.Scale()) continue;
      OrbitOptions sparse;
      sparse.keep_points = false;
      const double t0 = OrbitAtDeviation(energy, set, p.reeb_graph, f, u - h, sparse).period;
      const double t1 = OrbitAtDeviation(energy, set, p.reeb_graph, f, u, sparse).period;
      const double t2 = OrbitAtDeviation(energy, set, p.reeb_graph, f, u + h, sparse).period;
      EXPECT_LT(std::abs(t2 - t0), 1e-2 * t1);
      EXPECT_LT(std::abs((t2 - t1) - (t1 - t0)),
                0.05 * std::max(std::abs(t2 - t1), std::abs(t1 - t0)) + 1e-10 * t1)
          << "family " << f << " [" << family.U_min << ", " << family.U_max << "] T " << t0 << " "
          << t1 << " " << t2;
    }
  }
  // The generator must exercise what it claims: nearly all scenes usable, seams present.
  // At most 0.5 % of the scenes degenerate by chance, over 5 % with a seam family, the grid
  // check on every tenth (less a few): the rates of the full 2000.
  EXPECT_GE(scenes, trials - trials / 200);
  EXPECT_GT(seams, trials / 20);
  EXPECT_GE(grid_checked, trials * 19 / 200);
  std::cout << scenes << " scenes, " << skipped_degenerate << " degenerate, " << seams
            << " seam orbits\n";
}

}  // namespace
}  // namespace gyrophase
