#pragma once
// The portrait figure's projections (portrait_figure.h, Projection), and the parts of the
// orthographic figure they share. Internal to the portrait figure: callers use PortraitFigure.
//
// Lambert's azimuthal equal-area map centred on the camera direction e (right r, up u): a unit
// vector p with (x, y, z) = (p·r, p·u, p·e) goes to
//   (X, Y) = ½ √(2 / (1 + z)) · (x, y)
// in the unit disc: e at the centre, the limb z = 0 on the circle of radius 1/√2, the antipode −e
// on the rim (|(X, Y)| = ½ √(2 (1 − z))). Equal areas on the sphere cover equal areas of the disc
// (4π onto π). The radius is computed as ½|p − e|, accurate everywhere. MapPoint gives it as a world point of the camera's plane, lifted kMapLift toward
// the viewer: in front of the disc's sphere item, so that nothing is hidden.

#include <string>

#include "figure/figure.h"
#include "plot/orbit_choice.h"
#include "plot/portrait_figure.h"
#include "plot/portrait_legend.h"
#include "portrait/portrait.h"

namespace gyrophase::plot {

inline constexpr double kMapLift = 1.01;  // world units toward the viewer
inline constexpr double kMapJump = 0.5;   // a step longer than this crosses the rim: split there

figure::Point MapPoint(const figure::Camera& camera, const figure::Point& p);

figure::Figure OrthographicFigure(const Portrait& portrait, const PortraitFigureOptions& options);
figure::Figure TwoHemispheresFigure(const Portrait& portrait, const PortraitFigureOptions& options);
figure::Figure EqualAreaFigure(const Portrait& portrait, const PortraitFigureOptions& options);

// The note for a family too thin to draw, saying `why` no inset shows it.
std::string ThinFamilyNote(const Portrait& portrait, const FamilyOnPage& family,
                           const std::string& why);

// The legends with only `parts` (rows without a sample, that say where an arrow points, stay).
PortraitLegends KeepParts(PortraitLegends legends, LegendParts parts);

// The style with nothing drawn on the far side (the projections that show each side in front).
figure::FigureStyle WithoutFarSide(figure::FigureStyle style);

}  // namespace gyrophase::plot
