#pragma once
// An RGBA8 raster: what the renderer produces and the PNG writer stores.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gyrophase::figure {

// Pixels are 4 bytes (R, G, B, A; straight alpha, sRGB), rows stored top row first, no padding:
// pixel (x, y) with x from the left and y from the top starts at rgba[4 * (y * width + x)].
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  const std::uint8_t* Pixel(int x, int y) const {
    return rgba.data() + 4 * (static_cast<std::size_t>(y) * width + x);
  }
  friend bool operator==(const Image&, const Image&) = default;
};

}  // namespace gyrophase::figure
