#pragma once
// Glyph bitmaps rasterised once per render with FreeType (unhinted, 8-bit coverage) and packed
// into one single-channel atlas (shelf packing, 1 px gutters).

#include <compare>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "figure/text_layout.h"

namespace gyrophase::render {

struct GlyphKey {
  figure::Font font = figure::Font::kSans;
  std::uint32_t glyph_index = 0;
  long size_26_6 = 0;  // pixel size in 1/64 px
  auto operator<=>(const GlyphKey&) const = default;
};

struct AtlasGlyph {
  int x = 0;  // top-left texel of the bitmap in the atlas
  int y = 0;
  int width = 0;
  int rows = 0;
  int left = 0;  // bitmap offset from the pen origin, px (x right, y up to the top row)
  int top = 0;
};

class GlyphAtlas {
 public:
  GlyphAtlas(const figure::FontSet& fonts, const std::set<GlyphKey>& keys);

  const AtlasGlyph& Find(const GlyphKey& key) const { return glyphs_.at(key); }
  int width() const { return width_; }
  int height() const { return height_; }
  // Coverage, atlas row y at offset y · width.
  const std::vector<std::uint8_t>& coverage() const { return coverage_; }

 private:
  std::map<GlyphKey, AtlasGlyph> glyphs_;
  int width_ = 1;
  int height_ = 1;
  std::vector<std::uint8_t> coverage_;
};

}  // namespace gyrophase::render
