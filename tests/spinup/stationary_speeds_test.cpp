// Stationary speeds of the spin-up analysis against the paper's closed forms (2.10), (2.9),
// (2.11), (2.14) (corrected, docs/model.md §2), the anisotropic cases of §4, and degeneracies.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/error.h"
#include "pipeline/scene_suspension.h"
#include "spinup/spinup_analysis.h"

namespace gyrophase {
namespace {

constexpr double kMass = 1.0;  // kg

Suspension Isotropic(const RegulatorParameters& r, double kappa = 100.0) {
  ChannelParameters c;
  c.kappa = kappa;
  c.regulator = r;
  return Suspension({c, c, c}, kMass);
}

// A simple zero of a polynomial whose coefficients carry rounding of relative 1e-16: the root
// moves by (condition number)·1e-16; these roots are well separated, so 1e-12 is generous,
// while any error in the model (a factor, a sign) moves them by O(1).
constexpr double kRootRelative = 1e-12;

TEST(StationarySpeeds, StaticT1Zero_2_10) {
  for (double tau : {0.2, 0.5})
    for (double eps : {0.02, 0.05, 0.1}) {
      RegulatorParameters r;
      r.tau = tau, r.T = 0.05, r.T1 = 0.0, r.eps = eps;
      const double omega1 = std::sqrt((tau * (1 - eps) - r.T) / (tau * tau * r.T * eps));
      const SpinUpAnalysis a = AnalyzeSpinUp(Isotropic(r), {0.3, 0.0});
      ASSERT_EQ(a.speeds.size(), 1u);
      EXPECT_NEAR(a.speeds[0].omega, omega1, kRootRelative * omega1);
      EXPECT_EQ(a.speeds[0].stability, SpeedStability::kUnstable);  // static: unstable Ω1
      ASSERT_EQ(a.bands.size(), 2u);
      EXPECT_EQ(a.bands[0].effect, TorqueEffect::kBraking);
      EXPECT_EQ(a.bands[1].effect, TorqueEffect::kSpinUp);  // above Ω1 (supercritical)
    }
}

TEST(StationarySpeeds, StaticT1EqualsT_2_10) {
  RegulatorParameters r;
  r.tau = 0.3, r.T = 0.04, r.T1 = 0.04, r.eps = 0.05;
  const double omega1 =
      std::sqrt((r.tau * (1 - r.eps) - r.eps * r.T) / (r.tau * r.tau * r.T * r.eps * r.eps));
  const SpinUpAnalysis a = AnalyzeSpinUp(Isotropic(r), {0.0, 0.0});
  ASSERT_EQ(a.speeds.size(), 1u);
  EXPECT_NEAR(a.speeds[0].omega, omega1, kRootRelative * omega1);
  EXPECT_FALSE(a.speeds[0].stable);
}

// Zeros of (2.9): 1 + b u + c u² = 0 in u = Ω².
std::pair<double, double> AstaticZeros(const RegulatorParameters& r) {
  const double tau = r.tau, T = r.T, eps = r.eps, T3 = r.T3;
  const double b = (1 - eps) * (tau * T * eps - tau * T3) + (tau * tau + T * T3) * eps;
  const double c = tau * tau * T3 * T * eps * eps;
  const double s = std::sqrt(b * b - 4 * c);
  return {std::sqrt((-b - s) / (2 * c)), std::sqrt((-b + s) / (2 * c))};
}

TEST(StationarySpeeds, AstaticT1EqualsT_2_9_TwoZerosStableBelow) {
  RegulatorParameters r;
  r.kind = RegulatorKind::kAstatic;
  r.tau = 0.2, r.T = 0.05, r.T1 = 0.05, r.eps = 0.05, r.T3 = 5.0;
  const auto [omega0, omega1] = AstaticZeros(r);
  const SpinUpAnalysis a = AnalyzeSpinUp(Isotropic(r), {1.0, 0.5});
  ASSERT_EQ(a.speeds.size(), 2u);
  // Ω0 comes from a difference of nearly equal terms of the quadratic's closed form (its
  // roots are 3 decades apart), so the closed form itself loses ~3 digits: 1e-10.
  EXPECT_NEAR(a.speeds[0].omega, omega0, 1e-10 * omega0);
  EXPECT_NEAR(a.speeds[1].omega, omega1, kRootRelative * omega1);
  EXPECT_EQ(a.speeds[0].stability, SpeedStability::kStable);    // Ω0: stable, too small
  EXPECT_EQ(a.speeds[1].stability, SpeedStability::kUnstable);  // Ω1: unstable
}

TEST(StationarySpeeds, Approximation_2_11_ImprovesLikeOneOverT3) {
  // (2.11) Ω0² ≈ [T3(τ − ετ − εT)]⁻¹ neglects terms of relative order τ/T3 and T/T3: its
  // relative error must fall tenfold when T3 grows tenfold (asymptotically, within 20 %).
  std::vector<double> errors;
  for (double T3 : {20.0, 200.0, 2000.0}) {
    RegulatorParameters r;
    r.kind = RegulatorKind::kAstatic;
    r.tau = 0.2, r.T = 0.05, r.T1 = 0.05, r.eps = 0.05, r.T3 = T3;
    const SpinUpAnalysis a = AnalyzeSpinUp(Isotropic(r), {0.0, 0.0});
    ASSERT_GE(a.speeds.size(), 1u);
    const double approx = 1.0 / std::sqrt(T3 * (r.tau - r.eps * r.tau - r.eps * r.T));
    errors.push_back(std::abs(a.speeds[0].omega - approx) / a.speeds[0].omega);
  }
  EXPECT_LT(errors[0], 0.05);
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_GT(errors[i - 1] / errors[i], 8.0);
    EXPECT_LT(errors[i - 1] / errors[i], 12.0);
  }
}

TEST(StationarySpeeds, FilterSpeedNearTuningWithCorrectedDelta_2_14) {
  // Ω = (1 + Δ)/T4 with Δ = +Q⁻² Im PḠ/(2 n0 |G|²) is first order in Q⁻²; the neglected
  // terms are O(Q⁻⁴): doubling Q must cut the error ~16-fold (within a factor 1.5), and the
  // printed sign of Δ (−) would give an error of 2Δ, i.e. O(Q⁻²).
  std::vector<double> errors;
  for (double Q : {10.0, 20.0, 40.0}) {
    RegulatorParameters r;  // static, T1 = 0
    r.filter = SelectiveFilter{Q, 0.02, 0.1};
    const SpinUpAnalysis a = AnalyzeSpinUp(Isotropic(r), {1.0, 0.0});
    RegulatorParameters plain = r;
    plain.filter.reset();
    const Regulator v = MakeRegulator(plain);
    const std::complex<double> p(0.0, 1.0 / 0.02);
    const double im_pg = (v.P(p) * std::conj(v.G(p))).imag();
    const double delta = im_pg / (Q * Q * 2 * 0.1 * std::norm(v.G(p)));
    const double expected = (1 + delta) / 0.02;
    const StationarySpeed* nearest = nullptr;
    for (const auto& s : a.speeds)
      if (!nearest || std::abs(s.omega - expected) < std::abs(nearest->omega - expected))
        nearest = &s;
    ASSERT_NE(nearest, nullptr);
    EXPECT_TRUE(nearest->stable) << "the filter's speed is stable for n0 > 0";
    EXPECT_GT(nearest->slope, 0.0);
    errors.push_back(std::abs(nearest->omega - expected) * 0.02);
    EXPECT_LT(errors.back(), std::abs(delta)) << "closer than the correction itself";
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_GT(errors[i - 1] / errors[i], 16.0 / 1.5);
    EXPECT_LT(errors[i - 1] / errors[i], 16.0 * 1.5);
  }
}

TEST(StationarySpeeds, TooMuchFilterFeedbackDestabilisesTheClosedLoop) {
  RegulatorParameters r;
  r.filter = SelectiveFilter{10.0, 0.02, 0.1};
  EXPECT_TRUE(AnalyzeSpinUp(Isotropic(r), {}).closed_loop[0].stable);
  r.filter->n0 = 100.0;
  const SpinUpAnalysis a = AnalyzeSpinUp(Isotropic(r), {});
  for (const auto& c : a.closed_loop) {
    EXPECT_EQ(c.verdict, StabilityVerdict::kUnstable);
    EXPECT_GT(c.margin, 0.0);
  }
}

TEST(SpinTorque, NumeratorOverDenominatorIsImN1) {
  // Anisotropic, different dynamics per axis: the reduced polynomial form against the direct
  // complex evaluation of (1.10). Relative 1e-9: both sides are rounded evaluations of
  // degree-20 polynomials with cancellation near their zeros; points near zeros are skipped.
  std::array<ChannelParameters, 3> axes{};
  axes[1].regulator.tau = 0.3;
  axes[2].regulator.kind = RegulatorKind::kAstatic;
  axes[2].gain = 1.4;
  const Suspension s(axes, kMass);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 3.0), omega(0.5, 150.0);
  for (int i = 0; i < 200; ++i) {
    const double rho = angle(rng), sigma = 2 * angle(rng), w = omega(rng);
    const SpinTorque t = MakeSpinTorque(s, rho, sigma);
    const double direct = s.N(w, rho, sigma).N1.imag();
    const double scale = std::abs(s.N(w, rho, sigma).N1);
    if (std::abs(direct) < 1e-6 * scale) continue;
    EXPECT_NEAR(t.ImN1(w), direct, 1e-9 * std::abs(direct))
        << "ρ=" << rho << " σ=" << sigma << " Ω=" << w;
  }
}

