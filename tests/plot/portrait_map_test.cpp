// Lambert's azimuthal equal-area map of the portrait (plot/portrait_projections.h, MapPoint)
// against its closed forms, and the two-hemispheres figure's cameras.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "figure/view.h"
#include "model/error.h"
#include "plot/portrait_figure.h"
#include "plot/portrait_projections.h"

namespace gyrophase::plot {
namespace {

// A point at polar angle θ from the camera direction lands at radius ½·√(2(1 − cos θ)) =
// sin(θ/2) on the unit disc, in the direction of its projection onto the camera's plane; so the
// cap of angle θ (area 2π(1 − cos θ)) covers the disc of that radius (area π(1 − cos θ)/2): a
// quarter, whatever θ: equal area. Rounding: a few ulps of the unit radius (1e-14; the radius is
// ½|p − e|, accurate to ulps even next to the antipode, where the direction is not).
TEST(PortraitMap, RadiusIsSinOfHalfThePolarAngleAndDirectionIsKept) {
  const figure::Camera camera{50.0, 20.0, figure::Point::Zero(), 1.5};
  const figure::ViewBasis b = figure::BasisOf(camera);
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 2000; ++k) {
    // Every 10th point within 1e-3 rad of the antipode, where 1 + p·e would cancel.
    figure::Point p = figure::Point(normal(random), normal(random), normal(random)).normalized();
    if (k % 10 == 0)
      p = (-b.toward_viewer + 1e-3 * (p - p.dot(b.toward_viewer) * b.toward_viewer)).normalized();
    const double theta = std::acos(std::clamp(p.dot(b.toward_viewer), -1.0, 1.0));
    const figure::Point m = MapPoint(camera, p);
    const double X = m.dot(b.right), Y = m.dot(b.up);
    EXPECT_NEAR(std::hypot(X, Y), std::sin(0.5 * theta), 1e-14);
    EXPECT_NEAR(m.dot(b.toward_viewer), kMapLift, 1e-14);
    const double x = p.dot(b.right), y = p.dot(b.up);
    if (std::hypot(x, y) > 1e-6) {  // the same direction
      EXPECT_NEAR(X * y - Y * x, 0.0, 1e-14);
      EXPECT_GT(X * x + Y * y, 0.0);
    }
  }
  // The centre, the limb at 1/√2, the antipode on the rim.
  EXPECT_NEAR(MapPoint(camera, b.toward_viewer).dot(b.right), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(MapPoint(camera, b.right).dot(b.right)), std::sqrt(0.5), 1e-15);
  const figure::Point rim = MapPoint(camera, -b.toward_viewer);
  EXPECT_NEAR(std::hypot(rim.dot(b.right), rim.dot(b.up)), 1.0, 1e-15);
}

TEST(PortraitMap, ParsesTheProjectionsAndRefusesOthers) {
  EXPECT_EQ(ParseProjection("orthographic"), Projection::kOrthographic);
  EXPECT_EQ(ParseProjection("two-hemispheres"), Projection::kTwoHemispheres);
  EXPECT_EQ(ParseProjection("equal-area"), Projection::kEqualArea);
  EXPECT_THROW(ParseProjection("mercator"), InputError);
  for (Projection p :
       {Projection::kOrthographic, Projection::kTwoHemispheres, Projection::kEqualArea})
    EXPECT_EQ(ParseProjection(ToString(p)), p);
}

}  // namespace
}  // namespace gyrophase::plot
