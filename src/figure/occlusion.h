#pragma once
// Which points of a view the figure's opaque spheres hide, as geometry: the one visibility rule
// of the layout audit (layout_audit.h) and the vector writer's hidden-line removal
// (vector/hidden_lines.h). The GL renderer decides the same by its depth buffer.
//
// With the camera's right r, up u and toward-viewer e, and d = p − centre for a Sphere item of
// the point's view:
// - p on the sphere or inside it (|d| ≤ R(1 + kOcclusionSlack): a curve drawn on the sphere and
//   the chords of its polyline): hidden iff d·e < −kOcclusionSlack·R, behind the silhouette's
//   plane; for the unit sphere about the origin, n·e < 0, the silhouette being the great circle
//   n·e = 0;
// - p outside (an arrow): hidden iff it projects inside the silhouette (x² + y² < R²,
//   x = d·r, y = d·u) and lies behind the near surface (d·e < √(R² − x² − y²)).
// The slack keeps a curve tangent to the silhouette visible: no flicker of tiny parts.

#include "figure/figure.h"

namespace gyrophase::figure {

inline constexpr double kOcclusionSlack = 1e-9;  // relative to the sphere's radius

// Whether `p` of frame `frame` is hidden by a sphere of that view (never in the page frame).
bool HiddenBySphere(const Figure& figure, int frame, const Point& p);

}  // namespace gyrophase::figure
