// Equilibria of U2 where double precision is stretched (docs/model.md §4): the classes of scenes
// the property test found with a failed Euler check, each built directly from its coefficients
// (as src/pipeline/scene_energy.cpp maps a scene) and checked against an oracle that shares no
// code with src/portrait/equilibria.cpp:
// - a spherical rotor with a suspension term, |offset|/spread up to 1e12: U2 depends on h = n·d
//   only, U2 = const − (S/2)h² − Mge cosρ·h (S = e² Re N1), so the equilibria are ±d and the
//   circle h* = −Mge cosρ / S (s1050);
// - d on a principal axis with Q ~ 1e16 (s623, s3668): the hard case in closed form;
// - a root within ~1e-6 of a pole, nearly equal eigenvalues of Q, an axisymmetric rotor with
//   a huge gravity term (s726, s2072, s544): Riemannian Newton on the sphere from a dense set of
//   starts, in the traceless coefficients, counted and typed independently.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/energy.h"
#include "model/error.h"
#include "oracles.h"
#include "portrait/equilibria.h"

namespace gyrophase {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kDeg = std::numbers::pi / 180.0;

// Q − offset·I carries the rounding of |offset| (MakeEnergy subtracts it from entries of size
// |offset|): its entries, and so every quantity derived from them, are known to ~eps·|offset|
// in absolute terms. Relative to a spread S of Q, that is eps·|offset|/S; 64 covers the few
// roundings of MakeEnergy and of the eigen-decomposition.
double RoundingFloor(const Energy& energy, double spread) {
  return 64.0 * kEps * (1.0 + std::abs(energy.offset) / spread);
}

struct OraclePoint {
  Eigen::Vector3d n;
  bool centre = false;
  double smallest_curvature = 0.0;  // min |tangent-Hessian eigenvalue|
};

// Riemannian Newton on the sphere for ∇_S U = P(n)(2Q'n + b) = 0 (Q' = Q − offset·I, P the
// tangent projector), from 4000 Fibonacci-lattice starts; steps are capped at 0.3 rad. Distinct
// limits (apart by more than 1e-6) are the equilibria, typed by the signs of the tangent Hessian
// 2(Q' − λI)|T, λ = n·(2Q'n + b)/2.
std::vector<OraclePoint> DenseNewtonEquilibria(const Energy& energy) {
  const Eigen::Matrix3d& Q = energy.Q_traceless;
  const Eigen::Vector3d& b = energy.b;
  const double scale = Q.norm() + b.norm();
  std::vector<OraclePoint> found;
  const int starts = 4000;
  for (int k = 0; k < starts; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / starts;
    const double phi = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
    Eigen::Vector3d n(std::sqrt(1.0 - z * z) * std::cos(phi),
                      std::sqrt(1.0 - z * z) * std::sin(phi), z);
    Eigen::Matrix2d h;
    Eigen::Vector3d u, v;
    bool converged = false;
    for (int it = 0; it < 100; ++it) {
      u = n.unitOrthogonal();
      v = n.cross(u);
      const Eigen::Vector3d g = 2.0 * Q * n + b;
      const double lambda = 0.5 * n.dot(g);
      const Eigen::Matrix3d H = 2.0 * (Q - lambda * Eigen::Matrix3d::Identity());
      h << u.dot(H * u), u.dot(H * v), v.dot(H * u), v.dot(H * v);
      const Eigen::Vector2d grad(u.dot(g), v.dot(g));
      Eigen::Vector2d step = h.fullPivLu().solve(-grad);
      if (!step.allFinite()) break;
      if (step.norm() > 0.3) step *= 0.3 / step.norm();
      n = (n + step[0] * u + step[1] * v).normalized();
      if (step.norm() < 1e-15) {
        converged = true;
        break;
      }
    }
    // Converged: the tangent gradient at the rounding of 2Q'n + b.
    const Eigen::Vector3d g = 2.0 * Q * n + b;
    if (!converged && (g - g.dot(n) * n).norm() > 1e-13 * scale) continue;
    bool known = false;
    for (const OraclePoint& p : found) known = known || (p.n - n).norm() < 1e-6;
    if (known) continue;
    const Eigen::Vector2d curvature =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(h).eigenvalues();
    found.push_back({n, curvature[0] * curvature[1] > 0.0,
                     std::min(std::abs(curvature[0]), std::abs(curvature[1]))});
  }
  return found;
}

// The found set equals the oracle's: the same count, the same type at each point, each point
// within Newton's attainable accuracy there (the rounding of the gradient, ~eps·Scale, over the
// smallest curvature), and the oracle's own Euler count is 2 (else it missed a point).
void ExpectMatchesDenseNewton(const Energy& energy, const std::string& what) {
  const EquilibriumSet set = FindEquilibria(energy);
  const std::vector<OraclePoint> oracle = DenseNewtonEquilibria(energy);
  int centres = 0;
  for (const OraclePoint& p : oracle) centres += p.centre ? 1 : 0;
  ASSERT_EQ(centres - (static_cast<int>(oracle.size()) - centres), 2) << what << ": oracle";
  EXPECT_TRUE(set.circles.empty()) << what;
  ASSERT_EQ(set.equilibria.size(), oracle.size()) << what;
  EXPECT_EQ(set.centres - set.saddles, 2) << what;
  const double scale = energy.Scale();
  for (const OraclePoint& p : oracle) {
    const double tolerance = 1e-12 + 1e3 * kEps * scale / p.smallest_curvature;
    double best = INFINITY;
    const Equilibrium* nearest = nullptr;
    for (const Equilibrium& e : set.equilibria) {
      if ((e.n - p.n).norm() < best) {
        best = (e.n - p.n).norm();
        nearest = &e;
      }
    }
    ASSERT_LT(best, tolerance) << what << ": oracle point " << p.n.transpose();
    EXPECT_EQ(IsCentre(nearest->type), p.centre) << what << ": at " << p.n.transpose();
  }
}

// s1050 and its class: A = B = C, e² Re N1 = S ≠ 0. The circle lies at h* = −Mge cosρ / S on
// the axis d (the circle's axis is ±d, so height·(axis·d) = h*), a maximum of U2 across it for
// S > 0 (U2 concave in h), a minimum for S < 0; ±d are the other two equilibria, both centres.
// h* is known to the rounding floor of Q' relative to S, ±d to the same floor (eigenvector of a
// gap S/2).
TEST(EquilibriaPrecision, SphericalRotorWithSuspensionIsACircleAtTheClosedFormHeight) {
  struct Case {
    double inertia, L, gravity, cos_rho, suspension;
    Eigen::Vector3d d;
  };
  const double I1050 = 459.94719513542469;
  const std::vector<Case> cases = {
      // s1050 (L = I0·Ω, Mge = 1 kg · 9.80665 m/s² · e, S from its suspension at Ω).
      {I1050,
       I1050 * 1274.377944171338,
       9.80665 * 0.017137920338414811,
       std::cos(91.844621078207794 * kDeg),
       0.025146604593488019,
       {-0.93335899726526428, 0.56935664436304334, -0.62745694856441325}},
      {1.0, 10.0, 2.0, 0.5, 4.0, {0.3, 0.5, 0.8}},
      {1.0, 1e4, 0.3, 0.5, -1.0, {1.0, 1.0, 1.0}},
      {1e-6, 1e3, 1.0, 0.9, 7.0, {0.0, 0.0, 1.0}},
      {2.5, 3e6, -5.0, 0.2, 3.0, {-2.0, 1.0, 3.0}},
      {1e4, 1e6, 1e-3, 1.0, 1e-2, {1.0, 2.0, -3.0}},
      // Property-test scene 20074: |offset|/S ~ 1e12 (Q' has 3 digits left) and |b| > S, the
      // circle at |h*| ≈ 0.59 (±d were once taken for points of the circle).
      {3484.052143629011, 174204.0, 6.16e-6, 0.5, -5.25e-6, {0.0, 1.0, 0.0}},
  };
  for (const Case& c : cases) {
    EnergyCoefficients k;
    k.inertia = Eigen::Vector3d::Constant(c.inertia);
    k.kinetic_moment = c.L;
    k.gravity_moment = c.gravity;
    k.cos_rho = c.cos_rho;
    k.suspension_term = c.suspension;
    k.unbalance_direction = c.d;
    const Energy energy = MakeEnergy(k);
    std::ostringstream what;
    what << "I = " << c.inertia << ", L = " << c.L << ", S = " << c.suspension;
    const double floor = RoundingFloor(energy, std::abs(c.suspension));
    ASSERT_LT(floor, 0.05) << what.str() << ": the case must be resolvable";
    const double h_star = -c.gravity * c.cos_rho / c.suspension;
    ASSERT_LT(std::abs(h_star), 1.0) << what.str();
    const EquilibriumSet set = FindEquilibria(energy);
    ASSERT_EQ(set.circles.size(), 1u) << what.str();
    const EquilibriumCircle& circle = set.circles[0];
    const Eigen::Vector3d d = c.d.normalized();
    EXPECT_NEAR(std::abs(circle.axis.dot(d)), 1.0, floor) << what.str();
    EXPECT_NEAR(circle.height * circle.axis.dot(d), h_star, floor) << what.str();
    EXPECT_EQ(circle.type,
              c.suspension > 0.0 ? EquilibriumType::kMaximum : EquilibriumType::kMinimum)
        << what.str();
    ASSERT_EQ(set.equilibria.size(), 2u) << what.str();
    for (const Equilibrium& e : set.equilibria) {
      EXPECT_NEAR(std::abs(e.n.dot(d)), 1.0, floor) << what.str();
      EXPECT_TRUE(IsCentre(e.type)) << what.str();
    }
  }
}

// Beyond double precision: L²/(2I) = 5e13 against S = 1e-2 and |b| = 1e-3 (the rounding of the
// offset, ~1e-2, is the size of the whole variation of U2): an InputError that says so.
TEST(EquilibriaPrecision, VariationBelowTheRoundingOfTheOffsetIsAnInputError) {
  EnergyCoefficients k;
  k.inertia = Eigen::Vector3d::Constant(1e4);
  k.kinetic_moment = 1e9;
  k.gravity_moment = 1e-3;
  k.suspension_term = 1e-2;
  k.unbalance_direction = {1.0, 2.0, -3.0};
  try {
    FindEquilibria(MakeEnergy(k));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("below the rounding of its constant part"),
              std::string::npos)
        << e.what();
  }
}

