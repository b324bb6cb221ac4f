#include "model/channel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/error.h"
#include "model/regulator.h"
#include "model/stability.h"
#include "model/suspension.h"
#include "routh_hurwitz.h"

namespace gyrophase {
namespace {

using cd = std::complex<double>;

TEST(Regulator, StaticRegulatorMatchesItsDefinition) {
  RegulatorParameters r;  // static, τ = 0.2, T = 0.05, T1 = 0, ε = 0.05
  r.T1 = 0.03;
  const Regulator v = MakeRegulator(r);
  for (cd p : {cd(0.0, 3.0), cd(-1.0, 7.0), cd(2.0, -0.5)}) {
    const cd direct = (1.0 + r.tau * p) * (1.0 + r.T1 * p) /
                      ((1.0 + r.eps * r.tau * p) * (1.0 + r.eps * r.T1 * p) * (1.0 + r.T * p));
    EXPECT_LT(std::abs(v.G(p) / v.P(p) - direct), 1e-14 * std::abs(direct));  // a few ulps
  }
}

TEST(Regulator, FilterFollowsPaper212) {
  RegulatorParameters r;
  r.filter = SelectiveFilter{10.0, 0.02, 0.1};
  RegulatorParameters plain = r;
  plain.filter.reset();
  const Regulator v = MakeRegulator(r), v0 = MakeRegulator(plain);
  for (cd p : {cd(0.0, 50.0), cd(-3.0, 20.0)}) {
    const cd phi = p * 0.02 / (1.0 + p * 0.02 / 10.0 + p * p * 0.02 * 0.02);  // Φ1/Φ2
    const cd g = v0.G(p) / v0.P(p);
    const cd direct = g / (1.0 + 0.1 * g * phi);  // v0 = GΦ2/(PΦ2 + n0GΦ1) = v/(1 + n0 v Φ1/Φ2)
    EXPECT_LT(std::abs(v.G(p) / v.P(p) - direct), 1e-13 * std::abs(direct));
  }
}

TEST(Regulator, RejectsImproperRational) {
  RegulatorParameters r;
  r.kind = RegulatorKind::kRational;
  r.numerator = {1.0, 1.0, 1.0};
  r.denominator = {1.0, 1.0};
  EXPECT_THROW(MakeRegulator(r), InputError);
}

TEST(Channel, ClosedLoopIsP2VOverP2PlusVOverM) {
  ChannelParameters c;
  c.regulator.kind = RegulatorKind::kAstatic;
  c.k0 = 2.5;
  const double mass = 0.7;
  const Channel ch(c, mass);
  for (cd p : {cd(0.0, 12.0), cd(-0.4, 3.0)}) {
    const cd v = ch.V(p);
    const cd direct = p * p * v / (p * p + v / mass);  // paper (1.4)
    EXPECT_LT(std::abs(ch.W(p) - direct), 1e-13 * std::abs(direct));
  }
}

TEST(Channel, WOnTheImaginaryAxisIsWAtJOmega) {
  // W(Ω) (four real Horner chains, one reciprocal of |D|², Smith's division for huge |D|)
  // against the complex evaluation W(p) at p = jΩ (complex Horner and the library's complex
  // division), for the passive, static and astatic regulators and one with the selective
  // filter (degree 8), a gain, and speeds from near zero to far above the filter, up to
  // Ω = 1e30 where |D(jΩ)|² would be 1e480 (Smith's branch; from about Ω = 1e19 on).
  // Tolerance 1e-14 relative: both are ratios of Horner sums of at most 9 terms, each good to a
  // few ulp of its largest term, and these polynomials are well conditioned on the axis.
  for (int variant = 0; variant < 4; ++variant) {
    ChannelParameters c;
    c.regulator.kind = variant == 0   ? RegulatorKind::kPassive
                       : variant == 1 ? RegulatorKind::kStatic
                                      : RegulatorKind::kAstatic;
    if (variant == 3) c.regulator.filter = SelectiveFilter{};
    c.gain = 1.3;
    const Channel ch(c, 0.7);
    for (double w : {1e-3, 0.5, 7.0, 50.0, 333.0, 1e4, 1e19, 1e30}) {
      const cd expected = ch.W(cd(0.0, w));
      const cd value = ch.W(w);
      EXPECT_TRUE(std::isfinite(value.real()) && std::isfinite(value.imag())) << w;
      EXPECT_LT(std::abs(value - expected), 1e-14 * std::abs(expected)) << variant << " " << w;
    }
  }
}

bool RouthHurwitzStable(const Polynomial& p) {
  return testing::RouthHurwitzStable(p.Coefficients());
}

TEST(ClosedLoop, StabilityAgreesWithRouthHurwitzOverAFilterSweep) {
  int unstable = 0;
  for (double n0 : {0.0, 0.05, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0}) {
    ChannelParameters c;
    c.regulator.filter = SelectiveFilter{10.0, 0.02, n0};
    const Channel ch(c, 1.0);
    const ClosedLoopStability s = AnalyzeClosedLoop(ch);
    EXPECT_EQ(s.stable, RouthHurwitzStable(ch.Characteristic())) << "n0 = " << n0;
    unstable += !s.stable;
  }
  EXPECT_GT(unstable, 0) << "a too-strong filter feedback must destabilise the loop";
}

TEST(ClosedLoop, PassiveChannelIsMarginal) {
  ChannelParameters c;
  c.regulator.kind = RegulatorKind::kPassive;
  const ClosedLoopStability s = AnalyzeClosedLoop(Channel(c, 1.0));
  EXPECT_EQ(s.verdict, StabilityVerdict::kMarginal);  // poles ±j/T0: an undamped oscillator
  EXPECT_FALSE(s.stable);
}

TEST(Suspension, N1WeightsSumToOneAndIsotropicN1IsW0) {
  std::array<ChannelParameters, 3> axes{};
  const Suspension s(axes, 1.0);
  EXPECT_TRUE(s.IsIsotropic());
  for (double rho : {0.0, 0.4, 1.3, 3.0})
    for (double sigma : {0.0, 0.7, 2.0}) {
      const auto w = N1Weights(rho, sigma);
      EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-15);
      const InertialCoefficients n = s.N(40.0, rho, sigma);
      const cd w0 = s.Axis(0).W(40.0);
      EXPECT_LT(std::abs(n.N1 - w0), 1e-14 * std::abs(w0));
      EXPECT_LT(std::abs(n.N2), 1e-14 * std::abs(w0));
      EXPECT_EQ(n.N3, cd(0.0));
    }
}

}  // namespace
}  // namespace gyrophase
