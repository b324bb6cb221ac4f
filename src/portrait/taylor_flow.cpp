#include "portrait/taylor_flow.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace gyrophase {

void TaylorFlow::Expand(const Energy& energy, const Eigen::Vector3d& n) {
  // The flow's rate 2‖Q'‖/L + |b|/L bounds |n'|; U2 constant (rate 0) leaves the unit at 1.
  const double rate = (2.0 * energy.Q_traceless.norm() + energy.b.norm()) / energy.L;
  unit_ = rate > 0.0 && std::isfinite(1.0 / rate) ? 1.0 / rate : 1.0;
  std::array<Eigen::Vector3d, kOrder + 1> g;  // coefficients of ∇U2 = 2Qn + b
  a_[0] = n;
  g[0] = 2.0 * energy.Q_traceless * n + energy.b;
  const double scale = unit_ / energy.L;  // dn/ds = (unit/L) n × ∇U2
  for (int k = 0; k < kOrder; ++k) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int j = 0; j <= k; ++j) sum += a_[j].cross(g[k - j]);
    a_[k + 1] = sum * (scale / (k + 1));
    g[k + 1] = 2.0 * energy.Q_traceless * a_[k + 1];
  }
}

Eigen::Vector3d TaylorFlow::Position(double tau) const {
  const double s = tau / unit_;
  Eigen::Vector3d x = a_[kOrder];
  for (int k = kOrder - 1; k >= 0; --k) x = x * s + a_[k];
  return x;
}

Eigen::Vector3d TaylorFlow::Derivative(double tau) const {
  const double s = tau / unit_;
  Eigen::Vector3d x = kOrder * a_[kOrder];
  for (int k = kOrder - 1; k >= 1; --k) x = x * s + k * a_[k];
  return x / unit_;
}

double TaylorFlow::IntegralOf(const Eigen::Vector3d& w, double tau) const {
  const double s = tau / unit_;
  double x = w.dot(a_[kOrder]) / (kOrder + 1);
  for (int k = kOrder - 1; k >= 0; --k) x = x * s + w.dot(a_[k]) / (k + 1);
  return x * s * unit_;
}

double TaylorFlow::StepSize(double tolerance) const {
  double rho = std::numeric_limits<double>::infinity();
  for (int k : {kOrder - 1, kOrder}) {
    const double norm = a_[k].norm();
    if (norm > 0.0) rho = std::min(rho, std::pow(norm, -1.0 / k));
  }
  return unit_ * rho * std::pow(tolerance, 1.0 / kOrder);
}

}  // namespace gyrophase
