#include "regress/pixel_hash.h"

#include <array>
#include <vector>

#include "io/sha256.h"
#include "model/error.h"

namespace gyrophase::regress {
namespace {

// Hashes are shown shortened in one-line summaries; reports show them whole.
constexpr std::size_t kShortHashDigits = 12;

void AppendBigEndian32(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back((value >> shift) & 0xff);
}

}  // namespace

std::string PixelHash(const figure::Image& image) {
  ValidateImage(image, "pixel hash");
  std::vector<std::uint8_t> header;
  const std::string_view version = "gyrophase-pixels-v1\n";
  header.insert(header.end(), version.begin(), version.end());
  AppendBigEndian32(header, static_cast<std::uint32_t>(image.width));
  AppendBigEndian32(header, static_cast<std::uint32_t>(image.height));
  const std::string_view layout = "RGBA8";
  header.insert(header.end(), layout.begin(), layout.end());

  io::Sha256 sha;
  sha.Update(header);
  // Pixels in chunks of rows, with transparent pixels normalised.
  const std::size_t row_bytes = 4 * static_cast<std::size_t>(image.width);
  std::vector<std::uint8_t> row(row_bytes);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* source = image.Pixel(0, y);
    for (std::size_t i = 0; i < row_bytes; i += 4) {
      const bool transparent = source[i + 3] == 0;
      for (std::size_t c = 0; c < 4; ++c) row[i + c] = transparent ? 0 : source[i + c];
    }
    sha.Update(row);
  }
  return sha.Finish();
}

bool IsPixelHash(std::string_view text) {
  if (text.size() != 64) return false;
  for (char c : text)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

std::string ShortHash(const std::string& hash) { return hash.substr(0, kShortHashDigits) + "…"; }

}  // namespace gyrophase::regress
