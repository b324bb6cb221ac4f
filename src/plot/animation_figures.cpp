#include "plot/animation_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "figure/compose.h"
#include "plot/plot_axes.h"
#include "plot/portrait_figure.h"

namespace gyrophase::plot {
namespace {

constexpr int kTrailChunks = 24;  // a fading trail in this many steps of opacity
constexpr double kTrailWidthPt = 2.2;
constexpr double kMarkerPt = 7.0;
constexpr double kInsetFraction = 0.34;  // of the drift panel's height
constexpr double kMarginPt = 8.0;
constexpr double kTitleSpacePt = 24.0;  // drift panel: room for the title lines

figure::Rgba Accent(const figure::FigureStyle& style) {
  return style.name == figure::StyleName::kColor ? figure::kOkabeIto[5] : style.ink;  // vermillion
}

figure::Rgba Muted(const figure::FigureStyle& style) { return figure::WithAlpha(style.ink, 0.35); }

figure::Stroke Pen(figure::Rgba color, double width_pt, std::vector<double> dash_pt = {}) {
  figure::Stroke s;
  s.color = color;
  s.width_pt = width_pt;
  s.dash_pt = std::move(dash_pt);
  return s;
}

// "%.*g" with a true minus sign.
std::string Number(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  std::string out;
  for (const char* c = text; *c; ++c)
    out += (*c == '-') ? std::string("\u2212") : std::string(1, *c);
  return out;
}

figure::Polyline WorldLine(std::vector<figure::Point> points, figure::Stroke stroke,
                           bool closed = false) {
  figure::Polyline line;
  line.points = std::move(points);
  line.view = 0;
  line.stroke = std::move(stroke);
  line.closed = closed;
  return line;
}

figure::MarkerSet Marker(const figure::Point& at, int view, figure::Rgba fill, figure::Rgba edge) {
  figure::MarkerSet m;
  m.positions = {at};
  m.view = view;
  m.style.shape = figure::MarkerShape::kCircle;
  m.style.size_pt = kMarkerPt;
  m.style.fill = fill;
  m.style.edge = edge;
  m.style.edge_width_pt = 0.8;
  return m;
}

std::vector<figure::Point> Circle(double z, double radius, int segments = 180) {
  std::vector<figure::Point> points;
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    points.push_back({radius * std::cos(a), radius * std::sin(a), z});
  }
  return points;
}

figure::Point ConeTip(double rho, double sigma) {
  return {std::sin(rho) * std::cos(sigma), std::sin(rho) * std::sin(sigma), std::cos(rho)};
}

// A data range that an axis can draw: widened around its centre when (nearly) empty.
std::pair<double, double> Drawable(double lo, double hi) {
  const double span = hi - lo, scale = std::max({std::abs(lo), std::abs(hi), 1e-300});
  if (!(span > 1e-9 * scale)) return {lo - 1e-3 * scale - 1e-9, hi + 1e-3 * scale + 1e-9};
  return {lo - 0.05 * span, hi + 0.05 * span};
}

// A time-history curve in a 2D plot, clipped to its area, with a marker at its last point.
void AddHistory(figure::Figure& f, const PlotAxes& axes, const std::vector<double>& x,
                const std::vector<double>& y, const figure::FigureStyle& style) {
  if (x.empty()) return;
  figure::Polyline curve;
  for (size_t i = 0; i < x.size(); ++i) curve.points.push_back(axes.ToPage(x[i], y[i]));
  curve.stroke = Pen(Accent(style), 1.4);
  curve.clip = axes.area();
  f.items.push_back(curve);
  figure::MarkerSet now =
      Marker(axes.ToPage(x.back(), y.back()), figure::kPageFrame, Accent(style), style.ink);
  now.style.size_pt = 5.0;
  now.clip = axes.area();
  f.items.push_back(now);
}

}  // namespace