// A failed Euler check is an InputError only at a bifurcation. d = x with Mge cosρ = 2(q_x − q_y)
// (1 − 1e-9): the hard-case pair n_x = 1 − 1e-9, n_y = ±4.5e-5 is about to merge with +x
// (a pitchfork; curvature ratio ~1e-9). Found with the default options; with a merge distance of
// 1e-3 the three merge and the count fails: an InputError naming the bifurcation. Away from one
// (the pair's partner scene with merge distance 0.9, which merges distinct, well-resolved
// equilibria) it stays an internal error.
TEST(EquilibriaPrecision, FailedCountIsAnInputErrorOnlyAtABifurcation) {
  EnergyCoefficients k;
  k.inertia = {1.0, 1.05, 1.1};
  k.kinetic_moment = 10.0;
  k.cos_rho = 1.0;
  k.unbalance_direction = Eigen::Vector3d::UnitX();
  const Energy free_body = MakeEnergy(k);
  k.gravity_moment = 2.0 * (free_body.Q(0, 0) - free_body.Q(1, 1)) * (1.0 - 1e-9);
  const Energy energy = MakeEnergy(k);
  const EquilibriumSet set = FindEquilibria(energy);
  EXPECT_EQ(set.equilibria.size(), 6u);
  EXPECT_EQ(set.centres - set.saddles, 2);
  EquilibriumOptions coarse;
  coarse.merge_distance = 1e-3;
  try {
    FindEquilibria(energy, coarse);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at a bifurcation to working precision"),
              std::string::npos)
        << e.what();
  }
  EquilibriumOptions wrong;
  wrong.merge_distance = 0.9;
  k.gravity_moment = 2.0 * (free_body.Q(0, 0) - free_body.Q(1, 1)) * 0.9;  // the pair at n_x = 0.9
  EXPECT_THROW(FindEquilibria(MakeEnergy(k), wrong), std::logic_error);
}

