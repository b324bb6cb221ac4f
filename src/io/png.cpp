#include "io/png.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <iterator>

#include "io/atomic_output.h"
#include "io/input_file.h"
#include "model/error.h"

namespace gyrophase::io {
namespace {

// libpng reports errors through this callback; it records the message and jumps back to the
// setjmp in Encode/Decode (no C++ object lives between them and the jump).
void OnPngError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void OnPngWarning(png_structp, png_const_charp) {}

void CheckKey(const std::string& key) {
  if (key.empty() || key.size() > 79) {
    throw InputError("PNG text key '" + key + "' must have 1 to 79 characters");
  }
}

void AppendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

struct ReadCursor {
  const std::vector<std::uint8_t>* bytes;
  std::size_t offset;
};

void ReadBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* cursor = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (cursor->offset + length > cursor->bytes->size()) png_error(png, "file ends early");
  std::memcpy(data, cursor->bytes->data() + cursor->offset, length);
  cursor->offset += length;
}

// Returns "" on success, libpng's message on failure; `too_large` is set (and nothing is
// allocated for the pixels) when the declared size exceeds limits.max_pixels.
std::string Decode(const std::vector<std::uint8_t>& bytes, const PngReadLimits& limits,
                   DecodedPng& out, std::vector<std::uint8_t>& pixels, bool& too_large) {
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, OnPngError, OnPngWarning);
  png_infop info = png == nullptr ? nullptr : png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return "out of memory";
  }
  ReadCursor cursor{&bytes, 0};
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_set_read_fn(png, &cursor, ReadBytes);
    // libpng's own bounds: PNG's largest dimension (2^31 − 1) and a cap on ancillary chunks.
    png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
    png_set_chunk_malloc_max(png, kMaxPngChunkBytes);
    png_read_info(png, info);
    {
      const auto declared_width = png_get_image_width(png, info);
      const auto declared_height = png_get_image_height(png, info);
      out.image.width = static_cast<int>(declared_width);
      out.image.height = static_cast<int>(declared_height);
      if (static_cast<std::uint64_t>(declared_width) * declared_height > limits.max_pixels) {
        too_large = true;
        png_error(png, "declared size exceeds the pixel limit");
      }
    }
    png_set_expand(png);  // palette -> RGB, grey < 8 bit -> 8 bit, tRNS -> alpha
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
    const int passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);
    const auto width = png_get_image_width(png, info), height = png_get_image_height(png, info);
    if (png_get_rowbytes(png, info) != 4 * static_cast<std::size_t>(width)) {
      png_error(png, "unexpected row size after conversion to RGBA8");
    }
    out.image.width = static_cast<int>(width);
    out.image.height = static_cast<int>(height);
    pixels.resize(4 * static_cast<std::size_t>(width) * height);
    // Row by row (every pass of an interlaced image), with no array of row pointers.
    for (int pass = 0; pass < passes; ++pass)
      for (png_uint_32 y = 0; y < height; ++y)
        png_read_row(png, pixels.data() + 4 * static_cast<std::size_t>(width) * y, nullptr);
    png_read_end(png, info);
    png_textp text = nullptr;
    const int count = png_get_text(png, info, &text, nullptr);
    for (int i = 0; i < count; ++i) {
      out.text.push_back({text[i].key, std::string(text[i].text, text[i].text_length)});
    }
    png_uint_32 x_per_unit = 0, y_per_unit = 0;
    int unit = PNG_RESOLUTION_UNKNOWN;
    if (png_get_pHYs(png, info, &x_per_unit, &y_per_unit, &unit) != 0 &&
        unit == PNG_RESOLUTION_METER)
      out.dpi = x_per_unit * 0.0254;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return error;
}

}  // namespace

namespace {

// The channels one row of `width` RGBA8 pixels needs: branch-free (the compiler vectorises the
// OR reductions).
PngChannels RowChannels(const std::uint8_t* rgba, std::size_t width) {
  unsigned translucent = 0, coloured = 0;
  for (std::size_t i = 0; i < 4 * width; i += 4) {
    translucent |= rgba[i + 3] ^ 0xFFu;
    coloured |= (rgba[i] ^ rgba[i + 1]) | (rgba[i] ^ rgba[i + 2]);
  }
  return {coloured == 0, translucent == 0};
}

}  // namespace