figure::Figure NutationFigure(const NutationState& s, const AnimationFigureOptions& o) {
  PortraitFigureOptions po;
  po.style = o.style;
  po.width_in = o.width_in;
  po.height_in = o.height_in;
  po.dpi = o.dpi;
  po.azimuth_deg = o.azimuth_deg;
  po.elevation_deg = o.elevation_deg;
  po.class_labels = false;
  po.legend = false;
  figure::Figure f = PortraitFigure(*s.portrait, po);
  f.static_layer.items = f.items.size();  // the portrait; the trail, marker and clock move

  const figure::Rgba accent = Accent(o.style);
  const size_t n = s.trail.size();
  const size_t chunks = std::min<size_t>(kTrailChunks, n > 1 ? n - 1 : 0);
  for (size_t c = 0; c < chunks; ++c) {
    const size_t i0 = c * (n - 1) / chunks, i1 = (c + 1) * (n - 1) / chunks;
    const double alpha = 0.1 + 0.9 * static_cast<double>(c + 1) / static_cast<double>(chunks);
    figure::Polyline piece = WorldLine(
        {s.trail.begin() + static_cast<long>(i0), s.trail.begin() + static_cast<long>(i1) + 1},
        Pen(figure::WithAlpha(accent, alpha), kTrailWidthPt));
    piece.behind = Pen(figure::WithAlpha(accent, 0.35 * alpha), kTrailWidthPt);
    f.items.push_back(std::move(piece));
  }
  figure::MarkerSet marker = Marker(s.n, 0, accent, o.style.ink);
  marker.behind = marker.style;
  marker.behind->fill = figure::WithAlpha(accent, 0.4);
  marker.behind->edge = figure::WithAlpha(o.style.ink, 0.4);
  f.items.push_back(marker);

  std::string clock = "t = " + Number(s.t, 4) + " s";
  if (s.period > 0) clock += "  (t/T = " + Number(s.t / s.period, 3) + ")";
  f.items.push_back(PageText(clock, kMarginPt, f.page.HeightPt() - kMarginPt,
                             o.style.text.label_pt + 1.0, o.style.ink, figure::HAlign::kLeft,
                             figure::VAlign::kTop));
  return f;
}

figure::Figure DriftFigure(const DriftState& s, const AnimationFigureOptions& o,
                           const figure::FontSet& fonts) {
  figure::Figure f;
  f.page = {o.width_in, o.height_in, o.dpi, o.style.background};
  const double W = f.page.WidthPt(), H = f.page.HeightPt(), inset_h = kInsetFraction * H;
  figure::View view;
  view.camera = {o.azimuth_deg, o.elevation_deg, figure::Point(0.0, 0.0, 0.45), 0.95};
  view.viewport = {0.0, inset_h, W, H - inset_h - kTitleSpacePt};  // the text block above
  f.views.push_back(view);

  const figure::FigureStyle& st = o.style;
  const figure::Rgba accent = Accent(st), muted = Muted(st);
  // The suspension axes, ξ3 up.
  const char* names[] = {"\u03BE\u2081", "\u03BE\u2082", "\u03BE\u2083"};
  for (int i = 0; i < 3; ++i) {
    const figure::Point tip = 1.15 * figure::Point::Unit(i);
    f.items.push_back(WorldLine({figure::Point::Zero(), tip}, Pen(st.ink, 0.8)));
    figure::MarkerSet head;
    head.positions = {tip};
    head.directions = {figure::Point::Unit(i)};
    head.view = 0;
    head.style = {figure::MarkerShape::kArrowHead, 5.0, st.ink, st.ink, 0.0};
    f.items.push_back(head);
    figure::Text label;
    label.utf8 = names[i];
    label.anchor = 1.27 * figure::Point::Unit(i);
    label.view = 0;
    label.size_pt = st.text.label_pt;
    label.color = st.ink;
    label.halign = figure::HAlign::kCenter;
    label.valign = figure::VAlign::kMiddle;
    f.items.push_back(label);
  }
  figure::Polyline equator = WorldLine(Circle(0.0, 1.0), Pen(muted, 0.5, {2.0, 2.0}), true);
  f.items.push_back(equator);
  // The cone of half-angle ρ swept by L: its rim and four generators.
  f.items.push_back(WorldLine(Circle(std::cos(s.rho), std::sin(s.rho)), Pen(muted, 0.7), true));
  for (int k = 0; k < 4; ++k)
    f.items.push_back(WorldLine({figure::Point::Zero(), ConeTip(s.rho, k * std::numbers::pi / 2)},
                                Pen(muted, 0.5)));
  // Text that stays: the title and the mean drift rate; then the inset σ(t)'s axes.
  const double text_pt = st.text.label_pt + 1.0;
  double y = H - kMarginPt;
  if (!s.title.empty()) {
    f.items.push_back(PageText(s.title, kMarginPt, y, text_pt, st.ink, figure::HAlign::kLeft,
                               figure::VAlign::kTop));
    y -= 1.5 * text_pt;
  }
  f.items.push_back(PageText("mean \u03C3\u0307 = " + Number(s.mean_rate, 3) + " rad/s", kMarginPt,
                             y, st.text.tick_label_pt + 1.0, st.ink, figure::HAlign::kLeft,
                             figure::VAlign::kTop));
  y -= 1.5 * text_pt;
  const auto [lo, hi] = Drawable(s.sigma_lo, s.sigma_hi);
  const Axis x{0.0, s.t_end, AxisScale::kLinear, "t (s)"};
  const Axis yaxis{lo, hi, AxisScale::kLinear, "\u03C3 (rad)"};
  figure::Page inset_page = f.page;
  inset_page.height_in = inset_h / 72.0;
  const PlotAxes axes(PlotAreaFor(inset_page, x, yaxis, st, fonts, 4.0), x, yaxis);
  axes.Draw(f, st, fonts);
  f.static_layer.items = f.items.size();  // what follows moves with t

  // The trace of the tip of l(t) and l itself, the time, the history σ(t).
  if (!s.sigmas.empty()) {
    std::vector<figure::Point> trace;
    for (double sigma : s.sigmas) trace.push_back(ConeTip(s.rho, sigma));
    f.items.push_back(WorldLine(trace, Pen(accent, 2.4)));
    const figure::Point now = ConeTip(s.rho, s.sigmas.back());
    f.items.push_back(WorldLine({figure::Point::Zero(), now}, Pen(st.ink, 1.5)));
    f.items.push_back(Marker(now, 0, accent, st.ink));
  }
  if (!s.times.empty())
    f.items.push_back(PageText("t = " + Number(s.times.back(), 4) + " s", kMarginPt, y,
                               st.text.tick_label_pt + 1.0, st.ink, figure::HAlign::kLeft,
                               figure::VAlign::kTop));
  AddHistory(f, axes, s.times, s.sigmas, st);
  return f;
}

