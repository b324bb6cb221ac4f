#pragma once
// Which side of a closed curve on the unit sphere a point lies on: the topology behind orbit
// classes (docs/model.md §4: an orbit around one centre, type "2", or a seam separating two centres
// from two others, type "3").
//
// The winding number of the curve around a query point x is computed in the stereographic
// projection from a pole P (a point not on the curve, projected to infinity), in the plane basis
// (e1, e2) with e1 × e2 = −P. It is 0 when x lies on P's side and ±1 otherwise, +1 when the curve
// runs anticlockwise about x seen from outside the sphere, i.e. x lies on the curve's left.

#include <Eigen/Core>
#include <vector>

namespace gyrophase {

// Side of each query point: +1 on the left of the oriented closed polyline, −1 on its right.
// queries[0] serves as the pole; at least one other query must lie across the curve from it
// (std::logic_error otherwise). The polyline must be dense enough that no query point lies
// within a chord's sagitta of it.
std::vector<int> SidesOfClosedCurve(const std::vector<Eigen::Vector3d>& curve,
                                    const std::vector<Eigen::Vector3d>& queries);

}  // namespace gyrophase
