#include "model/validity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "routh_hurwitz.h"

namespace gyrophase {
namespace {

using cd = std::complex<double>;

// The reproduction: κ = 100 with an aggressive lead τ = 2 s on axis ξ1 only (static
// regulator, T1 = 0, T = 0.05 s, ε = 0.05; k0 = 1 N/m, M = 1 kg: T0 = 1 s).
ChannelParameters AggressiveLead() {
  ChannelParameters c;
  c.kappa = 100.0;
  c.regulator.tau = 2.0;
  return c;
}

// (1 + T0²p²)(1 + ετp)(1 + Tp) + κ(1 + τp) written out by hand (T1 = 0), ascending.
std::vector<double> StaticCharacteristic(const ChannelParameters& c, double T0) {
  const double e = c.regulator.eps, tau = c.regulator.tau, T = c.regulator.T, k = c.kappa;
  const double T02 = T0 * T0;
  return {1.0 + k, e * tau + T + k * tau, e * tau * T + T02, T02 * (e * tau + T),
          T02 * e * tau * T};
}

TEST(Validity, AnAggressiveLeadMakesItsAxisUnstableAsRouthHurwitzSays) {
  const Suspension suspension({AggressiveLead(), ChannelParameters{}, ChannelParameters{}}, 1.0);
  ValidityOptions o;
  o.omega = 50.0;
  const Validity v = AssessValidity(&suspension, o);
  ASSERT_TRUE(v.suspension_used);
  EXPECT_FALSE(v.SuspensionHolds());
  EXPECT_FALSE(v.AllOk());
  EXPECT_EQ(v.closed_loop[0].verdict, StabilityVerdict::kUnstable);
  EXPECT_EQ(v.closed_loop[1].verdict, StabilityVerdict::kStable);
  EXPECT_EQ(v.closed_loop[2].verdict, StabilityVerdict::kStable);
  // The oracle, from the hand-written characteristic polynomial.
  const std::vector<double> x = StaticCharacteristic(AggressiveLead(), 1.0);
  const std::vector<double> y = StaticCharacteristic(ChannelParameters{}, 1.0);
  EXPECT_FALSE(testing::RouthHurwitzStable(x));
  EXPECT_TRUE(testing::RouthHurwitzStable(y));
  // The margin m (largest Re of a pole): p(s + m + δ) is stable and p(s + m − δ) is not. δ is
  // far above the eigenvalues' rounding (~1e-14 of |pole| ~ 10 1/s) and far below m.
  const double m = v.closed_loop[0].margin, delta = 1e-6;
  EXPECT_GT(m, 1.0);
  EXPECT_TRUE(testing::RouthHurwitzStable(testing::Shifted(x, m + delta)));
  EXPECT_FALSE(testing::RouthHurwitzStable(testing::Shifted(x, m - delta)));
  const double my = v.closed_loop[1].margin;
  EXPECT_LT(my, 0.0);
  EXPECT_TRUE(testing::RouthHurwitzStable(testing::Shifted(y, my + delta)));
  EXPECT_FALSE(testing::RouthHurwitzStable(testing::Shifted(y, my - delta)));
}

// W(jΩ) of (2.2) for the static regulator with T1 = 0, written out by hand.
cd HandW(const ChannelParameters& c, double mass, double omega) {
  const cd p(0.0, omega);
  const double T0 = std::sqrt(mass / c.k0), e = c.regulator.eps, tau = c.regulator.tau;
  const cd P = (1.0 + e * tau * p) * (1.0 + c.regulator.T * p), G = 1.0 + tau * p;
  return c.gain * c.k0 * T0 * T0 * p * p * (P + c.kappa * G) /
         ((1.0 + T0 * T0 * p * p) * P + c.kappa * G);
}

// Every averaging check against its closed form (model/validity.h) on an isotropic static
// suspension, where N1 = W. The code evaluates W from its polynomials, the test from the
// factored (2.2): they agree to rounding, so 1e-10 relative is generous.
TEST(Validity, AveragingChecksMatchTheirClosedForms) {
  ChannelParameters c;
  c.k0 = 4.0;  // N/m, T0 = 1/√2 s with M = 2 kg
  const double M = 2.0, omega = 40.0, e = 0.005, g = 9.8;
  const Suspension suspension({c, c, c}, M);
  ValidityOptions o;
  o.inertia = {1.0, 1.02, 1.05};
  o.mean_inertia = 1.02;
  o.omega = omega;
  o.gravity_moment = M * g * e;
  o.unbalance = e;
  o.rho = 0.7;
  o.sigma = 0.3;
  const Validity v = AssessValidity(&suspension, o);
  ASSERT_EQ(v.checks.size(), 5u);
  const double L = 1.02 * omega;
  const cd W = HandW(c, M, omega);
  const double nutation = L * (1.0 - 1.0 / 1.05), precession = M * g * e / L;
  const double nu = nutation + precession + e * e * (std::abs(W.real()) + std::abs(W.imag())) / L;
  const double change =
      std::max(std::abs(HandW(c, M, omega - nu) - W), std::abs(HandW(c, M, omega + nu) - W)) /
      std::abs(W);
  const double expected[] = {0.05 / 1.02, nutation / omega, precession / omega,
                             e * e * std::abs(W.imag()) / L / omega, change};
  const AveragingQuantity order[] = {
      AveragingQuantity::kInertiaSplitting, AveragingQuantity::kNutationRate,
      AveragingQuantity::kPrecessionRate, AveragingQuantity::kSpinUpRate,
      AveragingQuantity::kSuspensionBandwidth};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(v.checks[i].quantity, order[i]);
    EXPECT_NEAR(v.checks[i].value, expected[i], 1e-10 * expected[i]) << ToString(order[i]);
    EXPECT_EQ(v.checks[i].ok, expected[i] <= v.checks[i].bound) << ToString(order[i]);
  }
  EXPECT_NEAR(*v.modulation_rate, nu, 1e-12 * nu);
  EXPECT_EQ(v.checks[0].bound, kMaxInertiaSplitting);
  EXPECT_EQ(v.checks[1].bound, kMaxSlowToSpinRatio);
  EXPECT_EQ(v.checks[4].bound, kMaxResponseChange);
  EXPECT_TRUE(v.SuspensionHolds());
}

// A check past its bound is not ok; the bound is the header's 0.1.
TEST(Validity, ACheckPastItsBoundIsNotOk) {
  ValidityOptions o;
  o.inertia = {1.0, 1.1, 1.25};  // splitting 0.25/1.1 > 0.1
  o.mean_inertia = 1.1;
  o.omega = 2.0;
  o.gravity_moment = 0.5;  // (Mge/L)/Ω = 0.5/(2.2·2) = 0.114 > 0.1
  const Validity v = AssessValidity(nullptr, o);
  EXPECT_FALSE(v.suspension_used);
  EXPECT_TRUE(v.SuspensionHolds());
  ASSERT_EQ(v.checks.size(), 3u);  // no suspension: no spin-up and no bandwidth check
  EXPECT_FALSE(v.checks[0].ok);
  EXPECT_NEAR(v.checks[2].value, 0.5 / 2.2 / 2.0, 1e-15);
  EXPECT_FALSE(v.checks[2].ok);
  EXPECT_FALSE(v.AllOk());
}

// Without a spin speed only the closed loop is assessed; a passive axis is marginal: it holds
// the rotor (no refusal) but is not "all ok".
TEST(Validity, WithoutASpinOnlyTheClosedLoop) {
  ChannelParameters passive;
  passive.regulator.kind = RegulatorKind::kPassive;
  const Suspension suspension({passive, ChannelParameters{}, ChannelParameters{}}, 1.0);
  const Validity v = AssessValidity(&suspension, ValidityOptions{});
  EXPECT_TRUE(v.checks.empty());
  EXPECT_FALSE(v.omega.has_value());
  EXPECT_EQ(v.closed_loop[0].verdict, StabilityVerdict::kMarginal);
  EXPECT_TRUE(v.SuspensionHolds());
  EXPECT_FALSE(v.AllOk());
}

}  // namespace
}  // namespace gyrophase
