#include "portrait/orbit_drift.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "model/error.h"
#include "portrait/bracketed_root.h"
#include "portrait/level_set.h"

namespace gyrophase {
namespace {

// Samples of h − ⟨h⟩ per Taylor step, for the roots where P is extremal. A step spans at most
// ~0.5 rad of the orbit (orbit.cpp), so a sample interval is ≤ 0.06 rad, far below the distance
// between two roots of the linear function h − ⟨h⟩ on the level curve except where the two
// merge at an extremum of h near ⟨h⟩, and there P is flat: missing such a pair changes the
// extremes of P by the third power of the gap.
constexpr int kSamplesPerStep = 8;

// The centre next to n whose level double precision cannot tell from n's (orbit_drift.h), or -1.
// The rounding allowed is that of n plus twice the largest of the equilibria's: at least the
// slack of OrbitThrough's refusal of a level next to a family's bound (orbit_family.cpp).
int CentreAtLevelOf(const Energy& energy, const EquilibriumSet& set, const Eigen::Vector3d& n) {
  double node_rounding = 0.0;
  for (const Equilibrium& e : set.equilibria)
    node_rounding = std::max(node_rounding, DeviationRoundingError(energy, e.n));
  const double rounding = DeviationRoundingError(energy, n) + 2.0 * node_rounding;
  const double u = energy.Deviation(n);
  for (size_t i = 0; i < set.equilibria.size(); ++i) {
    const Equilibrium& c = set.equilibria[i];
    if (c.type == EquilibriumType::kSaddle) continue;
    const double mu = c.curvature.cwiseAbs().minCoeff();
    if (std::abs(u - energy.Deviation(c.n)) <= rounding &&
        (n - c.n).norm() <= 4.0 * std::sqrt(2.0 * rounding / mu))
      return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

const char* ToString(DriftStart start) {
  switch (start) {
    case DriftStart::kOrbit:
      return "orbit";
    case DriftStart::kEquilibrium:
      return "equilibrium";
    case DriftStart::kCentre:
      return "centre";
    case DriftStart::kSeparatrix:
      return "separatrix";
  }
  return "?";
}

void OrbitDrift::AtPhase(double tau, double& periodic, Eigen::Vector3d& n) const {
  // The last step starting at or before τ.
  const auto after = std::upper_bound(steps_.begin(), steps_.end(), tau,
                                      [](double t, const TaylorStepStart& s) { return t < s.t; });
  const size_t k = static_cast<size_t>(std::max<std::ptrdiff_t>(0, after - steps_.begin() - 1));
  const double local = tau - steps_[k].t;
  const double h_integral = steps_[k].h_integral + flows_[k].IntegralOf(energy_.d, local);
  periodic = energy_.SigmaRate(h_integral - orbit->mean_h * tau);
  n = flows_[k].Position(local);
}

std::optional<DriftPrediction> OrbitDrift::Predict(double sigma0, double t) const {
  if (!std::isfinite(t) || t < 0.0) {
    std::ostringstream message;
    message.precision(17);
    message << "drift: the time t = " << t << " is not allowed; allowed: a finite t >= 0";
    throw InputError(message.str());
  }
  if (start == DriftStart::kSeparatrix) return std::nullopt;
  DriftPrediction p;
  p.t = t;
  p.n = n0;
  if (period) p.phase = std::fmod(t, *period);  // exact in floating point
  if (start == DriftStart::kOrbit) AtPhase(p.phase, p.periodic, p.n);
  p.sigma = sigma0 + *mean_sigma_rate * t + p.periodic;
  if (!std::isfinite(p.sigma)) {
    std::ostringstream message;
    message.precision(17);
    message << "drift: sigma(t) at t = " << t << " overflows a double (mean sigma rate "
            << *mean_sigma_rate << " rad per time unit)";
    throw InputError(message.str());
  }
  return p;
}

OrbitDrift DriftAlongOrbit(const Energy& energy, const EquilibriumSet& equilibria,
                           const ReebGraph& graph, const Eigen::Vector3d& start,
                           const OrbitOptions& options) {
  OrbitDrift drift;
  drift.energy_ = energy;
  drift.n0 = NormalizedStartPoint(start);
  drift.h0 = drift.n0.dot(energy.d);
  if (IsEquilibrium(energy, drift.n0)) {
    drift.start = DriftStart::kEquilibrium;
    drift.mean_sigma_rate = energy.SigmaRate(drift.h0);
    return drift;
  }
  if (const int saddle = SeparatrixSaddleOf(energy, equilibria, drift.n0); saddle >= 0) {
    drift.start = DriftStart::kSeparatrix;
    const double u = energy.Deviation(equilibria.equilibria[static_cast<size_t>(saddle)].n);
    for (size_t i = 0; i < equilibria.equilibria.size(); ++i) {
      const Equilibrium& e = equilibria.equilibria[i];
      if (e.type == EquilibriumType::kSaddle &&
          std::abs(energy.Deviation(e.n) - u) <= 1e-13 * energy.Scale())
        drift.saddles.push_back(
            {static_cast<int>(i), e.n, e.n.dot(energy.d), energy.SigmaRate(e.n.dot(energy.d))});
    }
    return drift;
  }
  if (const int centre = CentreAtLevelOf(energy, equilibria, drift.n0); centre >= 0) {
    const Equilibrium& c = equilibria.equilibria[static_cast<size_t>(centre)];
    drift.start = DriftStart::kCentre;
    drift.centre = centre;
    drift.mean_sigma_rate = energy.SigmaRate(c.n.dot(energy.d));
    drift.period = 2.0 * std::numbers::pi * energy.L / std::sqrt(c.curvature.prod());
    return drift;
  }
  OrbitOptions traced = options;
  traced.keep_points = false;
  traced.keep_taylor_steps = true;
  Orbit orbit = OrbitThrough(energy, equilibria, graph, drift.n0, traced);
  drift.steps_ = std::move(orbit.taylor_steps);
  orbit.taylor_steps.clear();
  drift.mean_sigma_rate = orbit.mean_sigma_rate;
  drift.period = orbit.period;
  drift.orbit = std::move(orbit);

  // The expansions of the steps, and the extremes of P at the roots of h − ⟨h⟩ in each.
  const double mean_h = drift.orbit->mean_h, period = drift.orbit->period;
  drift.flows_.resize(drift.steps_.size());
  for (size_t k = 0; k < drift.steps_.size(); ++k) {
    TaylorFlow& flow = drift.flows_[k];
    const TaylorStepStart& step = drift.steps_[k];
    flow.Expand(energy, step.n);
    const double span = (k + 1 < drift.steps_.size() ? drift.steps_[k + 1].t : period) - step.t;
    auto excess = [&](double tau) { return energy.d.dot(flow.Position(tau)) - mean_h; };
    double tau_previous = 0.0, excess_previous = excess(0.0);
    for (int j = 1; j <= kSamplesPerStep; ++j) {
      const double tau = span * j / kSamplesPerStep;
      const double value = excess(tau);
      if ((excess_previous < 0.0) != (value < 0.0)) {
        const double root = BracketedRoot(excess, tau_previous, tau, excess_previous, value);
        const double periodic = energy.SigmaRate(step.h_integral + flow.IntegralOf(energy.d, root) -
                                                 mean_h * (step.t + root));
        drift.periodic_min = std::min(drift.periodic_min, periodic);
        drift.periodic_max = std::max(drift.periodic_max, periodic);
      }
      tau_previous = tau;
      excess_previous = value;
    }
  }
  return drift;
}

}  // namespace gyrophase
