#pragma once
// The fills of a categorical map (the atlas map, atlas_figure.h): one fill per category index,
// fixed by the style so that the same index looks the same in every figure, and a fill for
// cells without data.
//
// - paper: five greys (E6, C2, 9C, 74, 4A: steps of ~0x26, apart in greyscale print), taken
//   light, mid, dark, light-mid, mid-dark (E6, 9C, 4A, C2, 74) so that the first few
//   categories differ most, then the same greys with rising (/) hatching, then with falling
//   (\) hatching: 15 fills.
// - color: the Okabe–Ito palette (figure/color.h; safe under the common colour-vision
//   deficiencies) in the order sky blue, vermillion, bluish green, yellow, blue, orange,
//   reddish purple, then the same seven with rising hatching: 14 fills.
// Hatch lines are ink on light fills and white on dark ones (relative luminance below 0.25).
// Beyond the distinct fills the sequence repeats (the caller says so in a note).
// No data: the background with a muted cross hatch (×), which no category uses.
//
// Hatching is drawn in page points at a fixed phase (rising lines x − y = k·d, falling lines
// x + y = k·d, d = spacing·√2), so that neighbouring cells of one category continue each
// other's lines.

#include <optional>
#include <string>

#include "figure/figure.h"
#include "figure/figure_style.h"

namespace gyrophase::plot {

enum class Hatch { kNone, kRising, kFalling, kCross };

struct CategoryFill {
  figure::Rgba fill = figure::kWhite;
  Hatch hatch = Hatch::kNone;
  figure::Rgba hatch_color = figure::kBlack;
};

inline constexpr double kHatchSpacingPt = 2.4;  // between neighbouring hatch lines, across them
inline constexpr double kHatchWidthPt = 0.4;

// How many categories get fills of their own in `style` (15 paper, 14 color).
int DistinctCategoryFills(const figure::FigureStyle& style);

// The fill of category `index` (>= 0) in `style`.
CategoryFill CategoryFillFor(int index, const figure::FigureStyle& style);

// The fill of a cell without data.
CategoryFill NoDataFill(const figure::FigureStyle& style);

// `rect` filled with `fill` and its hatching clipped to `rect`. The fill (plot_axes.h
// AddFilledRect, id "background") covers `rect` grown by `overlap_pt` to the right and up
// (cut to `clip`), so that neighbours drawn later over that margin leave no anti-aliased seam
// between them; the hatch lines (one polyline per direction, id `hatch_id`) stay inside `rect`.
void AddCategoryFill(figure::Figure& figure, const figure::Rect& rect, const CategoryFill& fill,
                     const std::string& hatch_id, double overlap_pt = 0.0,
                     const std::optional<figure::Rect>& clip = std::nullopt);

}  // namespace gyrophase::plot
