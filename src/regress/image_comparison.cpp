#include "regress/image_comparison.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <sstream>

#include "model/error.h"
#include "regress/pixel_hash.h"

namespace gyrophase::regress {
namespace {

// Colours of the diff image (RGBA) and how much of the golden image shows through.
constexpr std::array<std::uint8_t, 4> kOverThresholdColour = {230, 0, 200, 255};
constexpr std::array<std::uint8_t, 4> kWithinThresholdColour = {255, 190, 90, 255};
constexpr std::array<std::uint8_t, 4> kBoxColour = {0, 110, 255, 255};
constexpr double kFadedContrast = 0.25;  // faded grey = 255 − 0.25 (255 − Y)
constexpr int kBoxMargin = 2;            // px between the changed box and its outline

bool Inside(const figure::Image& image, int x, int y) {
  return x < image.width && y < image.height;
}

std::array<int, 4> Canonical(const figure::Image& image, int x, int y) {
  const std::uint8_t* p = image.Pixel(x, y);
  if (p[3] == 0) return {0, 0, 0, 0};
  return {p[0], p[1], p[2], p[3]};
}

// 0..255; 255 where only one of the images has the pixel.
int Difference(const figure::Image& a, const figure::Image& b, int x, int y) {
  if (!Inside(a, x, y) || !Inside(b, x, y)) return 255;
  const auto pa = Canonical(a, x, y);
  const auto pb = Canonical(b, x, y);
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(pa[c] - pb[c]));
  return d;
}

void Put(figure::Image& image, int x, int y, const std::array<std::uint8_t, 4>& colour) {
  std::copy(colour.begin(), colour.end(),
            image.rgba.begin() + 4 * (std::size_t(y) * image.width + x));
}

}  // namespace

ImageComparison CompareImages(const figure::Image& fresh, const figure::Image& golden,
                              const CompareOptions& options) {
  ValidateImage(fresh, "new image");
  ValidateImage(golden, "golden image");
  if (options.threshold < 0 || options.threshold > 254)
    throw InputError("difference threshold = " + std::to_string(options.threshold) +
                     ": allowed: 0..254 levels of 255");
  ImageComparison r;
  r.new_width = fresh.width;
  r.new_height = fresh.height;
  r.golden_width = golden.width;
  r.golden_height = golden.height;
  r.same_size = fresh.width == golden.width && fresh.height == golden.height;
  r.new_pixel_hash = PixelHash(fresh);
  r.golden_pixel_hash = PixelHash(golden);
  r.pixels_equal = r.new_pixel_hash == r.golden_pixel_hash;
  const PerceptualHash a = ComputePerceptualHash(fresh);
  const PerceptualHash b = ComputePerceptualHash(golden);
  r.luma_distance = HammingDistance(a.luma, b.luma);
  r.colour_distance = HammingDistance(a.colour, b.colour);
  r.threshold = options.threshold;
  r.pixels_compared = (fresh.width >= golden.width && fresh.height >= golden.height) ||
                      (golden.width >= fresh.width && golden.height >= fresh.height);
  if (!r.pixels_compared) return r;

  const int width = std::max(fresh.width, golden.width);
  const int height = std::max(fresh.height, golden.height);
  PixelBox box{width, height, 0, 0};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int d = Difference(fresh, golden, x, y);
      if (d == 0) continue;
      ++r.changed_pixels;
      if (d > options.threshold) ++r.pixels_over_threshold;
      r.max_difference = std::max(r.max_difference, d);
      box = {std::min(box.x0, x), std::min(box.y0, y), std::max(box.x1, x + 1),
             std::max(box.y1, y + 1)};
    }
  if (r.changed_pixels > 0) r.changed_box = box;
  r.fraction_over_threshold =
      static_cast<double>(r.pixels_over_threshold) / (static_cast<double>(width) * height);
  return r;
}

