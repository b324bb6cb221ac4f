#include "dynamics/stationary_regime.h"

#include <cmath>
#include <sstream>

#include "dynamics/cvode_integrator.h"
#include "model/error.h"

namespace gyrophase {

std::vector<StationarySample> SimulateStationaryRegime(const Energy& energy,
                                                       const Eigen::Vector3d& n0, double sigma0,
                                                       const std::vector<double>& times,
                                                       const StationaryRegimeOptions& options) {
  if (!(n0.norm() > 0) || !n0.allFinite())
    throw InputError("stationary regime: the initial direction n is zero or not finite");
  for (size_t i = 0; i < times.size(); ++i)
    if (!(times[i] >= 0) || (i > 0 && times[i] < times[i - 1]))
      throw InputError("stationary regime: output times must be >= 0 and ascending");
  if (!(options.rtol > 0 && options.atol > 0))
    throw InputError("stationary regime: tolerances must be > 0");
  if (options.max_steps <= 0) throw InputError("stationary regime: max_steps must be > 0");
  std::vector<StationarySample> samples;
  if (times.empty()) return samples;

  // y = (n, σ). The right-hand side is evaluated at n/|n|; both terms are tangent or
  // independent of |n|, so the sphere is invariant and the rows report n as integrated.
  const Eigen::Vector3d d = energy.d;
  const double drift = -energy.gravity_moment / energy.L;
  auto f = [&](double, const double* y, double* ydot) {
    const Eigen::Vector3d n = Eigen::Vector3d(y[0], y[1], y[2]).normalized();
    const Eigen::Vector3d v = energy.Velocity(n);
    ydot[0] = v.x(), ydot[1] = v.y(), ydot[2] = v.z();
    ydot[3] = drift * n.dot(d);
  };
  const Eigen::Vector3d start = n0.normalized();
  CvodeOptions cvode_options{IntegrationMethod::kAdams, options.rtol,
                             std::vector<double>(4, options.atol)};
  cvode_options.max_steps = options.max_steps;
  CvodeIntegrator cvode(f, 0.0, {start.x(), start.y(), start.z(), sigma0}, cvode_options);
  const double span = times.back();
  auto reject = [&](long steps, double t, bool projected) {
    std::ostringstream msg;
    msg.precision(6);
    const double mean_step = t / static_cast<double>(steps);
    msg << "the stationary regime is too fast for a span of " << span << " s: " << steps
        << " CVODE steps reached only t = " << t << " s (mean step " << mean_step << " s)";
    if (projected) msg << ", so the span needs about " << span / mean_step << " steps";
    msg << "; allowed: at most " << options.max_steps << " steps (a shorter span: fewer --periods)";
    throw InputError(msg.str());
  };
  auto sample = [&](double t, const std::vector<double>& y) {
    const Eigen::Vector3d n(y[0], y[1], y[2]);
    samples.push_back({t, n, y[3], n.normalized().dot(d)});
  };
  size_t next = 0;
  while (next < times.size() && times[next] == 0.0) sample(0.0, cvode.State()), ++next;
  if (next < times.size()) cvode.SetStopTime(times.back());
  double reached = 0.0;
  while (next < times.size()) {
    CvodeIntegrator::StepResult step;
    try {
      step = cvode.Step();
    } catch (const StepBudgetError& e) {
      reject(e.Steps(), e.T(), false);
    }
    reached = step.t;
    const long steps = cvode.StepsTaken();
    if (steps >= kStationaryProjectionStart && steps % 1024 == 0 && reached > 0.0 &&
        span / reached * static_cast<double>(steps) > 4.0 * static_cast<double>(options.max_steps))
      reject(steps, reached, true);
    while (next < times.size() && times[next] <= reached) {
      sample(times[next], times[next] == reached ? cvode.State() : cvode.Interpolate(times[next]));
      ++next;
    }
  }
  return samples;
}

}  // namespace gyrophase
