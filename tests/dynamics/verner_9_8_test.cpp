// The order conditions of Verner's 9(8) pair (dynamics/verner_9_8.h): the oracle is the
// Butcher theory of Runge–Kutta order, not the tableau's source. A method of order p has
// Σ_i b_i Φ_i(τ) = 1/γ(τ) for every rooted tree τ with at most p nodes; checked here are the
// row sums, the bushy trees (quadrature, Σ b c^k = 1/(k+1)), the trees Σ b_i a_ij c_j^k =
// 1/((k+1)(k+2)) and Σ b_i c_i a_ij c_j^k = 1/((k+1)(k+3)), and the tall tree
// Σ b a a c^k; for b up to order 9, for the embedding b̂ up to order 8, and that b̂ is
// not of order 9 (an embedding of the same order would estimate no error). A single
// misprinted digit in c, a row of a, b or b̂ breaks one of them by far more than the
// tolerance 1e-14 (a few roundings of sums of 16 terms of size ≤ 36).
#include "dynamics/verner_9_8.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gyrophase {
namespace {

using verner_9_8::kStages;
using Vector = std::array<double, kStages>;

const verner_9_8::Tableau& T() { return verner_9_8::Coefficients(); }

Vector Powers(int k) {
  Vector v{};
  for (int i = 0; i < kStages; ++i) v[i] = std::pow(T().c[i], k);
  return v;
}
Vector TimesA(const Vector& v) {  // (A v)_i = Σ_j a_ij v_j
  Vector r{};
  for (int i = 0; i < kStages; ++i)
    for (int j = 0; j < kStages; ++j) r[i] += T().a[i][j] * v[j];
  return r;
}
Vector TimesC(const Vector& v) {
  Vector r{};
  for (int i = 0; i < kStages; ++i) r[i] = T().c[i] * v[i];
  return r;
}
double Dot(const Vector& b, const Vector& v) {
  double s = 0.0;
  for (int i = 0; i < kStages; ++i) s += b[i] * v[i];
  return s;
}

constexpr double kTolerance = 1e-14;

TEST(Verner98, IsExplicitAndRowSumsAreTheNodes) {
  for (int i = 0; i < kStages; ++i) {
    double sum = 0.0;
    for (int j = 0; j < kStages; ++j) {
      if (j >= i) {
        EXPECT_EQ(T().a[i][j], 0.0) << i << " " << j;
      }
      sum += T().a[i][j];
    }
    EXPECT_NEAR(sum, T().c[i], kTolerance) << "row " << i;
  }
}

void ExpectOrder(const Vector& b, int order, const char* name) {
  for (int k = 0; k < order; ++k)  // the bushy tree with k + 1 nodes
    EXPECT_NEAR(Dot(b, Powers(k)), 1.0 / (k + 1), kTolerance) << name << " c^" << k;
  for (int k = 0; k + 2 <= order; ++k)  // b A c^k: k + 2 nodes
    EXPECT_NEAR(Dot(b, TimesA(Powers(k))), 1.0 / ((k + 1) * (k + 2)), kTolerance)
        << name << " A c^" << k;
  for (int k = 0; k + 3 <= order; ++k)  // b C A c^k: k + 3 nodes
    EXPECT_NEAR(Dot(b, TimesC(TimesA(Powers(k)))), 1.0 / ((k + 1) * (k + 3)), kTolerance)
        << name << " C A c^" << k;
  for (int k = 0; k + 3 <= order; ++k)  // b A A c^k: k + 3 nodes
    EXPECT_NEAR(Dot(b, TimesA(TimesA(Powers(k)))), 1.0 / ((k + 1) * (k + 2) * (k + 3)), kTolerance)
        << name << " A A c^" << k;
}

TEST(Verner98, SolutionHasOrderNine) { ExpectOrder(T().b, verner_9_8::kOrder, "b"); }

TEST(Verner98, EmbeddingHasOrderEightAndNotNine) {
  ExpectOrder(T().b_hat, verner_9_8::kEmbeddedOrder, "b_hat");
  EXPECT_GT(std::abs(Dot(T().b_hat, Powers(8)) - 1.0 / 9.0), 1e-6);
}

}  // namespace
}  // namespace gyrophase
