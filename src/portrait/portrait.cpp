#include "portrait/portrait.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/error.h"
#include "portrait/level_set.h"

namespace gyrophase {
namespace {

void ValidateOptions(const PortraitOptions& options) {
  if (options.orbits_per_family < 0) {
    throw InputError("portrait: orbits per family = " + std::to_string(options.orbits_per_family) +
                     " must be >= 0");
  }
  for (double level : options.levels) {
    if (!std::isfinite(level)) {
      throw InputError("portrait: the orbit level " + std::to_string(level) +
                       " is not a finite number");
    }
  }
}

// U2 attains its minimum and maximum on the sphere at equilibria: samples of U2 below the lowest
// equilibrium level or above the highest one (beyond their rounding errors) prove the set
// incomplete. An internal error of FindEquilibria, reported as such (std::logic_error) rather
// than drawn as a wrong portrait. Samples: a Fibonacci lattice of 4096 points.
void RequireCompleteEquilibria(const Energy& energy, const EquilibriumSet& set) {
  double lowest = INFINITY, highest = -INFINITY, rounding = 0.0;
  auto include = [&](const Eigen::Vector3d& n) {
    lowest = std::min(lowest, energy.Deviation(n));
    highest = std::max(highest, energy.Deviation(n));
    rounding = std::max(rounding, DeviationRoundingError(energy, n));
  };
  for (const Equilibrium& e : set.equilibria) include(e.n);
  // A circle of equilibria is one only in exact arithmetic: the doubles of Q − offset·I split
  // its two equal eigenvalues by their rounding, so U2 varies along it (as cos 2θ) by that
  // split. Its level range: 64 points round it, and 1 % of the range for what lies between.
  double circle_slack = 0.0;
  for (const EquilibriumCircle& c : set.circles) {
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < 64; ++k) {
      const Eigen::Vector3d n = c.Point(2.0 * M_PI * k / 64.0);
      include(n);
      lo = std::min(lo, energy.Deviation(n));
      hi = std::max(hi, energy.Deviation(n));
    }
    circle_slack = std::max(circle_slack, 0.01 * (hi - lo));
  }
  constexpr int kSamples = 4096;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < kSamples; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / kSamples, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d n(r * std::cos(golden * k), r * std::sin(golden * k), z);
    const double u = energy.Deviation(n);
    const double slack = 2.0 * rounding + DeviationRoundingError(energy, n) + circle_slack;
    if (u >= lowest - slack && u <= highest + slack) continue;
    std::ostringstream message;
    message.precision(17);
    message << "portrait: U2 at n = (" << n.x() << ", " << n.y() << ", " << n.z()
            << ") is U = " << energy.offset + u << ", outside the levels ["
            << energy.offset + lowest << ", " << energy.offset + highest << "] of the "
            << set.equilibria.size() << " equilibria (" << set.centres << " centres, "
            << set.saddles << " saddles) found: FindEquilibria missed equilibria";
    throw std::logic_error(message.str());
  }
}

}  // namespace

Portrait TracePortrait(const Energy& energy, const PortraitOptions& options) {
  ValidateOptions(options);
  Portrait portrait;
  portrait.energy = energy;
  portrait.equilibria = FindEquilibria(energy, options.equilibria);
  portrait.separatrices = TraceSeparatrices(energy, portrait.equilibria, options.separatrices);
  RequireCompleteEquilibria(energy, portrait.equilibria);
  portrait.reeb_graph = BuildReebGraph(energy, portrait.equilibria, portrait.separatrices);

  const std::vector<double>& critical = portrait.reeb_graph.critical_levels;
  for (double level : options.levels) {
    if (level < critical.front() || level > critical.back()) {
      std::ostringstream message;
      message.precision(17);
      message << "portrait: the orbit level U = " << level << " is outside [U_min, U_max] = ["
              << critical.front() << ", " << critical.back() << "]";
      throw InputError(message.str());
    }
  }
  const auto& families = portrait.reeb_graph.families;
  for (size_t f = 0; f < families.size(); ++f) {
    const OrbitFamily& family = families[f];
    // Levels in u = U2 − offset (reeb_graph.h): U_min == U_max in double for a large offset.
    std::vector<double> levels;
    if (options.levels.empty()) {
      const double width = family.u_max - family.u_min;
      for (int k = 0; k < options.orbits_per_family; ++k)
        levels.push_back(family.u_min + width * (k + 0.5) / options.orbits_per_family);
    } else {
      for (double level : options.levels)
        if (level > family.U_min && level < family.U_max) levels.push_back(level - energy.offset);
    }
    // Levels that cannot be told from a bound (a family, e.g. a seam band, only a few rounding
    // errors of U wide: orbit_family.h, LevelResolution) get no orbit.
    const double resolution = LevelResolution(energy, portrait.equilibria, family);
    for (double u : levels) {
      if (!(u - family.u_min > resolution && family.u_max - u > resolution)) continue;
      portrait.orbits.push_back(OrbitAtDeviation(energy, portrait.equilibria, portrait.reeb_graph,
                                                 static_cast<int>(f), u, options.orbits));
    }
  }
  return portrait;
}

}  // namespace gyrophase
