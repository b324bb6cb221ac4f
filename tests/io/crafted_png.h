#pragma once
// Hand-made PNG files for the tests of hostile input: a valid signature, an IHDR chunk that
// declares any size (with its correct CRC), one IDAT chunk holding an empty zlib stream and
// IEND: 65 bytes that claim width × height RGBA8 pixels but contain none.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace gyrophase::testing {

inline std::uint32_t PngCrc(const std::vector<std::uint8_t>& bytes, std::size_t from) {
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = from; i < bytes.size(); ++i) {
    crc ^= bytes[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

inline void AppendBigEndian(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(value >> shift));
}

inline void AppendChunk(std::vector<std::uint8_t>& out, const std::string& type,
                        const std::vector<std::uint8_t>& data) {
  AppendBigEndian(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t crc_from = out.size();
  out.insert(out.end(), type.begin(), type.end());
  out.insert(out.end(), data.begin(), data.end());
  AppendBigEndian(out, PngCrc(out, crc_from));
}

// An 8-bit RGBA PNG declaring width × height pixels, with no pixel data.
inline std::vector<std::uint8_t> PngDeclaring(std::uint32_t width, std::uint32_t height) {
  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr;
  AppendBigEndian(ihdr, width);
  AppendBigEndian(ihdr, height);
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // depth 8, RGBA, deflate, filter 0, no interlace
  AppendChunk(out, "IHDR", ihdr);
  AppendChunk(out, "IDAT", {0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01});  // zlib("")
  AppendChunk(out, "IEND", {});
  return out;
}

}  // namespace gyrophase::testing
