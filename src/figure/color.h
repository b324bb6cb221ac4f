#pragma once
// Colours of a figure description: straight (not premultiplied) sRGB components in [0, 1].

#include <array>

namespace gyrophase::figure {

struct Rgba {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;
};

// 8-bit sRGB, e.g. Rgb8(0xE6, 0x9F, 0x00).
constexpr Rgba Rgb8(int r, int g, int b, double alpha = 1.0) {
  return {r / 255.0, g / 255.0, b / 255.0, alpha};
}

// `c` with its alpha multiplied by `factor`.
constexpr Rgba WithAlpha(Rgba c, double factor) { return {c.r, c.g, c.b, c.a * factor}; }

inline constexpr Rgba kWhite{1.0, 1.0, 1.0, 1.0};
inline constexpr Rgba kBlack{0.0, 0.0, 0.0, 1.0};

// Okabe & Ito (2008), "Color Universal Design": distinguishable under the common forms of
// colour-vision deficiency. Order: orange, sky blue, bluish green, yellow, blue, vermillion,
// reddish purple.
inline constexpr std::array<Rgba, 7> kOkabeIto{
    Rgb8(0xE6, 0x9F, 0x00), Rgb8(0x56, 0xB4, 0xE9), Rgb8(0x00, 0x9E, 0x73), Rgb8(0xF0, 0xE4, 0x42),
    Rgb8(0x00, 0x72, 0xB2), Rgb8(0xD5, 0x5E, 0x00), Rgb8(0xCC, 0x79, 0xA7)};

}  // namespace gyrophase::figure
