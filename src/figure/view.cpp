#include "figure/view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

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

std::optional<std::pair<double, double>> ParseViewAngles(std::string_view text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) return std::nullopt;
  double values[2] = {0.0, 0.0};
  const std::string_view parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int k = 0; k < 2; ++k) {
    const char* begin = parts[k].data();
    const char* end = begin + parts[k].size();
    while (begin < end && *begin == ' ') ++begin;
    const auto [rest, error] = std::from_chars(begin, end, values[k]);
    if (error != std::errc() || rest != end || !std::isfinite(values[k])) return std::nullopt;
  }
  if (std::abs(values[1]) > 90.0) return std::nullopt;
  return std::pair{values[0], values[1]};
}

}  // namespace gyrophase::figure
