// The page geometry of label placement, against distances and positions worked out by hand.
#include "plot/label_placement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gyrophase::plot {
namespace {

constexpr double kExact = 1e-12;

figure::PagePoint At(double x, double y) { return {x, y, 0.0}; }

TEST(LabelPlacement, DistanceToSegmentIsToTheNearestPointOfIt) {
  const PageSegment s{At(0.0, 0.0), At(10.0, 0.0)};
  EXPECT_NEAR(DistanceToSegment(At(4.0, 3.0), s), 3.0, kExact);     // above the inside
  EXPECT_NEAR(DistanceToSegment(At(13.0, 4.0), s), 5.0, kExact);    // beyond b: to b
  EXPECT_NEAR(DistanceToSegment(At(-6.0, -8.0), s), 10.0, kExact);  // before a: to a
  EXPECT_NEAR(DistanceToSegment(At(7.0, 0.0), s), 0.0, kExact);
  const PageSegment diagonal{At(0.0, 0.0), At(4.0, 4.0)};
  EXPECT_NEAR(DistanceToSegment(At(0.0, 4.0), diagonal), std::sqrt(8.0), kExact);
  const PageSegment point{At(1.0, 1.0), At(1.0, 1.0)};  // zero length: to its point
  EXPECT_NEAR(DistanceToSegment(At(4.0, 5.0), point), 5.0, kExact);
}

TEST(LabelPlacement, DistanceToBoxIsZeroInsideAndToTheNearestEdgeOrCorner) {
  const figure::Rect box{10.0, 20.0, 30.0, 40.0};  // x in [10, 40], y in [20, 60]
  EXPECT_EQ(DistanceToBox(At(25.0, 30.0), box), 0.0);
  EXPECT_EQ(DistanceToBox(At(10.0, 60.0), box), 0.0);            // on a corner
  EXPECT_NEAR(DistanceToBox(At(25.0, 65.0), box), 5.0, kExact);  // above the top edge
  EXPECT_NEAR(DistanceToBox(At(2.0, 40.0), box), 8.0, kExact);   // left of the left edge
  EXPECT_NEAR(DistanceToBox(At(43.0, 16.0), box), 5.0, kExact);  // off the bottom-right corner
  EXPECT_NEAR(PageDistance(At(1.0, 2.0), At(4.0, 6.0)), 5.0, kExact);
}

TEST(LabelPlacement, ALabelGoesBeyondTheTipUnlessThatCrowdsAnotherArrow) {
  const PageSegment arrow{At(0.0, 0.0), At(10.0, 0.0)};
  const figure::PagePoint beyond = LabelAtTip(arrow, {}, {}, 5.0, 7.0);
  EXPECT_NEAR(beyond.x_pt, 15.0, kExact);
  EXPECT_NEAR(beyond.y_pt, 0.0, kExact);
  // An arrow just past the tip, below it: the label goes beside the tip, above (the side away).
  const std::vector<PageSegment> below{{At(12.0, -3.0), At(20.0, -3.0)}};
  const figure::PagePoint above = LabelAtTip(arrow, below, {}, 5.0, 7.0);
  EXPECT_NEAR(above.x_pt, 10.0, kExact);
  EXPECT_NEAR(above.y_pt, 5.0, kExact);
  // An earlier label above the tip: the label goes below it.
  const figure::PagePoint under = LabelAtTip(arrow, {}, {At(14.0, 3.0)}, 5.0, 7.0);
  EXPECT_NEAR(under.x_pt, 10.0, kExact);
  EXPECT_NEAR(under.y_pt, -5.0, kExact);
  // An arrow of zero length: its label goes up the page.
  const figure::PagePoint up = LabelAtTip({At(2.0, 3.0), At(2.0, 3.0)}, {}, {}, 5.0, 7.0);
  EXPECT_NEAR(up.x_pt, 2.0, kExact);
  EXPECT_NEAR(up.y_pt, 8.0, kExact);
}

// Camera on the +x axis (azimuth 0, elevation 0): depth = x, page = (50 + 50 y, 50 + 50 z) on a
// 100 pt square viewport with half extent 1 (view.h).
TEST(LabelPlacement, FrontPointIsTheNearestToTheViewerThatKeepsClear) {
  const figure::View view{figure::Camera{0.0, 0.0, figure::Point::Zero(), 1.0},
                          figure::Rect{0.0, 0.0, 100.0, 100.0}};
  const std::vector<figure::Point> points = {
      {1.0, 0.0, 0.0}, {0.8, 0.6, 0.0}, {0.6, 0.8, 0.0}};             // page x 50, 80, 90; y 50
  const std::vector<figure::Point> centre = {figure::Point::Zero()};  // page (50, 50)
  EXPECT_EQ(FrontPointAwayFrom(view, points, {}, 10.0), 0);
  EXPECT_EQ(FrontPointAwayFrom(view, points, centre, 10.0), 1);
  EXPECT_EQ(FrontPointAwayFrom(view, points, centre, 35.0), 2);
  EXPECT_EQ(FrontPointAwayFrom(view, points, centre, 50.0), -1);
  EXPECT_EQ(FrontPointAwayFrom(view, points, {}, 0.0, 1), 1);  // only the middle point is tried
  const std::vector<figure::Point> beside_second = {{0.0, 0.7, 0.0}};  // page (85, 50)
  EXPECT_EQ(FrontPointAwayFrom(view, points, centre, 10.0, 0, beside_second, 20.0), -1);
  EXPECT_EQ(FrontPointAwayFrom(view, points, centre, 10.0, 0, beside_second, 4.0), 1);
}

}  // namespace
}  // namespace gyrophase::plot
