#pragma once
// Real polynomials in one variable, a0 + a1 x + ... + an x^n (ascending powers), the
// building block of the transfer functions V_i(p), W_i(p) of paper (1.4), (2.1)-(2.4).

#include <complex>
#include <utility>
#include <vector>

namespace gyrophase {

class Polynomial {
 public:
  Polynomial() = default;  // the zero polynomial
  // Coefficients in ascending powers; exact zero leading coefficients are dropped.
  explicit Polynomial(std::vector<double> ascending);
  static Polynomial Monomial(double coefficient, int power);

  // Degree; -1 for the zero polynomial.
  int Degree() const { return static_cast<int>(coefficients_.size()) - 1; }
  bool IsZero() const { return coefficients_.empty(); }
  const std::vector<double>& Coefficients() const { return coefficients_; }
  double Coefficient(int power) const;

  double operator()(double x) const;
  std::complex<double> operator()(std::complex<double> z) const;
  Polynomial Derivative() const;

  // P(jΩ) = Re(Ω) + j Im(Ω): the two real polynomials in Ω on the imaginary axis.
  std::pair<Polynomial, Polynomial> OnImaginaryAxis() const;

  // Number k of roots at the origin, and P(x) / x^k.
  std::pair<int, Polynomial> FactorOutOrigin() const;

  // All complex roots (companion-matrix eigenvalues, Eigen), for closed-loop poles.
  // Roots at the origin are returned exactly as 0.
  std::vector<std::complex<double>> Roots() const;

  friend Polynomial operator+(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator-(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator*(double s, const Polynomial& a);
  friend bool operator==(const Polynomial& a, const Polynomial& b) = default;

 private:
  void Trim();
  std::vector<double> coefficients_;
};

}  // namespace gyrophase
