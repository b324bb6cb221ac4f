#pragma once
// The portrait figure's legend (portrait_figure.h): what it lists, and drawing it.
//
// Contents (PortraitLegendsOf): the curve classes that occur — separatrix, about a centre (or
// about a minimum / about a maximum when the two looks differ in colour), seam orbit — numbered
// (1), (2), (3) when the class labels are drawn, and the look of the far side (`far_side`); the
// equilibrium markers that occur (minimum, maximum of U₂, saddle) and the flow arrows' head
// ("direction of motion", `flow_arrows`; the body axes' heads are hollow, body_axes.h). The
// figure leaves the key to the far side and the arrows out where the page has no room for it.
//
// Where the legends go is the layout's (portrait_layout.h).

#include <optional>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "plot/plot_axes.h"
#include "plot/portrait_curves.h"
#include "portrait/equilibria.h"

namespace gyrophase::plot {

struct PortraitLegends {
  std::vector<LegendEntry> classes;  // curve classes
  std::vector<LegendEntry> markers;  // equilibrium markers
};

// `numbered`: whether the class labels "1", "2", "3" are drawn (the entries refer to them).
PortraitLegends PortraitLegendsOf(const std::vector<PortraitCurve>& curves,
                                  const std::vector<Equilibrium>& equilibria,
                                  const figure::PortraitLook& look, bool numbered,
                                  bool flow_arrows = true, bool far_side = true);

// The legends at page boxes of their LegendSize (none: that part is not drawn).
void AddPortraitLegends(figure::Figure& figure, const PortraitLegends& legends,
                        const std::optional<figure::Rect>& classes,
                        const std::optional<figure::Rect>& markers,
                        const figure::FigureStyle& style, const figure::FontSet& fonts);

}  // namespace gyrophase::plot
