#include "portrait/reeb_graph.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "portrait/sides.h"

namespace gyrophase {
namespace {

OrbitFamily CentreFamily(const EquilibriumSet& set, int centre, double level, int node) {
  OrbitFamily family;
  const double U = set.equilibria[static_cast<size_t>(centre)].U;
  family.around = {centre};
  family.U_min = std::min(U, level);
  family.U_max = std::max(U, level);
  family.lower = U < level ? centre : node;
  family.upper = U < level ? node : centre;
  return family;
}

// The centres inside the two loops of a figure-eight (one per loop, the loop's lone side).
std::vector<int> Lobes(const EquilibriumSet& set, const Separatrix& separatrix) {
  std::vector<int> lobes;
  for (const SeparatrixBranch& branch : separatrix.branches) {
    if (!branch.outgoing) continue;
    const CentreSplit split = SplitCentres(set, branch.points, true);
    if (split.orbit_class != OrbitClass::kCenter || split.around.size() != 1) {
      throw std::logic_error("portrait: a loop of a figure-eight does not enclose one centre");
    }
    lobes.push_back(split.around[0]);
  }
  std::sort(lobes.begin(), lobes.end());
  if (lobes.size() != 2 || lobes[0] == lobes[1]) {
    throw std::logic_error("portrait: a figure-eight does not have two loops around two centres");
  }
  return lobes;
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

ReebGraph BuildReebGraph(const EquilibriumSet& set, const std::vector<Separatrix>& separatrices) {
  ReebGraph graph;
  std::vector<int> centres;
  for (size_t i = 0; i < set.equilibria.size(); ++i) {
    if (IsCentre(set.equilibria[i].type)) centres.push_back(static_cast<int>(i));
    graph.critical_levels.push_back(set.equilibria[i].U);
  }
  for (const EquilibriumCircle& circle : set.circles) graph.critical_levels.push_back(circle.U);
  std::sort(graph.critical_levels.begin(), graph.critical_levels.end());
  graph.critical_levels.erase(
      std::unique(graph.critical_levels.begin(), graph.critical_levels.end()),
      graph.critical_levels.end());

  if (!set.circles.empty()) {
    if (set.circles.size() != 1 || centres.size() != 2 || !separatrices.empty()) {
      Inconsistent("a circle of equilibria besides other than two poles");
    }
    for (int c : centres) graph.families.push_back(CentreFamily(set, c, set.circles[0].U, -1));
  } else if (separatrices.empty()) {
    if (centres.size() != 2) Inconsistent("no saddle but not two centres");
    OrbitFamily family;
    family.lower = centres[0];  // sorted by U: the minimum
    family.upper = centres[1];
    family.U_min = set.equilibria[static_cast<size_t>(centres[0])].U;
    family.U_max = set.equilibria[static_cast<size_t>(centres[1])].U;
    family.around = {centres[0]};
    graph.families.push_back(family);
  } else if (separatrices.size() == 1) {
    const Separatrix& s = separatrices[0];
    if (!s.homoclinic) Inconsistent("a single saddle that is not homoclinic");
    const std::vector<int> lobes = Lobes(set, s);
    for (int c : centres) {
      graph.families.push_back(CentreFamily(set, c, s.U, s.saddle));
    }
    // The lobes lie on one side of the saddle level, the outer centre on the other.
    int below = 0;
    for (int c : centres) below += set.equilibria[static_cast<size_t>(c)].U < s.U ? 1 : 0;
    for (int c : lobes) {
      const bool lobe_below = set.equilibria[static_cast<size_t>(c)].U < s.U;
      if (lobe_below != (below == 2)) Inconsistent("figure-eight lobes on both sides of its level");
    }
  } else if (separatrices.size() == 2) {
    const Separatrix& a = separatrices[0];
    const Separatrix& b = separatrices[1];
    if (a.homoclinic && b.homoclinic) {
      const std::vector<int> lobes_a = Lobes(set, a), lobes_b = Lobes(set, b);
      std::vector<int> all = lobes_a;
      all.insert(all.end(), lobes_b.begin(), lobes_b.end());
      std::sort(all.begin(), all.end());
      if (all != centres) Inconsistent("the lobes of the two figure-eights are not the 4 centres");
      for (int c : lobes_a) graph.families.push_back(CentreFamily(set, c, a.U, a.saddle));
      for (int c : lobes_b) graph.families.push_back(CentreFamily(set, c, b.U, b.saddle));
      const Separatrix& low = a.U <= b.U ? a : b;
      const Separatrix& high = a.U <= b.U ? b : a;
      if (high.U > low.U) {
        OrbitFamily seam;
        seam.orbit_class = OrbitClass::kSeam;
        seam.U_min = low.U;
        seam.U_max = high.U;
        seam.lower = low.saddle;
        seam.upper = high.saddle;
        seam.around = &low == &a ? lobes_a : lobes_b;
        graph.families.push_back(seam);
      }
    } else if (a.to == b.saddle && b.to == a.saddle) {
      if (a.level_gap > 0.0 || b.level_gap > 0.0)
        graph.coincident_saddle_levels.emplace_back(a.saddle, b.saddle);
      for (const Separatrix& s : separatrices)
        for (const SeparatrixBranch& branch : s.branches)
          if (branch.end == s.saddle) Inconsistent("a saddle both homoclinic and heteroclinic");
      const Separatrix& low = a.U <= b.U ? a : b;
      const Separatrix& high = a.U <= b.U ? b : a;
      for (int c : centres) {
        const bool below = set.equilibria[static_cast<size_t>(c)].U < low.U;
        const Separatrix& s = below ? low : high;
        graph.families.push_back(CentreFamily(set, c, s.U, s.saddle));
      }
    } else {
      Inconsistent("two saddles neither both homoclinic nor connected to each other");
    }
  } else {
    Inconsistent("more than two saddles");
  }
  std::sort(graph.families.begin(), graph.families.end(),
            [](const OrbitFamily& x, const OrbitFamily& y) {
              if (x.U_min != y.U_min) return x.U_min < y.U_min;
              if (x.U_max != y.U_max) return x.U_max < y.U_max;
              return x.around < y.around;
            });
  return graph;
}

}  // namespace gyrophase
