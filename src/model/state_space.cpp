#include "model/state_space.h"

#include <Eigen/LU>
#include <cmath>

#include "model/error.h"

namespace gyrophase {

StateSpace Realise(const Polynomial& numerator, const Polynomial& denominator) {
  if (denominator.IsZero()) throw InputError("state-space realisation: the denominator is zero");
  const int m = denominator.Degree();
  if (numerator.Degree() > m)
    throw InputError(
        "state-space realisation: the transfer function is improper (numerator "
        "degree " +
        std::to_string(numerator.Degree()) + " > denominator degree " + std::to_string(m) + ")");
  const double leading = denominator.Coefficient(m);
  StateSpace s;
  s.D = numerator.Coefficient(m) / leading;
  s.A = Eigen::MatrixXd::Zero(m, m);
  s.B = Eigen::VectorXd::Zero(m);
  s.C = Eigen::RowVectorXd::Zero(m);
  if (m == 0) return s;
  // a_k of the monic denominator; c_k of the strictly proper remainder G/p_m − D P̂.
  std::vector<double> a(static_cast<std::size_t>(m)), c(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    a[static_cast<std::size_t>(k)] = denominator.Coefficient(k) / leading;
    c[static_cast<std::size_t>(k)] =
        numerator.Coefficient(k) / leading - s.D * a[static_cast<std::size_t>(k)];
  }
  // s: the geometric mean of the nonzero poles' moduli, |a_j|^(1/(m−j)) for the lowest nonzero
  // a_j (the product of the m − j nonzero poles' moduli is |a_j|).
  double scale = 1.0;
  for (int j = 0; j < m; ++j)
    if (a[static_cast<std::size_t>(j)] != 0.0) {
      scale = std::pow(std::abs(a[static_cast<std::size_t>(j)]), 1.0 / (m - j));
      break;
    }
  // Companion matrix in q = p/s: last row −a_k s^(k−m); superdiagonal ones; all times s.
  for (int k = 0; k + 1 < m; ++k) s.A(k, k + 1) = scale;
  for (int k = 0; k < m; ++k) {
    const double power = std::pow(scale, k - m);
    s.A(m - 1, k) = -a[static_cast<std::size_t>(k)] * power * scale;
    s.C(k) = c[static_cast<std::size_t>(k)] * power;
  }
  s.B(m - 1) = scale;
  return s;
}

std::complex<double> FrequencyResponse(const StateSpace& system, std::complex<double> p) {
  const int m = system.Order();
  if (m == 0) return system.D;
  const Eigen::MatrixXcd M =
      p * Eigen::MatrixXcd::Identity(m, m) - system.A.cast<std::complex<double>>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(system.B.cast<std::complex<double>>());
  return (system.C.cast<std::complex<double>>() * x)(0) + system.D;
}

}  // namespace gyrophase
