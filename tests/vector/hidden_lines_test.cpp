// Exact hidden-line removal (vector/hidden_lines.h) against the analytic cases of the unit
// sphere: the silhouette is the great circle n·e = 0.

#include "vector/hidden_lines.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "figure/occlusion.h"
#include "figure/view.h"

namespace gyrophase::vector {
namespace {

figure::Figure SphereFigure(double azimuth, double elevation) {
  figure::Figure f;
  f.views.push_back({{azimuth, elevation, figure::Point::Zero(), 1.25}, {0, 0, 200, 200}});
  f.items.emplace_back(figure::Sphere{});
  return f;
}

// A circle on the unit sphere about `axis` at polar angle `theta`, `n` points.
figure::Polyline Circle(const figure::Point& axis, double theta, int n) {
  const figure::Point a = axis.normalized();
  const figure::Point e1 = (std::abs(a.x()) < 0.9 ? figure::Point::UnitX() : figure::Point::UnitY())
                               .cross(a)
                               .normalized();
  const figure::Point e2 = a.cross(e1);
  figure::Polyline line;
  line.view = 0;
  line.closed = true;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * std::numbers::pi * k / n;
    line.points.push_back(std::cos(theta) * a +
                          std::sin(theta) * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  return line;
}

double Length(const std::vector<figure::Point>& p) {
  double s = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) s += (p[k] - p[k - 1]).norm();
  return s;
}

// A great circle through the view direction crosses the silhouette at two antipodal points:
// its visible and hidden halves have the same length (the polyline's, π to its chord error),
// and each crossing lies on the silhouette. Both to figure::kOcclusionSlack: a point that far behind the
// silhouette's plane still counts as visible, so each crossing sits that far behind it and the
// visible half is longer by about twice that.
TEST(HiddenLines, AGreatCircleThroughTheViewDirectionSplitsIntoEqualHalves) {
  const figure::Figure f = SphereFigure(50.0, 20.0);
  const figure::Point e = figure::BasisOf(f.views[0].camera).toward_viewer;
  const figure::Point across = e.cross(figure::Point::UnitZ()).normalized();
  // The great circle about `across` contains e. An even count of points: the half turn about
  // `across` maps the polygon onto itself and the visible half onto the hidden one.
  const std::vector<VisibilityRun> runs =
      SplitByVisibility(f, Circle(across, 0.5 * std::numbers::pi, 3600));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_NE(runs[0].hidden, runs[1].hidden);
  EXPECT_NEAR(Length(runs[0].points), Length(runs[1].points),
              4.0 * figure::kOcclusionSlack + 1e-12);
  EXPECT_NEAR(Length(runs[0].points) + Length(runs[1].points), 2.0 * std::numbers::pi, 1e-5);
  for (const VisibilityRun& run : runs) {
    EXPECT_NEAR(run.points.front().dot(e), 0.0, 2.0 * figure::kOcclusionSlack);
    EXPECT_NEAR(run.points.back().dot(e), 0.0, 2.0 * figure::kOcclusionSlack);
  }
}

TEST(HiddenLines, ASmallCircleInFrontHasNoFarPart) {
  const figure::Figure f = SphereFigure(50.0, 20.0);
  const figure::Point e = figure::BasisOf(f.views[0].camera).toward_viewer;
  const std::vector<VisibilityRun> runs = SplitByVisibility(f, Circle(e, 0.3, 400));
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_FALSE(runs[0].hidden);
  // And about −e: wholly hidden.
  const std::vector<VisibilityRun> back = SplitByVisibility(f, Circle(-e, 0.3, 400));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].hidden);
}

// A circle tangent to the silhouette from the front touches it at one point: it stays one
// visible run (no flicker of tiny parts), and so does one sampled so that a vertex lies on the
// silhouette.
TEST(HiddenLines, ACurveTangentToTheSilhouetteIsNotSplit) {
  const figure::Figure f = SphereFigure(50.0, 20.0);
  const figure::Point e = figure::BasisOf(f.views[0].camera).toward_viewer;
  for (int n : {400, 401, 1000}) {
    const std::vector<VisibilityRun> runs =
        SplitByVisibility(f, Circle(e, 0.25 * std::numbers::pi, n));
    // Polar angle π/4 about e: every point has n·e = cos(π/4) > 0. Now the tangent one: a circle
    // of radius π/4 about a point at π/4 from the silhouette.
    ASSERT_EQ(runs.size(), 1u);
    const figure::Point towards_limb =
        (std::cos(0.25 * std::numbers::pi) * e +
         std::sin(0.25 * std::numbers::pi) * e.cross(figure::Point::UnitZ()).normalized());
    const std::vector<VisibilityRun> tangent =
        SplitByVisibility(f, Circle(towards_limb, 0.25 * std::numbers::pi, n));
    ASSERT_EQ(tangent.size(), 1u) << n << " points";
    EXPECT_FALSE(tangent[0].hidden);
  }
}

// Off the sphere (an axis arrow): hidden only behind the silhouette's disc.
TEST(HiddenLines, PointsOffTheSphereAreHiddenOnlyBehindItsDisc) {
  const figure::Figure f = SphereFigure(0.0, 0.0);               // looking from +x
  EXPECT_FALSE(figure::HiddenBySphere(f, 0, {2.0, 0.0, 0.0}));   // in front
  EXPECT_TRUE(figure::HiddenBySphere(f, 0, {-2.0, 0.0, 0.0}));   // behind, inside the disc
  EXPECT_FALSE(figure::HiddenBySphere(f, 0, {-2.0, 1.5, 0.0}));  // behind, outside the disc
  EXPECT_FALSE(figure::HiddenBySphere(f, figure::kPageFrame, {-2.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace gyrophase::vector
