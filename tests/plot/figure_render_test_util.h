#pragma once
// Helpers of the figure render tests: one renderer per backend for the whole test binary, the
// projection of view.h written out independently, and pixel predicates.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <numbers>
#include <vector>

#include "figure/figure.h"
#include "figure/image.h"
#include "render/renderer.h"

namespace gyrophase::plot::testing {

inline render::Renderer& RendererFor(render::Backend backend) {
  static std::unique_ptr<render::RenderContext> osmesa, egl;
  static std::unique_ptr<render::Renderer> osmesa_renderer, egl_renderer;
  auto& context = backend == render::Backend::kEgl ? egl : osmesa;
  auto& renderer = backend == render::Backend::kEgl ? egl_renderer : osmesa_renderer;
  if (!renderer) {
    context = render::MakeContext(backend);
    renderer = std::make_unique<render::Renderer>(*context);
  }
  return *renderer;
}

// Orthographic camera of figure.h, from its formulas:
//   e = (cos el cos az, cos el sin az, sin el), r = (−sin az, cos az, 0), u = e × r,
//   page = viewport centre + s·(p·r, p·u), s = min(w, h) / (2 · half extent).
struct Camera3 {
  Eigen::Vector3d e, r, u;
  double cx_pt, cy_pt, s_pt;
  Camera3(double az_deg, double el_deg, double width_pt, double height_pt, double half_extent) {
    const double az = az_deg * std::numbers::pi / 180.0, el = el_deg * std::numbers::pi / 180.0;
    e = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    r = {-std::sin(az), std::cos(az), 0.0};
    u = e.cross(r);
    cx_pt = 0.5 * width_pt;
    cy_pt = 0.5 * height_pt;
    s_pt = std::min(width_pt, height_pt) / (2.0 * half_extent);
  }
  // The projection of a view whose viewport is `viewport` (figure.h's Rect, in points).
  Camera3(double az_deg, double el_deg, const figure::Rect& viewport, double half_extent)
      : Camera3(az_deg, el_deg, viewport.width, viewport.height, half_extent) {
    cx_pt += viewport.x;
    cy_pt += viewport.y;
  }
  double Depth(const Eigen::Vector3d& p) const { return p.dot(e); }
};

// A page point (pt, y up) in pixel-index coordinates (column, row from the top; pixel (i, j)
// has its centre at (i, j)).
struct PixelPoint {
  double x = 0.0;
  double y = 0.0;
};
inline PixelPoint ToPixel(double x_pt, double y_pt, double dpi, int height_px) {
  const double k = dpi / 72.0;
  return {k * x_pt - 0.5, height_px - k * y_pt - 0.5};
}
inline PixelPoint ProjectToPixel(const Camera3& c, const Eigen::Vector3d& p, double dpi,
                                 int height_px) {
  return ToPixel(c.cx_pt + c.s_pt * p.dot(c.r), c.cy_pt + c.s_pt * p.dot(c.u), dpi, height_px);
}

inline bool Near(const std::uint8_t* p, figure::Rgba c, int tolerance) {
  return std::abs(p[0] - std::lround(255 * c.r)) <= tolerance &&
         std::abs(p[1] - std::lround(255 * c.g)) <= tolerance &&
         std::abs(p[2] - std::lround(255 * c.b)) <= tolerance;
}

// Coverage a of colour `c` composited over `under` (a pixel or a colour) that best explains
// `pixel` (least squares of pixel = under + a·(c − under)), or 0 when the residual shows another
// colour (> 24 per channel on average).
inline double CoverageOf(const std::uint8_t* pixel, figure::Rgba c, const double under[3]) {
  const double target[3] = {255 * c.r, 255 * c.g, 255 * c.b};
  double num = 0.0, den = 0.0;
  for (int k = 0; k < 3; ++k) {
    num += (pixel[k] - under[k]) * (target[k] - under[k]);
    den += (target[k] - under[k]) * (target[k] - under[k]);
  }
  const double a = den > 0.0 ? std::clamp(num / den, 0.0, 1.0) : 0.0;
  double residual = 0.0;
  for (int k = 0; k < 3; ++k)
    residual += std::abs(pixel[k] - under[k] - a * (target[k] - under[k]));
  return residual / 3.0 > 24.0 ? 0.0 : a;
}
inline double CoverageOf(const std::uint8_t* pixel, figure::Rgba c, figure::Rgba under) {
  const double base[3] = {255 * under.r, 255 * under.g, 255 * under.b};
  return CoverageOf(pixel, c, base);
}
inline double CoverageOf(const std::uint8_t* pixel, figure::Rgba c, const std::uint8_t* under) {
  const double base[3] = {double(under[0]), double(under[1]), double(under[2])};
  return CoverageOf(pixel, c, base);
}

// Centroid of the pixels within `radius` of `at` whose colour is within `tolerance` of `c`;
// count 0 when there are none.
struct Blob {
  double x = 0.0, y = 0.0;
  int count = 0;
};
inline Blob BlobNear(const figure::Image& image, PixelPoint at, double radius, figure::Rgba c,
                     int tolerance) {
  Blob blob;
  for (int y = std::max(0, int(at.y - radius)); y <= std::min(image.height - 1, int(at.y + radius));
       ++y) {
    for (int x = std::max(0, int(at.x - radius));
         x <= std::min(image.width - 1, int(at.x + radius)); ++x) {
      if (std::hypot(x - at.x, y - at.y) > radius || !Near(image.Pixel(x, y), c, tolerance))
        continue;
      blob.x += x;
      blob.y += y;
      ++blob.count;
    }
  }
  if (blob.count > 0) {
    blob.x /= blob.count;
    blob.y /= blob.count;
  }
  return blob;
}

// Pixels of the image's outermost ring that are not `background` (within `tolerance` per
// channel): 0 when nothing drawn reaches the page's edge.
inline int InkedBorderPixels(const figure::Image& image, figure::Rgba background,
                             int tolerance = 2) {
  int inked = 0;
  for (int x = 0; x < image.width; ++x)
    for (int y : {0, image.height - 1}) inked += !Near(image.Pixel(x, y), background, tolerance);
  for (int y = 0; y < image.height; ++y)
    for (int x : {0, image.width - 1}) inked += !Near(image.Pixel(x, y), background, tolerance);
  return inked;
}

// The scenes shipped in assets/scenes, sorted.
inline std::vector<std::filesystem::path> ShippedScenes() {
  std::vector<std::filesystem::path> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(GYROPHASE_SOURCE_DIR) / "assets/scenes"))
    if (entry.path().extension() == ".toml") scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

}  // namespace gyrophase::plot::testing
