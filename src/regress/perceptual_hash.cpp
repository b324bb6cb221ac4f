#include "regress/perceptual_hash.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <vector>

#include "model/error.h"

namespace gyrophase::regress {
namespace {

constexpr int kN = kDctSampleSize;
constexpr int kK = kDctKeptSize;
constexpr int kBits = kK * kK;
static_assert(kBits == 256, "a DctHash holds 256 bits");

// Weights of the source pixels for each of kN output cells along an axis of `length` pixels:
// the overlap of [j, j + 1) with [i·length/kN, (i + 1)·length/kN), over the cell's length.
struct Tap {
  int source;
  double weight;
};
std::vector<std::vector<Tap>> AreaWeights(int length) {
  std::vector<std::vector<Tap>> taps(kN);
  const double cell = static_cast<double>(length) / kN;
  for (int i = 0; i < kN; ++i) {
    const double begin = i * cell;
    const double end = (i + 1) * cell;
    for (int j = static_cast<int>(std::floor(begin)); j < length && j < end; ++j) {
      const double overlap = std::min<double>(end, j + 1) - std::max<double>(begin, j);
      if (overlap > 0) taps[i].push_back({j, overlap / cell});
    }
  }
  return taps;
}

// A channel of the image composited over white, area-resampled to kN × kN (row-major).
template <typename ChannelOf>
std::vector<double> Resample(const figure::Image& image, ChannelOf channel_of) {
  const auto x_taps = AreaWeights(image.width);
  const auto y_taps = AreaWeights(image.height);
  std::vector<double> rows(static_cast<std::size_t>(image.height) * kN, 0.0);
  for (int y = 0; y < image.height; ++y)
    for (int i = 0; i < kN; ++i) {
      double sum = 0.0;
      for (const Tap& t : x_taps[i]) {
        const std::uint8_t* p = image.Pixel(t.source, y);
        const double alpha = p[3] / 255.0;
        sum += t.weight * (alpha * channel_of(p) + (1.0 - alpha));
      }
      rows[static_cast<std::size_t>(y) * kN + i] = sum;
    }
  std::vector<double> out(kN * kN, 0.0);
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      double sum = 0.0;
      for (const Tap& t : y_taps[j])
        sum += t.weight * rows[static_cast<std::size_t>(t.source) * kN + i];
      out[j * kN + i] = sum;
    }
  return out;
}

// cos(π(2x + 1)u / (2 kN)) for u = 1..kK (index u − 1), x = 0..kN − 1.
const std::vector<double>& CosineTable() {
  static const std::vector<double> table = [] {
    std::vector<double> t(kK * kN);
    for (int u = 1; u <= kK; ++u)
      for (int x = 0; x < kN; ++x)
        t[(u - 1) * kN + x] = std::cos(std::numbers::pi * (2 * x + 1) * u / (2.0 * kN));
    return t;
  }();
  return table;
}

DctHash HashOfSamples(const std::vector<double>& s) {
  const std::vector<double>& cosine = CosineTable();
  // Row transform R(y, u) = Σx s(x, y) cos_u(x), then C(u, v) = Σy R(y, u) cos_v(y).
  std::vector<double> r(kN * kK, 0.0);
  for (int y = 0; y < kN; ++y)
    for (int u = 0; u < kK; ++u) {
      double sum = 0.0;
      for (int x = 0; x < kN; ++x) sum += s[y * kN + x] * cosine[u * kN + x];
      r[y * kK + u] = sum;
    }
  std::vector<double> c(kBits, 0.0);  // index 16(v − 1) + (u − 1)
  for (int v = 0; v < kK; ++v)
    for (int u = 0; u < kK; ++u) {
      double sum = 0.0;
      for (int y = 0; y < kN; ++y) sum += r[y * kK + u] * cosine[v * kN + y];
      c[v * kK + u] = std::abs(sum) < kDctZeroTolerance ? 0.0 : sum;
    }
  std::vector<double> sorted = c;
  std::sort(sorted.begin(), sorted.end());
  const double median = 0.5 * (sorted[kBits / 2 - 1] + sorted[kBits / 2]);
  DctHash hash{};
  for (int k = 0; k < kBits; ++k)
    if (c[k] > median) hash[k / 64] |= std::uint64_t{1} << (63 - k % 64);
  return hash;
}

}  // namespace

PerceptualHash ComputePerceptualHash(const figure::Image& image) {
  ValidateImage(image, "perceptual hash");
  PerceptualHash hash;
  hash.luma = HashOfSamples(Resample(image, [](const std::uint8_t* p) {
    return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
  }));
  for (int c = 0; c < 3; ++c)
    hash.colour[c] =
        HashOfSamples(Resample(image, [c](const std::uint8_t* p) { return p[c] / 255.0; }));
  return hash;
}

int HammingDistance(const DctHash& a, const DctHash& b) {
  int distance = 0;
  for (std::size_t i = 0; i < a.size(); ++i) distance += std::popcount(a[i] ^ b[i]);
  return distance;
}

int HammingDistance(const std::array<DctHash, 3>& a, const std::array<DctHash, 3>& b) {
  return HammingDistance(a[0], b[0]) + HammingDistance(a[1], b[1]) + HammingDistance(a[2], b[2]);
}

std::string ToHex(const DctHash& hash) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (std::uint64_t word : hash)
    for (int shift = 60; shift >= 0; shift -= 4) hex += kHex[(word >> shift) & 15];
  return hex;
}

std::string ToHex(const std::array<DctHash, 3>& hash) {
  return ToHex(hash[0]) + ToHex(hash[1]) + ToHex(hash[2]);
}

DctHash ParseDctHash(std::string_view hex, const std::string& what) {
  DctHash hash{};
  bool ok = hex.size() == 64;
  for (std::size_t i = 0; ok && i < hex.size(); ++i) {
    const char ch = hex[i];
    int digit = -1;
    if (ch >= '0' && ch <= '9') digit = ch - '0';
    if (ch >= 'a' && ch <= 'f') digit = ch - 'a' + 10;
    if (digit < 0)
      ok = false;
    else
      hash[i / 16] |= static_cast<std::uint64_t>(digit) << (60 - 4 * (i % 16));
  }
  if (!ok)
    throw InputError(what + " = \"" + std::string(hex) +
                     "\": not a perceptual hash; allowed: 64 lower-case hex digits");
  return hash;
}

}  // namespace gyrophase::regress
