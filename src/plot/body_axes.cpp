#include "plot/body_axes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "figure/view.h"
#include "plot/portrait_items.h"

namespace gyrophase::plot {
namespace {

constexpr double kAxisTo = 1.3;       // x, y, z end here (world units)
constexpr double kUnbalanceTo = 1.6;  // d is longer, so its label clears an axis label near it
constexpr double kAxisLabelSeparationPt = 7.0;  // label centres from other arrows and labels

// A name at page point `at`, on a background disc where it lies over the sphere.
void AddPageLabel(figure::Figure& figure, const std::string& utf8, const figure::PagePoint& at,
                  double size_pt, figure::Rgba color, const figure::FigureStyle& style) {
  const figure::View& view = figure.views[kSphereView];
  const figure::PagePoint centre = figure::Project(view, figure::Point::Zero());
  const double radius = figure::PointsPerWorldUnit(view);
  const figure::Point anchor(at.x_pt, at.y_pt, 0.0);
  if (PageDistance(at, centre) < radius + 0.5 * kLabelDiscPt)
    figure.items.emplace_back(LabelDisc(anchor, figure::kPageFrame, style.background));
  figure::Text text = PortraitText(utf8, anchor, size_pt, color, kSymbolFont);
  text.view = figure::kPageFrame;
  text.names = "axis " + utf8;  // the shaft's id (AddBodyAxes)
  figure.items.emplace_back(std::move(text));
}

}  // namespace

std::array<AxisArrow, 4> BodyAxes(const figure::Point& unbalance_direction,
                                  const figure::FigureStyle& style, const figure::Camera& camera) {
  const figure::PortraitLook& look = style.portrait;
  std::array<AxisArrow, 4> arrows = {
      {{figure::Point::UnitX(), kAxisTo, "x", &look.body_axis, style.ink},
       {figure::Point::UnitY(), kAxisTo, "y", &look.body_axis, style.ink},
       {figure::Point::UnitZ(), kAxisTo, "z", &look.body_axis, style.ink},
       {unbalance_direction.normalized(), kUnbalanceTo, "d", &look.unbalance,
        look.unbalance_label}}};
  const figure::Point toward = figure::BasisOf(camera).toward_viewer;
  for (AxisArrow& arrow : arrows) {
    const double along = arrow.direction.dot(toward);
    const double projected = std::sqrt(std::max(0.0, 1.0 - along * along));
    if (projected * kMaxAxisTo < kTipClearance) {
      arrow.end_on = true;
      arrow.toward_viewer = along > 0.0;
    } else {
      arrow.length = std::max(arrow.length, kTipClearance / projected);
    }
  }
  return arrows;
}

std::string EndOnText(const AxisArrow& arrow) {
  return std::string(arrow.name) +
         (arrow.toward_viewer ? " toward the viewer" : " away from the viewer");
}

double AxisLabelPt(const figure::FigureStyle& style) { return style.text.label_pt + 1.0; }

double AxisLabelReachPt(const figure::FigureStyle& style) {
  return kAxisLabelGapPt + AxisLabelPt(style);
}

PageSegment ProjectedArrow(const figure::View& view, const AxisArrow& arrow) {
  return {figure::Project(view, kAxisFrom * arrow.direction),
          figure::Project(view, arrow.length * arrow.direction)};
}

std::vector<figure::Point> AddBodyAxes(figure::Figure& figure,
                                       const std::array<AxisArrow, 4>& arrows,
                                       const figure::FigureStyle& style,
                                       const figure::FontSet& fonts,
                                       const std::vector<figure::Point>& drawn) {
  const figure::View& view = figure.views[kSphereView];
  std::vector<PageSegment> segments;
  for (const AxisArrow& arrow : arrows) segments.push_back(ProjectedArrow(view, arrow));
  LabelSurroundings around;
  around.drawn = DensePagePoints(view, drawn);
  for (const PageSegment& s : segments)  // the arrows' shafts and heads are drawn too
    for (int k = 0; k <= 8; ++k)
      around.drawn.push_back({s.a.x_pt + (s.b.x_pt - s.a.x_pt) * k / 8.0,
                              s.a.y_pt + (s.b.y_pt - s.a.y_pt) * k / 8.0, 0.0});
  around.area = {kPagePaddingPt, kPagePaddingPt, figure.page.WidthPt() - 2 * kPagePaddingPt,
                 figure.page.HeightPt() - 2 * kPagePaddingPt};
  std::vector<figure::PagePoint> placed;
  for (std::size_t k = 0; k < std::size(arrows); ++k) {
    const AxisArrow& arrow = arrows[k];
    const figure::Point tip = arrow.length * arrow.direction;
    if (arrow.end_on) {  // not drawn (the legend names it); its name "at" the tip
      placed.push_back(figure::Project(view, tip));
      continue;
    }
    figure::Polyline shaft = PortraitLine({kAxisFrom * arrow.direction, tip}, false, *arrow.style);
    shaft.id = std::string("axis ") + arrow.name;
    figure.items.emplace_back(std::move(shaft));
    figure::MarkerSet head;
    head.view = kSphereView;
    head.positions = {tip};
    head.directions = {arrow.direction};
    const figure::Rgba color = arrow.style->front.color;
    // Hollow, unlike the filled heads of the flow arrows.
    head.style = {figure::MarkerShape::kArrowHead, kAxisArrowPt, style.background, color,
                  kAxisHeadEdgePt};
    figure.items.emplace_back(std::move(head));
    std::vector<PageSegment> others = segments;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(k));
    around.extent = PortraitTextExtent(fonts, kSymbolFont, arrow.name, AxisLabelPt(style));
    placed.push_back(
        LabelAtTip(segments[k], others, placed, kAxisLabelGapPt, kAxisLabelSeparationPt, &around));
  }
  for (std::size_t k = 0; k < std::size(arrows); ++k)
    if (!arrows[k].end_on)
      AddPageLabel(figure, arrows[k].name, placed[k], AxisLabelPt(style), arrows[k].label_color,
                   style);
  // Back into the view's plane: target + ((x, y) − centre)/s along the screen axes.
  const figure::ViewBasis basis = figure::BasisOf(view.camera);
  const figure::PagePoint centre = figure::Project(view, view.camera.target);
  const double s = figure::PointsPerWorldUnit(view);
  std::vector<figure::Point> names;
  for (const figure::PagePoint& p : placed)
    names.push_back(view.camera.target + (p.x_pt - centre.x_pt) / s * basis.right +
                    (p.y_pt - centre.y_pt) / s * basis.up);
  return names;
}

}  // namespace gyrophase::plot
