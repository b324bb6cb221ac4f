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
constexpr double kLineSpacing = 1.3;  // text lines, in em of their size
constexpr double kDefaultFrameWidthIn = 6.4, kDefaultFrameHeightIn = 3.6;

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

// The size at which `text` fits `width_pt` (at most `size_pt`).
double FittedSize(const figure::FontSet& fonts, const std::string& text, double size_pt,
                  double width_pt) {
  const double w = TextWidthPt(fonts, figure::Font::kSans, text, size_pt);
  return w > width_pt ? size_pt * width_pt / w : size_pt;
}

// The scale of an animation page: its own, or FrameTextScale of the page.
double TextScaleOf(const AnimationFigureOptions& o) {
  return o.text_scale > 0.0 ? o.text_scale : FrameTextScale(o);
}

// A time-history curve in a 2D plot, clipped to its area, with a marker at its last point
// (not clipped: the plot's range holds it, and half a marker at the frame's edge reads as lost).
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
  f.items.push_back(now);
}

}  // namespace

double FrameTextScale(const AnimationFigureOptions& o) {
  return std::clamp(
      std::min(o.width_in / kDefaultFrameWidthIn, o.height_in / kDefaultFrameHeightIn), 0.6, 1.5);
}

figure::FigureStyle ScaledText(figure::FigureStyle style, double scale) {
  style.text.label_pt *= scale;
  style.text.tick_label_pt *= scale;
  style.text.number_pt *= scale;
  return style;
}

std::pair<double, double> DriftSigmaRange(const DriftState& s) {
  const double end = s.sigma0 + s.mean_rate * s.t_end;
  return {std::min({s.sigma_lo, s.sigma0, end}), std::max({s.sigma_hi, s.sigma0, end})};
}

figure::Figure NutationFigure(const NutationState& s, const AnimationFigureOptions& o) {
  return NutationFrame(s, o, NutationPortrait(*s.portrait, o));
}

figure::Figure NutationPortrait(const Portrait& portrait, const AnimationFigureOptions& o) {
  PortraitFigureOptions po;
  po.style = ScaledText(o.style, TextScaleOf(o));
  po.width_in = o.width_in;
  po.height_in = o.height_in;
  po.dpi = o.dpi;
  po.azimuth_deg = o.azimuth_deg;
  po.elevation_deg = o.elevation_deg;
  po.class_labels = false;
  po.legend = false;
  figure::Figure f = PortraitFigure(portrait, po);
  f.static_layer.items = f.items.size();  // the portrait; the trail, marker and clock move
  return f;
}

figure::Figure NutationFrame(const NutationState& s, const AnimationFigureOptions& o,
                             const figure::Figure& portrait) {
  figure::Figure f = portrait;
  const double label_pt = ScaledText(o.style, TextScaleOf(o)).text.label_pt;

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
                             label_pt + TextScaleOf(o), o.style.ink, figure::HAlign::kLeft,
                             figure::VAlign::kTop));
  return f;
}

