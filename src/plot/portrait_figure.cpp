// The conductor of the portrait figure (portrait_figure.h): sorts the portrait's curves into
// classes (portrait_curves.h), plans the legends and with them the sphere's view
// (portrait_legend.h), then draws in painter's order the sphere, the curves by class, the flow
// arrows, the body axes (body_axes.h), the equilibria, the class labels (class_labels.h) and
// the legends.
#include "plot/portrait_figure.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "figure/view.h"
#include "plot/body_axes.h"
#include "plot/class_labels.h"
#include "plot/label_placement.h"
#include "plot/portrait_curves.h"
#include "plot/portrait_items.h"
#include "plot/portrait_layout.h"
#include "plot/portrait_legend.h"

namespace gyrophase::plot {
namespace {

constexpr double kFlowArrowClearancePt = 6.0;  // an orbit's arrow from the equilibria
constexpr int kLayoutPasses = 4;               // plans of the layout (PortraitFigure)

figure::Point Direction(const std::vector<figure::Point>& points, std::size_t i) {
  const std::size_t next = std::min(i + 1, points.size() - 1), prev = next - 1;
  return points[next] - points[prev];
}

std::string FormatInches(double inches) {
  std::ostringstream out;
  out << std::setprecision(3) << inches;
  return out.str();
}

// One arrow head per curve of at least 4 points, in the colour of its class (faded behind the
// sphere): on an orbit at its point nearest the viewer clear of the equilibria, on a separatrix
// branch mid-way along it. Returns the arrows' positions.
std::vector<figure::Point> AddFlowArrows(figure::Figure& figure,
                                         const std::vector<PortraitCurve>& curves,
                                         const std::vector<figure::Point>& equilibria,
                                         const figure::PortraitLook& look) {
  const figure::View& view = figure.views[kSphereView];
  std::vector<figure::Point> positions;
  for (CurveClass c : kCurveDrawingOrder) {
    figure::MarkerSet arrows = PortraitMarkers(look.flow_arrow);
    const figure::Rgba color = StyleOf(look, c).front.color;
    arrows.style.fill = arrows.style.edge = color;
    if (arrows.behind) arrows.behind->fill = arrows.behind->edge = figure::WithAlpha(color, 0.45);
    for (const PortraitCurve& curve : curves) {
      if (curve.curve_class != c || curve.points.size() < 4) continue;
      const std::size_t i =
          curve.closed
              ? static_cast<std::size_t>(std::max(
                    0, FrontPointAwayFrom(view, curve.points, equilibria, kFlowArrowClearancePt)))
              : curve.points.size() / 2;
      arrows.positions.push_back(curve.points[i]);
      arrows.directions.push_back(Direction(curve.points, i));
      positions.push_back(curve.points[i]);
    }
    if (!arrows.positions.empty()) figure.items.emplace_back(std::move(arrows));
  }
  return positions;
}

// Minima, maxima, saddles: one marker set each (those that occur).
void AddEquilibria(figure::Figure& figure, const std::vector<Equilibrium>& equilibria,
                   const figure::PortraitLook& look) {
  figure::MarkerSet minima = PortraitMarkers(look.minimum), maxima = PortraitMarkers(look.maximum),
                    saddles = PortraitMarkers(look.saddle);
  for (const Equilibrium& e : equilibria) {
    figure::MarkerSet& set = e.type == EquilibriumType::kSaddle    ? saddles
                             : e.type == EquilibriumType::kMinimum ? minima
                                                                   : maxima;
    set.positions.push_back(e.n);
  }
  for (figure::MarkerSet* set : {&minima, &maxima, &saddles}) {
    if (!set->positions.empty()) figure.items.emplace_back(std::move(*set));
  }
}

// What the figure draws once its layout is planned; `axis_names` gets the page points of the
// axis names where AddBodyAxes set them.
figure::Figure DrawPortrait(const Portrait& portrait, const PortraitFigureOptions& options,
                            const std::vector<PortraitCurve>& curves,
                            const PortraitLegends& legends, const std::array<AxisArrow, 4>& axes,
                            const PortraitLayout& layout, const figure::FontSet& fonts,
                            std::vector<figure::PagePoint>& axis_names) {
  const figure::FigureStyle& style = options.style;
  const figure::PortraitLook& look = style.portrait;
  const std::vector<Equilibrium>& equilibria = portrait.equilibria.equilibria;
  std::vector<figure::Point> equilibrium_points;
  for (const Equilibrium& e : equilibria) equilibrium_points.push_back(e.n);

  figure::Figure figure;
  figure.page = {options.width_in, options.height_in, options.dpi, style.background};
  figure.views.push_back(layout.view);

  figure::Sphere sphere;
  sphere.fill = look.sphere_fill;
  sphere.shading = look.sphere_shading;
  sphere.outline = look.sphere_outline;
  figure.items.emplace_back(sphere);
  for (CurveClass c : kCurveDrawingOrder) {
    for (std::size_t k = 0; k < curves.size(); ++k) {
      if (curves[k].curve_class != c) continue;
      figure::Polyline line = PortraitLine(curves[k].points, curves[k].closed, StyleOf(look, c));
      line.id = PortraitCurveId(k);
      figure.items.emplace_back(std::move(line));
    }
  }
  const std::vector<figure::Point> arrows =
      options.flow_arrows ? AddFlowArrows(figure, curves, equilibrium_points, look)
                          : std::vector<figure::Point>{};
  std::vector<figure::Point> drawn = equilibrium_points;
  for (const PortraitCurve& curve : curves)
    drawn.insert(drawn.end(), curve.points.begin(), curve.points.end());
  drawn.insert(drawn.end(), arrows.begin(), arrows.end());
  const std::vector<figure::Point> names = AddBodyAxes(figure, axes, style, fonts, drawn);
  axis_names.clear();
  for (const figure::Point& p : names) axis_names.push_back(figure::Project(layout.view, p));
  AddEquilibria(figure, equilibria, look);
  if (options.class_labels) {
    std::vector<figure::Point> avoid = equilibrium_points;
    avoid.insert(avoid.end(), arrows.begin(), arrows.end());
    avoid.insert(avoid.end(), names.begin(), names.end());
    const TextExtent box =
        PortraitTextExtent(fonts, figure::Font::kSerif, "3", style.text.number_pt);
    // The axis names set so far: their boxes where AddBodyAxes put them.
    std::vector<figure::Rect> texts;
    for (std::size_t k = 0; k < axes.size(); ++k)
      texts.push_back(
          PortraitTextExtent(fonts, figure::Font::kSerifItalic, axes[k].name, AxisLabelPt(style))
              .At(axis_names[k].x_pt, axis_names[k].y_pt));
    AddClassLabels(
        figure,
        PlaceClassLabels(figure.views[kSphereView], curves, equilibrium_points, avoid, box, texts),
        style);
  }
  AddPortraitLegends(figure, legends, layout.classes, layout.markers, style, fonts);
  if (layout.left_out) {
    figure.notes.push_back("the legend does not fit beside the sphere on a " +
                           FormatInches(options.width_in) + " x " +
                           FormatInches(options.height_in) +
                           " in page and is left out (a larger page has room for it)");
  }
  return figure;
}

}  // namespace

figure::Figure PortraitFigure(const Portrait& portrait, const PortraitFigureOptions& options) {
  const figure::FontSet fonts(options.font_directory);
  const figure::Page page{options.width_in, options.height_in, options.dpi,
                          options.style.background};
  const std::vector<PortraitCurve> curves = CurvesOf(portrait);
  const PortraitLegends legends =
      options.legend ? PortraitLegendsOf(curves, portrait.equilibria.equilibria,
                                         options.style.portrait, options.class_labels)
                     : PortraitLegends{};
  const std::array<AxisArrow, 4> axes = BodyAxes(portrait.energy.d, options.style);
  const figure::Camera camera{options.azimuth_deg, options.elevation_deg, figure::Point::Zero(),
                              kPortraitHalfExtent};
  // The plan assumes each axis name beyond its tip; where AddBodyAxes sets a name elsewhere
  // (beside a crowded tip, off a curve), the next plan takes the names where they went, as
  // offsets from their tips in points (which do not scale with the sphere), until the names
  // stay where the plan put them (at most kLayoutPasses plans).
  std::vector<figure::Point> equilibria;
  for (const Equilibrium& e : portrait.equilibria.equilibria) equilibria.push_back(e.n);
  std::optional<std::array<Eigen::Vector2d, 4>> offsets;
  figure::Figure figure;
  for (int pass = 0; pass < kLayoutPasses; ++pass) {
    const PortraitLayout layout =
        PlanPortraitLayout(legends, page, camera, axes, equilibria, options.style, fonts, offsets);
    std::vector<figure::PagePoint> names;
    figure = DrawPortrait(portrait, options, curves, legends, axes, layout, fonts, names);
    std::array<Eigen::Vector2d, 4> found;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const figure::PagePoint tip =
          figure::Project(layout.view, axes[k].length * axes[k].direction);
      found[k] = {names[k].x_pt - tip.x_pt, names[k].y_pt - tip.y_pt};
    }
    bool settled = offsets.has_value();
    for (std::size_t k = 0; settled && k < axes.size(); ++k)
      settled = ((*offsets)[k] - found[k]).norm() < 0.01;
    if (settled) break;
    offsets = found;
  }
  return figure;
}

}  // namespace gyrophase::plot
