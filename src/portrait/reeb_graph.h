#pragma once
// The Reeb graph of U2 on the sphere (docs/model.md §4, "Topology"): its nodes are the critical
// level components (centres, single saddles with their figure-eight, heteroclinic groups of
// saddles, circles of equilibria), its edges the families of closed orbits between them. On the
// sphere it is a tree; with at most six equilibria its shapes are
//   2 centres:             one family from the minimum to the maximum;
//   1 saddle (a figure-eight, "1"): a family in each loop and one outside, all of class center;
//   2 saddles, heteroclinic (equal levels, the free-body picture): four center families;
//   2 figure-eights: a family in each of the four loops and, between the saddle levels, the
//     seam family (the tennis-ball seam "3") separating the lobes of one saddle from the other's;
//   a circle of equilibria (axisymmetric rotor, d on its axis): a family from each pole to it.
// A family's class is `center` when one side of its orbits holds exactly one centre (type "2"),
// `seam` when both sides hold at least two (type "3"). `around` lists the centres on the side
// holding exactly one (on a tie, or for a seam, the side where U2 is below the orbit's level).
//
// The graph is decided from the critical levels alone, by Morse theory on the sphere, not from
// the traced separatrices (whose polylines cannot resolve a seam band a few ulps wide, nor two
// branches ~sqrt(band) rad apart near a saddle): with the levels u = U2 − offset
// (Energy::Deviation, which resolves what U2 itself may not) and their rounding errors r
// (DeviationRoundingError),
//   * one saddle s: the two centres on one side of u_s are its lobes, the third is outside;
//   * two saddles whose levels agree to within r_a + r_b: the heteroclinic picture, the families
//     of the two centres below the level ending at the low saddle, those above at the high one;
//   * two saddles at distinct levels u_a < u_b: both minima lie below u_a inside the figure-eight
//     of a, both maxima above u_b inside that of b, and (u_a, u_b) is the seam family. (The
//     sublevel set {U < c} for u_a < c < u_b is one disc: it holds both minima and no maximum.)
// Any other arrangement of the levels is inconsistent with a tree on the sphere
// (std::logic_error naming it).

#include <utility>
#include <vector>

#include "portrait/equilibria.h"
#include "portrait/separatrix.h"

namespace gyrophase {

enum class OrbitClass { kCenter, kSeam };
const char* ToString(OrbitClass c);  // "center", "seam"

struct OrbitFamily {
  OrbitClass orbit_class = OrbitClass::kCenter;
  double U_min = 0.0, U_max = 0.0;  // open interval of the family's levels
  // The same interval in u = U2 − offset (Energy::Deviation): resolved where U_min == U_max in
  // double (a large offset, e.g. a spherical rotor spun fast, docs/model.md §4).
  double u_min = 0.0, u_max = 0.0;
  std::vector<int> around;  // indices into the sorted equilibria, ascending
  // The critical points bounding the family at U_min and U_max: indices into the equilibria,
  // or -1 where the bound is a circle of equilibria.
  int lower = -1, upper = -1;
};

struct ReebGraph {
  std::vector<OrbitFamily> families;    // sorted by (u_min, u_max)
  std::vector<double> critical_levels;  // ascending, distinct
  // Pairs of saddles whose levels coincide to working precision (|u_a − u_b| ≤ r_a + r_b) but
  // differ in double: orbits between their levels cannot be placed in a family (OrbitThrough
  // says so, with the reason).
  std::vector<std::pair<int, int>> coincident_saddle_levels;
};

// The graph of `equilibria` (contract above). `separatrices` (one per saddle) are checked for
// their count only: they are drawn, they do not decide the topology. Throws std::logic_error if
// the levels are inconsistent with a tree on the sphere.
ReebGraph BuildReebGraph(const Energy& energy, const EquilibriumSet& equilibria,
                         const std::vector<Separatrix>& separatrices);

// The side split of the centres by a closed curve (its points oriented along the flow): the
// class of an orbit with that split and the `around` list as defined above. `left_is_lower`:
// whether U2 is below the curve's level on its left (true for curves oriented along the flow,
// L > 0). Circles of equilibria take part as a point of theirs.
struct CentreSplit {
  OrbitClass orbit_class = OrbitClass::kCenter;
  std::vector<int> around;
};
CentreSplit SplitCentres(const EquilibriumSet& equilibria,
                         const std::vector<Eigen::Vector3d>& closed_curve, bool left_is_lower);

}  // namespace gyrophase
