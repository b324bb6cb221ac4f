#pragma once
// Routh–Hurwitz: every root of a real polynomial in the open left half-plane iff the first
// column of its Routh array has one sign — a stability oracle independent of the eigenvalues
// the code under test computes (model/stability.h).

#include <cstddef>
#include <vector>

namespace gyrophase::testing {

// `ascending`: coefficients a0, a1, ..., an (an != 0).
inline bool RouthHurwitzStable(const std::vector<double>& ascending) {
  const size_t n = ascending.size() - 1;
  std::vector<std::vector<double>> rows(n + 1);
  for (size_t i = 0; i <= n; ++i) rows[i % 2].push_back(ascending[n - i]);
  const double sign = ascending[n] > 0 ? 1.0 : -1.0;
  for (size_t r = 2; r <= n; ++r) {
    const auto &a = rows[r - 2], &b = rows[r - 1];
    if (b.empty() || b[0] == 0.0) return false;
    for (size_t j = 0; j + 1 < a.size(); ++j)
      rows[r].push_back((b[0] * a[j + 1] - a[0] * (j + 1 < b.size() ? b[j + 1] : 0.0)) / b[0]);
  }
  for (size_t r = 0; r <= n; ++r)
    if (rows[r].empty() || sign * rows[r][0] <= 0) return false;
  return true;
}

// The coefficients of q(s) = p(s + shift): all roots of p have Re < shift iff q is stable.
inline std::vector<double> Shifted(std::vector<double> ascending, double shift) {
  // Repeated synthetic division (Taylor shift): q_k = p^(k)(shift) / k!.
  const size_t n = ascending.size() - 1;
  for (size_t k = 0; k < n; ++k)
    for (size_t i = n - 1; i + 1 > k; --i) ascending[i] += shift * ascending[i + 1];
  return ascending;
}

}  // namespace gyrophase::testing
