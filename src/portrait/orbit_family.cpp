#include "portrait/orbit_family.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/error.h"
#include "portrait/level_set.h"
#include "portrait/separatrix.h"

namespace gyrophase {
namespace {

double Distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm(); }

// The rounding error of the level of a family's bounding node (-1: the circle, at a point of it).
double NodeRounding(const Energy& energy, const EquilibriumSet& set, int node) {
  if (node >= 0) return DeviationRoundingError(energy, set.equilibria[static_cast<size_t>(node)].n);
  return set.circles.empty() ? 0.0 : DeviationRoundingError(energy, set.circles[0].Point(0.0));
}

// Half the chordal distance from equilibrium c to the nearest other critical point (equilibrium
// or circle of equilibria).
double IsolationRadius(const EquilibriumSet& set, int c) {
  const Eigen::Vector3d& n = set.equilibria[static_cast<size_t>(c)].n;
  double nearest = 2.0;
  for (size_t k = 0; k < set.equilibria.size(); ++k)
    if (static_cast<int>(k) != c) nearest = std::min(nearest, Distance(n, set.equilibria[k].n));
  for (const EquilibriumCircle& circle : set.circles) {
    const double angle = std::abs(std::acos(std::clamp(n.dot(circle.axis), -1.0, 1.0)) -
                                  std::acos(std::clamp(circle.height, -1.0, 1.0)));
    nearest = std::min(nearest, 2.0 * std::sin(0.5 * angle));
  }
  return 0.5 * nearest;
}

// InputError for an orbit at level u between two saddle levels that coincide to working
// precision (reeb_graph.h, coincident_saddle_levels): the band cannot be resolved
// (docs/model.md §4). Returns if u is not in such a band.
void RefuseCoincidentBand(const Energy& energy, const EquilibriumSet& set, const ReebGraph& graph,
                          double U, double u) {
  for (const auto& [i, j] : graph.coincident_saddle_levels) {
    const Equilibrium& a = set.equilibria[static_cast<size_t>(i)];
    const Equilibrium& b = set.equilibria[static_cast<size_t>(j)];
    const double slack = DeviationRoundingError(energy, a.n) + DeviationRoundingError(energy, b.n);
    const double lo = std::min(energy.Deviation(a.n), energy.Deviation(b.n)) - slack;
    const double hi = std::max(energy.Deviation(a.n), energy.Deviation(b.n)) + slack;
    if (u < lo || u > hi) continue;
    std::ostringstream message;
    message.precision(17);
    message << "orbit: the orbit at U = " << U << " lies between the levels of saddles " << i
            << " (U = " << a.U << ") and " << j << " (U = " << b.U
            << "), which coincide to working precision (gap " << LevelGap(energy, a, b)
            << ", rounding " << slack << "): its family cannot be decided";
    throw InputError(message.str());
  }
}

// Class and family of a traced orbit (orbit_family.h), decided from its level and, where two
// centre families share the level, from the gradient line out of the orbit towards their
// centres: it stays inside the disc the orbit bounds (U is monotone along it, and that disc
// holds one centre and no other critical point), so it ends at the family's own centre. No
// polyline side test is involved: near a saddle the orbit's polyline may cut across the other
// branch (~sqrt(|U − U_s|) rad away) without the orbit being wrong (docs/model.md §4).
Orbit Classify(const Energy& energy, const EquilibriumSet& set, const ReebGraph& graph,
               ClosedOrbit traced) {
  Orbit orbit;
  static_cast<ClosedOrbit&>(orbit) = std::move(traced);
  const Eigen::Vector3d p = orbit.points.front();
  const double u = energy.Deviation(p);
  const double r = DeviationRoundingError(energy, p);
  std::vector<int> inside, near;
  for (size_t i = 0; i < graph.families.size(); ++i) {
    const OrbitFamily& f = graph.families[i];
    const double slack =
        r + NodeRounding(energy, set, f.lower) + NodeRounding(energy, set, f.upper);
    if (u > f.u_min + slack && u < f.u_max - slack)
      inside.push_back(static_cast<int>(i));
    else if (u >= f.u_min - slack && u <= f.u_max + slack)
      near.push_back(static_cast<int>(i));
  }
  RefuseCoincidentBand(energy, set, graph, orbit.U, u);
  std::ostringstream message;
  message.precision(17);
  if (inside.empty() && !near.empty()) {
    const OrbitFamily& f = graph.families[static_cast<size_t>(near[0])];
    const double bound = std::abs(u - f.u_min) < std::abs(u - f.u_max) ? f.u_min : f.u_max;
    message << "orbit: the orbit at U = " << orbit.U << " lies within the rounding error of U ("
            << r << ") of the critical level U = " << energy.offset + bound << " (offset by "
            << u - bound << "): which family it belongs to cannot be decided in double precision";
    throw InputError(message.str());
  }
  if (inside.empty()) {
    double lowest = INFINITY, highest = -INFINITY;
    for (const Equilibrium& e : set.equilibria) {
      lowest = std::min(lowest, energy.Deviation(e.n));
      highest = std::max(highest, energy.Deviation(e.n));
    }
    message << "portrait: the orbit at U = " << orbit.U << " fits no family of the Reeb graph";
    if (u < lowest - r || u > highest + r)
      message << ": it lies outside the levels of the equilibria found, [" << energy.offset + lowest
              << ", " << energy.offset + highest << "], so FindEquilibria missed equilibria";
    throw std::logic_error(message.str());
  }
  int family = inside[0];
  if (inside.size() == 2) {
    // Two centre families on one side of u (two minima below, or two maxima above: reeb_graph.h).
    const OrbitFamily& a = graph.families[static_cast<size_t>(inside[0])];
    const OrbitFamily& b = graph.families[static_cast<size_t>(inside[1])];
    if (a.orbit_class != OrbitClass::kCenter || b.orbit_class != OrbitClass::kCenter ||
        a.around.size() != 1 || b.around.size() != 1) {
      message << "portrait: inconsistent Reeb graph: two families at U = " << orbit.U
              << " that are not both centre families";
      throw std::logic_error(message.str());
    }
    auto level = [&](const OrbitFamily& f) {
      return energy.Deviation(set.equilibria[static_cast<size_t>(f.around[0])].n);
    };
    // The centre whose level is nearer u; the gradient line runs to just beyond its level (a
    // small fraction of the way, but well above its rounding), where its own component is a
    // small disc about it and every other point of that level is at least IsolationRadius away.
    const bool first_nearer = std::abs(u - level(a)) <= std::abs(u - level(b));
    const OrbitFamily& nearer = first_nearer ? a : b;
    const int centre = nearer.around[0];
    const double u_c = level(nearer);
    const double c_rounding = NodeRounding(energy, set, centre);
    const double span = u - u_c;
    const double offset = std::copysign(
        std::min(0.5 * std::abs(span), std::max(1e-4 * std::abs(span), 1e3 * c_rounding)), span);
    // Steps limited to a quarter of the distance to that centre (level_set.h), so as not to
    // overshoot it.
    const Eigen::Vector3d& c = set.equilibria[static_cast<size_t>(centre)].n;
    const Eigen::Vector3d q = GradientLineToLevel(energy, p, c, u_c + offset);
    const bool at_centre = Distance(q, c) < IsolationRadius(set, centre);
    family = at_centre == first_nearer ? inside[0] : inside[1];
  } else if (inside.size() > 2) {
    message << "portrait: inconsistent Reeb graph: " << inside.size()
            << " families at U = " << orbit.U;
    throw std::logic_error(message.str());
  }
  const OrbitFamily& f = graph.families[static_cast<size_t>(family)];
  orbit.family = family;
  orbit.orbit_class = f.orbit_class;
  orbit.around = f.around;
  return orbit;
}

void CheckFamilyIndex(const ReebGraph& graph, int family_index) {
  if (family_index < 0 || family_index >= static_cast<int>(graph.families.size())) {
    throw InputError("orbit: family " + std::to_string(family_index) +
                     " does not exist (there are " + std::to_string(graph.families.size()) + ")");
  }
}

Orbit Finish(Orbit orbit, const OrbitOptions& options) {
  if (!options.keep_points) orbit.points.clear();
  return orbit;
}

}  // namespace

