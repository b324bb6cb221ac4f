// io/png.h writes the fewest channels that keep every pixel. Oracle: the PNG specification's
// IHDR layout (colour type at byte 25 of the file: 0 grey, 2 RGB, 4 grey + alpha, 6 RGBA) and
// the round trip, which must give back exactly the pixels written. The images are built by hand
// so that one pixel decides each case, in the first row, the last row and the middle.

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "io/png.h"

namespace gyrophase::io {
namespace {

// A width × height image of a grey ramp (R = G = B), opaque.
figure::Image GreyRamp(int width, int height) {
  figure::Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(4 * static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &image.rgba[4 * (static_cast<std::size_t>(y) * width + x)];
      const auto v = static_cast<std::uint8_t>((7 * x + 13 * y) % 256);
      p[0] = p[1] = p[2] = v;
      p[3] = 255;
    }
  return image;
}

int ColourType(const std::vector<std::uint8_t>& png) {
  // 8-byte signature, IHDR length (4) and type (4), width (4), height (4), bit depth (1).
  return png.at(25);
}

struct Case {
  int x, y;         // the pixel changed
  int channel;      // 1: green (a colour), 3: alpha
  int colour_type;  // expected IHDR colour type
};

TEST(PngChannels, TheFewestChannelsThatKeepEveryPixelAndAnExactRoundTrip) {
  constexpr int kWidth = 37, kHeight = 23;
  const std::vector<Case> cases = {
      {-1, -1, 0, 0},                   // grey and opaque everywhere: grey
      {0, 0, 1, 2},                     // one coloured pixel, first row: RGB
      {kWidth - 1, kHeight - 1, 1, 2},  // ... last pixel
      {18, 11, 3, 4},                   // one translucent grey pixel: grey + alpha
      {kWidth - 1, kHeight - 1, 3, 4},  // ... last pixel
  };
  for (const Case& c : cases) {
    figure::Image image = GreyRamp(kWidth, kHeight);
    if (c.x >= 0) {
      std::uint8_t* p = &image.rgba[4 * (static_cast<std::size_t>(c.y) * kWidth + c.x)];
      p[c.channel] = static_cast<std::uint8_t>(p[c.channel] ^ 0x5A);
    }
    const std::vector<std::uint8_t> png = EncodePng(image, {{"Software", "test"}});
    EXPECT_EQ(ColourType(png), c.colour_type) << c.x << "," << c.y << " channel " << c.channel;
    EXPECT_TRUE(DecodePng(png, "round trip").image == image)
        << c.x << "," << c.y << " channel " << c.channel;
  }
  // Colour and translucency together: RGBA.
  figure::Image both = GreyRamp(kWidth, kHeight);
  both.rgba[4 * 5 + 1] ^= 0x11;
  both.rgba[4 * (kWidth * 9 + 30) + 3] = 17;
  const std::vector<std::uint8_t> png = EncodePng(both, {});
  EXPECT_EQ(ColourType(png), 6);
  EXPECT_TRUE(DecodePng(png, "round trip").image == both);
}

// The row encoder with its channels chosen first (for a render's rows as they come) writes
// EncodePng's file when the rows fit them, and refuses, for good, a row they would not keep.
TEST(PngChannels, ARowEncoderRefusesARowItsChannelsWouldNotKeep) {
  constexpr int kWidth = 37, kHeight = 23;
  const figure::Image grey = GreyRamp(kWidth, kHeight);
  PngRowEncoder encoder(kWidth, kHeight, {true, true}, {{"Software", "test"}});
  for (int y = 0; y < kHeight; ++y) ASSERT_TRUE(encoder.Row(grey.Pixel(0, y)));
  EXPECT_THROW(encoder.Row(grey.Pixel(0, 0)), std::logic_error);  // a row beyond the height
  EXPECT_EQ(encoder.Finish(), EncodePng(grey, {{"Software", "test"}}));

  figure::Image coloured = grey;
  coloured.rgba[4 * (kWidth * 7 + 3) + 2] ^= 0x40;  // row 7 has a colour
  PngRowEncoder refusing(kWidth, kHeight, {true, true}, {});
  for (int y = 0; y < 7; ++y) EXPECT_TRUE(refusing.Row(coloured.Pixel(0, y)));
  EXPECT_FALSE(refusing.Row(coloured.Pixel(0, 7)));
  EXPECT_FALSE(refusing.Row(coloured.Pixel(0, 8)));  // spent
  EXPECT_THROW(refusing.Finish(), std::logic_error);

  figure::Image translucent = grey;
  translucent.rgba[4 * (kWidth * 22 + 36) + 3] = 200;  // the last pixel
  PngRowEncoder opaque(kWidth, kHeight, {true, true}, {});
  for (int y = 0; y < kHeight - 1; ++y) EXPECT_TRUE(opaque.Row(translucent.Pixel(0, y)));
  EXPECT_FALSE(opaque.Row(translucent.Pixel(0, kHeight - 1)));
  // An RGBA encoder keeps every row.
  PngRowEncoder rgba(kWidth, kHeight, {false, false}, {});
  for (int y = 0; y < kHeight; ++y) EXPECT_TRUE(rgba.Row(translucent.Pixel(0, y)));
  EXPECT_TRUE(DecodePng(rgba.Finish(), "rgba").image == translucent);
}

}  // namespace
}  // namespace gyrophase::io
