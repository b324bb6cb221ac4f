#pragma once
// Orbits placed in the portrait's topology: the closed orbit through a point, or at a level in
// a given family (docs/model.md §4), with its class (center "2" / seam "3"), its family in the Reeb
// graph and the centres it surrounds.

#include <Eigen/Core>
#include <vector>

#include "model/energy.h"
#include "portrait/equilibria.h"
#include "portrait/orbit.h"
#include "portrait/reeb_graph.h"

namespace gyrophase {

struct Orbit : ClosedOrbit {
  OrbitClass orbit_class = OrbitClass::kCenter;
  int family = -1;          // index into ReebGraph::families
  std::vector<int> around;  // as in OrbitFamily
};

// The orbit through `point` (normalised). Throws InputError for a point of zero or non-finite
// length, an equilibrium, or a point on a separatrix level (|U − U_saddle| ≤ 1e-13 · scale:
// the period is infinite), and std::logic_error if the orbit fits no family.
Orbit OrbitThrough(const Energy& energy, const EquilibriumSet& equilibria, const ReebGraph& graph,
                   const Eigen::Vector3d& point, const OrbitOptions& options = {});

// The orbit at level U in family `family`. Throws InputError if U is not inside the family's
// open level interval (U_min, U_max) or the family index is out of range.
Orbit OrbitAtLevel(const Energy& energy, const EquilibriumSet& equilibria, const ReebGraph& graph,
                   int family, double U, const OrbitOptions& options = {});

}  // namespace gyrophase