double LevelResolution(const Energy& energy, const EquilibriumSet& set, const OrbitFamily& family) {
  return 2.0 * (NodeRounding(energy, set, family.lower) + NodeRounding(energy, set, family.upper));
}

int SeparatrixSaddleOf(const Energy& energy, const EquilibriumSet& set, const Eigen::Vector3d& n) {
  const double u = energy.Deviation(n);
  for (size_t i = 0; i < set.equilibria.size(); ++i) {
    const Equilibrium& e = set.equilibria[i];
    if (e.type == EquilibriumType::kSaddle &&
        std::abs(u - energy.Deviation(e.n)) <= 1e-13 * energy.Scale())
      return static_cast<int>(i);
  }
  return -1;
}

Orbit OrbitThrough(const Energy& energy, const EquilibriumSet& set, const ReebGraph& graph,
                   const Eigen::Vector3d& point, const OrbitOptions& options) {
  const Eigen::Vector3d n = NormalizedStartPoint(point);
  if (const int saddle = SeparatrixSaddleOf(energy, set, n); saddle >= 0) {
    const Equilibrium& e = set.equilibria[static_cast<size_t>(saddle)];
    std::ostringstream message;
    message.precision(17);
    message << "orbit: the point is on the separatrix level U = " << e.U << " of saddle " << saddle
            << " (|U − U_saddle| = " << std::abs(energy.Deviation(n) - energy.Deviation(e.n))
            << " <= 1e-13 · scale): its period is infinite";
    throw InputError(message.str());
  }
  OrbitOptions with_points = options;
  with_points.keep_points = true;
  return Finish(Classify(energy, set, graph, TraceClosedOrbit(energy, n, with_points)), options);
}