// s623, s3668 and their class: d on the principal axis j with Q ~ 1e16 (tiny moments, large L,
// Mge ~ 1e8…1e9). Closed form (docs/model.md §4, q_i = L²/(2I_i) − (S/2)δ_ij, b = −Mge cosρ e_j):
// ±e_j, and for every other axis i with |n_j| < 1: n_j = −b_j / (2(q_j − q_i)),
// n_i = ±sqrt(1 − n_j²). Each point is known to the rounding floor of Q' over the gap to the
// nearest other q (the eigenvector error); that is the tolerance.
TEST(EquilibriaPrecision, HardCaseAtLargeScaleMatchesTheClosedForm) {
  struct Case {
    Eigen::Vector3d inertia;
    double L, gravity, suspension;
  };
  const std::vector<Case> cases = {
      // s623 (cos ρ = 0.5, d = y).
      {{6.2585591505011764e-07, 6.3331801309762028e-07, 4.0083332360156286e-07},
       213021.85563103299,
       -148367323.17826486,
       0.0},
      // s3668.
      {{0.00010204836270468891, 0.00016735160977856262, 0.00010239604714473724},
       3692009.9144006032,
       1e9,
       0.0},
      {{1e-6, 1.2e-6, 0.9e-6}, 1e6, 3e8, 5e6},
  };
  for (const Case& c : cases) {
    for (int j = 0; j < 3; ++j) {
      EnergyCoefficients k;
      k.inertia = c.inertia;
      k.kinetic_moment = c.L;
      k.gravity_moment = c.gravity;
      k.cos_rho = 0.5;
      k.suspension_term = c.suspension;
      k.unbalance_direction = Eigen::Vector3d::Unit(j);
      const Energy energy = MakeEnergy(k);
      Eigen::Vector3d q = 0.5 * c.L * c.L * c.inertia.cwiseInverse();
      q[j] -= 0.5 * c.suspension;
      const double bj = -c.gravity * 0.5;
      const std::vector<Eigen::Vector3d> expected = testing::AxisHardCaseEquilibria(q, bj, j);
      double gap = INFINITY;
      for (int i = 0; i < 3; ++i)
        if (i != j) gap = std::min(gap, std::abs(q[j] - q[i]));
      std::ostringstream what;
      what << "I = " << c.inertia.transpose() << ", d = e" << j;
      const EquilibriumSet set = FindEquilibria(energy);
      EXPECT_EQ(set.centres - set.saddles, 2) << what.str();
      ASSERT_EQ(set.equilibria.size(), expected.size()) << what.str();
      const double tolerance = 1e-12 + RoundingFloor(energy, gap);
      for (const Eigen::Vector3d& n : expected) {
        double best = INFINITY;
        for (const Equilibrium& e : set.equilibria) best = std::min(best, (e.n - n).norm());
        EXPECT_LT(best, tolerance) << what.str() << ": closed-form point " << n.transpose();
      }
    }
  }
}

