// The sphere's shading in a vector figure (vector/vector_writer.h: a radial gradient about the
// highlight) against the exact Lambert shading the GL renderer's mesh shader computes per pixel
// (shaders/mesh_fragment.glsl): colour = fill · min(ambient + diffuse · max(0, n·l), 1), with n
// the sphere's normal under the pixel, (x, y, √(1 − x² − y²)) in units of the radius.
//
// Errors in levels of 255, per channel, over the pixels whose centres lie within 0.9 R. There
// the shading's slope is at most 0.3 · 0.9 / √(1 − 0.9²) = 0.62 per radius, so where poppler
// samples a pixel (up to half a pixel, 0.006 R at this size, from its centre) moves it by at most
// 1 level, and its 8-bit output rounds by half a level: for a light along the view, where a
// radial gradient is exact up to its stops' interpolation, RMS ≤ 1 and largest ≤ 2 levels. For
// the default light the gradient's own error, 1 % of the fill RMS over the whole disc (2.3
// levels) and largest in the crescent where n·l < 0, is smaller inside 0.9 R: RMS ≤ 1.5 and
// largest ≤ 5 levels. A gradient from the highlight to the rim with the stops of one diameter
// is off by 6 % of the fill RMS (14 levels).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "figure/figure.h"
#include "figure/text_layout.h"
#include "regress/pdf_raster.h"
#include "vector/vector_writer.h"

namespace gyrophase::vector {
namespace {

struct ShadingError {
  double rms = 0.0;
  double largest = 0.0;
};

ShadingError ErrorOfSphere(const figure::Shading& shading) {
  constexpr double kPagePt = 144.0, kDpi = 100.0;  // 2 in square, 200 × 200 px
  constexpr double kInside = 0.9;
  figure::Figure f;
  f.page.width_in = f.page.height_in = kPagePt / 72.0;
  f.page.dpi = kDpi;
  f.views.push_back({figure::Camera{}, figure::Rect{0.0, 0.0, kPagePt, kPagePt}});
  figure::Sphere sphere;
  sphere.fill = {0.9, 0.6, 0.3, 1.0};
  sphere.shading = shading;
  sphere.view = 0;
  f.items.push_back(sphere);
  const figure::FontSet fonts;
  const figure::Image image = regress::RasterisePdf(
      WriteVector(f, VectorFormat::kPdf, {"sphere", "test", ""}, fonts), kDpi, "sphere");
  EXPECT_EQ(image.width, 200);
  const double R_pt = kPagePt / (2.0 * figure::Camera{}.half_extent);  // radius 1, centred
  const double pt_per_px = 72.0 / kDpi;
  const Eigen::Vector3d l = shading.light_camera.normalized();
  double sum = 0.0, largest = 0.0;
  long count = 0;
  for (int j = 0; j < image.height; ++j)
    for (int i = 0; i < image.width; ++i) {
      const double x = ((i + 0.5) * pt_per_px - 0.5 * kPagePt) / R_pt;
      const double y = (0.5 * kPagePt - (j + 0.5) * pt_per_px) / R_pt;  // page y points up
      if (x * x + y * y > kInside * kInside) continue;
      const double z = std::sqrt(1.0 - x * x - y * y);
      const double k =
          std::min(1.0, shading.ambient +
                            shading.diffuse * std::max(0.0, x * l.x() + y * l.y() + z * l.z()));
      const auto p = image.Pixel(i, j);
      const double fill[3] = {sphere.fill.r, sphere.fill.g, sphere.fill.b};
      for (int c = 0; c < 3; ++c) {
        const double e = p[c] - 255.0 * fill[c] * k;  // in levels of 255
        sum += e * e;
        largest = std::max(largest, std::abs(e));
        ++count;
      }
    }
  return {std::sqrt(sum / static_cast<double>(count)), largest};
}

TEST(SphereShading, TheGradientFollowsLambertForTheDefaultLight) {
  const ShadingError e = ErrorOfSphere(figure::Shading{});
  std::cout << "default light: RMS " << e.rms << ", largest " << e.largest << " levels\n";
  EXPECT_LE(e.rms, 1.5);
  EXPECT_LE(e.largest, 5.0);
}

// A light along the view: the shading is radial about the centre, and so is the gradient.
TEST(SphereShading, ALightAlongTheViewIsRadial) {
  figure::Shading s;
  s.light_camera = {0.0, 0.0, 1.0};
  const ShadingError e = ErrorOfSphere(s);
  std::cout << "light along the view: RMS " << e.rms << ", largest " << e.largest << " levels\n";
  EXPECT_LE(e.rms, 1.0);
  EXPECT_LE(e.largest, 2.0);
}

}  // namespace
}  // namespace gyrophase::vector
