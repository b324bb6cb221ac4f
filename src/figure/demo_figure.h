#pragma once
// A fixed figure that exercises every primitive (shaded sphere with outline, orbits in front
// of and behind it, dashed and translucent strokes, arrow heads, equilibrium markers, axes,
// labels, a legend). Not a physics result: the "orbits" are circles on the unit sphere. Used by
// the render tests, the render benchmark and as a smoke test of a rendering environment.

#include "figure/figure.h"

namespace gyrophase::figure {

Figure DemoFigure(double width_in = 3.5, double height_in = 3.5, double dpi = 300.0);

// The circle {n : |n| = 1, n·axis = cos(angle)} sampled at `samples` points (closed).
std::vector<Point> CircleOnUnitSphere(const Eigen::Vector3d& axis, double angle, int samples);

}  // namespace gyrophase::figure
