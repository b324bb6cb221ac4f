#include "plot/plot_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "model/error.h"

namespace gyrophase::plot {
namespace {

constexpr double kTickLabelGapPt = 2.5;  // between a tick label and the frame
constexpr double kAxisLabelGapPt = 3.5;  // between the y tick labels and the y axis label
constexpr double kXLabelGapPt = 1.0;     // between the x tick labels' and axis label's boxes
constexpr double kPageMarginPt = 3.0;    // around everything
constexpr double kRelativeSlack = 1e-9;  // ticks this close to a limit (in steps) count as inside

const char* const kSuperscriptDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};

std::string Superscript(int k) {
  std::string out = k < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(k))) out += kSuperscriptDigits[c - '0'];
  return out;
}

// "-" -> U+2212 (a typographic minus, the width of "+").
std::string WithMinusSign(std::string text) {
  if (!text.empty() && text[0] == '-') text.replace(0, 1, "−");
  return text;
}

std::string FixedDecimals(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return WithMinusSign(buffer);
}

// The axis's scale transform: v, log10 v or S(v) (plot_axes.h).
double Transformed(const Axis& axis, double value) {
  switch (axis.scale) {
    case AxisScale::kLog:
      return std::log10(value);
    case AxisScale::kSymLog:
      return SymLog(value, axis.linear_threshold);
    case AxisScale::kLinear:
      break;
  }
  return value;
}

double Fraction(const Axis& axis, double value) {
  const double lo = Transformed(axis, axis.min), hi = Transformed(axis, axis.max);
  return (Transformed(axis, value) - lo) / (hi - lo);
}

Ticks TicksOf(const Axis& axis, int target = 5) {
  switch (axis.scale) {
    case AxisScale::kLog:
      return LogTicks(axis.min, axis.max);
    case AxisScale::kSymLog:
      return SymLogTicks(axis.min, axis.max, axis.linear_threshold);
    case AxisScale::kLinear:
      break;
  }
  return LinearTicks(axis.min, axis.max, target);
}

// j × 10^k as a label: fixed decimals for 10⁻³ ≤ |v| < 10⁵, else "j×10ᵏ" (LogTicks' manner).
std::string PowerLabel(double value) {
  if (value == 0.0) return "0";
  const int k = static_cast<int>(std::floor(std::log10(std::abs(value)) + 1e-9));
  const long j = std::lround(std::abs(value) / std::pow(10.0, k));
  const std::string sign = value < 0 ? "−" : "";
  if (k >= -3 && k <= 4) return FixedDecimals(value, std::max(0, -k));
  return sign + (j == 1 ? "" : std::to_string(j) + "×") + "10" + Superscript(k);
}

double MaxLabelWidth(const Ticks& ticks, const figure::FontSet& fonts, double size_pt) {
  double width = 0.0;
  for (const std::string& label : ticks.labels)
    width = std::max(width, TextWidthPt(fonts, figure::Font::kSans, label, size_pt));
  return width;
}

// Height of a line of text from its descender to its ascender, points.
double LineHeightPt(const figure::FontSet& fonts, double size_pt) {
  const figure::FontMetrics m = fonts.Layout(figure::Font::kSans, "0").metrics;
  return (m.ascender - m.descender) * size_pt;
}

// A top-aligned text's box reaches (cap − descender) em below its anchor and
// (ascender − cap) em above it (text_layout.cpp: the baseline is a cap height below).
double BelowTopAnchor(const figure::FontSet& fonts, double size_pt) {
  const figure::FontMetrics m = fonts.Layout(figure::Font::kSans, "0").metrics;
  return (m.cap_height - m.descender) * size_pt;
}
double AboveTopAnchor(const figure::FontSet& fonts, double size_pt) {
  const figure::FontMetrics m = fonts.Layout(figure::Font::kSans, "0").metrics;
  return (m.ascender - m.cap_height) * size_pt;
}

