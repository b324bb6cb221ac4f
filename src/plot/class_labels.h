#pragma once
// The class labels of the portrait figure: "1" set into a figure-eight loop, "2" into a centre
// orbit, "3" into a seam orbit, as contour labels (the digit on a disc of the background
// colour), at front-facing points kept clear of the markers and flow arrows and of each other.
//
// Candidates, in order of preference: for "1" the separatrix loops, the one whose front-most
// clear point faces the viewer most first; for "2" the orbits of each centre family, the family
// whose centre faces the viewer most first, its middle orbit first (MiddleFirstOrder); for "3"
// the seam orbits, the middle one first. On a candidate the label goes to a near-side point (on
// an open separatrix branch not within an eighth of its points of either end) that keeps
// kLabelClearancePt from every point to avoid and kClassLabelSeparationPt from the labels
// placed before it, where no other curve crosses it (PlaceClassLabels); a class without such a
// point has no label.

#include <cstddef>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "plot/label_placement.h"
#include "plot/portrait_curves.h"

namespace gyrophase::plot {

inline constexpr double kLabelClearancePt = 11.0;  // label centres keep this from markers, arrows
inline constexpr double kClassLabelSeparationPt = 40.0;  // between the "1", "2", "3" labels

struct ClassLabel {
  const char* digit;      // "1", "2" or "3"
  figure::Point at;       // world point on its curve
  std::size_t curve = 0;  // the curve's index in `curves`
};

// The order in which n orbits of a family (ordered by level) are tried: the middle one
// (index n / 2) first, then outward alternately, the lower side first.
std::vector<std::size_t> MiddleFirstOrder(std::size_t n);

inline constexpr double kLabelRoomPt = 0.5;  // the box grown by this must cross no other curve

// The labels that find a place, in the order 1, 2, 3. `equilibria` are the positions the
// curves' `centre` indices refer to; `avoid` the points labels keep clear of (markers, arrows).
// On each candidate curve the near-side points that keep clear are tried front-most first; the
// first whose `box` (grown by kLabelRoomPt) no other curve crosses wins, and where no candidate
// has such a point, the point crossed by the fewest (a label always set into its curve).
// A point whose box meets one of `texts` (page boxes of text already set: the axis names) is
// not a candidate.
std::vector<ClassLabel> PlaceClassLabels(const figure::View& view,
                                         const std::vector<PortraitCurve>& curves,
                                         const std::vector<figure::Point>& equilibria,
                                         const std::vector<figure::Point>& avoid,
                                         const TextExtent& box,
                                         const std::vector<figure::Rect>& texts = {});

// Each label's disc, then its digit (serif, style.text.number_pt, in ink), in the sphere's view;
// the digit names its curve's id (PortraitCurveId).
void AddClassLabels(figure::Figure& figure, const std::vector<ClassLabel>& labels,
                    const figure::FigureStyle& style);

}  // namespace gyrophase::plot
