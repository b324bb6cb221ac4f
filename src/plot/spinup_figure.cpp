#include "plot/spinup_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "figure/layout_audit.h"
#include "model/error.h"
#include "plot/plot_axes.h"

namespace gyrophase::plot {
namespace {

constexpr double kHeadRoom = 0.08;         // of the Im N1 range, above and below the curve
constexpr double kLinearSpan = 1.5;        // linear axis: up to 1.5 × the largest speed
constexpr double kLogDecadesAround = 1.0;  // log axis: a decade either side of the speeds
constexpr double kSpeedLabelOffsetPt = 4.0;
// Below the inward ticks to a band name's top (the text box reaches ~1.5 pt above its
// top-aligned anchor: the font's ascender over its cap height).
constexpr double kBandNameGapPt = 3.0;
constexpr double kCrowdedPt = 10.0;  // a speed this near the axis start or another
constexpr double kInsetFractions[] = {0.3, 0.22, 0.16};  // the zoom's plot, of the figure's
constexpr double kInsetMinPt = 15.0;      // the zoom's plot area at least this wide and tall
constexpr double kInsetTextScale = 0.85;  // the zoom's tick labels, of the figure's
constexpr int kInsetSamples = 300;
constexpr double kSymLogThresholdDivisor = 5.0;  // c ≤ the smallest lobe's peak / 5

std::string SpeedLabel(double omega) {
  char buffer[64];
  // Four significant digits: enough to tell the speeds apart, short enough to read.
  std::snprintf(buffer, sizeof buffer, "%.4g", omega);
  return buffer;
}

std::vector<double> SampleOmegas(const SpinUpAnalysis& analysis, const OmegaRange& range,
                                 bool log_omega, int samples) {
  std::vector<double> omegas;
  const int n = std::max(samples, 2);
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / (n - 1);
    omegas.push_back(log_omega ? range.min * std::pow(range.max / range.min, t)
                               : range.min + t * (range.max - range.min));
  }
  for (const StationarySpeed& s : analysis.speeds)
    if (s.omega > range.min && s.omega < range.max) omegas.push_back(s.omega);
  std::sort(omegas.begin(), omegas.end());
  return omegas;
}

// The largest |Im N1| of each lobe of the sampled curve (the stretches between its sign
// changes, the ends of the range closing the first and last).
std::vector<double> LobePeaks(const std::vector<double>& values) {
  std::vector<double> peaks;
  double peak = 0.0;
  int sign = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    const int s = v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
    if (s != 0 && sign != 0 && s != sign) {
      peaks.push_back(peak);
      peak = 0.0;
    }
    if (s != 0) sign = s;
    peak = std::max(peak, std::abs(v));
  }
  if (peak > 0.0) peaks.push_back(peak);
  return peaks;
}

// The largest 1, 2 or 5 × 10^k at most `value` (> 0).
double NiceBelow(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= value * (1.0 + 1e-12)) return m * decade;
  return decade;
}

TorqueScale TorqueScaleOf(const std::vector<double>& values, const SpinUpFigureOptions& options) {
  const std::vector<double> peaks = LobePeaks(values);
  TorqueScale scale;
  if (peaks.empty()) return scale;
  const auto [smallest, largest] = std::minmax_element(peaks.begin(), peaks.end());
  scale.lobe_ratio = *largest / *smallest;
  scale.symlog = options.symlog_torque.value_or(scale.lobe_ratio > kSymLogLobeRatio);
  scale.threshold = NiceBelow(*smallest / kSymLogThresholdDivisor);
  return scale;
}

struct BandName {
  std::string text;
  double center_x = 0.0;  // page points
  double width = 0.0;     // points
  int row = 0;            // 0: the top row
};