// From the frame's bottom down to the x axis label's (top) anchor: the tick labels' boxes,
// kXLabelGapPt, and the part of the axis label's box above its anchor.
double XAxisLabelDrop(const figure::FontSet& fonts, double tick_pt, double label_pt) {
  return kTickLabelGapPt + BelowTopAnchor(fonts, tick_pt) + kXLabelGapPt +
         AboveTopAnchor(fonts, label_pt);
}

// Whether the labels of `ticks`, centred on their ticks along `length_pt` points of `axis`,
// keep kTickLabelMinGapEm apart: widths along a horizontal axis, line heights along a vertical.
bool LabelsFit(const Ticks& ticks, const Axis& axis, double length_pt, bool horizontal,
               double size_pt, const figure::FontSet& fonts) {
  const double gap = kTickLabelMinGapEm * size_pt;
  double previous_end = -1e300;
  for (std::size_t i = 0; i < ticks.major.size(); ++i) {
    const double at = length_pt * Fraction(axis, ticks.major[i]);
    const double extent = horizontal
                              ? TextWidthPt(fonts, figure::Font::kSans, ticks.labels[i], size_pt)
                              : LineHeightPt(fonts, size_pt);
    if (at - 0.5 * extent < previous_end + gap) return false;
    previous_end = at + 0.5 * extent;
  }
  return true;
}

// Every m-th major of `ticks`, counted from `anchor` (an index kept); the rest become minors.
Ticks EveryMth(const Ticks& ticks, std::size_t m, std::size_t anchor) {
  Ticks out;
  out.power_of_ten = ticks.power_of_ten;
  out.minor = ticks.minor;
  for (std::size_t i = 0; i < ticks.major.size(); ++i) {
    const std::size_t distance = i > anchor ? i - anchor : anchor - i;
    if (distance % m == 0) {
      out.major.push_back(ticks.major[i]);
      out.labels.push_back(ticks.labels[i]);
    } else {
      out.minor.push_back(ticks.major[i]);
    }
  }
  std::sort(out.minor.begin(), out.minor.end());
  return out;
}

figure::Polyline PageLine(std::vector<figure::Point> points, const figure::Stroke& stroke,
                          bool closed = false) {
  figure::Polyline line;
  line.points = std::move(points);
  line.stroke = stroke;
  line.closed = closed;
  return line;
}

}  // namespace

Ticks LinearTicks(double min, double max, int target) {
  Ticks ticks;
  target = std::max(target, 1);
  const double raw = (max - min) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  // The step of 1, 2 or 5 × 10^k whose interval count is nearest the target.
  double multiple = 1.0;
  for (double m : {2.0, 5.0, 10.0}) {
    if (std::abs((max - min) / (m * magnitude) - target) <
        std::abs((max - min) / (multiple * magnitude) - target)) {
      multiple = m;
    }
  }
  const double step = multiple * magnitude;
  const double minor_step = step / (multiple == 2.0 ? 4.0 : 5.0);
  const double max_abs = std::max(std::abs(min), std::abs(max));
  ticks.power_of_ten =
      max_abs >= 1e4 || max_abs < 1e-2 ? static_cast<int>(std::floor(std::log10(max_abs))) : 0;
  const double unit = std::pow(10.0, ticks.power_of_ten);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step / unit) + 1e-9)));
  const double slack = kRelativeSlack * (max - min);
  for (double k = std::ceil((min - slack) / step); k * step <= max + slack; k += 1.0) {
    const double value = k == 0.0 ? 0.0 : k * step;
    ticks.major.push_back(value);
    ticks.labels.push_back(FixedDecimals(value / unit, decimals));
  }
  for (double k = std::ceil((min - slack) / minor_step); k * minor_step <= max + slack; k += 1.0) {
    const double value = k * minor_step;
    const double in_steps = value / step;
    if (std::abs(in_steps - std::round(in_steps)) > 1e-6) ticks.minor.push_back(value);
  }
  return ticks;
}

