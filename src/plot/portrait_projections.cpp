// The two-hemispheres and equal-area portraits (portrait_figure.h, Projection).
#include "plot/portrait_projections.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "figure/compose.h"
#include "figure/layout_audit.h"
#include "figure/view.h"
#include "plot/body_axes.h"
#include "plot/class_labels.h"
#include "plot/label_placement.h"
#include "plot/portrait_curves.h"
#include "plot/portrait_items.h"
#include "plot/portrait_layout.h"

namespace gyrophase::plot {
namespace {

constexpr double kCaptionGapPt = 3.0;   // below a disc's caption
constexpr double kAxisPointPt = 4.5;    // the marks of the body axes on the map
constexpr double kAxisNameGapPt = 5.0;  // from such a mark to its name's centre

double CaptionHeight(const figure::FontSet& fonts, const figure::FigureStyle& style) {
  const figure::GlyphRun run = fonts.Layout(figure::Font::kSans, "near side");
  return (run.metrics.ascender - run.metrics.descender) * style.text.tick_label_pt +
         2.0 * kCaptionGapPt;
}

figure::Text Caption(std::string utf8, double x, double y, const figure::FigureStyle& style) {
  figure::Text t;
  t.utf8 = std::move(utf8);
  t.anchor = {x, y, 0.0};
  t.size_pt = style.text.tick_label_pt;
  t.color = style.muted_ink;
  t.halign = figure::HAlign::kCenter;
  t.valign = figure::VAlign::kMiddle;
  t.font = figure::Font::kSans;
  return t;
}

// The notes of the thin families of `families` (none is shown magnified in these projections).
void AddThinNotes(figure::Figure& figure, const Portrait& portrait,
                  const std::vector<FamilyOnPage>& families) {
  for (const FamilyOnPage& f : families)
    if (f.thin)
      figure.notes.push_back(ThinFamilyNote(
          portrait, f, "this projection has no inset (--projection orthographic has)"));
}

// The portrait's curves with every point mapped (MapPoint), cut where a step crosses the rim.
std::vector<PortraitCurve> MappedCurves(const std::vector<PortraitCurve>& curves,
                                        const figure::Camera& camera) {
  std::vector<PortraitCurve> out;
  for (const PortraitCurve& curve : curves) {
    std::vector<figure::Point> mapped;
    for (const figure::Point& p : curve.points) mapped.push_back(MapPoint(camera, p));
    if (curve.closed && !mapped.empty()) mapped.push_back(mapped.front());
    std::vector<std::vector<figure::Point>> runs(1);
    for (std::size_t k = 0; k < mapped.size(); ++k) {
      if (k > 0 && (mapped[k] - mapped[k - 1]).norm() > kMapJump) runs.emplace_back();
      runs.back().push_back(mapped[k]);
    }
    // A closed curve cut once: its two runs are one (the cut at the start is not a crossing).
    if (curve.closed && runs.size() == 1) {
      runs.front().pop_back();
      out.push_back({runs.front(), true, curve.curve_class, curve.family, curve.centre});
      continue;
    }
    for (std::vector<figure::Point>& run : runs)
      if (run.size() >= 2)
        out.push_back({std::move(run), false, curve.curve_class, curve.family, curve.centre});
  }
  return out;
}

}  // namespace

figure::Point MapPoint(const figure::Camera& camera, const figure::Point& p) {
  const figure::ViewBasis b = figure::BasisOf(camera);
  const figure::Point n = p.normalized();
  // The radius ½|n − e| (= ½√(2(1 − z))), well conditioned everywhere, and the direction of
  // (x, y) = (n·r, n·u); at the antipode any direction.
  const double x = n.dot(b.right), y = n.dot(b.up), h = std::hypot(x, y);
  const double radius = 0.5 * (n - b.toward_viewer).norm();
  const double X = h > 0.0 ? radius * x / h : radius, Y = h > 0.0 ? radius * y / h : 0.0;
  return X * b.right + Y * b.up + kMapLift * b.toward_viewer;
}

figure::FigureStyle WithoutFarSide(figure::FigureStyle style) {
  figure::PortraitLook& p = style.portrait;
  for (figure::CurveStyle* c : {&p.separatrix, &p.about_min, &p.about_max, &p.seam})
    c->behind.reset();
  for (figure::MarkerLook* m : {&p.minimum, &p.maximum, &p.saddle, &p.flow_arrow})
    m->behind.reset();
  return style;
}

figure::Figure TwoHemispheresFigure(const Portrait& portrait,
                                    const PortraitFigureOptions& options) {
  const figure::FontSet fonts(options.font_directory);
  const double caption = CaptionHeight(fonts, options.style);
  PortraitFigureOptions half = options;
  half.projection = Projection::kOrthographic;
  half.width_in = 0.5 * options.width_in;
  half.height_in = options.height_in - caption / 72.0;
  half.style = WithoutFarSide(options.style);
  // One choice of orbits for both discs, made on the near one (a family seen only from behind
  // is measured there on its far side, which the far disc shows).
  Portrait drawn = portrait;
  std::vector<FamilyOnPage> families;
  if (options.orbits_per_family > 0) {
    families = PortraitFamiliesOnPage(portrait, half);
    drawn.orbits.clear();
    for (int k : ChosenOrbits(families))
      drawn.orbits.push_back(portrait.orbits[static_cast<std::size_t>(k)]);
  }
  half.orbits_per_family = 0;
  PortraitFigureOptions near = half, far = half;
  near.legend_parts = LegendParts::kClasses;
  far.legend_parts = LegendParts::kMarkers;
  far.azimuth_deg = options.azimuth_deg + 180.0;
  far.elevation_deg = -options.elevation_deg;
  figure::Figure f =
      figure::SideBySide({OrthographicFigure(drawn, near), OrthographicFigure(drawn, far)});
  f.page.height_in = options.height_in;
  const double W = f.page.WidthPt(), H = f.page.HeightPt();
  f.items.push_back(Caption("near side", 0.25 * W, H - 0.5 * caption, options.style));
  f.items.push_back(
      Caption("far side, seen from behind", 0.75 * W, H - 0.5 * caption, options.style));
  std::vector<std::string> notes;
  for (const std::string& n : f.notes)
    if (std::find(notes.begin(), notes.end(), n) == notes.end()) notes.push_back(n);
  f.notes = std::move(notes);
  AddThinNotes(f, portrait, families);
  return f;
}

figure::Figure EqualAreaFigure(const Portrait& portrait, const PortraitFigureOptions& options) {
  const figure::FontSet fonts(options.font_directory);
  const figure::FigureStyle style = WithoutFarSide(options.style);
  const figure::PortraitLook& look = style.portrait;
  const figure::Page page{options.width_in, options.height_in, options.dpi, style.background};
  const figure::Camera camera{options.azimuth_deg, options.elevation_deg, figure::Point::Zero(),
                              kPortraitHalfExtent};
  const auto map = [&](const figure::Point& p) { return MapPoint(camera, p); };
  const figure::ViewBasis basis_of_camera = figure::BasisOf(camera);

  // The body axes as marked points of the map (no arrows: every one "end on" for the layout).
  std::array<AxisArrow, 4> axes = BodyAxes(portrait.energy.d, style, camera);
  for (AxisArrow& a : axes) a.end_on = true;
  std::vector<Equilibrium> equilibria = portrait.equilibria.equilibria;
  std::vector<figure::Point> marked;  // the equilibria and the axis points, mapped
  for (Equilibrium& e : equilibria) marked.push_back(e.n = map(e.n));
  for (const AxisArrow& a : axes) marked.push_back(map(a.direction));

  // The orbits chosen on the orthographic view of the same page (spacings on the near side;
  // the map keeps them within its distortion, at most a factor √2 at the limb).
  std::vector<FamilyOnPage> families;
  std::vector<int> chosen;
  if (options.orbits_per_family > 0) {
    families = PortraitFamiliesOnPage(portrait, options);
    chosen = ChosenOrbits(families);
  } else {
    for (std::size_t k = 0; k < portrait.orbits.size(); ++k) chosen.push_back(static_cast<int>(k));
  }
  const std::vector<PortraitCurve> curves = MappedCurves(CurvesOf(portrait, chosen), camera);
  PortraitLegends legends;
  if (options.legend) {
    legends = PortraitLegendsOf(curves, equilibria, look, options.class_labels, options.flow_arrows,
                                false);
    legends.classes.push_back({"edge of the near side", look.body_axis.front, {}});
    legends.classes.back().line->dash_pt = {1.5, 1.5};
    legends = KeepParts(std::move(legends), options.legend_parts);
  }
  std::array<bool, 4> outside{};
  std::array<double, 4> beyond{};  // points from the rim to an outside name's centre
  // The names' offsets from their arrows' tips, for the plan (none while no name is outside).
  const auto offsets_of =
      [&](const std::array<AxisArrow, 4>& arrows) -> std::optional<std::array<Eigen::Vector2d, 4>> {
    if (outside == std::array<bool, 4>{}) return std::nullopt;
    std::array<Eigen::Vector2d, 4> o{};
    for (std::size_t k = 0; k < arrows.size(); ++k)
      o[k] = beyond[k] * Eigen::Vector2d(arrows[k].direction.dot(basis_of_camera.right),
                                         arrows[k].direction.dot(basis_of_camera.up));
    return o;
  };
  // Two plans: the second makes room beyond the rim for the names the first had to put there
  // (as arrows along their marks' radii, which the layout fits with their names).
  figure::Figure figure;
  for (int pass = 0; pass < 2; ++pass) {
    std::array<AxisArrow, 4> room = axes;
    for (std::size_t k = 0; k < room.size(); ++k) {
      if (!outside[k]) continue;
      const figure::Point m = map(axes[k].direction) - kMapLift * basis_of_camera.toward_viewer;
      room[k].end_on = false;
      room[k].length = 1.0;
      room[k].direction = m.norm() > 1e-12 ? m.normalized() : basis_of_camera.up;
    }
    const PortraitLayout layout =
        PlanPortraitLayout(legends, page, camera, room, marked, style, fonts, offsets_of(room));
    figure = figure::Figure{};
    figure.page = page;
    figure.views.push_back(layout.view);
    // The disc: the sphere item seen flat (every mapped point lies in front of it).
    figure::Sphere disc;
    disc.fill = look.sphere_fill;
    disc.shading = {1.0, 0.0, {0.0, 0.0, 1.0}};
    disc.outline = look.sphere_outline;
    figure.items.emplace_back(disc);
    std::vector<figure::Point> edge;
    const figure::ViewBasis basis = figure::BasisOf(camera);
    for (int k = 0; k < 192; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 192;
      edge.push_back(std::sqrt(0.5) * (std::cos(a) * basis.right + std::sin(a) * basis.up) +
                     kMapLift * basis.toward_viewer);
    }
    figure::Polyline limb = PortraitLine(edge, true, look.body_axis);
    limb.stroke.dash_pt = {1.5, 1.5};
    limb.id = "near side's edge";
    figure.items.emplace_back(std::move(limb));
    AddPortraitCurves(figure, curves, look);
    std::vector<figure::Point> equilibrium_points;
    for (const Equilibrium& e : equilibria) equilibrium_points.push_back(e.n);
    const std::vector<figure::Point> arrows =
        options.flow_arrows ? AddFlowArrows(figure, curves, equilibrium_points, look)
                            : std::vector<figure::Point>{};
    AddEquilibria(figure, equilibria, look);

    // The axis points, named where their names cover the fewest drawn points.
    std::vector<figure::Point> drawn = marked;
    for (const PortraitCurve& curve : curves)
      drawn.insert(drawn.end(), curve.points.begin(), curve.points.end());
    drawn.insert(drawn.end(), edge.begin(), edge.end());
    drawn.insert(drawn.end(), arrows.begin(), arrows.end());
    LabelSurroundings around;
    around.drawn = DensePagePoints(layout.view, drawn);
    around.area = {kPagePaddingPt, kPagePaddingPt, page.WidthPt() - 2 * kPagePaddingPt,
                   page.HeightPt() - 2 * kPagePaddingPt};
    std::vector<figure::PagePoint> placed;
    std::vector<figure::Rect> name_boxes;
    figure::MarkerSet points;
    points.view = kSphereView;
    points.style = {figure::MarkerShape::kDiamond, kAxisPointPt, style.background, style.ink,
                    kAxisHeadEdgePt};
    points.id = "axes";
    for (const AxisArrow& a : axes) points.positions.push_back(map(a.direction));
    figure.items.emplace_back(points);
    // Where no place by the mark is free of curves, the name goes outside the rim, on the mark's
    // radius, with a leader from the mark.
    const figure::PagePoint centre = figure::Project(layout.view, kMapLift * basis.toward_viewer);
    const double radius_pt = figure::PointsPerWorldUnit(layout.view);
    std::vector<figure::Point> leaders;
    std::array<bool, 4> wanted{};
    std::array<double, 4> wanted_beyond{};
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const AxisArrow& a = axes[k];
      const figure::PagePoint at = figure::Project(layout.view, map(a.direction));
      around.extent = PortraitTextExtent(fonts, kSymbolFont, a.name, AxisLabelPt(style));
      figure::PagePoint name = LabelAtTip({at, at}, {}, placed, kAxisNameGapPt, 0.0, &around);
      const figure::Rect grown = around.extent.At(name.x_pt, name.y_pt, 1.0);
      const bool covered =
          std::any_of(around.drawn.begin(), around.drawn.end(), [&](const figure::PagePoint& p) {
            return p.x_pt >= grown.x && p.x_pt <= grown.x + grown.width && p.y_pt >= grown.y &&
                   p.y_pt <= grown.y + grown.height;
          });
      wanted[k] = covered;
      if (pass == 1 ? outside[k] : covered) {
        double dx = at.x_pt - centre.x_pt, dy = at.y_pt - centre.y_pt;
        const double length = std::hypot(dx, dy);
        dx = length > 1e-9 ? dx / length : 0.0;
        dy = length > 1e-9 ? dy / length : 1.0;
        // Beyond the rim, farther out while it would sit on an earlier name.
        double out = pass == 1 ? beyond[k] : kAxisLabelGapPt;
        const auto at_out = [&](double d) {
          return figure::PagePoint{centre.x_pt + (radius_pt + d) * dx,
                                   centre.y_pt + (radius_pt + d) * dy, 0.0};
        };
        for (int step = 0; pass == 0 && step < 4; ++step) {
          const figure::Rect box = around.extent.At(at_out(out).x_pt, at_out(out).y_pt);
          if (std::none_of(name_boxes.begin(), name_boxes.end(),
                           [&](const figure::Rect& r) { return figure::RectsOverlap(box, r); }))
            break;
          out += around.extent.above_pt + around.extent.below_pt;
        }
        wanted_beyond[k] = out;
        name = at_out(out);
        figure::Polyline leader;
        leader.points = {
            {at.x_pt, at.y_pt, 0.0},
            {centre.x_pt + (radius_pt + 1.0) * dx, centre.y_pt + (radius_pt + 1.0) * dy, 0.0}};
        leader.stroke = {style.muted_ink, 0.4, {1.0, 1.0}, 0.0};
        leader.id = std::string("axis ") + a.name;
        for (int j = 0; j <= 16; ++j) {  // for the class labels to keep off
          const double t = j / 16.0;
          leaders.push_back(
              figure::Point(leader.points[0] + t * (leader.points[1] - leader.points[0])));
        }
        figure.items.emplace_back(std::move(leader));
      }
      placed.push_back(name);
      name_boxes.push_back(around.extent.At(name.x_pt, name.y_pt));
      figure::Text text = PortraitText(a.name, {name.x_pt, name.y_pt, 0.0}, AxisLabelPt(style),
                                       a.label_color, kSymbolFont);
      text.view = figure::kPageFrame;
      text.names = std::string("axis ") + a.name;
      if (!(pass == 1 ? outside[k] : covered))
        figure.items.emplace_back(
            LabelDisc({name.x_pt, name.y_pt, 0.0}, figure::kPageFrame, style.background));
      figure.items.emplace_back(std::move(text));
    }
    if (options.class_labels) {
      std::vector<figure::Point> avoid = marked;
      avoid.insert(avoid.end(), edge.begin(), edge.end());  // the near side's edge, the leaders
      for (const figure::Point& p : leaders)  // page points: back into the view's plane
        avoid.push_back(kMapLift * basis.toward_viewer +
                        (p.x() - centre.x_pt) / radius_pt * basis.right +
                        (p.y() - centre.y_pt) / radius_pt * basis.up);
      avoid.insert(avoid.end(), arrows.begin(), arrows.end());
      const TextExtent box = PortraitTextExtent(fonts, kSymbolFont, "3", style.text.number_pt);
      const std::vector<ClassLabel> labels =
          PlaceClassLabels(layout.view, curves, equilibrium_points, avoid, box, name_boxes);
      AddClassLabels(figure, labels, style);
    }
    AddPortraitLegends(figure, legends, layout.classes, layout.markers, style, fonts);
    if (layout.left_out)
      figure.notes.push_back("the legend does not fit beside the map and is left out");
    if (wanted == std::array<bool, 4>{}) break;  // every name by its mark: one plan is enough
    outside = wanted;
    beyond = wanted_beyond;
  }
  AddThinNotes(figure, portrait, families);
  return figure;
}

}  // namespace gyrophase::plot
