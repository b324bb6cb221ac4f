#include "render/glyph_atlas.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace gyrophase::render {
namespace {

constexpr int kAtlasWidth = 1024;
constexpr int kGutter = 1;

struct Bitmap {
  AtlasGlyph placement;
  std::vector<std::uint8_t> pixels;  // rows × width, top row first
};

Bitmap Rasterise(const figure::FontSet& fonts, const GlyphKey& key) {
  FT_Face face = fonts.Face(key.font);
  if (FT_Set_Char_Size(face, 0, key.size_26_6, 72, 72) != 0 ||
      FT_Load_Glyph(face, key.glyph_index, FT_LOAD_NO_HINTING | FT_LOAD_RENDER) != 0) {
    throw std::runtime_error("FreeType cannot rasterise glyph " + std::to_string(key.glyph_index));
  }
  const FT_Bitmap& bitmap = face->glyph->bitmap;
  Bitmap out;
  out.placement.width = static_cast<int>(bitmap.width);
  out.placement.rows = static_cast<int>(bitmap.rows);
  out.placement.left = face->glyph->bitmap_left;
  out.placement.top = face->glyph->bitmap_top;
  out.pixels.resize(static_cast<std::size_t>(out.placement.width) * out.placement.rows);
  for (int row = 0; row < out.placement.rows; ++row) {
    std::memcpy(out.pixels.data() + static_cast<std::size_t>(row) * out.placement.width,
                bitmap.buffer + static_cast<std::ptrdiff_t>(row) * bitmap.pitch,
                static_cast<std::size_t>(out.placement.width));
  }
  return out;
}

}  // namespace

GlyphAtlas::GlyphAtlas(const figure::FontSet& fonts, const std::set<GlyphKey>& keys) {
  std::vector<std::pair<GlyphKey, Bitmap>> bitmaps;
  for (const GlyphKey& key : keys) bitmaps.emplace_back(key, Rasterise(fonts, key));
  int widest = 0;
  for (const auto& [key, bitmap] : bitmaps) widest = std::max(widest, bitmap.placement.width);
  width_ = std::max(kAtlasWidth, widest + 2 * kGutter);
  // Shelf packing in key order (deterministic).
  int x = kGutter, y = kGutter, shelf = 0;
  for (auto& [key, bitmap] : bitmaps) {
    if (x + bitmap.placement.width + kGutter > width_) {
      x = kGutter;
      y += shelf + kGutter;
      shelf = 0;
    }
    bitmap.placement.x = x;
    bitmap.placement.y = y;
    x += bitmap.placement.width + kGutter;
    shelf = std::max(shelf, bitmap.placement.rows);
  }
  height_ = std::max(1, y + shelf + kGutter);
  coverage_.assign(static_cast<std::size_t>(width_) * height_, 0);
  for (const auto& [key, bitmap] : bitmaps) {
    const AtlasGlyph& g = bitmap.placement;
    for (int row = 0; row < g.rows; ++row) {
      std::memcpy(coverage_.data() + static_cast<std::size_t>(g.y + row) * width_ + g.x,
                  bitmap.pixels.data() + static_cast<std::size_t>(row) * g.width,
                  static_cast<std::size_t>(g.width));
    }
    glyphs_.emplace(key, g);
  }
}

}  // namespace gyrophase::render