figure::Image DiffImage(const figure::Image& fresh, const figure::Image& golden,
                        const ImageComparison& comparison) {
  if (!comparison.pixels_compared)
    throw InputError("no diff image: the images have different sizes (new " +
                     std::to_string(fresh.width) + " x " + std::to_string(fresh.height) +
                     ", golden " + std::to_string(golden.width) + " x " +
                     std::to_string(golden.height) +
                     ") and neither contains the other; allowed: images of the same size, or "
                     "one at least as wide and as tall as the other");
  figure::Image diff;
  diff.width = std::max(fresh.width, golden.width);
  diff.height = std::max(fresh.height, golden.height);
  diff.rgba.assign(4 * std::size_t(diff.width) * diff.height, 255);
  for (int y = 0; y < diff.height; ++y)
    for (int x = 0; x < diff.width; ++x) {
      const figure::Image& base = Inside(golden, x, y) ? golden : fresh;
      if (Inside(base, x, y)) {
        const std::uint8_t* p = base.Pixel(x, y);
        const double alpha = p[3] / 255.0;
        const double luma =
            alpha * (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) + (1.0 - alpha) * 255.0;
        const auto grey = static_cast<std::uint8_t>(255.0 - kFadedContrast * (255.0 - luma) + 0.5);
        Put(diff, x, y, {grey, grey, grey, 255});
      }
      const int d = Difference(fresh, golden, x, y);
      if (d > comparison.threshold)
        Put(diff, x, y, kOverThresholdColour);
      else if (d > 0)
        Put(diff, x, y, kWithinThresholdColour);
    }
  const PixelBox& b = comparison.changed_box;
  if (!b.Empty()) {
    const int x0 = b.x0 - kBoxMargin - 1, x1 = b.x1 + kBoxMargin;
    const int y0 = b.y0 - kBoxMargin - 1, y1 = b.y1 + kBoxMargin;
    auto put_clipped = [&](int x, int y) {
      if (x >= 0 && y >= 0 && x < diff.width && y < diff.height) Put(diff, x, y, kBoxColour);
    };
    for (int x = x0; x <= x1; ++x) {
      put_clipped(x, y0);
      put_clipped(x, y1);
    }
    for (int y = y0; y <= y1; ++y) {
      put_clipped(x0, y);
      put_clipped(x1, y);
    }
  }
  return diff;
}

std::string Describe(const ImageComparison& c) {
  std::ostringstream out;
  out << "  pixel hash: " << (c.pixels_equal ? "equal" : "different") << " (new "
      << c.new_pixel_hash << ", golden " << c.golden_pixel_hash << ")\n";
  out << "  size: new " << c.new_width << " x " << c.new_height << ", golden " << c.golden_width
      << " x " << c.golden_height << (c.same_size ? "" : " (different sizes)") << "\n";
  out << "  perceptual hash distance: luminance " << c.luma_distance << " of 256, colour "
      << c.colour_distance << " of 768\n";
  if (!c.pixels_compared) {
    out << "  pixels: not compared (different sizes, and neither image contains the other)\n";
    return out.str();
  }
  out << "  changed pixels: " << c.changed_pixels << "; over the threshold (" << c.threshold
      << " of 255): " << c.pixels_over_threshold << " (" << 100.0 * c.fraction_over_threshold
      << " %)\n";
  out << "  largest difference: " << c.max_difference << " of 255\n";
  out << "  changed region: ";
  if (c.changed_box.Empty())
    out << "none\n";
  else
    out << "x " << c.changed_box.x0 << ".." << c.changed_box.x1 - 1 << ", y " << c.changed_box.y0
        << ".." << c.changed_box.y1 - 1 << " (" << c.changed_box.x1 - c.changed_box.x0 << " x "
        << c.changed_box.y1 - c.changed_box.y0 << " px, from the top left)\n";
  return out.str();
}

Zoom ZoomOnChange(const ImageComparison& c) {
  Zoom zoom;
  if (!c.pixels_compared || c.changed_box.Empty()) return zoom;
  const int width = std::max(c.new_width, c.golden_width);
  const int height = std::max(c.new_height, c.golden_height);
  const PixelBox& b = c.changed_box;
  const int margin_x = std::max(4, (b.x1 - b.x0) / 4);
  const int margin_y = std::max(4, (b.y1 - b.y0) / 4);
  zoom.box = {std::max(0, b.x0 - margin_x), std::max(0, b.y0 - margin_y),
              std::min(width, b.x1 + margin_x), std::min(height, b.y1 + margin_y)};
  const int longer = std::max(zoom.box.x1 - zoom.box.x0, zoom.box.y1 - zoom.box.y0);
  zoom.factor = std::clamp(kZoomTargetPx / longer, 1, kMaxZoomFactor);
  return zoom;
}

figure::Image CropAndMagnify(const figure::Image& image, const PixelBox& box, int factor) {
  figure::Image out;
  out.width = (box.x1 - box.x0) * factor;
  out.height = (box.y1 - box.y0) * factor;
  out.rgba.assign(4 * std::size_t(out.width) * out.height, 255);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int sx = box.x0 + x / factor;
      const int sy = box.y0 + y / factor;
      if (sx < 0 || sy < 0 || !Inside(image, sx, sy)) continue;
      const std::uint8_t* p = image.Pixel(sx, sy);
      Put(out, x, y, {p[0], p[1], p[2], p[3]});
    }
  return out;
}

}  // namespace gyrophase::regress
