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

// The saddle on whose separatrix level the unit vector n lies to working precision,
// |U(n) − U_saddle| ≤ 1e-13 · scale (Energy::Scale): an index into equilibria, or -1. Through
// such a point the motion takes infinite time to reach the saddle (or came from it).
int SeparatrixSaddleOf(const Energy& energy, const EquilibriumSet& equilibria,
                       const Eigen::Vector3d& n);

// The orbit through `point` (normalised). Its family is decided from its level u = U2 − offset
// and, where two centre families share that level, from the gradient line out of the orbit to
// their centres (orbit_family.cpp, Classify; no polyline side test). Throws InputError for a
// point of zero or non-finite length, an equilibrium, a point on a separatrix level
// (|U − U_saddle| ≤ 1e-13 · scale: the period is infinite), a level within the rounding error of
// U (DeviationRoundingError at the point and the critical points) of a family's bound, or one
// between two saddle levels that coincide to working precision; std::logic_error if the orbit
// fits no family (naming FindEquilibria where its level lies outside those of all equilibria
// found).
Orbit OrbitThrough(const Energy& energy, const EquilibriumSet& equilibria, const ReebGraph& graph,
                   const Eigen::Vector3d& point, const OrbitOptions& options = {});

// The orbit at level U in family `family`. Throws InputError if U is not inside the family's
// open level interval (U_min, U_max) or the family index is out of range.
Orbit OrbitAtLevel(const Energy& energy, const EquilibriumSet& equilibria, const ReebGraph& graph,
                   int family, double U, const OrbitOptions& options = {});

// The resolution of levels near the bounds of `family`: twice the sum of the rounding errors of
// U2 − offset at its two bounding critical points (DeviationRoundingError; a level this close to
// a bound cannot be told from it, nor a point on it from one on the critical level).
double LevelResolution(const Energy& energy, const EquilibriumSet& equilibria,
                       const OrbitFamily& family);

// The same at u = U2 − offset (Energy::Deviation) inside (u_min, u_max): for families whose
// interval U itself does not resolve (U_min == U_max in double, docs/model.md §4). Throws
// InputError also for a level within LevelResolution of a bound.
Orbit OrbitAtDeviation(const Energy& energy, const EquilibriumSet& equilibria,
                       const ReebGraph& graph, int family, double u,
                       const OrbitOptions& options = {});

}  // namespace gyrophase
