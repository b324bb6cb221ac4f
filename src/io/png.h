#pragma once
// PNG files of rendered figures (libpng).
//
// Pixels are RGBA8, top row first (figure::Image). The file holds the fewest channels that
// keep every pixel: 8-bit greyscale where R = G = B everywhere (the paper style), else RGB;
// with alpha only where some pixel is not opaque. Rows are unfiltered (PNG filter None): on
// figures (line art on flat backgrounds) deflate compresses them smaller and faster than
// libpng's adaptive filtering — the default 2048² portrait: 288 KB instead of 636 KB, and in
// the color style 676 KB instead of 868 KB (bench_portrait_png). ReadPng always returns RGBA. Text chunks (tEXt)
// carry provenance: the gyrophase version, the scene (or its hash) and the render options;
// never a timestamp or a host name (no tIME chunk), so equal pixels give equal files.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "figure/image.h"

namespace gyrophase::io {

struct PngText {
  std::string key;    // 1-79 Latin-1 characters, e.g. "Software"
  std::string value;  // Latin-1
  friend bool operator==(const PngText&, const PngText&) = default;
};

// Which channels a PNG file keeps: one grey channel (R = G = B everywhere) or RGB; alpha
// unless every pixel is opaque.
struct PngChannels {
  bool grey = false;
  bool opaque = false;
};
// The fewest channels that keep every pixel of `image`.
PngChannels ChannelsOf(const figure::Image& image);

// A PNG file written a row at a time, top row first, its channels chosen before the first row
// (for a render that hands over its rows as it reads them back: render/renderer.h
// RenderRows). EncodePng is this encoder with ChannelsOf(image). Row() takes `width` RGBA8
// pixels; it refuses a row the channels do not keep (a colour in a grey file, a translucent
// pixel in an opaque one) by returning false, and the encoder is then spent: the caller encodes
// the whole image with EncodePng instead; a row beyond `height` is std::logic_error. Finish()
// after `height` rows gives the file's bytes.
// The constructor throws InputError for an empty size, a bad text key or a dpi that does not
// fit; libpng's failures are std::runtime_error.
class PngRowEncoder {
 public:
  PngRowEncoder(int width, int height, PngChannels channels, const std::vector<PngText>& text,
                double dpi = 0.0);
  ~PngRowEncoder();
  PngRowEncoder(const PngRowEncoder&) = delete;
  PngRowEncoder& operator=(const PngRowEncoder&) = delete;

  bool Row(const std::uint8_t* rgba);
  std::vector<std::uint8_t> Finish();

  struct State;  // the implementation's (libpng's structures and buffers)

 private:
  friend std::vector<std::uint8_t> EncodePng(const figure::Image&, const std::vector<PngText>&,
                                             double);
  int width_, height_;
  PngChannels channels_;
  int rows_ = 0;
  bool spent_ = false;
  bool verify_rows_ = true;
  std::unique_ptr<State> state_;
};

// The encoded file. `dpi` > 0 stores the resolution (a pHYs chunk in pixels per metre, so that
// LaTeX and journals' upload checks read the figure's size); 0 leaves it out (hash diffs,
// reports). Throws InputError for an empty image or a bad text key.
std::vector<std::uint8_t> EncodePng(const figure::Image& image, const std::vector<PngText>& text,
                                    double dpi = 0.0);

// Writes atomically (temporary file beside the target, then rename; see atomic_output.h).
// Throws InputError when the target cannot be written.
void WritePng(const std::string& path, const figure::Image& image,
              const std::vector<PngText>& text);

struct DecodedPng {
  figure::Image image;
  std::vector<PngText> text;
  double dpi = 0.0;  // from a pHYs chunk in metres; 0 if none
};

// Bounds on the work a PNG file may ask for, checked against the declared size in the IHDR
// chunk before any pixel memory is allocated (a 90-byte file can declare 20000 × 20000 px).
// The default, 2^28 pixels (1 GiB of RGBA8; 16384 × 16384, the largest page gyrophase
// renders), is raised by `hash --max-pixels N` and `check --max-pixels N`.
inline constexpr std::uint64_t kDefaultMaxPngPixels = std::uint64_t{1} << 28;
// Largest ancillary chunk (text, ICC profile, decompressed zTXt/iTXt) libpng may allocate, bytes.
inline constexpr std::size_t kMaxPngChunkBytes = std::size_t{64} << 20;

struct PngReadLimits {
  std::uint64_t max_pixels = kDefaultMaxPngPixels;  // width × height, > 0
};

// Decodes any PNG libpng reads (palette, grey, 16-bit are converted) to RGBA8. Throws
// InputError naming the file when it cannot be read or is not a PNG, and (before allocating the
// pixels) when its declared width × height exceeds limits.max_pixels: the message names the
// file, the declared size and the limit.
DecodedPng ReadPng(const std::string& path, const PngReadLimits& limits = {});
DecodedPng DecodePng(const std::vector<std::uint8_t>& bytes, const std::string& name,
                     const PngReadLimits& limits = {});

}  // namespace gyrophase::io