// The band names, each centred on its band's visible part, in the first row (from the top)
// where it keeps 3 pt from the names already there and inside the plot's inner frame.
std::vector<BandName> PlaceBandNames(const SpinUpAnalysis& analysis, const OmegaRange& range,
                                     const Axis& x, const figure::Rect& area, double size_pt,
                                     const figure::FontSet& fonts) {
  const PlotAxes axes(area, x, {0.0, 1.0, AxisScale::kLinear, ""});
  const double inner_x0 = area.x + 4.0, inner_x1 = area.x + area.width - 4.0;
  std::vector<BandName> names;
  for (const SpeedBand& band : analysis.bands) {
    if (band.effect == TorqueEffect::kNone) continue;
    const double from = std::max(band.from, range.min);
    const double to = std::isinf(band.to) ? range.max : std::min(band.to, range.max);
    if (!(to > from)) continue;
    BandName n;
    n.text = band.effect == TorqueEffect::kSpinUp ? "spin-up" : "braking";
    n.width = TextWidthPt(fonts, figure::Font::kSansOblique, n.text, size_pt);
    n.center_x = std::clamp(0.5 * (axes.PageX(from) + axes.PageX(to)), inner_x0 + 0.5 * n.width,
                            inner_x1 - 0.5 * n.width);
    for (n.row = 0;; ++n.row) {
      const bool free = std::none_of(names.begin(), names.end(), [&](const BandName& o) {
        return o.row == n.row &&
               std::abs(o.center_x - n.center_x) < 0.5 * (o.width + n.width) + 3.0;
      });
      if (free) break;
    }
    names.push_back(n);
  }
  return names;
}

// The first stationary speed closer than kCrowdedPt on the page to the Ω axis's start or to a
// neighbouring speed, with the Ω half-width of its zoom (0.9 × the room on its tighter side).
struct CrowdedSpeed {
  const StationarySpeed* speed = nullptr;
  double half_width = 0.0;  // rad/s
};
CrowdedSpeed FindCrowdedSpeed(const SpinUpAnalysis& analysis, const PlotAxes& axes) {
  const Axis& x = axes.x();
  std::vector<const StationarySpeed*> shown;
  for (const StationarySpeed& s : analysis.speeds)
    if (s.omega > x.min && s.omega < x.max) shown.push_back(&s);
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const double before = i == 0 ? x.min : shown[i - 1]->omega;
    const double after = i + 1 == shown.size() ? x.max : shown[i + 1]->omega;
    const double w = shown[i]->omega;
    const double page_room =
        std::min(axes.PageX(w) - axes.PageX(before), axes.PageX(after) - axes.PageX(w));
    if (page_room < kCrowdedPt) return {shown[i], 0.9 * std::min(w - before, after - w)};
  }
  return {};
}

// The zoom's drawing in `box`: its background, zero line, curve, axes (plot area `inner`,
// relative to the box) and the speed's marker.
void DrawSpeedInset(figure::Figure& figure, const figure::Rect& box, const figure::Rect& inner,
                    const Axis& x, const Axis& y, const OmegaRange& range,
                    const std::vector<double>& omegas, const std::vector<double>& values,
                    const StationarySpeed& speed, const figure::MarkerStyle& speed_marker,
                    const figure::FigureStyle& style, const figure::FontSet& fonts);

// How a zero of Im N1 is marked: stable or unstable speed, or, when the suspension does not
// hold the rotor, invalid (SpinUpFigureOptions::invalid_regime).
figure::MarkerStyle SpeedMarker(const StationarySpeed& speed, const SpinUpFigureOptions& options) {
  const figure::FigureStyle& style = options.style;
  if (!options.invalid_regime)
    return speed.stable ? style.plot.stable_speed : style.plot.unstable_speed;
  figure::MarkerStyle invalid = style.plot.unstable_speed;
  invalid.shape = figure::MarkerShape::kDiamond;
  invalid.fill = style.background;
  invalid.edge = style.muted_ink;
  return invalid;
}