figure::Figure CompareFigure(const DriftState& left, const DriftState& right,
                             const AnimationFigureOptions& options, const figure::FontSet& fonts) {
  AnimationFigureOptions half = options;
  half.width_in = options.width_in / 2.0;
  return figure::SideBySide({DriftFigure(left, half, fonts), DriftFigure(right, half, fonts)});
}

figure::Figure SpinUpPanel(const SpinUpHistory& h, const AnimationFigureOptions& o,
                           const figure::FontSet& fonts) {
  figure::Figure f;
  f.page = {o.width_in, o.height_in, o.dpi, o.style.background};
  const auto [lo, hi] = Drawable(h.omega_lo, h.omega_hi);
  const Axis x{0.0, h.t_end, AxisScale::kLinear, "t (s)"};
  const Axis y{lo, hi, AxisScale::kLinear, "\u03A9 (rad/s)"};
  const PlotAxes axes(PlotAreaFor(f.page, x, y, o.style, fonts, 16.0), x, y);
  // The stationary speeds and the axes stay; Ω(t) and the readout move.
  for (double w : h.stationary_speeds) {
    if (w < lo || w > hi) continue;
    figure::Polyline line;
    line.points = {axes.ToPage(0.0, w), axes.ToPage(h.t_end, w)};
    line.stroke = Pen(Muted(o.style), 0.8, {3.0, 2.0});
    f.items.push_back(line);
  }
  axes.Draw(f, o.style, fonts);
  f.static_layer.items = f.items.size();
  AddHistory(f, axes, h.times, h.omegas, o.style);
  const figure::Rect& a = axes.area();
  if (!h.times.empty())
    f.items.push_back(PageText("t = " + Number(h.times.back(), 4) +
                                   " s,  \u03A9 = " + Number(h.omegas.back(), 6) + " rad/s",
                               a.x, f.page.HeightPt() - 4.0, o.style.text.tick_label_pt + 1.0,
                               o.style.ink, figure::HAlign::kLeft, figure::VAlign::kTop));
  return f;
}

}  // namespace gyrophase::plot
