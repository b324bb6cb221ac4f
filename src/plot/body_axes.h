#pragma once
// The body axes x, y, z and the unbalance direction d of the portrait figure: arrows from the
// unit sphere (kAxisFrom) outward to `length` (world units) in the sphere's view, each with an
// arrow head at its tip and its name in the page frame, kAxisLabelGapPt beyond the tip along
// the projected arrow, or beside the tip where that would crowd another arrow or an earlier
// label (d close to an axis; LabelAtTip). A name inside the sphere's silhouette is set on a
// background disc. The legend plan keeps clear of the arrows and of AxisLabelReachPt past
// their tips.

#include <array>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "plot/label_placement.h"

namespace gyrophase::plot {

inline constexpr double kAxisFrom = 1.0;        // arrows start on the sphere (world units)
inline constexpr double kAxisLabelGapPt = 5.5;  // from an arrow tip to the centre of its label
inline constexpr double kAxisArrowPt = 5.0;     // arrow heads

struct AxisArrow {
  figure::Point direction;  // unit
  double length;            // world units from the origin to the tip
  const char* name;
  const figure::CurveStyle* style;  // of the shaft; the head in its front colour
  figure::Rgba label_color;
  // Seen (nearly) end on: even at kMaxAxisTo its tip would project inside the silhouette, where
  // its name could only sit on the curves. Not drawn; the legend says where it points.
  bool end_on = false;
  bool toward_viewer = false;  // where an end-on arrow points
};

inline constexpr double kTipClearance = 1.12;  // projected tips at least this far out (radii)
inline constexpr double kMaxAxisTo = 2.2;      // longest arrow (world units)

// x, y, z (to 1.3, in the body-axis look) and d (to 1.6, in the unbalance look: longer, so
// that its name clears an axis name near it), each lengthened where `camera` foreshortens it
// until its tip projects kTipClearance radii from the centre, so that its name lies off the
// sphere (up to kMaxAxisTo; beyond, end_on). The styles point into `style`.
std::array<AxisArrow, 4> BodyAxes(const figure::Point& unbalance_direction,
                                  const figure::FigureStyle& style, const figure::Camera& camera);

// "z toward the viewer" for an end-on arrow.
std::string EndOnText(const AxisArrow& arrow);

// The size of the axis names (points) and how far past an arrow's tip a name reaches.
double AxisLabelPt(const figure::FigureStyle& style);
double AxisLabelReachPt(const figure::FigureStyle& style);

// An arrow projected onto the page, from the sphere to its tip.
PageSegment ProjectedArrow(const figure::View& view, const AxisArrow& arrow);

// The arrows (shaft, head) in order, then their names, in figure.views[kSphereView]. A name
// goes where it covers the fewest of `drawn` (world points of the view: the curves sampled
// along their length, the equilibria) among the places around its tip that keep clear of the
// other arrows and names and inside the page (LabelAtTip with surroundings).
// Returns the names' centres, in the view's plane (world points of depth 0 that project onto
// them), for later labels to keep clear of.
std::vector<figure::Point> AddBodyAxes(figure::Figure& figure,
                                       const std::array<AxisArrow, 4>& arrows,
                                       const figure::FigureStyle& style,
                                       const figure::FontSet& fonts,
                                       const std::vector<figure::Point>& drawn = {});

}  // namespace gyrophase::plot
