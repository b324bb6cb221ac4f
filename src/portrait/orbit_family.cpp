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

// Class and family of a traced orbit (its points oriented along the flow; L > 0, so U2 is below
// the level on the orbit's left).
Orbit Classify(const Energy& energy, const EquilibriumSet& set, const ReebGraph& graph,
               ClosedOrbit traced) {
  Orbit orbit;
  static_cast<ClosedOrbit&>(orbit) = std::move(traced);
  const CentreSplit split = SplitCentres(set, orbit.points, true);
  orbit.orbit_class = split.orbit_class;
  orbit.around = split.around;
  double best = INFINITY;
  for (size_t i = 0; i < graph.families.size(); ++i) {
    const OrbitFamily& f = graph.families[i];
    if (f.orbit_class != orbit.orbit_class || f.around != orbit.around) continue;
    // Distance of U outside [U_min, U_max] (0 inside).
    const double outside = std::max({f.U_min - orbit.U, orbit.U - f.U_max, 0.0});
    if (outside < best) {
      best = outside;
      orbit.family = static_cast<int>(i);
    }
  }
  if (orbit.family < 0 || best > 1e-9 * (1.0 + std::abs(orbit.U))) {
    // An orbit between two saddle levels that were merged because they coincide to working
    // precision (separatrix.h): the band cannot be resolved, say so (docs/model.md §4).
    for (const auto& [i, j] : graph.coincident_saddle_levels) {
      const Equilibrium& a = set.equilibria[static_cast<size_t>(i)];
      const Equilibrium& b = set.equilibria[static_cast<size_t>(j)];
      const double u = orbit.U - energy.offset;
      const double slack =
          DeviationRoundingError(energy, a.n) + DeviationRoundingError(energy, b.n);
      const double lo = std::min(energy.Deviation(a.n), energy.Deviation(b.n)) - slack;
      const double hi = std::max(energy.Deviation(a.n), energy.Deviation(b.n)) + slack;
      if (u < lo || u > hi) continue;
      const double gap = LevelGap(energy, a, b);
      std::ostringstream message;
      message.precision(17);
      message << "orbit: the orbit at U = " << orbit.U << " lies between the levels of saddles "
              << i << " (U = " << a.U << ") and " << j << " (U = " << b.U << "), ";
      if (gap <= slack)
        message << "which coincide to working precision (gap " << gap << ", rounding " << slack
                << "): its family cannot be decided";
      else
        message << "which differ by " << gap << " (above the rounding of U, " << slack
                << ", but below the separatrix tracer's level resolution, "
                   "SeparatrixOptions::level_tolerance · scale): the thin seam band between them "
                   "is not resolved";
      throw InputError(message.str());
    }
    std::ostringstream message;
    message.precision(17);
    message << "portrait: the orbit at U = " << orbit.U << " (class " << ToString(orbit.orbit_class)
            << ") fits no family of the Reeb graph";
    throw std::logic_error(message.str());
  }
  return orbit;
}

Orbit Finish(Orbit orbit, const OrbitOptions& options) {
  if (!options.keep_points) orbit.points.clear();
  return orbit;
}

}  // namespace

Orbit OrbitThrough(const Energy& energy, const EquilibriumSet& set, const ReebGraph& graph,
                   const Eigen::Vector3d& point, const OrbitOptions& options) {
  const Eigen::Vector3d n = NormalizedStartPoint(point);
  const double u = energy.Deviation(n);
  for (size_t i = 0; i < set.equilibria.size(); ++i) {
    const Equilibrium& e = set.equilibria[i];
    if (e.type == EquilibriumType::kSaddle &&
        std::abs(u - energy.Deviation(e.n)) <= 1e-13 * energy.Scale()) {
      std::ostringstream message;
      message.precision(17);
      message << "orbit: the point is on the separatrix level U = " << e.U << " of saddle " << i
              << ": its period is infinite";
      throw InputError(message.str());
    }
  }
  OrbitOptions with_points = options;
  with_points.keep_points = true;
  return Finish(Classify(energy, set, graph, TraceClosedOrbit(energy, n, with_points)), options);
}

Orbit OrbitAtLevel(const Energy& energy, const EquilibriumSet& set, const ReebGraph& graph,
                   int family_index, double U, const OrbitOptions& options) {
  if (family_index < 0 || family_index >= static_cast<int>(graph.families.size())) {
    throw InputError("orbit: family " + std::to_string(family_index) +
                     " does not exist (there are " + std::to_string(graph.families.size()) + ")");
  }
  const OrbitFamily& family = graph.families[static_cast<size_t>(family_index)];
  if (!std::isfinite(U) || !(U > family.U_min && U < family.U_max)) {
    std::ostringstream message;
    message.precision(17);
    message << "orbit: the level U = " << U << " is outside family " << family_index << "'s range ("
            << family.U_min << ", " << family.U_max << ")";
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
    const double r = std::min(1e-3, 0.5 * std::sqrt(std::abs(U - e.U) / std::abs(start.curvature)));
    const Eigen::Vector3d from = e.n * std::cos(r) + start.direction * std::sin(r);
    const Eigen::Vector3d on_level = GradientLineToLevel(energy, from, e.n, U - energy.offset);
    Orbit orbit = Classify(energy, set, graph, TraceClosedOrbit(energy, on_level, with_points));
    if (orbit.family == family_index) return Finish(std::move(orbit), options);
  }
  std::ostringstream message;
  message.precision(17);
  message << "portrait: no gradient line from the critical points of family " << family_index
          << " reached its level U = " << U;
  throw std::logic_error(message.str());
}

}  // namespace gyrophase
