#pragma once
// Text layout with FreeType, shared by figure builders (to measure labels and lay out legends)
// and by the renderer (to place glyphs). Layout is unhinted and in units of the font size
// (em), so a label has the same shape at every size and resolution.
//
// Fonts: DejaVu (Debian package fonts-dejavu-core) found at run time in `directory`; a missing
// file throws InputError naming the file and the package.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "figure/figure.h"

struct FT_FaceRec_;  // FreeType's face record; FT_Face is FT_FaceRec_*.

namespace gyrophase::figure {

inline constexpr const char* kDejaVuDirectory = "/usr/share/fonts/truetype/dejavu";

struct FontMetrics {
  double ascender = 0.0;    // em, above the baseline
  double descender = 0.0;   // em, negative: below the baseline
  double cap_height = 0.0;  // em
};

struct PlacedGlyph {
  std::uint32_t glyph_index = 0;
  double x_em = 0.0;  // pen position of the glyph origin along the baseline
};

struct GlyphRun {
  std::vector<PlacedGlyph> glyphs;
  double advance_em = 0.0;  // total advance (the text's width)
  FontMetrics metrics;
};

// Unicode code points of a UTF-8 string; malformed sequences become U+FFFD.
std::u32string DecodeUtf8(std::string_view utf8);

// Offset (em) from the anchor to the pen origin of the first glyph for an alignment:
// x = −{0, advance/2, advance}; y = −{0, descender, cap height/2, cap height}.
double AlignmentOffsetX(HAlign align, const GlyphRun& run);
double AlignmentOffsetY(VAlign align, const GlyphRun& run);

class FontSet {
 public:
  explicit FontSet(std::filesystem::path directory = kDejaVuDirectory);
  ~FontSet();
  FontSet(const FontSet&) = delete;
  FontSet& operator=(const FontSet&) = delete;

  // Glyphs with kerning; a code point the font lacks becomes its .notdef glyph.
  GlyphRun Layout(Font font, std::string_view utf8) const;
  // The FreeType face of a font (loaded on first use), for rasterisers.
  FT_FaceRec_* Face(Font font) const;
  // "FreeType 2.12.1; DejaVuSans.ttf …": part of a rendering environment's identity.
  std::string Describe() const;

  static const char* FileName(Font font);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gyrophase::figure
