// io/png.h on hostile input: a tiny file declaring a huge image is refused from its IHDR,
// before any pixel memory is allocated, with a message naming the file, the size and the limit.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <string>

#include "crafted_png.h"
#include "io/png.h"
#include "model/error.h"

namespace gyrophase::io {
namespace {

std::string DecodeError(const std::vector<std::uint8_t>& bytes, const PngReadLimits& limits) {
  try {
    DecodePng(bytes, "hostile.png", limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

long PeakResidentKiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

TEST(PngLimits, HugeDeclaredSizeIsRefusedBeforeAllocating) {
  const long before = PeakResidentKiB();
  for (const std::uint32_t side : {20000u, 100000u, 0x7fffffffu}) {
    const std::vector<std::uint8_t> bytes = testing::PngDeclaring(side, side);
    ASSERT_LT(bytes.size(), 90u);
    const std::string message = DecodeError(bytes, {});
    const std::string size = std::to_string(side) + " x " + std::to_string(side) + " px";
    EXPECT_NE(message.find("'hostile.png'"), std::string::npos) << message;
    EXPECT_NE(message.find(size), std::string::npos) << message;
    EXPECT_NE(message.find("at most " + std::to_string(kDefaultMaxPngPixels) + " pixels"),
              std::string::npos)
        << message;
  }
  // 20000² RGBA8 would be 1.6 GB; nothing near that was touched.
  EXPECT_LT(PeakResidentKiB() - before, 64 * 1024);
}

TEST(PngLimits, TheLimitIsTheCallersAndExactlyInclusive) {
  const std::vector<std::uint8_t> bytes = testing::PngDeclaring(300, 200);
  EXPECT_NE(DecodeError(bytes, {.max_pixels = 59999}).find("at most 59999 pixels"),
            std::string::npos);
  // At the limit the header passes; the file then fails for its missing pixel data.
  const std::string message = DecodeError(bytes, {.max_pixels = 60000});
  EXPECT_NE(message.find("cannot be decoded"), std::string::npos) << message;
  EXPECT_THROW(DecodePng(bytes, "x.png", {.max_pixels = 0}), InputError);
}

TEST(PngLimits, ImagesWithinTheLimitStillDecode) {
  figure::Image image;
  image.width = 3;
  image.height = 2;
  image.rgba.assign(4 * 6, 200);
  const DecodedPng decoded = DecodePng(EncodePng(image, {}), "small.png", {.max_pixels = 6});
  EXPECT_EQ(decoded.image.width, 3);
  EXPECT_EQ(decoded.image.rgba, image.rgba);
}

}  // namespace
}  // namespace gyrophase::io
