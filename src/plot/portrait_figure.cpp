#include "plot/portrait_figure.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "figure/view.h"
#include "plot/body_axes.h"
#include "plot/class_labels.h"
#include "plot/label_placement.h"
#include "plot/plot_axes.h"
#include "plot/portrait_curves.h"
#include "plot/portrait_items.h"

namespace gyrophase::plot {
namespace {

figure::Point Direction(const std::vector<figure::Point>& points, std::size_t i) {
  const std::size_t next = std::min(i + 1, points.size() - 1), prev = next - 1;
  return points[next] - points[prev];
}

std::string FormatInches(double inches) {
  std::ostringstream out;
  out << std::setprecision(3) << inches;
  return out.str();
}

class PortraitBuilder {
 public:
  PortraitBuilder(const Portrait& portrait, const PortraitFigureOptions& options)
      : portrait_(portrait),
        options_(options),
        look_(options.style.portrait),
        fonts_(options.font_directory) {
    figure_.page = {options.width_in, options.height_in, options.dpi, options.style.background};
    for (const Equilibrium& e : portrait.equilibria.equilibria) equilibria_.push_back(e.n);
  }

  figure::Figure Build() {
    const std::vector<PortraitCurve> curves = CurvesOf(portrait_);
    const Legends legends = options_.legend ? LegendsOf(curves) : Legends{};
    const LegendPlan plan = PlanLegends(legends);
    figure_.views.push_back(SphereView(plan.viewport_height_pt));
    figure::Sphere sphere;
    sphere.fill = look_.sphere_fill;
    sphere.shading = look_.sphere_shading;
    sphere.outline = look_.sphere_outline;
    figure_.items.emplace_back(sphere);
    for (CurveClass c : kCurveDrawingOrder) {
      for (const PortraitCurve& curve : curves) {
        if (curve.curve_class == c)
          figure_.items.emplace_back(PortraitLine(curve.points, curve.closed, StyleOf(look_, c)));
      }
    }
    if (options_.flow_arrows) AddFlowArrows(curves);
    AddBodyAxes(figure_, BodyAxes(portrait_.energy.d, options_.style), options_.style);
    AddEquilibria();
    if (options_.class_labels) {
      std::vector<figure::Point> avoid = equilibria_;
      avoid.insert(avoid.end(), arrow_positions_.begin(), arrow_positions_.end());
      AddClassLabels(figure_, PlaceClassLabels(view(), curves, equilibria_, avoid), options_.style);
    }
    AddLegends(legends, plan);
    if (plan.left_out) {
      figure_.notes.push_back("the legend does not fit beside the sphere on a " +
                              FormatInches(options_.width_in) + " x " +
                              FormatInches(options_.height_in) +
                              " in page and is left out (a larger page has room for it)");
    }
    return std::move(figure_);
  }

 private:
  const figure::View& view() const { return figure_.views[kSphereView]; }

  void AddFlowArrows(const std::vector<PortraitCurve>& curves) {
    for (CurveClass c : kCurveDrawingOrder) {
      figure::MarkerSet arrows = PortraitMarkers(look_.flow_arrow);
      const figure::Rgba color = StyleOf(look_, c).front.color;
      arrows.style.fill = arrows.style.edge = color;
      if (arrows.behind) arrows.behind->fill = arrows.behind->edge = figure::WithAlpha(color, 0.45);
      for (const PortraitCurve& curve : curves) {
        if (curve.curve_class != c || curve.points.size() < 4) continue;
        // Orbits: the point nearest the viewer; separatrix loops: mid-way along the loop.
        const std::size_t i =
            curve.closed ? static_cast<std::size_t>(std::max(
                               0, FrontPointAwayFrom(view(), curve.points, equilibria_, 6.0)))
                         : curve.points.size() / 2;
        arrows.positions.push_back(curve.points[i]);
        arrows.directions.push_back(Direction(curve.points, i));
        arrow_positions_.push_back(curve.points[i]);
      }
      if (!arrows.positions.empty()) figure_.items.emplace_back(std::move(arrows));
    }
  }

  void AddEquilibria() {
    figure::MarkerSet minima = PortraitMarkers(look_.minimum),
                      maxima = PortraitMarkers(look_.maximum),
                      saddles = PortraitMarkers(look_.saddle);
    for (const Equilibrium& e : portrait_.equilibria.equilibria) {
      figure::MarkerSet& set = e.type == EquilibriumType::kSaddle    ? saddles
                               : e.type == EquilibriumType::kMinimum ? minima
                                                                     : maxima;
      set.positions.push_back(e.n);
    }
    for (figure::MarkerSet* set : {&minima, &maxima, &saddles}) {
      if (!set->positions.empty()) figure_.items.emplace_back(std::move(*set));
    }
  }

