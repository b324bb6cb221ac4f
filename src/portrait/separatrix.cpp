#include "portrait/separatrix.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "model/option_check.h"
#include "portrait/level_set.h"

namespace gyrophase {
namespace {

SeparatrixBranch TraceBranch(const Energy& energy, const EquilibriumSet& set, int saddle,
                             const Eigen::Vector3d& direction, const SeparatrixOptions& options) {
  const Equilibrium& s = set.equilibria[static_cast<size_t>(saddle)];
  const double level_tolerance = options.level_tolerance * energy.Scale();
  const double level = energy.Deviation(s.n);
  SeparatrixBranch branch;
  branch.points.push_back(s.n);
  Eigen::Vector3d n = ProjectOntoLevel(
      energy, s.n * std::cos(options.start_distance) + direction * std::sin(options.start_distance),
      level);
  branch.points.push_back(n);
  // Trace along the flow or against it, whichever leaves the saddle.
  const double sense = LevelTangent(energy, n).dot(direction) > 0.0 ? 1.0 : -1.0;
  branch.outgoing = sense > 0.0;
  auto field = [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(sense * LevelTangent(energy, x.normalized()));
  };
  bool left_start = false;
  for (int step = 0; step < options.max_steps; ++step) {
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < set.equilibria.size(); ++k) {
      const Equilibrium& e = set.equilibria[k];
      const double distance = (n - e.n).norm();
      nearest = std::min(nearest, distance);
      const bool same_level =
          e.type == EquilibriumType::kSaddle && std::abs(e.U - s.U) <= level_tolerance;
      if (same_level && distance <= options.end_distance &&
          (left_start || static_cast<int>(k) != saddle)) {
        branch.end = static_cast<int>(k);
        branch.points.push_back(e.n);
        return branch;
      }
    }
    left_start = left_start || (n - s.n).norm() > 2.0 * options.start_distance;
    const double h = std::min({options.max_point_spacing,
                               options.max_point_turn / LevelCurvature(energy, n), 0.5 * nearest});
    const Eigen::Vector3d k1 = field(n);
    const Eigen::Vector3d k2 = field(n + 0.5 * h * k1);
    const Eigen::Vector3d k3 = field(n + 0.5 * h * k2);
    const Eigen::Vector3d k4 = field(n + h * k3);
    n = ProjectOntoLevel(energy, n + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4), level);
    branch.points.push_back(n);
  }
  std::ostringstream message;
  message << "portrait: a separatrix branch of the saddle at U = " << s.U
          << " did not reach a saddle within " << options.max_steps << " steps";
  throw std::runtime_error(message.str());
}

}  // namespace

void Validate(const SeparatrixOptions& o) {
  auto positive = [](double v, double below) { return std::isfinite(v) && v > 0.0 && v < below; };
  const char* s = "SeparatrixOptions";
  RequireOption(positive(o.start_distance, 0.5), s, "start_distance", o.start_distance,
                "a distance in (0, 0.5) rad");
  RequireOption(positive(o.end_distance, 0.5), s, "end_distance", o.end_distance,
                "a distance in (0, 0.5) rad");
  RequireOption(std::isfinite(o.level_tolerance) && o.level_tolerance >= 0.0, s, "level_tolerance",
                o.level_tolerance, "a finite number >= 0");
  RequireOption(positive(o.max_point_spacing, 1.0), s, "max_point_spacing", o.max_point_spacing,
                "a spacing in (0, 1) rad");
  RequireOption(positive(o.max_point_turn, 1.0), s, "max_point_turn", o.max_point_turn,
                "a turn in (0, 1) rad");
  RequireOption(o.max_steps >= 1, s, "max_steps", o.max_steps, "at least 1");
}

std::vector<Separatrix> TraceSeparatrices(const Energy& energy, const EquilibriumSet& set,
                                          const SeparatrixOptions& options) {
  Validate(options);
  std::vector<Separatrix> result;
  for (size_t i = 0; i < set.equilibria.size(); ++i) {
    const Equilibrium& s = set.equilibria[i];
    if (s.type != EquilibriumType::kSaddle) continue;
    Separatrix separatrix;
    separatrix.saddle = static_cast<int>(i);
    separatrix.U = s.U;
    const double theta = std::atan(std::sqrt(s.curvature[1] / -s.curvature[0]));
    const Eigen::Vector3d u = std::cos(theta) * s.tangent[1];
    const Eigen::Vector3d v = std::sin(theta) * s.tangent[0];
    const Eigen::Vector3d directions[4] = {u + v, -(u + v), u - v, -(u - v)};
    for (int j = 0; j < 4; ++j) {
      separatrix.branches[static_cast<size_t>(j)] =
          TraceBranch(energy, set, separatrix.saddle, directions[j], options);
      const int end = separatrix.branches[static_cast<size_t>(j)].end;
      if (end != separatrix.saddle) {
        separatrix.homoclinic = false;
        separatrix.to = end;
      }
    }
    result.push_back(std::move(separatrix));
  }
  return result;
}

}  // namespace gyrophase
