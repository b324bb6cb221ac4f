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

namespace gyrophase::plot {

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
  PlotAxes(figure::Rect area, Axis x, Axis y);

  double PageX(double x) const;
  double PageY(double y) const;
  figure::Point ToPage(double x, double y) const { return {PageX(x), PageY(y), 0.0}; }
  const figure::Rect& area() const { return area_; }
  const Axis& x() const { return x_; }
  const Axis& y() const { return y_; }
  Ticks XTicks() const;
  Ticks YTicks() const;

  // The frame, inward ticks on all four sides, tick labels below and left, axis labels.
  void Draw(figure::Figure& figure, const figure::FigureStyle& style,
            const figure::FontSet& fonts) const;

 private:
  figure::Rect area_;
  Axis x_, y_;
};

// The plot area inside `page` that leaves room for the tick and axis labels of `x` and `y`
// (measured with `fonts`) and a top margin of `top_pt` (for annotations above the plot).
figure::Rect PlotAreaFor(const figure::Page& page, const Axis& x, const Axis& y,
                         const figure::FigureStyle& style, const figure::FontSet& fonts,
                         double top_pt);

// An axis-aligned filled rectangle (drawn as one stroke with butt caps as wide as the rect).
void AddFilledRect(figure::Figure& figure, const figure::Rect& rect, figure::Rgba color,
                   const std::optional<figure::Rect>& clip = std::nullopt);

struct LegendEntry {
  std::string text;
  std::optional<figure::Stroke> line;  // a line sample
  std::optional<figure::MarkerStyle>
      marker;  // a marker sample (drawn over the line sample, if any)
};

enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

inline constexpr double kLegendMarginPt = 5.0;  // from the edges of the area
inline constexpr double kLegendSampleWidthPt = 15.0;

enum class LegendLayout { kColumn, kRow };

// The size (x = y = 0) of the box a legend of these entries occupies.
figure::Rect LegendSize(const std::vector<LegendEntry>& entries, const figure::FigureStyle& style,
                        const figure::FontSet& fonts, LegendLayout layout = LegendLayout::kColumn);

// Where a box of `size` goes in a corner of `area`, kLegendMarginPt inside its edges.
figure::Rect LegendBox(const figure::Rect& size, const figure::Rect& area, Corner corner);

// The entries in a column (or a row) at LegendBox(LegendSize(...), area, corner), on a
// background-coloured box; returns the box the legend occupies.
figure::Rect AddLegend(figure::Figure& figure, const std::vector<LegendEntry>& entries,
                       const figure::Rect& area, Corner corner, const figure::FigureStyle& style,
                       const figure::FontSet& fonts, LegendLayout layout = LegendLayout::kColumn);

// The same legend drawn into a box placed by the caller (of LegendSize's size).
void DrawLegend(figure::Figure& figure, const std::vector<LegendEntry>& entries,
                const figure::Rect& box, const figure::FigureStyle& style,
                const figure::FontSet& fonts, LegendLayout layout = LegendLayout::kColumn);

// A page-frame text item at (x, y) points.
figure::Text PageText(std::string utf8, double x, double y, double size_pt, figure::Rgba color,
                      figure::HAlign h, figure::VAlign v, double rotation_deg = 0.0);

// Width of a text in points.
double TextWidthPt(const figure::FontSet& fonts, figure::Font font, const std::string& utf8,
                   double size_pt);

}  // namespace gyrophase::plot
