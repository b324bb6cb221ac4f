#pragma once
// 2D plot furniture in the page frame (points): axes with linear or logarithmic scales, ticks
// and tick labels, axis labels, filled rectangles and legends. Used by the spin-up plot and by
// the portrait's legend (and later by animation insets).
//
//   PlotAxes axes(PlotAreaFor(page, x, y, style, fonts), x, y);
//   axes.Draw(figure, style, fonts);          // frame, ticks, labels
//   Point p = axes.ToPage(omega, im_n1);      // data -> page points
//
// Data → page: linear  X = area.x + area.width · (x − min)/(max − min),
//              log     X = area.x + area.width · (log10 x − log10 min)/(log10 max − log10 min),
// and the same for y. Tick labels use U+2212 for minus signs; large or small linear ranges
// are labelled in units of 10^k with "×10^k" written above the axis.

#include <optional>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"

namespace gyrophase::figure {

enum class AxisScale { kLinear, kLog };

struct Axis {
  double min = 0.0;
  double max = 1.0;
  AxisScale scale = AxisScale::kLinear;
  std::string label;  // with units, e.g. "Ω (rad/s)"
};

struct Ticks {
  std::vector<double> major;        // data values, inside [min, max]
  std::vector<std::string> labels;  // one per major tick
  std::vector<double> minor;
  int power_of_ten = 0;  // labels are in units of 10^power_of_ten (linear axes only)
};

// Ticks at 1, 2 or 5 × 10^k spaced so that there are about `target` intervals (at least 3).
Ticks LinearTicks(double min, double max, int target = 5);
// Majors at the decades (with 2 and 5 × 10^k as well when the range spans less than two
// decades), minors at 2..9 × 10^k. Requires 0 < min < max.
Ticks LogTicks(double min, double max);

// Throws InputError when the axis cannot be drawn: min >= max, non-finite limits, or a log axis
// with min <= 0.
void ValidateAxis(const Axis& axis, const char* name);

class PlotAxes {
 public:
  PlotAxes(Rect area, Axis x, Axis y);

  double PageX(double x) const;
  double PageY(double y) const;
  Point ToPage(double x, double y) const { return {PageX(x), PageY(y), 0.0}; }
  const Rect& area() const { return area_; }
  const Axis& x() const { return x_; }
  const Axis& y() const { return y_; }
  Ticks XTicks() const;
  Ticks YTicks() const;

  // The frame, inward ticks on all four sides, tick labels below and left, axis labels.
  void Draw(Figure& figure, const FigureStyle& style, const FontSet& fonts) const;

 private:
  Rect area_;
  Axis x_, y_;
};

// The plot area inside `page` that leaves room for the tick and axis labels of `x` and `y`
// (measured with `fonts`) and a top margin of `top_pt` (for annotations above the plot).
Rect PlotAreaFor(const Page& page, const Axis& x, const Axis& y, const FigureStyle& style,
                 const FontSet& fonts, double top_pt);

// An axis-aligned filled rectangle (drawn as one stroke with butt caps as wide as the rect).
void AddFilledRect(Figure& figure, const Rect& rect, Rgba color,
                   const std::optional<Rect>& clip = std::nullopt);

struct LegendEntry {
  std::string text;
  std::optional<Stroke> line;         // a line sample
  std::optional<MarkerStyle> marker;  // a marker sample (drawn over the line sample, if any)
};

enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

inline constexpr double kLegendMarginPt = 5.0;  // from the edges of the area
inline constexpr double kLegendSampleWidthPt = 15.0;

enum class LegendLayout { kColumn, kRow };

// The size (x = y = 0) of the box a legend of these entries occupies.
Rect LegendSize(const std::vector<LegendEntry>& entries, const FigureStyle& style,
                const FontSet& fonts, LegendLayout layout = LegendLayout::kColumn);

// Where a box of `size` goes in a corner of `area`, kLegendMarginPt inside its edges.
Rect LegendBox(const Rect& size, const Rect& area, Corner corner);

// The entries in a column (or a row) at LegendBox(LegendSize(...), area, corner), on a
// background-coloured box; returns the box the legend occupies.
Rect AddLegend(Figure& figure, const std::vector<LegendEntry>& entries, const Rect& area,
               Corner corner, const FigureStyle& style, const FontSet& fonts,
               LegendLayout layout = LegendLayout::kColumn);

// The same legend drawn into a box placed by the caller (of LegendSize's size).
void DrawLegend(Figure& figure, const std::vector<LegendEntry>& entries, const Rect& box,
                const FigureStyle& style, const FontSet& fonts,
                LegendLayout layout = LegendLayout::kColumn);

// A page-frame text item at (x, y) points.
Text PageText(std::string utf8, double x, double y, double size_pt, Rgba color, HAlign h, VAlign v,
              double rotation_deg = 0.0);

// Width of a text in points.
double TextWidthPt(const FontSet& fonts, Font font, const std::string& utf8, double size_pt);

}  // namespace gyrophase::figure