// A zoom on a crowded stationary speed (FindCrowdedSpeed): Im N1 over Ω ∈ [Ωs − Δ, Ωs + Δ] on
// the figure's torque scale, with its zero line and the speed's marker, in the first corner of
// the plot (lower left, lower right, upper right, upper left; below the band names) that
// neither the curve, the zero line nor a label crosses; left out when none is free.
void AddCrowdedSpeedInset(figure::Figure& figure, const SpinUpAnalysis& analysis,
                          const PlotAxes& axes, double names_bottom,
                          const std::vector<figure::Point>& curve_page,
                          const std::vector<figure::Rect>& taken,
                          const SpinUpFigureOptions& options, const figure::FontSet& fonts) {
  const CrowdedSpeed crowded = FindCrowdedSpeed(analysis, axes);
  if (!crowded.speed || !(crowded.half_width > 0.0)) return;
  figure::FigureStyle style = options.style;
  style.text.tick_label_pt *= kInsetTextScale;
  style.text.label_pt = 0.0;  // no axis names: the zoom's axes are the figure's
  const double w0 = crowded.speed->omega;
  const OmegaRange range{w0 - crowded.half_width, w0 + crowded.half_width};
  std::vector<double> omegas, values;
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < kInsetSamples; ++k) {
    omegas.push_back(range.min + (range.max - range.min) * k / (kInsetSamples - 1.0));
    values.push_back(analysis.torque.ImN1(omegas.back()));
    if (!std::isfinite(values.back())) return;
    lo = std::min(lo, values.back());
    hi = std::max(hi, values.back());
  }
  Axis y = axes.y();
  y.label = "";
  const double t_lo = y.scale == AxisScale::kSymLog ? SymLog(lo, y.linear_threshold) : lo;
  const double t_hi = y.scale == AxisScale::kSymLog ? SymLog(hi, y.linear_threshold) : hi;
  const double pad = kHeadRoom * (t_hi - t_lo);
  const auto inverse = [&](double t) {
    return y.scale == AxisScale::kSymLog
               ? std::copysign(y.linear_threshold * (std::pow(10.0, std::abs(t)) - 1.0), t)
               : t;
  };
  y.min = inverse(t_lo - pad);
  y.max = inverse(t_hi + pad);
  if (!(y.max > y.min)) return;
  const Axis x{range.min, range.max, AxisScale::kLinear, ""};
  const figure::Rect& area = axes.area();
  const double edge = options.style.plot.major_tick_pt + 2.0;
  const figure::Rect free{area.x + edge, area.y + edge, area.width - 2 * edge,
                          names_bottom - 2.0 - area.y - edge};
  const double zero_y = axes.PageY(0.0);
  const auto clear = [&](const figure::Rect& box) {
    if (zero_y > box.y && zero_y < box.y + box.height) return false;
    for (std::size_t i = 1; i < curve_page.size(); ++i)
      if (figure::SegmentCrossesRect(curve_page[i - 1].x(), curve_page[i - 1].y(),
                                     curve_page[i].x(), curve_page[i].y(), box))
        return false;
    return std::none_of(taken.begin(), taken.end(),
                        [&](const figure::Rect& t) { return figure::RectsOverlap(t, box); });
  };
  // The largest zoom (its plot kInsetFractions of the figure's) whose box, with the room of its
  // tick labels, fits a free corner.
  for (const double fraction : kInsetFractions) {
    const double iw = fraction * area.width, ih = fraction * area.height;
    if (iw < kInsetMinPt || ih < kInsetMinPt) continue;
    // The tick labels' room, from a page of about the box's size.
    const figure::Page probe{(iw + 40.0) / 72.0, (ih + 20.0) / 72.0, figure.page.dpi,
                             style.background};
    const figure::Rect fit = PlotAreaFor(probe, x, y, style, fonts, 2.0);
    const double right = probe.WidthPt() - fit.x - fit.width;
    const figure::Rect inner{fit.x, fit.y, iw, ih};
    const double bw = fit.x + iw + right, bh = fit.y + ih + 2.0;
    if (free.width < bw || free.height < bh) continue;
    const double x_left = free.x, x_right = free.x + free.width - bw;
    const double y_low = free.y, y_high = free.y + free.height - bh;
    for (const auto& [bx, by] :
         {std::pair{x_left, y_low}, {x_right, y_low}, {x_right, y_high}, {x_left, y_high}}) {
      const figure::Rect box{bx, by, bw, bh};
      if (clear(box)) {
        DrawSpeedInset(figure, box, inner, x, y, range, omegas, values, *crowded.speed,
                       SpeedMarker(*crowded.speed, options), style, fonts);
        return;
      }
    }
  }
}