// s726 (a b̃ component 3e-7 of the scale: roots within ~3e-7 of a pole, which the expanded
// polynomial misses), s2072 (two eigenvalues of Q 3e-4 of the spread apart), s544 (A = B with
// Mge = −1e9 against a spread ~1e18: every b̃_i ~ 1e-10 of the scale, and the split of the equal
// pair ~1e-11): the dense Newton oracle's equilibria, count, positions and types.
TEST(EquilibriaPrecision, NearPolesAndNearlyEqualEigenvaluesMatchDenseNewton) {
  struct Case {
    const char* name;
    Eigen::Vector3d inertia;
    double L, gravity, cos_rho, suspension;
    Eigen::Vector3d d;
  };
  const std::vector<Case> cases = {
      {"s726",
       {8.9646952358659586, 5.2858435938578152, 9.3147670506340035},
       0.0090350904957237754,
       0.0075963001741594528 * 9.80665 * 0.01,
       0.5,
       -0.002147615717184042,
       {-0.0049552052644928901, 0.01343034450197389, 0.91661488946012892}},
      {"s2072",
       {32.539148078844107, 23.651878489217555, 40.874677572836809},
       1617.761736,
       -150655850.98447534,
       0.5,
       -1e8,
       {0.044646523853391074, 0.49428930510800861, 0.9362181638829663}},
      {"s544",
       {6.829387278857966e-07, 6.829387278857966e-07, 9.831493900715895e-07},
       3176251.8717251797,
       -1e9,
       std::cos(16.256634072132012 * kDeg),
       35412359.88279289,
       {-0.75773435147342316, -0.59385062026331525, -0.9306141815103256}},
  };
  for (const Case& c : cases) {
    EnergyCoefficients k;
    k.inertia = c.inertia;
    k.kinetic_moment = c.L;
    k.gravity_moment = c.gravity;
    k.cos_rho = c.cos_rho;
    k.suspension_term = c.suspension;
    k.unbalance_direction = c.d;
    ExpectMatchesDenseNewton(MakeEnergy(k), c.name);
  }
}

