#include "model/real_roots.h"

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpz.h>
#include <gmp.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace gyrophase {
namespace {

using Kernel = CGAL::Algebraic_kernel_d_1<CGAL::Gmpz>;
using ExactPolynomial = Kernel::Polynomial_1;
using Algebraic = Kernel::Algebraic_real_1;
using Bound = Kernel::Bound;  // Gmpq

// p with every coefficient scaled by one power of two so that all are integers: the roots are
// unchanged and the conversion is exact (a double is m·2^e with a 53-bit integer m).
ExactPolynomial ToExact(const Polynomial& p) {
  const auto& c = p.Coefficients();
  int min_exponent = std::numeric_limits<int>::max();
  std::vector<std::pair<double, int>> mantissas;
  for (double x : c) {
    if (!std::isfinite(x)) throw std::invalid_argument("IsolateRealRoots: non-finite coefficient");
    int e = 0;
    const double m = std::ldexp(std::frexp(x, &e), 53);  // integral, |m| < 2^53
    mantissas.emplace_back(m, e - 53);
    if (x != 0.0) min_exponent = std::min(min_exponent, e - 53);
  }
  std::vector<CGAL::Gmpz> integers;
  mpz_t z;
  mpz_init(z);
  for (const auto& [m, e] : mantissas) {
    mpz_set_d(z, m);
    if (m != 0.0) mpz_mul_2exp(z, z, static_cast<mp_bitcnt_t>(e - min_exponent));
    integers.emplace_back(z);
  }
  mpz_clear(z);
  return ExactPolynomial(integers.begin(), integers.end());
}

int SignAt(const Kernel& kernel, const ExactPolynomial& p, const Bound& x) {
  return static_cast<int>(
      kernel.sign_at_1_object()(p, kernel.construct_algebraic_real_1_object()(x)));
}

RealRootIsolation Isolate(const Polynomial& p, const double* lo, const double* hi) {
  if (p.IsZero()) throw std::invalid_argument("IsolateRealRoots: the zero polynomial");
  const ExactPolynomial exact = ToExact(p);
  Kernel kernel;
  std::vector<std::pair<Algebraic, Kernel::Multiplicity_type>> found;
  kernel.solve_1_object()(exact, std::back_inserter(found));

  RealRootIsolation result;
  std::vector<Algebraic> kept;
  const auto approximate = kernel.approximate_relative_1_object();
  for (const auto& [root, multiplicity] : found) {
    if (lo && CGAL::compare(root, Algebraic(Bound(*lo))) != CGAL::LARGER) continue;
    if (hi && CGAL::compare(root, Algebraic(Bound(*hi))) != CGAL::SMALLER) continue;
    const std::pair<Bound, Bound> interval = approximate(root, 64);
    RealRoot r;
    r.lower = CGAL::to_interval(interval.first).first;
    r.upper = CGAL::to_interval(interval.second).second;
    r.value = CGAL::to_double((interval.first + interval.second) / 2);
    r.multiplicity = static_cast<int>(multiplicity);
    result.roots.push_back(r);
    kept.push_back(root);
  }

  // A rational strictly inside each gap, where the sign is evaluated exactly.
  const auto bound_between = kernel.bound_between_1_object();
  const Bound left =
      lo ? Bound(*lo)
         : (kept.empty() ? Bound(0) : Bound(CGAL::to_interval(kept.front()).first) - 1);
  const Bound right =
      hi ? Bound(*hi)
         : (kept.empty() ? Bound(0) : Bound(CGAL::to_interval(kept.back()).second) + 1);
  auto sign_in_gap = [&](size_t i) -> int {
    if (kept.empty()) {
      if (lo && hi) return SignAt(kernel, exact, (left + right) / 2);
      return SignAt(kernel, exact, lo ? left + 1 : (hi ? right - 1 : Bound(0)));
    }
    if (i == 0)
      return SignAt(kernel, exact, lo ? bound_between(Algebraic(left), kept.front()) : left);
    if (i == kept.size())
      return SignAt(kernel, exact, hi ? bound_between(kept.back(), Algebraic(right)) : right);
    return SignAt(kernel, exact, bound_between(kept[i - 1], kept[i]));
  };
  for (size_t i = 0; i <= kept.size(); ++i) result.interval_signs.push_back(sign_in_gap(i));
  return result;
}

}  // namespace

RealRootIsolation IsolateRealRoots(const Polynomial& p) { return Isolate(p, nullptr, nullptr); }

RealRootIsolation IsolateRealRoots(const Polynomial& p, double lo, double hi) {
  if (!(lo < hi)) throw std::invalid_argument("IsolateRealRoots: empty interval");
  return Isolate(p, &lo, &hi);
}

}  // namespace gyrophase
