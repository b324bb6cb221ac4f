#pragma once
// Perceptual hashes: 256-bit DCT hashes that change little when an image changes little, so
// their Hamming distance says how different two images look (0: alike; about 128: unrelated).
// They are for reports and triage, never for acceptance: the pixel hash (pixel_hash.h)
// decides whether an image matches.
//
// The DCT hash of one channel (values v in [0, 1]):
//   1. Composite over white (v' = a·v + (1 − a)), since figures are viewed on white.
//   2. Area-resample to 64 × 64 (each output cell is the exact area-weighted mean of the
//      input pixels it covers; works for any input size, smaller or larger).
//   3. 2-D DCT-II, C(u, v) = Σx Σy s(x, y) cos(π(2x + 1)u/128) cos(π(2y + 1)v/128).
//   4. Keep the 16 × 16 lowest frequencies without the DC row and column, u, v = 1..16
//      (the DC row and column carry the mean brightness and whole-image gradients).
//   5. Bit k (k = 16(v − 1) + (u − 1), most significant bit first) is 1 when
//      C(u, v) > the median of the 256 kept coefficients. Coefficients with
//      |C| < kDctZeroTolerance are taken as 0, so a flat image hashes to all zeros rather
//      than to rounding noise.
//
// `luma` is the hash of the luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (Rec. 709 weights on
// the sRGB-encoded values). A change of colour at equal luminance (a red orbit turned green
// of the same brightness) barely moves it; `colour` is the colour-aware variant: the DCT
// hashes of R, G and B (768 bits), which do see it. Even so, a recolouring that touches few
// pixels moves a perceptual hash by a few bits at most; only the pixel hash and the pixel
// metrics (image_comparison.h) are sure to notice.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "regress/image.h"

namespace gyrophase::regress {

inline constexpr int kDctSampleSize = 64;          // side of the resampled image
inline constexpr int kDctKeptSize = 16;            // side of the kept block of frequencies
inline constexpr double kDctZeroTolerance = 1e-9;  // far above rounding noise (~1e-13 here)

// 256 bits, most significant first: bits[0] >> 63 is bit 0.
using DctHash = std::array<std::uint64_t, 4>;

struct PerceptualHash {
  DctHash luma{};
  std::array<DctHash, 3> colour{};  // R, G, B
};

PerceptualHash ComputePerceptualHash(const figure::Image& image);

int HammingDistance(const DctHash& a, const DctHash& b);
// Sum over R, G, B: 0..768.
int HammingDistance(const std::array<DctHash, 3>& a, const std::array<DctHash, 3>& b);

// 64 hex digits; the colour hash is 3 × 64 = 192 hex digits (R, G, B).
std::string ToHex(const DctHash& hash);
std::string ToHex(const std::array<DctHash, 3>& hash);
// Parses ToHex output; throws InputError naming `what` and the text otherwise.
DctHash ParseDctHash(std::string_view hex, const std::string& what);

}  // namespace gyrophase::regress
