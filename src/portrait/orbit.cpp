#include "portrait/orbit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/error.h"
#include "model/option_check.h"
#include "portrait/bracketed_root.h"
#include "portrait/level_set.h"
#include "portrait/taylor_flow.h"

namespace gyrophase {
namespace {

// The root of g(τ) = w·(n(τ) − n0) in [lo, hi] where g(lo) < 0 <= g(hi): Newton, safeguarded
// by bisection, to the resolution of τ relative to the bracket itself (τ is in the time unit of
// L, which for a stiff scene is ~1e-14 s per orbit: an absolute tolerance would stop after the
// first iterate and miss the return, docs/model.md §4).
double SectionCrossing(const TaylorFlow& flow, const Eigen::Vector3d& w, const Eigen::Vector3d& n0,
                       double lo, double hi) {
  auto g = [&](double tau) { return w.dot(flow.Position(tau) - n0); };
  const double resolution = std::max(std::abs(lo), std::abs(hi));
  double tau = hi;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double value = g(tau);
    if (value < 0.0)
      lo = tau;
    else
      hi = tau;
    double next = tau - value / w.dot(flow.Derivative(tau));
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - tau) <= 1e-16 * resolution) return next;
    tau = next;
    if (hi - lo <= 1e-17 * resolution) return tau;
  }
  return tau;
}

// The extremum of h in [lo, hi], where h' = d·n' changes sign: h at the root of h'
// (bracketed_root.h), from the dense output.
double ExtremumOfH(const TaylorFlow& flow, const Eigen::Vector3d& d, double lo, double hi,
                   double slope_lo, double slope_hi) {
  auto slope = [&](double tau) { return d.dot(flow.Derivative(tau)); };
  return d.dot(flow.Position(BracketedRoot(slope, lo, hi, slope_lo, slope_hi)));
}

// Scans h' = d·n' over the sample times of one Taylor step and records the extrema of h between
// them (at most one per sample interval: samples are ≤ max_point_turn / curvature apart, a small
// fraction of the distance between two extrema of the linear function h on the level curve).
class HExtrema {
 public:
  void Begin(const TaylorFlow& flow, const Eigen::Vector3d& d) {
    tau_ = 0.0;
    slope_ = d.dot(flow.Derivative(0.0));
  }
  void To(const TaylorFlow& flow, const Eigen::Vector3d& d, double tau, ClosedOrbit& orbit) {
    const double slope = d.dot(flow.Derivative(tau));
    if ((slope_ < 0.0 && slope > 0.0) || (slope_ > 0.0 && slope < 0.0)) {
      const double h = ExtremumOfH(flow, d, tau_, tau, slope_, slope);
      orbit.h_min = std::min(orbit.h_min, h);
      orbit.h_max = std::max(orbit.h_max, h);
    }
    tau_ = tau;
    slope_ = slope;
  }

 private:
  double tau_ = 0.0, slope_ = 0.0;
};

void Record(ClosedOrbit& orbit, const Eigen::Vector3d& n, const Eigen::Vector3d& d) {
  const double h = n.dot(d);
  orbit.h_min = std::min(orbit.h_min, h);
  orbit.h_max = std::max(orbit.h_max, h);
  orbit.n_min = orbit.n_min.cwiseMin(n);
  orbit.n_max = orbit.n_max.cwiseMax(n);
}

}  // namespace

Eigen::Vector3d NormalizedStartPoint(const Eigen::Vector3d& start) {
  const double length = start.norm();
  if (!std::isfinite(length) || length == 0.0) {
    std::ostringstream message;
    message << "orbit: the start point (" << start.x() << ", " << start.y() << ", " << start.z()
            << ") has " << (length == 0.0 ? "zero" : "non-finite") << " length";
    throw InputError(message.str());
  }
  return start / length;
}

void Validate(const OrbitOptions& o) {
  auto positive = [](double v, double below) { return std::isfinite(v) && v > 0.0 && v < below; };
  RequireOption(positive(o.step_tolerance, 1e-3), "OrbitOptions", "step_tolerance",
                o.step_tolerance, "a tolerance in (0, 1e-3)");
  RequireOption(positive(o.max_point_spacing, 1.0), "OrbitOptions", "max_point_spacing",
                o.max_point_spacing, "a spacing in (0, 1) rad");
  RequireOption(positive(o.max_point_turn, 1.0), "OrbitOptions", "max_point_turn", o.max_point_turn,
                "a turn in (0, 1) rad");
  RequireOption(o.max_steps >= 1, "OrbitOptions", "max_steps", o.max_steps, "at least 1");
}

bool IsEquilibrium(const Energy& energy, const Eigen::Vector3d& n) {
  return energy.Velocity(n).norm() <= 1e-12 * energy.Scale() / energy.L;
}

