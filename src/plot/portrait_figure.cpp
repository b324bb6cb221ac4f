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
#include "model/error.h"
#include "plot/body_axes.h"
#include "plot/class_labels.h"
#include "plot/label_placement.h"
#include "plot/portrait_curves.h"
#include "plot/portrait_inset.h"
#include "plot/portrait_items.h"
#include "plot/portrait_layout.h"
#include "plot/portrait_legend.h"
#include "plot/portrait_projections.h"

namespace gyrophase::plot {
namespace {

constexpr int kLayoutPasses = 4;  // plans of the layout (PortraitFigure)

std::string FormatInches(double inches) {
  std::ostringstream out;
  out << std::setprecision(3) << inches;
  return out.str();
}

// What the figure draws once its layout is planned; `axis_names` gets the page points of the
// axis names where AddBodyAxes set them.
figure::Figure DrawPortrait(const Portrait& portrait, const PortraitFigureOptions& options,
                            const std::vector<PortraitCurve>& curves,
                            const PortraitLegends& legends, const std::array<AxisArrow, 4>& axes,
                            const PortraitLayout& layout, const figure::FontSet& fonts,
                            const std::vector<figure::Point>& inset_mark,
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
  AddPortraitCurves(figure, curves, look);
  if (!inset_mark.empty()) {
    figure::Polyline ring = PortraitLine(inset_mark, true, look.body_axis);
    ring.behind = figure::Stroke{figure::WithAlpha(look.body_axis.front.color, 0.45),
                                 look.body_axis.front.width_pt,
                                 {},
                                 0.0};
    ring.id = "inset mark";
    figure.items.emplace_back(std::move(ring));
  }
  const std::vector<figure::Point> arrows =
      options.flow_arrows ? AddFlowArrows(figure, curves, equilibrium_points, look)
                          : std::vector<figure::Point>{};
  std::vector<figure::Point> drawn = equilibrium_points;
  drawn.insert(drawn.end(), inset_mark.begin(), inset_mark.end());
  for (const PortraitCurve& curve : curves)
    drawn.insert(drawn.end(), curve.points.begin(), curve.points.end());
  drawn.insert(drawn.end(), arrows.begin(), arrows.end());
  const std::vector<figure::Point> names = AddBodyAxes(figure, axes, style, fonts, drawn);
  axis_names.clear();
  for (const figure::Point& p : names) axis_names.push_back(figure::Project(layout.view, p));
  AddEquilibria(figure, equilibria, look);
  PortraitLegends listed = legends;
  if (options.class_labels) {
    std::vector<figure::Point> avoid = equilibrium_points;
    avoid.insert(avoid.end(), inset_mark.begin(), inset_mark.end());
    for (const AxisArrow& a : axes)  // the shafts
      if (!a.end_on)
        for (int k = 0; k <= 12; ++k)
          avoid.push_back((kAxisFrom + (a.length - kAxisFrom) * k / 12.0) * a.direction);
    avoid.insert(avoid.end(), arrows.begin(), arrows.end());
    avoid.insert(avoid.end(), names.begin(), names.end());
    const TextExtent box = PortraitTextExtent(fonts, kSymbolFont, "3", style.text.number_pt);
    // The axis names set so far: their boxes where AddBodyAxes put them.
    std::vector<figure::Rect> texts;
    for (std::size_t k = 0; k < axes.size(); ++k)
      if (!axes[k].end_on)
        texts.push_back(PortraitTextExtent(fonts, kSymbolFont, axes[k].name, AxisLabelPt(style))
                            .At(axis_names[k].x_pt, axis_names[k].y_pt));
    const std::vector<ClassLabel> labels =
        PlaceClassLabels(figure.views[kSphereView], curves, equilibrium_points, avoid, box, texts);
    AddClassLabels(figure, labels, style);
    // A class whose label found no place keeps its legend entry without the number (the box
    // keeps the numbered entry's size: the layout was planned with it).
    for (const char* digit : {"1", "2", "3"}) {
      if (std::any_of(labels.begin(), labels.end(),
                      [&](const ClassLabel& l) { return std::string(l.digit) == digit; }))
        continue;
      const std::string suffix = std::string(" (") + digit + ")";
      for (LegendEntry& entry : listed.classes)
        if (entry.text.size() > suffix.size() &&
            entry.text.compare(entry.text.size() - suffix.size(), suffix.size(), suffix) == 0)
          entry.text.erase(entry.text.size() - suffix.size());
    }
  }
  AddPortraitLegends(figure, listed, layout.classes, layout.markers, style, fonts);
  if (layout.left_out) {
    figure.notes.push_back("the legend does not fit beside the sphere on a " +
                           FormatInches(options.width_in) + " x " +
                           FormatInches(options.height_in) +
                           " in page and is left out (a larger page has room for it)");
  }
  return figure;
}

}  // namespace

namespace {

// The families on the page of the figure's first plan (every orbit offered taking part in the
// legends), with the orbits to draw chosen.
std::vector<FamilyOnPage> FamiliesOnPage(const Portrait& portrait,
                                         const PortraitFigureOptions& options,
                                         const figure::FontSet& fonts) {
  const figure::Page page{options.width_in, options.height_in, options.dpi,
                          options.style.background};
  const PortraitLegends legends =
      options.legend
          ? PortraitLegendsOf(CurvesOf(portrait), portrait.equilibria.equilibria,
                              options.style.portrait, options.class_labels, options.flow_arrows)
          : PortraitLegends{};
  std::vector<figure::Point> equilibria;
  for (const Equilibrium& e : portrait.equilibria.equilibria) equilibria.push_back(e.n);
  const figure::Camera camera{options.azimuth_deg, options.elevation_deg, figure::Point::Zero(),
                              kPortraitHalfExtent};
  const PortraitLayout layout =
      PlanPortraitLayout(legends, page, camera, BodyAxes(portrait.energy.d, options.style, camera),
                         equilibria, options.style, fonts);
  return MeasureFamilies(portrait, layout.view, options.orbits_per_family);
}

// "the seam orbits" / "the orbits about the minimum at n = (0.12, −0.5, 0.86)".
std::string FamilyName(const Portrait& portrait, const OrbitFamily& family) {
  if (family.orbit_class == OrbitClass::kSeam) return "the seam orbits (3)";
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << "the orbits about ";
  const auto& eq = portrait.equilibria.equilibria;
  for (std::size_t k = 0; k < family.around.size(); ++k) {
    const Equilibrium& e = eq[static_cast<std::size_t>(family.around[k])];
    out << (k ? " and " : "") << "the "
        << (e.type == EquilibriumType::kMinimum ? "minimum" : "maximum") << " at n = (" << e.n.x()
        << ", " << e.n.y() << ", " << e.n.z() << ")";
  }
  return out.str();
}

}  // namespace

std::string ThinFamilyNote(const Portrait& portrait, const FamilyOnPage& family,
                           const std::string& why) {
  std::ostringstream note;
  note << std::setprecision(2)
       << FamilyName(portrait,
                     portrait.reeb_graph.families[static_cast<std::size_t>(family.family)])
       << " span " << family.width_pt
       << " pt on this page, too thin to draw one clear of its bounds (" << 2 * kMinOrbitSpacingPt
       << " pt), and " << why
       << ": none is drawn (a larger page or another --camera may show them)";
  return note.str();
}

PortraitLegends KeepParts(PortraitLegends legends, LegendParts parts) {
  if (parts == LegendParts::kClasses) {  // the markers' rows that say where axes point stay
    for (const LegendEntry& e : legends.markers)
      if (!e.line && !e.marker) legends.classes.push_back(e);
    legends.markers.clear();
  }
  if (parts == LegendParts::kMarkers) legends.classes.clear();
  return legends;
}

std::vector<FamilyOnPage> PortraitFamiliesOnPage(const Portrait& portrait,
                                                 const PortraitFigureOptions& options) {
  return FamiliesOnPage(portrait, options, figure::FontSet(options.font_directory));
}

Projection ParseProjection(std::string_view name) {
  if (name == "orthographic") return Projection::kOrthographic;
  if (name == "two-hemispheres") return Projection::kTwoHemispheres;
  if (name == "equal-area") return Projection::kEqualArea;
  throw InputError("projection '" + std::string(name) +
                   "' is unknown; allowed: orthographic, two-hemispheres, equal-area");
}

const char* ToString(Projection projection) {
  switch (projection) {
    case Projection::kOrthographic:
      return "orthographic";
    case Projection::kTwoHemispheres:
      return "two-hemispheres";
    case Projection::kEqualArea:
      return "equal-area";
  }
  return "?";
}

figure::Figure PortraitFigure(const Portrait& portrait, const PortraitFigureOptions& options) {
  switch (options.projection) {
    case Projection::kTwoHemispheres:
      return TwoHemispheresFigure(portrait, options);
    case Projection::kEqualArea:
      return EqualAreaFigure(portrait, options);
    case Projection::kOrthographic:
      break;
  }
  return OrthographicFigure(portrait, options);
}

figure::Figure OrthographicFigure(const Portrait& portrait, const PortraitFigureOptions& options) {
  const figure::FontSet fonts(options.font_directory);
  const figure::Page page{options.width_in, options.height_in, options.dpi,
                          options.style.background};
  const std::vector<FamilyOnPage> families = FamiliesOnPage(portrait, options, fonts);
  const std::vector<int> chosen = ChosenOrbits(families);
  const std::vector<PortraitCurve> curves = CurvesOf(portrait, chosen);
  const figure::Camera camera{options.azimuth_deg, options.elevation_deg, figure::Point::Zero(),
                              kPortraitHalfExtent};
  const std::array<AxisArrow, 4> axes = BodyAxes(portrait.energy.d, options.style, camera);
  std::vector<figure::Point> equilibria;
  for (const Equilibrium& e : portrait.equilibria.equilibria) equilibria.push_back(e.n);
  // The inset for the thin families, planned on the first plan's view; its legends list the
  // classes it shows as well.
  std::optional<InsetPlan> inset;
  if (options.orbits_per_family > 0) {
    const PortraitLayout first =
        PlanPortraitLayout({}, page, camera, axes, equilibria, options.style, fonts);
    inset = PlanInset(families, first.view, options.orbits_per_family, InsetSide(page));
  }
  // The legends: with the classes the inset shows (`with_inset`), with the key to the far side
  // and the flow arrows (`key`).
  const auto legends_of = [&](bool with_inset, bool key) {
    if (!options.legend) return PortraitLegends{};
    std::vector<int> listed = chosen;
    for (const FamilyOnPage& f : families)
      if (with_inset && inset &&
          std::find(inset->families.begin(), inset->families.end(), f.family) !=
              inset->families.end())
        listed.insert(listed.end(), f.orbits.begin(), f.orbits.end());
    std::sort(listed.begin(), listed.end());
    PortraitLegends l = PortraitLegendsOf(CurvesOf(portrait, listed),
                                          portrait.equilibria.equilibria, options.style.portrait,
                                          options.class_labels, options.flow_arrows && key, key);
    for (const AxisArrow& arrow : axes)
      if (arrow.end_on) l.markers.push_back({EndOnText(arrow), std::nullopt, std::nullopt});
    return KeepParts(std::move(l), options.legend_parts);
  };
  std::optional<figure::Rect> inset_size;
  if (inset) inset_size = InsetSize(page, options.style, fonts);
  // The plan assumes each axis name beyond its tip; where AddBodyAxes sets a name elsewhere
  // (beside a crowded tip, off a curve), the next plan takes the names where they went, as
  // offsets from their tips in points (which do not scale with the sphere), until the names
  // stay where the plan put them (at most kLayoutPasses plans).
  std::optional<std::array<Eigen::Vector2d, 4>> offsets;
  figure::Figure figure;
  std::vector<int> shown;  // the families the inset shows
  bool keyless = false;    // no legend drawn
  bool placed_inset = false;
  for (int pass = 0; pass < kLayoutPasses; ++pass) {
    // What the page has room for, in this order: the inset and the key, the inset, the key,
    // neither (the legend itself left out last, PlanPortraitLayout).
    PortraitLegends legends;
    PortraitLayout layout;
    for (const auto& [with_inset, key] : {std::pair{true, true}, std::pair{true, false},
                                          std::pair{false, true}, std::pair{false, false}}) {
      if (with_inset && !inset) continue;
      legends = legends_of(with_inset, key);
      layout = PlanPortraitLayout(legends, page, camera, axes, equilibria, options.style, fonts,
                                  offsets, with_inset ? inset_size : std::nullopt);
      if (with_inset ? layout.inset.has_value() : !layout.left_out) break;
    }
    keyless = !options.legend || layout.left_out;
    std::vector<figure::PagePoint> names;
    const std::vector<figure::Point> circle =
        layout.inset ? InsetMark(*inset, layout.view, *layout.inset) : std::vector<figure::Point>{};
    figure = DrawPortrait(portrait, options, curves, legends, axes, layout, fonts, circle, names);
    placed_inset = layout.inset.has_value();
    shown = layout.inset ? AddInset(figure, *inset, *layout.inset, portrait, chosen,
                                    options.orbits_per_family, options.style)
                         : std::vector<int>{};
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
  for (const AxisArrow& arrow : axes)
    if (arrow.end_on && keyless)
      figure.notes.push_back(EndOnText(arrow) + ": seen end on, its arrow is not drawn");
  for (const FamilyOnPage& f : families) {
    if (!f.thin || std::find(shown.begin(), shown.end(), f.family) != shown.end()) continue;
    figure.notes.push_back(ThinFamilyNote(portrait, f,
                                          !inset         ? "no inset magnifies them enough"
                                          : placed_inset ? "they lie outside the inset"
                                                         : "the page has no room for an inset"));
  }
  return figure;
}

}  // namespace gyrophase::plot
