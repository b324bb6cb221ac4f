#pragma once
// The portrait's magnified inset (portrait_figure.h): where a family is too thin to draw an
// orbit at the page's scale (orbit_choice.h, FamilyOnPage::thin), a square on the sphere marks a
// cap around it and a square box beside the sphere shows that cap magnified, like a map's detail
// box, with the magnification written under it ("×40").
//
// Plan (PlanInset): centred on the first thin family's point `where`; magnified so that this
// family spans (n + 1)·kMinOrbitSpacingPt in the box, n = min(orbits per family, 3), at most
// kMaxInsetMagnification (a thinner family is only named in a note). The box's view looks along
// the main camera (from the opposite side when the cap faces away, so the reader sees it from
// outside), target `where`, half extent = box side / (2 · main scale · magnification). Other
// thin families whose point falls inside the box are shown by it too; the rest are left to notes.
//
// Content (AddInset), all clipped to the box: the sphere's fill; every separatrix and circle of
// equilibria; the orbits drawn on the main view; for the families the inset shows, the orbits
// chosen by page spacing in the box's view; the equilibria; the box's frame. Curves are cut to
// their runs within kInsetCapFactor box half-diagonals of the centre, which keeps the far side of
// the sphere out of the box (the box's view has no opaque sphere).

#include <optional>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "plot/orbit_choice.h"
#include "plot/portrait_curves.h"
#include "portrait/portrait.h"

namespace gyrophase::plot {

inline constexpr double kMaxInsetMagnification = 500.0;
inline constexpr double kInsetCapFactor = 2.0;
inline constexpr int kInsetView = 1;  // the box's view (the sphere's is 0)

struct InsetPlan {
  figure::Point centre = figure::Point::UnitZ();  // on the sphere
  bool far_side = false;                          // the cap faces away from the main camera
  double magnification = 1.0;
  std::vector<int> families;  // shown (indices into ReebGraph::families)
};

// The inset for `families` measured on `main` (none when no family is thin, or when the first
// thin one would need more than kMaxInsetMagnification).
std::optional<InsetPlan> PlanInset(const std::vector<FamilyOnPage>& families,
                                   const figure::View& main, int per_family, double box_side_pt);

// The box's side on a page: a quarter of the shorter page side, at least 54 pt (0.75 in).
double InsetSide(const figure::Page& page);

// The box's size with its caption below it (x = y = 0).
figure::Rect InsetSize(const figure::Page& page, const figure::FigureStyle& style,
                       const figure::FontSet& fonts);

// The inset's view for a plan and a box (the box without its caption at the bottom).
figure::View InsetView(const InsetPlan& plan, const figure::View& main, const figure::Rect& box);

// The mark on the sphere of the cap the box shows: the box's square, projected onto the sphere,
// at least kMinInsetMarkPt in half-side on the page (larger than any marker; the figure draws it
// with the curves, in the body axes' stroke, so that the labels keep off it).
inline constexpr double kMinInsetMarkPt = 8.0;
std::vector<figure::Point> InsetMark(const InsetPlan& plan, const figure::View& main,
                                     const figure::Rect& box);

// Draws the inset into `box` (of InsetSize, caption included);
// `drawn` are the orbits the main view draws. Returns the families it shows.
std::vector<int> AddInset(figure::Figure& figure, const InsetPlan& plan, const figure::Rect& box,
                          const Portrait& portrait, const std::vector<int>& drawn, int per_family,
                          const figure::FigureStyle& style);

}  // namespace gyrophase::plot
