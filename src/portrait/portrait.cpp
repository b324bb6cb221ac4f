#include "portrait/portrait.h"

#include <cmath>
#include <sstream>

#include "model/error.h"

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

}  // namespace

Portrait TracePortrait(const Energy& energy, const PortraitOptions& options) {
  ValidateOptions(options);
  Portrait portrait;
  portrait.energy = energy;
  portrait.equilibria = FindEquilibria(energy, options.equilibria);
  portrait.separatrices = TraceSeparatrices(energy, portrait.equilibria, options.separatrices);
  portrait.reeb_graph = BuildReebGraph(portrait.equilibria, portrait.separatrices);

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
    std::vector<double> levels;
    if (options.levels.empty()) {
      const double width = families[f].U_max - families[f].U_min;
      for (int k = 0; k < options.orbits_per_family; ++k)
        levels.push_back(families[f].U_min + width * (k + 0.5) / options.orbits_per_family);
    } else {
      for (double level : options.levels)
        if (level > families[f].U_min && level < families[f].U_max) levels.push_back(level);
    }
    for (double level : levels) {
      portrait.orbits.push_back(OrbitAtLevel(energy, portrait.equilibria, portrait.reeb_graph,
                                             static_cast<int>(f), level, options.orbits));
    }
  }
  return portrait;
}

}  // namespace gyrophase