Ticks LogTicks(double min, double max) {
  Ticks ticks;
  const int first = static_cast<int>(std::floor(std::log10(min)));
  const int last = static_cast<int>(std::ceil(std::log10(max)));
  const bool narrow = std::log10(max) - std::log10(min) < 2.0;
  for (int k = first; k <= last; ++k) {
    const double decade = std::pow(10.0, k);
    for (int j = 1; j <= 9; ++j) {
      const double value = j * decade;
      if (value < min * (1.0 - kRelativeSlack) || value > max * (1.0 + kRelativeSlack)) continue;
      const bool major = j == 1 || (narrow && (j == 2 || j == 5));
      if (!major) {
        ticks.minor.push_back(value);
        continue;
      }
      ticks.major.push_back(value);
      if (k >= -3 && k <= 4) {
        ticks.labels.push_back(FixedDecimals(value, std::max(0, -k)));
      } else {
        ticks.labels.push_back((j == 1 ? "" : std::to_string(j) + "×") + "10" + Superscript(k));
      }
    }
  }
  return ticks;
}

double SymLog(double value, double c) {
  return std::copysign(std::log10(1.0 + std::abs(value) / c), value);
}

Ticks SymLogTicks(double min, double max, double c) {
  Ticks ticks;
  const double reach = std::max(std::abs(min), std::abs(max));
  const auto inside = [&](double v) {
    const double slack = kRelativeSlack * std::max(std::abs(v), c);
    return v >= min - slack && v <= max + slack;
  };
  std::vector<double> majors = {0.0};
  for (double p = c; p <= reach * (1.0 + kRelativeSlack); p *= 10.0) {
    majors.push_back(p);
    majors.push_back(-p);
  }
  std::sort(majors.begin(), majors.end());
  for (double v : majors) {
    if (!inside(v)) continue;
    ticks.major.push_back(v);
    ticks.labels.push_back(PowerLabel(v));
  }
  return ticks;
}

Ticks FittedTicks(const Axis& axis, double length_pt, bool horizontal, double size_pt,
                  const figure::FontSet& fonts) {
  const auto fits = [&](const Ticks& t) {
    return LabelsFit(t, axis, length_pt, horizontal, size_pt, fonts);
  };
  if (axis.scale == AxisScale::kLinear) {
    Ticks ticks;
    for (int target = 5; target >= 1; --target) {
      ticks = LinearTicks(axis.min, axis.max, target);
      if (fits(ticks)) break;
    }
    return ticks;
  }
  Ticks all = TicksOf(axis);
  if (axis.scale == AxisScale::kLog && !fits(all)) {  // first the decades alone
    Ticks decades = all;
    decades.major.clear();
    decades.labels.clear();
    for (std::size_t i = 0; i < all.major.size(); ++i) {
      const double k = std::log10(all.major[i]);
      if (std::abs(k - std::round(k)) < 1e-9) {
        decades.major.push_back(all.major[i]);
        decades.labels.push_back(all.labels[i]);
      } else {
        decades.minor.push_back(all.major[i]);
      }
    }
    std::sort(decades.minor.begin(), decades.minor.end());
    all = decades;
  }
  // Keep 0 on a symlog axis (the sign change the scale is for).
  const auto zero = std::find(all.major.begin(), all.major.end(), 0.0);
  const std::size_t anchor =
      zero == all.major.end() ? 0 : static_cast<std::size_t>(zero - all.major.begin());
  for (std::size_t m = 1; m < std::max<std::size_t>(all.major.size(), 2); ++m) {
    const Ticks thinned = EveryMth(all, m, anchor);
    if (fits(thinned)) return thinned;
  }
  return EveryMth(all, std::max<std::size_t>(all.major.size(), 1), anchor);
}

void ValidateAxis(const Axis& axis, const char* name) {
  std::ostringstream message;
  message.precision(17);
  if (!std::isfinite(axis.min) || !std::isfinite(axis.max) || !(axis.min < axis.max)) {
    message << name << " axis range [" << axis.min << ", " << axis.max
            << "]: allowed: finite limits with min < max";
  } else if (axis.scale == AxisScale::kLog && axis.min <= 0.0) {
    message << name << " axis range [" << axis.min << ", " << axis.max
            << "]: a logarithmic axis needs min > 0";
  } else if (axis.scale == AxisScale::kSymLog &&
             !(std::isfinite(axis.linear_threshold) && axis.linear_threshold > 0.0)) {
    message << name << " axis linear threshold " << axis.linear_threshold
            << ": a symmetric-log axis needs a finite threshold > 0";
  } else {
    return;
  }
  throw InputError(message.str());
}

