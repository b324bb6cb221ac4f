#pragma once
// The curves of a phase portrait sorted into the figure's classes (portrait_figure.h): the
// separatrices "1" (outgoing branches and circles of equilibria), the closed orbits about a
// minimum or about a maximum of U2 ("2") and the tennis-ball seam orbits ("3").
//
// CurvesOf lists the orbits (those asked for, in the portrait's order, those of fewer than two points left out),
// then the outgoing separatrix branches (each homoclinic loop and heteroclinic connection is
// traced twice, as the unstable branch of one end and the stable branch of the other: the
// unstable one is kept), then each circle of equilibria as 360 points. Points keep the flow
// order of the portrait.

#include <array>
#include <vector>

#include "figure/figure.h"
#include "figure/figure_style.h"
#include "portrait/portrait.h"

namespace gyrophase::plot {

enum class CurveClass { kSeparatrix, kAboutMin, kAboutMax, kSeam };

// Thin curves first, the emphasised separatrices on top of them.
inline constexpr std::array<CurveClass, 4> kCurveDrawingOrder = {
    CurveClass::kAboutMin, CurveClass::kAboutMax, CurveClass::kSeam, CurveClass::kSeparatrix};

// The look of a class in the portrait's style.
const figure::CurveStyle& StyleOf(const figure::PortraitLook& look, CurveClass c);

// A curve of the portrait to draw: its polyline in flow order and its class.
struct PortraitCurve {
  std::vector<figure::Point> points;
  bool closed = true;  // orbits and circles; separatrix branches are open
  CurveClass curve_class = CurveClass::kSeam;
  int family = -1;  // Reeb-graph family of an orbit, -1 for separatrices
  int centre = -1;  // the centre a class-"2" orbit goes around (index into the equilibria)
};

std::vector<PortraitCurve> CurvesOf(const Portrait& portrait);

// The same with only the orbits `orbits` (indices into Portrait::orbits, ascending).
std::vector<PortraitCurve> CurvesOf(const Portrait& portrait, const std::vector<int>& orbits);

// The curves of class `c`, in order.
std::vector<const PortraitCurve*> CurvesOfClass(const std::vector<PortraitCurve>& curves,
                                                CurveClass c);

}  // namespace gyrophase::plot
