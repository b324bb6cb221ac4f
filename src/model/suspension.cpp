#include "model/suspension.h"

#include <cmath>

namespace gyrophase {

std::array<double, 3> N1Weights(double rho, double sigma) {
  const double c2r = std::cos(rho) * std::cos(rho), s2r = std::sin(rho) * std::sin(rho);
  const double c2s = std::cos(sigma) * std::cos(sigma), s2s = std::sin(sigma) * std::sin(sigma);
  return {0.5 * (c2r * c2s + s2s), 0.5 * (c2r * s2s + c2s), 0.5 * s2r};
}

Suspension::Suspension(const std::array<ChannelParameters, 3>& axes, double mass)
    : mass_(mass),
      channels_{Channel(axes[0], mass), Channel(axes[1], mass), Channel(axes[2], mass)} {}

bool Suspension::IsIsotropic() const {
  for (int i = 1; i < 3; ++i)
    if (!channels_[0].SameDynamics(Axis(i)) ||
        channels_[0].Parameters().gain != Axis(i).Parameters().gain)
      return false;
  return true;
}

InertialCoefficients Suspension::N(double omega, double rho, double sigma) const {
  const std::complex<double> w1 = channels_[0].W(omega), w2 = channels_[1].W(omega),
                             w3 = channels_[2].W(omega);
  const auto a = N1Weights(rho, sigma);
  const double c2s = std::cos(sigma) * std::cos(sigma), s2s = std::sin(sigma) * std::sin(sigma);
  return {a[0] * w1 + a[1] * w2 + a[2] * w3, w1 * c2s + w2 * s2s - w3, w2 - w1};
}

}  // namespace gyrophase
