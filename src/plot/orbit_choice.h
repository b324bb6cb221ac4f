#pragma once
// Which orbits of a portrait a figure draws, from how they look on the page rather than from
// even steps in U (portrait_figure.h): the orbits of a family are spread over its width on the
// page, no two drawn curves closer than kMinOrbitSpacingPt, and a family too thin to hold one
// orbit clear of its bounds is reported as thin (the figure magnifies it in an inset, or names
// it in a note).
//
// A family's curves from its lower bound to its upper one are: the bound at U_min, the
// portrait's orbits of the family by level, the bound at U_max, where a bound is a centre (a
// point), a saddle (its separatrix, every branch) or a circle of equilibria. The page spacing
// of two neighbours A → B is the median, over A's points on the side of the sphere where A is
// seen best (the front when at least a quarter of A's points face the viewer, else the back),
// of the page distance to B's polyline on that side (all of B where B has nothing there); to a
// centre (a point) it is the nearest approach of A's points on that side instead. A
// neighbour pair is measured from the orbit where there is one (an orbit's points all lie next
// to the bound; a figure-eight's other lobe does not), else from the lower bound. The family's
// page width W is the sum of its spacings; an orbit's position is its distance along that sum
// from the lower bound.
//
// Choice: n = min(per_family, orbits of the family, ⌊W / kMinOrbitSpacingPt⌋ − 1) orbits, the
// one nearest each target position W·j/(n + 1), j = 1..n, taking each orbit once and none
// within kMinOrbitSpacingPt of one taken before (so fewer than n where the orbits offered
// crowd). Thin: W < 2·kMinOrbitSpacingPt (not even one orbit fits between the bounds).
//
// Pure geometry on the portrait's polylines and one view; no numerics, no rendering.

#include <vector>

#include "figure/figure.h"
#include "portrait/portrait.h"

namespace gyrophase::plot {

// Between the centre lines of neighbouring drawn curves: a 2 pt clear gap between the widest
// orbit line (1 pt) and the widest separatrix line (1.3 pt) of the styles, figure_style.cpp.
inline constexpr double kMinOrbitSpacingPt = 3.2;

struct FamilyOnPage {
  int family = -1;               // index into ReebGraph::families
  double width_pt = 0.0;         // W
  std::vector<int> orbits;       // the portrait's orbits of the family, by level
  std::vector<double> position;  // each one's position in [0, W], points
  std::vector<int> chosen;       // the orbits to draw (indices into Portrait::orbits)
  bool thin = false;
  // A point of the family on the side where it is seen best: on its middle orbit, or on its
  // bounds' geometry mid-way between them where it has none (for an inset's centre).
  figure::Point where = figure::Point::UnitZ();
};

// Every family of the portrait's Reeb graph, measured in `view`, with up to `per_family`
// orbits chosen (per_family <= 0: every orbit offered is chosen, none is thin).
std::vector<FamilyOnPage> MeasureFamilies(const Portrait& portrait, const figure::View& view,
                                          int per_family);

// The chosen orbits of all families, ascending.
std::vector<int> ChosenOrbits(const std::vector<FamilyOnPage>& families);

}  // namespace gyrophase::plot
