#include "model/real_roots.h"

#include <CGAL/Algebraic_kernel_d_1.h>
#include <CGAL/Gmpz.h>
#include <gmp.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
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

// The exact sign of the integer polynomial p at the double x = M·2^-k (M an integer): the sign
// of 2^(k·n) p(x) = Σ c_i M^i 2^(k(n−i)), by Horner over the integers (no rational arithmetic).
class ExactSign {
 public:
  explicit ExactSign(const ExactPolynomial& p) {
    mpz_inits(sum_, term_, m_, nullptr);
    for (int i = 0; i <= p.degree(); ++i) coefficients_.push_back(p[i].mpz());
  }
  ExactSign(const ExactSign&) = delete;
  ExactSign& operator=(const ExactSign&) = delete;
  ~ExactSign() { mpz_clears(sum_, term_, m_, nullptr); }

  int operator()(double x) {
    const long k = Split(x, m_);
    return Sign(k);
  }

 private:
  // x = z / 2^k with z an integer and k >= 0; returns k.
  static long Split(double x, mpz_t z) {
    int e = 0;
    const double mantissa = std::ldexp(std::frexp(x, &e), 53);  // x = mantissa · 2^(e − 53)
    mpz_set_d(z, mantissa);
    const long k = 53 - e;
    if (k >= 0) return k;
    mpz_mul_2exp(z, z, static_cast<mp_bitcnt_t>(-k));
    return 0;
  }
  // The sign of p(m_ / 2^k).
  int Sign(long k) {
    const std::size_t n = coefficients_.size() - 1;
    mpz_set(sum_, coefficients_[n]);
    for (std::size_t i = n; i-- > 0;) {
      mpz_mul(sum_, sum_, m_);
      mpz_mul_2exp(term_, coefficients_[i], static_cast<mp_bitcnt_t>(k) * (n - i));
      mpz_add(sum_, sum_, term_);
    }
    return mpz_sgn(sum_);
  }

  std::vector<mpz_srcptr> coefficients_;
  mpz_t sum_, term_, m_;
};

// The root of odd multiplicity in [lo, hi] (exact bounds, no other root of p between them), at
// which p changes sign from `below` to −below, between adjacent doubles a < b (p's exact sign
// is `below` at a and −below at b: [a, b] isolates it). Newton in double from the midpoint
// gives a guess; exact sign tests at the guess and at galloping ulp steps from it bracket the
// root, and bisection over doubles with exact signs makes the bracket adjacent. The value is the
// one of a, b toward zero: what the rounding (mpq_get_d truncates) of CGAL's 64-bit isolating
// interval gave, up to a root within 2^-64 of a double. nullopt when that does not succeed
// inside [lo, hi] (the caller falls back to CGAL's bisection).
struct RefinedRoot {
  double value, lower, upper;
};
std::optional<RefinedRoot> RefineInDouble(const Polynomial& p, ExactSign& sign_at, const Bound& lo,
                                          const Bound& hi, int below) {
  const double dlo = CGAL::to_interval(lo).second, dhi = CGAL::to_interval(hi).first;
  if (!(dlo < dhi) || !std::isfinite(dlo) || !std::isfinite(dhi)) return std::nullopt;
  const Polynomial dp = p.Derivative();
  double x = 0.5 * (dlo + dhi);
  for (int i = 0; i < 60; ++i) {
    const double d = dp(x);
    if (d == 0.0 || !std::isfinite(d)) break;
    const double next = x - p(x) / d;
    if (!(next > dlo && next < dhi)) break;
    if (next == x) break;
    x = next;
  }
  // -1: left of the root (p has the sign `below`), +1: right of it, 0: the root itself.
  const auto side = [&](double t) {
    const int sign = sign_at(t);
    return sign == 0 ? 0 : sign == below ? -1 : +1;
  };
  // a: p has sign `below` (left of the root); b: the other side. Gallop from x.
  double a = x, b = x;
  const int sx = side(x);
  if (sx == 0) return RefinedRoot{x, x, x};
  double step = std::abs(x) * std::numeric_limits<double>::epsilon();
  if (step == 0.0) step = std::numeric_limits<double>::denorm_min();
  for (int i = 0; i < 200; ++i) {
    const double t = sx < 0 ? std::min(x + step, dhi) : std::max(x - step, dlo);
    const int st = side(t);
    if (st == 0) return RefinedRoot{t, t, t};
    if (st != sx) {
      (sx < 0 ? b : a) = t;
      break;
    }
    (sx < 0 ? a : b) = t;
    if (t == dhi || t == dlo) return std::nullopt;
    step *= 4.0;
  }
  if (a == b) return std::nullopt;
  // Bisect [a, b] in doubles with exact signs until they are adjacent.
  for (int i = 0; i < 2200 && std::nextafter(a, b) != b; ++i) {
    double m = a + 0.5 * (b - a);
    if (m <= a || m >= b) m = std::nextafter(a, b);
    const int sm = side(m);
    if (sm == 0) return RefinedRoot{m, m, m};
    (sm < 0 ? a : b) = m;
  }
  if (std::nextafter(a, b) != b) return std::nullopt;
  if (CGAL::compare(Bound(a), lo) == CGAL::SMALLER || CGAL::compare(Bound(b), hi) == CGAL::LARGER)
    return std::nullopt;
  // The one of a, b toward zero: the rounding of the 64-bit isolating interval's midpoint that
  // mpq_get_d (truncation) gives, which the results of gyrophase have always had.
  const double toward_zero = std::abs(a) < std::abs(b) ? a : b;
  return RefinedRoot{toward_zero, std::min(a, b), std::max(a, b)};
}

