#include "plot/category_fills.h"

#include <array>
#include <cmath>
#include <numbers>

#include "plot/plot_axes.h"

namespace gyrophase::plot {
namespace {

using figure::Rgb8;
using figure::Rgba;

constexpr std::array<Rgba, 5> kPaperGreys{Rgb8(0xE6, 0xE6, 0xE6), Rgb8(0x9C, 0x9C, 0x9C),
                                          Rgb8(0x4A, 0x4A, 0x4A), Rgb8(0xC2, 0xC2, 0xC2),
                                          Rgb8(0x74, 0x74, 0x74)};
// Okabe–Ito (figure::kOkabeIto: orange 0, sky blue 1, bluish green 2, yellow 3, blue 4,
// vermillion 5, reddish purple 6) in the order of the header.
constexpr std::array<int, 7> kColorOrder{1, 5, 2, 3, 4, 0, 6};
constexpr Hatch kPaperHatches[] = {Hatch::kNone, Hatch::kRising, Hatch::kFalling};
constexpr Hatch kColorHatches[] = {Hatch::kNone, Hatch::kRising};
constexpr double kDarkLuminance = 0.25;  // hatch in white below this relative luminance
constexpr double kHatchMarginPt = 2.0;   // the zigzag turns this far outside the rect

double Linear(double srgb) {
  return srgb <= 0.04045 ? srgb / 12.92 : std::pow((srgb + 0.055) / 1.055, 2.4);
}
double RelativeLuminance(const Rgba& c) {
  return 0.2126 * Linear(c.r) + 0.7152 * Linear(c.g) + 0.0722 * Linear(c.b);
}

CategoryFill WithHatch(Rgba fill, Hatch hatch, Rgba ink) {
  return {fill, hatch, RelativeLuminance(fill) < kDarkLuminance ? figure::kWhite : ink};
}

// One family of parallel hatch lines across `rect`, as one boustrophedon polyline whose turns
// lie kHatchMarginPt outside `rect` (cut away by the clip). Rising: x − y = k·d; falling:
// x + y = k·d.
void AddHatchLines(figure::Figure& figure, const figure::Rect& rect, bool rising,
                   const figure::Stroke& stroke, const std::string& id) {
  const double d = kHatchSpacingPt * std::numbers::sqrt2;
  const double y0 = rect.y - kHatchMarginPt, y1 = rect.y + rect.height + kHatchMarginPt;
  // The range of c = x ∓ y over the rect's corners.
  const double c_lo = rising ? rect.x - (rect.y + rect.height) : rect.x + rect.y;
  const double c_hi =
      rising ? rect.x + rect.width - rect.y : rect.x + rect.width + rect.y + rect.height;
  const long k0 = std::lround(std::floor(c_lo / d)), k1 = std::lround(std::ceil(c_hi / d));
  figure::Polyline lines;
  bool up = true;
  for (long k = k0; k <= k1; ++k, up = !up) {
    const double c = static_cast<double>(k) * d;
    const auto at = [&](double y) { return figure::Point(rising ? c + y : c - y, y, 0.0); };
    lines.points.push_back(at(up ? y0 : y1));
    lines.points.push_back(at(up ? y1 : y0));
  }
  lines.stroke = stroke;
  lines.clip = rect;
  lines.id = id;
  figure.items.emplace_back(std::move(lines));
}

}  // namespace

int DistinctCategoryFills(const figure::FigureStyle& style) {
  return style.name == figure::StyleName::kPaper
             ? static_cast<int>(kPaperGreys.size() * std::size(kPaperHatches))
             : static_cast<int>(kColorOrder.size() * std::size(kColorHatches));
}

CategoryFill CategoryFillFor(int index, const figure::FigureStyle& style) {
  const int k = index % DistinctCategoryFills(style);
  if (style.name == figure::StyleName::kPaper) {
    const int n = static_cast<int>(kPaperGreys.size());
    return WithHatch(kPaperGreys[static_cast<std::size_t>(k % n)],
                     kPaperHatches[static_cast<std::size_t>(k / n)], style.ink);
  }
  const int n = static_cast<int>(kColorOrder.size());
  return WithHatch(figure::kOkabeIto[static_cast<std::size_t>(kColorOrder[k % n])],
                   kColorHatches[static_cast<std::size_t>(k / n)], style.ink);
}

CategoryFill NoDataFill(const figure::FigureStyle& style) {
  return {style.background, Hatch::kCross, Rgb8(0xAA, 0xAA, 0xAA)};
}

void AddCategoryFill(figure::Figure& figure, const figure::Rect& rect, const CategoryFill& fill,
                     const std::string& hatch_id, double overlap_pt,
                     const std::optional<figure::Rect>& clip) {
  AddFilledRect(figure, {rect.x, rect.y, rect.width + overlap_pt, rect.height + overlap_pt},
                fill.fill, clip);
  if (fill.hatch == Hatch::kNone) return;
  const figure::Stroke stroke{fill.hatch_color, kHatchWidthPt, {}, 0.0};
  if (fill.hatch != Hatch::kFalling) AddHatchLines(figure, rect, true, stroke, hatch_id);
  if (fill.hatch != Hatch::kRising) AddHatchLines(figure, rect, false, stroke, hatch_id);
}

}  // namespace gyrophase::plot
