#pragma once
// Figure items of the portrait figure's one view, the sphere's (view 0), in the portrait
// style's looks: the constructors its parts (curves, flow arrows, body axes, equilibria, class
// labels) share, so that each draws the same way.

#include <cstddef>
#include <string>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "plot/label_placement.h"
#include "plot/portrait_curves.h"
#include "portrait/equilibria.h"

namespace gyrophase::plot {

inline constexpr int kSphereView = 0;
inline constexpr double kLabelDiscPt = 10.0;
// One typeface for symbols everywhere: the axis names x, y, z, d and the class numbers are set
// upright in sans, as U₂, N₁ and Ω are in the legends and on the plot axes.
inline constexpr figure::Font kSymbolFont =
    figure::Font::kSans;  // background disc under a label over the orbits

// The layout audit's id of the portrait's curve `index` (figure::Polyline::id): "curve K".
std::string PortraitCurveId(std::size_t index);

// A polyline in the sphere's view, in `style` (its `behind` look on the far side).
figure::Polyline PortraitLine(std::vector<figure::Point> points, bool closed,
                              const figure::CurveStyle& style);

// Text centred (horizontally and on the cap height) on `anchor` in the sphere's view.
figure::Text PortraitText(std::string utf8, const figure::Point& anchor, double size_pt,
                          figure::Rgba color, figure::Font font);

// The box of PortraitText(utf8, ·, size_pt, ·, font) about its anchor: half the advance either
// side, the font's ascender above and its descender below the middle of the cap height (the
// box the layout audit gives it, figure/layout_audit.h).
TextExtent PortraitTextExtent(const figure::FontSet& fonts, figure::Font font,
                              const std::string& utf8, double size_pt);

// An empty marker set of the sphere's view in `look` (positions to be added).
figure::MarkerSet PortraitMarkers(const figure::MarkerLook& look);

// The curves in kCurveDrawingOrder (thin classes first), each a PortraitLine in its class's
// look with the audit id PortraitCurveId of its index in `curves`.
void AddPortraitCurves(figure::Figure& figure, const std::vector<PortraitCurve>& curves,
                       const figure::PortraitLook& look);

// One arrow head per curve of at least 4 points, in the colour of its class (faded behind the
// sphere): on a closed curve at its point nearest the viewer clear of the equilibria, on an
// open one mid-way along it. Returns the arrows' positions.
std::vector<figure::Point> AddFlowArrows(figure::Figure& figure,
                                         const std::vector<PortraitCurve>& curves,
                                         const std::vector<figure::Point>& equilibria,
                                         const figure::PortraitLook& look);

// Minima, maxima, saddles at their `n`: one marker set each (those that occur).
void AddEquilibria(figure::Figure& figure, const std::vector<Equilibrium>& equilibria,
                   const figure::PortraitLook& look);

// A disc of kLabelDiscPt in `background` at `at` in frame `view` (a view or kPageFrame), to set
// a label on over the orbits.
figure::MarkerSet LabelDisc(const figure::Point& at, int view, figure::Rgba background);

}  // namespace gyrophase::plot