PlotAxes::PlotAxes(figure::Rect area, Axis x, Axis y)
    : area_(area), x_(std::move(x)), y_(std::move(y)) {
  ValidateAxis(x_, "x");
  ValidateAxis(y_, "y");
  x_ticks_ = TicksOf(x_);
  y_ticks_ = TicksOf(y_);
}

PlotAxes::PlotAxes(figure::Rect area, Axis x, Axis y, const figure::FigureStyle& style,
                   const figure::FontSet& fonts)
    : area_(area), x_(std::move(x)), y_(std::move(y)) {
  ValidateAxis(x_, "x");
  ValidateAxis(y_, "y");
  x_ticks_ = FittedTicks(x_, area_.width, true, style.text.tick_label_pt, fonts);
  y_ticks_ = FittedTicks(y_, area_.height, false, style.text.tick_label_pt, fonts);
}

double PlotAxes::PageX(double x) const { return area_.x + area_.width * Fraction(x_, x); }
double PlotAxes::PageY(double y) const { return area_.y + area_.height * Fraction(y_, y); }

void PlotAxes::Draw(figure::Figure& figure, const figure::FigureStyle& style,
                    const figure::FontSet& fonts) const {
  const figure::PlotLook& look = style.plot;
  const double x0 = area_.x, x1 = area_.x + area_.width;
  const double y0 = area_.y, y1 = area_.y + area_.height;
  figure.items.emplace_back(PageLine({figure::Point(x0, y0, 0), figure::Point(x1, y0, 0),
                                      figure::Point(x1, y1, 0), figure::Point(x0, y1, 0)},
                                     look.frame, true));
  const auto tick_marks = [&](const std::vector<double>& values, bool along_x, double length) {
    for (double v : values) {
      if (along_x) {
        const double X = PageX(v);
        figure.items.emplace_back(
            PageLine({figure::Point(X, y0, 0), figure::Point(X, y0 + length, 0)}, look.frame));
        figure.items.emplace_back(
            PageLine({figure::Point(X, y1, 0), figure::Point(X, y1 - length, 0)}, look.frame));
      } else {
        const double Y = PageY(v);
        figure.items.emplace_back(
            PageLine({figure::Point(x0, Y, 0), figure::Point(x0 + length, Y, 0)}, look.frame));
        figure.items.emplace_back(
            PageLine({figure::Point(x1, Y, 0), figure::Point(x1 - length, Y, 0)}, look.frame));
      }
    }
  };
  const Ticks xt = XTicks(), yt = YTicks();
  tick_marks(xt.major, true, look.major_tick_pt);
  tick_marks(xt.minor, true, look.minor_tick_pt);
  tick_marks(yt.major, false, look.major_tick_pt);
  tick_marks(yt.minor, false, look.minor_tick_pt);

  const double tick_pt = style.text.tick_label_pt, label_pt = style.text.label_pt;
  for (std::size_t i = 0; i < xt.major.size(); ++i) {
    figure.items.emplace_back(PageText(xt.labels[i], PageX(xt.major[i]), y0 - kTickLabelGapPt,
                                       tick_pt, style.ink, figure::HAlign::kCenter,
                                       figure::VAlign::kTop));
  }
  for (std::size_t i = 0; i < yt.major.size(); ++i) {
    figure.items.emplace_back(PageText(yt.labels[i], x0 - kTickLabelGapPt, PageY(yt.major[i]),
                                       tick_pt, style.ink, figure::HAlign::kRight,
                                       figure::VAlign::kMiddle));
  }
  // x label below the tick labels' boxes, y label left of the widest one.
  const double x_label_y = y0 - XAxisLabelDrop(fonts, tick_pt, label_pt);
  if (!x_.label.empty())
    figure.items.emplace_back(PageText(x_.label, 0.5 * (x0 + x1), x_label_y, label_pt, style.ink,
                                       figure::HAlign::kCenter, figure::VAlign::kTop));
  const double y_label_x =
      x0 - kTickLabelGapPt - MaxLabelWidth(yt, fonts, tick_pt) - kAxisLabelGapPt;
  if (!y_.label.empty())
    figure.items.emplace_back(PageText(y_.label, y_label_x, 0.5 * (y0 + y1), label_pt, style.ink,
                                       figure::HAlign::kCenter, figure::VAlign::kBottom, 90.0));
  for (const auto& [ticks, vertical] : {std::pair{&xt, false}, std::pair{&yt, true}}) {
    if (ticks->power_of_ten == 0) continue;
    const std::string factor = "×10" + Superscript(ticks->power_of_ten);
    if (vertical) {
      figure.items.emplace_back(PageText(factor, x0, y1 + 2.0, tick_pt, style.ink,
                                         figure::HAlign::kLeft, figure::VAlign::kBottom));
    } else {
      figure.items.emplace_back(PageText(factor, x1, x_label_y, tick_pt, style.ink,
                                         figure::HAlign::kRight, figure::VAlign::kTop));
    }
  }
}

