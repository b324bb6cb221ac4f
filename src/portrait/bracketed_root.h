#pragma once
// The root of a continuous f in a bracket [lo, hi] where f changes sign, by the Illinois variant
// of regula falsi safeguarded by bisection, to the resolution of τ relative to the bracket
// itself (1e-16 · max(|lo|, |hi|): the orbit tracer's times are in the time unit of L, which for
// a stiff scene is ~1e-14 s per orbit, so an absolute tolerance would stop at once).

#include <algorithm>
#include <cmath>

namespace gyrophase {

// f_lo = f(lo) and f_hi = f(hi) of opposite signs. Returns a τ in [lo, hi] with f(τ) = 0, or
// the middle of the final bracket.
template <typename F>
double BracketedRoot(const F& f, double lo, double hi, double f_lo, double f_hi) {
  const double resolution = std::max(std::abs(lo), std::abs(hi));
  for (int iteration = 0; iteration < 100 && hi - lo > 1e-16 * resolution; ++iteration) {
    double tau = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(tau > lo && tau < hi)) tau = 0.5 * (lo + hi);
    const double value = f(tau);
    if (value == 0.0) return tau;
    if ((value < 0.0) == (f_lo < 0.0)) {
      lo = tau;
      f_lo = value;
      f_hi *= 0.5;
    } else {
      hi = tau;
      f_hi = value;
      f_lo *= 0.5;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace gyrophase
