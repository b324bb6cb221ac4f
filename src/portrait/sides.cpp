#include "portrait/sides.h"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace gyrophase {
namespace {

// Signed crossings of the ray from x towards +e1 (Sunday's winding-number algorithm).
int WindingNumber(const std::vector<Eigen::Vector2d>& curve, const Eigen::Vector2d& x) {
  int winding = 0;
  for (size_t i = 0; i < curve.size(); ++i) {
    const Eigen::Vector2d& a = curve[i];
    const Eigen::Vector2d& b = curve[(i + 1) % curve.size()];
    const double left = (b.x() - a.x()) * (x.y() - a.y()) - (x.x() - a.x()) * (b.y() - a.y());
    if (a.y() <= x.y()) {
      if (b.y() > x.y() && left > 0.0) ++winding;
    } else if (b.y() <= x.y() && left < 0.0) {
      --winding;
    }
  }
  return winding;
}

}  // namespace

std::vector<int> SidesOfClosedCurve(const std::vector<Eigen::Vector3d>& curve,
                                    const std::vector<Eigen::Vector3d>& queries) {
  if (queries.size() < 2 || curve.size() < 3) {
    throw std::logic_error("SidesOfClosedCurve: needs a curve and at least two query points");
  }
  const Eigen::Vector3d pole = queries[0].normalized();
  const Eigen::Vector3d seed =
      std::abs(pole.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (seed - seed.dot(pole) * pole).normalized();
  const Eigen::Vector3d e2 = (-pole).cross(e1);
  auto project = [&](const Eigen::Vector3d& p) -> Eigen::Vector2d {
    const Eigen::Vector3d u = p.normalized();
    return Eigen::Vector2d(u.dot(e1), u.dot(e2)) / (1.0 - u.dot(pole));
  };
  std::vector<Eigen::Vector2d> plane;
  plane.reserve(curve.size());
  for (const Eigen::Vector3d& p : curve) plane.push_back(project(p));

  std::vector<int> sides(queries.size(), 0);
  int across = 0;  // side of the queries across the curve from the pole
  for (size_t i = 1; i < queries.size(); ++i) {
    const int w = WindingNumber(plane, project(queries[i]));
    if (w == 0) continue;
    if (std::abs(w) != 1 || (across != 0 && w != across)) {
      throw std::logic_error("SidesOfClosedCurve: the curve is not a simple closed curve");
    }
    across = w;
    sides[i] = w;
  }
  if (across == 0) {
    throw std::logic_error("SidesOfClosedCurve: no query point lies across the curve");
  }
  for (int& side : sides)
    if (side == 0) side = -across;
  return sides;
}

}  // namespace gyrophase