// An axisymmetric rotor (A = B) with d tilted by ε from its axis, at |offset|/spread ~ 10 (C/A =
// 1.1, Q ~ 1 and ~1e18) and ~1e9 (C/A = 1 + 1e-9), ε = 1e-1 … 1e-16 and exactly 0: the circle of equilibria splits into a centre and a
// saddle once ε·|b| is above the rounding floor. Each answer is one of: an InputError (an honest
// "too close to a bifurcation"); a circle with ±axis at the closed form of ε = 0 (U2 depends on
// z only: z* = −b_z / (2(q_z − q_x)), q_x = L²/(2A), q_z = L²/(2C) − S/2, b_z = −Mge cosρ),
// within the floor plus the O(ε) tilt; or the dense Newton oracle's set. ε = 0 must be a circle.
TEST(EquilibriaPrecision, NearlyAxisymmetricWithDNearTheAxisIsACircleOrItsSplitting) {
  struct Scale {
    double inertia, L, c;  // A = B = inertia, C = c·inertia
  };
  for (const Scale& scale :
       {Scale{1.0, 10.0, 1.1}, Scale{1e-6, 3e6, 1.1}, Scale{2.0, 50.0, 1.0 + 1e-9}}) {
    std::string outcomes;  // r: refused, c: circle, n: matched the dense Newton oracle
    for (double epsilon : {1e-1, 1e-3, 1e-5, 1e-7, 1e-9, 1e-12, 1e-14, 1e-16, 0.0}) {
      EnergyCoefficients k;
      k.inertia = {scale.inertia, scale.inertia, scale.c * scale.inertia};
      k.kinetic_moment = scale.L;
      const double spread = 0.5 * scale.L * scale.L / scale.inertia * (1.0 - 1.0 / scale.c);
      k.gravity_moment = 0.4 * spread;  // Mge cosρ = 0.2 spread: z* = 0.2 / (2·0.95) ≈ 0.105
      k.cos_rho = 0.5;
      k.suspension_term = 0.1 * spread;
      k.unbalance_direction = {0.6 * epsilon, 0.8 * epsilon, 1.0};
      const Energy energy = MakeEnergy(k);
      std::ostringstream what;
      what << "I = " << scale.inertia << ", ε = " << epsilon;
      EquilibriumSet set;
      try {
        set = FindEquilibria(energy);
      } catch (const InputError& e) {
        EXPECT_NE(epsilon, 0.0) << what.str() << ": " << e.what();
        outcomes += 'r';
        continue;
      }
      if (!set.circles.empty()) {
        ASSERT_EQ(set.circles.size(), 1u) << what.str();
        ASSERT_EQ(set.equilibria.size(), 2u) << what.str();
        const double qx = 0.5 * scale.L * scale.L / scale.inertia;
        const double qz = qx / scale.c - 0.5 * k.suspension_term;
        const double z_star = k.gravity_moment * k.cos_rho / (2.0 * (qz - qx));
        const double tolerance = RoundingFloor(energy, spread) + 10.0 * epsilon;
        const EquilibriumCircle& circle = set.circles[0];
        EXPECT_NEAR(std::abs(circle.axis.z()), 1.0, tolerance) << what.str();
        EXPECT_NEAR(circle.height * circle.axis.z(), z_star, tolerance) << what.str();
        for (const Equilibrium& e : set.equilibria)
          EXPECT_NEAR(std::abs(e.n.z()), 1.0, tolerance) << what.str();
        outcomes += 'c';
        continue;
      }
      EXPECT_NE(epsilon, 0.0) << what.str() << ": no circle";
      ExpectMatchesDenseNewton(energy, what.str());
      outcomes += 'n';
    }
    std::cout << "I = " << scale.inertia << ", C/A − 1 = " << scale.c - 1.0
              << ", ε = 1e-1 … 1e-16, 0: " << outcomes << "\n";
  }
}

}  // namespace
}  // namespace gyrophase
