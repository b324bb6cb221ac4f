#include "plot/spinup_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "model/error.h"
#include "plot/plot_axes.h"

namespace gyrophase::plot {
namespace {

constexpr double kHeadRoom = 0.08;         // of the Im N1 range, above and below the curve
constexpr double kLinearSpan = 1.5;        // linear axis: up to 1.5 × the largest speed
constexpr double kLogDecadesAround = 1.0;  // log axis: a decade either side of the speeds
constexpr double kTopMarginPt = 16.0;      // room for the marker legend above the plot
constexpr double kSpeedLabelOffsetPt = 4.0;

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
  const double pad = kHeadRoom * (hi - lo);
  const Axis x{range.min, range.max, options.log_omega ? AxisScale::kLog : AxisScale::kLinear,
               "Ω (rad/s)"};
  const Axis y{lo - pad, hi + pad, AxisScale::kLinear, "Im N₁(jΩ), N/m"};
  const PlotAxes axes(PlotAreaFor(figure.page, x, y, style, fonts, kTopMarginPt), x, y);
  const figure::Rect& area = axes.area();

  // Bands, named at the top of the plot where there is room.
  for (const SpeedBand& band : analysis.bands) {
    if (band.effect == TorqueEffect::kNone) continue;
    const double from = std::max(band.from, range.min);
    const double to = std::isinf(band.to) ? range.max : std::min(band.to, range.max);
    if (!(to > from)) continue;
    const double x0 = axes.PageX(from), x1 = axes.PageX(to);
    const bool spin_up = band.effect == TorqueEffect::kSpinUp;
    AddFilledRect(figure, {x0, area.y, x1 - x0, area.height},
                  spin_up ? style.plot.spin_up_band : style.plot.braking_band);
    const std::string name = spin_up ? "spin-up" : "braking";
    const double size_pt = style.text.tick_label_pt - 0.5;
    if (TextWidthPt(fonts, figure::Font::kSansOblique, name, size_pt) + 4.0 < x1 - x0) {
      figure::Text text = PageText(name, 0.5 * (x0 + x1), area.y + area.height - 3.0, size_pt,
                                   style.muted_ink, figure::HAlign::kCenter, figure::VAlign::kTop);
      text.font = figure::Font::kSansOblique;
      figure.items.emplace_back(std::move(text));
    }
  }

  figure::Polyline zero;
  zero.points = {axes.ToPage(range.min, 0.0), axes.ToPage(range.max, 0.0)};
  zero.stroke = style.plot.zero_line;
  figure.items.emplace_back(std::move(zero));

  figure::Polyline curve;
  curve.stroke = style.plot.curve;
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
  figure::MarkerSet stable, unstable;
  stable.style = style.plot.stable_speed;
  unstable.style = style.plot.unstable_speed;
  std::vector<figure::Rect> taken;
  for (const StationarySpeed& s : analysis.speeds) {
    if (s.omega < range.min || s.omega > range.max) continue;
    const figure::Point at = axes.ToPage(s.omega, 0.0);
    (s.stable ? stable : unstable).positions.push_back(at);
    const std::string text = SpeedLabel(s.omega);
    const double size_pt = style.text.tick_label_pt;
    const double w = TextWidthPt(fonts, figure::Font::kSans, text, size_pt), h = 0.73 * size_pt;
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
    for (int level = 1; level <= 3; ++level) {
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
    const auto inside = [&](const figure::Rect& box) {
      return box.x >= area.x && box.x + box.width <= area.x + area.width && box.y >= area.y &&
             box.y + box.height <= area.y + area.height;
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
    if (!pick(true, true)) pick(false, false);
    const figure::Rect box = chosen->box;
    if (chosen->leader) {
      const bool above = box.y > at.y();
      const double r =
          0.5 * (s.stable ? style.plot.stable_speed : style.plot.unstable_speed).size_pt;
      figure::Polyline leader;
      leader.points = {figure::Point(at.x(), at.y() + (above ? r + 0.5 : -r - 0.5), 0.0),
                       figure::Point(at.x(), above ? box.y - 1.5 : box.y + box.height + 1.5, 0.0)};
      leader.stroke = {style.muted_ink, 0.4, {}, 0.0};
      figure.items.emplace_back(std::move(leader));
    }
    taken.push_back(box);
    figure.items.emplace_back(PageText(text, box.x, box.y, size_pt, style.ink,
                                       figure::HAlign::kLeft, figure::VAlign::kBaseline));
  }
  for (figure::MarkerSet* set : {&stable, &unstable})
    if (!set->positions.empty()) figure.items.emplace_back(std::move(*set));

  // The marker legend in a row above the plot, right-aligned with it, 3 pt above the frame.
  const figure::Rect above{area.x, area.y + area.height + 3.0 - kLegendMarginPt,
                           area.width + kLegendMarginPt, kTopMarginPt};
  AddLegend(figure,
            {{"stable speed", std::nullopt, style.plot.stable_speed},
             {"unstable speed", std::nullopt, style.plot.unstable_speed}},
            above, Corner::kBottomRight, style, fonts, LegendLayout::kRow);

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
    now.clip = area;
    figure.items.emplace_back(std::move(now));
  }
  return figure;
}

}  // namespace gyrophase::plot
