// The animation frames' figures (plot/animation_figures.h) built from made-up states, read back
// the way a viewer reads them: through the tick labels drawn on the page.
#include "plot/animation_figures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "figure/layout_audit.h"

namespace gyrophase::plot {
namespace {

// A number label as drawn (U+2212 for minus), or NaN for other text.
double LabelValue(std::string text) {
  const std::string minus = "\u2212";
  if (text.rfind(minus, 0) == 0) text.replace(0, minus.size(), "-");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' ? v : std::nan("");
}

// The page position of each tick label of one half of the page: y labels (right-aligned,
// middle) map value → page y, x labels (centred, top) value → page x.
struct AxisReading {
  std::map<double, double> y, x;
  // Page points per data unit from the outermost two labels.
  static double Scale(const std::map<double, double>& m) {
    return (m.rbegin()->second - m.begin()->second) / (m.rbegin()->first - m.begin()->first);
  }
};

AxisReading ReadAxes(const figure::Figure& f, double x_from, double x_to) {
  AxisReading r;
  for (const figure::Item& item : f.items) {
    const auto* t = std::get_if<figure::Text>(&item);
    if (!t || t->view != figure::kPageFrame || t->anchor.x() < x_from || t->anchor.x() >= x_to)
      continue;
    const double v = LabelValue(t->utf8);
    if (std::isnan(v)) continue;
    if (t->halign == figure::HAlign::kRight && t->valign == figure::VAlign::kMiddle)
      r.y[v] = t->anchor.y();
    if (t->halign == figure::HAlign::kCenter && t->valign == figure::VAlign::kTop)
      r.x[v] = t->anchor.x();
  }
  return r;
}

// A centre orbit drifting by −3.7 rad over 50 s, and a seam orbit wobbling ±0.4 rad about a
// slow drift: the ranges of the example (issue 12 §5).
DriftState DriftRun(double mean_rate, double wobble) {
  DriftState s;
  s.rho = 1.0;
  s.t_end = 50.0;
  s.mean_rate = mean_rate;
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.5 * k;
    s.times.push_back(t);
    s.sigmas.push_back(mean_rate * t + wobble * std::sin(0.5 * t));
  }
  s.sigma0 = s.sigmas.front();
  s.sigma_lo = *std::min_element(s.sigmas.begin(), s.sigmas.end());
  s.sigma_hi = *std::max_element(s.sigmas.begin(), s.sigmas.end());
  return s;
}

TEST(AnimationFigures, CompareDrawsBothRunsOnOneSigmaAxisWithTheirMeanDrift) {
  const figure::FontSet fonts;
  const DriftState centre = DriftRun(-0.0698, 0.3), seam = DriftRun(-0.00388, 0.4);
  AnimationFigureOptions o;
  const figure::Figure f = CompareFigure(centre, seam, o, fonts);
  const double half = 0.5 * f.page.WidthPt();
  const AxisReading left = ReadAxes(f, 0.0, half), right = ReadAxes(f, half, 2.0 * half);
  ASSERT_GE(left.y.size(), 2u);
  ASSERT_GE(left.x.size(), 2u);
  // One σ axis: the same labels at the same heights (the halves differ by a shift along x only).
  EXPECT_EQ(left.y, right.y);
  // Every σ(t) panel draws its mean drift σ0 + mean_rate·t: its slope read through the tick
  // labels is the state's mean rate. The labels sit at the ticks' exact page positions, so the
  // reading is exact to rounding: 1e-9 relative is generous, a line off by one tick step or
  // drawn with the other panel's rate is off by more than 1 %.
  constexpr double kRelative = 1e-9;
  int lines = 0;
  for (const figure::Item& item : f.items) {
    const auto* line = std::get_if<figure::Polyline>(&item);
    if (!line || line->id != "mean drift") continue;
    const bool is_left = line->points.front().x() < half;
    const AxisReading& r = is_left ? left : right;
    const double rate = is_left ? centre.mean_rate : seam.mean_rate;
    const figure::Point& a = line->points.front();
    const figure::Point& b = line->points.back();
    const double slope =
        ((b.y() - a.y()) / AxisReading::Scale(r.y)) / ((b.x() - a.x()) / AxisReading::Scale(r.x));
    EXPECT_NEAR(slope, rate, kRelative * std::abs(rate)) << (is_left ? "left" : "right");
    ++lines;
  }
  EXPECT_EQ(lines, 2);
}

TEST(AnimationFigures, EndMarkersAreNotClippedAndStayOnThePage) {
  const figure::FontSet fonts;
  AnimationFigureOptions o;
  SpinUpHistory h;
  for (int k = 0; k <= 20; ++k) {
    h.times.push_back(100.0 * k);
    h.omegas.push_back(50.0 - 12.0 * std::exp(-0.002 * 100.0 * k));
  }
  h.t_end = 2000.0;
  h.omega_lo = h.omegas.front();
  h.omega_hi = 50.0;
  h.stationary_speeds = {50.0};
  h.limit_speed = 50.0;
  for (const figure::Figure& f :
       {DriftFigure(DriftRun(-0.07, 0.3), o, fonts), SpinUpPanel(h, o, fonts)}) {
    int markers = 0;
    for (std::size_t i = f.static_layer.items; i < f.items.size(); ++i)
      if (const auto* m = std::get_if<figure::MarkerSet>(&f.items[i])) {
        if (m->view != figure::kPageFrame) continue;
        EXPECT_FALSE(m->clip.has_value());
        ++markers;
      }
    EXPECT_EQ(markers, 1);
    const figure::LayoutAudit audit = figure::AuditLayout(f, fonts);
    EXPECT_EQ(audit.outside_page, 0);
    EXPECT_EQ(audit.text_overlaps, 0);
  }
  // The limit speed is labelled.
  const figure::Figure panel = SpinUpPanel(h, o, fonts);
  bool labelled = false;
  for (const figure::Item& item : panel.items)
    if (const auto* t = std::get_if<figure::Text>(&item))
      labelled |= t->utf8 == "limit 50 rad/s (stable)";
  EXPECT_TRUE(labelled);
}

}  // namespace
}  // namespace gyrophase::plot
