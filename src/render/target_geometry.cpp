#include "render/target_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "figure/view.h"

namespace gyrophase::render {
namespace {

using figure::Point;

constexpr double kMinStepPx = 1e-3;
constexpr double kDepthMargin = 1.05;  // the depth range encloses every item with 5% to spare

int SilhouetteSegments(double radius_px) {
  const double step = std::acos(std::max(0.0, 1.0 - kSilhouetteTolerancePx / radius_px));
  return std::clamp(static_cast<int>(std::ceil(std::numbers::pi / step)), 64, 4096);
}

}  // namespace

TargetFrame::TargetFrame(const figure::Figure& figure, double px_per_pt)
    : figure_(figure), px_per_pt_(px_per_pt) {
  std::vector<double> extent(figure.views.size(), 0.0);
  for (std::size_t v = 0; v < figure.views.size(); ++v)
    extent[v] = figure.views[v].camera.half_extent;
  auto grow = [&](int view, const Point& p, double radius) {
    if (view < 0) return;
    const auto v = static_cast<std::size_t>(view);
    extent[v] = std::max(extent[v], (p - figure.views[v].camera.target).norm() + radius);
  };
  for (const figure::Item& item : figure.items) {
    std::visit(
        [&](const auto& it) {
          using T = std::decay_t<decltype(it)>;
          if constexpr (std::is_same_v<T, figure::Polyline>) {
            for (const Point& p : it.points) grow(it.view, p, 0.0);
          } else if constexpr (std::is_same_v<T, figure::MarkerSet>) {
            for (const Point& p : it.positions) grow(it.view, p, 0.0);
          } else if constexpr (std::is_same_v<T, figure::Mesh>) {
            for (const Point& p : it.positions) grow(it.view, p, 0.0);
          } else if constexpr (std::is_same_v<T, figure::Sphere>) {
            grow(it.view, it.center, it.radius);
            spheres_.push_back(&it);
          }
        },
        item);
  }
  for (double& e : extent) e *= kDepthMargin;
  depth_range_ = std::move(extent);
}

Eigen::Vector3d TargetFrame::ToTarget(int frame, const Point& p) const {
  const figure::PagePoint page = figure::ProjectInFrame(figure_, frame, p);
  const double z = frame == figure::kPageFrame
                       ? 0.0
                       : -page.depth / depth_range_[static_cast<std::size_t>(frame)];
  return {page.x_pt * px_per_pt_, page.y_pt * px_per_pt_, z};
}

Eigen::Vector2d TargetFrame::PageDirection(int frame, const Point& direction) const {
  Eigen::Vector2d d(direction.x(), direction.y());
  if (frame != figure::kPageFrame) {
    const Eigen::Vector3d c = CameraFrame(frame, direction);
    d = {c.x(), c.y()};
  }
  const double n = d.norm();
  return n > 0.0 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::Zero();
}

Eigen::Vector3d TargetFrame::CameraFrame(int view, const Eigen::Vector3d& direction) const {
  const figure::ViewBasis basis =
      figure::BasisOf(figure_.views[static_cast<std::size_t>(view)].camera);
  return {direction.dot(basis.right), direction.dot(basis.up), direction.dot(basis.toward_viewer)};
}

float TargetFrame::BehindSpheres(int frame, const Point& p) const {
  // Relative tolerance: points on the sphere up to rounding (and a little solver error) count
  // as on its surface, so the near hemisphere is in front, the far one behind.
  constexpr double kSurfaceTolerance = 1e-6;
  if (frame == figure::kPageFrame) return 0.0f;
  for (const figure::Sphere* sphere : spheres_) {
    if (sphere->view != frame) continue;
    const Eigen::Vector3d c = CameraFrame(frame, p - sphere->center);
    const double r = sphere->radius;
    const double rho2 = c.x() * c.x() + c.y() * c.y();
    if (rho2 >= r * r) continue;
    const double front = std::sqrt(r * r - rho2);
    if (c.z() < front - kSurfaceTolerance * r) return 1.0f;
  }
  return 0.0f;
}

std::vector<float> LineStrip(const TargetFrame& frame, const figure::Polyline& line) {
  std::vector<Eigen::Vector3d> kept;
  std::vector<float> behind;
  kept.reserve(line.points.size() + 1);
  for (const Point& p : line.points) {
    const Eigen::Vector3d q = frame.ToTarget(line.view, p);
    if (kept.empty() || (q.head<2>() - kept.back().head<2>()).norm() >= kMinStepPx) {
      kept.push_back(q);
      behind.push_back(frame.BehindSpheres(line.view, p));
    }
  }
  if (line.closed && kept.size() > 2 &&
      (kept.front() - kept.back()).head<2>().norm() < kMinStepPx) {
    kept.pop_back();
    behind.pop_back();
  }
  if (kept.size() < 2) return {};
  if (line.closed) {
    kept.push_back(kept.front());
    behind.push_back(behind.front());
  }
  std::vector<double> arc(kept.size(), 0.0);
  for (std::size_t i = 1; i < kept.size(); ++i) {
    arc[i] = arc[i - 1] + (kept[i] - kept[i - 1]).head<2>().norm();
  }
  std::vector<float> out;
  out.reserve(kLineStride * (kept.size() + 2));
  auto push = [&](std::size_t i) {
    out.insert(out.end(), {static_cast<float>(kept[i].x()), static_cast<float>(kept[i].y()),
                           static_cast<float>(kept[i].z()), static_cast<float>(arc[i]), behind[i]});
  };
  const std::size_t n = kept.size();
  // Adjacency: a closed curve wraps around (its last kept point repeats the first), an open one
  // repeats its end points, which the geometry shader reads as square ends.
  push(line.closed ? n - 2 : 0);
  for (std::size_t i = 0; i < n; ++i) push(i);
  push(line.closed ? 1 : n - 1);
  if (line.closed) out[out.size() - 2] = static_cast<float>(arc[n - 1] + arc[1]);
  return out;
}

std::vector<float> MarkerPoints(const TargetFrame& frame, const figure::MarkerSet& markers) {
  std::vector<float> out;
  out.reserve(kMarkerStride * markers.positions.size());
  for (std::size_t i = 0; i < markers.positions.size(); ++i) {
    const Eigen::Vector3d q = frame.ToTarget(markers.view, markers.positions[i]);
    double angle = 0.0;
    if (!markers.directions.empty()) {
      const Eigen::Vector2d d = frame.PageDirection(markers.view, markers.directions[i]);
      if (d.squaredNorm() > 0.0) angle = std::atan2(d.y(), d.x());
    }
    out.insert(out.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()),
                           static_cast<float>(q.z()), static_cast<float>(angle),
                           frame.BehindSpheres(markers.view, markers.positions[i])});
  }
  return out;
}

