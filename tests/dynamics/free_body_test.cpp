// The free body (e = 0: no suspension torque, no gravity torque): Euler–Poinsot motion of n
// with the classical nutation period (Landau–Lifshitz §37, docs/model.md §4).

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "test_scenes.h"

namespace gyrophase {
namespace {

// The Landau–Lifshitz period for moments A < B < C, kinetic moment L and direction n.
double LandauLifshitzPeriod(Eigen::Vector3d J, double L, const Eigen::Vector3d& n) {
  const double two_E = L * L * n.dot(J.cwiseInverse().cwiseProduct(n));
  double A = J[0], B = J[1], C = J[2];
  if (L * L < two_E * B) std::swap(A, C);  // rotation about the axis of least inertia
  const double k2 = (B - A) * (two_E * C - L * L) / ((C - B) * (L * L - two_E * A));
  return 4.0 * std::comp_ellint_1(std::sqrt(k2)) *
         std::sqrt(A * B * C / ((C - B) * (L * L - two_E * A)));
}

struct FreeBodyCase {
  Eigen::Vector3d inertia;
  Eigen::Vector3d n0;
  double period;  // s, the oracle
};

std::vector<double> MeasuredPeriods(const FreeBodyCase& c, double L, IntegrationMethod method) {
  Scene scene = testing::DefaultScene();
  scene.rotor.unbalance = 0.0;
  scene.rotor.inertia = c.inertia;
  scene.rotor.mean_inertia = c.inertia.sum() / 3.0;
  scene.spin.n = c.n0;
  const SceneProblem problem = MakeSceneProblem(scene);
  SimulationOptions options;
  options.t_end = 10.5 * c.period;
  options.rtol = 1e-12;
  options.atol = 1e-14;
  options.method = method;
  options.section_normal = Eigen::Vector3d::UnitY();  // n_y = 0 upwards, once per period
  const Trajectory trajectory =
      Simulate(problem.equations, testing::StateAt(scene, L / scene.rotor.mean_inertia), options);
  std::vector<double> periods;
  double previous = 0.0;  // n0 lies on the section (n_y = 0, rising) at t = 0
  for (const SectionCrossing& crossing : trajectory.section_crossings) {
    periods.push_back(crossing.t - previous);
    previous = crossing.t;
  }
  return periods;
}

// Root location plus a global error of 1e-12-tolerance runs over ten periods (for Verner
// 9(8) the crossings are located on ARKODE's degree-5 interpolant: the same bound holds).
constexpr double kPeriodTolerance = 1e-9;  // relative

TEST(FreeBodyOracle, OraclesAreTheClassicalValues) {
  // docs/model.md §4's example, given to 12 digits.
  const Eigen::Vector3d n0(std::sin(0.5), 0.0, std::cos(0.5));
  EXPECT_NEAR(LandauLifshitzPeriod({1.0, 1.05, 1.1}, 10.0, n0), 12.57550716502, 1e-11);
}

class FreeBody : public ::testing::TestWithParam<IntegrationMethod> {};

TEST_P(FreeBody, NutationPeriodIsLandauLifshitz) {
  const double L = 10.0;  // N·m·s
  const std::vector<FreeBodyCase> cases = {
      // L² > 2EB: n circles the axis of greatest inertia.
      {{1.0, 1.05, 1.1}, {std::sin(0.5), 0.0, std::cos(0.5)}, 12.57550716502},
      // L² < 2EB: n circles the axis of least inertia.
      {{1.0, 1.05, 1.1},
       {std::cos(0.4), 0.0, std::sin(0.4)},
       LandauLifshitzPeriod({1.0, 1.05, 1.1}, L, {std::cos(0.4), 0.0, std::sin(0.4)})},
      // Axisymmetric A = B: T = 2πAC / (L (C − A) cosβ).
      {{1.0, 1.0, 1.1},
       {std::sin(0.5), 0.0, std::cos(0.5)},
       2.0 * std::numbers::pi * 1.1 / (L * 0.1 * std::cos(0.5))},
  };
  for (const FreeBodyCase& c : cases) {
    const std::vector<double> periods = MeasuredPeriods(c, L, GetParam());
    ASSERT_EQ(periods.size(), 10u) << "inertia " << c.inertia.transpose();
    double worst = 0.0;
    for (double p : periods) worst = std::max(worst, testing::RelativeError(p, c.period));
    std::cout << "[ measured ] " << ToString(GetParam()) << ", inertia " << c.inertia.transpose()
              << ": period " << periods.back() << " s vs " << c.period
              << " s, worst relative error " << worst << "\n";
    EXPECT_LT(worst, kPeriodTolerance);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, FreeBody,
                         ::testing::Values(IntegrationMethod::kAdams, IntegrationMethod::kVerner98),
                         [](const auto& method) { return std::string(ToString(method.param)); });

}  // namespace
}  // namespace gyrophase