  struct Legends {
    std::vector<LegendEntry> classes;  // curve classes (top left)
    std::vector<LegendEntry> markers;  // equilibrium markers (top right, or below the classes)
  };

  Legends LegendsOf(const std::vector<PortraitCurve>& curves) const {
    const auto has = [&](CurveClass c) {
      return std::any_of(curves.begin(), curves.end(),
                         [&](const PortraitCurve& curve) { return curve.curve_class == c; });
    };
    Legends legends;
    std::vector<LegendEntry>& classes = legends.classes;
    // The class numbers refer to the labels 1, 2, 3 on the figure, when it has them.
    const auto numbered = [&](const char* text, const char* number) {
      return options_.class_labels ? std::string(text) + " (" + number + ")" : std::string(text);
    };
    if (has(CurveClass::kSeparatrix))
      classes.push_back({numbered("separatrix", "1"), look_.separatrix.front, {}});
    const bool same_centre_style = look_.about_min.front.color.r == look_.about_max.front.color.r &&
                                   look_.about_min.front.color.g == look_.about_max.front.color.g &&
                                   look_.about_min.front.color.b == look_.about_max.front.color.b;
    if (same_centre_style && (has(CurveClass::kAboutMin) || has(CurveClass::kAboutMax))) {
      classes.push_back({numbered("about a centre", "2"), look_.about_min.front, {}});
    } else {
      if (has(CurveClass::kAboutMin))
        classes.push_back({numbered("about a minimum", "2"), look_.about_min.front, {}});
      if (has(CurveClass::kAboutMax))
        classes.push_back({numbered("about a maximum", "2"), look_.about_max.front, {}});
    }
    if (has(CurveClass::kSeam))
      classes.push_back({numbered("seam orbit", "3"), look_.seam.front, {}});

    const auto has_type = [&](EquilibriumType t) {
      const auto& eq = portrait_.equilibria.equilibria;
      return std::any_of(eq.begin(), eq.end(), [&](const Equilibrium& e) { return e.type == t; });
    };
    std::vector<LegendEntry>& markers = legends.markers;
    if (has_type(EquilibriumType::kMinimum))
      markers.push_back({"minimum of U₂", {}, look_.minimum.front});
    if (has_type(EquilibriumType::kMaximum))
      markers.push_back({"maximum of U₂", {}, look_.maximum.front});
    if (has_type(EquilibriumType::kSaddle)) markers.push_back({"saddle", {}, look_.saddle.front});
    return legends;
  }

  // Where the legends go and how much of the page the sphere's view gets. The legends go in
  // the top corners (the classes left, the markers right), or, when the two boxes would meet,
  // both at the top left, the markers below the classes. If they keep clear of the sphere, the
  // body axes and their labels (by kLegendClearancePt) with the view on the whole page (the
  // default 3.5 in square page), the view is the whole page; else it is the part of the page
  // below the legends, lowered further until the axes clear them, but never below
  // kMinViewFraction of the page height; if even that does not clear them, or a legend does
  // not fit on the page at all, the legends are left out (and the figure says so in its notes).
  struct LegendPlan {
    std::optional<figure::Rect> classes, markers;  // page-frame boxes
    double viewport_height_pt = 0.0;  // the view is the page's lower part of this height
    bool left_out = false;            // no room for the legends: none drawn
  };

  static constexpr double kLegendClearancePt = 2.0;
  static constexpr double kMinViewFraction = 0.6;

  figure::View SphereView(double height_pt) const {
    return {figure::Camera{options_.azimuth_deg, options_.elevation_deg, figure::Point::Zero(),
                           kPortraitHalfExtent},
            figure::Rect{0.0, 0.0, figure_.page.WidthPt(), height_pt}};
  }

