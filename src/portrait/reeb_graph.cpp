#include "portrait/reeb_graph.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "portrait/level_set.h"
#include "portrait/sides.h"

namespace gyrophase {
namespace {

// A centre's family, from the centre to the node at level (U, u) (-1: a circle).
OrbitFamily CentreFamily(const Energy& energy, const EquilibriumSet& set, int centre, double U,
                         double u, int node) {
  const Equilibrium& c = set.equilibria[static_cast<size_t>(centre)];
  const double u_c = energy.Deviation(c.n);
  const bool below = u_c < u;
  OrbitFamily family;
  family.around = {centre};
  family.U_min = std::min(c.U, U);
  family.U_max = std::max(c.U, U);
  family.u_min = below ? u_c : u;
  family.u_max = below ? u : u_c;
  family.lower = below ? centre : node;
  family.upper = below ? node : centre;
  return family;
}

[[noreturn]] void Inconsistent(const std::string& what) {
  throw std::logic_error("portrait: inconsistent Reeb graph: " + what);
}

}  // namespace

const char* ToString(OrbitClass c) { return c == OrbitClass::kCenter ? "center" : "seam"; }

CentreSplit SplitCentres(const EquilibriumSet& set, const std::vector<Eigen::Vector3d>& curve,
                         bool left_is_lower) {
  std::vector<Eigen::Vector3d> queries;
  std::vector<int> index;  // equilibrium index, or -1 for a circle
  for (size_t i = 0; i < set.equilibria.size(); ++i) {
    if (!IsCentre(set.equilibria[i].type)) continue;
    queries.push_back(set.equilibria[i].n);
    index.push_back(static_cast<int>(i));
  }
  for (const EquilibriumCircle& circle : set.circles) {
    queries.push_back(circle.Point(0.0));
    index.push_back(-1);
  }
  const std::vector<int> sides = SidesOfClosedCurve(curve, queries);
  std::vector<int> left, right;  // members, circles as -1
  for (size_t i = 0; i < sides.size(); ++i) (sides[i] > 0 ? left : right).push_back(index[i]);
  const std::vector<int>& lower = left_is_lower ? left : right;
  CentreSplit split;
  const bool left_one = left.size() == 1, right_one = right.size() == 1;
  if (left_one && right_one)
    split.around = lower;
  else if (left_one)
    split.around = left;
  else if (right_one)
    split.around = right;
  else {
    split.orbit_class = OrbitClass::kSeam;
    split.around = lower;
  }
  std::erase(split.around, -1);
  std::sort(split.around.begin(), split.around.end());
  return split;
}

ReebGraph BuildReebGraph(const Energy& energy, const EquilibriumSet& set,
                         const std::vector<Separatrix>& separatrices) {
  ReebGraph graph;
  std::vector<int> centres, saddles;
  for (size_t i = 0; i < set.equilibria.size(); ++i) {
    (IsCentre(set.equilibria[i].type) ? centres : saddles).push_back(static_cast<int>(i));
    graph.critical_levels.push_back(set.equilibria[i].U);
  }
  for (const EquilibriumCircle& circle : set.circles) graph.critical_levels.push_back(circle.U);
  std::sort(graph.critical_levels.begin(), graph.critical_levels.end());
  graph.critical_levels.erase(
      std::unique(graph.critical_levels.begin(), graph.critical_levels.end()),
      graph.critical_levels.end());
  if (separatrices.size() != saddles.size()) Inconsistent("not one separatrix per saddle");
  auto u_of = [&](int i) { return energy.Deviation(set.equilibria[static_cast<size_t>(i)].n); };
  // The centres strictly below the level u (by their own deviations: the types and the U of
  // nearly coincident levels are not trusted, docs/model.md §4).
  auto below = [&](double u) {
    std::vector<int> result;
    for (int c : centres)
      if (u_of(c) < u) result.push_back(c);
    return result;
  };

  if (!set.circles.empty()) {
    if (set.circles.size() != 1 || centres.size() != 2 || !saddles.empty()) {
      Inconsistent("a circle of equilibria besides other than two poles");
    }
    const EquilibriumCircle& circle = set.circles[0];
    const double u = energy.Deviation(circle.Point(0.0));
    for (int c : centres) graph.families.push_back(CentreFamily(energy, set, c, circle.U, u, -1));
  } else if (saddles.empty()) {
    if (centres.size() != 2) Inconsistent("no saddle but not two centres");
    const bool first_lower = u_of(centres[0]) <= u_of(centres[1]);
    const int lower = first_lower ? centres[0] : centres[1];
    const int upper = first_lower ? centres[1] : centres[0];
    const Equilibrium& upper_e = set.equilibria[static_cast<size_t>(upper)];
    graph.families.push_back(CentreFamily(energy, set, lower, upper_e.U, u_of(upper), upper));
  } else if (saddles.size() == 1) {
    const int s = saddles[0];
    const double u_s = u_of(s);
    const size_t lobes_below = below(u_s).size();
    if (centres.size() != 3 || (lobes_below != 1 && lobes_below != 2)) {
      Inconsistent(
          "a single saddle without two centres on one side of its level and one on the "
          "other");
    }
    for (int c : centres) {
      graph.families.push_back(
          CentreFamily(energy, set, c, set.equilibria[static_cast<size_t>(s)].U, u_s, s));
    }
  } else if (saddles.size() == 2) {
    const bool first_low = u_of(saddles[0]) <= u_of(saddles[1]);
    const int low = first_low ? saddles[0] : saddles[1];
    const int high = first_low ? saddles[1] : saddles[0];
    const Equilibrium& low_e = set.equilibria[static_cast<size_t>(low)];
    const Equilibrium& high_e = set.equilibria[static_cast<size_t>(high)];
    const double u_low = u_of(low), u_high = u_of(high);
    if (centres.size() != 4 || below(u_low).size() != 2 || below(u_high).size() != 2) {
      Inconsistent("two saddles without both minima below and both maxima above their levels");
    }
    const double gap = u_high - u_low;
    const double rounding =
        DeviationRoundingError(energy, low_e.n) + DeviationRoundingError(energy, high_e.n);
    if (gap > 0.0 && gap <= rounding) graph.coincident_saddle_levels.emplace_back(low, high);
    const std::vector<int> lobes_low = below(u_low);
    for (int c : centres) {
      const bool is_low = std::find(lobes_low.begin(), lobes_low.end(), c) != lobes_low.end();
      const Equilibrium& node = is_low ? low_e : high_e;
      graph.families.push_back(
          CentreFamily(energy, set, c, node.U, is_low ? u_low : u_high, is_low ? low : high));
    }
    if (gap > rounding) {
      OrbitFamily seam;
      seam.orbit_class = OrbitClass::kSeam;
      seam.U_min = std::min(low_e.U, high_e.U);
      seam.U_max = std::max(low_e.U, high_e.U);
      seam.u_min = u_low;
      seam.u_max = u_high;
      seam.lower = low;
      seam.upper = high;
      seam.around = lobes_low;
      graph.families.push_back(seam);
    }
  } else {
    Inconsistent("more than two saddles");
  }
  std::sort(graph.families.begin(), graph.families.end(),
            [](const OrbitFamily& x, const OrbitFamily& y) {
              if (x.u_min != y.u_min) return x.u_min < y.u_min;
              if (x.u_max != y.u_max) return x.u_max < y.u_max;
              return x.around < y.around;
            });
  return graph;
}

}  // namespace gyrophase