PngChannels ChannelsOf(const figure::Image& image) {
  PngChannels kinds{true, true};
  const std::size_t width = static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height && (kinds.opaque || kinds.grey); ++y) {
    const PngChannels row = RowChannels(image.Pixel(0, y), width);
    kinds.opaque = kinds.opaque && row.opaque;
    kinds.grey = kinds.grey && row.grey;
  }
  return kinds;
}

struct PngRowEncoder::State {
  ~State() { png_destroy_write_struct(&png, &info); }  // null-safe
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string error;             // libpng's message, set by OnPngError
  std::vector<png_text> chunks;  // point into `text`
  std::vector<PngText> text;
  std::vector<std::uint8_t> row;  // a grey row's bytes
  std::vector<std::uint8_t> out;
};

namespace {

// The libpng calls of each step, each behind its own setjmp (no C++ object lives between it
// and libpng's longjmp). Return "" on success, libpng's message on failure.
std::string Start(PngRowEncoder::State& s, int width, int height, PngChannels channels,
                  png_uint_32 pixels_per_metre) {
  if (setjmp(png_jmpbuf(s.png)) == 0) {
    png_set_write_fn(s.png, &s.out, AppendBytes, nullptr);
    png_set_IHDR(s.png, s.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
                 8,
                 channels.grey ? (channels.opaque ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_GRAY_ALPHA)
                               : (channels.opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA),
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(s.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    // Grey line art is long runs of one byte: run-length matching finds them 4x faster than
    // the default search and makes smaller files (2048² default portrait: 261 against 288 kB,
    // 9 against 35 ms). Interleaved RGB has no such runs: the default strategy.
    if (channels.grey) png_set_compression_strategy(s.png, Z_RLE);
    if (!s.chunks.empty())
      png_set_text(s.png, s.info, s.chunks.data(), static_cast<int>(s.chunks.size()));
    if (pixels_per_metre > 0)
      png_set_pHYs(s.png, s.info, pixels_per_metre, pixels_per_metre, PNG_RESOLUTION_METER);
    png_write_info(s.png, s.info);
    if (channels.opaque && !channels.grey) png_set_filler(s.png, 0, PNG_FILLER_AFTER);
    return "";
  }
  return s.error;
}

std::string WriteRow(PngRowEncoder::State& s, const std::uint8_t* bytes) {
  if (setjmp(png_jmpbuf(s.png)) == 0) {
    png_write_row(s.png, bytes);
    return "";
  }
  return s.error;
}

std::string End(PngRowEncoder::State& s) {
  if (setjmp(png_jmpbuf(s.png)) == 0) {
    png_write_end(s.png, nullptr);
    return "";
  }
  return s.error;
}

void Fail(const std::string& error) {
  throw std::runtime_error("PNG encoding failed: " + (error.empty() ? "out of memory" : error));
}

}  // namespace

PngRowEncoder::PngRowEncoder(int width, int height, PngChannels channels,
                             const std::vector<PngText>& text, double dpi)
    : width_(width), height_(height), channels_(channels), state_(std::make_unique<State>()) {
  if (width < 1 || height < 1)
    throw InputError("PNG: the image is empty (" + std::to_string(width) + " x " +
                     std::to_string(height) + ")");
  for (const PngText& t : text) CheckKey(t.key);
  // Inches to metres: 1 in = 0.0254 m exactly; the chunk holds whole pixels per metre.
  const double per_metre = dpi > 0.0 && std::isfinite(dpi) ? std::round(dpi / 0.0254) : 0.0;
  if (per_metre > 2147483647.0)
    throw InputError("PNG: " + std::to_string(dpi) + " dpi does not fit a pHYs chunk");
  State& s = *state_;
  s.text = text;
  for (const PngText& t : s.text) {
    png_text chunk{};
    chunk.compression = PNG_TEXT_COMPRESSION_NONE;
    chunk.key = const_cast<png_charp>(t.key.c_str());
    chunk.text = const_cast<png_charp>(t.value.c_str());
    chunk.text_length = t.value.size();
    s.chunks.push_back(chunk);
  }
  if (channels.grey) s.row.resize(static_cast<std::size_t>(width) * (channels.opaque ? 1 : 2));
  s.out.reserve(static_cast<std::size_t>(width) * height / 2);
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s.error, OnPngError, OnPngWarning);
  s.info = s.png == nullptr ? nullptr : png_create_info_struct(s.png);
  if (s.info == nullptr) Fail("");
  const std::string error = Start(s, width, height, channels, static_cast<png_uint_32>(per_metre));
  if (!error.empty()) Fail(error);
}

PngRowEncoder::~PngRowEncoder() = default;

bool PngRowEncoder::Row(const std::uint8_t* rgba) {
  if (spent_) return false;
  if (rows_ >= height_)
    throw std::logic_error("PngRowEncoder::Row: more than " + std::to_string(height_) + " rows");
  const std::size_t width = static_cast<std::size_t>(width_);
  // The channels the file leaves out must be redundant in this row (unless the caller measured
  // them on these very pixels: EncodePng).
  if (verify_rows_) {
    const PngChannels needed = RowChannels(rgba, width);
    if ((channels_.grey && !needed.grey) || (channels_.opaque && !needed.opaque)) {
      spent_ = true;
      return false;
    }
  }
  State& s = *state_;
  const std::uint8_t* bytes = rgba;
  if (channels_.grey && channels_.opaque) {
    for (std::size_t x = 0; x < width; ++x) s.row[x] = rgba[4 * x];
    bytes = s.row.data();
  } else if (channels_.grey) {
    for (std::size_t x = 0; x < width; ++x) {
      s.row[2 * x] = rgba[4 * x];
      s.row[2 * x + 1] = rgba[4 * x + 3];
    }
    bytes = s.row.data();
  }
  const std::string error = WriteRow(s, bytes);
  if (!error.empty()) Fail(error);
  ++rows_;
  return true;
}

std::vector<std::uint8_t> PngRowEncoder::Finish() {
  if (spent_ || rows_ != height_)
    throw std::logic_error("PngRowEncoder::Finish: " + std::to_string(rows_) + " of " +
                           std::to_string(height_) + " rows written" +
                           (spent_ ? ", a row refused" : ""));
  const std::string error = End(*state_);
  if (!error.empty()) Fail(error);
  return std::move(state_->out);
}

std::vector<std::uint8_t> EncodePng(const figure::Image& image, const std::vector<PngText>& text,
                                    double dpi) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != 4 * static_cast<std::size_t>(image.width) * image.height) {
    throw InputError("PNG: the image is empty or its pixel buffer does not match its size (" +
                     std::to_string(image.width) + " x " + std::to_string(image.height) + ")");
  }
  PngRowEncoder encoder(image.width, image.height, ChannelsOf(image), text, dpi);
  encoder.verify_rows_ = false;  // ChannelsOf has just read every row
  for (int y = 0; y < image.height; ++y) encoder.Row(image.Pixel(0, y));
  return encoder.Finish();
}