RealRootIsolation Isolate(const Polynomial& p, const double* lo, const double* hi) {
  if (p.IsZero()) throw std::invalid_argument("IsolateRealRoots: the zero polynomial");
  const ExactPolynomial exact = ToExact(p);
  Kernel kernel;
  std::vector<std::pair<Algebraic, Kernel::Multiplicity_type>> found;
  kernel.solve_1_object()(exact, std::back_inserter(found));
  const auto bound_between = kernel.bound_between_1_object();

  // The roots in (lo, hi), each with rationals strictly between it and its neighbours among
  // all the roots (so that p has this one root between them): its own isolating interval where
  // that is disjoint from its neighbours' (as after sorting it usually is), else bounds between.
  std::vector<Algebraic> kept;
  std::vector<Kernel::Multiplicity_type> multiplicities;
  std::vector<std::pair<Bound, Bound>> gaps;
  for (std::size_t k = 0; k < found.size(); ++k) {
    const Algebraic& root = found[k].first;
    if (lo && CGAL::compare(root, Algebraic(Bound(*lo))) != CGAL::LARGER) continue;
    if (hi && CGAL::compare(root, Algebraic(Bound(*hi))) != CGAL::SMALLER) continue;
    const bool rational = root.low() == root.high();
    const Bound left = !rational && (k == 0 || found[k - 1].first.high() < root.low()) ? root.low()
                       : k > 0 ? bound_between(found[k - 1].first, root)
                               : root.low() - 1;
    const Bound right =
        !rational && (k + 1 == found.size() || root.high() < found[k + 1].first.low()) ? root.high()
        : k + 1 < found.size() ? bound_between(root, found[k + 1].first)
                               : root.high() + 1;
    kept.push_back(root);
    multiplicities.push_back(found[k].second);
    gaps.emplace_back(left, right);
  }

  // The exact sign of p left of the first kept root (at a rational between lo and it), then
  // across each root: it changes at a root of odd multiplicity and not at one of even.
  RealRootIsolation result;
  if (kept.empty()) {
    const Bound at = lo && hi ? (Bound(*lo) + Bound(*hi)) / 2
                     : lo     ? Bound(*lo) + 1
                     : hi     ? Bound(*hi) - 1
                              : Bound(0);
    result.interval_signs.push_back(SignAt(kernel, exact, at));
    return result;
  }
  Bound first = gaps.front().first;
  if (lo && CGAL::compare(first, Bound(*lo)) != CGAL::LARGER)
    first = bound_between(Algebraic(Bound(*lo)), kept.front());
  result.interval_signs.push_back(SignAt(kernel, exact, first));
  for (std::size_t i = 0; i < kept.size(); ++i)
    result.interval_signs.push_back(multiplicities[i] % 2 == 1 ? -result.interval_signs.back()
                                                               : result.interval_signs.back());

  ExactSign sign_at(exact);
  const auto approximate = kernel.approximate_relative_1_object();
  for (std::size_t i = 0; i < kept.size(); ++i) {
    RealRoot r;
    r.multiplicity = static_cast<int>(multiplicities[i]);
    // p's sign just below the root is that of the gap on its left (no root in between).
    const int below = result.interval_signs[i];
    std::optional<RefinedRoot> nearest;
    if (below != 0 && below != result.interval_signs[i + 1])
      nearest = RefineInDouble(p, sign_at, gaps[i].first, gaps[i].second, below);
    if (nearest) {
      r.value = nearest->value;
      r.lower = nearest->lower;
      r.upper = nearest->upper;
    } else {
      const std::pair<Bound, Bound> interval = approximate(kept[i], 64);
      r.lower = CGAL::to_interval(interval.first).first;
      r.upper = CGAL::to_interval(interval.second).second;
      r.value = CGAL::to_double((interval.first + interval.second) / 2);
    }
    result.roots.push_back(r);
  }
  return result;
}

}  // namespace

RealRootIsolation IsolateRealRoots(const Polynomial& p) { return Isolate(p, nullptr, nullptr); }

RealRootIsolation IsolateRealRoots(const Polynomial& p, double lo, double hi) {
  if (!(lo < hi)) throw std::invalid_argument("IsolateRealRoots: empty interval");
  return Isolate(p, &lo, &hi);
}

void PrepareRootIsolationOnThisThread() { IsolateRealRoots(Polynomial({-2.0, 0.0, 1.0})); }

}  // namespace gyrophase
