#include "plot/portrait_items.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace gyrophase::plot {
namespace {

constexpr double kFlowArrowClearancePt = 6.0;  // an orbit's arrow from the equilibria

figure::Point Direction(const std::vector<figure::Point>& points, std::size_t i) {
  const std::size_t next = std::min(i + 1, points.size() - 1), prev = next - 1;
  return points[next] - points[prev];
}

}  // namespace

figure::Polyline PortraitLine(std::vector<figure::Point> points, bool closed,
                              const figure::CurveStyle& style) {
  figure::Polyline line;
  line.points = std::move(points);
  line.view = kSphereView;
  line.closed = closed;
  line.stroke = style.front;
  line.behind = style.behind;
  return line;
}

std::string PortraitCurveId(std::size_t index) { return "curve " + std::to_string(index); }

TextExtent PortraitTextExtent(const figure::FontSet& fonts, figure::Font font,
                              const std::string& utf8, double size_pt) {
  const figure::GlyphRun run = fonts.Layout(font, utf8);
  const double middle = 0.5 * run.metrics.cap_height;
  return {0.5 * run.advance_em * size_pt, (run.metrics.ascender - middle) * size_pt,
          (middle - run.metrics.descender) * size_pt};
}

figure::Text PortraitText(std::string utf8, const figure::Point& anchor, double size_pt,
                          figure::Rgba color, figure::Font font) {
  figure::Text text;
  text.utf8 = std::move(utf8);
  text.anchor = anchor;
  text.view = kSphereView;
  text.size_pt = size_pt;
  text.color = color;
  text.halign = figure::HAlign::kCenter;
  text.valign = figure::VAlign::kMiddle;
  text.font = font;
  return text;
}

figure::MarkerSet PortraitMarkers(const figure::MarkerLook& look) {
  figure::MarkerSet set;
  set.view = kSphereView;
  set.style = look.front;
  set.behind = look.behind;
  return set;
}

figure::MarkerSet LabelDisc(const figure::Point& at, int view, figure::Rgba background) {
  figure::MarkerSet disc;
  disc.view = view;
  disc.positions = {at};
  disc.style = {figure::MarkerShape::kCircle, kLabelDiscPt, background, background, 0.0};
  return disc;
}

void AddPortraitCurves(figure::Figure& figure, const std::vector<PortraitCurve>& curves,
                       const figure::PortraitLook& look) {
  for (CurveClass c : kCurveDrawingOrder) {
    for (std::size_t k = 0; k < curves.size(); ++k) {
      if (curves[k].curve_class != c) continue;
      figure::Polyline line = PortraitLine(curves[k].points, curves[k].closed, StyleOf(look, c));
      line.id = PortraitCurveId(k);
      figure.items.emplace_back(std::move(line));
    }
  }
}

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

}  // namespace gyrophase::plot
