#include "png_variants.h"

#include <png.h>

#include <stdexcept>

namespace gyrophase::regress::testing {

std::vector<std::uint8_t> EncodeWithLibpng(const figure::Image& image, const PngEncoding& e) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<std::uint8_t> bytes;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng failed to encode the test image");
  }
  png_set_write_fn(
      png, &bytes,
      [](png_structp p, png_bytep data, png_size_t n) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(p));
        out->insert(out->end(), data, data + n);
      },
      [](png_structp) {});
  png_set_compression_level(png, e.zlib_level);
  if (e.filters >= 0) png_set_filter(png, PNG_FILTER_TYPE_BASE, e.filters);
  png_set_IHDR(png, info, image.width, image.height, 8,
               e.rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
               e.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  if (e.gamma_chunk) png_set_gAMA(png, info, 1.0 / 2.2);
  std::vector<png_text> chunks(e.text.size());
  for (std::size_t i = 0; i < e.text.size(); ++i) {
    chunks[i].compression =
        e.compressed_text ? PNG_TEXT_COMPRESSION_zTXt : PNG_TEXT_COMPRESSION_NONE;
    chunks[i].key = const_cast<char*>(e.text[i].first.c_str());
    chunks[i].text = const_cast<char*>(e.text[i].second.c_str());
  }
  if (!chunks.empty()) png_set_text(png, info, chunks.data(), int(chunks.size()));
  png_write_info(png, info);
  if (e.rgb) png_set_filler(png, 0, PNG_FILLER_AFTER);  // the input rows stay RGBA
  const int passes = png_set_interlace_handling(png);
  for (int pass = 0; pass < passes; ++pass)
    for (int y = 0; y < image.height; ++y)
      png_write_row(png, const_cast<png_bytep>(image.Pixel(0, y)));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return bytes;
}

}  // namespace gyrophase::regress::testing
