#include "synthetic_images.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gyrophase::regress::testing {
namespace {

void Blend(figure::Image& image, int x, int y, double coverage, const Colour& colour) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || coverage <= 0) return;
  coverage = std::min(coverage, 1.0);
  std::uint8_t* p = image.rgba.data() + 4 * (std::size_t(y) * image.width + x);
  for (int c = 0; c < 3; ++c)
    p[c] = static_cast<std::uint8_t>(std::lround(p[c] + coverage * (colour[c] - p[c])));
}

template <typename Distance>
void Stroke(figure::Image& image, double x_min, double y_min, double x_max, double y_max,
            double width_px, const Colour& colour, Distance distance) {
  const double reach = width_px / 2 + 1;
  for (int y = std::max(0, int(std::floor(y_min - reach)));
       y <= std::min(image.height - 1, int(y_max + reach)); ++y)
    for (int x = std::max(0, int(std::floor(x_min - reach)));
         x <= std::min(image.width - 1, int(x_max + reach)); ++x)
      Blend(image, x, y, width_px / 2 + 0.5 - distance(x + 0.5, y + 0.5), colour);
}

}  // namespace

figure::Image Canvas(int width, int height) {
  figure::Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(4 * std::size_t(width) * height, 255);
  return image;
}

void DrawLine(figure::Image& image, double x0, double y0, double x1, double y1, double width_px,
              const Colour& colour) {
  const double dx = x1 - x0, dy = y1 - y0, length2 = dx * dx + dy * dy;
  Stroke(image, std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1), width_px,
         colour, [&](double px, double py) {
           const double t = std::clamp(((px - x0) * dx + (py - y0) * dy) / length2, 0.0, 1.0);
           return std::hypot(px - x0 - t * dx, py - y0 - t * dy);
         });
}

void DrawCircle(figure::Image& image, double cx, double cy, double r, double width_px,
                const Colour& colour) {
  Stroke(image, cx - r, cy - r, cx + r, cy + r, width_px, colour,
         [&](double px, double py) { return std::abs(std::hypot(px - cx, py - cy) - r); });
}

void DrawText(figure::Image& image, const std::string& text, int x, int y, int size_px,
              const Colour& colour) {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FT_Init_FreeType failed");
  const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";  // fonts-dejavu-core
  if (FT_New_Face(library, font, 0, &face) != 0)
    throw std::runtime_error(std::string("cannot load ") + font + " (fonts-dejavu-core)");
  FT_Set_Pixel_Sizes(face, 0, size_px);
  int pen = x;
  for (unsigned char ch : text) {  // ASCII labels only
    if (FT_Load_Char(face, ch, FT_LOAD_RENDER | FT_LOAD_NO_HINTING) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    for (unsigned row = 0; row < g->bitmap.rows; ++row)
      for (unsigned col = 0; col < g->bitmap.width; ++col)
        Blend(image, pen + g->bitmap_left + int(col), y - g->bitmap_top + int(row),
              g->bitmap.buffer[row * g->bitmap.pitch + col] / 255.0, colour);
    pen += int(g->advance.x >> 6);
  }
  FT_Done_Face(face);
  FT_Done_FreeType(library);
}

figure::Image TestFigure(const FigureVariant& v) {
  figure::Image image = Canvas(kFigureWidth, kFigureHeight);
  DrawLine(image, 10, 10, 310, 10, 1, kBlack);  // frame
  DrawLine(image, 10, 230, 310, 230, 1, kBlack);
  DrawLine(image, 10, 10, 10, 230, 1, kBlack);
  DrawLine(image, 310, 10, 310, 230, 1, kBlack);
  DrawLine(image, 30, 120, 290, 120, 1, kBlack);  // axis
  DrawLine(image, 100, 60, 160, 180, 1.5, kRed);  // separatrix-like crossing
  DrawLine(image, 100, 180, 160, 60, 1.5, kRed);
  DrawCircle(image, kOrbitX + v.orbit_dx, kOrbitY, kOrbitR, kOrbitWidth, v.orbit_colour);
  DrawText(image, v.label, kLabelX, kLabelY, kLabelSize, kBlack);
  return image;
}

}  // namespace gyrophase::regress::testing
