#pragma once
// The phase portrait of the body motion on the kinetic-moment sphere at a stationary speed
// (docs/model.md §4, the paper's section 3 and Fig. 2): equilibria, separatrices, the Reeb graph
// of orbit families, and representative orbits of every family, ready for a figure.
//
//   Portrait p = TracePortrait(MakeEnergy(coefficients), PortraitOptions{});

#include <vector>

#include "model/energy.h"
#include "portrait/equilibria.h"
#include "portrait/orbit.h"
#include "portrait/orbit_family.h"
#include "portrait/reeb_graph.h"
#include "portrait/separatrix.h"

namespace gyrophase {

struct PortraitOptions {
  // Representative orbits per family, at the levels u_min + (k + ½)(u_max − u_min)/count in
  // u = U2 − offset (reeb_graph.h); levels within the rounding error of U of a bound
  // (LevelResolution, orbit_family.h) are left out (in a family only a few rounding errors wide,
  // nothing strictly inside it is resolved, docs/model.md §4).
  int orbits_per_family = 8;
  // If not empty, orbits at exactly these levels instead, in every family whose open level
  // interval holds them; a level outside [min U2, max U2] is an InputError.
  std::vector<double> levels;
  EquilibriumOptions equilibria;
  SeparatrixOptions separatrices;
  OrbitOptions orbits;
};

struct Portrait {
  Energy energy;
  EquilibriumSet equilibria;
  std::vector<Separatrix> separatrices;
  ReebGraph reeb_graph;
  std::vector<Orbit> orbits;  // by family, then by level
};

// Throws InputError for invalid options (orbits_per_family < 0, non-finite or out-of-range
// levels) and for degenerate portraits (see FindEquilibria); std::logic_error / runtime_error
// for internal failures, among them an incomplete equilibrium set (U2 sampled on the sphere
// beyond the levels of the equilibria found).
Portrait TracePortrait(const Energy& energy, const PortraitOptions& options = {});

}  // namespace gyrophase