figure::Rect PlotAreaFor(const figure::Page& page, const Axis& x, const Axis& y,
                         const figure::FigureStyle& style, const figure::FontSet& fonts,
                         double top_pt) {
  ValidateAxis(x, "x");
  ValidateAxis(y, "y");
  const double tick_pt = style.text.tick_label_pt, label_pt = style.text.label_pt;
  const double bottom =
      kPageMarginPt + XAxisLabelDrop(fonts, tick_pt, label_pt) + BelowTopAnchor(fonts, label_pt);
  const double height = page.HeightPt() - bottom - top_pt;
  const Ticks yt = FittedTicks(y, height, false, tick_pt, fonts);
  const double left = kPageMarginPt + LineHeightPt(fonts, label_pt) + kAxisLabelGapPt +
                      MaxLabelWidth(yt, fonts, tick_pt) + kTickLabelGapPt;
  // The right margin holds half the last x label; the labels depend on the width they are
  // fitted to, so fit twice and keep the wider margin.
  double right = kPageMarginPt + 4.0;
  for (int pass = 0; pass < 2; ++pass) {
    const Ticks xt = FittedTicks(x, page.WidthPt() - left - right, true, tick_pt, fonts);
    const double last_label =
        xt.labels.empty() ? 0.0
                          : TextWidthPt(fonts, figure::Font::kSans, xt.labels.back(), tick_pt);
    right = std::max(right, kPageMarginPt + 0.5 * last_label);
  }
  return {left, bottom, page.WidthPt() - left - right, height};
}

void AddFilledRect(figure::Figure& figure, const figure::Rect& rect, figure::Rgba color,
                   const std::optional<figure::Rect>& clip) {
  figure::Polyline band;
  const double mid = rect.y + 0.5 * rect.height;
  band.points = {figure::Point(rect.x, mid, 0.0), figure::Point(rect.x + rect.width, mid, 0.0)};
  band.stroke = {color, rect.height, {}, 0.0};
  band.clip = clip;
  band.id = "background";  // a filled box, not a curve (layout_audit.h)
  figure.items.emplace_back(std::move(band));
}

double TextWidthPt(const figure::FontSet& fonts, figure::Font font, const std::string& utf8,
                   double size_pt) {
  return fonts.Layout(font, utf8).advance_em * size_pt;
}

namespace {

constexpr double kLegendGapPt = 4.0;        // sample to text
constexpr double kLegendColumnGapPt = 9.0;  // between the entries of a row
double LegendRowPt(const figure::FigureStyle& style) { return 1.35 * style.text.tick_label_pt; }

std::vector<double> LegendEntryWidths(const std::vector<LegendEntry>& entries,
                                      const figure::FigureStyle& style,
                                      const figure::FontSet& fonts) {
  std::vector<double> widths;
  for (const LegendEntry& entry : entries)
    widths.push_back(kLegendSampleWidthPt + kLegendGapPt +
                     TextWidthPt(fonts, figure::Font::kSans, entry.text, style.text.tick_label_pt));
  return widths;
}

}  // namespace

