#pragma once
// The energies the portrait tests share: the paper's Fig. 2 setting (A, B, C = 1, 1.05, 1.1,
// L = 10, Mge = 2 with cosρ = 0.5, e² Re N1 = 0.4) with a given unbalance direction.

#include <Eigen/Core>

#include "model/energy.h"

namespace gyrophase::testing {

inline Energy MakeScene(const Eigen::Vector3d& d, double gravity = 2.0, double suspension = 0.4,
                        const Eigen::Vector3d& inertia = {1.0, 1.05, 1.1}) {
  EnergyCoefficients c;
  c.inertia = inertia;
  c.kinetic_moment = 10.0;
  c.gravity_moment = gravity;
  c.cos_rho = 0.5;
  c.suspension_term = suspension;
  c.unbalance_direction = d;
  return MakeEnergy(c);
}

}  // namespace gyrophase::testing
