// Perceptual hashes: stable under small changes, far apart for different images, and the
// colour variant sees what luminance misses.

#include "regress/perceptual_hash.h"

#include <gtest/gtest.h>

#include "model/error.h"
#include "synthetic_images.h"

namespace gyrophase::regress {
namespace {

using namespace testing;

// Bits of 256 that may flip for a change too small to see at a glance (one pixel, or a ring
// moved by one pixel in a 320 × 240 figure): such changes move the 64 × 64 resampled image
// by about 1 % of full scale locally, which shifts only coefficients near the median.
constexpr int kSmallChangeBits = 24;
// Unrelated images: about half of the bits differ (128); a quarter is a safe lower bound.
constexpr int kUnrelatedBits = 64;

TEST(PerceptualHash, FlatImagesHashToZero) {
  const PerceptualHash h = ComputePerceptualHash(Canvas(37, 11));
  EXPECT_EQ(h.luma, (DctHash{}));
  for (const DctHash& c : h.colour) EXPECT_EQ(c, (DctHash{}));
}

TEST(PerceptualHash, SmallChangesMoveItLittle) {
  const PerceptualHash base = ComputePerceptualHash(TestFigure());
  figure::Image poked = TestFigure();
  poked.rgba[4 * (200 * poked.width + 250) + 2] = 0;
  const PerceptualHash one_pixel = ComputePerceptualHash(poked);
  const PerceptualHash moved = ComputePerceptualHash(TestFigure({.orbit_dx = 1.0}));
  EXPECT_LE(HammingDistance(base.luma, one_pixel.luma), kSmallChangeBits);
  EXPECT_LE(HammingDistance(base.luma, moved.luma), kSmallChangeBits);
  EXPECT_GT(HammingDistance(base.luma, moved.luma), 0);  // yet it does notice the move
}

TEST(PerceptualHash, UnrelatedImagesAreFarApart) {
  figure::Image other = Canvas(kFigureWidth, kFigureHeight);
  DrawCircle(other, 60, 60, 40, 8, kBlack);
  DrawLine(other, 150, 200, 300, 20, 6, kBlack);
  EXPECT_GE(
      HammingDistance(ComputePerceptualHash(TestFigure()).luma, ComputePerceptualHash(other).luma),
      kUnrelatedBits);
}

TEST(PerceptualHash, ColourVariantSeesEqualLuminanceRecolouring) {
  // Blue (30, 60, 200) -> a grey of the same Rec. 709 luminance: the luminance image is nearly
  // unchanged, the R, G, B images are not.
  const double y = 0.2126 * 30 + 0.7152 * 60 + 0.0722 * 200;
  const auto grey = static_cast<std::uint8_t>(y + 0.5);
  const PerceptualHash blue = ComputePerceptualHash(TestFigure());
  const PerceptualHash recoloured =
      ComputePerceptualHash(TestFigure({.orbit_colour = {grey, grey, grey}}));
  const int luma = HammingDistance(blue.luma, recoloured.luma);
  const int colour = HammingDistance(blue.colour, recoloured.colour);
  EXPECT_LE(luma, kSmallChangeBits);
  EXPECT_GT(colour, 3 * luma);
}

TEST(PerceptualHash, DoesNotDependOnResolution) {
  // The same drawing at twice the resolution: area resampling to 64 × 64 sees nearly the same.
  figure::Image small = Canvas(160, 120), large = Canvas(320, 240);
  DrawCircle(small, 80, 60, 30, 4, kBlack);
  DrawCircle(large, 160, 120, 60, 8, kBlack);
  EXPECT_LE(HammingDistance(ComputePerceptualHash(small).luma, ComputePerceptualHash(large).luma),
            kSmallChangeBits);
}

TEST(PerceptualHash, HexRoundTrip) {
  const PerceptualHash h = ComputePerceptualHash(TestFigure());
  const std::string hex = ToHex(h.luma);
  EXPECT_EQ(hex.size(), 64u);
  EXPECT_EQ(ParseDctHash(hex, "test"), h.luma);
  EXPECT_EQ(ToHex(h.colour).size(), 192u);
  EXPECT_THROW(ParseDctHash("xyz", "test"), InputError);
  EXPECT_THROW(ParseDctHash(std::string(64, 'G'), "test"), InputError);
}

}  // namespace
}  // namespace gyrophase::regress
