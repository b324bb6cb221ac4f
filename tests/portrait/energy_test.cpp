// U2's coefficients (docs/model.md §4) from plain coefficients and from scenes; bad input.

#include "model/energy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/error.h"
#include "model/scene.h"
#include "model/suspension.h"
#include "pipeline/scene_energy.h"

namespace gyrophase {
namespace {

TEST(Energy, CoefficientsFollowThePhysicsNote) {
  EnergyCoefficients c;
  c.inertia = {1.0, 1.05, 1.1};
  c.kinetic_moment = 10.0;
  c.gravity_moment = 2.0;
  c.cos_rho = 0.5;
  c.suspension_term = 0.4;
  c.unbalance_direction = {0.0, 3.0, 4.0};  // normalised to (0, 0.6, 0.8)
  const Energy e = MakeEnergy(c);
  const Eigen::Vector3d d(0.0, 0.6, 0.8);
  Eigen::Matrix3d Q = Eigen::Vector3d(50.0, 50.0 / 1.05, 50.0 / 1.1).asDiagonal();
  Q -= 0.2 * d * d.transpose();
  EXPECT_LT((e.Q - Q).norm(), 1e-13);
  EXPECT_LT((e.b - (-1.0 * d)).norm(), 1e-15);
  EXPECT_LT((e.d - d).norm(), 1e-15);
  // U2 = nᵀQn + bᵀn on the sphere, and the flow is tangent to it and to the level.
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.4, 0.7).normalized();
  EXPECT_NEAR(e.U(n), n.dot(Q * n) - d.dot(n), 1e-13);
  EXPECT_NEAR(e.Velocity(n).dot(n), 0.0, 1e-15);
  EXPECT_NEAR(e.Velocity(n).dot(2.0 * Q * n - d), 0.0, 1e-13);
  EXPECT_DOUBLE_EQ(e.SigmaRate(0.25), -2.0 / 10.0 * 0.25);
}

TEST(Energy, BadCoefficientsAreInputErrors) {
  EnergyCoefficients c;
  c.unbalance_direction = Eigen::Vector3d::Zero();
  EXPECT_THROW(MakeEnergy(c), InputError);
  for (double bad : {NAN, INFINITY, -INFINITY}) {
    EnergyCoefficients k;
    k.kinetic_moment = bad;
    EXPECT_THROW(MakeEnergy(k), InputError);
    EnergyCoefficients g;
    g.gravity_moment = bad;
    EXPECT_THROW(MakeEnergy(g), InputError);
    EnergyCoefficients s;
    s.suspension_term = bad;
    EXPECT_THROW(MakeEnergy(s), InputError);
    EnergyCoefficients d;
    d.unbalance_direction = {0.0, bad, 1.0};
    EXPECT_THROW(MakeEnergy(d), InputError);
  }
  EnergyCoefficients negative;
  negative.inertia = {1.0, -1.0, 1.0};
  EXPECT_THROW(MakeEnergy(negative), InputError);
  EnergyCoefficients zero_L;
  zero_L.kinetic_moment = 0.0;
  EXPECT_THROW(MakeEnergy(zero_L), InputError);
  EnergyCoefficients overflow;
  overflow.kinetic_moment = 1e200;
  EXPECT_THROW(MakeEnergy(overflow), InputError);
}

TEST(Energy, FromSceneUsesTheModelOrTheOverrides) {
  Scene scene;  // Ω = 50 rad/s, ρ = 60°
  scene.spin.omega = 50.0;
  const EnergyCoefficients model = EnergyCoefficientsFromScene(scene);
  EXPECT_DOUBLE_EQ(model.kinetic_moment, scene.rotor.mean_inertia * 50.0);
  EXPECT_DOUBLE_EQ(model.gravity_moment,
                   scene.rotor.mass * scene.rotor.gravity * scene.rotor.unbalance);
  EXPECT_NEAR(model.cos_rho, 0.5, 1e-15);
  const double e = scene.rotor.unbalance;
  const double re_n1 =
      Suspension(scene.suspension, scene.rotor.mass).N(50.0, scene.spin.rho, 0.0).N1.real();
  EXPECT_DOUBLE_EQ(model.suspension_term, e * e * re_n1);

  scene.portrait.kinetic_moment = 10.0;
  scene.portrait.gravity_moment = 2.0;
  scene.portrait.suspension_term = 0.4;
  // With every coefficient given, Ω is not needed: "stationary" is never resolved (the default
  // suspension's regulator need not have a stable stationary speed).
  scene.spin.omega.reset();
  const Energy energy = EnergyFromScene(scene);
  EXPECT_DOUBLE_EQ(energy.L, 10.0);
  EXPECT_DOUBLE_EQ(energy.gravity_moment, 2.0);
  EXPECT_LT((energy.b - (-2.0 * 0.5 * energy.d)).norm(), 1e-15);
}

}  // namespace
}  // namespace gyrophase
