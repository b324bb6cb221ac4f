#include "model/energy.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <string>

#include "model/error.h"

namespace gyrophase {
namespace {

void RequireFinite(double value, const char* name) {
  if (std::isfinite(value)) return;
  std::ostringstream message;
  message << "portrait: " << name << " = " << value << " is not a finite number";
  throw InputError(message.str());
}

}  // namespace

Energy MakeEnergy(const EnergyCoefficients& c) {
  const char* axes[3] = {"inertia A", "inertia B", "inertia C"};
  for (int i = 0; i < 3; ++i) {
    RequireFinite(c.inertia[i], axes[i]);
    if (c.inertia[i] <= 0.0) {
      throw InputError(std::string("portrait: ") + axes[i] + " = " + std::to_string(c.inertia[i]) +
                       " must be > 0");
    }
  }
  RequireFinite(c.kinetic_moment, "kinetic_moment (L)");
  if (c.kinetic_moment <= 0.0) {
    throw InputError("portrait: kinetic_moment (L) = " + std::to_string(c.kinetic_moment) +
                     " must be > 0");
  }
  RequireFinite(c.gravity_moment, "gravity_moment (M g e)");
  RequireFinite(c.cos_rho, "cos rho");
  RequireFinite(c.suspension_term, "suspension_term (e² Re N1)");
  for (int i = 0; i < 3; ++i) RequireFinite(c.unbalance_direction[i], "unbalance direction d");
  const double length = c.unbalance_direction.norm();
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw InputError("portrait: the unbalance direction d = (0, 0, 0) has zero length");
  }

  Energy energy;
  energy.d = c.unbalance_direction / length;
  energy.L = c.kinetic_moment;
  energy.gravity_moment = c.gravity_moment;
  const double L2 = c.kinetic_moment * c.kinetic_moment;
  energy.Q = (0.5 * L2 * c.inertia.cwiseInverse()).asDiagonal();
  energy.Q -= 0.5 * c.suspension_term * energy.d * energy.d.transpose();
  energy.b = -c.gravity_moment * c.cos_rho * energy.d;
  energy.offset = energy.Q.trace() / 3.0;
  energy.Q_traceless = energy.Q - energy.offset * Eigen::Matrix3d::Identity();
  if (!energy.Q.allFinite() || !energy.b.allFinite()) {
    throw InputError(
        "portrait: the coefficients of U2 overflow (L = " + std::to_string(c.kinetic_moment) + ")");
  }
  return energy;
}

}  // namespace gyrophase