  // Whether a page-frame box keeps clear of the sphere's silhouette and of the body axes and d
  // with their labels (approximated by the arrows extended by the label gap and size) in `view`.
  bool KeepsClear(const figure::Rect& box, const figure::View& view) const {
    const double c = kLegendClearancePt;
    const figure::Rect r{box.x - c, box.y - c, box.width + 2 * c, box.height + 2 * c};
    const auto inside = [&](double x, double y) {
      return x >= r.x && x <= r.x + r.width && y >= r.y && y <= r.y + r.height;
    };
    const figure::PagePoint centre = figure::Project(view, figure::Point::Zero());
    const double radius = figure::PointsPerWorldUnit(view);
    if (DistanceToBox(centre, r) <= radius) return false;
    const double label_reach_pt = AxisLabelReachPt(options_.style);
    for (const AxisArrow& arrow : BodyAxes(portrait_.energy.d, options_.style)) {
      const auto [a, b] = ProjectedArrow(view, arrow);
      const double dx = b.x_pt - a.x_pt, dy = b.y_pt - a.y_pt;
      const double norm = std::max(std::hypot(dx, dy), 1e-9);
      const double reach = 1.0 + label_reach_pt / norm;  // past the tip, in arrow lengths
      for (int k = 0; k <= 64; ++k) {
        const double t = reach * k / 64.0;
        if (inside(a.x_pt + t * dx, a.y_pt + t * dy)) return false;
      }
      // The label may also sit beside the tip: a disc of the label reach about it.
      if (DistanceToBox(b, r) < label_reach_pt) return false;
    }
    return true;
  }

  LegendPlan PlanLegends(const Legends& legends) const {
    const double W = figure_.page.WidthPt(), H = figure_.page.HeightPt();
    LegendPlan plan;
    plan.viewport_height_pt = H;
    if (legends.classes.empty() && legends.markers.empty()) return plan;
    const figure::Rect page{0.0, 0.0, W, H};
    const auto size_of =
        [&](const std::vector<LegendEntry>& entries) -> std::optional<figure::Rect> {
      if (entries.empty()) return std::nullopt;
      return LegendSize(entries, options_.style, fonts_);
    };
    const std::optional<figure::Rect> classes = size_of(legends.classes),
                                      markers = size_of(legends.markers);
    if (classes) plan.classes = LegendBox(*classes, page, Corner::kTopLeft);
    if (markers) plan.markers = LegendBox(*markers, page, Corner::kTopRight);
    const bool side_by_side =
        !classes || !markers ||
        plan.classes->x + plan.classes->width + kLegendMarginPt <= plan.markers->x;
    if (!side_by_side) {  // the markers below the classes, left-aligned
      const figure::Rect below{0.0, 0.0, W, plan.classes->y};
      plan.markers = LegendBox(*markers, below, Corner::kTopLeft);
    }
    const auto on_page = [&](const std::optional<figure::Rect>& box) {
      return !box || (box->x >= 0.0 && box->y >= 0.0 && box->x + box->width <= W &&
                      box->y + box->height <= H);
    };
    if (!on_page(plan.classes) || !on_page(plan.markers))  // too narrow or too short a page
      return LegendPlan{std::nullopt, std::nullopt, H, true};
    const auto clear = [&](const figure::View& view) {
      return (!plan.classes || KeepsClear(*plan.classes, view)) &&
             (!plan.markers || KeepsClear(*plan.markers, view));
    };
    if (clear(SphereView(H))) return plan;
    double band_bottom = H;
    for (const std::optional<figure::Rect>& box : {plan.classes, plan.markers})
      if (box) band_bottom = std::min(band_bottom, box->y - kLegendMarginPt);
    const double floor = kMinViewFraction * H, step = 0.02 * H;
    double height = std::max(band_bottom, floor);
    while (height > floor && !clear(SphereView(height))) height = std::max(floor, height - step);
    if (clear(SphereView(height))) {
      plan.viewport_height_pt = height;
      return plan;
    }
    // Too small a page for any legend beside the sphere: the figure is better without one.
    return LegendPlan{std::nullopt, std::nullopt, H, true};
  }

  void AddLegends(const Legends& legends, const LegendPlan& plan) {
    if (plan.classes) DrawLegend(figure_, legends.classes, *plan.classes, options_.style, fonts_);
    if (plan.markers) DrawLegend(figure_, legends.markers, *plan.markers, options_.style, fonts_);
  }

  const Portrait& portrait_;
  const PortraitFigureOptions& options_;
  const figure::PortraitLook& look_;
  figure::FontSet fonts_;
  figure::Figure figure_;
  std::vector<figure::Point> equilibria_;
  std::vector<figure::Point> arrow_positions_;
};

}  // namespace

figure::Figure PortraitFigure(const Portrait& portrait, const PortraitFigureOptions& options) {
  return PortraitBuilder(portrait, options).Build();
}

}  // namespace gyrophase::plot
