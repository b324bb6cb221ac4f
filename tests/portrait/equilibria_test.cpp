// Equilibria of U2 on the sphere (docs/model.md §4): secular equation, hard case, circles, types.

#include "portrait/equilibria.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/error.h"
#include "oracles.h"
#include "test_energies.h"

namespace gyrophase {
namespace {

// The accuracy target for equilibria; Newton on the Lagrange system converges to a few
// ulps of |Q| ~ 50, i.e. ~1e-14 relative.
constexpr double kEquilibriumTolerance = 1e-12;

using testing::MakeScene;

// Distance from n to the nearest equilibrium of the set.
double Nearest(const EquilibriumSet& set, const Eigen::Vector3d& n) {
  double best = INFINITY;
  for (const Equilibrium& e : set.equilibria) best = std::min(best, (e.n - n).norm());
  return best;
}

void ExpectLagrange(const Energy& energy, const EquilibriumSet& set) {
  for (const Equilibrium& e : set.equilibria) {
    EXPECT_NEAR(e.n.norm(), 1.0, 1e-15);
    const Eigen::Vector3d residual = 2.0 * energy.Q * e.n + energy.b - 2.0 * e.lambda * e.n;
    EXPECT_LT(residual.norm(), kEquilibriumTolerance * energy.Q.norm());
  }
  for (size_t i = 1; i < set.equilibria.size(); ++i)
    EXPECT_LE(set.equilibria[i - 1].U, set.equilibria[i].U);
  EXPECT_EQ(set.centres - set.saddles, 2);
}

TEST(Equilibria, FreeBodyHasTheSixAxisPoints) {
  const Energy energy = MakeScene({0, 1, 0}, 0.0, 0.0);
  const EquilibriumSet set = FindEquilibria(energy);
  ASSERT_EQ(set.equilibria.size(), 6u);
  ExpectLagrange(energy, set);
  // U = L²/(2I): minima on ±z (largest moment), saddles on ±y, maxima on ±x.
  const EquilibriumType types[3] = {EquilibriumType::kMaximum, EquilibriumType::kSaddle,
                                    EquilibriumType::kMinimum};
  const double inertia[3] = {1.0, 1.05, 1.1};
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d n = sign * Eigen::Vector3d::Unit(axis);
      ASSERT_LT(Nearest(set, n), kEquilibriumTolerance);
      for (const Equilibrium& e : set.equilibria) {
        if ((e.n - n).norm() > 1e-6) continue;
        EXPECT_EQ(e.type, types[axis]);
        EXPECT_NEAR(e.U, 50.0 / inertia[axis], 1e-13);
        EXPECT_NEAR(e.lambda, 50.0 / inertia[axis], 1e-13);
      }
    }
  }
}

// d along a principal axis: the hard case. Q = diag(q) with q_k = 50/I_k − 0.2 δ_kj on the axis j
// of d, b = −1·e_j (M g e cosρ = 1). Closed forms: n = ±e_j with λ = q_j ± b_j/2, and for every
// other axis i with |n_j| = |b_j / (2(q_j − q_i))| < 1: λ = q_i, n_j = −b_j / (2(q_j − q_i)),
// n_i = ±sqrt(1 − n_j²).
std::vector<Eigen::Vector3d> AxisClosedForm(int j) {
  Eigen::Vector3d q(50.0, 50.0 / 1.05, 50.0 / 1.1);
  q[j] -= 0.2;
  return testing::AxisHardCaseEquilibria(q, -1.0, j);
}

TEST(Equilibria, HardCaseDAlongEachAxisMatchesTheClosedForm) {
  for (int j = 0; j < 3; ++j) {
    const Energy energy = MakeScene(Eigen::Vector3d::Unit(j));
    const EquilibriumSet set = FindEquilibria(energy);
    ExpectLagrange(energy, set);
    EXPECT_EQ(set.hard_case_indices, 2);
    const std::vector<Eigen::Vector3d> expected = AxisClosedForm(j);
    ASSERT_EQ(set.equilibria.size(), expected.size()) << "axis " << j;
    for (const Eigen::Vector3d& n : expected)
      EXPECT_LT(Nearest(set, n), kEquilibriumTolerance) << "axis " << j;
  }
}

