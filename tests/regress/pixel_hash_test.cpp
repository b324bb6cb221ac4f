// The pixel hash: the documented canonical form, and independence of the PNG encoding.

#include "regress/pixel_hash.h"

#include <gtest/gtest.h>
#include <png.h>

#include <map>

#include "io/png.h"
#include "io/sha256.h"
#include "model/error.h"
#include "png_variants.h"
#include "synthetic_images.h"

namespace gyrophase::regress {
namespace {

using testing::EncodeWithLibpng;
using testing::PngEncoding;

TEST(Sha256, KnownAnswers) {
  // FIPS 180-2, appendix B.1 and the empty message.
  EXPECT_EQ(io::Sha256Hex(std::span<const std::uint8_t>()),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  const std::string abc = "abc";
  EXPECT_EQ(io::Sha256Hex(std::span(reinterpret_cast<const std::uint8_t*>(abc.data()), abc.size())),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(PixelHash, IsTheSha256OfTheDocumentedCanonicalForm) {
  figure::Image image = testing::Canvas(2, 1);
  image.rgba = {1, 2, 3, 255, 4, 5, 6, 7};
  std::vector<std::uint8_t> form;
  const std::string version = "gyrophase-pixels-v1\n";
  form.insert(form.end(), version.begin(), version.end());
  for (std::uint8_t b : {0, 0, 0, 2, 0, 0, 0, 1}) form.push_back(b);  // width, height
  for (char c : std::string("RGBA8")) form.push_back(static_cast<std::uint8_t>(c));
  form.insert(form.end(), image.rgba.begin(), image.rgba.end());
  EXPECT_EQ(PixelHash(image), io::Sha256Hex(form));
  EXPECT_TRUE(IsPixelHash(PixelHash(image)));
}

TEST(PixelHash, SizeIsPartOfTheHash) {
  figure::Image wide = testing::Canvas(2, 1), tall = testing::Canvas(1, 2);
  ASSERT_EQ(wide.rgba, tall.rgba);
  EXPECT_NE(PixelHash(wide), PixelHash(tall));
}

TEST(PixelHash, FullyTransparentPixelsHashAlike) {
  figure::Image a = testing::Canvas(1, 1), b = testing::Canvas(1, 1);
  a.rgba = {10, 20, 30, 0};
  b.rgba = {0, 0, 0, 0};
  EXPECT_EQ(PixelHash(a), PixelHash(b));
  b.rgba = {0, 0, 0, 1};  // barely visible, but visible: a different image
  EXPECT_NE(PixelHash(a), PixelHash(b));
}

TEST(PixelHash, AnyChangedByteChangesIt) {
  const figure::Image base = testing::TestFigure();
  figure::Image changed = base;
  changed.rgba[4 * (100 * base.width + 50) + 1] ^= 1;  // one channel of one pixel, one level
  EXPECT_NE(PixelHash(base), PixelHash(changed));
}

TEST(PixelHash, RejectsInconsistentImages) {
  figure::Image bad = testing::Canvas(4, 4);
  bad.rgba.pop_back();
  EXPECT_THROW(PixelHash(bad), InputError);
  EXPECT_THROW(PixelHash(figure::Image{}), InputError);
}

// Re-encodings with other zlib levels, filters, interlacing, colour type and ancillary chunks:
// different files, the same decoded pixels, the same pixel hash.
TEST(PixelHash, DoesNotDependOnThePngEncoding) {
  const figure::Image figure = testing::TestFigure();
  const std::string reference = PixelHash(figure);
  const std::vector<PngEncoding> encodings = {
      {.zlib_level = 0},
      {.zlib_level = 9},
      {.filters = PNG_FILTER_NONE},
      {.filters = PNG_FILTER_PAETH},
      {.zlib_level = 1, .filters = PNG_ALL_FILTERS},
      {.interlaced = true},
      {.rgb = true},
      {.text = {{"Software", "someone else's encoder"}, {"Comment", "re-encoded"}}},
      {.text = {{"Description", std::string(2000, 'x')}}, .compressed_text = true},
      {.gamma_chunk = true},
  };
  std::map<std::string, std::size_t> file_hashes;  // SHA-256 of the file -> encoding
  for (std::size_t i = 0; i < encodings.size(); ++i) {
    SCOPED_TRACE("encoding " + std::to_string(i));
    const std::vector<std::uint8_t> bytes = EncodeWithLibpng(figure, encodings[i]);
    const figure::Image decoded = io::DecodePng(bytes, "variant.png").image;
    EXPECT_EQ(decoded, figure);
    EXPECT_EQ(PixelHash(decoded), reference);
    // The files themselves all differ (otherwise the test would prove nothing).
    const auto [at, inserted] = file_hashes.emplace(io::Sha256Hex(bytes), i);
    EXPECT_TRUE(inserted) << "the same file as encoding " << at->second;
  }
}

}  // namespace
}  // namespace gyrophase::regress
