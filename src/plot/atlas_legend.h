#pragma once
// The legend of the atlas figures (atlas_figure.h): plot_axes.h legend entries (sample, then
// text) in a grid above the plot: as many columns as fit the width given (each as wide as its
// widest entry, kAtlasLegendColumnGapPt apart), filled row by row from the top left; the grid
// is right-aligned. With one row this is the spin-up figure's one-row legend. An entry may be a
// swatch of a category fill (category_fills.h): a square of side kSwatchSidePt with the fill,
// its hatching and a muted rim, in the sample's place.
//
// Rows are kAtlasLegendRowGapPt apart (more than the 1.5 pt background each entry draws about
// itself, so that no row's background covers the row above).

#include <optional>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "plot/category_fills.h"
#include "plot/plot_axes.h"

namespace gyrophase::plot {

inline constexpr double kSwatchSidePt = 6.5;
inline constexpr double kAtlasLegendRowGapPt = 3.0;
inline constexpr double kAtlasLegendColumnGapPt = 9.0;  // as a plot_axes.h legend row

struct AtlasLegendEntry {
  std::string text;
  std::optional<figure::Stroke> line;         // a line sample
  std::optional<figure::MarkerStyle> marker;  // a marker sample (over the line sample)
  std::optional<CategoryFill> swatch;         // instead of line and marker
};

struct AtlasLegendLayout {
  std::vector<std::vector<AtlasLegendEntry>> rows;  // top row first
  std::vector<double> column_widths;                // points, left column first
  double width = 0.0;                               // points: columns and gaps
  double height = 0.0;                              // points, from the top row's top
  bool too_wide = false;  // an entry alone is wider than the width allowed
};

// The entries in the grid of the most columns whose width is at most `max_width_pt` (one
// column, and too_wide set, when even that is wider).
AtlasLegendLayout WrapAtlasLegend(const std::vector<AtlasLegendEntry>& entries, double max_width_pt,
                                  const figure::FigureStyle& style, const figure::FontSet& fonts);

// Draws the grid with its top at `top` and its right edge at `right` (page points), its left
// edge clamped to `left` at the least.
void DrawAtlasLegend(figure::Figure& figure, const AtlasLegendLayout& layout, double left,
                     double right, double top, const figure::FigureStyle& style,
                     const figure::FontSet& fonts);

}  // namespace gyrophase::plot
