#include "model/polynomial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>

namespace gyrophase {
namespace {

TEST(Polynomial, TrimsExactLeadingZerosAndReportsDegree) {
  EXPECT_EQ(Polynomial({1.0, 2.0, 0.0, 0.0}).Degree(), 1);
  EXPECT_EQ(Polynomial().Degree(), -1);
  EXPECT_TRUE(Polynomial({0.0, 0.0}).IsZero());
}

TEST(Polynomial, ArithmeticMatchesHandExpansion) {
  const Polynomial a({1.0, 2.0});        // 1 + 2x
  const Polynomial b({-1.0, 0.0, 3.0});  // -1 + 3x²
  EXPECT_EQ(a * b, Polynomial({-1.0, -2.0, 3.0, 6.0}));
  EXPECT_EQ(a + b, Polynomial({0.0, 2.0, 3.0}));
  EXPECT_EQ(a - a, Polynomial());
  EXPECT_EQ(b.Derivative(), Polynomial({0.0, 6.0}));
}

TEST(Polynomial, OnImaginaryAxisSplitsRealAndImaginaryParts) {
  // P(p) = 1 + 2p + 3p² + 4p³ + 5p⁴ at p = jΩ: Re = 1 − 3Ω² + 5Ω⁴, Im = 2Ω − 4Ω³.
  const Polynomial p({1.0, 2.0, 3.0, 4.0, 5.0});
  const auto [re, im] = p.OnImaginaryAxis();
  EXPECT_EQ(re, Polynomial({1.0, 0.0, -3.0, 0.0, 5.0}));
  EXPECT_EQ(im, Polynomial({0.0, 2.0, 0.0, -4.0}));
  for (double w : {0.3, 1.7, -2.5}) {
    const std::complex<double> v = p(std::complex<double>(0.0, w));
    EXPECT_DOUBLE_EQ(v.real(), re(w));
    EXPECT_DOUBLE_EQ(v.imag(), im(w));
  }
}

TEST(Polynomial, RootsOfAPolynomialBuiltFromKnownRoots) {
  // (p + 1)(p + 2)(p² + 2p + 5) p²: roots −1, −2, −1 ± 2j and a double root at 0.
  const Polynomial p = Polynomial({1.0, 1.0}) * Polynomial({2.0, 1.0}) *
                       Polynomial({5.0, 2.0, 1.0}) * Polynomial::Monomial(1.0, 2);
  auto roots = p.Roots();
  ASSERT_EQ(roots.size(), 6u);
  const std::vector<std::complex<double>> expected = {{0, 0},   {0, 0},  {-1, 2},
                                                      {-1, -2}, {-1, 0}, {-2, 0}};
  for (const auto& e : expected) {
    // Simple, well-separated roots of a degree-4 polynomial with O(1) coefficients: the
    // companion eigenvalues are accurate to a few hundred ulps.
    const auto it =
        std::find_if(roots.begin(), roots.end(), [&](auto r) { return std::abs(r - e) < 1e-12; });
    ASSERT_NE(it, roots.end()) << e;
    roots.erase(it);
  }
}

}  // namespace
}  // namespace gyrophase
