#pragma once
// The class labels of the portrait figure: "1" set into a figure-eight loop, "2" into a centre
// orbit, "3" into a seam orbit, as contour labels (the digit on a disc of the background
// colour), at front-facing points kept clear of the markers and flow arrows and of each other.
//
// Candidates, in order of preference: for "1" the separatrix loops, the one whose front-most
// clear point faces the viewer most first; for "2" the orbits of each centre family, the family
// whose centre faces the viewer most first, its middle orbit first (MiddleFirstOrder); for "3"
// the seam orbits, the middle one first. On a candidate the label goes to the front-most point
// (FrontPointAwayFrom; on an open separatrix branch not within an eighth of its points of
// either end) that keeps kLabelClearancePt from every point to avoid and
// kClassLabelSeparationPt from the labels placed before it; a candidate without such a point on
// the near side (depth > 0) is skipped, and a class without any candidate left has no label.

#include <cstddef>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "plot/portrait_curves.h"

namespace gyrophase::plot {

inline constexpr double kLabelClearancePt = 11.0;  // label centres keep this from markers, arrows
inline constexpr double kClassLabelSeparationPt = 40.0;  // between the "1", "2", "3" labels

struct ClassLabel {
  const char* digit;  // "1", "2" or "3"
  figure::Point at;   // world point on its curve
};

// The order in which n orbits of a family (ordered by level) are tried: the middle one
// (index n / 2) first, then outward alternately, the lower side first.
std::vector<std::size_t> MiddleFirstOrder(std::size_t n);

// The labels that find a place, in the order 1, 2, 3. `equilibria` are the positions the
// curves' `centre` indices refer to; `avoid` the points labels keep clear of (markers, arrows).
std::vector<ClassLabel> PlaceClassLabels(const figure::View& view,
                                         const std::vector<PortraitCurve>& curves,
                                         const std::vector<figure::Point>& equilibria,
                                         const std::vector<figure::Point>& avoid);

// Each label's disc, then its digit (serif, style.text.number_pt, in ink), in the sphere's view.
void AddClassLabels(figure::Figure& figure, const std::vector<ClassLabel>& labels,
                    const figure::FigureStyle& style);

}  // namespace gyrophase::plot
