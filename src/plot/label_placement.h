#pragma once
// Page geometry for placing labels and marks beside what they name (pure functions, no
// figure items). Page points are in the page frame (points, origin bottom left); their depth
// is ignored except where a function says it looks for the point nearest the viewer.
//
// - PageDistance, DistanceToSegment, DistanceToBox: Euclidean distances on the page.
// - FrontPointAwayFrom: where on a curve of a view a label or a flow arrow goes (the point
//   nearest the viewer that keeps clear of given points).
// - LabelAtTip: where the label of an arrow goes (beyond its tip, else beside it).

#include <cstddef>
#include <vector>

#include "figure/figure.h"
#include "figure/view.h"

namespace gyrophase::plot {

inline constexpr double kPagePaddingPt = 3.0;  // what is drawn keeps this from the page's edges

// A straight segment on the page from `a` to `b`, e.g. a projected arrow.
struct PageSegment {
  figure::PagePoint a;
  figure::PagePoint b;
};

// |p − q| in points.
double PageDistance(const figure::PagePoint& p, const figure::PagePoint& q);

// Distance in points from p to the nearest point of s (to s.a when s has zero length).
double DistanceToSegment(const figure::PagePoint& p, const PageSegment& s);

// Distance in points from p to the nearest point of the box: 0 inside it or on its edge.
double DistanceToBox(const figure::PagePoint& p, const figure::Rect& box);

// Index of the polyline point (world, in `view`) nearest the viewer among those — skipping
// `skip` points at each end — at least `clearance` points away on the page from every point
// of `avoid` and at least `separation` from every point of `far_from`; -1 when there is none.
// Of equally near points the first wins.
int FrontPointAwayFrom(const figure::View& view, const std::vector<figure::Point>& points,
                       const std::vector<figure::Point>& avoid, double clearance,
                       std::size_t skip = 0, const std::vector<figure::Point>& far_from = {},
                       double separation = 0.0);

// A label's box about its anchor, points: half its width either side, its height above and
// below (portrait_items.h PortraitTextExtent for the figure's centred labels).
struct TextExtent {
  double half_width_pt = 0.0, above_pt = 0.0, below_pt = 0.0;
  // The box about page point (x, y), grown by `room` on every side.
  figure::Rect At(double x, double y, double room = 0.0) const {
    return {x - half_width_pt - room, y - below_pt - room, 2.0 * (half_width_pt + room),
            below_pt + above_pt + 2.0 * room};
  }
};

// What a label near an arrow's tip should keep off: points of what is drawn (curves sampled
// along their length, markers), the label's box about its centre, and the page area its box
// must stay in.
struct LabelSurroundings {
  std::vector<figure::PagePoint> drawn;
  TextExtent extent;
  figure::Rect area;
};

// The page points of `drawn` (world points of `view`, in drawing order: curves as runs of
// consecutive points, then markers), with points added along each step shorter than 20 pt (a
// curve's, not a jump to the next curve or a marker) so that they lie at most 1 pt apart: a
// curve crossing a label's box leaves a point in it.
std::vector<figure::PagePoint> DensePagePoints(const figure::View& view,
                                               const std::vector<figure::Point>& drawn);

// The centre of the label of `arrow` (running from a to its tip b). Without surroundings:
// `gap_pt` beyond the tip along the arrow (along page +y for an arrow of zero length), when
// that keeps `separation_pt` from every segment of `others` and every point of `placed`
// (earlier labels); else `gap_pt` beside the tip, on the side (left of the arrow on a tie)
// further from them. With surroundings: of the places around the tip (turned from the arrow's
// direction by 0, ±25°, ±50° … ±175°, at gap_pt, then 1.6 and 2.2 gap_pt only where every
// nearer place covers something) that keep `separation_pt` from `others` and `placed` and keep
// the box inside the area, the one whose box (grown by 1 pt) covers the fewest drawn points, the
// first in that order on a tie; the rule without
// surroundings when none qualifies.
figure::PagePoint LabelAtTip(const PageSegment& arrow, const std::vector<PageSegment>& others,
                             const std::vector<figure::PagePoint>& placed, double gap_pt,
                             double separation_pt, const LabelSurroundings* surroundings = nullptr);

}  // namespace gyrophase::plot