void WritePng(const std::string& path, const figure::Image& image,
              const std::vector<PngText>& text) {
  const std::vector<std::uint8_t> bytes = EncodePng(image, text);
  WriteFileAtomically(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

DecodedPng DecodePng(const std::vector<std::uint8_t>& bytes, const std::string& name,
                     const PngReadLimits& limits) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) {
    throw InputError("'" + name + "' is not a PNG file");
  }
  if (limits.max_pixels == 0)
    throw InputError("PNG pixel limit = 0 (reading '" + name + "'); allowed: at least 1 pixel");
  DecodedPng out;
  std::vector<std::uint8_t> pixels;
  bool too_large = false;
  const std::string error = Decode(bytes, limits, out, pixels, too_large);
  if (too_large)
    throw InputError("'" + name + "' declares " + std::to_string(out.image.width) + " x " +
                     std::to_string(out.image.height) + " px = " +
                     std::to_string(static_cast<std::uint64_t>(out.image.width) *
                                    static_cast<std::uint64_t>(out.image.height)) +
                     " pixels; allowed: at most " + std::to_string(limits.max_pixels) +
                     " pixels (--max-pixels N raises the limit)");
  if (!error.empty()) throw InputError("'" + name + "' cannot be decoded: " + error);
  out.image.rgba = std::move(pixels);
  return out;
}

DecodedPng ReadPng(const std::string& path, const PngReadLimits& limits) {
  const std::string text = ReadInputFile(path, "the PNG image", kMaxPngFileBytes);
  return DecodePng(std::vector<std::uint8_t>(text.begin(), text.end()), path, limits);
}

}  // namespace gyrophase::io
