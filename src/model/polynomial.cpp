#include "model/polynomial.h"

#include <Eigen/Dense>
#include <algorithm>

namespace gyrophase {

Polynomial::Polynomial(std::vector<double> ascending) : coefficients_(std::move(ascending)) {
  Trim();
}

Polynomial Polynomial::Monomial(double coefficient, int power) {
  std::vector<double> c(static_cast<size_t>(power) + 1, 0.0);
  c.back() = coefficient;
  return Polynomial(std::move(c));
}

void Polynomial::Trim() {
  while (!coefficients_.empty() && coefficients_.back() == 0.0) coefficients_.pop_back();
}

double Polynomial::Coefficient(int power) const {
  return power >= 0 && power <= Degree() ? coefficients_[static_cast<size_t>(power)] : 0.0;
}

double Polynomial::operator()(double x) const {
  double r = 0.0;
  for (auto it = coefficients_.rbegin(); it != coefficients_.rend(); ++it) r = r * x + *it;
  return r;
}

std::complex<double> Polynomial::operator()(std::complex<double> z) const {
  std::complex<double> r = 0.0;
  for (auto it = coefficients_.rbegin(); it != coefficients_.rend(); ++it) r = r * z + *it;
  return r;
}

Polynomial Polynomial::Derivative() const {
  std::vector<double> d;
  for (size_t k = 1; k < coefficients_.size(); ++k)
    d.push_back(static_cast<double>(k) * coefficients_[k]);
  return Polynomial(std::move(d));
}

std::pair<Polynomial, Polynomial> Polynomial::OnImaginaryAxis() const {
  // (jΩ)^k = j^k Ω^k with j^k cycling 1, j, -1, -j.
  std::vector<double> re(coefficients_.size(), 0.0), im(coefficients_.size(), 0.0);
  for (size_t k = 0; k < coefficients_.size(); ++k) {
    const double c = coefficients_[k];
    switch (k % 4) {
      case 0:
        re[k] = c;
        break;
      case 1:
        im[k] = c;
        break;
      case 2:
        re[k] = -c;
        break;
      default:
        im[k] = -c;
        break;
    }
  }
  return {Polynomial(std::move(re)), Polynomial(std::move(im))};
}

std::pair<int, Polynomial> Polynomial::FactorOutOrigin() const {
  size_t k = 0;
  while (k < coefficients_.size() && coefficients_[k] == 0.0) ++k;
  return {static_cast<int>(k),
          Polynomial(std::vector<double>(coefficients_.begin() + static_cast<long>(k),
                                         coefficients_.end()))};
}

std::vector<std::complex<double>> Polynomial::Roots() const {
  const auto [zeros, rest] = FactorOutOrigin();
  std::vector<std::complex<double>> roots(static_cast<size_t>(zeros), 0.0);
  const int n = rest.Degree();
  if (n < 1) return roots;
  // Companion matrix of the monic polynomial; Eigen balances before the QR iteration.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  const double lead = rest.coefficients_.back();
  for (int i = 0; i < n; ++i)
    companion(0, i) = -rest.coefficients_[static_cast<size_t>(n - 1 - i)] / lead;
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  const Eigen::VectorXcd eig = companion.eigenvalues();
  for (int i = 0; i < n; ++i) roots.push_back(eig[i]);
  std::sort(roots.begin(), roots.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return roots;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
  std::vector<double> c(std::max(a.coefficients_.size(), b.coefficients_.size()), 0.0);
  for (size_t k = 0; k < c.size(); ++k)
    c[k] = a.Coefficient(static_cast<int>(k)) + b.Coefficient(static_cast<int>(k));
  return Polynomial(std::move(c));
}

Polynomial operator-(const Polynomial& a, const Polynomial& b) { return a + (-1.0) * b; }

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  if (a.IsZero() || b.IsZero()) return {};
  std::vector<double> c(a.coefficients_.size() + b.coefficients_.size() - 1, 0.0);
  for (size_t i = 0; i < a.coefficients_.size(); ++i)
    for (size_t j = 0; j < b.coefficients_.size(); ++j)
      c[i + j] += a.coefficients_[i] * b.coefficients_[j];
  return Polynomial(std::move(c));
}

Polynomial operator*(double s, const Polynomial& a) {
  std::vector<double> c = a.coefficients_;
  for (double& x : c) x *= s;
  return Polynomial(std::move(c));
}

}  // namespace gyrophase
