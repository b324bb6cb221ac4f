// Comparison metrics and the diff image: each kind of change a figure can suffer (one pixel,
// a recoloured orbit, an orbit moved by one pixel, a changed label) fails and is located.

#include "regress/image_comparison.h"

#include <gtest/gtest.h>

#include "model/error.h"
#include "synthetic_images.h"

namespace gyrophase::regress {
namespace {

using namespace testing;

// Anti-aliased strokes touch pixels up to width/2 + ½ px from the curve (synthetic_images.h);
// a box within one more pixel of that is "located".
constexpr int kStrokeReachPx = 2;

bool Contains(const PixelBox& outer, const PixelBox& inner) {
  return outer.x0 <= inner.x0 && outer.y0 <= inner.y0 && inner.x1 <= outer.x1 &&
         inner.y1 <= outer.y1;
}

PixelBox OrbitBox(double dx_min, double dx_max) {
  const int reach = static_cast<int>(kOrbitR + kOrbitWidth / 2) + kStrokeReachPx;
  return {static_cast<int>(kOrbitX + dx_min) - reach, static_cast<int>(kOrbitY) - reach,
          static_cast<int>(kOrbitX + dx_max) + reach + 1, static_cast<int>(kOrbitY) + reach + 1};
}

TEST(CompareImages, IdenticalImages) {
  const figure::Image a = TestFigure();
  const ImageComparison c = CompareImages(a, a);
  EXPECT_TRUE(c.pixels_equal);
  EXPECT_TRUE(c.same_size);
  EXPECT_EQ(c.changed_pixels, 0u);
  EXPECT_EQ(c.pixels_over_threshold, 0u);
  EXPECT_EQ(c.max_difference, 0);
  EXPECT_TRUE(c.changed_box.Empty());
  EXPECT_EQ(c.luma_distance, 0);
  EXPECT_EQ(c.colour_distance, 0);
}

TEST(CompareImages, OnePixelChangeIsFoundExactly) {
  const figure::Image golden = TestFigure();
  figure::Image fresh = golden;
  const int x = 250, y = 200;  // a white pixel away from every stroke
  ASSERT_EQ(golden.Pixel(x, y)[0], 255);
  fresh.rgba[4 * (y * fresh.width + x) + 2] = 0;  // white -> yellow
  const ImageComparison c = CompareImages(fresh, golden);
  EXPECT_FALSE(c.pixels_equal);
  EXPECT_EQ(c.changed_pixels, 1u);
  EXPECT_EQ(c.pixels_over_threshold, 1u);
  EXPECT_DOUBLE_EQ(c.fraction_over_threshold, 1.0 / (kFigureWidth * kFigureHeight));
  EXPECT_EQ(c.max_difference, 255);
  EXPECT_EQ(c.changed_box, (PixelBox{x, y, x + 1, y + 1}));
}

TEST(CompareImages, SmallDifferencesAreChangedButNotOverTheThreshold) {
  const figure::Image golden = TestFigure();
  figure::Image fresh = golden;
  fresh.rgba[4 * (5 * fresh.width + 5)] -= kDefaultDifferenceThreshold;  // exactly the threshold
  const ImageComparison c = CompareImages(fresh, golden);
  EXPECT_FALSE(c.pixels_equal);
  EXPECT_EQ(c.changed_pixels, 1u);
  EXPECT_EQ(c.pixels_over_threshold, 0u);
  EXPECT_EQ(c.max_difference, kDefaultDifferenceThreshold);
  const ImageComparison strict = CompareImages(fresh, golden, {.threshold = 0});
  EXPECT_EQ(strict.pixels_over_threshold, 1u);
}

TEST(CompareImages, RecolouredOrbitFailsAndIsLocated) {
  const figure::Image golden = TestFigure();
  const figure::Image fresh = TestFigure({.orbit_colour = {30, 160, 60}});
  const ImageComparison c = CompareImages(fresh, golden);
  EXPECT_FALSE(c.pixels_equal);
  EXPECT_GT(c.pixels_over_threshold, 0u);
  EXPECT_TRUE(Contains(OrbitBox(0, 0), c.changed_box));
  // The whole ring changed, so the box spans it (within the anti-aliased fringe).
  EXPECT_GE(c.changed_box.x1 - c.changed_box.x0, 2 * kOrbitR);
}

TEST(CompareImages, OrbitMovedByOnePixelFailsAndIsLocated) {
  const figure::Image golden = TestFigure();
  const figure::Image fresh = TestFigure({.orbit_dx = 1.0});
  const ImageComparison c = CompareImages(fresh, golden);
  EXPECT_FALSE(c.pixels_equal);
  EXPECT_TRUE(Contains(OrbitBox(0, 1), c.changed_box));
  // A one-pixel shift of a 2 px ring changes its left and right flanks by far more than the
  // threshold: many pixels, though a small fraction of the figure (a global RMS would be tiny).
  EXPECT_GT(c.pixels_over_threshold, 50u);
  EXPECT_LT(c.fraction_over_threshold, 0.02);
  EXPECT_GT(c.max_difference, 100);
}

TEST(CompareImages, ChangedLabelFailsAndIsLocated) {
  const figure::Image golden = TestFigure();
  const figure::Image fresh = TestFigure({.label = "U = 0.60"});
  const ImageComparison c = CompareImages(fresh, golden);
  EXPECT_FALSE(c.pixels_equal);
  EXPECT_GT(c.pixels_over_threshold, 0u);
  // Only the changed glyph moves: the box lies within the label's line of text.
  const PixelBox label_line = {kLabelX, kLabelY - kLabelSize, kLabelX + 8 * kLabelSize,
                               kLabelY + kLabelSize / 3};
  EXPECT_TRUE(Contains(label_line, c.changed_box));
  EXPECT_GT(c.changed_box.x0, kLabelX + 3 * kLabelSize / 2);  // "U = 0." is unchanged
}

TEST(CompareImages, DifferentSizesCountTheMissingArea) {
  const figure::Image golden = Canvas(10, 10);
  const figure::Image fresh = Canvas(12, 10);
  const ImageComparison c = CompareImages(fresh, golden);
  EXPECT_FALSE(c.same_size);
  EXPECT_FALSE(c.pixels_equal);
  EXPECT_EQ(c.changed_pixels, 20u);
  EXPECT_EQ(c.changed_box, (PixelBox{10, 0, 12, 10}));
}

TEST(CompareImages, CrossedExtentsAreDifferentSizesWithoutPixelWork) {
  // The union extent would be 100000 × 100000 px, pixels of neither image.
  const figure::Image wide = Canvas(100000, 1);
  const figure::Image tall = Canvas(1, 100000);
  const ImageComparison c = CompareImages(wide, tall);
  EXPECT_FALSE(c.same_size);
  EXPECT_FALSE(c.pixels_compared);
  EXPECT_FALSE(c.pixels_equal);
  EXPECT_EQ(c.changed_pixels, 0u);
  EXPECT_EQ(c.pixels_over_threshold, 0u);
  EXPECT_TRUE(c.changed_box.Empty());
  EXPECT_EQ(ZoomOnChange(c).factor, 1);
  EXPECT_THROW(DiffImage(wide, tall, c), InputError);
  EXPECT_NE(Describe(c).find("not compared (different sizes"), std::string::npos) << Describe(c);
  // One containing the other is still compared pixel by pixel.
  EXPECT_TRUE(CompareImages(Canvas(12, 10), Canvas(10, 10)).pixels_compared);
}

TEST(CompareImages, RejectsBadThreshold) {
  const figure::Image a = Canvas(2, 2);
  EXPECT_THROW(CompareImages(a, a, {.threshold = 255}), InputError);
  EXPECT_THROW(CompareImages(a, a, {.threshold = -1}), InputError);
}

TEST(DiffImage, HighlightsChangesOverAFadedCopy) {
  const figure::Image golden = TestFigure();
  figure::Image fresh = golden;
  const int x = 250, y = 200;
  fresh.rgba[4 * (y * fresh.width + x) + 2] = 0;
  const ImageComparison c = CompareImages(fresh, golden);
  const figure::Image diff = DiffImage(fresh, golden, c);
  ASSERT_EQ(diff.width, golden.width);
  const std::uint8_t* changed = diff.Pixel(x, y);
  EXPECT_EQ((std::array{changed[0], changed[1], changed[2]}),
            (std::array<std::uint8_t, 3>{230, 0, 200}));
  // The box outline, 2 px outside the box: blue.
  EXPECT_EQ(diff.Pixel(x - 3, y)[2], 255);
  EXPECT_EQ(diff.Pixel(x - 3, y)[0], 0);
  // Unchanged pixels: grey 255 − ¼ (255 − Y) (a half-covered frame pixel here), white stays.
  const int frame = golden.Pixel(10, 50)[0];
  ASSERT_LT(frame, 200);
  EXPECT_NEAR(diff.Pixel(10, 50)[0], 255 - 0.25 * (255 - frame), 0.5);
  EXPECT_EQ(diff.Pixel(250, 50)[0], 255);
}

TEST(Zoom, MagnifiesASmallChange) {
  const figure::Image golden = TestFigure();
  figure::Image fresh = golden;
  fresh.rgba[4 * (200 * fresh.width + 250) + 2] = 0;
  const ImageComparison c = CompareImages(fresh, golden);
  const Zoom zoom = ZoomOnChange(c);
  EXPECT_EQ(zoom.box, (PixelBox{246, 196, 255, 205}));  // 4 px margin each side
  EXPECT_EQ(zoom.factor, kMaxZoomFactor);
  const figure::Image crop = CropAndMagnify(fresh, zoom.box, zoom.factor);
  EXPECT_EQ(crop.width, 9 * kMaxZoomFactor);
  EXPECT_EQ(crop.Pixel(4 * kMaxZoomFactor, 4 * kMaxZoomFactor)[2], 0);  // the changed pixel
}

}  // namespace
}  // namespace gyrophase::regress