TriangleMesh MeshTriangles(const TargetFrame& frame, const figure::Mesh& mesh) {
  TriangleMesh out;
  out.vertices.reserve(6 * mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d q = frame.ToTarget(mesh.view, mesh.positions[i]);
    const Eigen::Vector3d n = frame.CameraFrame(mesh.view, mesh.normals[i]).normalized();
    for (double value : {q.x(), q.y(), q.z(), n.x(), n.y(), n.z()}) {
      out.vertices.push_back(static_cast<float>(value));
    }
  }
  for (const auto& triangle : mesh.triangles) {
    out.indices.insert(out.indices.end(), triangle.begin(), triangle.end());
  }
  return out;
}

bool UniformShading(const figure::Shading& shading) {
  return shading.diffuse == 0.0 || (shading.ambient >= 1.0 && shading.diffuse >= 0.0);
}

TriangleMesh SphereTriangles(const TargetFrame& frame, const figure::Sphere& sphere,
                             SphereSurface surface) {
  // Polar angle t from the viewer direction, azimuth a about it; the rim t = pi/2 is the
  // silhouette. Only the visible hemisphere is needed: the other lies behind it. Both surfaces
  // compute the rim ring with the same expressions, so its vertices are the same floats.
  const figure::View& view = frame.figure().views[static_cast<std::size_t>(sphere.view)];
  const figure::ViewBasis basis = figure::BasisOf(view.camera);
  const double radius_px = sphere.radius * figure::PointsPerWorldUnit(view) * frame.px_per_pt();
  const int slices = SilhouetteSegments(radius_px);
  constexpr int kStacks = 48;
  figure::Mesh mesh;
  mesh.view = sphere.view;
  const auto add_ring = [&](int i) {
    const double t = 0.5 * std::numbers::pi * i / kStacks;
    for (int k = 0; k < slices; ++k) {
      const double a = 2.0 * std::numbers::pi * k / slices;
      const Eigen::Vector3d n = std::sin(t) * (std::cos(a) * basis.right + std::sin(a) * basis.up) +
                                std::cos(t) * basis.toward_viewer;
      mesh.positions.push_back(sphere.center + sphere.radius * n);
      mesh.normals.push_back(n);
    }
  };
  if (surface == SphereSurface::kSilhouette) {
    add_ring(kStacks);
    // The ring polygon cut into fat triangles: one between three vertices a third of the ring
    // apart, then each arc's chord and its midpoint, recursively. The large triangles cover
    // whole tiles of the rasteriser (its fast path); a fan from the pole would cut every tile
    // into slivers. Only ring vertices.
    const auto ring = [](int k) { return static_cast<std::uint32_t>(k); };
    const auto split = [&](const auto& self, int a, int b) -> void {
      if (b - a < 2) return;
      const int m = (a + b) / 2;
      mesh.triangles.push_back({ring(a), ring(m), ring(b % slices)});
      self(self, a, m);
      self(self, m, b);
    };
    const int third = slices / 3, two_thirds = 2 * slices / 3;
    mesh.triangles.push_back({ring(0), ring(third), ring(two_thirds)});
    split(split, 0, third);
    split(split, third, two_thirds);
    split(split, two_thirds, slices);
    return MeshTriangles(frame, mesh);
  }
  mesh.positions.push_back(sphere.center + sphere.radius * basis.toward_viewer);  // the pole
  mesh.normals.push_back(basis.toward_viewer);
  for (int i = 1; i <= kStacks; ++i) add_ring(i);
  auto ring = [&](int i, int k) {
    return static_cast<std::uint32_t>(1 + (i - 1) * slices + (k % slices));
  };
  for (int k = 0; k < slices; ++k) mesh.triangles.push_back({0, ring(1, k), ring(1, k + 1)});
  for (int i = 1; i < kStacks; ++i) {
    for (int k = 0; k < slices; ++k) {
      mesh.triangles.push_back({ring(i, k), ring(i + 1, k), ring(i + 1, k + 1)});
      mesh.triangles.push_back({ring(i, k), ring(i + 1, k + 1), ring(i, k + 1)});
    }
  }
  return MeshTriangles(frame, mesh);
}

figure::Polyline SphereOutline(const figure::Figure& figure, const TargetFrame& frame,
                               const figure::Sphere& sphere) {
  const figure::View& view = figure.views[static_cast<std::size_t>(sphere.view)];
  const figure::PagePoint center = figure::Project(view, sphere.center);
  const double radius_pt = sphere.radius * figure::PointsPerWorldUnit(view);
  const int segments = SilhouetteSegments(radius_pt * frame.px_per_pt());
  figure::Polyline outline;
  outline.closed = true;
  outline.stroke = *sphere.outline;
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    outline.points.emplace_back(center.x_pt + radius_pt * std::cos(a),
                                center.y_pt + radius_pt * std::sin(a), 0.0);
  }
  return outline;
}

}  // namespace gyrophase::render