Orbit OrbitAtLevel(const Energy& energy, const EquilibriumSet& set, const ReebGraph& graph,
                   int family_index, double U, const OrbitOptions& options) {
  CheckFamilyIndex(graph, family_index);
  const OrbitFamily& family = graph.families[static_cast<size_t>(family_index)];
  if (!std::isfinite(U) || !(U > family.U_min && U < family.U_max)) {
    std::ostringstream message;
    message.precision(17);
    message << "orbit: the level U = " << U << " is outside family " << family_index << "'s range ("
            << family.U_min << ", " << family.U_max << ")";
    throw InputError(message.str());
  }
  return OrbitAtDeviation(energy, set, graph, family_index, U - energy.offset, options);
}

Orbit OrbitAtDeviation(const Energy& energy, const EquilibriumSet& set, const ReebGraph& graph,
                       int family_index, double u, const OrbitOptions& options) {
  CheckFamilyIndex(graph, family_index);
  const OrbitFamily& family = graph.families[static_cast<size_t>(family_index)];
  if (!std::isfinite(u) || !(u > family.u_min && u < family.u_max)) {
    std::ostringstream message;
    message.precision(17);
    message << "orbit: the level U − offset = " << u << " is outside family " << family_index
            << "'s range (" << family.u_min << ", " << family.u_max << ")";
    throw InputError(message.str());
  }
  const double resolution = LevelResolution(energy, set, family);
  if (u - family.u_min <= resolution || family.u_max - u <= resolution) {
    std::ostringstream message;
    message.precision(17);
    const bool low = u - family.u_min <= family.u_max - u;
    message << "orbit: the level U = " << energy.offset + u << " in family " << family_index
            << " lies within " << (low ? u - family.u_min : family.u_max - u)
            << " of its critical level U = " << energy.offset + (low ? family.u_min : family.u_max)
            << ", not more than the rounding error of U there (" << resolution
            << "): the level cannot be told from the critical one in double precision";
    throw InputError(message.str());
  }
  // Start points: gradient lines into the family from the critical points bounding it.
  struct Start {
    int node;
    Eigen::Vector3d direction;
    double curvature;
  };
  std::vector<Start> starts;
  for (int node : {family.lower, family.upper}) {
    if (node < 0) continue;
    const Equilibrium& e = set.equilibria[static_cast<size_t>(node)];
    // Into the family: ascending from the lower bound, descending from the upper one; from a
    // centre along its stiffest direction.
    int j = 0;
    if (e.type == EquilibriumType::kMinimum)
      j = 1;
    else if (e.type == EquilibriumType::kMaximum)
      j = 0;
    else
      j = node == family.lower ? 1 : 0;
    for (double sign : {1.0, -1.0}) {
      starts.push_back({node, sign * e.tangent[j], e.curvature[j]});
    }
  }
  OrbitOptions with_points = options;
  with_points.keep_points = true;
  for (const Start& start : starts) {
    const Equilibrium& e = set.equilibria[static_cast<size_t>(start.node)];
    const double r = std::min(
        1e-3, 0.5 * std::sqrt(std::abs(u - energy.Deviation(e.n)) / std::abs(start.curvature)));
    const Eigen::Vector3d from = e.n * std::cos(r) + start.direction * std::sin(r);
    const Eigen::Vector3d on_level = GradientLineToLevel(energy, from, e.n, u);
    Orbit orbit = Classify(energy, set, graph, TraceClosedOrbit(energy, on_level, with_points));
    if (orbit.family == family_index) return Finish(std::move(orbit), options);
  }
  std::ostringstream message;
  message.precision(17);
  message << "portrait: no gradient line from the critical points of family " << family_index
          << " reached its level U = " << energy.offset + u;
  throw std::logic_error(message.str());
}

}  // namespace gyrophase