// |b̃_i| = 1e-12 |b| (and 1e-9, 1e-6 around the hard-case threshold): the equilibria move by
// O(|b̃_i| / gap) from the exact axis case, so each lies within 1e-5 of a closed-form point,
// with the same count, and all satisfy the Lagrange system to 1e-12.
TEST(Equilibria, NearlyHardCaseIsContinuous) {
  for (int j = 0; j < 3; ++j) {
    for (double tiny : {1e-12, 1e-9, 1e-7, 1e-6}) {
      Eigen::Vector3d d = Eigen::Vector3d::Unit(j);
      d[(j + 1) % 3] = tiny;
      d[(j + 2) % 3] = -0.5 * tiny;
      const Energy energy = MakeScene(d);
      const EquilibriumSet set = FindEquilibria(energy);
      ExpectLagrange(energy, set);
      const std::vector<Eigen::Vector3d> expected = AxisClosedForm(j);
      ASSERT_EQ(set.equilibria.size(), expected.size()) << "axis " << j << " tiny " << tiny;
      for (const Eigen::Vector3d& n : expected) EXPECT_LT(Nearest(set, n), 1e-5);
    }
  }
}

// An axisymmetric rotor (A = B) with d on its axis: U2 depends on z only,
// U(z) = q_x (1 − z²) + q_z z² + b_z z, so the poles are isolated equilibria and
// z* = −b_z / (2(q_z − q_x)) is a circle of equilibria.
TEST(Equilibria, AxisymmetricRotorWithDOnItsAxisHasACircle) {
  const Energy energy = MakeScene({0, 0, 1}, 2.0, 0.4, {1.0, 1.0, 1.1});
  const EquilibriumSet set = FindEquilibria(energy);
  ASSERT_EQ(set.circles.size(), 1u);
  ASSERT_EQ(set.equilibria.size(), 2u);
  ExpectLagrange(energy, set);
  const double qx = 50.0, qz = 50.0 / 1.1 - 0.2, bz = -1.0;
  const EquilibriumCircle& circle = set.circles[0];
  EXPECT_NEAR(std::abs(circle.axis.z()), 1.0, 1e-15);
  EXPECT_NEAR(circle.height * circle.axis.z(), -bz / (2.0 * (qz - qx)), 1e-14);
  EXPECT_EQ(circle.type, EquilibriumType::kMaximum);  // q_x is the largest
  for (double angle : {0.0, 1.0, 2.5}) {
    const Eigen::Vector3d n = circle.Point(angle);
    EXPECT_LT((2.0 * energy.Q * n + energy.b - 2.0 * circle.lambda * n).norm(), 1e-12);
  }
  EXPECT_LT(Nearest(set, Eigen::Vector3d::UnitZ()), kEquilibriumTolerance);
  EXPECT_LT(Nearest(set, -Eigen::Vector3d::UnitZ()), kEquilibriumTolerance);
}

TEST(Equilibria, ConstantEnergyIsAnInputError) {
  EXPECT_THROW(FindEquilibria(MakeScene({0, 1, 0}, 0.0, 0.0, {1.0, 1.0, 1.0})), InputError);
}

// A spherical rotor with gravity: U2 = const + bᵀn, equilibria ±b̂ (the secular equation with
// three equal q_i and b̃ concentrated on one of them).
TEST(Equilibria, SphericalRotorWithGravity) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.2, -0.5, 0.7).normalized();
  const Energy energy = MakeScene(d, 2.0, 0.0, {1.0, 1.0, 1.0});
  const EquilibriumSet set = FindEquilibria(energy);
  ASSERT_EQ(set.equilibria.size(), 2u);
  ExpectLagrange(energy, set);
  // b = −d: the minimum of bᵀn is at +d.
  EXPECT_LT((set.equilibria[0].n - d).norm(), kEquilibriumTolerance);
  EXPECT_LT((set.equilibria[1].n + d).norm(), kEquilibriumTolerance);
}

}  // namespace
}  // namespace gyrophase