void DrawSpeedInset(figure::Figure& figure, const figure::Rect& box, const figure::Rect& inner,
                    const Axis& x, const Axis& y, const OmegaRange& range,
                    const std::vector<double>& omegas, const std::vector<double>& values,
                    const StationarySpeed& speed, const figure::MarkerStyle& speed_marker,
                    const figure::FigureStyle& style, const figure::FontSet& fonts) {
  const double bx = box.x, by = box.y, w0 = speed.omega;
  AddFilledRect(figure, box, style.background);
  const PlotAxes zoom({bx + inner.x, by + inner.y, inner.width, inner.height}, x, y, style, fonts);
  figure::Polyline zero;
  zero.points = {zoom.ToPage(range.min, 0.0), zoom.ToPage(range.max, 0.0)};
  zero.stroke = style.plot.zero_line;
  zero.id = "zero line";
  figure.items.emplace_back(std::move(zero));
  figure::Polyline curve;
  curve.stroke = style.plot.curve;
  curve.stroke.width_pt *= 0.8;
  curve.id = "Im N1 (zoom)";
  curve.clip = zoom.area();
  for (std::size_t i = 0; i < omegas.size(); ++i)
    curve.points.push_back(zoom.ToPage(omegas[i], values[i]));
  figure.items.emplace_back(std::move(curve));
  zoom.Draw(figure, style, fonts);
  figure::MarkerSet marker;
  marker.positions = {zoom.ToPage(w0, 0.0)};
  marker.style = speed_marker;
  marker.style.size_pt *= 0.8;
  marker.id = "zoom";
  figure.items.emplace_back(std::move(marker));
}

}  // namespace

OmegaRange SpinUpOmegaRange(const SpinUpAnalysis& analysis, const SpinUpFigureOptions& options) {
  OmegaRange range;
  if (analysis.speeds.empty()) {
    range = options.log_omega ? OmegaRange{1.0, 1000.0} : OmegaRange{0.0, 100.0};
  } else {
    const double lo = analysis.speeds.front().omega, hi = analysis.speeds.back().omega;
    const double decade = std::pow(10.0, kLogDecadesAround);
    range = options.log_omega ? OmegaRange{lo / decade, hi * decade}
                              : OmegaRange{0.0, kLinearSpan * hi};
    if (!options.log_omega) {  // end the axis at a major tick
      const Ticks ticks = LinearTicks(range.min, range.max);
      const double step = ticks.major.size() > 1 ? ticks.major[1] - ticks.major[0] : range.max;
      range.max = std::ceil(range.max / step - 1e-9) * step;
    }
  }
  if (options.omega_min) range.min = *options.omega_min;
  if (options.omega_max) range.max = *options.omega_max;
  ValidateAxis({range.min, range.max, options.log_omega ? AxisScale::kLog : AxisScale::kLinear, ""},
               "Ω");
  return range;
}

TorqueScale SpinUpTorqueScale(const SpinUpAnalysis& analysis, const SpinUpFigureOptions& options) {
  const OmegaRange range = SpinUpOmegaRange(analysis, options);
  const std::vector<double> omegas =
      SampleOmegas(analysis, range, options.log_omega, options.samples);
  std::vector<double> values;
  for (double omega : omegas) values.push_back(analysis.torque.ImN1(omega));
  return TorqueScaleOf(values, options);
}

