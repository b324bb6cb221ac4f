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

// The sum of the rounding errors of two equilibria's levels (level_set.h).
double LevelRounding(const Energy& energy, const Equilibrium& a, const Equilibrium& b) {
  return DeviationRoundingError(energy, a.n) + DeviationRoundingError(energy, b.n);
}

// Whether saddles a and b are at one level (contract in separatrix.h, level_tolerance).
bool SameLevel(const Energy& energy, const Equilibrium& a, const Equilibrium& b,
               double level_tolerance) {
  return LevelGap(energy, a, b) <=
         std::max(level_tolerance * energy.Scale(), LevelRounding(energy, a, b));
}

SeparatrixBranch TraceBranch(const Energy& energy, const EquilibriumSet& set, int saddle,
                             const Eigen::Vector3d& direction, const SeparatrixOptions& options) {
  const Equilibrium& s = set.equilibria[static_cast<size_t>(saddle)];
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
          e.type == EquilibriumType::kSaddle && SameLevel(energy, s, e, options.level_tolerance);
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
  // Near a bifurcation (an equilibrium's curvature ratio within kNearBifurcationRatio of the
  // limit min_curvature_ratio) the branches run ~sqrt(ratio) rad apart and a step can cross to
  // a neighbour: the tracer's limit, said as such (InputError); elsewhere a bug of ours.
  double ratio = 1.0;
  int flattest = -1;
  for (size_t k = 0; k < set.equilibria.size(); ++k) {
    const Eigen::Vector2d c = set.equilibria[k].curvature.cwiseAbs();
    const double r = c.minCoeff() / c.maxCoeff();
    if (r < ratio) {
      ratio = r;
      flattest = static_cast<int>(k);
    }
  }
  std::ostringstream message;
  message.precision(17);
  message << "portrait: a separatrix branch of the saddle at U = " << s.U
          << " did not reach a saddle within " << options.max_steps << " steps";
  if (flattest >= 0 && ratio < kNearBifurcationRatio * options.min_curvature_ratio) {
    message << "; equilibrium " << flattest << " has tangent-Hessian eigenvalue ratio " << ratio
            << ", within " << kNearBifurcationRatio << " times the separatrix tracer's limit "
            << options.min_curvature_ratio
            << " (a portrait that close to a bifurcation, nearly a circle of equilibria, has "
               "branches ~sqrt(ratio) rad apart, below what the tracer resolves)";
    throw InputError(message.str());
  }
  throw std::runtime_error(message.str());
}

// The honest limit of the branch tracer (separatrix.h, min_curvature_ratio): InputError naming the
// equilibrium, its curvatures and the reason.
void RequireResolvableCurvatures(const EquilibriumSet& set, const SeparatrixOptions& options) {
  for (size_t i = 0; i < set.equilibria.size(); ++i) {
    const Equilibrium& e = set.equilibria[i];
    const double small = std::min(std::abs(e.curvature[0]), std::abs(e.curvature[1]));
    const double large = std::max(std::abs(e.curvature[0]), std::abs(e.curvature[1]));
    const double ratio = small / large;
    if (ratio >= options.min_curvature_ratio) continue;
    std::ostringstream message;
    message.precision(17);
    message << "portrait: equilibrium " << i << " (" << ToString(e.type) << ") at n = (" << e.n.x()
            << ", " << e.n.y() << ", " << e.n.z() << "), U = " << e.U
            << ", has tangent-Hessian eigenvalues " << e.curvature[0] << ", " << e.curvature[1]
            << " (ratio " << ratio << " < " << options.min_curvature_ratio
            << "): the portrait is that close to a bifurcation (nearly a circle of equilibria, as "
               "for a nearly axisymmetric rotor), its separatrix branches run ~sqrt(ratio) rad "
               "apart and the critical levels differ by ~ratio·|U|, below what the separatrix "
               "tracer resolves";
    throw InputError(message.str());
  }
}

}  // namespace

double LevelGap(const Energy& energy, const Equilibrium& a, const Equilibrium& b) {
  return std::abs(energy.Deviation(a.n) - energy.Deviation(b.n));
}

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
  RequireOption(positive(o.min_curvature_ratio, 1.0), s, "min_curvature_ratio",
                o.min_curvature_ratio, "a ratio in (0, 1)");
}

std::vector<Separatrix> TraceSeparatrices(const Energy& energy, const EquilibriumSet& set,
                                          const SeparatrixOptions& options) {
  Validate(options);
  if (set.saddles > 0) RequireResolvableCurvatures(set, options);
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
        const Equilibrium& other = set.equilibria[static_cast<size_t>(end)];
        separatrix.level_gap = LevelGap(energy, s, other);
        separatrix.levels_coincide_to_working_precision =
            separatrix.level_gap <= LevelRounding(energy, s, other);
      }
    }
    result.push_back(std::move(separatrix));
  }
  return result;
}

}  // namespace gyrophase
