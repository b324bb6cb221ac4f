#pragma once
// Comparison of a newly rendered image with its golden image: the metrics a regression
// report shows, and the diff image.
//
// The difference of a pixel is the largest of |ΔR|, |ΔG|, |ΔB|, |ΔA| (0..255) after the
// pixel hash's normalisation (a fully transparent pixel counts as (0, 0, 0, 0)), so
// `pixels_equal` holds exactly when the pixel hashes are equal. Images of different sizes, where
// one contains the other's extent (e.g. 12 × 10 and 10 × 10), are compared over their common
// top-left area, and every pixel of the larger one outside it counts as changed with difference
// 255. Images whose extents cross (neither is at least as wide and as tall as the other, e.g.
// 1 × 100000 and 100000 × 1) are reported as of different sizes at once: their union extent
// holds pixels of neither image (10^10 here), so there is no per-pixel work, `pixels_compared`
// is false, the counts stay 0 and there is no diff image. The per-pixel work is thus bounded
// by the pixels of the larger image.
//
// A global measure (RMS, mean) hides a line moved by one pixel in a large figure; the count
// of pixels over a threshold and the bounding box of the change do not.

#include <cstddef>
#include <string>

#include "regress/image.h"
#include "regress/perceptual_hash.h"

namespace gyrophase::regress {

// A pixel counts as "over the threshold" when its difference exceeds this many levels (of
// 255): about 6 % of full scale. Rounding drift in anti-aliased edges stays within a few
// levels; a moved, recoloured or added stroke changes its pixels by far more. Every change,
// however small, still fails a check (the pixel hash decides) and shows in `changed_pixels`.
inline constexpr int kDefaultDifferenceThreshold = 16;

struct CompareOptions {
  int threshold = kDefaultDifferenceThreshold;  // 0..254
};

// Half-open pixel rectangle [x0, x1) × [y0, y1), x from the left, y from the top.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Empty() const { return x1 <= x0 || y1 <= y0; }
  friend bool operator==(const PixelBox&, const PixelBox&) = default;
};

struct ImageComparison {
  int new_width = 0, new_height = 0, golden_width = 0, golden_height = 0;
  bool same_size = false;
  bool pixels_compared = false;  // false: the extents cross; the counts below are not computed
  bool pixels_equal = false;     // the pixel hashes are equal
  std::string new_pixel_hash, golden_pixel_hash;
  int luma_distance = 0;           // Hamming distance of the luminance DCT hashes, 0..256
  int colour_distance = 0;         // of the R, G, B DCT hashes together, 0..768
  std::size_t changed_pixels = 0;  // difference > 0
  std::size_t pixels_over_threshold = 0;
  double fraction_over_threshold = 0.0;  // of the pixels of the larger extent
  int threshold = kDefaultDifferenceThreshold;
  int max_difference = 0;  // 0..255
  PixelBox changed_box;    // bounding box of the changed pixels; empty if none
};

// Throws InputError for an invalid image or a threshold outside 0..254.
ImageComparison CompareImages(const figure::Image& fresh, const figure::Image& golden,
                              const CompareOptions& options = {});

// The diff image, of the larger extent of the two: a faded grey copy of the golden image
// (new image where the golden has no pixel), changed pixels over the threshold in magenta,
// changed pixels within it in light orange, and the changed box outlined in blue 2 px outside it
// (so that a single changed pixel is easy to find). Throws InputError when the pixels were not
// compared (comparison.pixels_compared is false: the extents cross).
figure::Image DiffImage(const figure::Image& fresh, const figure::Image& golden,
                        const ImageComparison& comparison);

// Several lines, "  name: value", for terminals and reports.
std::string Describe(const ImageComparison& comparison);

// Zoomed views of a small change: the changed box grown by a margin of max(4 px, a quarter of
// its size) on each side and clipped to the extent, magnified by an integer factor so that its
// longer side approaches kZoomTargetPx (at most kMaxZoomFactor).
inline constexpr int kZoomTargetPx = 320;
inline constexpr int kMaxZoomFactor = 16;

struct Zoom {
  PixelBox box;    // in image pixels
  int factor = 1;  // 1: the change is too large to need a zoomed view
};
Zoom ZoomOnChange(const ImageComparison& comparison);

// The pixels of `box` magnified `factor` times (nearest neighbour); white outside the image.
figure::Image CropAndMagnify(const figure::Image& image, const PixelBox& box, int factor);

}  // namespace gyrophase::regress