ClosedOrbit TraceClosedOrbit(const Energy& energy, const Eigen::Vector3d& start,
                             const OrbitOptions& options) {
  Validate(options);
  const Eigen::Vector3d n0 = NormalizedStartPoint(start);
  const Eigen::Vector3d v0 = energy.Velocity(n0);
  if (IsEquilibrium(energy, n0)) {
    std::ostringstream message;
    message.precision(17);
    message << "orbit: the start point (" << n0.x() << ", " << n0.y() << ", " << n0.z()
            << ") is an equilibrium (|n'| = " << v0.norm() << "): it has no orbit";
    throw InputError(message.str());
  }
  const Eigen::Vector3d w = v0.normalized();  // normal of the Poincaré section

  ClosedOrbit orbit;
  const double level = energy.Deviation(n0);
  orbit.U = energy.offset + level;
  orbit.h_min = orbit.h_max = n0.dot(energy.d);
  orbit.n_min = orbit.n_max = n0;
  orbit.points.reserve(512);
  orbit.points.push_back(n0);

  TaylorFlow flow;
  HExtrema extrema;
  Eigen::Vector3d n = n0;
  double time = 0.0, h_integral = 0.0, reach = 0.0;
  double g_previous = 0.0;
  bool armed = false;  // the orbit has been behind the section (g < 0)
  for (int step = 0; step < options.max_steps; ++step) {
    flow.Expand(energy, n);
    if (options.keep_taylor_steps) orbit.taylor_steps.push_back({time, n, h_integral});
    const double speed = energy.Velocity(n).norm();
    // At most ~0.5 rad per step, so that at most one section crossing hides between samples.
    const double tau = std::min(flow.StepSize(options.step_tolerance), 0.5 / speed);
    const double spacing =
        std::min(options.max_point_spacing, options.max_point_turn / LevelCurvature(energy, n));
    const int samples = std::max(1, static_cast<int>(std::ceil(speed * tau / spacing)));
    double tau_previous = 0.0;
    extrema.Begin(flow, energy.d);
    for (int j = 1; j <= samples; ++j) {
      const double tau_j = tau * j / samples;
      const Eigen::Vector3d p = flow.Position(tau_j);
      const double g = w.dot(p - n0);
      reach = std::max(reach, (p - n0).norm());
      // The return: an upward crossing near n0 (other crossings of the plane by the same orbit
      // are a good fraction of its size away).
      const double tau_cross = armed && g_previous < 0.0 && g >= 0.0
                                   ? SectionCrossing(flow, w, n0, tau_previous, tau_j)
                                   : -1.0;
      const Eigen::Vector3d closing = tau_cross >= 0.0 ? flow.Position(tau_cross) : p;
      if (tau_cross >= 0.0 && (closing - n0).norm() <= std::min(1e-6, 1e-3 * reach)) {
        extrema.To(flow, energy.d, tau_cross, orbit);
        orbit.period = time + tau_cross;
        h_integral += flow.IntegralOf(energy.d, tau_cross);
        orbit.mean_h = h_integral / orbit.period;
        orbit.mean_sigma_rate = energy.SigmaRate(orbit.mean_h);
        orbit.closing_error = (closing - n0).norm();
        orbit.points.push_back(ProjectOntoLevelOf(energy, closing, n0));
        Record(orbit, orbit.points.back(), energy.d);
        orbit.h_changes_sign = orbit.h_min < 0.0 && orbit.h_max > 0.0;
        orbit.steps = step + 1;
        if (!options.keep_points) orbit.points.clear();
        return orbit;
      }
      extrema.To(flow, energy.d, tau_j, orbit);
      armed = armed || g < 0.0;
      g_previous = g;
      tau_previous = tau_j;
      // Dense output is on both surfaces to the truncation error (~1e-16): no projection.
      if (j < samples) {
        Record(orbit, p, energy.d);
        orbit.points.push_back(p);
      }
    }
    h_integral += flow.IntegralOf(energy.d, tau);
    time += tau;
    // Onto the level of the start point itself (ProjectOntoLevelOf), not onto its rounded value:
    // on an orbit close to a centre the offset U − U_centre is only a few hundred ulps of U, and
    // a projection onto the rounded level would move the point across the orbit by
    // ~ulp(U)/|∇U| each step (a relative jitter of the radius that shows in the period).
    n = ProjectOntoLevelOf(energy, flow.Position(tau), n0);
    Record(orbit, n, energy.d);
    orbit.points.push_back(n);
  }
  std::ostringstream message;
  message.precision(17);
  message << "orbit: the level curve U = " << orbit.U << " through (" << n0.x() << ", " << n0.y()
          << ", " << n0.z() << ") did not close within " << options.max_steps << " steps";
  throw std::runtime_error(message.str());
}

}  // namespace gyrophase
