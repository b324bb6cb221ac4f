#include "figure/figure_style.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "model/error.h"

namespace gyrophase::figure {
namespace {

// `c` mixed with white: (1 − amount)·white + amount·c (an opaque tint).
constexpr Rgba Tint(Rgba c, double amount) {
  return {1.0 - amount * (1.0 - c.r), 1.0 - amount * (1.0 - c.g), 1.0 - amount * (1.0 - c.b), 1.0};
}

Stroke Solid(Rgba color, double width_pt) { return {color, width_pt, {}, 0.0}; }
Stroke Dashed(Rgba color, double width_pt, double on_pt, double off_pt) {
  return {color, width_pt, {on_pt, off_pt}, 0.0};
}

MarkerStyle Marker(MarkerShape shape, double size_pt, Rgba fill, Rgba edge, double edge_pt) {
  return {shape, size_pt, fill, edge, edge_pt};
}

// Markers of the far side: the same shape, smaller and faded toward the background.
MarkerLook WithFadedBehind(const MarkerStyle& front, double fade) {
  MarkerStyle behind = front;
  behind.size_pt *= 0.85;
  behind.fill = WithAlpha(front.fill, fade);
  behind.edge = WithAlpha(front.edge, fade);
  return {front, behind};
}

// Equilibrium markers, the same in both styles: a minimum is a filled disc, a maximum a hollow
// circle, a saddle a hollow square (all centrally symmetric, so their centre is unambiguous).
void SetEquilibriumMarkers(PortraitLook& look, Rgba ink, Rgba paper, double fade) {
  look.minimum = WithFadedBehind(Marker(MarkerShape::kCircle, 4.2, ink, ink, 0.0), fade);
  look.maximum = WithFadedBehind(Marker(MarkerShape::kCircle, 4.6, paper, ink, 0.8), fade);
  look.saddle = WithFadedBehind(Marker(MarkerShape::kSquare, 4.6, paper, ink, 0.8), fade);
  look.flow_arrow = {Marker(MarkerShape::kArrowHead, 4.4, ink, ink, 0.0),
                     Marker(MarkerShape::kArrowHead, 3.6, WithAlpha(ink, fade), ink, 0.0)};
}

FigureStyle PaperStyle() {
  FigureStyle style;
  style.name = StyleName::kPaper;
  style.ink = kBlack;
  style.muted_ink = Rgb8(0x44, 0x44, 0x44);
  // The far side of the sphere: 60 % grey (153/255), the lightest that survives print at the
  // far side's thinnest line, 0.35 pt (issue 12 §3: 190/255 at 0.5 pt dropped out).
  const Rgba far = Rgb8(0x99, 0x99, 0x99);
  PortraitLook& p = style.portrait;
  p.sphere_fill = kWhite;
  p.sphere_shading = {1.0, 0.0, {0.0, 0.0, 1.0}};  // flat: a clean outline on white
  p.sphere_outline = Solid(kBlack, 0.8);
  p.separatrix = {Solid(kBlack, 1.25), Solid(far, 0.8)};
  p.about_min = {Solid(kBlack, 0.5), Solid(far, 0.35)};
  p.about_max = p.about_min;
  p.seam = {Dashed(kBlack, 0.65, 2.6, 1.4), Dashed(far, 0.5, 2.6, 1.4)};
  SetEquilibriumMarkers(p, kBlack, kWhite, 0.4);
  p.body_axis = {Solid(kBlack, 0.6), std::nullopt};
  p.unbalance = {Dashed(kBlack, 0.9, 2.2, 1.2), std::nullopt};
  p.unbalance_label = kBlack;
  PlotLook& plot = style.plot;
  plot.frame = Solid(kBlack, 0.6);
  plot.curve = Solid(kBlack, 1.0);
  plot.zero_line = Solid(Rgb8(0x80, 0x80, 0x80), 0.5);
  plot.spin_up_band = Rgb8(0xE4, 0xE4, 0xE4);
  plot.braking_band = kWhite;
  plot.stable_speed = Marker(MarkerShape::kCircle, 5.0, kBlack, kBlack, 0.0);
  plot.unstable_speed = Marker(MarkerShape::kCircle, 5.0, kWhite, kBlack, 0.9);
  return style;
}

FigureStyle ColorStyle() {
  FigureStyle style;
  style.name = StyleName::kColor;
  const Rgba ink = Rgb8(0x22, 0x22, 0x22);
  style.ink = ink;
  style.muted_ink = Rgb8(0x55, 0x55, 0x55);
  const Rgba orange = kOkabeIto[0], green = kOkabeIto[2], blue = kOkabeIto[4],
             vermillion = kOkabeIto[5], purple = kOkabeIto[6];
  constexpr double kFade = 0.45;  // alpha of the far side: still readable in greyscale print
  const auto curve = [&](Rgba color, double width_pt) {
    return CurveStyle{Solid(color, width_pt), Solid(WithAlpha(color, kFade), 0.75 * width_pt)};
  };
  PortraitLook& p = style.portrait;
  p.sphere_fill = Rgb8(0xF1, 0xF4, 0xF8);
  p.sphere_shading = {0.80, 0.22, {-0.4, 0.55, 0.73}};
  p.sphere_outline = Solid(ink, 0.75);
  p.separatrix = curve(ink, 1.3);
  p.about_min = curve(blue, 0.8);
  p.about_max = curve(vermillion, 0.8);
  // Classes by dash and weight as in the paper style, not by hue alone, so that they survive
  // greyscale print and colour-blind readers: the seam orbits dashed.
  p.seam = {Dashed(green, 1.0, 2.6, 1.4), Dashed(WithAlpha(green, kFade), 0.75, 2.6, 1.4)};
  SetEquilibriumMarkers(p, ink, kWhite, 0.45);
  p.body_axis = {Solid(ink, 0.6), std::nullopt};
  p.unbalance = {Solid(purple, 1.0), std::nullopt};
  p.unbalance_label = purple;
  PlotLook& plot = style.plot;
  plot.frame = Solid(ink, 0.6);
  plot.curve = Solid(blue, 1.1);
  plot.zero_line = Solid(Rgb8(0x88, 0x88, 0x88), 0.5);
  plot.spin_up_band = Tint(green, 0.13);
  plot.braking_band = Tint(orange, 0.16);
  plot.stable_speed = Marker(MarkerShape::kCircle, 5.0, ink, ink, 0.0);
  plot.unstable_speed = Marker(MarkerShape::kCircle, 5.0, kWhite, ink, 0.9);
  return style;
}

[[noreturn]] void BadSize(std::string_view text) {
  throw InputError("size '" + std::string(text) +
                   "': allowed: a positive length with a unit, square (\"3.5in\", \"89mm\", "
                   "\"8.9cm\", \"252pt\") or W x H (\"7x5in\", \"7inx5in\", \"180x120mm\")");
}

// Inches per unit of a length unit; 0 for an unknown unit.
double InchesPerUnit(std::string_view unit) {
  if (unit == "in") return 1.0;
  if (unit == "mm") return 1.0 / 25.4;
  if (unit == "cm") return 1.0 / 2.54;
  if (unit == "pt") return 1.0 / 72.0;
  return 0.0;
}

struct Length {
  double value = 0.0;
  std::string_view unit;  // may be empty
};

Length ParseLength(std::string_view text, std::string_view whole) {
  Length length;
  const char* end = text.data() + text.size();
  const auto [rest, error] = std::from_chars(text.data(), end, length.value);
  if (error != std::errc() || !std::isfinite(length.value) || length.value <= 0.0) BadSize(whole);
  length.unit = std::string_view(rest, static_cast<std::size_t>(end - rest));
  if (!length.unit.empty() && InchesPerUnit(length.unit) == 0.0) BadSize(whole);
  return length;
}

}  // namespace

StyleName ParseStyleName(std::string_view name) {
  if (name == "paper") return StyleName::kPaper;
  if (name == "color") return StyleName::kColor;
  throw InputError("style '" + std::string(name) +
                   "' is unknown; allowed: paper (monochrome, print-ready), color (Okabe-Ito "
                   "palette)");
}

const char* ToString(StyleName name) { return name == StyleName::kPaper ? "paper" : "color"; }

FigureStyle MakeStyle(StyleName name) {
  return name == StyleName::kPaper ? PaperStyle() : ColorStyle();
}

PageSizeIn ParsePageSize(std::string_view text) {
  const std::size_t x = text.find('x');
  Length width = ParseLength(text.substr(0, x), text);
  Length height = x == std::string_view::npos ? width : ParseLength(text.substr(x + 1), text);
  if (height.unit.empty()) BadSize(text);  // the unit is required at the end
  if (width.unit.empty()) width.unit = height.unit;
  return {width.value * InchesPerUnit(width.unit), height.value * InchesPerUnit(height.unit)};
}

}  // namespace gyrophase::figure
