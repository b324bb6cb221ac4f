#pragma once
// The same pixels encoded in different ways with libpng directly (not through io/png.h), to
// test that the pixel hash depends on the pixels only.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "regress/image.h"

namespace gyrophase::regress::testing {

struct PngEncoding {
  int zlib_level = 6;       // 0..9
  int filters = -1;         // PNG_FILTER_* mask; -1: libpng's default
  bool interlaced = false;  // Adam7
  bool rgb = false;         // drop the alpha channel (opaque images only)
  std::vector<std::pair<std::string, std::string>> text = {};  // tEXt chunks
  bool compressed_text = false;                                // zTXt instead of tEXt
  bool gamma_chunk = false;  // a gAMA chunk (decoders here ignore it)
};

std::vector<std::uint8_t> EncodeWithLibpng(const figure::Image& image, const PngEncoding& encoding);

}  // namespace gyrophase::regress::testing
