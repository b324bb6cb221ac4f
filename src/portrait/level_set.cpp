#include "portrait/level_set.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gyrophase {

Eigen::Vector3d TangentGradient(const Energy& energy, const Eigen::Vector3d& n) {
  const Eigen::Vector3d g = energy.Gradient(n);
  return g - g.dot(n) * n;
}

double DeviationRoundingError(const Energy& energy, const Eigen::Vector3d& n) {
  const Eigen::Vector3d m = n.cwiseAbs();
  return 8.0 * 0x1p-53 * (m.dot(energy.Q_traceless.cwiseAbs() * m) + energy.b.cwiseAbs().dot(m));
}

Eigen::Vector3d LevelTangent(const Energy& energy, const Eigen::Vector3d& n) {
  return n.cross(energy.Gradient(n)).normalized();
}

double LevelCurvature(const Energy& energy, const Eigen::Vector3d& n) {
  const Eigen::Vector3d g = energy.Gradient(n);
  const Eigen::Vector3d G = g - g.dot(n) * n;
  const double norm = G.norm();
  if (norm == 0.0) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d t = n.cross(G) / norm;
  const double geodesic = std::abs(2.0 * t.dot(energy.Q_traceless * t) - n.dot(g)) / norm;
  return std::sqrt(1.0 + geodesic * geodesic);
}

Eigen::Vector3d ProjectOntoLevel(const Energy& energy, const Eigen::Vector3d& p, double u) {
  Eigen::Vector3d n = p.normalized();
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Eigen::Vector3d Qn = energy.Q_traceless * n;
    const Eigen::Vector3d g = 2.0 * Qn + energy.b;
    const Eigen::Vector3d G = g - g.dot(n) * n;
    const double g2 = G.squaredNorm();
    if (g2 == 0.0) break;
    const Eigen::Vector3d step = (u - n.dot(Qn) - energy.b.dot(n)) / g2 * G;
    n = (n + step).normalized();
    // Newton converges quadratically: a step at the rounding level of |n| ends it.
    if (step.squaredNorm() <= 1e-30) break;
  }
  return n;
}

Eigen::Vector3d ProjectOntoLevelOf(const Energy& energy, const Eigen::Vector3d& p,
                                   const Eigen::Vector3d& reference) {
  const Eigen::Vector3d& c = reference;
  const Eigen::Vector3d gc = 2.0 * energy.Q_traceless * c + energy.b;
  const double lambda = 0.5 * c.dot(gc);
  const Eigen::Vector3d Gc = gc - 2.0 * lambda * c;
  const Eigen::Matrix3d H = energy.Q_traceless - lambda * Eigen::Matrix3d::Identity();
  auto difference = [&](const Eigen::Vector3d& n) {
    const Eigen::Vector3d e = n - c;
    return e.dot(H * e) + Gc.dot(e);
  };
  Eigen::Vector3d n = p.normalized();
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Eigen::Vector3d g = 2.0 * energy.Q_traceless * n + energy.b;
    const Eigen::Vector3d G = g - g.dot(n) * n;
    const double g2 = G.squaredNorm();
    if (g2 == 0.0) break;
    const Eigen::Vector3d step = -difference(n) / g2 * G;
    n = (n + step).normalized();
    // Newton converges quadratically: a step at the rounding level of |n| ends it.
    if (step.squaredNorm() <= 1e-30) break;
  }
  return n;
}

Eigen::Vector3d GradientLineToLevel(const Energy& energy, const Eigen::Vector3d& start,
                                    const Eigen::Vector3d& origin, double u, double max_step) {
  auto field = [&](const Eigen::Vector3d& n) {
    const Eigen::Vector3d G = TangentGradient(energy, n);
    return Eigen::Vector3d(G / G.squaredNorm());
  };
  Eigen::Vector3d n = start.normalized();
  double level = energy.Deviation(n);
  for (int step = 0; step < 100000; ++step) {
    const double remaining = u - level;
    if (remaining == 0.0) return n;
    const Eigen::Vector3d G = TangentGradient(energy, n);
    const double reach = std::min(max_step, std::max(0.25 * (n - origin).norm(), 1e-14));
    // A step in U that moves n by about `reach`: |dn| = |dU| / |G|.
    double dU = std::copysign(std::min(std::abs(remaining), reach * G.norm()), remaining);
    const bool last = std::abs(dU) == std::abs(remaining);
    const Eigen::Vector3d k1 = field(n);
    const Eigen::Vector3d k2 = field((n + 0.5 * dU * k1).normalized());
    const Eigen::Vector3d k3 = field((n + 0.5 * dU * k2).normalized());
    const Eigen::Vector3d k4 = field((n + dU * k3).normalized());
    level = last ? u : level + dU;
    n = ProjectOntoLevel(energy, n + dU / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4), level);
    if (!n.allFinite()) break;
    if (last) return n;
  }
  throw std::runtime_error("portrait: the gradient line did not reach the level U = " +
                           std::to_string(energy.offset + u));
}

}  // namespace gyrophase