figure::Figure DriftFigure(const DriftState& s, const AnimationFigureOptions& o,
                           const figure::FontSet& fonts) {
  figure::Figure f;
  f.page = {o.width_in, o.height_in, o.dpi, o.style.background};
  const double W = f.page.WidthPt(), H = f.page.HeightPt(), inset_h = kInsetFraction * H;
  const double scale = TextScaleOf(o);
  const figure::FigureStyle st = ScaledText(o.style, scale);
  // The text block at the top left: the title, the mean drift rate, the time; each line at
  // most the panel's width.
  const double title_pt = FittedSize(fonts, s.title, st.text.label_pt + scale, W - 2 * kMarginPt);
  const std::string rate_text = "mean \u03C3\u0307 = " + Number(s.mean_rate, 3) + " rad/s (dashed)";
  const std::string clock_sample = "t = " + Number(s.t_end, 4) + " s";
  const double line_pt = std::min(
      FittedSize(fonts, rate_text, st.text.tick_label_pt + scale, W - 2 * kMarginPt),
      FittedSize(fonts, clock_sample + "00", st.text.tick_label_pt + scale, W - 2 * kMarginPt));
  const double text_block =
      kMarginPt + (s.title.empty() ? 0.0 : kLineSpacing * title_pt) + 2.0 * kLineSpacing * line_pt;
  figure::View view;
  view.camera = {o.azimuth_deg, o.elevation_deg, figure::Point(0.0, 0.0, 0.45), 0.95};
  view.viewport = {0.0, inset_h, W, std::max(H - inset_h - text_block, 0.2 * H)};
  f.views.push_back(view);

  const figure::Rgba accent = Accent(st), muted = Muted(st);
  // The suspension axes, ξ3 up.
  const char* names[] = {"\u03BE\u2081", "\u03BE\u2082", "\u03BE\u2083"};
  for (int i = 0; i < 3; ++i) {
    const figure::Point tip = 1.15 * figure::Point::Unit(i);
    figure::Polyline axis = WorldLine({figure::Point::Zero(), tip}, Pen(st.ink, 0.8));
    axis.id = std::string("axis ") + names[i];  // named by its label below
    f.items.push_back(axis);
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
    label.names = axis.id;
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
  double y = H - kMarginPt;
  if (!s.title.empty()) {
    f.items.push_back(PageText(s.title, kMarginPt, y, title_pt, st.ink, figure::HAlign::kLeft,
                               figure::VAlign::kTop));
    y -= kLineSpacing * title_pt;
  }
  f.items.push_back(PageText(rate_text, kMarginPt, y, line_pt, st.ink, figure::HAlign::kLeft,
                             figure::VAlign::kTop));
  y -= kLineSpacing * line_pt;
  const auto [sigma_lo, sigma_hi] = DriftSigmaRange(s);
  const auto [lo, hi] = Drawable(sigma_lo, sigma_hi);
  const Axis x{0.0, s.t_end, AxisScale::kLinear, "t (s)"};
  const Axis yaxis{lo, hi, AxisScale::kLinear, "\u03C3 (rad)"};
  figure::Page inset_page = f.page;
  inset_page.height_in = inset_h / 72.0;
  const PlotAxes axes(PlotAreaFor(inset_page, x, yaxis, st, fonts, 4.0), x, yaxis, st, fonts);
  // The mean drift σ0 + mean_rate·t, dashed.
  figure::Polyline mean = figure::Polyline();
  mean.points = {axes.ToPage(0.0, s.sigma0),
                 axes.ToPage(s.t_end, s.sigma0 + s.mean_rate * s.t_end)};
  mean.stroke = Pen(st.ink, 0.8, {3.0, 2.0});
  mean.clip = axes.area();
  mean.id = "mean drift";
  f.items.push_back(mean);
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
    f.items.push_back(PageText("t = " + Number(s.times.back(), 4) + " s", kMarginPt, y, line_pt,
                               st.ink, figure::HAlign::kLeft, figure::VAlign::kTop));
  AddHistory(f, axes, s.times, s.sigmas, st);
  return f;
}

figure::Figure CompareFigure(const DriftState& left, const DriftState& right,
                             const AnimationFigureOptions& options, const figure::FontSet& fonts) {
  AnimationFigureOptions half = options;
  half.width_in = options.width_in / 2.0;
  half.text_scale = TextScaleOf(options);
  // One σ axis for both: the union of their ranges (and mean-drift lines).
  const auto [l_lo, l_hi] = DriftSigmaRange(left);
  const auto [r_lo, r_hi] = DriftSigmaRange(right);
  DriftState a = left, b = right;
  a.sigma_lo = b.sigma_lo = std::min(l_lo, r_lo);
  a.sigma_hi = b.sigma_hi = std::max(l_hi, r_hi);
  return figure::SideBySide({DriftFigure(a, half, fonts), DriftFigure(b, half, fonts)});
}

figure::Figure SpinUpPanel(const SpinUpHistory& h, const AnimationFigureOptions& o,
                           const figure::FontSet& fonts) {
  figure::Figure f;
  f.page = {o.width_in, o.height_in, o.dpi, o.style.background};
  const double scale = TextScaleOf(o);
  const figure::FigureStyle st = ScaledText(o.style, scale);
  const double readout_pt = st.text.tick_label_pt + scale;
  // The limit speed's label goes on the side of its line away from the run (above when the
  // rotor spins up to it); the range leaves a fifth of the span there for it.
  const bool from_below = h.limit_speed && h.omega_lo < *h.limit_speed;  // the run lies below
  auto [lo, hi] = Drawable(h.omega_lo, h.omega_hi);
  if (h.limit_speed) (from_below ? hi : lo) += (from_below ? 0.2 : -0.2) * (hi - lo);
  const Axis x{0.0, h.t_end, AxisScale::kLinear, "t (s)"};
  const Axis y{lo, hi, AxisScale::kLinear, "\u03A9 (rad/s)"};
  const double top_pt = 2.0 * kLineSpacing * readout_pt;
  const PlotAxes axes(PlotAreaFor(f.page, x, y, st, fonts, top_pt), x, y, st, fonts);
  const figure::Rect& a = axes.area();
  // The stationary speeds and the axes stay; Ω(t) and the readout move.
  for (double w : h.stationary_speeds) {
    if (w < lo || w > hi) continue;
    figure::Polyline line;
    line.points = {axes.ToPage(0.0, w), axes.ToPage(h.t_end, w)};
    line.stroke = Pen(Muted(st), 0.8, {3.0, 2.0});
    line.id = "stationary speed";
    f.items.push_back(line);
  }
  if (h.limit_speed && *h.limit_speed >= lo && *h.limit_speed <= hi) {
    const double Y = axes.PageY(*h.limit_speed) + (from_below ? 2.0 : -2.0);
    figure::Text label = PageText((h.limit_stable ? "limit " : "") + Number(*h.limit_speed, 4) +
                                      (h.limit_stable ? " rad/s (stable)" : " rad/s (unstable)"),
                                  a.x + a.width - st.plot.major_tick_pt - 2.0, Y,
                                  st.text.tick_label_pt, st.ink, figure::HAlign::kRight,
                                  from_below ? figure::VAlign::kBottom : figure::VAlign::kTop);
    label.names = "stationary speed";
    f.items.push_back(label);
  }
  axes.Draw(f, st, fonts);
  f.static_layer.items = f.items.size();
  AddHistory(f, axes, h.times, h.omegas, st);
  if (!h.times.empty())
    f.items.push_back(PageText("t = " + Number(h.times.back(), 4) +
                                   " s,  \u03A9 = " + Number(h.omegas.back(), 6) + " rad/s",
                               a.x, f.page.HeightPt() - 4.0,
                               FittedSize(fonts, "t = 0.0000e+00 s,  \u03A9 = 00.0000 rad/s",
                                          readout_pt, f.page.WidthPt() - a.x - 4.0),
                               st.ink, figure::HAlign::kLeft, figure::VAlign::kTop));
  return f;
}

}  // namespace gyrophase::plot
