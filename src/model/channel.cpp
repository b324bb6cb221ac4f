#include "model/channel.h"

#include <algorithm>
#include <cmath>

#include "model/error.h"

namespace gyrophase {

Channel::Channel(const ChannelParameters& parameters, double mass)
    : parameters_(parameters), regulator_(MakeRegulator(parameters.regulator)) {
  if (!(mass > 0)) throw InputError("channel: the mass must be > 0");
  if (!(parameters.k0 > 0)) throw InputError("channel: k0 must be > 0");
  if (!(parameters.kappa >= 0)) throw InputError("channel: kappa must be >= 0");
  if (!(parameters.gain > 0)) throw InputError("channel: gain must be > 0");
  t0_ = std::sqrt(mass / parameters.k0);
  const Polynomial& G = regulator_.G;
  const Polynomial& P = regulator_.P;
  const double t02 = t0_ * t0_;
  numerator_ = Polynomial::Monomial(parameters.k0 * t02, 2) * (P + parameters.kappa * G);
  characteristic_ = Polynomial({1.0, 0.0, t02}) * P + parameters.kappa * G;
  const std::vector<double>& num = numerator_.Coefficients();
  const std::vector<double>& den = characteristic_.Coefficients();
  const size_t rows = (std::max(num.size(), den.size()) + 1) / 2;
  axis_terms_.assign(rows, {0.0, 0.0, 0.0, 0.0});
  auto fill = [&](const std::vector<double>& c, size_t column) {
    for (size_t k = 0; k < c.size(); ++k) axis_terms_[rows - 1 - k / 2][column + k % 2] = c[k];
  };
  fill(num, 0);
  fill(den, 2);
}

std::complex<double> Channel::V(std::complex<double> p) const {
  return parameters_.k0 + parameters_.k0 * parameters_.kappa * regulator_.G(p) / regulator_.P(p);
}

std::complex<double> Channel::W(std::complex<double> p) const {
  return parameters_.gain * numerator_(p) / characteristic_(p);
}

std::complex<double> Channel::W(double omega) const {
  const double y = -omega * omega;
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  for (const std::array<double, 4>& row : axis_terms_)
    for (int k = 0; k < 4; ++k) acc[k] = acc[k] * y + row[static_cast<size_t>(k)];
  const double nr = acc[0], ni = omega * acc[1], dr = acc[2], di = omega * acc[3];
  const double size = std::max(std::abs(dr), std::abs(di));
  if (size > 1e-150 && size < 1e150) {
    const double scale = parameters_.gain / (dr * dr + di * di);
    return {(nr * dr + ni * di) * scale, (ni * dr - nr * di) * scale};
  }
  // Smith's division.
  if (std::abs(dr) >= std::abs(di)) {
    const double r = di / dr, scale = parameters_.gain / (dr + di * r);
    return {(nr + ni * r) * scale, (ni - nr * r) * scale};
  }
  const double r = dr / di, scale = parameters_.gain / (dr * r + di);
  return {(nr * r + ni) * scale, (ni * r - nr) * scale};
}

bool Channel::SameDynamics(const Channel& other) const {
  return numerator_ == other.numerator_ && characteristic_ == other.characteristic_;
}

}  // namespace gyrophase
