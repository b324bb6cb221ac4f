#include "figure/text_layout.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H

#include <array>
#include <stdexcept>

#include "model/error.h"

namespace gyrophase::figure {

struct FontSet::Impl {
  std::filesystem::path directory;
  FT_Library library = nullptr;
  std::array<FT_Face, 4> faces{};
};

namespace {

constexpr char32_t kReplacement = 0xFFFD;

std::size_t FontIndex(Font font) { return static_cast<std::size_t>(font); }

FontMetrics MetricsOf(FT_Face face) {
  const double em = face->units_per_EM;
  FontMetrics metrics{face->ascender / em, face->descender / em, 0.7};
  const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
  if (os2 != nullptr && os2->version >= 2 && os2->sCapHeight > 0) {
    metrics.cap_height = os2->sCapHeight / em;
  }
  return metrics;
}

}  // namespace

std::u32string DecodeUtf8(std::string_view utf8) {
  std::u32string out;
  std::size_t i = 0;
  while (i < utf8.size()) {
    const auto lead = static_cast<unsigned char>(utf8[i]);
    const int extra = lead < 0x80           ? 0
                      : (lead >> 5) == 0x6  ? 1
                      : (lead >> 4) == 0xE  ? 2
                      : (lead >> 3) == 0x1E ? 3
                                            : -1;
    if (extra < 0 || utf8.size() - i <= static_cast<std::size_t>(extra)) {
      out.push_back(kReplacement);
      ++i;
      continue;
    }
    char32_t code = extra == 0 ? lead : lead & (0x3F >> extra);
    bool valid = true;
    for (int k = 1; k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(utf8[i + static_cast<std::size_t>(k)]);
      valid = valid && (next >> 6) == 0x2;
      code = (code << 6) | (next & 0x3F);
    }
    out.push_back(valid ? code : kReplacement);
    i += valid ? static_cast<std::size_t>(extra) + 1 : 1;
  }
  return out;
}

double AlignmentOffsetX(HAlign align, const GlyphRun& run) {
  switch (align) {
    case HAlign::kLeft:
      return 0.0;
    case HAlign::kCenter:
      return -0.5 * run.advance_em;
    case HAlign::kRight:
      return -run.advance_em;
  }
  return 0.0;
}

double AlignmentOffsetY(VAlign align, const GlyphRun& run) {
  switch (align) {
    case VAlign::kBaseline:
      return 0.0;
    case VAlign::kBottom:
      return -run.metrics.descender;
    case VAlign::kMiddle:
      return -0.5 * run.metrics.cap_height;
    case VAlign::kTop:
      return -run.metrics.cap_height;
  }
  return 0.0;
}

FontSet::FontSet(std::filesystem::path directory) : impl_(std::make_unique<Impl>()) {
  impl_->directory = std::move(directory);
  if (FT_Init_FreeType(&impl_->library) != 0) throw std::runtime_error("FreeType: init failed");
}

FontSet::~FontSet() {
  for (FT_Face face : impl_->faces) {
    if (face != nullptr) FT_Done_Face(face);
  }
  FT_Done_FreeType(impl_->library);
}

const char* FontSet::FileName(Font font) {
  switch (font) {
    case Font::kSans:
      return "DejaVuSans.ttf";
    case Font::kSansOblique:
      return "DejaVuSans-Oblique.ttf";
    case Font::kSerif:
      return "DejaVuSerif.ttf";
    case Font::kSerifItalic:
      return "DejaVuSerif-Italic.ttf";
  }
  return "DejaVuSans.ttf";
}

FT_FaceRec_* FontSet::Face(Font font) const {
  FT_Face& face = impl_->faces[FontIndex(font)];
  if (face == nullptr) {
    const std::filesystem::path path = impl_->directory / FileName(font);
    if (FT_New_Face(impl_->library, path.c_str(), 0, &face) != 0) {
      face = nullptr;
      throw InputError("font file '" + path.string() +
                       "' cannot be read: install the Debian package fonts-dejavu-core, or "
                       "point the font directory option at a folder holding DejaVu fonts");
    }
  }
  return face;
}

GlyphRun FontSet::Layout(Font font, std::string_view utf8) const {
  FT_Face face = Face(font);
  const double em = face->units_per_EM;
  GlyphRun run;
  run.metrics = MetricsOf(face);
  FT_UInt previous = 0;
  double pen = 0.0;  // font units
  for (char32_t code : DecodeUtf8(utf8)) {
    const FT_UInt index = FT_Get_Char_Index(face, code);
    if (previous != 0 && FT_HAS_KERNING(face)) {
      FT_Vector kern{};
      FT_Get_Kerning(face, previous, index, FT_KERNING_UNSCALED, &kern);
      pen += static_cast<double>(kern.x);
    }
    run.glyphs.push_back({index, pen / em});
    if (FT_Load_Glyph(face, index, FT_LOAD_NO_SCALE) != 0) {
      throw std::runtime_error("FreeType: cannot load glyph " + std::to_string(index));
    }
    pen += static_cast<double>(face->glyph->advance.x);
    previous = index;
  }
  run.advance_em = pen / em;
  return run;
}

std::string FontSet::Describe() const {
  FT_Int major = 0, minor = 0, patch = 0;
  FT_Library_Version(impl_->library, &major, &minor, &patch);
  return "FreeType " + std::to_string(major) + "." + std::to_string(minor) + "." +
         std::to_string(patch) + "; fonts " + impl_->directory.string();
}

}  // namespace gyrophase::figure
