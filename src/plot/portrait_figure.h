#pragma once
// The phase-portrait figure (the paper's Fig. 2): what the portrait solver computed, drawn on
// the unit kinetic-moment sphere in body axes.
//
//   Figure f = PortraitFigure(TracePortrait(energy, {}), PortraitFigureOptions{});
//
// Content, in painter's order:
// - the unit sphere (lightly shaded in `color`, an outline in `paper`);
// - orbits by class: closed orbits around a minimum / a maximum of U2 ("2"), tennis-ball seam
//   orbits ("3"), separatrices (the figure-eights "1", emphasised). Each homoclinic loop and
//   each heteroclinic connection is drawn once (from its outgoing branch). Parts on the far
//   side of the sphere are drawn subdued (faded or grey), so a seam orbit can be followed all
//   the way round;
// - one arrow head per orbit and per separatrix loop, pointing along the flow
//   n' = (1/L) n × ∇U2 (orbits are stored in time order, branches say whether the flow runs
//   along them);
// - the body axes x, y, z and the unbalance direction d as arrows from the sphere outward,
//   labelled at their tips;
// - equilibria: minima filled discs, maxima hollow circles, saddles hollow squares (far-side
//   ones faded); circles of equilibria (axisymmetric rotor) as curves in the separatrix style;
// - optional class labels "1", "2", "3" set into a figure-eight, a centre orbit and a seam
//   orbit (as contour labels: the digit on a small disc of the background colour), placed at
//   front-facing points away from markers, arrows and each other;
// - a legend in two parts: the curve classes (numbered (1), (2), (3) when the class labels are
//   drawn) and the equilibrium markers (only classes that occur are listed), in the top corners
//   or in a column beside the sphere on wide pages (portrait_layout.h).
//
// Geometry (what tests can recompute from view.h): one view, camera at (azimuth_deg,
// elevation_deg) looking at the origin, half extent kPortraitHalfExtent; its viewport is a
// square about the page point of the origin, sized so that everything drawn (the sphere, the
// arrows and their names) fits the page with kPagePaddingPt to spare and is centred in the area
// the legends leave (portrait_layout.h). On pages too small for a legend beside the sphere the
// legend is left out, and the figure says so in its notes.
//
// Failure: InputError from FontSet when the DejaVu fonts are missing (fonts-dejavu-core).

#include <filesystem>
#include <string_view>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "figure/text_layout.h"
#include "plot/orbit_choice.h"
#include "portrait/portrait.h"

namespace gyrophase::plot {

inline constexpr double kPortraitHalfExtent = 1.5;   // world units fitting the shorter side
inline constexpr double kPortraitAzimuthDeg = 50.0;  // default camera
inline constexpr double kPortraitElevationDeg = 20.0;
// Orbits per family for a figure: the default scene's five families × 4 orbits read clearly on
// a 3.5 in page (8 per family crowds it).
inline constexpr int kFigureOrbitsPerFamily = 4;
// Levels traced per orbit drawn, for the choice by page spacing to choose from.
inline constexpr int kFigureCandidatesPerOrbit = 3;

// How the sphere goes onto the page (--projection):
// - kOrthographic: the sphere seen from the camera, the far side drawn subdued through it;
// - kTwoHemispheres: two discs side by side, the near hemisphere from the camera and the far one
//   from the opposite side (azimuth + 180°, elevation negated), each drawn in front only, the
//   same orbits in both; the curve legend in the near disc, the marker legend in the far one;
// - kEqualArea: the whole sphere on one disc by Lambert's azimuthal equal-area map centred on
//   the camera direction (portrait_map.h): the near hemisphere inside the dashed circle of
//   radius 1/√2 of the disc, the far one in the ring outside it, the antipode on the rim; the
//   body axes and d as marked points.
enum class Projection { kOrthographic, kTwoHemispheres, kEqualArea };
Projection ParseProjection(std::string_view name);  // InputError naming the allowed ones
const char* ToString(Projection projection);        // "orthographic", "two-hemispheres", ...

// Which legends a figure draws (two-hemispheres puts one in each disc).
enum class LegendParts { kBoth, kClasses, kMarkers };

struct PortraitFigureOptions {
  figure::FigureStyle style = figure::MakeStyle(figure::StyleName::kPaper);
  double width_in = figure::kSingleColumnIn;
  double height_in = figure::kSingleColumnIn;
  double dpi = figure::kDefaultDpi;
  double azimuth_deg = kPortraitAzimuthDeg;
  double elevation_deg = kPortraitElevationDeg;
  bool flow_arrows = true;
  bool class_labels = true;  // "1", "2", "3"
  bool legend = true;
  // > 0: of the portrait's orbits (e.g. traced at kFigureCandidatesPerOrbit times this many
  // levels per family), at most this many per family, chosen by their spacing on the page
  // (orbit_choice.h); 0: every orbit of the portrait.
  int orbits_per_family = 0;
  Projection projection = Projection::kOrthographic;
  LegendParts legend_parts = LegendParts::kBoth;
  std::filesystem::path font_directory = figure::kDejaVuDirectory;  // for measuring legend text
};

figure::Figure PortraitFigure(const Portrait& portrait, const PortraitFigureOptions& options = {});

// The families as PortraitFigure measures them on its page, with the orbits it draws
// (orbit_choice.h): for a report of what the figure shows.
std::vector<FamilyOnPage> PortraitFamiliesOnPage(const Portrait& portrait,
                                                 const PortraitFigureOptions& options = {});

}  // namespace gyrophase::plot