figure::Figure SpinUpFigure(const SpinUpAnalysis& analysis, const SpinUpFigureOptions& options) {
  if (analysis.torque_vanishes) {
    throw InputError(
        "spin-up figure: Im N1(jΩ) vanishes identically (no spin torque, e.g. a passive "
        "suspension): there is no curve to plot");
  }
  const figure::FigureStyle& style = options.style;
  const figure::FontSet fonts(options.font_directory);
  figure::Figure figure;
  figure.page = {options.width_in, options.height_in, options.dpi, style.background};

  const OmegaRange range = SpinUpOmegaRange(analysis, options);
  const std::vector<double> omegas =
      SampleOmegas(analysis, range, options.log_omega, options.samples);
  std::vector<double> values;
  double lo = 0.0, hi = 0.0;
  for (double omega : omegas) {
    values.push_back(analysis.torque.ImN1(omega));
    if (std::isfinite(values.back())) {
      lo = std::min(lo, values.back());
      hi = std::max(hi, values.back());
    }
  }
  if (!(hi > lo)) hi = lo + 1.0;  // a curve that is 0 on the whole range
  const TorqueScale scale = TorqueScaleOf(values, options);
  const Axis x{range.min, range.max, options.log_omega ? AxisScale::kLog : AxisScale::kLinear,
               "Ω (rad/s)"};
  Axis y{0.0, 1.0, scale.symlog ? AxisScale::kSymLog : AxisScale::kLinear,
         scale.symlog ? "Im N₁(jΩ), N/m (symlog, c = " +
                            SymLogTicks(0.0, scale.threshold, scale.threshold).labels.back() + ")"
                      : "Im N₁(jΩ), N/m",
         scale.symlog ? scale.threshold : 1.0};
  // The y range: the curve with kHeadRoom below, and above it room for the rows of band names
  // (in the scale's transformed coordinate T, so that the curve's top stays below the names).
  const double band_pt = style.text.tick_label_pt - 0.5;
  const std::vector<LegendEntry> legend =
      options.invalid_regime
          ? std::vector<LegendEntry>{{"Im N₁ = 0: invalid (suspension unstable)", std::nullopt,
                                      SpeedMarker({}, options)}}
          : std::vector<LegendEntry>{{"stable speed", std::nullopt, style.plot.stable_speed},
                                     {"unstable speed", std::nullopt, style.plot.unstable_speed}};
  // The legend's row, 3 pt above the frame, its 1.5 pt background and the 3 pt page margin.
  const double top_pt = LegendSize(legend, style, fonts, LegendLayout::kRow).height + 7.5;
  const double row_pt = 1.25 * band_pt;
  const auto T = [&](double v) { return scale.symlog ? SymLog(v, scale.threshold) : v; };
  const auto T_inverse = [&](double t) {
    return scale.symlog ? std::copysign(scale.threshold * (std::pow(10.0, std::abs(t)) - 1.0), t)
                        : t;
  };
  const double t_lo = T(lo), t_hi = T(hi), pad = kHeadRoom * (t_hi - t_lo);
  std::vector<BandName> names;
  figure::Rect area;
  for (int pass = 0; pass < 3; ++pass) {
    int rows = 1;
    for (const BandName& n : names) rows = std::max(rows, n.row + 1);
    area = PlotAreaFor(figure.page, x, y, style, fonts, top_pt);
    const double need = rows * row_pt + style.plot.major_tick_pt + kBandNameGapPt + 1.0;
    const double usable = std::max(area.height - need, 0.3 * area.height);
    y.min = T_inverse(t_lo - pad);
    y.max = T_inverse((t_lo - pad) + (t_hi + 0.5 * pad - (t_lo - pad)) * area.height / usable);
    area = PlotAreaFor(figure.page, x, y, style, fonts, top_pt);
    names = PlaceBandNames(analysis, range, x, area, band_pt, fonts);
  }
  // The longest y label that fits the plot's height (the scale's note first shortened).
  if (scale.symlog) {
    for (const std::string& label :
         {y.label, std::string("Im N₁(jΩ), N/m (symlog)"), std::string("Im N₁, N/m (symlog)")}) {
      y.label = label;
      if (TextWidthPt(fonts, figure::Font::kSans, label, style.text.label_pt) <= area.height) break;
    }
  }
  const PlotAxes axes(area, x, y, style, fonts);

  // Bands, shaded, and named in rows at the top of the plot, above the curve.
  std::vector<figure::Rect> taken;
  for (const SpeedBand& band : analysis.bands) {
    if (band.effect == TorqueEffect::kNone) continue;
    const double from = std::max(band.from, range.min);
    const double to = std::isinf(band.to) ? range.max : std::min(band.to, range.max);
    if (!(to > from)) continue;
    const double x0 = axes.PageX(from), x1 = axes.PageX(to);
    const bool spin_up = band.effect == TorqueEffect::kSpinUp;
    AddFilledRect(figure, {x0, area.y, x1 - x0, area.height},
                  spin_up ? style.plot.spin_up_band : style.plot.braking_band);
  }
  for (const BandName& n : names) {
    const double top =
        area.y + area.height - style.plot.major_tick_pt - kBandNameGapPt - n.row * row_pt;
    figure::Text text = PageText(n.text, n.center_x, top, band_pt, style.muted_ink,
                                 figure::HAlign::kCenter, figure::VAlign::kTop);
    text.font = figure::Font::kSansOblique;
    figure.items.emplace_back(std::move(text));
    taken.push_back({n.center_x - 0.5 * n.width, top - row_pt, n.width, row_pt});
  }
  double names_bottom = area.y + area.height;  // the lowest band name's box
  for (const figure::Rect& r : taken) names_bottom = std::min(names_bottom, r.y);

  figure::Polyline zero;
  zero.points = {axes.ToPage(range.min, 0.0), axes.ToPage(range.max, 0.0)};
  zero.stroke = style.plot.zero_line;
  zero.id = "zero line";
  figure.items.emplace_back(std::move(zero));

  figure::Polyline curve;
  curve.stroke = style.plot.curve;
  curve.id = "Im N1";
  curve.clip = area;
  for (std::size_t i = 0; i < omegas.size(); ++i)
    if (std::isfinite(values[i])) curve.points.push_back(axes.ToPage(omegas[i], values[i]));
  const std::vector<figure::Point> curve_page = curve.points;
  figure.items.emplace_back(std::move(curve));

  axes.Draw(figure, style, fonts);

  // Stationary speeds on the zero line, each labelled beside its marker: first choice on the
  // side where the curve is below the line (upper left of a stable speed, upper right of an
  // unstable one), else the first of the other corners that overlaps neither the curve nor an
  // earlier label and stays inside the plot.
  figure::MarkerSet stable, unstable, invalid;
  stable.style = style.plot.stable_speed;
  unstable.style = style.plot.unstable_speed;
  invalid.style = SpeedMarker({}, options);
  stable.id = "stable speeds";
  unstable.id = "unstable speeds";
  invalid.id = "invalid speeds";
  if (options.invalid_regime)
    figure.notes.push_back(
        "the suspension does not hold the rotor (an unstable closed loop): the zeros of Im N1 are "
        "drawn as invalid, not as stationary speeds");
  for (const StationarySpeed& s : analysis.speeds) {
    if (s.omega < range.min || s.omega > range.max) continue;
    const figure::Point at = axes.ToPage(s.omega, 0.0);
    (options.invalid_regime ? invalid : s.stable ? stable : unstable).positions.push_back(at);
    const std::string text = SpeedLabel(s.omega);
    const double size_pt = style.text.tick_label_pt;
    // The box of the label as the layout audit measures it: descender to ascender.
    const figure::FontMetrics metrics = fonts.Layout(figure::Font::kSans, text).metrics;
    const double w = TextWidthPt(fonts, figure::Font::kSans, text, size_pt);
    const double h = (metrics.ascender - metrics.descender) * size_pt;
    const double descent = -metrics.descender * size_pt;
    const bool prefer_left = s.slope > 0.0;
    // Candidates: the four corners beside the marker, then centred one and two rows further
    // above or below it (joined to the marker by a leader line).
    struct Candidate {
      figure::Rect box;
      bool leader = false;
    };
    std::vector<Candidate> candidates;
    for (const auto& [left, above] : {std::pair{prefer_left, true},
                                      {!prefer_left, true},
                                      {prefer_left, false},
                                      {!prefer_left, false}}) {
      candidates.push_back(
          {{left ? at.x() - kSpeedLabelOffsetPt - w : at.x() + kSpeedLabelOffsetPt,
            above ? at.y() + kSpeedLabelOffsetPt : at.y() - kSpeedLabelOffsetPt - h, w, h},
           false});
    }
    for (int level = 1; level <= 5; ++level) {
      const double dy = kSpeedLabelOffsetPt + level * (h + kSpeedLabelOffsetPt);
      for (const bool above : {true, false})
        candidates.push_back(
            {{at.x() - 0.5 * w, above ? at.y() + dy : at.y() - dy - h, w, h}, true});
    }
    const auto overlaps_label = [&](const figure::Rect& box) {
      return std::any_of(taken.begin(), taken.end(), [&](const figure::Rect& other) {
        return box.x < other.x + other.width + 2.0 && other.x < box.x + box.width + 2.0 &&
               box.y < other.y + other.height + 2.0 && other.y < box.y + box.height + 2.0;
      });
    };
    const double inset = style.plot.major_tick_pt + 0.5;  // clear of the inward ticks
    const auto inside = [&](const figure::Rect& box) {
      return box.x >= area.x + inset && box.x + box.width <= area.x + area.width - inset &&
             box.y >= area.y + inset && box.y + box.height <= area.y + area.height - inset;
    };
    const auto on_curve = [&](const figure::Rect& box) {
      return std::any_of(curve_page.begin(), curve_page.end(), [&](const figure::Point& p) {
        return p.x() > box.x - 1.0 && p.x() < box.x + box.width + 1.0 && p.y() > box.y - 1.0 &&
               p.y() < box.y + box.height + 1.0;
      });
    };
    // First a place clear of everything, then a corner clear of the other labels, else the
    // first corner.
    const Candidate* chosen = &candidates.front();
    const auto pick = [&](bool avoid_curve, bool allow_leader) {
      for (const Candidate& c : candidates) {
        if (c.leader && !allow_leader) continue;
        if (inside(c.box) && !overlaps_label(c.box) && !(avoid_curve && on_curve(c.box))) {
          chosen = &c;
          return true;
        }
      }
      return false;
    };
    if (!pick(true, true) && !pick(false, false)) pick(false, true);
    const figure::Rect box = chosen->box;
    if (chosen->leader) {
      const bool above = box.y > at.y();
      const double r = 0.5 * SpeedMarker(s, options).size_pt;
      figure::Polyline leader;
      leader.points = {figure::Point(at.x(), at.y() + (above ? r + 0.5 : -r - 0.5), 0.0),
                       figure::Point(at.x(), above ? box.y - 1.5 : box.y + box.height + 1.5, 0.0)};
      leader.stroke = {style.muted_ink, 0.4, {}, 0.0};
      figure.items.emplace_back(std::move(leader));
    }
    taken.push_back(box);
    figure.items.emplace_back(PageText(text, box.x, box.y + descent, size_pt, style.ink,
                                       figure::HAlign::kLeft, figure::VAlign::kBaseline));
  }
  AddCrowdedSpeedInset(figure, analysis, axes, names_bottom, curve_page, taken, options, fonts);
  for (figure::MarkerSet* set : {&stable, &unstable, &invalid})
    if (!set->positions.empty()) figure.items.emplace_back(std::move(*set));

  // The marker legend in a row above the plot, right-aligned with it, 3 pt above the frame.
  const figure::Rect above{area.x, area.y + area.height + 3.0 - kLegendMarginPt,
                           area.width + kLegendMarginPt, top_pt};
  AddLegend(figure, legend, above, Corner::kBottomRight, style, fonts, LegendLayout::kRow);

  // The current state of an animation (figure/animation_figures.h): a marker on the curve,
  // after the items that stay (figure.h StaticLayer).
  figure.static_layer.items = figure.items.size();
  if (options.current_omega) {
    figure::MarkerSet now;
    now.positions = {
        axes.ToPage(*options.current_omega, analysis.torque.ImN1(*options.current_omega))};
    now.style = {figure::MarkerShape::kCircle, 6.0,
                 style.name == figure::StyleName::kColor ? figure::kOkabeIto[5] : style.ink,
                 style.ink, 0.8};
    figure.items.emplace_back(std::move(now));  // not clipped: the Ω range holds it
  }
  return figure;
}

}  // namespace gyrophase::plot
