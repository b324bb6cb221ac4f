#pragma once
// 2D plot furniture in the page frame (points): axes with linear, logarithmic or symmetric-log
// scales, ticks and tick labels, axis labels, filled rectangles and legends. Used by the spin-up
// plot, the animation panels and the portrait's legend.
//
//   PlotAxes axes(PlotAreaFor(page, x, y, style, fonts), x, y);
//   axes.Draw(figure, style, fonts);          // frame, ticks, labels
//   Point p = axes.ToPage(omega, im_n1);      // data -> page points
//
// Data → page: linear  X = area.x + area.width · (x − min)/(max − min),
//              log     X = area.x + area.width · (log10 x − log10 min)/(log10 max − log10 min),
//              symlog X = area.x + area.width · (S(x) − S(min))/(S(max) − S(min)),
//                     S(v) = sign(v) · log10(1 + |v|/c), c = Axis::linear_threshold > 0:
//                     linear (slope 1/(c ln 10)) for |v| ≪ c, logarithmic for |v| ≫ c, so that
//                     a sign change near 0 stays visible next to values 10^k times larger;
// and the same for y. Tick labels use U+2212 for minus signs; large or small linear ranges
// are labelled in units of 10^k with "×10^k" written above the axis.
// Tick density follows the space: PlotAxes built with a style and fonts (and PlotAreaFor) use
// FittedTicks, so that neighbouring tick labels keep at least kTickLabelMinGapEm apart.

#include <optional>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"

namespace gyrophase::plot {

enum class AxisScale { kLinear, kLog, kSymLog };

struct Axis {
  double min = 0.0;
  double max = 1.0;
  AxisScale scale = AxisScale::kLinear;
  std::string label;              // with units, e.g. "Ω (rad/s)"
  double linear_threshold = 1.0;  // kSymLog: c, the half-width of the linear part (data units)
};

// S(v) = sign(v) · log10(1 + |v|/c), the symmetric-log transform of kSymLog (c > 0).
double SymLog(double value, double c);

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

// Majors at 0 and ±c·10^k (k ≥ 0) inside [min, max], labelled "j×10ᵏ" beyond the fixed-decimal
// range 10⁻³ … 10⁴; no minors (FittedTicks turns the majors it leaves unlabelled into minors).
// Requires c > 0 and min < max.
Ticks SymLogTicks(double min, double max, double c);

// Labels at least this far apart (in em of the tick-label size) along an axis.
inline constexpr double kTickLabelMinGapEm = 0.6;

// The ticks of `axis` (LinearTicks, LogTicks or SymLogTicks) thinned to fit `length_pt` points
// of axis: linear, the largest target ≤ 5 intervals (down to 2) whose labels keep
// kTickLabelMinGapEm apart (across for a horizontal axis, their line height for a vertical
// one); log and symlog, every m-th major label (the others become minor ticks).
Ticks FittedTicks(const Axis& axis, double length_pt, bool horizontal, double size_pt,
                  const figure::FontSet& fonts);

// Throws InputError when the axis cannot be drawn: min >= max, non-finite limits, a log axis
// with min <= 0, or a symlog axis with a threshold that is not finite and > 0.
void ValidateAxis(const Axis& axis, const char* name);

class PlotAxes {
 public:
  // Ticks at the default density (LinearTicks target 5, LogTicks, SymLogTicks).
  PlotAxes(figure::Rect area, Axis x, Axis y);
  // Ticks fitted to the area (FittedTicks at the style's tick-label size).
  PlotAxes(figure::Rect area, Axis x, Axis y, const figure::FigureStyle& style,
           const figure::FontSet& fonts);

  double PageX(double x) const;
  double PageY(double y) const;
  figure::Point ToPage(double x, double y) const { return {PageX(x), PageY(y), 0.0}; }
  const figure::Rect& area() const { return area_; }
  const Axis& x() const { return x_; }
  const Axis& y() const { return y_; }
  const Ticks& XTicks() const { return x_ticks_; }
  const Ticks& YTicks() const { return y_ticks_; }

  // The frame, inward ticks on all four sides, tick labels below and left, axis labels (none
  // for an empty label).
  void Draw(figure::Figure& figure, const figure::FigureStyle& style,
            const figure::FontSet& fonts) const;

 private:
  figure::Rect area_;
  Axis x_, y_;
  Ticks x_ticks_, y_ticks_;
};

// The plot area inside `page` that leaves room for the tick and axis labels of `x` and `y`
// (measured with `fonts`, ticks as FittedTicks) and a top margin of `top_pt` (for annotations
// above the plot).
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
