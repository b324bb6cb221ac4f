#pragma once
// Where the portrait figure's parts go on the page (portrait_figure.h): the sphere's view and
// the legend boxes, from the true extent of what is drawn.
//
// Content: the sphere's silhouette, the equilibrium markers, the body axes and d with their arrow heads and their names
// (each name's box at the tip, kAxisLabelGapPt beyond it along the projected arrow: where
// body_axes.h sets it unless another arrow crowds it). In the projection of the camera at unit
// scale each part is a point p plus a box of fixed size in points about it, so at scale s
// (points per world unit) and centre c it covers c + s·p + box: the largest s for which some c
// keeps every part kPagePaddingPt inside an area is found by bisection (the feasible c form an
// interval per page axis that shrinks as s grows), and c is the middle of that interval: the
// content is centred in the area, with no waste beyond the padding.
//
// Legends (PortraitLegends): tried in two places, and the one giving the larger sphere wins;
// on a near tie (right's sphere at least kLegendPlaceTie of top's: pages wider than tall) the
// column beside the sphere, which keeps the key next to what it explains:
// - top: the curve classes in the top-left corner, the markers in the top-right one (or below
//   the classes when the two would meet); the content, centred across, may rise between them,
//   as long as it keeps kLegendClearancePt from both: the largest such sphere is searched for
//   from the whole page's fit down to the fit in the band below the legends;
// - right: both legends in one column beside the content, the pair centred on the page (wide
//   pages: 7 × 5 in).
// No legend when there is none to draw, or when the best placement leaves the sphere less than
// kMinLegendScale of its size without legends (the plan says `left_out`).
//
// An inset box (portrait_inset.h), when asked for, goes with the legends: in the bottom-right
// corner with the legends at the top (the content still centred across and clear of it), or
// last in the column beside the sphere. Where neither keeps the sphere at kMinLegendScale, the
// legends are placed without it (`inset_left_out`).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "plot/body_axes.h"
#include "plot/portrait_legend.h"

namespace gyrophase::plot {

inline constexpr double kLegendClearancePt = 4.0;  // content from a legend box
inline constexpr double kLegendPlaceTie = 0.99;    // "right" wins unless 1 % smaller
inline constexpr double kMinLegendScale = 0.7;     // else the legends are left out

struct PortraitLayout {
  figure::View view;                             // the sphere's view
  std::optional<figure::Rect> classes, markers;  // page-frame legend boxes; none when left out
  bool left_out = false;                         // legends to draw, but no room for them
  std::optional<figure::Rect> inset;             // the inset's box (portrait_inset.h)
  bool inset_left_out = false;                   // an inset asked for, but no room for it
};

// `equilibria`: where the equilibrium markers go (unit vectors; a marker on the limb reaches
// beyond the silhouette). `name_offsets`: where the axis names are, from their tips (page
// points), if known (a figure drawn once); without, each is kAxisLabelGapPt beyond its tip
// along its arrow.
PortraitLayout PlanPortraitLayout(
    const PortraitLegends& legends, const figure::Page& page, const figure::Camera& camera,
    const std::array<AxisArrow, 4>& axes, const std::vector<figure::Point>& equilibria,
    const figure::FigureStyle& style, const figure::FontSet& fonts,
    const std::optional<std::array<Eigen::Vector2d, 4>>& name_offsets = std::nullopt,
    const std::optional<figure::Rect>& inset = std::nullopt);

}  // namespace gyrophase::plot
