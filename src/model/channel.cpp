#include "model/channel.h"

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
}

std::complex<double> Channel::V(std::complex<double> p) const {
  return parameters_.k0 + parameters_.k0 * parameters_.kappa * regulator_.G(p) / regulator_.P(p);
}

std::complex<double> Channel::W(std::complex<double> p) const {
  return parameters_.gain * numerator_(p) / characteristic_(p);
}

std::complex<double> Channel::W(double omega) const {
  const std::complex<double> n = numerator_.AtImaginary(omega);
  const std::complex<double> d = characteristic_.AtImaginary(omega);
  // Smith's division n / d (no overflow of |d|² for large Ω), with one reciprocal.
  double re = 0.0, im = 0.0;
  if (std::abs(d.real()) >= std::abs(d.imag())) {
    const double r = d.imag() / d.real(), scale = parameters_.gain / (d.real() + d.imag() * r);
    re = (n.real() + n.imag() * r) * scale;
    im = (n.imag() - n.real() * r) * scale;
  } else {
    const double r = d.real() / d.imag(), scale = parameters_.gain / (d.real() * r + d.imag());
    re = (n.real() * r + n.imag()) * scale;
    im = (n.imag() * r - n.real()) * scale;
  }
  return {re, im};
}

bool Channel::SameDynamics(const Channel& other) const {
  return numerator_ == other.numerator_ && characteristic_ == other.characteristic_;
}

}  // namespace gyrophase
