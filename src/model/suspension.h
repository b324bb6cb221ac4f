#pragma once
// The three-channel suspension and the coefficients N1, N2, N3 of the averaged moments,
// paper (1.10) (printed as "(1.40)"), evaluated at p = jΩ:
//
//   N1 = ½[W3 sin²ρ + W1(cos²ρ cos²σ + sin²σ) + W2(cos²ρ sin²σ + cos²σ)]
//   N2 = W1 cos²σ + W2 sin²σ − W3
//   N3 = W2 − W1
//
// (ρ, σ) are the polar and azimuth angles of the kinetic moment L in the suspension axes
// (radians). Isotropic suspension: N1 = W0, N2 = N3 = 0.

#include <array>
#include <complex>

#include "model/channel.h"

namespace gyrophase {

struct InertialCoefficients {
  std::complex<double> N1, N2, N3;
};

// Weights of W1, W2, W3 in N1 at (ρ, σ); they are >= 0 and sum to 1.
std::array<double, 3> N1Weights(double rho, double sigma);

class Suspension {
 public:
  Suspension(const std::array<ChannelParameters, 3>& axes, double mass);

  double Mass() const { return mass_; }
  const std::array<Channel, 3>& Channels() const { return channels_; }
  const Channel& Axis(int i) const { return channels_[static_cast<size_t>(i)]; }
  // All three channels have the same dynamics and gain: N1 = W0, N2 = N3 = 0.
  bool IsIsotropic() const;

  InertialCoefficients N(double omega, double rho, double sigma) const;

 private:
  double mass_;
  std::array<Channel, 3> channels_;
};

}  // namespace gyrophase
