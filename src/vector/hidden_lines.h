#pragma once
// Exact hidden-line removal for the vector backends (vector_writer.h): which parts of a curve or
// a marker of a view lie behind the view's opaque spheres, as geometry, not by a depth buffer.
//
// A point p of a view is hidden when some Sphere item of that view covers it. With the camera's
// right r, up u and toward-viewer e and d = p − centre:
// - p on the sphere or inside it (|d| ≤ R: a curve on the sphere and the chords of its
//   polyline): hidden iff d·e < 0, behind the silhouette's plane; for the unit sphere about the
//   origin, n·e < 0, the silhouette being the great circle n·e = 0;
// - p outside (an arrow): hidden iff it projects inside the silhouette (x² + y² < R²,
//   x = d·r, y = d·u) and lies behind the near surface (d·e < √(R² − x² − y²)). Polylines are split where visibility changes along a segment, the crossing
// found by bisection on the segment parameter to kCrossingTolerance (in the parameter), so that
// a curve tangent to the silhouette does not flicker into tiny parts: a point within
// kTangentSlack of the silhouette counts as visible.

#include <vector>

#include "figure/figure.h"

namespace gyrophase::vector {

inline constexpr double kCrossingTolerance = 1e-12;
inline constexpr double kTangentSlack = 1e-9;  // world units (relative to the sphere's radius)

// Whether `p` of frame `view` is hidden by a sphere of that view (never in the page frame).
bool Hidden(const figure::Figure& figure, int view, const figure::Point& p);

// One run of a polyline that is wholly visible or wholly hidden.
struct VisibilityRun {
  std::vector<figure::Point> points;  // at least 2
  bool hidden = false;
};

// The polyline's runs in order (a closed polyline's last segment included; its first and last
// runs joined where they meet at the start with the same visibility).
std::vector<VisibilityRun> SplitByVisibility(const figure::Figure& figure,
                                             const figure::Polyline& line);

}  // namespace gyrophase::vector
