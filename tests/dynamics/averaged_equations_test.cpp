// The vector form of the averaged equations (dynamics/averaged_equations.h) against the
// lines of docs/model.md §3 written with N1, N2, N3 of model/suspension.h.

#include "dynamics/averaged_equations.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "test_scenes.h"

namespace gyrophase {
namespace {

// A per-axis suspension: every channel different (filter, gain, lead stage, integrator).
Scene AnisotropicScene() {
  Scene scene = testing::DefaultScene();
  scene.rotor.unbalance = 0.03;  // m
  scene.suspension[0].gain = 1.2;
  scene.suspension[1] = testing::StaticChannel();
  scene.suspension[1].regulator.T1 = 0.02;  // s
  scene.suspension[1].gain = 0.8;
  scene.suspension[2] = testing::StaticChannel();
  scene.suspension[2].regulator.kind = RegulatorKind::kAstatic;
  return scene;
}

struct Case {
  double omega, rho, sigma;
  Eigen::Vector3d n;
};

std::vector<Case> RandomCases(int count) {
  std::mt19937 rng(20260101);
  std::uniform_real_distribution<double> omega(20.0, 80.0), rho(0.05, 3.09), sigma(-3.1, 3.1),
      c(-1.0, 1.0);
  std::vector<Case> cases;
  for (int i = 0; i < count; ++i)
    cases.push_back(
        {omega(rng), rho(rng), sigma(rng), Eigen::Vector3d(c(rng), c(rng), c(rng)).normalized()});
  return cases;
}

// K' from the (L', ρ', σ') lines: K' = L' l + (Lρ') e_ρ + sinρ (Lσ') e_σ.
Eigen::Vector3d KDotFromLines(const AveragedEquations& eq, const Case& c) {
  const RotorParameters& r = eq.Rotor();
  const InertialCoefficients N = eq.SuspensionModel().N(c.omega, c.rho, c.sigma);
  const double h = c.n.dot(r.unbalance_direction), e2 = r.unbalance * r.unbalance;
  const double sr = std::sin(c.rho), cr = std::cos(c.rho), s2s = std::sin(2.0 * c.sigma);
  const double L_dot = -e2 * (1.0 - h * h) * N.N1.imag();
  const double L_rho_dot =
      0.5 * e2 * (1.0 - h * h) * sr * (cr * N.N2.imag() - 0.5 * s2s * N.N3.real());
  const double L_sigma_dot =
      -eq.GravityMoment() * h +
      0.5 * e2 * (1.0 - h * h) * (cr * N.N2.real() + 0.5 * s2s * N.N3.imag());
  const Eigen::Vector3d l(sr * std::cos(c.sigma), sr * std::sin(c.sigma), cr);
  const Eigen::Vector3d e_rho(cr * std::cos(c.sigma), cr * std::sin(c.sigma), -sr);
  const Eigen::Vector3d e_sigma(-std::sin(c.sigma), std::cos(c.sigma), 0.0);
  return L_dot * l + L_rho_dot * e_rho + sr * L_sigma_dot * e_sigma;
}

AveragedState StateOf(const AveragedEquations& eq, const Case& c) {
  const double L = eq.Rotor().mean_inertia * c.omega;
  AveragedState s;
  s.K = L * Eigen::Vector3d(std::sin(c.rho) * std::cos(c.sigma),
                            std::sin(c.rho) * std::sin(c.sigma), std::cos(c.rho));
  s.n = c.n;
  return s;
}

TEST(AveragedEquations, VectorFormEqualsTheLinesOfPhysicsSection3) {
  const Scene scene = AnisotropicScene();
  const AveragedEquations eq(scene.rotor, MakeSuspension(scene));
  ASSERT_FALSE(eq.SuspensionModel().IsIsotropic());
  // The two forms differ by rounding only: a few dozen operations on terms of size
  // e²|W| (~0.1 N·m) and Mge (~0.3 N·m).
  const double kRoundoff = 1e-13;  // N·m
  for (const Case& c : RandomCases(200)) {
    const Eigen::Vector3d expected = KDotFromLines(eq, c);
    const Eigen::Vector3d actual = eq.Rates(StateOf(eq, c)).K_dot;
    EXPECT_LT((actual - expected).norm(), kRoundoff * std::max(1.0, expected.norm()))
        << "Ω = " << c.omega << ", ρ = " << c.rho << ", σ = " << c.sigma;
  }
}

TEST(AveragedEquations, N1IsTheModelsN1) {
  const Scene scene = AnisotropicScene();
  const AveragedEquations eq(scene.rotor, MakeSuspension(scene));
  for (const Case& c : RandomCases(50)) {
    const std::complex<double> model = eq.SuspensionModel().N(c.omega, c.rho, c.sigma).N1;
    const AveragedState s = StateOf(eq, c);
    const double kRoundoff = 1e-13;  // relative, same sums in another order
    EXPECT_LT(std::abs(eq.Observe(s).N1 - model), kRoundoff * std::abs(model));
    EXPECT_LT(std::abs(eq.Rates(s).N1 - model), kRoundoff * std::abs(model));
  }
}

TEST(AveragedEquations, BodyRateIsTangentAndFollowsTheGradientOfU2) {
  const Scene scene = AnisotropicScene();
  const AveragedEquations eq(scene.rotor, MakeSuspension(scene));
  const double e2 = scene.rotor.unbalance * scene.rotor.unbalance;
  for (const Case& c : RandomCases(50)) {
    const AveragedState s = StateOf(eq, c);
    const AveragedRates r = eq.Rates(s);
    const AveragedObservables o = eq.Observe(s);
    // ∇U2 by central differences of the portrait's U2 (portrait/energy.h), independent of
    // the gradient in Rates(). Off the sphere Energy::U differs from nᵀQn + bᵀn by a multiple
    // of 1 − |n|², whose gradient ∥ n drops out of n × ∇U2. U2 is quadratic in n, so central
    // differences are exact up to rounding, ε|U2|/δ ~ 1e-14 L².
    const Energy energy = MakeEnergy(eq.FrozenEnergy(s));
    const double kStep = 0.1;
    Eigen::Vector3d grad;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d dn = Eigen::Vector3d::Zero();
      dn[i] = kStep;
      grad[i] = (energy.U(c.n + dn) - energy.U(c.n - dn)) / (2.0 * kStep);
    }
    const Eigen::Vector3d& d = eq.Rotor().unbalance_direction;
    const Eigen::Vector3d expected =
        c.n.cross(grad) / o.L + (e2 * o.N1.imag() / o.L) * o.h * (d - o.h * c.n);
    const double kDifferenceError = 1e-10;  // relative to |n'| (~1e-3 of L|J⁻¹|)
    EXPECT_LT((r.n_dot - expected).norm(), kDifferenceError * r.n_dot.norm());
    EXPECT_LT(std::abs(r.n_dot.dot(c.n)), 1e-14 * r.n_dot.norm());  // tangent, to rounding
  }
}

TEST(AveragedEquations, FilterSpinsUpBelowAndBrakesAboveItsStableSpeed) {
  const Scene scene = testing::DefaultScene();
  const AveragedEquations eq(scene.rotor, MakeSuspension(scene));
  const double L_dot_below = eq.Rates(testing::StateAt(scene, 45.0))
                                 .K_dot.dot(testing::StateAt(scene, 45.0).K.normalized());
  const double L_dot_above = eq.Rates(testing::StateAt(scene, 55.0))
                                 .K_dot.dot(testing::StateAt(scene, 55.0).K.normalized());
  EXPECT_GT(L_dot_below, 0.0);
  EXPECT_LT(L_dot_above, 0.0);
}

TEST(AveragedEquations, RejectsARotorItCannotTake) {
  Scene scene = testing::DefaultScene();
  scene.rotor.mean_inertia = 0.0;
  EXPECT_THROW(AveragedEquations(scene.rotor, MakeSuspension(scene)), InputError);
}

}  // namespace
}  // namespace gyrophase
