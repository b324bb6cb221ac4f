#include "figure/view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace gyrophase::figure {

ViewBasis BasisOf(const Camera& camera) {
  const double az = camera.azimuth_deg * std::numbers::pi / 180.0;
  const double el = camera.elevation_deg * std::numbers::pi / 180.0;
  ViewBasis basis;
  basis.toward_viewer = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  basis.right = {-std::sin(az), std::cos(az), 0.0};
  basis.up = basis.toward_viewer.cross(basis.right);
  return basis;
}

double PointsPerWorldUnit(const View& view) {
  return std::min(view.viewport.width, view.viewport.height) / (2.0 * view.camera.half_extent);
}

PagePoint Project(const View& view, const Point& world) {
  const ViewBasis basis = BasisOf(view.camera);
  const Eigen::Vector3d rel = world - view.camera.target;
  const double s = PointsPerWorldUnit(view);
  return {view.viewport.x + 0.5 * view.viewport.width + s * rel.dot(basis.right),
          view.viewport.y + 0.5 * view.viewport.height + s * rel.dot(basis.up),
          rel.dot(basis.toward_viewer)};
}

PagePoint ProjectInFrame(const Figure& figure, int frame, const Point& p) {
  if (frame == kPageFrame) return {p.x(), p.y(), 0.0};
  return Project(figure.views.at(static_cast<std::size_t>(frame)), p);
}

}  // namespace gyrophase::figure
