#include "dynamics/stationary_regime.h"

#include <cmath>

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
  CvodeIntegrator cvode(
      f, 0.0, {start.x(), start.y(), start.z(), sigma0},
      {MultistepMethod::kAdams, options.rtol, std::vector<double>(4, options.atol)});
  auto sample = [&](double t, const std::vector<double>& y) {
    const Eigen::Vector3d n(y[0], y[1], y[2]);
    samples.push_back({t, n, y[3], n.normalized().dot(d)});
  };
  size_t next = 0;
  while (next < times.size() && times[next] == 0.0) sample(0.0, cvode.State()), ++next;
  if (next < times.size()) cvode.SetStopTime(times.back());
  double reached = 0.0;
  while (next < times.size()) {
    const auto step = cvode.Step();
    reached = step.t;
    while (next < times.size() && times[next] <= reached) {
      sample(times[next], times[next] == reached ? cvode.State() : cvode.Interpolate(times[next]));
      ++next;
    }
  }
  return samples;
}

}  // namespace gyrophase