TEST(StationarySpeeds, GainOnlyAnisotropyKeepsTheIsotropicSpeeds) {
  // §4: W_i = (1 + δ_i) W1, δ_i > −1, gives the same zeros of Im N1 for every (ρ, σ).
  RegulatorParameters r;
  r.filter = SelectiveFilter{10.0, 0.02, 0.1};
  ChannelParameters c;
  c.regulator = r;
  const SpinUpAnalysis iso = AnalyzeSpinUp(Suspension({c, c, c}, kMass), {});
  std::array<ChannelParameters, 3> axes{c, c, c};
  axes[1].gain = 1.7;
  axes[2].gain = 0.3;
  for (double rho : {0.0, 0.5, 1.2, M_PI / 2, 2.8})
    for (double sigma : {0.0, 0.9, 2.5}) {
      const SpinUpAnalysis a = AnalyzeSpinUp(Suspension(axes, kMass), {rho, sigma});
      EXPECT_FALSE(a.isotropic);
      ASSERT_EQ(a.speeds.size(), iso.speeds.size());
      for (size_t i = 0; i < a.speeds.size(); ++i) {
        EXPECT_NEAR(a.speeds[i].omega, iso.speeds[i].omega, kRootRelative * iso.speeds[i].omega);
        EXPECT_EQ(a.speeds[i].stability, iso.speeds[i].stability);
      }
    }
}

