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

bool Channel::SameDynamics(const Channel& other) const {
  return numerator_ == other.numerator_ && characteristic_ == other.characteristic_;
}

}  // namespace gyrophase