figure::Rect LegendSize(const std::vector<LegendEntry>& entries, const figure::FigureStyle& style,
                        const figure::FontSet& fonts, LegendLayout layout) {
  const bool row = layout == LegendLayout::kRow;
  figure::Rect box;
  const std::vector<double> widths = LegendEntryWidths(entries, style, fonts);
  for (double w : widths) box.width = row ? box.width + w : std::max(box.width, w);
  if (row && !widths.empty())
    box.width += kLegendColumnGapPt * static_cast<double>(widths.size() - 1);
  box.height = LegendRowPt(style) * (row ? 1.0 : static_cast<double>(entries.size()));
  return box;
}

figure::Rect LegendBox(const figure::Rect& size, const figure::Rect& area, Corner corner) {
  const bool left = corner == Corner::kTopLeft || corner == Corner::kBottomLeft;
  const bool top = corner == Corner::kTopLeft || corner == Corner::kTopRight;
  figure::Rect box = size;
  box.x = left ? area.x + kLegendMarginPt : area.x + area.width - kLegendMarginPt - box.width;
  box.y = top ? area.y + area.height - kLegendMarginPt - box.height : area.y + kLegendMarginPt;
  return box;
}

figure::Rect AddLegend(figure::Figure& figure, const std::vector<LegendEntry>& entries,
                       const figure::Rect& area, Corner corner, const figure::FigureStyle& style,
                       const figure::FontSet& fonts, LegendLayout layout) {
  const figure::Rect box = LegendBox(LegendSize(entries, style, fonts, layout), area, corner);
  DrawLegend(figure, entries, box, style, fonts, layout);
  return box;
}

void DrawLegend(figure::Figure& figure, const std::vector<LegendEntry>& entries,
                const figure::Rect& box, const figure::FigureStyle& style,
                const figure::FontSet& fonts, LegendLayout layout) {
  const double size_pt = style.text.tick_label_pt, row_pt = LegendRowPt(style);
  const std::vector<double> widths = LegendEntryWidths(entries, style, fonts);
  const bool row = layout == LegendLayout::kRow;
  AddFilledRect(figure, {box.x - 1.5, box.y - 1.5, box.width + 3.0, box.height + 3.0},
                style.background);
  double x = box.x;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double y =
        row ? box.y + 0.5 * row_pt : box.y + box.height - row_pt * (static_cast<double>(i) + 0.5);
    if (!row) x = box.x;
    if (entries[i].line) {
      figure::Polyline sample =
          PageLine({figure::Point(x, y, 0.0), figure::Point(x + kLegendSampleWidthPt, y, 0.0)},
                   *entries[i].line);
      sample.id = "legend";  // a key's sample: no label's concern (layout_audit.h)
      figure.items.emplace_back(std::move(sample));
    }
    if (entries[i].marker) {
      figure::MarkerSet marker;
      marker.positions = {figure::Point(x + 0.5 * kLegendSampleWidthPt, y, 0.0)};
      marker.style = *entries[i].marker;
      marker.id = "legend";
      figure.items.emplace_back(std::move(marker));
    }
    figure::Text text =
        PageText(entries[i].text, x + kLegendSampleWidthPt + kLegendGapPt, y, size_pt, style.ink,
                 figure::HAlign::kLeft, figure::VAlign::kMiddle);
    text.names = "legend";
    figure.items.emplace_back(std::move(text));
    x += widths[i] + kLegendColumnGapPt;
  }
}

figure::Text PageText(std::string utf8, double x, double y, double size_pt, figure::Rgba color,
                      figure::HAlign h, figure::VAlign v, double rotation_deg) {
  figure::Text text;
  text.utf8 = std::move(utf8);
  text.anchor = figure::Point(x, y, 0.0);
  text.size_pt = size_pt;
  text.color = color;
  text.halign = h;
  text.valign = v;
  text.rotation_deg = rotation_deg;
  return text;
}

}  // namespace gyrophase::plot