TEST(StationarySpeeds, DifferentChannelDynamicsMakeThemDependOnRhoSigma) {
  // Axis ξ3 with another lead time constant. At ρ = 0 the weights of (1.10) are (½, ½, 0):
  // only ξ1, ξ2 act, so the speed is that of their regulator alone (2.10); tilting L brings
  // ξ3 in and moves the speed.
  std::array<ChannelParameters, 3> axes{};
  axes[2].regulator.tau = 0.5;
  const Suspension s(axes, kMass);
  const RegulatorParameters& r = axes[0].regulator;
  const double omega1 = std::sqrt((r.tau * (1 - r.eps) - r.T) / (r.tau * r.tau * r.T * r.eps));
  const SpinUpAnalysis at_pole = AnalyzeSpinUp(s, {0.0, 0.0});
  ASSERT_EQ(at_pole.speeds.size(), 1u);
  EXPECT_NEAR(at_pole.speeds[0].omega, omega1, kRootRelative * omega1);
  const SpinUpAnalysis tilted = AnalyzeSpinUp(s, {1.2, 0.4});
  ASSERT_GE(tilted.speeds.size(), 1u);
  EXPECT_GT(std::abs(tilted.speeds[0].omega - omega1), 1e-3 * omega1);
}

TEST(StationarySpeeds, BandsAgreeWithTheSignOfImN1) {
  RegulatorParameters r;
  r.filter = SelectiveFilter{10.0, 0.02, 0.1};
  const Suspension s = Isotropic(r);
  const SpinUpAnalysis a = AnalyzeSpinUp(s, {1.0, 0.0});
  ASSERT_EQ(a.bands.size(), a.speeds.size() + 1);
  for (const auto& b : a.bands) {
    const double mid = std::isinf(b.to) ? 2 * b.from : 0.5 * (b.from + b.to);
    const double im = s.N(mid, 1.0, 0.0).N1.imag();
    EXPECT_EQ(b.effect, im < 0 ? TorqueEffect::kSpinUp : TorqueEffect::kBraking) << mid;
  }
}

