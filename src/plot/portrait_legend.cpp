#include "plot/portrait_legend.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "figure/view.h"
#include "plot/label_placement.h"

namespace gyrophase::plot {
namespace {

figure::View SphereView(const figure::Camera& camera, double width_pt, double height_pt) {
  return {camera, figure::Rect{0.0, 0.0, width_pt, height_pt}};
}

bool Inside(const figure::PagePoint& p, const figure::Rect& r) {
  return p.x_pt >= r.x && p.x_pt <= r.x + r.width && p.y_pt >= r.y && p.y_pt <= r.y + r.height;
}

// Whether a page-frame box keeps clear of the sphere's silhouette and of the body axes and d
// with their labels in `view`. A label is approximated by the arrow extended past its tip by
// the label reach (sampled at 65 points), and by a disc of the label reach about the tip.
bool KeepsClear(const figure::Rect& box, const figure::View& view,
                const std::array<AxisArrow, 4>& axes, const figure::FigureStyle& style) {
  const double c = kLegendClearancePt;
  const figure::Rect r{box.x - c, box.y - c, box.width + 2 * c, box.height + 2 * c};
  const figure::PagePoint centre = figure::Project(view, figure::Point::Zero());
  const double radius = figure::PointsPerWorldUnit(view);
  if (DistanceToBox(centre, r) <= radius) return false;
  const double label_reach_pt = AxisLabelReachPt(style);
  for (const AxisArrow& arrow : axes) {
    const PageSegment s = ProjectedArrow(view, arrow);
    const double dx = s.b.x_pt - s.a.x_pt, dy = s.b.y_pt - s.a.y_pt;
    const double norm = std::max(std::hypot(dx, dy), 1e-9);
    const double reach = 1.0 + label_reach_pt / norm;  // past the tip, in arrow lengths
    for (int k = 0; k <= 64; ++k) {
      const double t = reach * k / 64.0;
      if (Inside({s.a.x_pt + t * dx, s.a.y_pt + t * dy, 0.0}, r)) return false;
    }
    if (DistanceToBox(s.b, r) < label_reach_pt) return false;
  }
  return true;
}

}  // namespace

PortraitLegends PortraitLegendsOf(const std::vector<PortraitCurve>& curves,
                                  const std::vector<Equilibrium>& equilibria,
                                  const figure::PortraitLook& look, bool numbered) {
  const auto has = [&](CurveClass c) {
    return std::any_of(curves.begin(), curves.end(),
                       [&](const PortraitCurve& curve) { return curve.curve_class == c; });
  };
  PortraitLegends legends;
  std::vector<LegendEntry>& classes = legends.classes;
  const auto entry = [&](const char* text, const char* number) {
    return numbered ? std::string(text) + " (" + number + ")" : std::string(text);
  };
  if (has(CurveClass::kSeparatrix))
    classes.push_back({entry("separatrix", "1"), look.separatrix.front, {}});
  const bool same_centre_style = look.about_min.front.color.r == look.about_max.front.color.r &&
                                 look.about_min.front.color.g == look.about_max.front.color.g &&
                                 look.about_min.front.color.b == look.about_max.front.color.b;
  if (same_centre_style && (has(CurveClass::kAboutMin) || has(CurveClass::kAboutMax))) {
    classes.push_back({entry("about a centre", "2"), look.about_min.front, {}});
  } else {
    if (has(CurveClass::kAboutMin))
      classes.push_back({entry("about a minimum", "2"), look.about_min.front, {}});
    if (has(CurveClass::kAboutMax))
      classes.push_back({entry("about a maximum", "2"), look.about_max.front, {}});
  }
  if (has(CurveClass::kSeam)) classes.push_back({entry("seam orbit", "3"), look.seam.front, {}});

  const auto has_type = [&](EquilibriumType t) {
    return std::any_of(equilibria.begin(), equilibria.end(),
                       [&](const Equilibrium& e) { return e.type == t; });
  };
  std::vector<LegendEntry>& markers = legends.markers;
  if (has_type(EquilibriumType::kMinimum))
    markers.push_back({"minimum of U₂", {}, look.minimum.front});
  if (has_type(EquilibriumType::kMaximum))
    markers.push_back({"maximum of U₂", {}, look.maximum.front});
  if (has_type(EquilibriumType::kSaddle)) markers.push_back({"saddle", {}, look.saddle.front});
  return legends;
}

LegendPlan PlanLegends(const PortraitLegends& legends, const figure::Page& page,
                       const figure::Camera& camera, const std::array<AxisArrow, 4>& axes,
                       const figure::FigureStyle& style, const figure::FontSet& fonts) {
  const double W = page.WidthPt(), H = page.HeightPt();
  const LegendPlan left_out{std::nullopt, std::nullopt, SphereView(camera, W, H), true};
  LegendPlan plan;
  plan.view = SphereView(camera, W, H);
  if (legends.classes.empty() && legends.markers.empty()) return plan;
  const figure::Rect whole{0.0, 0.0, W, H};
  const auto size_of = [&](const std::vector<LegendEntry>& entries) -> std::optional<figure::Rect> {
    if (entries.empty()) return std::nullopt;
    return LegendSize(entries, style, fonts);
  };
  const std::optional<figure::Rect> classes = size_of(legends.classes),
                                    markers = size_of(legends.markers);
  if (classes) plan.classes = LegendBox(*classes, whole, Corner::kTopLeft);
  if (markers) plan.markers = LegendBox(*markers, whole, Corner::kTopRight);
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
  if (!on_page(plan.classes) || !on_page(plan.markers)) return left_out;  // too small a page
  const auto clear = [&](const figure::View& view) {
    return (!plan.classes || KeepsClear(*plan.classes, view, axes, style)) &&
           (!plan.markers || KeepsClear(*plan.markers, view, axes, style));
  };
  if (clear(plan.view)) return plan;
  double band_bottom = H;
  for (const std::optional<figure::Rect>& box : {plan.classes, plan.markers})
    if (box) band_bottom = std::min(band_bottom, box->y - kLegendMarginPt);
  const double floor = kMinViewFraction * H, step = 0.02 * H;
  double height = std::max(band_bottom, floor);
  while (height > floor && !clear(SphereView(camera, W, height)))
    height = std::max(floor, height - step);
  if (clear(SphereView(camera, W, height))) {
    plan.view = SphereView(camera, W, height);
    return plan;
  }
  // Too small a page for any legend beside the sphere: the figure is better without one.
  return left_out;
}

void AddPortraitLegends(figure::Figure& figure, const PortraitLegends& legends,
                        const LegendPlan& plan, const figure::FigureStyle& style,
                        const figure::FontSet& fonts) {
  if (plan.classes) DrawLegend(figure, legends.classes, *plan.classes, style, fonts);
  if (plan.markers) DrawLegend(figure, legends.markers, *plan.markers, style, fonts);
}

}  // namespace gyrophase::plot
