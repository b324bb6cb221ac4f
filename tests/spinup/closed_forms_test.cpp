// The general implementation of Im PḠ (regulator polynomials evaluated at jΩ) against the
// paper's closed forms (2.5)–(2.9), corrected as in docs/model.md §2 — formulas restated here,
// independently of src/spinup/closed_forms.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "model/regulator.h"

namespace gyrophase {
namespace {

double ImPGbar(const RegulatorParameters& r, double omega) {
  const Regulator v = MakeRegulator(r);
  const std::complex<double> p(0.0, omega);
  return (v.P(p) * std::conj(v.G(p))).imag();
}

struct Terms {
  double value = 0.0, scale = 0.0;  // the sum, and the sum of |terms| (for the tolerance)
  void Add(double t) {
    value += t;
    scale += std::abs(t);
  }
};

// Rounding of a sum of O(10) products of O(10) factors: a relative 1e-13 of the sum of the
// magnitudes of the terms covers it with a wide margin, and a wrong sign or a swapped time
// constant changes the value by O(scale).
constexpr double kRelative = 1e-13;

class ImPGGrid : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(ImPGGrid, StaticGeneral_2_5) {
  const auto [tau, T, eps] = GetParam();
  for (double T1 : {0.01, 0.03, 0.3})
    for (double w : {0.5, 7.0, 33.0, 120.0}) {
      RegulatorParameters r;
      r.tau = tau, r.T = T, r.T1 = T1, r.eps = eps;
      Terms f;
      f.Add(w * (T - (T1 + tau) * (1 - eps)));
      f.Add(-std::pow(w, 3) * tau * T1 * (T + eps * (tau + T1 - T)) * (1 - eps));
      f.Add(std::pow(w, 3) * eps * T * (tau * tau + T1 * T1));
      f.Add(std::pow(w, 5) * tau * tau * T1 * T1 * T * eps * eps);
      EXPECT_NEAR(ImPGbar(r, w), f.value, kRelative * f.scale) << "T1=" << T1 << " Ω=" << w;
    }
}

TEST_P(ImPGGrid, StaticT1EqualsT_2_6_WithTheRestoredFactor) {
  const auto [tau, T, eps] = GetParam();
  for (double w : {0.5, 7.0, 33.0, 120.0}) {
    RegulatorParameters r;
    r.tau = tau, r.T = T, r.T1 = T, r.eps = eps;
    Terms f;
    const double factor = w * (1 + T * T * w * w);
    f.Add(factor * (eps * (tau + T) - tau));
    f.Add(factor * w * w * eps * eps * tau * tau * T);
    EXPECT_NEAR(ImPGbar(r, w), f.value, kRelative * f.scale) << "Ω=" << w;
  }
}

TEST_P(ImPGGrid, StaticT1Zero_2_7) {
  const auto [tau, T, eps] = GetParam();
  for (double w : {0.5, 7.0, 33.0, 120.0}) {
    RegulatorParameters r;
    r.tau = tau, r.T = T, r.T1 = 0.0, r.eps = eps;
    Terms f;
    f.Add(w * (T + eps * tau - tau));
    f.Add(std::pow(w, 3) * tau * tau * T * eps);
    EXPECT_NEAR(ImPGbar(r, w), f.value, kRelative * f.scale) << "Ω=" << w;
  }
}

TEST_P(ImPGGrid, AstaticGeneral_2_8_WithTheCorrectedTerm) {
  const auto [tau, T, eps] = GetParam();
  for (double T1 : {0.01, 0.03, 0.3})
    for (double T3 : {0.8, 5.0, 40.0})
      for (double w : {0.5, 7.0, 33.0, 120.0}) {
        RegulatorParameters r;
        r.kind = RegulatorKind::kAstatic;
        r.tau = tau, r.T = T, r.T1 = T1, r.eps = eps, r.T3 = T3;
        const double w2 = w * w, w4 = w2 * w2, w6 = w4 * w2, e1 = 1 - eps;
        Terms f;
        f.Add(w * T3);
        for (double t : {T * T3, (tau * tau + T1 * T1) * eps, -tau * T1 * e1 * e1,
                         e1 * (T * T1 - T1 * T3 + tau * T - tau * T3)})
          f.Add(w * T3 * w2 * t);
        for (double t : {tau * T1 * T3 * T * e1 * e1, -eps * T3 * T * (T1 * T1 + tau * tau),
                         -eps * eps * tau * tau * T1 * T1,
                         eps * tau * T1 * e1 * (tau + T1) * (T3 - T)})  // corrected (errata 3)
          f.Add(-w * T3 * w4 * t);
        f.Add(w * T3 * w6 * tau * tau * T1 * T1 * T3 * T * eps * eps);
        EXPECT_NEAR(ImPGbar(r, w), f.value, kRelative * f.scale)
            << "T1=" << T1 << " T3=" << T3 << " Ω=" << w;
      }
}

TEST_P(ImPGGrid, AstaticT1EqualsT_2_9_WithTheRestoredFactor) {
  const auto [tau, T, eps] = GetParam();
  for (double T3 : {0.8, 5.0, 40.0})
    for (double w : {0.5, 7.0, 33.0, 120.0}) {
      RegulatorParameters r;
      r.kind = RegulatorKind::kAstatic;
      r.tau = tau, r.T = T, r.T1 = T, r.eps = eps, r.T3 = T3;
      const double factor = w * T3 * (1 + T * T * w * w);
      Terms f;
      f.Add(factor);
      f.Add(factor * w * w * ((1 - eps) * (tau * T * eps - tau * T3) + (tau * tau + T * T3) * eps));
      f.Add(factor * std::pow(w, 4) * tau * tau * T3 * T * eps * eps);
      EXPECT_NEAR(ImPGbar(r, w), f.value, kRelative * f.scale) << "T3=" << T3 << " Ω=" << w;
    }
}

INSTANTIATE_TEST_SUITE_P(Regulators, ImPGGrid,
                         ::testing::Combine(::testing::Values(0.05, 0.2, 1.0),     // τ, s
                                            ::testing::Values(0.01, 0.05),         // T, s
                                            ::testing::Values(0.02, 0.05, 0.3)));  // ε

}  // namespace
}  // namespace gyrophase