TEST(StationarySpeeds, PassiveSuspensionHasNoSpinTorque) {
  RegulatorParameters r;
  r.kind = RegulatorKind::kPassive;
  const SpinUpAnalysis a = AnalyzeSpinUp(Isotropic(r), {});
  EXPECT_TRUE(a.torque_vanishes);
  EXPECT_TRUE(a.speeds.empty());
  ASSERT_EQ(a.bands.size(), 1u);
  EXPECT_EQ(a.bands[0].effect, TorqueEffect::kNone);
}

TEST(StationarySpeeds, DoubleZeroIsReportedSemiStable) {
  // A rational regulator with G = 1 and P = 1 + 16p + 8p³ + p⁵: Im P(jΩ) = Ω(Ω² − 4)², so
  // Im PḠ has an exact double zero at Ω = 2 (integer coefficients: no rounding anywhere).
  RegulatorParameters r;
  r.kind = RegulatorKind::kRational;
  r.numerator = {1.0};
  r.denominator = {1.0, 16.0, 0.0, 8.0, 0.0, 1.0};
  const SpinUpAnalysis a = AnalyzeSpinUp(Isotropic(r, 1.0), {});
  ASSERT_EQ(a.speeds.size(), 1u);
  EXPECT_EQ(a.speeds[0].omega, 2.0);
  EXPECT_EQ(a.speeds[0].multiplicity, 2);
  EXPECT_EQ(a.speeds[0].stability, SpeedStability::kSemiStable);
  EXPECT_FALSE(a.speeds[0].stable);
}

TEST(ResolveSpin, StationaryWithoutAStableSpeedListsTheSpeeds) {
  Scene scene;
  scene.spin.omega.reset();                                     // "stationary"
  for (auto& c : scene.suspension) c.regulator.filter.reset();  // static: one unstable speed
  try {
    ResolveSpinSpeed(scene);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no stable stationary speed"), std::string::npos) << msg;
    EXPECT_NE(msg.find("37.416"), std::string::npos) << msg;  // Ω1 of (2.10): sqrt(1400)
    EXPECT_NE(msg.find("unstable"), std::string::npos) << msg;
  }
  for (auto& c : scene.suspension) c.regulator.filter = SelectiveFilter{};
  EXPECT_NEAR(ResolveSpinSpeed(scene), 50.138086216228, 1e-9);
}

}  // namespace
}  // namespace gyrophase
