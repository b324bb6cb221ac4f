#include "portrait/taylor_flow.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace gyrophase {

void TaylorFlow::Expand(const Energy& energy, const Eigen::Vector3d& n) {
  std::array<Eigen::Vector3d, kOrder + 1> g;  // coefficients of ∇U2 = 2Qn + b
  a_[0] = n;
  g[0] = 2.0 * energy.Q_traceless * n + energy.b;
  for (int k = 0; k < kOrder; ++k) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int j = 0; j <= k; ++j) sum += a_[j].cross(g[k - j]);
    a_[k + 1] = sum / (energy.L * (k + 1));
    g[k + 1] = 2.0 * energy.Q_traceless * a_[k + 1];
  }
}

Eigen::Vector3d TaylorFlow::Position(double tau) const {
  Eigen::Vector3d x = a_[kOrder];
  for (int k = kOrder - 1; k >= 0; --k) x = x * tau + a_[k];
  return x;
}

Eigen::Vector3d TaylorFlow::Derivative(double tau) const {
  Eigen::Vector3d x = kOrder * a_[kOrder];
  for (int k = kOrder - 1; k >= 1; --k) x = x * tau + k * a_[k];
  return x;
}

double TaylorFlow::IntegralOf(const Eigen::Vector3d& w, double tau) const {
  double x = w.dot(a_[kOrder]) / (kOrder + 1);
  for (int k = kOrder - 1; k >= 0; --k) x = x * tau + w.dot(a_[k]) / (k + 1);
  return x * tau;
}

double TaylorFlow::StepSize(double tolerance) const {
  double rho = std::numeric_limits<double>::infinity();
  for (int k : {kOrder - 1, kOrder}) {
    const double norm = a_[k].norm();
    if (norm > 0.0) rho = std::min(rho, std::pow(norm, -1.0 / k));
  }
  return rho * std::pow(tolerance, 1.0 / kOrder);
}

}  // namespace gyrophase
