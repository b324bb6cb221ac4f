#pragma once
// The portrait figure's legend (portrait_figure.h): what it lists, where it goes, and how much
// of the page that leaves to the sphere's view.
//
// Contents (PortraitLegendsOf): the curve classes that occur — separatrix, about a centre (or
// about a minimum / about a maximum when the two looks differ in colour), seam orbit — numbered
// (1), (2), (3) when the class labels are drawn; and the equilibrium markers that occur
// (minimum, maximum of U₂, saddle).
//
// Plan (PlanLegends): the classes in the top-left corner of the page, the markers in the
// top-right one, or, when the two boxes would meet, both at the top left, the markers below the
// classes. If they keep clear (by kLegendClearancePt) of the sphere's silhouette, the body axes
// and their names with the view on the whole page, the view is the whole page; else it is the
// part of the page below the legends, lowered further until the axes clear them, but never
// below kMinViewFraction of the page height. If even that does not clear them, or a legend does
// not fit on the page at all, the legends are left out (and the plan says so).

#include <array>
#include <optional>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "plot/body_axes.h"
#include "plot/plot_axes.h"
#include "plot/portrait_curves.h"
#include "portrait/equilibria.h"

namespace gyrophase::plot {

inline constexpr double kLegendClearancePt = 2.0;
inline constexpr double kMinViewFraction = 0.6;

struct PortraitLegends {
  std::vector<LegendEntry> classes;  // curve classes (top left)
  std::vector<LegendEntry> markers;  // equilibrium markers (top right, or below the classes)
};

// `numbered`: whether the class labels "1", "2", "3" are drawn (the entries refer to them).
PortraitLegends PortraitLegendsOf(const std::vector<PortraitCurve>& curves,
                                  const std::vector<Equilibrium>& equilibria,
                                  const figure::PortraitLook& look, bool numbered);

struct LegendPlan {
  std::optional<figure::Rect> classes, markers;  // page-frame boxes; none when left out
  figure::View view;                             // the sphere's view
  bool left_out = false;                         // no room for the legends: none drawn
};

// The sphere's view has `camera` and the viewport (0, 0, page width, height). Empty legends
// give the whole page to the view.
LegendPlan PlanLegends(const PortraitLegends& legends, const figure::Page& page,
                       const figure::Camera& camera, const std::array<AxisArrow, 4>& axes,
                       const figure::FigureStyle& style, const figure::FontSet& fonts);

// The planned legends (DrawLegend at the planned boxes).
void AddPortraitLegends(figure::Figure& figure, const PortraitLegends& legends,
                        const LegendPlan& plan, const figure::FigureStyle& style,
                        const figure::FontSet& fonts);

}  // namespace gyrophase::plot
