#pragma once
// Orthographic projection of a View (figure.h) onto the page.
//
//   e = (cos el cos az, cos el sin az, sin el),  r = (−sin az, cos az, 0),  u = e × r
//   s = min(viewport.width, viewport.height) / (2 · half_extent)         [points per world unit]
//   page = viewport centre + s · ((p − target)·r, (p − target)·u)
//   depth = (p − target)·e                                   [world units, larger is nearer]

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <utility>

#include "figure/figure.h"

namespace gyrophase::figure {

struct ViewBasis {
  Eigen::Vector3d right;
  Eigen::Vector3d up;
  Eigen::Vector3d toward_viewer;
};

ViewBasis BasisOf(const Camera& camera);

double PointsPerWorldUnit(const View& view);

struct PagePoint {
  double x_pt = 0.0;
  double y_pt = 0.0;
  double depth = 0.0;  // world units toward the viewer; 0 for the page frame
};

PagePoint Project(const View& view, const Point& world);

// Camera angles from text "AZ,EL" in degrees (spaces allowed after the comma): a finite
// azimuth and −90 <= EL <= 90; empty for anything else (callers report it in their terms).
std::optional<std::pair<double, double>> ParseViewAngles(std::string_view text);

// Page frame (views empty or frame == kPageFrame) or view frame, by the item's frame index.
PagePoint ProjectInFrame(const Figure& figure, int frame, const Point& p);

}  // namespace gyrophase::figure
