#pragma once
// Exact hidden-line removal for the vector backends (vector_writer.h): which parts of a curve or
// a marker of a view lie behind the view's opaque spheres, as geometry, not by a depth buffer.
//
// A point is hidden by the rule of figure/occlusion.h (HiddenBySphere): behind the silhouette's
// plane for a point on the sphere or on a chord of a curve drawn on it, behind the silhouette's
// disc for a point off it. Polylines are split where visibility changes along a segment, the
// crossing found by bisection on the segment parameter to kCrossingTolerance (in the
// parameter); the rule's slack keeps a curve tangent to the silhouette in one piece.

#include <vector>

#include "figure/figure.h"

namespace gyrophase::vector {

inline constexpr double kCrossingTolerance = 1e-12;

// One run of a polyline that is wholly visible or wholly hidden.
struct VisibilityRun {
  std::vector<figure::Point> points;  // at least 2
  bool hidden = false;
  // Where the run begins on the polyline: k + t is the point a + t (b − a) of segment k from
  // point k to point k + 1 (for a closed polyline, the last segment returns to point 0). The
  // writer measures a dash pattern's phase from it, as the GL renderer does from point 0.
  double start = 0.0;
};

// The polyline's runs in order (a closed polyline's last segment included; its first and last
// runs joined where they meet at the start with the same visibility).
std::vector<VisibilityRun> SplitByVisibility(const figure::Figure& figure,
                                             const figure::Polyline& line);

}  // namespace gyrophase::vector
