#include "model/real_roots.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gyrophase {
namespace {

Polynomial FromRoots(const std::vector<double>& roots) {
  Polynomial p({1.0});
  for (double r : roots) p = p * Polynomial({-r, 1.0});
  return p;
}

TEST(RealRoots, FindsEveryRootWithMultiplicityAndSigns) {
  // (x + 3)(x − 0.5)²(x − 2) (x² + 1): roots −3, 0.5 (double), 2; the complex pair is ignored.
  const Polynomial p = FromRoots({-3.0, 0.5, 0.5, 2.0}) * Polynomial({1.0, 0.0, 1.0});
  const RealRootIsolation iso = IsolateRealRoots(p);
  ASSERT_EQ(iso.roots.size(), 3u);
  EXPECT_EQ(iso.roots[0].value, -3.0);  // exact rationals come back exactly
  EXPECT_EQ(iso.roots[1].value, 0.5);
  EXPECT_EQ(iso.roots[1].multiplicity, 2);
  EXPECT_EQ(iso.roots[2].value, 2.0);
  EXPECT_EQ(iso.interval_signs, (std::vector<int>{1, -1, -1, 1}));
}

TEST(RealRoots, IrrationalRootsToFullDoublePrecision) {
  // x² − 2 and x³ − 3: the roots are the correctly rounded sqrt(2), −sqrt(2) and cbrt(3)
  // (isolating intervals of relative width 2^-64, then rounded: at most 1 ulp off).
  const auto a = IsolateRealRoots(Polynomial({-2.0, 0.0, 1.0}));
  ASSERT_EQ(a.roots.size(), 2u);
  EXPECT_NEAR(a.roots[1].value, std::sqrt(2.0), std::ldexp(std::sqrt(2.0), -52));
  EXPECT_LE(a.roots[1].lower, std::sqrt(2.0));
  EXPECT_GE(a.roots[1].upper, std::sqrt(2.0));
  const auto b = IsolateRealRoots(Polynomial({-3.0, 0.0, 0.0, 1.0}));
  ASSERT_EQ(b.roots.size(), 1u);
  EXPECT_NEAR(b.roots[0].value, std::cbrt(3.0), std::ldexp(std::cbrt(3.0), -52));
}

TEST(RealRoots, SeparatesClusteredRootsThatAGridWouldMerge) {
  // (x − 1)((x − 1)² − δ²) = x³ − 3x² + (3 − δ²)x − (1 − δ²) with δ = 2^-25: every
  // coefficient is an exact double, the roots 1 − δ, 1, 1 + δ lie 3e-8 apart.
  const double delta = std::ldexp(1.0, -25);
  const Polynomial p({-(1.0 - delta * delta), 3.0 - delta * delta, -3.0, 1.0});
  const auto iso = IsolateRealRoots(p);
  ASSERT_EQ(iso.roots.size(), 3u);
  EXPECT_EQ(iso.roots[0].value, 1.0 - delta);
  EXPECT_EQ(iso.roots[1].value, 1.0);
  EXPECT_EQ(iso.roots[2].value, 1.0 + delta);
  EXPECT_EQ(iso.interval_signs, (std::vector<int>{-1, 1, -1, 1}));
}

TEST(RealRoots, RestrictedToAnOpenInterval) {
  const auto iso = IsolateRealRoots(FromRoots({-1.0, 0.0, 1.0, 2.0}), 0.0, 1.5);
  ASSERT_EQ(iso.roots.size(), 1u);  // the endpoints' own roots (0) are excluded
  EXPECT_EQ(iso.roots[0].value, 1.0);
  // (x + 1)x(x − 1)(x − 2) is positive on (0, 1) and negative on (1, 1.5).
  EXPECT_EQ(iso.interval_signs, (std::vector<int>{1, -1}));
}

TEST(RealRoots, WideCoefficientRangeIsConvertedExactly) {
  // 1e-30 x² − 1: roots ±1e15, coefficients 30 decades apart.
  const auto iso = IsolateRealRoots(Polynomial({-1.0, 0.0, 1e-30}));
  ASSERT_EQ(iso.roots.size(), 2u);
  EXPECT_NEAR(iso.roots[1].value, 1e15, 1.0);  // 1e15 · 2^-50: a few ulps of the true root
}

TEST(RealRoots, RejectsTheZeroPolynomialAndNonFiniteCoefficients) {
  EXPECT_THROW(IsolateRealRoots(Polynomial()), std::invalid_argument);
  EXPECT_THROW(IsolateRealRoots(Polynomial({1.0, NAN})), std::invalid_argument);
}

}  // namespace
}  // namespace gyrophase
